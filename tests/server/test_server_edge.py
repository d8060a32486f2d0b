"""The server process at its edge: bounded work, abandoned calls, capped input, read-only.

Each test starts the console script as a subprocess and talks to it the way a client
does (the SDK's stdio client, or raw JSON-RPC lines where the point is a malformed input).
"""

from __future__ import annotations

import json
import subprocess
import time
from pathlib import Path
from typing import Any

import anyio
import pytest
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client
from server_helpers import server_env

from stl_preflight.config import Settings

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(300)]


def doubling_spec(levels: int) -> dict[str, Any]:
    """``p_i = p_{i+1} & p_{i+1}``: the expanded formula has 2**levels leaves (issue 18)."""
    preds = {f"p{i}": f"p{i + 1} & p{i + 1}" for i in range(levels)}
    preds[f"p{levels}"] = "x >= 1"
    return {"stl_formula": "F[0,5] p0", "atomic_predicates": preds}


def params(script: str, settings: Settings, *extra: str) -> StdioServerParameters:
    return StdioServerParameters(
        command=script,
        args=["serve", "--data-dir", str(settings.data_dir), "--log-level", "WARNING", *extra],
        env=server_env(settings),
    )


@pytest.mark.anyio
async def test_forty_abandoned_heavy_calls_leave_the_server_answering(
    script: str, settings: Settings, tmp_path: Path
) -> None:
    heavy = doubling_spec(21)  # seconds of work per call on this machine
    with open(tmp_path / "stderr.log", "w", encoding="utf-8") as errlog:
        async with (
            stdio_client(params(script, settings), errlog=errlog) as (read, write),
            ClientSession(read, write) as session,
        ):
            await session.initialize()

            async def abandon() -> None:
                with anyio.move_on_after(0.3):  # the client gives up: notifications/cancelled
                    await session.call_tool("decompose_stl", {"spec": heavy})

            async with anyio.create_task_group() as tg:
                for _ in range(40):
                    tg.start_soon(abandon)
            started = time.monotonic()
            tools = await session.list_tools()
            listed_s = time.monotonic() - started
            started = time.monotonic()
            missions = await session.call_tool("list_missions", {})
            light_s = time.monotonic() - started
            started = time.monotonic()
            small = await session.call_tool("decompose_stl", {"spec": doubling_spec(3)})
            heavy_s = time.monotonic() - started
    assert {t.name for t in tools.tools} >= {"decompose_stl", "execute_on_drone"}
    assert listed_s < 5, f"tools/list took {listed_s:.1f} s after 40 abandoned calls"
    assert not missions.is_error and light_s < 10, f"list_missions took {light_s:.1f} s"
    # Queued abandoned calls were dropped: only the few already running had to finish
    # (40 calls run to the end would take well over a minute here).
    assert not small.is_error and heavy_s < 60, f"a small decompose waited {heavy_s:.1f} s"


def rpc(process: subprocess.Popen[bytes], message: dict[str, Any]) -> None:
    assert process.stdin is not None
    process.stdin.write(json.dumps(message).encode() + b"\n")
    process.stdin.flush()


def answer(process: subprocess.Popen[bytes], request_id: int) -> dict[str, Any]:
    assert process.stdout is not None
    while True:
        line = process.stdout.readline()
        assert line, "the server closed stdout"
        message: dict[str, Any] = json.loads(line)
        if message.get("id") == request_id:
            return message


