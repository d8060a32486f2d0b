"""plan/guide.py: a first plan from a 2-D guide path, never more than a checked candidate.

Oracles: the speed profile's closed form (a trapezoid ``L/v + v/a``), the full model's
own row and bound residual (:meth:`MilpModel.residual`) for every point the guide gives,
the continuous-path monitor (``verify``) on every plan, and the planner without the guide
(same verdict, robustness no better than the guide's). A guide that is wrong (rows that
cut off every plan, a solver that returns a point outside the model) gives ``None``.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.pathcheck import ACCEPT_TOL
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan import guide as guide_mod
from stl_preflight.plan.guide import guide_start, layout, timed
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.planner import plan_pieces, solver_stats
from stl_preflight.plan.problem import build_problem
from stl_preflight.plan.solve import probe_level, solve_model

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))  # bench/_support
from _support import scenarios

KW: dict[str, Any] = {"solver": "highs", "time_limit_s": 30.0, "mip_gap": 1e-4, "threads": 0}


def _setup(
    sc: scenarios.Scenario, objective: str = "max_robustness", substeps: int = 1
) -> tuple[Any, Any, Any]:
    parsed = parse_for_mission(sc.spec, sc.mission)
    prob = build_problem(
        [("s", parsed.formula)],
        sc.mission,
        objective=objective,
        margin=0.05,
        steps=sc.horizon,
        substeps=substeps,
    )
    return parsed, prob, sc.mission


def _start(parsed: Any, prob: Any, mission: Any, limit: float = 5.0) -> Any:
    return guide_start(
        prob,
        parsed.formula,
        mission,
        time_unit=parsed.time_unit,
        mip_gap=1e-4,
        time_limit_s=limit,
        threads=0,  # as KW: HiGHS refuses a thread count other than its scheduler's
    )


def _plan(sc: scenarios.Scenario, objective: str, guide: bool) -> Any:
    parsed = parse_for_mission(sc.spec, sc.mission)
    return plan_pieces(
        [("s", parsed.formula)],
        sc.mission,
        check=parsed.formula,
        time_unit=parsed.time_unit,
        objective=objective,
        margin=0.05,
        guide=guide,
        **KW,
    )


def test_timed_flies_each_leg_along_its_trapezoid() -> None:
    # L = 4, v = 1, a = 0.5: 2 s up (1 m), 2 s cruise, 2 s down: L/v + v/a = 6 s
    got = timed([(0.0, 0.0), (4.0, 0.0)], 8, 1.0, 1.0, 0.5)
    assert got is not None
    pts, arrive = got
    assert arrive == 6
    assert pts[:, 0] == pytest.approx([0, 0.25, 1, 2, 3, 3.75, 4, 4, 4])
    assert np.all(pts[:, 1] == 0)
    assert timed([(0.0, 0.0), (4.0, 0.0)], 5, 1.0, 1.0, 0.5) is None  # does not fit
    # a short leg is a triangle: 2·sqrt(L/a) = 2 s for L = 0.5
    short = timed([(0.0, 0.0), (0.0, 0.5)], 3, 1.0, 1.0, 0.5)
    assert short is not None and short[1] == 2
    assert short[0][:, 1] == pytest.approx([0, 0.25, 0.5, 0.5])


def test_layout_reads_narrow_passage() -> None:
    sc = scenarios.narrow_passage()
    parsed = parse_for_mission(sc.spec, sc.mission)
    lay = layout(parsed.formula, sc.mission, parsed.time_unit)
    assert lay is not None
    assert len(lay.obstacles) == 4 and len(lay.targets) == 2
    assert lay.window == (0, sc.horizon)


@pytest.mark.parametrize(
    "formula",
    [
        "G[0,15](s1 | s2) & F[0,15](s2)",  # stepping-stones: stay on, not avoid
        "G[2,15](!s1) & F[0,15](s2)",  # avoidance that does not hold from the start
        "(!s1 U[0,15] s2)",  # until
        "F[0,15](s2) & F[0,15](s3)",  # two reach tasks
    ],
)
def test_shapes_the_guide_does_not_read_give_none(formula: str) -> None:
    sc = scenarios.stepping_stones()
    spec = {**sc.spec, "stl_formula": formula}
    parsed = parse_for_mission(spec, sc.mission)
    assert layout(parsed.formula, sc.mission, parsed.time_unit) is None
    prob = build_problem(
        [("s", parsed.formula)], sc.mission, objective="max_robustness", margin=0.05
    )
    assert _start(parsed, prob, sc.mission) is None


@pytest.mark.parametrize(("role", "substeps"), [("area", 1), ("obstacle", 2)])
def test_narrow_passage_guide_is_a_feasible_point_at_the_bound(role: str, substeps: int) -> None:
    # "obstacle": map hazards (avoided between samples too); substeps 2: a finer grid
    parsed, prob, mission = _setup(scenarios.narrow_passage(obstacle_role=role), substeps=substeps)
    x = _start(parsed, prob, mission)
    assert x is not None
    assert prob.model.residual(x) <= ACCEPT_TOL
    level = probe_level(prob.model, prob.r_col, 1e-4)
    assert level is not None and x[prob.r_col] >= level  # the optimum: r at its upper bound


def test_narrow_passage_min_effort_guide_is_a_feasible_point() -> None:
    parsed, prob, mission = _setup(scenarios.narrow_passage(), "min_effort")
    x = _start(parsed, prob, mission)
    assert x is not None and prob.model.residual(x) <= ACCEPT_TOL


@pytest.mark.parametrize("objective", ["max_robustness", "min_effort"])
def test_planner_with_the_guide_is_verified_and_no_worse(objective: str) -> None:
    sc = scenarios.narrow_passage()
    with_guide, without = _plan(sc, objective, True), _plan(sc, objective, False)
    assert with_guide.verified and without.verified
    assert with_guide.status in ("optimal", "feasible") and without.status == with_guide.status
    a, b = with_guide.report.outcome.objective, without.report.outcome.objective
    assert a is not None and b is not None
    assert a <= b + 1e-4 * max(abs(b), 1.0) + 1e-6  # both minimise; within the gap
    assert with_guide.guided and not without.guided
    assert any("guide" in n for n in solver_stats(with_guide)["notes"])
    if objective == "max_robustness":
        assert with_guide.report.phases[0].raw_status == "start at the bound"


def test_rows_that_cut_off_every_plan_give_none_and_the_same_plan(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    sc = scenarios.narrow_passage()
    parsed, prob, mission = _setup(sc)

    def impossible(problem: Any, *args: Any) -> list[tuple[dict[int, float], float]]:
        col = int(problem.x_index[1, 0])
        return [({col: 1.0}, -100.0)]  # x_1 <= -100: outside the workspace

    monkeypatch.setattr(guide_mod, "face_rows", impossible)
    assert _start(parsed, prob, mission) is None
    att = _plan(sc, "max_robustness", True)
    ref = _plan(sc, "max_robustness", False)
    assert att.verified and ref.verified and not att.guided
    assert att.report.outcome.objective == pytest.approx(ref.report.outcome.objective, abs=1e-4)


def test_a_point_outside_the_full_model_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    parsed, prob, mission = _setup(scenarios.narrow_passage())
    real = guide_mod.solve_highs

    def lying(model: MilpModel, **kw: Any) -> Any:
        out = real(model, **kw)
        if out.x is None:
            return out
        bad = np.array(out.x, dtype=float)
        bad[prob.x_index[1:, 0]] = 100.0  # far outside the workspace
        return dataclasses.replace(out, x=bad)

    monkeypatch.setattr(guide_mod, "solve_highs", lying)
    assert _start(parsed, prob, mission) is None


def test_with_rows_is_a_restriction() -> None:
    m = load_mission(
        {
            "name": "tiny",
            "workspace": {"x": [0, 10], "y": [0, 10]},
            "time_step_s": 1.0,
            "horizon_steps": 4,
            "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
            "start": {"x": 1, "y": 1},
            "regions": [{"name": "g", "box": [2, 3, 1, 2], "role": "goal"}],
        }
    )
    prob = build_problem(
        [("s", parse_for_mission({"stl_formula": "F[0,4](g)"}, m).formula)],
        m,
        objective="min_effort",
        margin=0.05,
    )
    x = solve_model(prob.model, **KW).outcome.x
    assert x is not None and prob.model.residual(x) <= ACCEPT_TOL
    col = int(prob.x_index[2, 0])
    more = prob.model.with_rows(
        np.array([-np.inf]), np.array([x[col] - 0.5]), np.array([0]), np.array([col]), np.ones(1)
    )
    assert more.num_rows == prob.model.num_rows + 1 and more.num_cols == prob.model.num_cols
    assert more.residual(x) == pytest.approx(0.5)  # only the new row x_2 <= x_2 - 0.5 fails
    assert np.array_equal(more.row_hi[: prob.model.num_rows], prob.model.row_hi)
