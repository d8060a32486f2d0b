"""stlpy's benchmark scenarios as our missions; stlpy (+ Gurobi where licensed) as oracle."""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.problem import build_problem
from stl_preflight.plan.solve import solve_model
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))  # bench/_support
from _support import scenarios

stlpy = pytest.importorskip("stlpy")
from _support.stlpy_bridge import stlpy_micp, stlpy_robustness  # noqa: E402

BENCH = {
    "reach-avoid": "ReachAvoid",
    "either-or": "EitherOr",
    "narrow-passage": "NarrowPassage",
    "multitarget": "RandomMultitarget",
    "door-puzzle": "DoorPuzzle",
    "stepping-stones": "SteppingStones",
}


def _stlpy_spec(sc: scenarios.Scenario):
    import stlpy.benchmarks as bm

    args = {k: v for k, v in sc.stlpy_args.items() if k != "start"}
    return getattr(bm, BENCH[sc.name])(**args).GetSpecification()


@pytest.mark.slow
@pytest.mark.parametrize("sc", scenarios.all_scenarios(), ids=lambda s: s.name)
def test_scenario_plan_accepted_by_both_monitors(
    sc: scenarios.Scenario, settings: Settings, store: Store
) -> None:
    result = plan_mission(
        sc.spec,
        sc.mission,
        level=1,
        objective="max_robustness",
        solver="highs",
        settings=settings,
        store=store,
        time_limit_s=60,
        pictures=False,
    )
    if sc.name == "stepping-stones" and not _stones_connect(sc):
        # stlpy judges "on a stone" at the samples only; the vehicle flies between them,
        # and no chain of touching stones leads from the start stone to the last one
        assert result.status in ("no_plan", "infeasible") and not result.waypoints
        return
    assert result.status == "planned" and result.plan_id
    assert (
        result.robustness is not None and result.robustness >= settings.min_robustness_margin - 1e-6
    )
    wps = result.waypoints
    y6 = np.array([[getattr(w, k) or 0.0 for w in wps] for k in ("x", "y", "vx", "vy", "ax", "ay")])
    # stlpy's own specification object of the scenario, evaluated on our trajectory
    rho_stlpy = float(np.ravel(_stlpy_spec(sc).robustness(y6, 0))[0])
    assert rho_stlpy >= 0.0
    parsed = parse_for_mission(sc.spec, sc.mission)
    sig = {k: y6[i] for i, k in enumerate(("x", "y", "vx", "vy"))}
    assert stlpy_robustness(parsed.formula, sig, horizon_steps=sc.horizon) >= 0.0


def _stones_connect(sc: scenarios.Scenario) -> bool:
    """The start stone and the target stone are joined by a chain of touching stones."""
    boxes = [r.box for r in sc.mission.regions]
    assert all(b is not None for b in boxes)

    def touch(p: Sequence[float], q: Sequence[float]) -> bool:
        return p[0] <= q[1] and q[0] <= p[1] and p[2] <= q[3] and q[2] <= p[3]

    seen, todo = {0}, [0]
    while todo:
        i = todo.pop()
        for j, b in enumerate(boxes):
            if j not in seen and touch(boxes[i], b):
                seen.add(j)
                todo.append(j)
    return len(boxes) - 1 in seen


def _gurobi_or_skip():
    gp = pytest.importorskip("gurobipy")
    return gp


@pytest.mark.parametrize(
    "make", [scenarios.reach_avoid, scenarios.multitarget], ids=["reach-avoid", "multitarget"]
)
def test_same_optimum_as_stlpy_gurobi(make, settings: Settings) -> None:
    gp = _gurobi_or_skip()
    sc = make()
    parsed = parse_for_mission(sc.spec, sc.mission)
    prob = build_problem(
        [("s", parsed.formula)], sc.mission, objective="max_robustness", margin=0.05
    )
    ours = solve_model(prob.model, solver="highs", time_limit_s=60, mip_gap=1e-6, threads=0)
    x0 = prob.states(prob.model.col_lo)[0]
    solver = stlpy_micp(parsed.formula, prob, x0, horizon_steps=sc.horizon)
    try:
        solver.model.optimize()
    except gp.GurobiError as exc:
        pytest.skip(f"gurobi licence refuses the model: {exc}")
    assert solver.model.Status == gp.GRB.OPTIMAL and ours.outcome.status == "optimal"
    assert -ours.outcome.objective == pytest.approx(
        float(solver.rho.X[0]), abs=2e-4
    )  # bisection tolerance


def test_same_infeasibility_as_stlpy_gurobi() -> None:
    gp = _gurobi_or_skip()
    sc = scenarios.reach_avoid(t=8)  # the goal is ~9 m away: too far for 8 s
    parsed = parse_for_mission(sc.spec, sc.mission)
    prob = build_problem(
        [("s", parsed.formula)], sc.mission, objective="max_robustness", margin=0.05
    )
    ours = solve_model(prob.model, solver="highs", time_limit_s=60, mip_gap=1e-4, threads=0)
    solver = stlpy_micp(
        parsed.formula, prob, prob.states(prob.model.col_lo)[0], horizon_steps=sc.horizon
    )
    try:
        solver.model.optimize()
    except gp.GurobiError as exc:
        pytest.skip(f"gurobi licence refuses the model: {exc}")
    assert ours.outcome.status == "infeasible"
    assert solver.model.Status in (gp.GRB.INFEASIBLE, gp.GRB.INF_OR_UNBD)
