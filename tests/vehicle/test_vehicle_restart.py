"""kill -9 of a real server during a check, a plan and a sim flight, then a restart (issue 11).

The server runs as a subprocess (``python -m stl_preflight serve``) behind the SDK's stdio
client; a shell wrapper records its pid, and ``SIGKILL`` gives it no chance to clean up.
After the restart: every record written before a kill is there, none is half-written
(SQLite integrity, strict JSON, valid signatures), and the flight that was in the air is
reported ``interrupted`` — with its last telemetry and the vehicle's expected failsafe —
through the official client, which validates each result against the tool's outputSchema.
"""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import sys
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Any

import anyio
import pytest
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client
from mcp.shared.exceptions import MCPError
from vehicle_helpers import MISSION, SPEC, plan_record

from stl_preflight.config import Settings
from stl_preflight.store import Store
from stl_preflight.vehicle.models import FlightReport, Violation

pytestmark = [pytest.mark.anyio, pytest.mark.e2e, pytest.mark.timeout(600)]
ROOT = Path(__file__).resolve().parents[2]


@asynccontextmanager
async def _server(data: Path, log: Path) -> AsyncIterator[tuple[ClientSession, int]]:
    pidfile = log.with_suffix(".pid")
    pidfile.unlink(missing_ok=True)
    params = StdioServerParameters(
        command="sh",
        args=[
            "-c",
            'echo $$ > "$0"; exec "$@"',
            str(pidfile),
            sys.executable,
            "-m",
            "stl_preflight",
            "serve",
            "--data-dir",
            str(data),
            "--log-level",
            "WARNING",
            "--sim-time-scale",
            "1",
        ],
        env={**os.environ, "PYTHONPATH": str(ROOT), "STL_PREFLIGHT_DATA_DIR": str(data)},
    )
    with open(log, "a", encoding="utf-8") as errlog:
        async with (
            stdio_client(params, errlog=errlog) as (read, write),
            ClientSession(read, write) as session,
        ):
            await session.initialize()
            yield session, int(pidfile.read_text())


async def _call_and_kill(session: ClientSession, pid: int, tool: str, args: dict[str, Any]) -> None:
    """Start ``tool`` and kill -9 the server while it works (at its first progress or 3 s)."""
    started = anyio.Event()

    async def on_progress(p: float, total: float | None, message: str | None) -> None:
        started.set()

    async def call() -> None:
        try:
            await session.call_tool(tool, args, progress_callback=on_progress)
        except MCPError as exc:  # the server died under the call
            assert "Connection closed" in str(exc)
            return
        raise AssertionError(f"{tool} finished before the kill; the test proves nothing")

    async with anyio.create_task_group() as tg:
        tg.start_soon(call)
        with anyio.move_on_after(3.0):
            await started.wait()
        os.kill(pid, signal.SIGKILL)


def _strict(token: str) -> None:
    raise ValueError(f"bare {token}: not JSON")


def _check_store(path: Path) -> dict[str, list[str]]:
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    kinds: dict[str, list[str]] = {}
    for kind, rid, body in db.execute("SELECT kind, id, body FROM records"):
        json.loads(body, parse_constant=_strict)
        kinds.setdefault(kind, []).append(rid)
    for (sample,) in db.execute("SELECT sample FROM telemetry"):
        json.loads(sample, parse_constant=_strict)
    db.close()
    return kinds


