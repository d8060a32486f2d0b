"""check_feasibility's joint check: what the per-piece BRTs cannot see (the paper's footnote).

When every piece is feasible on its own, the planner plans them together: a plan that the
monitor accepts on the original spec makes the verdict ``feasible`` (with the plan as
witness); a proven conflict makes it ``infeasible`` with the minimal set of IDs — but only
when that conflict speaks for the original spec (exact pieces, or confirmed on the exact
level-0 decomposition).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.stl.robustness import robustness_at
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility


def _example(mission: Mission, name: str) -> dict[str, object]:
    return next(e.spec for e in mission.examples if e.name == name)


def _replay(plan: dict[str, object], spec: dict[str, object], mission: Mission) -> float:
    """Robustness of a stored plan's waypoints on the original spec (our monitor)."""
    wps = plan["waypoints"]
    assert isinstance(wps, list)
    signals = {k: np.array([w[k] for w in wps], dtype=float) for k in mission.state_vars}
    sp = parse_for_mission(spec, mission)
    return robustness_at(
        sp.formula,
        signals,
        t=0,
        time_unit=sp.time_unit,
        time_step_s=mission.time_step_s,
        horizon_steps=mission.horizon_steps,
    )


@pytest.mark.slow
def test_pieces_feasible_alone_but_not_together_is_infeasible_with_minimal_ids(
    settings: Settings, store: Store
) -> None:
    mission = load_mission("half-plane")
    report = check_feasibility(
        _example(mission, "g3-on-the-right"),
        mission,
        # minimality is proven by re-solves within the joint budget; on a busy machine the
        # default 20 s ran out (an honest "may not be minimal"): the test is about the proof
        settings=settings.replace(joint_time_limit_s=120.0),
        store=store,
        pictures="none",
    )
    assert all(s.verdict == "feasible" for s in report.subformulas)
    assert report.verdict == "infeasible"
    texts = {s.id: s.text for s in report.subformulas}
    assert sorted(texts[i] for i in report.conflict_ids) == ["F[0,30] g3", "G[0,30] Left"]
    assert report.infeasible_ids == report.conflict_ids
    assert report.joint is not None and report.joint.conclusive and report.joint.minimal
    assert report.witness_plan_id is None


def test_feasible_spec_gets_a_verified_witness_plan(settings: Settings, store: Store) -> None:
    mission = load_mission("corridor")
    spec = _example(mission, "correct")
    report = check_feasibility(spec, mission, settings=settings, store=store, pictures="none")
    assert report.verdict == "feasible"
    assert report.witness_plan_id is not None
    plan = store.get("plan", report.witness_plan_id)
    assert plan["verified"] is True
    assert _replay(plan, spec, mission) >= 0.0


def test_conflict_from_a_conservative_split_is_rechecked_on_the_original(
    settings: Settings, store: Store
) -> None:
    # !a U b splits (level 1) into G !a & F b, which conflicts with F[0,10] a; the original
    # only asks to avoid a until b is reached, which is easy: b is on the way to a.
    mission = Mission(
        name="detour",
        workspace=Workspace(x=(0, 10), y=(0, 10)),
        time_step_s=1.0,
        horizon_steps=20,
        vehicle=Vehicle(model="single_integrator", max_speed=1.0),
        start=Start(x=1.0, y=1.0),
        regions=(
            Region(name="b", box=(2.5, 3.5, 0.5, 1.5), role="goal"),
            Region(name="a", box=(5.0, 6.0, 0.5, 1.5), role="goal"),
        ),
    )
    spec = {"stl_formula": "F[0,10] a & ((!a) U[0,20] b)"}
    report = check_feasibility(
        spec, mission, level=1, settings=settings, store=store, pictures="none"
    )
    assert report.joint is not None
    assert report.joint.level == 1
    assert report.joint.exact_recheck is not None
    assert report.joint.exact_recheck.status == "feasible"
    assert report.verdict == "feasible"
    assert report.infeasible_ids == []
    assert report.witness_plan_id is not None
    assert _replay(store.get("plan", report.witness_plan_id), spec, mission) >= 0.0
    # a level-1 report quotes only its own IDs: the level-0 re-check (whose s1, s2 mean other
    # formulas) is reported by formula texts
    recheck = report.model_dump(mode="json")["joint"]["exact_recheck"]
    assert "conflict_ids" not in recheck and not re.search(r"\bs\d+\b", recheck["message"])
    own = {p.id for p in report.subformulas}
    quoted = set(re.findall(r"\bs\d+\b", report.summary + str(report.joint.message)))
    assert quoted <= own
    assert not re.search(
        r"\bs\d+\b", str(report.joint.message).split("original spec is feasible")[1]
    )
