"""Flight-time gates: strict record parsing, norm speed bounds, re-verification on the curve.

Every plan here is built by hand (ZOH-consistent waypoints), so the expected verdicts
come from geometry, not from the planner: the chord of a single-integrator segment that
cuts an obstacle's corner, and a double-integrator parabola whose apex leaves the map.
"""

from __future__ import annotations

import math
from typing import Any

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.store import Store
from stl_preflight.tools.execute import check_flight_gates, execute_on_drone
from stl_preflight.vehicle.base import FlightPlan
from stl_preflight.vehicle.gates import check_path, check_speeds


def mission(model: str = "single_integrator", **vehicle: Any) -> dict[str, Any]:
    return {
        "name": "gates",
        "workspace": {"x": [0, 10], "y": [0, 10]},
        "time_step_s": 2.0,
        "horizon_steps": 2,
        "vehicle": {"model": model, "max_speed": 2.0, "max_accel": 2.0, **vehicle},
        "start": {"x": 3, "y": 4.5},
        "regions": [
            {"name": "o", "box": [4, 6, 4, 6], "role": "obstacle"},
            {"name": "g", "box": [5, 6, 6.5, 7.5], "role": "goal"},
        ],
    }


SPEC = {"stl_formula": "F[0,2] g", "atomic_predicates": {}}


def single_wps(points: list[tuple[float, float]], dt: float = 2.0) -> list[dict[str, float]]:
    """Single-integrator waypoints: vx, vy = the velocity of the segment that starts there."""
    out = []
    for k, (x, y) in enumerate(points):
        nxt = points[k + 1] if k + 1 < len(points) else (x, y)
        out.append(
            {"t_s": k * dt, "x": x, "y": y, "vx": (nxt[0] - x) / dt, "vy": (nxt[1] - y) / dt}
        )
    return out


# the chord (3, 4.5) -> (5.5, 7) cuts the corner of o = [4,6]x[4,6]: depth 0.25 at x = 4.25
CORNER = single_wps([(3.0, 4.5), (5.5, 7.0), (5.5, 7.0)])


def record(m: dict[str, Any], wps: list[dict[str, float]], **over: Any) -> dict[str, Any]:
    return {
        "spec": SPEC,
        "mission": m,
        "level": 1,
        "verified": True,
        "robustness": 0.5,
        "time_step_s": 2.0,
        "waypoints": wps,
        **over,
    }


def test_a_path_that_cuts_an_obstacle_corner_between_waypoints_does_not_fly(
    settings: Settings, store: Store
) -> None:
    plan_id = store.put("plan", record(mission(), CORNER))
    with pytest.raises(VehicleError, match=r"enters obstacle 'o' \(robustness -0\.25 m\)"):
        execute_on_drone(plan_id, "sim", confirm=True, settings=settings, store=store)
    assert store.list_ids("flight") == []
    # the same path with the obstacle switched off passes every gate
    off = mission()
    off["regions"][0]["active"] = []
    ok = check_flight_gates(
        store.put("plan", record(off, CORNER)), "sim", settings=settings, store=store
    )
    assert any("re-verified" in c for c in ok.checks_passed)


def test_a_parabola_leaving_the_map_between_waypoints_does_not_fly() -> None:
    # x(τ) = 9.5 + 2τ - τ² on the first 2 s: samples at 9.5, apex 10.5 → 0.5 m outside
    m = mission("double_integrator")
    m["start"] = {"x": 9.5, "y": 5, "vx": 2.0}
    wps = [
        {"t_s": 0.0, "x": 9.5, "y": 5.0, "vx": 2.0, "vy": 0.0},
        {"t_s": 2.0, "x": 9.5, "y": 5.0, "vx": -2.0, "vy": 0.0},
        {"t_s": 4.0, "x": 7.5, "y": 5.0, "vx": 0.0, "vy": 0.0},
    ]
    rec = record(m, wps, spec={"stl_formula": "G[0,2] x >= 0", "atomic_predicates": {}})
    plan = FlightPlan.from_record("p-arc", rec)
    check_speeds(plan, "sim")  # within the norm bounds: not the reason
    with pytest.raises(VehicleError, match=r"leaves the workspace \(robustness -0\.5 m\)"):
        check_path(plan)


def test_a_stored_spec_that_the_path_violates_is_refused() -> None:
    # the record claims robustness 0.5, but the path never reaches g
    wps = single_wps([(3.0, 4.5), (3.0, 3.0), (3.0, 3.0)])
    with pytest.raises(VehicleError, match=r"robustness -2.* on its spec"):
        check_path(FlightPlan.from_record("p-lie", record(mission(), wps)))


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        ({"verified": "false"}, "not verified"),
        ({"verified": 1}, "not verified"),
        ({"waypoints": [{**CORNER[0]}, {**CORNER[1], "t_s": 0.0}, CORNER[2]]}, "strictly increase"),
        ({"waypoints": [CORNER[0], {**CORNER[1], "t_s": 5.0}, CORNER[2]]}, "strictly increase"),
        ({"waypoints": [CORNER[0], {**CORNER[1], "vx": math.nan}, CORNER[2]]}, "not a finite"),
        ({"waypoints": [CORNER[0], {**CORNER[1], "x": "5.5"}, CORNER[2]]}, "not a number"),
        ({"waypoints": [CORNER[0], {**CORNER[1], "y": True}, CORNER[2]]}, "not a number"),
        ({"waypoints": [CORNER[0], {**CORNER[1], "x": math.inf}, CORNER[2]]}, "not a finite"),
    ],
)
def test_odd_records_are_refused_before_anything_moves(
    edit: dict[str, Any], message: str, settings: Settings, store: Store
) -> None:
    off = mission()
    off["regions"][0]["active"] = []
    plan_id = store.put("plan", {**record(off, CORNER), **edit})
    with pytest.raises(VehicleError, match=message):
        execute_on_drone(plan_id, "sim", confirm=True, settings=settings, store=store)
    assert store.list_ids("flight") == []