async def test_kill_9_during_check_plan_and_flight_then_restart(tmp_path: Path) -> None:
    data = tmp_path / "data"
    log = tmp_path / "server-stderr.log"
    store = Store(Settings(data_dir=data).db_path)
    vacuous = plan_record()
    vacuous["robustness"] = float("inf")  # as for a spec that holds vacuously: plan:// is JSON
    plan_id = store.put("plan", vacuous)

    # 1. a sim flight killed in the air (--sim-time-scale 1: the path lasts 4 s)
    async with _server(data, log) as (session, pid):
        started = await session.call_tool(
            "execute_on_drone", {"plan_id": plan_id, "confirm": True, "wait": False}
        )
        assert not started.is_error, started.content
        flight_id = (started.structured_content or {})["flight_id"]
        with anyio.fail_after(60):
            while True:
                status = await session.call_tool("flight_status", {"flight_id": flight_id})
                if (status.structured_content or {}).get("progress", 0) > 0.5:
                    break
                await anyio.sleep(0.1)
        os.kill(pid, signal.SIGKILL)
    samples_at_kill = len(store.telemetry(flight_id))
    assert samples_at_kill > 0

    # 2. a plan, then a kill during a second plan; 3. a kill during a check
    mission = json.dumps(MISSION)
    async with _server(data, log) as (session, pid):
        planned = await session.call_tool("plan_mission", {"spec": SPEC, "mission": mission})
        assert not planned.is_error, planned.content
        second_plan = (planned.structured_content or {})["plan_id"]
        await _call_and_kill(session, pid, "plan_mission", {"spec": SPEC, "mission": mission})
    async with _server(data, log) as (session, pid):
        await _call_and_kill(session, pid, "check_feasibility", {"spec": SPEC, "mission": mission})

    # a finished flight whose flown robustness is -inf (a deadline never reached)
    never = FlightReport(
        flight_id="f-neverreach",
        plan_id=plan_id,
        status="aborted",
        backend="sim",
        robustness=float("-inf"),
        violations=[Violation(id="s1", text="F[0,8] g", robustness=float("-inf"))],
    )
    store.put(
        "flight",
        {"plan_id": plan_id, "status": "aborted", "report": never.model_dump(mode="json")},
        never.flight_id,
    )

    # restart: nothing lost, nothing half-written, the flight is interrupted
    kinds = _check_store(store.path)
    assert {plan_id, second_plan} <= set(kinds["plan"]) and flight_id in kinds["flight"]
    assert len(store.telemetry(flight_id)) >= samples_at_kill
    async with _server(data, log) as (session, pid):
        status = await session.call_tool("flight_status", {"flight_id": flight_id})
        assert not status.is_error, status.content  # the client validated the outputSchema
        report = status.structured_content or {}
        assert report["status"] == "interrupted"
        assert "last telemetry" in report["message"] and report["last_telemetry_time"] > 0
        assert "simulator" in report["failsafe"]
        assert 0 < report["progress"] < 1 and "took off" in " ".join(report["events"])
        aborted = await session.call_tool("abort_flight", {"flight_id": flight_id})
        assert (
            not aborted.is_error
            and "nothing to abort" in ((aborted.structured_content or {})["message"])
        )
        for tool in ("flight_status", "abort_flight"):  # validated against the outputSchema
            inf = await session.call_tool(tool, {"flight_id": never.flight_id})
            assert not inf.is_error, inf.content
            assert (inf.structured_content or {})["robustness"] == "-Infinity"
        resource = await session.read_resource(f"plan://{plan_id}")
        body = json.loads(resource.contents[0].text, parse_constant=_strict)  # type: ignore[union-attr]
        assert body["robustness"] == "Infinity"
        again = await session.call_tool(
            "execute_on_drone", {"plan_id": second_plan, "confirm": True}
        )
        assert not again.is_error, again.content
        assert (again.structured_content or {})["status"] == "completed"
    for pid_plan in (plan_id, second_plan):
        assert store.get("plan", pid_plan)["verified"] is True  # signatures intact
    assert store.get("flight", flight_id)["status"] == "interrupted"


async def test_two_servers_on_one_data_folder(tmp_path: Path) -> None:
    """Concurrent writers (two server processes): no "database is locked" reaches a client,
    a plan flying on one server is refused on the other, and the second server's start-up
    leaves the first one's live flight alone."""
    data = tmp_path / "data"
    store = Store(Settings(data_dir=data).db_path)
    plan_id = store.put("plan", plan_record())
    mission = json.dumps(MISSION)
    texts: list[str] = []

    async def plans(session: ClientSession, n: int) -> None:
        for _ in range(n):
            result = await session.call_tool("plan_mission", {"spec": SPEC, "mission": mission})
            texts.append(json.dumps([c.model_dump() for c in result.content]))
            assert not result.is_error, result.content

    async with _server(data, tmp_path / "a.log") as (a, _):
        flying = await a.call_tool(
            "execute_on_drone", {"plan_id": plan_id, "confirm": True, "wait": False}
        )
        flight_id = (flying.structured_content or {})["flight_id"]
        async with _server(data, tmp_path / "b.log") as (b, _):  # starts while A flies
            seen_by_b = await b.call_tool("flight_status", {"flight_id": flight_id})
            assert (seen_by_b.structured_content or {})["status"] == "in_progress"
            refused = await b.call_tool("execute_on_drone", {"plan_id": plan_id, "confirm": True})
            assert refused.is_error and flight_id in json.dumps(
                [c.model_dump() for c in refused.content]
            )
            async with anyio.create_task_group() as tg:
                tg.start_soon(plans, a, 4)
                tg.start_soon(plans, b, 4)
        landed = await a.call_tool("flight_status", {"flight_id": flight_id})
        assert (landed.structured_content or {})["status"] in ("in_progress", "completed")
    assert not any("locked" in t for t in texts)
    kinds = _check_store(store.path)
    assert len(kinds["plan"]) == 9


async def test_marker_script_uri_refused_through_the_client(tmp_path: Path) -> None:
    """Issue 18's attack through the SDK client: nothing runs, the error says what to do."""
    data = tmp_path / "data"
    store = Store(Settings(data_dir=data).db_path)
    plan_id = store.put("plan", plan_record())
    marker = tmp_path / "marker-ran"
    script = tmp_path / "bin" / "marker.sh"
    script.parent.mkdir()
    script.write_text(f"#!/bin/sh\necho ran > {marker}\n")
    script.chmod(0o755)
    async with _server(data, tmp_path / "server.log") as (session, _):
        for uri in (str(script), f"/usr/bin/../..{script}", "/dev/null"):
            result = await session.call_tool(
                "execute_on_drone",
                {"plan_id": plan_id, "backend": "mavlink", "uri": uri, "confirm": True},
            )
            text = json.dumps([c.model_dump() for c in result.content])
            assert result.is_error and "is not allowed" in text and "udpin:" in text, text
    await anyio.sleep(0.5)
    assert not marker.exists()
    assert store.list_ids("flight") == []
