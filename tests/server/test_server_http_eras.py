"""Every tool over streamable HTTP, through a 2026-07-28 client and a handshake-era one.

The server runs as its console script (``serve --transport http``); the SDK's ``Client``
talks to it over the wire: ``mode="auto"`` probes ``server/discover`` and gets a 2026-07-28
session with no ``initialize`` handshake, ``mode="legacy"`` does the handshake. Each
session decomposes, checks, plans (a small mission), flies the plan it got on the
simulator (``wait=false``), follows it with flight_status and stops it with abort_flight;
every result must validate against its tool's outputSchema (jsonschema, not our models).
"""

from __future__ import annotations

from typing import Any

import jsonschema
import pytest
from mcp import Client
from test_server_flight_gates import MISSION, text_of
from test_server_http import http_server

from stl_preflight.config import Settings

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.anyio, pytest.mark.timeout(600)]

__all__ = ["http_server"]  # the fixture, imported for this module's tests

SPEC = {"stl_formula": "F[0,8] g & G[0,8] !o", "atomic_predicates": {}}


@pytest.mark.parametrize(("mode", "version"), [("auto", "2026-07-28"), ("legacy", None)])
async def test_every_tool_over_http_in_both_eras(
    mode: str, version: str | None, http_server: str, settings: Settings
) -> None:
    results: dict[str, Any] = {}
    async with Client(http_server, mode=mode) as client:
        assert (client.protocol_version == "2026-07-28") is (version is not None)
        schemas = {t.name: t.output_schema for t in (await client.list_tools()).tools}
        for name, args in [
            ("list_missions", {}),
            ("describe_mission", {"mission": "corridor"}),
            ("decompose_stl", {"spec": SPEC, "mission": MISSION}),
            ("check_feasibility", {"spec": SPEC, "mission": MISSION}),
            ("plan_mission", {"spec": SPEC, "mission": MISSION, "time_limit_s": 30}),
        ]:
            results[name] = await client.call_tool(name, args)
        plan_id = (results["plan_mission"].structured_content or {}).get("plan_id")
        assert plan_id, text_of(results["plan_mission"])
        results["execute_on_drone"] = await client.call_tool(
            "execute_on_drone", {"plan_id": plan_id, "confirm": True, "wait": False}
        )
        flight_id = (results["execute_on_drone"].structured_content or {}).get("flight_id")
        assert flight_id, text_of(results["execute_on_drone"])
        results["flight_status"] = await client.call_tool("flight_status", {"flight_id": flight_id})
        results["abort_flight"] = await client.call_tool("abort_flight", {"flight_id": flight_id})
    assert set(results) == set(schemas)  # every tool was called
    for name, result in results.items():
        assert not result.is_error, f"{name}: {text_of(result)}"
        assert schemas[name] is not None, name
        jsonschema.validate(result.structured_content, schemas[name])
    assert (results["check_feasibility"].structured_content or {})["verdict"] in (
        "feasible",
        "pieces_feasible",
    )
    assert (results["abort_flight"].structured_content or {})["flight_id"] == flight_id