def test_a_plan_that_runs_past_the_horizon_does_not_fly() -> None:
    # the mission's flight ends at step 2 (4 s); one more waypoint at 6 s is past it
    off = mission()
    off["regions"][0]["active"] = []
    wps = [*CORNER, {**CORNER[-1], "t_s": 6.0}]
    with pytest.raises(VehicleError, match=r"runs for 6 s, past the end of the flight at step 2"):
        check_path(FlightPlan.from_record("p-long", record(off, wps)))


def test_waypoints_that_are_not_a_path_of_the_vehicle_are_refused() -> None:
    # position jumps 1 m further than the stored velocity allows
    wps = [dict(w) for w in CORNER]
    wps[1]["x"] += 1.0
    off = mission()
    off["regions"][0]["active"] = []
    with pytest.raises(VehicleError, match="not a single_integrator path"):
        check_path(FlightPlan.from_record("p-jump", record(off, wps)))


def test_speed_bound_is_the_horizontal_norm_unless_per_axis() -> None:
    # 1.2 m/s on each axis: 1.70 m/s along the diagonal
    wps = single_wps([(1.0, 1.0), (3.4, 3.4), (3.4, 3.4)])
    norm = FlightPlan.from_record("p-n", record(mission(max_speed=1.5), wps))
    with pytest.raises(VehicleError, match=r"horizontal speed of 1\.697 m/s.*1\.5 m/s"):
        check_speeds(norm, "sim")
    per_axis = FlightPlan.from_record(
        "p-a", record(mission(max_speed=1.5, speed_limit="per_axis"), wps)
    )
    check_speeds(per_axis, "sim")
    # the backend's hard limit is a norm too (Crazyflie: 2 m/s)
    fast = single_wps([(1.0, 1.0), (4.2, 4.2), (4.2, 4.2)])  # 1.6 m/s per axis, 2.26 norm
    plan = FlightPlan.from_record(
        "p-cf", record(mission(max_speed=3.0, speed_limit="per_axis"), fast)
    )
    with pytest.raises(VehicleError, match="crazyflie backend"):
        check_speeds(plan, "crazyflie")


def test_acceleration_bound_is_the_norm_by_default() -> None:
    # per-axis accelerations of 1.5 m/s² on both axes: 2.12 m/s² in norm, above 2
    m = mission("double_integrator", max_speed=5.0)
    m["start"] = {"x": 1, "y": 1}
    wps = [
        {"t_s": 0.0, "x": 1.0, "y": 1.0, "vx": 0.0, "vy": 0.0},
        {"t_s": 2.0, "x": 4.0, "y": 4.0, "vx": 3.0, "vy": 3.0},
    ]
    with pytest.raises(VehicleError, match=r"accelerates at 2\.121"):
        check_speeds(FlightPlan.from_record("p-acc", record(m, wps)), "sim")
    m["vehicle"]["accel_limit"] = "per_axis"
    check_speeds(FlightPlan.from_record("p-acc2", record(m, wps)), "sim")


def test_gate_reverification_reproduces_the_planners_verdict(
    settings: Settings, store: Store
) -> None:
    # a convex map and a single integrator: the planner's plan is safe between samples,
    # and the gate, reading the stored record, must find the planner's own numbers
    from stl_preflight.tools.planning import plan_mission

    m = {
        "name": "open",
        "workspace": {"x": [0, 10], "y": [0, 10]},
        "time_step_s": 1.0,
        "horizon_steps": 10,
        "vehicle": {"model": "single_integrator", "max_speed": 1.0},
        "start": {"x": 1, "y": 1},
        "regions": [{"name": "g", "box": [6, 7, 5, 6], "role": "goal"}],
    }
    spec = {"stl_formula": "F[0,10] g & G[0,10] (y <= 8)", "atomic_predicates": {}}
    result = plan_mission(
        spec, m, settings=settings, store=store, substeps=2, pictures=False, time_limit_s=20
    )
    assert result.status == "planned" and result.plan_id, result.message
    rec = store.get("plan", result.plan_id)
    plan = FlightPlan.from_record(result.plan_id, rec)
    assert "re-verified" in check_path(plan)
    from stl_preflight.mission.pathcheck import check_path as path_check
    from stl_preflight.mission.resolve import parse_for_mission

    parsed = parse_for_mission(spec, plan.mission)
    again = path_check(parsed.formula, parsed.time_unit, plan.mission, plan.path())
    assert again.robustness == pytest.approx(rec["robustness"], abs=1e-9)
    assert again.map_robustness == pytest.approx(rec["map_robustness"], abs=1e-9)
