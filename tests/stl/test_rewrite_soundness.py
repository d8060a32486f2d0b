"""Soundness of the rewrite rules, checked with the robustness monitor.

For any trajectory: ``rho(decomposed) <= rho(original)`` (the pieces imply the spec) at
every level, and ``rho(decomposed) == rho(original)`` at level 0 (the G split is exact
for min/max semantics). Both hold at every step, clipped windows included, because the
rewritten windows are clipped the same way; the trajectories are made longer than
``formula_horizon`` so that ``t = 0`` is the unclipped verdict.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from strategies import formulas

from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Formula,
    Interval,
    Not,
    Num,
    Or,
    Predicate,
    Ref,
    Until,
    Var,
    state_vars,
)
from stl_preflight.stl.decompose import decompose
from stl_preflight.stl.robustness import formula_horizon, robustness

HORIZON = 6
VARS = ("x", "y")


# --------------------------------------------------------------------------- strategies


def _predicates() -> st.SearchStrategy[Formula]:
    coeff = st.integers(-2, 2).map(float)

    def build(ax: float, ay: float, op: str, b: float) -> Predicate:
        lhs = BinOp("+", BinOp("*", Num(ax), Var("x")), BinOp("*", Num(ay), Var("y")))
        return Predicate(lhs, op, Num(b))  # type: ignore[arg-type]

    return st.builds(build, coeff, coeff, st.sampled_from(["<=", ">=", "<", "=="]), coeff)


def _regions() -> st.SearchStrategy[Formula]:
    """Named boxes, as the mission helper builds them (Refs over four comparisons)."""

    def build(name: str, x0: int, y0: int) -> Ref:
        x, y = Var("x"), Var("y")
        body = And(
            (
                Predicate(x, ">=", Num(float(x0))),
                Predicate(x, "<=", Num(x0 + 1.0)),
                Predicate(y, ">=", Num(float(y0))),
                Predicate(y, "<=", Num(y0 + 1.0)),
            )
        )
        return Ref(name, body)

    return st.builds(
        build, st.sampled_from(["g1", "g2", "o1"]), st.integers(-2, 1), st.integers(-2, 1)
    )


def _intervals() -> st.SearchStrategy[Interval]:
    bounded = st.tuples(st.integers(0, 4), st.integers(0, 4), st.booleans()).map(
        lambda t: Interval(float(min(t[:2])), float(max(t[:2])), t[2] and t[0] != t[1])
    )
    horizon = st.integers(0, 3).map(lambda lo: Interval(float(lo), None))
    return st.one_of(bounded, bounded, horizon)


def rewrite_targets() -> st.SearchStrategy[Formula]:
    """Formulas rich in what the rules rewrite: conjunctions under G/F, untils, Refs."""
    leaves = st.one_of(
        _predicates(), _regions(), _regions().map(Not), st.sampled_from([BoolConst(True)])
    )

    def extend(inner: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        args = st.lists(inner, min_size=2, max_size=3).map(tuple)
        conjunction = args.map(And)
        named = st.builds(Ref, st.sampled_from(["safe", "task"]), conjunction)
        body = st.one_of(inner, conjunction, named)
        return st.one_of(
            conjunction,
            args.map(Or),
            inner.map(Not),
            named,
            st.builds(Always, _intervals(), body),
            st.builds(Eventually, _intervals(), body),
            st.builds(Until, _intervals(), body, body),
        )

    return st.recursive(leaves, extend, max_leaves=6)


# --------------------------------------------------------------------------- checks


def _trajectory(f: Formula, data: st.DataObject) -> dict[str, np.ndarray]:
    n = formula_horizon(f, horizon_steps=HORIZON) + 1 + data.draw(st.integers(0, 3))
    names = sorted(state_vars(f) | set(VARS))
    values = st.lists(st.floats(-3, 3, width=32), min_size=n, max_size=n)
    return {name: np.array(data.draw(values), dtype=float) for name in names}


def _check(f: Formula, sig: dict[str, np.ndarray]) -> None:
    with np.errstate(invalid="ignore"):
        rho = robustness(f, sig, horizon_steps=HORIZON)
    assume(not np.isnan(rho).any())
    for level in (0, 1, 2):
        d = decompose(f, level)
        rho_d = robustness(d.as_conjunction(), sig, horizon_steps=HORIZON)
        # the pieces imply the original, at every step (t = 0 is the unclipped verdict)
        assert np.all(rho_d <= rho + 1e-9), (level, d.as_conjunction(), rho_d, rho)
        if level == 0 or d.exact:
            assert np.allclose(rho_d, rho, rtol=0.0, atol=1e-9, equal_nan=False), level
        # each exact piece is implied by the original on its own
        for s in d.subformulas:
            if s.exact:
                rho_s = robustness(s.formula, sig, horizon_steps=HORIZON)
                assert rho_s[0] >= rho[0] - 1e-9, s


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(rewrite_targets(), st.data())
def test_rewrites_are_sound_on_targeted_formulas(f: Formula, data: st.DataObject) -> None:
    _check(f, _trajectory(f, data))


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(formulas(max_depth=3, max_end=6), st.data())
def test_rewrites_are_sound_on_shared_random_formulas(f: Formula, data: st.DataObject) -> None:
    """The parser helper's general strategy (nonlinear predicates, Refs, open ends)."""
    _check(f, _trajectory(f, data))


def test_conservative_split_is_strict_somewhere() -> None:
    """Not a tautology: the until split really loses trajectories (documented)."""
    x = Var("x")
    left, right = Predicate(x, "<=", Num(2.0)), Predicate(x, ">=", Num(1.0))
    u = Until(Interval(0, 3), left, right)
    sig = {"x": np.array([0.0, 1.5, 3.0, 3.0])}  # right at t' = 1, left fails only later
    rho = robustness(u, sig, horizon_steps=HORIZON)[0]
    rho_d = robustness(decompose(u, 1).as_conjunction(), sig, horizon_steps=HORIZON)[0]
    assert rho_d < 0 <= rho
