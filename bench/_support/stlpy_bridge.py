"""Our formulas and problems in stlpy's terms: an oracle for tests and a peer for bench.

stlpy (a dev extra, imported lazily) is never used by the planner itself. Three things:

* :func:`to_stlpy` — an AST formula as an stlpy ``STLFormula`` over the signal
  ``y = [states; inputs]`` (negations pushed to the predicates: stlpy negates only
  predicates). Note stlpy's ``until`` asks the left side on ``[t+a, t')`` while ours asks
  it on ``[t, t']``; ours is stricter, so a plan of ours also satisfies stlpy's version.
* :func:`stlpy_robustness` — stlpy's robustness of a formula on our trajectory.
* :func:`stlpy_micp` — stlpy's standard MICP encoding (``GurobiMICPSolver``: a binary per
  predicate and time step, one big-M of 1000) of the same problem: our exact ZOH
  matrices, the same input, speed and workspace bounds, the same margin. Building it
  needs ``gurobipy``, optimising it a licence that admits its size; ``model.write``
  exports it (MPS) for HiGHS either way.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from stl_preflight.errors import MissingExtraError, SpecError
from stl_preflight.plan.problem import PlanProblem
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Formula,
    Not,
    Or,
    Predicate,
    Ref,
    TimeUnit,
    Until,
    linear_form,
)


def _stl() -> Any:
    try:
        import stlpy.STL as stl
    except ImportError as exc:  # pragma: no cover - dev extra
        raise MissingExtraError("stlpy", "dev") from exc
    return stl


def to_stlpy(
    f: Formula,
    names: Sequence[str],
    *,
    time_unit: TimeUnit = "step",
    time_step_s: float = 1.0,
    horizon_steps: int,
    neg: bool = False,
) -> Any:
    """``f`` (or ``¬f``) as an stlpy formula over signals ordered as ``names``."""
    stl = _stl()

    def rec(g: Formula, n: bool) -> Any:
        if isinstance(g, Ref):
            return rec(g.body, n)
        if isinstance(g, Not):
            return rec(g.arg, not n)
        if isinstance(g, BoolConst):
            raise SpecError(
                "stlpy has no boolean constants", fix="drop true/false from the formula"
            )
        if isinstance(g, Predicate):
            form = linear_form(BinOp("-", g.lhs, g.rhs))
            if form is None:
                raise SpecError(
                    "stlpy's MICP handles linear predicates only", fix="use linear predicates"
                )
            coeffs, const = form
            a = np.zeros(len(names))
            for k, v in coeffs.items():
                a[list(names).index(k)] = v
            # g = a·y + const; stlpy predicate: a'·y - b' >= 0
            if g.op == "==":
                le = stl.LinearPredicate(-a, const)  # -(a·y) - const >= 0  ⇔  g <= 0
                ge = stl.LinearPredicate(a, -const)  # g >= 0
                return (le.negation() | ge.negation()) if n else (le & ge)
            pred = (
                stl.LinearPredicate(-a, const)
                if g.op in ("<=", "<")
                else stl.LinearPredicate(a, -const)
            )
            return pred.negation() if n else pred
        if isinstance(g, (And, Or)):
            parts = [rec(c, n) for c in g.args]
            use_and = isinstance(g, And) != n
            out = parts[0]
            for p in parts[1:]:
                out = (out & p) if use_and else (out | p)
            return out
        if isinstance(g, (Always, Eventually)):
            s0, s1 = g.interval.to_steps(time_unit, time_step_s, horizon_steps)
            inner = rec(g.arg, n)
            always = isinstance(g, Always) != n
            return inner.always(s0, s1) if always else inner.eventually(s0, s1)
        if isinstance(g, Until):
            if n:
                raise SpecError(
                    "a negated until has no stlpy form", fix="rewrite the negated until"
                )
            s0, s1 = g.interval.to_steps(time_unit, time_step_s, horizon_steps)
            return rec(g.left, False).until(rec(g.right, False), s0, s1)
        raise TypeError(f"not an STL formula node: {g!r}")

    return rec(f, neg)


def stlpy_robustness(
    f: Formula,
    signals: Mapping[str, np.ndarray],
    *,
    time_unit: TimeUnit = "step",
    time_step_s: float = 1.0,
    horizon_steps: int,
) -> float:
    """stlpy's robustness of ``f`` at step 0 of our trajectory ``signals``."""
    names = list(signals)
    y = np.vstack([np.asarray(signals[n], dtype=float) for n in names])
    spec = to_stlpy(
        f, names, time_unit=time_unit, time_step_s=time_step_s, horizon_steps=horizon_steps
    )
    return float(np.asarray(spec.robustness(y, 0)).ravel()[0])


def stlpy_micp(
    f: Formula,
    problem: PlanProblem,
    x0: np.ndarray,
    *,
    time_unit: TimeUnit = "step",
    time_step_s: float = 1.0,
    horizon_steps: int,
    robustness_cost: bool = True,
    verbose: bool = False,
) -> Any:
    """stlpy's ``GurobiMICPSolver`` for ``f`` on ``problem``'s system, bounds and margin."""
    try:
        from stlpy.solvers import GurobiMICPSolver
        from stlpy.systems import LinearSystem
    except ImportError as exc:
        raise MissingExtraError("gurobipy", "gurobi") from exc
    dyn = problem.dynamics
    n, m = dyn.n, dyn.m
    c = np.vstack([np.eye(n), np.zeros((m, n))])
    d = np.vstack([np.zeros((n, m)), np.eye(m)])
    sys_ = LinearSystem(dyn.ad, dyn.bd, c, d)
    names = list(dyn.state_names) + list(dyn.input_names)
    spec = to_stlpy(
        f, names, time_unit=time_unit, time_step_s=time_step_s, horizon_steps=horizon_steps
    )
    solver = GurobiMICPSolver(
        spec,
        sys_,
        np.asarray(x0, dtype=float),
        problem.steps + 1,
        robustness_cost=robustness_cost,
        verbose=verbose,
    )
    solver.AddControlBounds(dyn.input_lo, dyn.input_hi)
    solver.AddStateBounds(dyn.state_lo, dyn.state_hi)
    solver.AddRobustnessConstraint(problem.margin)
    solver.model.setObjective(solver.cost, 1)  # what Solve() would set (GRB.MINIMIZE)
    solver.model.update()
    return solver
