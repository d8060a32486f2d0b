"""The check → plan → fly loop through the real MCP client (stdio, console script)."""

from __future__ import annotations

import json
from typing import Any

import mcp_types as types
import pytest

pytestmark = [pytest.mark.anyio, pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(600)]

SCHOOL_BUS_CORRECT = {
    "stl_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[0,60](g3) & F[60,60](start)",
    "atomic_predicates": {},
}
CORRIDOR_REACH = {"stl_formula": "G[0,30](r1 | r2) & F[0,30](g1)", "atomic_predicates": {}}


def text_of(result: types.CallToolResult) -> str:
    return "\n".join(c.text for c in result.content if isinstance(c, types.TextContent))


async def test_server_check_names_the_infeasible_piece_with_a_picture_and_progress(
    connect: Any,
) -> None:
    progress: list[float] = []

    async def on_progress(p: float, total: float | None, message: str | None) -> None:
        progress.append(p)

    async with connect() as session:
        result = await session.call_tool(
            "check_feasibility",
            {"spec": SCHOOL_BUS_CORRECT, "mission": "school-bus"},
            read_timeout_seconds=500,
            progress_callback=on_progress,
        )
        assert not result.is_error, text_of(result)
        report = result.structured_content or {}
        stored = await session.read_resource(f"report://{report['report_id']}")
    assert report["verdict"] == "infeasible" and report["infeasible_ids"] == ["s7"]
    piece = next(p for p in report["subformulas"] if p["id"] == "s7")
    assert (
        piece["text"] == "F[0,60] g3"
        and "school" in piece["sentence"]
        and "o2" in piece["sentence"]
    )
    images = [c for c in result.content if isinstance(c, types.ImageContent)]
    assert len(images) == len(report["pictures"]) >= 1
    assert progress, "check_feasibility reported no progress"
    assert json.loads(stored.contents[0].text)["infeasible_ids"] == ["s7"]  # type: ignore[union-attr]


async def test_server_plans_and_flies_a_feasible_spec(connect: Any) -> None:
    async with connect() as session:
        plan = await session.call_tool(
            "plan_mission",
            {"spec": CORRIDOR_REACH, "mission": "corridor", "time_limit_s": 60},
            read_timeout_seconds=300,
        )
        assert not plan.is_error, text_of(plan)
        planned = plan.structured_content or {}
        assert planned["status"] == "planned" and planned["plan_id"] and planned["robustness"] >= 0
        flight = await session.call_tool(
            "execute_on_drone",
            {"plan_id": planned["plan_id"], "confirm": True},
            read_timeout_seconds=300,
        )
    assert not flight.is_error, text_of(flight)
    flown = flight.structured_content or {}
    assert (
        flown["status"] == "completed"
        and flown["satisfied"] is True
        and flown["violated_ids"] == []
    )
    assert any(isinstance(c, types.ImageContent) for c in plan.content)
