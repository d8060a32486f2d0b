"""execute_on_drone on the built-in simulator: gates, a flight, disturbance, link loss."""

from __future__ import annotations

import pytest
from vehicle_helpers import MISSION, plan_record, waypoints

from stl_preflight.config import Settings
from stl_preflight.errors import NotFoundError, VehicleError
from stl_preflight.store import Store
from stl_preflight.tools.execute import (
    abort_flight,
    check_flight_gates,
    execute_on_drone,
    flight_status,
)


def test_sim_flight_of_a_verified_plan_satisfies_the_spec(
    plan_id: str, settings: Settings, store: Store
) -> None:
    seen: list[float] = []
    report = execute_on_drone(
        plan_id,
        "sim",
        confirm=True,
        settings=settings,
        store=store,
        progress=lambda p, t, m: seen.append(p),
    )
    assert report.status == "completed", report.message
    assert report.simulated is True
    assert report.complete and report.robustness is not None and report.robustness >= 0
    assert report.satisfied and report.violated_ids == []
    assert (
        report.telemetry.max_tracking_error_m is not None
        and report.telemetry.max_tracking_error_m < 0.05
    )
    assert report.pictures and report.pictures[0].endswith(".png")
    assert seen and seen[-1] == pytest.approx(4.0)
    # telemetry and the report are stored with the flight
    assert len(store.telemetry(report.flight_id)) == report.telemetry.samples > 50
    assert (
        flight_status(report.flight_id, settings=settings, store=store).robustness
        == report.robustness
    )


def test_refusals_move_nothing(plan_id: str, settings: Settings, store: Store) -> None:
    with pytest.raises(VehicleError, match="not confirmed"):
        execute_on_drone(plan_id, "sim", confirm=False, settings=settings, store=store)
    with pytest.raises(NotFoundError, match="no plan"):
        execute_on_drone("p-doesnotexist", "sim", confirm=True, settings=settings, store=store)
    unverified = store.put("plan", plan_record(verified=False))
    with pytest.raises(VehicleError, match="not verified"):
        execute_on_drone(unverified, "sim", confirm=True, settings=settings, store=store)
    assert store.list_ids("flight") == []


def test_geofence_and_speed_gates(settings: Settings, store: Store) -> None:
    wps = waypoints()
    wps[-1] = {**wps[-1], "x": 4.5}  # outside the workspace x in [0, 4]
    outside = store.put("plan", plan_record(wps=wps))
    with pytest.raises(VehicleError, match=r"geofence.*x=4.500"):
        check_flight_gates(outside, "sim", settings=settings, store=store)
    fast = store.put("plan", plan_record(wps=waypoints(accel=[3, -3, 0, 0, 0, 0, 0, 0])))
    with pytest.raises(VehicleError, match="m/s"):
        execute_on_drone(fast, "sim", confirm=True, settings=settings, store=store)
    high = {**MISSION, "vehicle": {**MISSION["vehicle"], "altitude_limits_m": [1.0, 2.0]}}
    low = store.put("plan", plan_record(mission=high))
    with pytest.raises(VehicleError, match="altitude band"):
        check_flight_gates(low, "sim", settings=settings, store=store)
    assert store.list_ids("flight") == []


def test_proposal_summarises_the_flight(plan_id: str, settings: Settings, store: Store) -> None:
    p = check_flight_gates(plan_id, "sim", settings=settings, store=store)
    assert p.duration_s == pytest.approx(4.0) and p.max_speed_mps == pytest.approx(1.0)
    assert "tiny" in p.summary and len(p.checks_passed) == 4  # + the re-verification


def test_strong_wind_violation_names_the_subformula(
    plan_id: str, settings: Settings, store: Store
) -> None:
    report = execute_on_drone(
        plan_id,
        "sim",
        confirm=True,
        disturbance={"wind_mps": [0.0, -2.5], "seed": 3},
        settings=settings.replace(geofence_margin_m=5.0),
        store=store,
    )
    assert report.robustness is not None and report.robustness < 0
    assert report.satisfied is False
    # F[0,8] g is the piece that fails: the wind keeps the vehicle south of the goal
    goal = [v for v in report.violations if "g" in v.text and v.text.startswith("F")]
    assert goal and goal[0].id in report.violated_ids and goal[0].time_s == pytest.approx(4.0)


def test_link_loss_holds_then_lands_and_says_so(
    plan_id: str, settings: Settings, store: Store
) -> None:
    report = execute_on_drone(
        plan_id,
        "sim",
        confirm=True,
        disturbance={"link_loss_at_s": 1.5, "link_loss_s": 60.0},
        settings=settings.replace(sim_time_scale=5.0),
        store=store,
    )
    assert report.status == "aborted"
    text = " | ".join(report.events)
    assert "telemetry stale" in text and "hold" in text and "land" in text
    assert not report.complete


def test_abort_lands_at_once(plan_id: str, settings: Settings, store: Store) -> None:
    report = execute_on_drone(
        plan_id,
        "sim",
        confirm=True,
        wait=False,
        settings=settings.replace(sim_time_scale=2.0),
        store=store,
    )
    assert report.status == "in_progress"
    final = abort_flight(report.flight_id, settings=settings, store=store)
    assert final.status == "aborted"
    assert any("abort requested" in e for e in final.events) and any(
        e == "landed" for e in final.events
    )
