"""The STL → MILP encoding on hand-built formulas and missions (no parser needed)."""

from __future__ import annotations

import numpy as np
import pytest

from stl_preflight.errors import SolverError, SpecError
from stl_preflight.mission.model import Mission
from stl_preflight.plan.planner import plan_pieces
from stl_preflight.plan.problem import build_problem
from stl_preflight.plan.solve import solve_model
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    Eventually,
    Formula,
    Interval,
    Not,
    Num,
    Or,
    Predicate,
    Until,
    Var,
)


def mission(horizon: int = 10, **kw: object) -> Mission:
    data = {
        "name": "unit",
        "workspace": {"x": [0, 10], "y": [0, 10]},
        "time_step_s": 1.0,
        "horizon_steps": horizon,
        "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
        "start": {"x": 1.0, "y": 1.0},
    }
    data.update(kw)
    return Mission.model_validate(data)


def p(var: str, op: str, value: float) -> Predicate:
    return Predicate(Var(var), op, Num(value))  # type: ignore[arg-type]


def box(x0: float, x1: float, y0: float, y1: float) -> And:
    return And((p("x", ">=", x0), p("x", "<=", x1), p("y", ">=", y0), p("y", "<=", y1)))


def test_always_of_conjunction_needs_no_binaries() -> None:
    f = Always(Interval(0, 10), box(0.5, 9.5, 0.5, 9.5))
    prob = build_problem([("s1", f)], mission(), objective="min_effort")
    assert prob.model.num_binaries == 0


def test_avoiding_a_box_needs_binaries_per_step() -> None:
    f = Always(Interval(0, 10), Not(box(4, 6, 4, 6)))
    prob = build_problem([("s1", f)], mission(), objective="min_effort")
    # an Or of 4 half-planes at each of the 11 steps; trivially true faces dropped
    assert 0 < prob.model.num_binaries <= 4 * 11


def test_shared_subformula_binaries() -> None:
    """G[0,10] F[0,3] goal: one literal per (goal, t), shared by all windows: 14 not 44."""
    goal = box(8, 9, 8, 9)
    f = Always(Interval(0, 10), Eventually(Interval(0, 3), goal))
    prob = build_problem([("s1", f)], mission(horizon=13), objective="min_effort")
    assert prob.model.num_binaries <= 14


