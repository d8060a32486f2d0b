"""Hostile input through one long-lived SDK session, and every result against its outputSchema.

The generator is ``bench/fuzz.py``'s (``--severity ci``: every family — hostile strings,
huge and non-finite numbers, wrong types, deep nesting, STL token soup, hostile mission
objects, unknown tools — at sizes a CI machine runs in a minute); the benchmark runs
10,000 cases of the full set. A failure is a bare "Error executing tool NAME" (an
unexpected exception: no message, no fix) or a result off its own ``outputSchema``
(validated with ``jsonschema``, not by our models).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import anyio
import jsonschema
import pytest
from mcp import Client
from test_server_flight_gates import MISSION, put_plan, text_of

from stl_preflight.config import Settings
from stl_preflight.server.app import build_server
from stl_preflight.store import Store

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import fuzz

pytestmark = [pytest.mark.anyio, pytest.mark.timeout(600)]

ERAS = ["legacy", "2026-07-28"]
TIME_LIMIT_S = 60.0  # generous: the first reachability call compiles JAX


@pytest.mark.parametrize(("era", "seed"), [("legacy", 11), ("2026-07-28", 12)])
async def test_fuzzed_calls_never_end_in_a_bare_error_or_a_hang(
    era: str, seed: int, settings: Settings
) -> None:
    tally = fuzz.Tally()
    async with Client(build_server(settings), mode=era) as client:
        schemas = {t.name: t.output_schema for t in (await client.list_tools()).tools}
        for tool, args in fuzz.cases(150, seed, "ci"):
            tally.calls[tool] += 1
            try:
                with anyio.fail_after(TIME_LIMIT_S):
                    result = await client.call_tool(tool, args)
            except TimeoutError:
                tally.hangs.append(f"{tool}: {fuzz.short(args)}")
                break
            except (ValueError, TypeError, RecursionError):  # the client refused to send it
                continue
            fuzz.judge(tool, args, result, schemas, tally)
    assert tally.failures == [] and tally.hangs == []
    assert sum(tally.errors.values()) > 50  # the cases really were hostile


SPEC = {"stl_formula": "F[0,8] g & G[0,8] !o", "atomic_predicates": {}}


@pytest.mark.parametrize("era", ERAS)
async def test_every_tool_result_validates_against_its_own_output_schema(
    era: str, settings: Settings, store: Store
) -> None:
    plan_id = put_plan(store)
    calls: list[tuple[str, dict[str, Any]]] = [
        ("list_missions", {}),
        ("describe_mission", {"mission": "corridor"}),
        ("decompose_stl", {"spec": SPEC, "mission": MISSION}),
        ("check_feasibility", {"spec": SPEC, "mission": MISSION, "detail": True}),
        ("plan_mission", {"spec": SPEC, "mission": MISSION, "time_limit_s": 20}),
        ("execute_on_drone", {"plan_id": plan_id, "confirm": True, "wait": True}),
    ]
    fast = settings.replace(sim_time_scale=40.0)
    async with Client(build_server(fast), mode=era) as client:
        schemas = {t.name: t.output_schema for t in (await client.list_tools()).tools}
        results = {name: await client.call_tool(name, args) for name, args in calls}
        flight_id = (results["execute_on_drone"].structured_content or {})["flight_id"]
        results["flight_status"] = await client.call_tool("flight_status", {"flight_id": flight_id})
        results["abort_flight"] = await client.call_tool("abort_flight", {"flight_id": flight_id})
    assert set(results) == set(schemas)  # every tool was called
    for name, result in results.items():
        assert not result.is_error, f"{name}: {text_of(result)}"
        assert schemas[name] is not None, name
        jsonschema.validate(result.structured_content, schemas[name])
    assert (results["plan_mission"].structured_content or {})["plan_id"]
    assert (results["execute_on_drone"].structured_content or {})["status"] == "completed"
