"""Frames, the plan reference, the watchdog and the corridor plan from the real planner."""

from __future__ import annotations

import math

import pytest
from vehicle_helpers import plan_record

from stl_preflight.config import Settings
from stl_preflight.store import Store
from stl_preflight.vehicle.base import FlightPlan, Frame, Geofence, TelemetrySample
from stl_preflight.vehicle.watchdog import Watchdog


def test_frames_round_trip_and_ned() -> None:
    f = Frame(origin_enu_m=(1.0, 2.0, 0.0), yaw_deg=90.0)
    p = (3.0, 0.5, 1.0)
    assert all(
        math.isclose(a, b, abs_tol=1e-12) for a, b in zip(f.from_enu(f.to_enu(p)), p, strict=True)
    )
    assert all(
        math.isclose(a, b, abs_tol=1e-12) for a, b in zip(f.from_ned(f.to_ned(p)), p, strict=True)
    )
    n, e, d = Frame().to_ned((3.0, 4.0, 1.0))  # x east, y north, z up
    assert (n, e, d) == (4.0, 3.0, -1.0)


def test_reference_hits_every_waypoint() -> None:
    plan = FlightPlan.from_record("p-x", plan_record())
    for w in plan.waypoints:
        pos, vel = plan.reference(w.t_s)
        assert pos[:2] == pytest.approx((w.x, w.y), abs=1e-9)
        if 0 < w.t_s < plan.duration_s:
            assert vel[:2] == pytest.approx((w.vx, w.vy), abs=1e-9)
    assert plan.start[2] == 0.5  # flight altitude of the 2-D mission


def test_watchdog_escalates_hold_then_land_and_guards_the_fence() -> None:
    wd = Watchdog(
        timeout_s=1.0, hold_s=0.5, fence=Geofence(x=(0, 4), y=(0, 4), z=(0, 1.5)), margin_m=0.3
    )
    wd.arm(0.0)
    assert wd.sample(TelemetrySample(0.5, 0.5, 1, 1, 0.5), 0.5) is None
    assert wd.tick(1.4) is None
    assert wd.tick(1.6) == "hold"
    assert wd.tick(1.9) is None
    assert wd.tick(2.2) == "land"
    assert "stale" in wd.events[0]
    wd2 = Watchdog(
        timeout_s=1.0, hold_s=0.5, fence=Geofence(x=(0, 4), y=(0, 4), z=(0, 1.5)), margin_m=0.3
    )
    assert (
        wd2.sample(TelemetrySample(0.0, 0.0, 4.4, 1, 0.5), 0.0) == "land"
        and "geofence breach" in wd2.events[0]
    )


@pytest.mark.slow
def test_corridor_planned_and_flown_on_sim(settings: Settings, store: Store) -> None:
    planning = pytest.importorskip("stl_preflight.tools.planning")
    from stl_preflight.mission.loader import load_mission
    from stl_preflight.tools.execute import execute_on_drone

    mission = load_mission("corridor")
    spec = next(e.spec for e in mission.examples if e.name == "correct")
    result = planning.plan_mission(spec, "corridor", level=1, settings=settings, store=store)
    report = execute_on_drone(
        result.plan_id,
        "sim",
        confirm=True,
        settings=settings.replace(sim_time_scale=60.0),
        store=store,
    )
    assert report.status == "completed", report.message
    assert report.robustness is not None and report.robustness >= 0 and report.violated_ids == []