def test_reach_goal_plan_satisfies_monitor() -> None:
    goal = box(7, 8, 7, 8)
    f = And((Eventually(Interval(0, 12), goal), Always(Interval(0, 12), Not(box(3, 5, 0, 6)))))
    att = plan_pieces(
        [("s1", f)],
        mission(horizon=12),
        check=f,
        objective="min_effort",
        margin=0.1,
        solver="highs",
        time_limit_s=30,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified and att.robustness is not None and att.robustness >= 0.1 - 1e-6


def test_max_robustness_exceeds_margin() -> None:
    f = Eventually(Interval(0, 10), box(5, 7, 5, 7))
    att = plan_pieces(
        [("s1", f)],
        mission(),
        check=f,
        objective="max_robustness",
        margin=0.05,
        solver="highs",
        time_limit_s=30,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified
    assert att.robustness == pytest.approx(
        1.0, abs=1e-3
    )  # the box half-width (bisection tolerance)


def test_earliest_completion_is_the_first_reachable_step() -> None:
    # from rest at x=1 with |a| <= 1 and |v| <= 1: x >= 3.05 first at step 3 (0.5 + 1 + 1 + ... )
    f = Eventually(Interval(0, 10), p("x", ">=", 3.0))
    att = plan_pieces(
        [("s1", f)],
        mission(),
        check=f,
        objective="earliest",
        margin=0.05,
        solver="highs",
        time_limit_s=30,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified and att.x is not None
    xs = att.problem.states(att.x)[:, 0]
    first = int(np.argmax(xs >= 3.05 - 1e-6))
    assert att.problem.completion_step(att.x) == pytest.approx(first)
    assert first == 3


def test_until_and_negated_until() -> None:
    left = p("y", "<=", 2.0)
    right = p("x", ">=", 4.0)
    f = Until(Interval(0, 10), left, right)
    att = plan_pieces(
        [("s1", f)],
        mission(),
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified
    g = And((Not(Until(Interval(0, 10), left, right)), Eventually(Interval(0, 10), right)))
    att2 = plan_pieces(
        [("s1", g)],
        mission(),
        check=g,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att2.verified  # must leave y <= 2 before reaching x >= 4


def test_infeasible_is_proven() -> None:
    f = Eventually(Interval(0, 3), p("x", ">=", 9.0))  # 8 m in 3 s at 1 m/s: impossible
    att = plan_pieces(
        [("s1", f)],
        mission(),
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.status == "infeasible" and att.x is None and not att.verified


def test_map_obstacle_is_avoided_between_samples() -> None:
    """A thin wall between start and goal: sample-only avoidance would jump it."""
    wall = {"name": "wall", "box": [4.0, 4.2, 0.0, 10.0], "role": "obstacle"}
    m = mission(horizon=12, regions=[wall])
    f = Eventually(Interval(0, 12), p("x", ">=", 6.0))
    att = plan_pieces(
        [("s1", f)],
        m,
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.status == "infeasible"


def test_nonlinear_speed_limit_is_inner_approximated() -> None:
    speed = Predicate(
        BinOp("+", BinOp("^", Var("vx"), Num(2)), BinOp("^", Var("vy"), Num(2))), "<=", Num(0.25)
    )
    f = And((Always(Interval(0, 12), speed), Eventually(Interval(0, 12), box(4, 5, 4, 5))))
    att = plan_pieces(
        [("s1", f)],
        mission(horizon=12),
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.problem.approximated
    assert any("16-gon" in n for n in att.problem.notes)
    assert att.verified  # the monitor checks the true (nonlinear) predicate


def test_unsupported_nonlinear_is_a_clear_error() -> None:
    bad = Predicate(BinOp("*", Var("x"), Var("y")), "<=", Num(1.0))
    with pytest.raises(SolverError, match="nonlinear predicate"):
        build_problem([("s1", Always(Interval(0, 5), bad))], mission())


def test_unknown_variable_is_a_spec_error() -> None:
    with pytest.raises(SpecError, match="'z'"):
        build_problem([("s1", Always(Interval(0, 5), p("z", "<=", 1.0)))], mission())


def test_disjunction_of_goals() -> None:
    f = Eventually(Interval(0, 10), Or((box(8, 9, 8, 9), box(2, 3, 0, 1))))
    att = plan_pieces(
        [("s1", f)],
        mission(),
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified


def _optimum(f: Formula, m: Mission, objective: str, hull: bool) -> tuple[float, np.ndarray]:
    prob = build_problem([("s1", f)], m, objective=objective, margin=0.05, hull=hull)
    rep = solve_model(
        prob.model,
        solver="highs",
        time_limit_s=60,
        mip_gap=1e-7,
        maximize_col=prob.r_col if objective == "max_robustness" else None,
        threads=0,
    )
    assert rep.outcome.status == "optimal"
    assert rep.outcome.x is not None
    return float(rep.outcome.objective), prob.states(rep.outcome.x)  # type: ignore[arg-type]


@pytest.mark.parametrize("objective", ["max_robustness", "min_effort"])
def test_hull_of_boxes_has_the_big_m_optimum(objective: str) -> None:
    # an L of two corridors; the goal is reachable only through the corner
    corridors = Or((box(0.5, 9.5, 0.5, 2.5), box(7.5, 9.5, 0.5, 9.5)))
    f = And(
        (
            Always(Interval(0, 14), corridors),
            Eventually(Interval(0, 14), box(8.0, 9.0, 7.0, 8.0)),
        )
    )
    m = mission(14)
    hull_obj, states = _optimum(f, m, objective, hull=True)
    big_m_obj, _ = _optimum(f, m, objective, hull=False)
    assert hull_obj == pytest.approx(big_m_obj, abs=1e-6)
    inside = [
        (0.5 <= x <= 9.5 and 0.5 <= y <= 2.5) or (7.5 <= x <= 9.5 and 0.5 <= y <= 9.5)
        for x, y in states[:, :2]
    ]
    assert all(inside)


def test_hull_binaries_are_shared_with_other_parents() -> None:
    a, b = box(0.5, 3.0, 0.5, 3.0), box(2.0, 9.5, 0.5, 9.5)
    # F[0,8] a reuses the hull's binary of the child a at each step
    f = And((Always(Interval(0, 8), Or((a, b))), Eventually(Interval(0, 8), a)))
    with_hull = build_problem([("s1", f)], mission(8), objective="min_effort", hull=True)
    without = build_problem([("s1", f)], mission(8), objective="min_effort", hull=False)
    assert with_hull.model.num_cols > without.model.num_cols  # the hull's copies of x, y
    assert with_hull.model.num_binaries == without.model.num_binaries
    att = plan_pieces(
        [("s1", f)],
        mission(8),
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified


def test_eventually_of_a_disjunction_needs_no_binary_of_its_own() -> None:
    # F[0,10](a | b): a binary for a and for b at each step; the literal of "a | b" at a
    # step is continuous (any positive value forces a or b), so 2 per step, not 3
    f = Eventually(Interval(0, 10), Or((box(8, 9, 8, 9), box(2, 3, 6, 7))))
    prob = build_problem([("s1", f)], mission(), objective="min_effort")
    assert prob.model.num_binaries <= 2 * 11
    att = plan_pieces(
        [("s1", f)],
        mission(),
        check=f,
        solver="highs",
        time_limit_s=30,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert att.verified
