"""check_feasibility in wind: "feasible" needs a joint plan with the wind reserve and margins.

Oracles: geometry (a lane narrower than twice the margin has no plan that keeps the margin
from both edges, while calm air plans it), and the stored witness (planned with the reserve,
stored with the real vehicle, verified on the original spec).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from stl_preflight.config import Settings
from stl_preflight.mission import load_mission
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility
from stl_preflight.vehicle.base import FlightPlan

LANE = {"stl_formula": "G[0,10](lane) & F[0,10](goal)", "atomic_predicates": {}}


def lane_field(tracking_error_m: float) -> Mission:
    """A 10 x 10 m field, a lane 0.4 m wide along y = 5 to the goal at x >= 6."""
    return Mission(
        name="lane",
        workspace=Workspace(x=(0, 10), y=(0, 10)),
        time_step_s=1.0,
        horizon_steps=10,
        vehicle=Vehicle(
            model="single_integrator", max_speed=1.0, tracking_error_m=tracking_error_m
        ),
        start=Start(x=2.0, y=5.0),
        regions=(
            Region(name="lane", box=(0, 10, 4.8, 5.2), role="area"),
            Region(name="goal", box=(6, 7, 4, 6), role="goal"),
        ),
    )


@pytest.fixture
def settings(tmp_path: Path) -> Settings:
    return Settings.for_tests(tmp_path).replace(reach_spacing_m=0.25)


def test_a_lane_too_narrow_for_the_margins_is_not_called_feasible(settings: Settings) -> None:
    store = Store(settings.db_path)
    calm = check_feasibility(LANE, lane_field(0.0), level=0, settings=settings, store=store)
    assert calm.verdict == "feasible" and calm.witness_plan_id
    # margin 0.05 + 0.2 from both edges of a 0.4 m lane: no plan keeps it
    r = check_feasibility(LANE, lane_field(0.2), level=0, settings=settings, store=store)
    assert r.verdict == "pieces_feasible" and r.witness_plan_id is None
    assert r.tracking_error_m == 0.2
    assert r.joint is not None and r.joint.status == "unknown"
    assert "exists in calm air" in r.joint.message
    assert "not shown feasible in the wind" in r.joint.message


def test_windy_bundled_mission_is_feasible_with_a_wind_witness(settings: Settings) -> None:
    store = Store(settings.db_path)
    m = load_mission("corridor-windy")
    ex = next(e for e in m.examples if e.name == "correct")
    r = check_feasibility(ex.spec, m, settings=settings, store=store, pictures="none")
    assert r.verdict == "feasible" and r.witness_plan_id and r.disturbance == 0.2
    assert "planned for a disturbance of up to 0.2 m/s^2" in r.summary
    rec = store.get("plan", r.witness_plan_id)
    assert rec["verified"] and rec["mission"]["vehicle"]["max_accel"] == 1.0  # the real vehicle
    assert rec["min_margin"] == pytest.approx(0.15)
    assert rec["robustness"] >= 0.15 - 1e-6
    plan = FlightPlan.from_record(r.witness_plan_id, rec)  # flyable as stored
    assert plan.mission.vehicle.disturbance == 0.2
    assert any("planned for a disturbance" in n for n in rec["solver"]["notes"])


@pytest.mark.slow
def test_joint_conflict_in_wind_is_proven_in_calm_air(settings: Settings) -> None:
    """Pieces feasible alone but not together: the proof is the calm joint check's (wind only
    removes trajectories), never the wind planner's failure."""
    store = Store(settings.db_path)
    m = load_mission("half-plane-windy")
    ex = next(e for e in m.examples if e.name == "g3-on-the-right")
    r = check_feasibility(ex.spec, m, settings=settings, store=store, pictures="none")
    assert r.verdict == "infeasible" and r.witness_plan_id is None
    texts = {s.id: s.text for s in r.subformulas}
    assert sorted(texts[i] for i in r.conflict_ids) == ["F[0,30] g3", "G[0,30] Left"]
    assert r.joint is not None and r.joint.conclusive
    assert "in calm air already, so in any wind" in r.joint.message
