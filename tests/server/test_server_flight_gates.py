"""execute_on_drone through the real client: elicitation, refusals, progress, resources.

The plan is written to the store by hand (a verified double-integrator path on a tiny
map), so these tests exercise the server's wiring and not the planner.
"""

from __future__ import annotations

import json
from typing import Any

import mcp_types as types
import pytest
from mcp.client.session import ClientRequestContext

from stl_preflight.store import Store

pytestmark = [pytest.mark.anyio, pytest.mark.e2e, pytest.mark.timeout(180)]

DT = 0.5
MISSION: dict[str, Any] = {
    "name": "tiny",
    "workspace": {"x": [0, 4], "y": [0, 4]},
    "time_step_s": DT,
    "horizon_steps": 8,
    "vehicle": {
        "model": "double_integrator",
        "max_speed": 1.0,
        "max_accel": 1.0,
        "speed_limit": "per_axis",  # the hand-made plan flies the diagonal at 1 m/s per axis
        "accel_limit": "per_axis",
        "flight_altitude_m": 0.5,
    },
    "start": {"x": 0.5, "y": 0.5},
    "regions": [
        {"name": "g", "box": [2.5, 3.5, 2.5, 3.5], "role": "goal"},
        {"name": "o", "box": [2.5, 4.0, 0.0, 1.0], "role": "obstacle"},
    ],
}


def waypoints() -> list[dict[str, float]]:
    """Zero-order-hold accelerations 1, 1, 0, 0, 0, -1, -1, 0 on both axes: (0.5, 0.5) → (3, 3)."""
    x, v = 0.0, 0.0
    out = [{"t_s": 0.0, "x": 0.5, "y": 0.5, "vx": 0.0, "vy": 0.0}]
    for k, a in enumerate([1, 1, 0, 0, 0, -1, -1, 0]):
        x, v = x + v * DT + 0.5 * a * DT * DT, v + a * DT
        out.append({"t_s": (k + 1) * DT, "x": 0.5 + x, "y": 0.5 + x, "vx": v, "vy": v})
    return out


def put_plan(store: Store, *, verified: bool = True) -> str:
    return store.put(
        "plan",
        {
            "spec": {"stl_formula": "F[0,8] g & G[0,8] !o", "atomic_predicates": {}},
            "mission": MISSION,
            "level": 1,
            "verified": verified,
            "robustness": 0.5 if verified else -0.2,
            "time_step_s": DT,
            "waypoints": waypoints(),
            "solver": {"name": "hand-made"},
        },
    )


def answering(action: str, fly: bool = True) -> Any:
    asked: list[str] = []

    async def callback(
        context: ClientRequestContext, params: types.ElicitRequestParams
    ) -> types.ElicitResult:
        asked.append(params.message)
        return types.ElicitResult(
            action=action, content={"fly": fly} if action == "accept" else None
        )  # type: ignore[arg-type]

    callback.asked = asked  # type: ignore[attr-defined]
    return callback


def text_of(result: types.CallToolResult) -> str:
    return "\n".join(c.text for c in result.content if isinstance(c, types.TextContent))


async def test_server_asks_the_person_before_a_flight_and_flies_on_yes(
    connect: Any, store: Store
) -> None:
    plan_id = put_plan(store)
    yes = answering("accept")
    progress: list[tuple[float, float | None, str | None]] = []

    async def on_progress(p: float, total: float | None, message: str | None) -> None:
        progress.append((p, total, message))

    async with connect(elicitation_callback=yes) as session:
        result = await session.call_tool(
            "execute_on_drone",
            {"plan_id": plan_id, "backend": "sim"},
            progress_callback=on_progress,
        )
        assert not result.is_error, text_of(result)
        report = result.structured_content or {}
        flight = await session.read_resource(f"flight://{report['flight_id']}")
        plan = await session.read_resource(f"plan://{plan_id}")
        status = await session.call_tool("flight_status", {"flight_id": report["flight_id"]})
    assert len(yes.asked) == 1 and plan_id in yes.asked[0]
    assert (
        report["status"] == "completed" and report["satisfied"] is True and report["robustness"] > 0
    )
    assert progress and progress[-1][0] == progress[-1][1]  # the last notification says "done"
    assert json.loads(flight.contents[0].text)["plan_id"] == plan_id  # type: ignore[union-attr]
    assert json.loads(plan.contents[0].text)["verified"] is True  # type: ignore[union-attr]
    assert (
        not status.is_error
        and (status.structured_content or {})["flight_id"] == report["flight_id"]
    )


async def test_server_refuses_a_flight_the_person_declines_and_nothing_moves(
    connect: Any, store: Store
) -> None:
    plan_id = put_plan(store)
    no = answering("decline")
    async with connect(elicitation_callback=no) as session:
        declined = await session.call_tool("execute_on_drone", {"plan_id": plan_id})
    assert declined.is_error and "did not confirm" in text_of(declined)
    assert store.list_ids("flight") == []


async def test_server_refuses_unconfirmed_unknown_and_unverified_plans(
    connect: Any, store: Store
) -> None:
    plan_id = put_plan(store)
    unverified = put_plan(store, verified=False)
    async with connect() as session:  # this client declares no elicitation
        unconfirmed = await session.call_tool("execute_on_drone", {"plan_id": plan_id})
        unknown = await session.call_tool(
            "execute_on_drone", {"plan_id": "p-nope", "confirm": True}
        )
        not_verified = await session.call_tool(
            "execute_on_drone", {"plan_id": unverified, "confirm": True}
        )
        abort_unknown = await session.call_tool("abort_flight", {"flight_id": "f-nope"})
    assert unconfirmed.is_error and "confirm=true" in text_of(unconfirmed)
    assert unknown.is_error and "p-nope" in text_of(unknown)
    assert not_verified.is_error and "not verified" in text_of(not_verified)
    assert abort_unknown.is_error and "f-nope" in text_of(abort_unknown)
    assert store.list_ids("flight") == []
