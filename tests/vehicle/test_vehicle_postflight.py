"""Post-flight check at telemetry rate, cross-checked against the plan's own verdict; sim bounds.

A plan is flown on the simulator *without* the gates (the backend driven directly), so a
plan that the gates would refuse can be flown on purpose: the monitor's verdict on the
plan's curve and its verdict on the flown telemetry must agree (same IDs, robustness
within the tracking error, since every predicate here has unit normals and is therefore
1-Lipschitz in position).
"""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import pytest
from test_vehicle_gates import CORNER, SPEC, mission, record, single_wps

from stl_preflight.mission.pathcheck import check_path
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.stl.continuous import Trajectory
from stl_preflight.stl.decompose import decompose
from stl_preflight.vehicle.base import FlightPlan, TelemetrySample
from stl_preflight.vehicle.postflight import check_flight, flown_path, planned_curve
from stl_preflight.vehicle.sim import SimBackend


def fly(plan: FlightPlan) -> tuple[list[TelemetrySample], float]:
    sim = SimBackend(time_scale=100.0)
    try:
        sim.connect(1.0)
        sim.preflight(plan, min_battery_fraction=0.0, start_tolerance_m=1.0)
        sim.arm()
        sim.takeoff(plan.mission.vehicle.flight_altitude_m, 10.0)
        t0 = sim.start_path(plan)
        deadline = time.monotonic() + 20
        while not sim.path_done() and time.monotonic() < deadline:
            time.sleep(0.005)
        time.sleep(0.05)
        return sim.poll(), t0
    finally:
        sim.close()


def test_corner_cut_between_waypoints_is_seen_in_the_plan_and_in_the_flight() -> None:
    plan = FlightPlan.from_record("p-corner", record(mission(), CORNER))
    planned = check_path(
        parse_for_mission(SPEC, plan.mission).formula, "step", plan.mission, plan.path()
    )
    assert planned.map_values["o"] == pytest.approx(-0.25)  # the analytic depth
    samples, t0 = fly(plan)
    result = check_flight(plan, samples, t0)
    # the flown path is read at telemetry rate: the corner is crossed at t = 1 s, between
    # mission steps 0 and 1 (t = 0 s and 2 s), where a check at the steps saw nothing
    ids = [v.id for v in result.violations]
    assert ids == ["map:o"] and result.violations[0].time_s == 0.0
    err = result.summary.max_tracking_error_m
    assert err is not None and err < 0.1
    flown_depth = result.violations[0].robustness
    assert abs(flown_depth - planned.map_values["o"]) <= err + 0.01
    # and the spec itself (F[0,2] g) agrees within the tracking error
    assert result.robustness is not None and planned.robustness >= 0 and result.robustness >= 0
    assert abs(result.robustness - planned.robustness) <= err + 0.01
    assert result.complete
    # the spec holds, the map does not: the flight is not "satisfied" (the demo once
    # reported satisfied=True beside violated_ids=[map:workspace])
    assert result.satisfied is False


def _samples_along(points: list[tuple[float, float, float]]) -> list[TelemetrySample]:
    return [TelemetrySample(host_time_s=t, vehicle_time_s=t, x=x, y=y, z=0.5) for t, x, y in points]


def test_a_path_along_the_workspace_edge_is_inside_it() -> None:
    """Flying exactly on the boundary (rounding puts it 1e-17 m outside) breaks nothing: the
    workspace is closed, and the planner and the gates accept within ACCEPT_TOL too. A path
    1 cm outside is a violation, and the flight is then not satisfied."""
    m = mission()
    m["regions"] = [{"name": "g", "box": [5, 6, 0.25, 1], "role": "goal"}]
    m["start"] = {"x": 3.0, "y": 0.0}
    wps = single_wps([(3.0, 0.0), (5.5, 0.0), (5.5, 0.5)])
    plan = FlightPlan.from_record("p-edge", record(m, wps))
    times = np.linspace(0.0, 4.0, 81)
    xs = np.minimum(3.0 + 1.25 * times, 5.5)

    def flown(edge_y: float) -> list[TelemetrySample]:
        ys = np.where(times <= 2.0, edge_y, 0.25 * (times - 2.0))
        return _samples_along(list(zip(times, xs, ys, strict=True)))

    ok = check_flight(plan, flown(-1e-17), 0.0)
    assert ok.robustness is not None and ok.robustness == pytest.approx(0.25)
    assert ok.violations == () and ok.satisfied is True
    bad = check_flight(plan, flown(-0.01), 0.0)
    assert [v.id for v in bad.violations] == ["map:workspace"]
    assert bad.violations[0].robustness == pytest.approx(-0.01)
    assert bad.robustness == pytest.approx(0.25)  # F[0,2] g still holds
    assert bad.satisfied is False


