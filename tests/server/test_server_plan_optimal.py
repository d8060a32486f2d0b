"""plan_mission's ``optimal`` argument through the MCP SDK's in-memory client."""

from __future__ import annotations

from typing import Any

import pytest

from stl_preflight.config import Settings

pytestmark = [pytest.mark.anyio, pytest.mark.timeout(300)]

FIELD: dict[str, Any] = {
    "name": "field",
    "workspace": {"x": [0, 20], "y": [0, 20]},
    "time_step_s": 1.0,
    "horizon_steps": 12,
    "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
    "start": {"x": 10, "y": 10},
    "regions": [{"name": "east", "box": [16, 17, 9, 11], "role": "goal"}],
}
GOAL = {"stl_formula": "F[0,12](east)"}


async def test_optimal_flag_asks_for_a_proof_and_the_default_says_it_was_cut(
    settings: Settings,
) -> None:
    from mcp import Client

    from stl_preflight.server.app import build_server

    hurried = settings.replace(plan_improve_s=0.0)
    async with Client(build_server(hurried), mode="2026-07-28") as client:
        quick = await client.call_tool("plan_mission", {"spec": GOAL, "mission": FIELD})
        proven = await client.call_tool(
            "plan_mission", {"spec": GOAL, "mission": FIELD, "optimal": True}
        )
        wrong = await client.call_tool(
            "plan_mission", {"spec": GOAL, "mission": FIELD, "optimal": "yes"}
        )
    fast = quick.structured_content or {}
    assert (
        fast["status"] == "planned" and "improvement budget stopped the solver" in fast["message"]
    )
    best = proven.structured_content or {}
    assert best["status"] == "planned" and best["solver"]["status"] == "optimal"
    assert "not proven optimal" not in best["message"]
    assert wrong.is_error
