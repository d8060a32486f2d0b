"""The HiGHS portfolio (``race_highs``): same answers as one solve, reports on the caller."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from stl_preflight.mission.model import Mission
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.problem import build_problem
from stl_preflight.plan.solve import solve_model
from stl_preflight.plan.solve_highs import race_highs, solve_highs
from stl_preflight.stl.ast import (
    Always,
    And,
    Eventually,
    Formula,
    Interval,
    Not,
    Num,
    Predicate,
    Var,
)


def _mission() -> Mission:
    return Mission.model_validate(
        {
            "name": "race",
            "workspace": {"x": [0, 10], "y": [0, 10]},
            "time_step_s": 1.0,
            "horizon_steps": 12,
            "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
            "start": {"x": 1.0, "y": 1.0},
        }
    )


def _box(x0: float, x1: float, y0: float, y1: float) -> And:
    def p(v: str, op: str, c: float) -> Predicate:
        return Predicate(Var(v), op, Num(c))  # type: ignore[arg-type]

    return And((p("x", ">=", x0), p("x", "<=", x1), p("y", ">=", y0), p("y", "<=", y1)))


def _reach(deadline: int) -> Formula:
    return And(
        (
            Eventually(Interval(0, deadline), _box(7, 8, 7, 8)),
            Always(Interval(0, 12), Not(_box(3, 5, 3, 5))),
        )
    )


def _zero(model: MilpModel) -> MilpModel:
    return model.with_cost(np.zeros(model.num_cols))


def test_race_finds_a_feasible_point_of_the_callers_model() -> None:
    model = _zero(build_problem([("s", _reach(12))], _mission()).model)
    nudged = model.with_cost(model.integrality.astype(float))
    seen: list[threading.Thread] = []
    out = race_highs(
        [model, nudged],
        time_limit_s=30,
        on_incumbent=lambda *_: seen.append(threading.current_thread()),
        mip_gap=1e-4,
    )
    assert out.status in ("optimal", "feasible")
    assert out.x is not None
    assert model.residual(out.x) <= 1e-5
    assert out.objective == 0.0  # the caller's (zero) objective, not the nudge
    assert seen  # the winner reported its plan …
    assert all(t is threading.current_thread() for t in seen)  # … on this thread


def test_race_proves_infeasibility() -> None:
    # from (1, 1) at rest with |a| <= 1 the goal 6+ m away cannot be reached in 3 steps
    model = _zero(build_problem([("s", _reach(3))], _mission()).model)
    out = race_highs(
        [model, model.with_cost(model.integrality.astype(float))], time_limit_s=30, mip_gap=1e-4
    )
    assert out.status == "infeasible"
    assert out.x is None


def test_race_leaves_the_callers_solver_threads_alone() -> None:
    # HiGHS keeps one scheduler per thread; racers use threads=1 on their own threads, so a
    # default solve on this thread before and after still works
    model = build_problem([("s", _reach(12))], _mission(), objective="min_effort").model
    before = solve_highs(model, time_limit_s=30, mip_gap=1e-4, threads=0)
    rep = solve_model(model, solver="highs", time_limit_s=30, mip_gap=1e-4, threads=0)
    after = solve_highs(model, time_limit_s=30, mip_gap=1e-4, threads=0)
    assert before.status == after.status == "optimal"
    assert rep.outcome.status == "optimal"
    assert rep.outcome.objective == pytest.approx(before.objective, rel=1e-3)


def test_solves_with_different_thread_counts_on_one_thread() -> None:
    # HiGHS' scheduler for a thread is started by its first solve; a later solve on the
    # same thread with another ``threads`` used to fail at once (kError: a server thread
    # that had planned with threads=0 turned its next joint check, threads=1, into
    # "unknown (error)"). Every count in turn, on this thread: each is solved.
    model = build_problem([("s", _reach(12))], _mission(), objective="min_effort").model
    outs = [solve_highs(model, time_limit_s=30, mip_gap=1e-4, threads=n) for n in (0, 1, 2, 1, 0)]
    assert [o.status for o in outs] == ["optimal"] * 5
    assert all(o.objective == pytest.approx(outs[0].objective, rel=1e-3) for o in outs)


def test_a_failed_race_falls_back_to_one_solve(monkeypatch: pytest.MonkeyPatch) -> None:
    import dataclasses

    import stl_preflight.plan.solve_highs as sh

    real = sh.race_highs

    def broken(models, **kw):  # type: ignore[no-untyped-def]
        return dataclasses.replace(real(models, **kw), status="error", x=None, raw_status="kNotset")

    monkeypatch.setattr(sh, "race_highs", broken)
    model = _zero(build_problem([("s", _reach(12))], _mission()).model)
    rep = solve_model(model, solver="highs", time_limit_s=30, mip_gap=1e-4, threads=0)
    assert rep.outcome.status in ("optimal", "feasible")
    assert rep.outcome.x is not None and model.residual(rep.outcome.x) <= 1e-5
    assert any("race failed" in n for n in rep.notes)