def test_stdio_refuses_a_50_mb_line_and_keeps_answering(script: str, settings: Settings) -> None:
    process = subprocess.Popen(
        [script, "serve", "--data-dir", str(settings.data_dir), "--log-level", "WARNING"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=server_env(settings),
    )
    try:
        rpc(
            process,
            {
                "jsonrpc": "2.0",
                "id": 1,
                "method": "initialize",
                "params": {
                    "protocolVersion": "2025-06-18",
                    "capabilities": {},
                    "clientInfo": {"name": "raw", "version": "0"},
                },
            },
        )
        assert "result" in answer(process, 1)
        rpc(process, {"jsonrpc": "2.0", "method": "notifications/initialized"})
        huge = {
            "jsonrpc": "2.0",
            "id": 2,
            "method": "tools/call",
            "params": {"name": "decompose_stl", "arguments": {"spec": "x" * 50_000_000}},
        }
        rpc(process, huge)
        refused = answer(process, 2)
        rpc(process, {"jsonrpc": "2.0", "id": 3, "method": "tools/list"})
        listed = answer(process, 3)
    finally:
        stderr = process.communicate(timeout=30)[1].decode()  # closes stdin: the server ends
    assert "error" in refused and "result" not in refused  # an answer, not silence
    assert "x" * 100 not in json.dumps(refused)  # nothing of the input echoed
    assert len(listed["result"]["tools"]) == 8
    assert "refused a 5" in stderr and "max_message_bytes" in stderr


@pytest.mark.anyio
async def test_read_only_lists_no_flight_tools(script: str, settings: Settings) -> None:
    async with (
        stdio_client(params(script, settings, "--read-only")) as (read, write),
        ClientSession(read, write) as session,
    ):
        await session.initialize()
        names = {t.name for t in (await session.list_tools()).tools}
        fly = await session.call_tool("execute_on_drone", {"plan_id": "p-x", "confirm": True})
    assert names == {
        "decompose_stl",
        "check_feasibility",
        "plan_mission",
        "describe_mission",
        "list_missions",
    }
    assert fly.is_error and "no tool 'execute_on_drone'" in fly.content[0].text  # type: ignore[union-attr]


def test_read_only_flag_is_in_the_help(script: str) -> None:
    out = subprocess.run(
        [script, "serve", "--help"], capture_output=True, text=True, timeout=60, check=True
    ).stdout
    assert "--read-only" in out and "--allow-remote" in out


@pytest.mark.anyio
async def test_errors_echo_only_a_short_excerpt_and_no_other_records(
    settings: Settings, store: Any
) -> None:
    from mcp import Client
    from mcp.shared.exceptions import MCPError
    from test_server_flight_gates import put_plan, text_of

    from stl_preflight.server.app import build_server

    other = put_plan(store)  # someone else's plan on a shared server
    huge = "q" * 5_000_000
    async with Client(build_server(settings), mode="2026-07-28") as client:
        unknown_name = await client.call_tool(
            "decompose_stl", {"spec": {"stl_formula": f"F[0,5] {huge}", "atomic_predicates": {}}}
        )
        unknown_plan = await client.call_tool(
            "execute_on_drone", {"plan_id": "p-" + huge, "confirm": True}
        )
        unknown_tool = await client.call_tool(huge, {})
        with pytest.raises(MCPError) as missing:
            await client.read_resource("plan://p-nope")
    for result in (unknown_name, unknown_plan, unknown_tool):
        text = text_of(result)
        assert result.is_error and len(text) < 2_500 and "Fix" in text, text[:300]
        assert "q" * 1_100 not in text
    assert "p-nope" in str(missing.value) and other not in str(missing.value)


@pytest.mark.anyio
async def test_an_edited_plan_record_reads_as_a_clear_resource_error(
    settings: Settings, store: Any
) -> None:
    import sqlite3

    from mcp import Client
    from mcp.shared.exceptions import MCPError
    from test_server_flight_gates import put_plan

    from stl_preflight.server.app import build_server

    plan_id = put_plan(store)
    db = sqlite3.connect(store.path)
    with db:
        db.execute(
            "UPDATE records SET body = replace(body, '\"level\"', '\"levels\"') WHERE id=?",
            (plan_id,),
        )
    db.close()
    async with Client(build_server(settings), mode="2026-07-28") as client:
        with pytest.raises(MCPError) as edited:
            await client.read_resource(f"plan://{plan_id}")
    # the store's reason (the signature does not match), not the SDK's generic crash text
    assert "signature" in str(edited.value) and "Fix" in str(edited.value), str(edited.value)
