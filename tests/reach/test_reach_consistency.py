"""Self-consistency of the verdicts with the planner (issue 10).

Every conclusive "infeasible" that ``check_feasibility`` gives on the reach suite's cases is
handed to the planner (``tools.planning.plan_mission``), which must find no plan; every
"feasible" verdict comes with a witness plan (the joint check), which the project's monitor
(``stl.robustness``) must accept on the original spec. The planner and the monitor are
independent of the reachability code (a MILP and a robustness evaluator).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from reach_helpers import diagonal, open_field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission, Region
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.stl.robustness import robustness_at
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility
from stl_preflight.tools.planning import plan_mission

WALL = Region(name="wall", box=(3, 5, 0, 10), role="obstacle")
EARLY_WALL = Region(name="wall", box=(3, 5, 0, 10), role="obstacle", active=((0, 10),))


def per_axis() -> Mission:
    return open_field(limit="per_axis")


CASES = [
    pytest.param("norm-too-soon", "infeasible", open_field, "F[0,2] goal", id="norm-too-soon"),
    pytest.param("norm-in-time", "feasible", open_field, "F[0,8] goal", id="norm-in-time"),
    pytest.param("box-too-soon", "infeasible", per_axis, "F[0,2] goal", id="box-too-soon"),
    pytest.param("box-in-time", "feasible", per_axis, "F[0,8] goal", id="box-in-time"),
    pytest.param("lane-too-narrow", "infeasible", per_axis, "(y >= 4 & y <= 6) U[0,2] goal", id="lane-too-narrow"),
    pytest.param("lane-in-time", "feasible", open_field, "(y >= 4 & y <= 6) U[0,8] goal", id="lane-in-time"),
    pytest.param("reach-and-stay-too-soon", "infeasible", per_axis, "F[0,2] G[0,5] goal", id="reach-and-stay-too-soon"),
    pytest.param("invariant-too-soon", "infeasible", per_axis, "G[1,20] (x >= 5.5)", id="invariant-too-soon"),
    pytest.param("wall", "infeasible", lambda: open_field(regions=(WALL,)), "F[0,20] goal", id="wall"),
    pytest.param("early-wall", "infeasible", lambda: open_field(regions=(EARLY_WALL,)), "F[0,9] goal", id="early-wall"),
    pytest.param("early-wall-late", "feasible", lambda: open_field(regions=(EARLY_WALL,)), "F[0,20] goal", id="early-wall-late"),
    pytest.param("diagonal-per-axis", "feasible|marginal", lambda: diagonal("per_axis"), "F[0,10] goal", id="diagonal-per-axis"),
    pytest.param("diagonal-norm", "infeasible", lambda: diagonal("norm"), "F[0,10] goal", id="diagonal-norm"),
    pytest.param("past-the-horizon", "infeasible", lambda: open_field(horizon=3), "F[0,30] goal", id="past-the-horizon"),
]  # fmt: skip


def _replay(plan: dict[str, object], formula: str, mission: Mission) -> float:
    wps = plan["waypoints"]
    assert isinstance(wps, list)
    signals = {k: np.array([w[k] for w in wps], dtype=float) for k in mission.state_vars}
    sp = parse_for_mission({"stl_formula": formula}, mission)
    return robustness_at(
        sp.formula, signals, t=0, time_unit=sp.time_unit, time_step_s=mission.time_step_s,
        horizon_steps=mission.horizon_steps,
    )  # fmt: skip


@pytest.mark.slow
@pytest.mark.parametrize(("name", "expected", "make", "formula"), CASES)
def test_verdicts_agree_with_the_planner_and_the_monitor(
    settings: Settings, name: str, expected: str, make: Callable[[], Mission], formula: str
) -> None:
    mission = make()
    store = Store(settings.db_path)
    s = settings.replace(joint_check=True, reach_spacing_m=0.1)
    report = check_feasibility(
        {"stl_formula": formula}, mission, level=0, settings=s, store=store, pictures="none"
    )
    proven = [p for p in report.subformulas if p.verdict == "infeasible" and p.conclusive]
    if report.verdict == "infeasible":
        assert proven, name
        plan = plan_mission({"stl_formula": formula}, mission, level=0, settings=s, store=store,
                            time_limit_s=20.0, pictures=False)  # fmt: skip
        assert plan.plan_id is None, f"{name}: the planner found {plan.plan_id} ({plan.message})"
    if report.verdict == "feasible":
        assert report.witness_plan_id is not None
        stored = store.get("plan", report.witness_plan_id)
        assert stored["verified"] is True
        assert _replay(stored, formula, mission) >= 0.0
        assert len(stored["waypoints"]) <= mission.horizon_steps + 1
    # the answer each case has by geometry (straight lines, the wall's 2 m, the per-axis
    # diagonal on the boundary), written with the case
    assert report.verdict in expected.split("|"), (name, report.summary)