def test_violation_ids_are_the_decomposition_ids_of_the_plan_level() -> None:
    # the path never reaches g: the flight violates exactly the piece F[0,2] g
    m = mission()
    m["regions"][0]["active"] = []
    wps = [dict(w) for w in CORNER]
    for w in wps:
        w["y"] = w["y"] - 3.0
    plan = FlightPlan.from_record("p-miss", record(m, wps))
    samples, t0 = fly(plan)
    result = check_flight(plan, samples, t0)
    spec = parse_for_mission(SPEC, plan.mission)
    dec = decompose(spec, plan.level)
    failing = [
        s.id
        for s in dec.subformulas
        if check_path(s.formula, "step", plan.mission, plan.path()).robustness < 0
    ]
    assert [v.id for v in result.violations] == failing == [dec.subformulas[0].id]
    assert result.violations[0].time_s == pytest.approx(4.0)  # the deadline of F[0,2]


def test_flown_path_starts_at_the_path_start_and_ends_at_its_planned_end() -> None:
    plan = FlightPlan.from_record("p-c", record(mission(), CORNER))
    samples = [
        TelemetrySample(host_time_s=0, vehicle_time_s=9.9 + 0.1 * k, x=3 + 0.01 * k, y=4.5, z=1)
        for k in range(60)
    ]
    traj = flown_path(plan, samples, t0=10.0)
    assert traj is not None
    assert traj.times[0] == 0.0 and traj.end_s == pytest.approx(plan.duration_s)
    assert traj.knots["x"][0] == pytest.approx(3.01)  # interpolated at t0
    assert np.all(np.diff(traj.times) > 0)


def test_planned_curve_is_the_flown_reference_not_the_chords() -> None:
    m = mission("double_integrator")
    m["start"] = {"x": 9.5, "y": 5, "vx": 2.0}
    wps = [
        {"t_s": 0.0, "x": 9.5, "y": 5.0, "vx": 2.0, "vy": 0.0},
        {"t_s": 2.0, "x": 9.5, "y": 5.0, "vx": -2.0, "vy": 0.0},
    ]
    plan = FlightPlan.from_record("p-arc", record(m, wps))
    xs, _ = planned_curve(plan)
    assert xs.max() == pytest.approx(10.5, abs=1e-3)  # the apex; the chord stays at 9.5


def _fly_reference(shape: str) -> float:
    """Top horizontal speed the simulator flies when the reference asks for 1.2 m/s per axis."""
    m: dict[str, Any] = mission(max_speed=1.0, speed_limit=shape)
    wps = [
        {"t_s": 0.0, "x": 1.0, "y": 1.0, "vx": 1.2, "vy": 1.2},
        {"t_s": 4.0, "x": 5.8, "y": 5.8, "vx": 0.0, "vy": 0.0},
    ]
    plan = FlightPlan.from_record("p-fast", record(m, wps))
    samples, _ = fly(plan)
    return max(math.hypot(s.vx, s.vy) for s in samples)


def test_simulator_enforces_the_mission_speed_bound_as_a_norm() -> None:
    assert _fly_reference("norm") <= 1.0 + 1e-9
    assert _fly_reference("per_axis") == pytest.approx(math.sqrt(2.0), abs=1e-6)


@pytest.mark.parametrize("unit", ["step", "s"])
def test_first_failure_names_the_step_interval_of_the_cut(unit: str) -> None:
    from stl_preflight.stl.ast import Not
    from stl_preflight.vehicle.postflight import first_failure

    # clear on [0, 2] s (x = 3 < 4), then the chord (3, 4.5) -> (5.5, 7) cuts o's corner
    traj = Trajectory.zoh(
        [0.0, 2.0, 4.0], {"x": [3, 3, 5.5], "y": [3, 4.5, 7]}, double=False, step_s=2.0
    )
    spec = parse_for_mission(
        {"stl_formula": "G[0,4] !o" if unit == "s" else "G[0,2] !o", "time_unit": unit},
        FlightPlan.from_record("p", record(mission(), CORNER)).mission,
    )
    body = spec.formula.arg  # type: ignore[union-attr]
    assert isinstance(body, Not)
    assert first_failure(body, traj, 0, 2, time_unit=unit) == 1
    assert first_failure(body, traj, 0, 1, time_unit=unit) is None  # only step 1's sample
