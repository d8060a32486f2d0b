"""Robustness semantics: hand-computed cases, a naive reference, and stlpy as an oracle."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from stl_preflight.errors import PreflightError, SpecError
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Formula,
    Interval,
    Neg,
    Not,
    Num,
    Or,
    Predicate,
    Ref,
    Until,
    Var,
)
from stl_preflight.stl.robustness import (
    formula_horizon,
    robustness,
    robustness_at,
    window_max,
    window_min,
)

X, Y = Var("x"), Var("y")


def le(var: Var, c: float) -> Predicate:
    return Predicate(var, "<=", Num(c))


def ge(var: Var, c: float) -> Predicate:
    return Predicate(var, ">=", Num(c))


def iv(lo: float, hi: float | None = None, hi_open: bool = False) -> Interval:
    return Interval(lo, hi, hi_open)


def rho(f: Formula, sig: dict[str, np.ndarray], **kw: object) -> np.ndarray:
    kw.setdefault("horizon_steps", 100)
    return robustness(f, sig, **kw)  # type: ignore[arg-type]


# --------------------------------------------------------------------------- predicates


def test_predicate_forms() -> None:
    sig = {"x": np.array([0.0, 1.0, 3.0]), "y": np.array([2.0, 2.0, 2.0])}
    np.testing.assert_allclose(rho(le(X, 2.0), sig), [2.0, 1.0, -1.0])
    np.testing.assert_allclose(rho(ge(X, 2.0), sig), [-2.0, -1.0, 1.0])
    # strict comparisons have the same robustness
    np.testing.assert_allclose(rho(Predicate(X, "<", Num(2.0)), sig), [2.0, 1.0, -1.0])
    np.testing.assert_allclose(rho(Predicate(X, ">", Num(2.0)), sig), [-2.0, -1.0, 1.0])
    # equality: -|lhs - rhs|
    np.testing.assert_allclose(rho(Predicate(X, "==", Y), sig), [-2.0, -1.0, -1.0])
    # linear: 2x + y <= 3  →  3 - 2x - y
    lin = Predicate(BinOp("+", BinOp("*", Num(2.0), X), Y), "<=", Num(3.0))
    np.testing.assert_allclose(rho(lin, sig), [1.0, -1.0, -5.0])


def test_nonlinear_expression() -> None:
    sig = {"vx": np.array([0.0, 1.0, 3.0]), "vy": np.array([0.0, 1.0, 4.0])}
    speed2 = BinOp("+", BinOp("^", Var("vx"), Num(2.0)), BinOp("^", Var("vy"), Num(2.0)))
    np.testing.assert_allclose(rho(Predicate(speed2, "<=", Num(1.0)), sig), [1.0, -1.0, -24.0])
    ratio = Predicate(BinOp("/", Neg(Var("vy")), Num(2.0)), ">=", Num(-1.0))
    np.testing.assert_allclose(rho(ratio, sig), [1.0, 0.5, -1.0])


def test_constant_predicate_broadcasts() -> None:
    sig = {"x": np.zeros(4)}
    np.testing.assert_allclose(rho(Predicate(Num(1.0), "<=", Num(3.0)), sig), [2.0] * 4)


def test_bool_ref_not_and_or() -> None:
    sig = {"x": np.array([0.0, 5.0])}
    assert np.all(rho(BoolConst(True), sig) == np.inf)
    assert np.all(rho(BoolConst(False), sig) == -np.inf)
    box = Ref("box", And((ge(X, 1.0), le(X, 4.0))))
    np.testing.assert_allclose(rho(box, sig), [-1.0, -1.0])
    np.testing.assert_allclose(rho(Not(box), sig), [1.0, 1.0])
    np.testing.assert_allclose(rho(Or((le(X, 1.0), ge(X, 4.0))), sig), [1.0, 1.0])
    np.testing.assert_allclose(rho(And((le(X, 1.0), ge(X, -3.0))), sig), [1.0, -4.0])


# --------------------------------------------------------------------------- temporal


SIG = {"x": np.array([3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0])}


def test_always_eventually_windows_inclusive() -> None:
    p = ge(X, 0.0)  # rho = x
    np.testing.assert_allclose(rho(Always(iv(1, 2), p), SIG)[:6], [1, 1, 1, 5, 2, 2])
    np.testing.assert_allclose(rho(Eventually(iv(1, 2), p), SIG)[:6], [4, 4, 5, 9, 9, 6])
    np.testing.assert_allclose(rho(Always(iv(0, 0), p), SIG), SIG["x"])


def test_until_paper_definition() -> None:
    # rho(t) = max_{t' in [t+a,t+b]} min(rho2(t'), min_{t'' in [t,t']} rho1(t''))
    left = ge(X, 0.0)  # x
    right = le(X, 0.0)  # -x
    x = SIG["x"]
    f = Until(iv(1, 3), left, right)
    out = rho(f, SIG)
    for t in range(len(x) - 3):
        expect = max(min(-x[tp], x[t : tp + 1].min()) for tp in range(t + 1, t + 4))
        assert out[t] == pytest.approx(expect)


def test_until_left_holds_at_switch_step() -> None:
    # left fails exactly at the step where right becomes true: the paper's min over
    # [t, t'] includes t', so the until is violated.
    sig = {"x": np.array([1.0, 1.0, -1.0, -1.0]), "y": np.array([-1.0, -1.0, 1.0, 1.0])}
    f = Until(iv(0, 3), ge(X, 0.0), ge(Y, 0.0))
    assert robustness_at(f, sig, horizon_steps=10) == pytest.approx(-1.0)


def test_clipping_at_signal_end() -> None:
    p = ge(X, 0.0)
    out_f = rho(Eventually(iv(2, 4), p), SIG)
    assert out_f[6] == -np.inf and out_f[7] == -np.inf  # empty window
    assert out_f[5] == pytest.approx(6.0)  # clipped to [7, 7]
    out_g = rho(Always(iv(2, 4), p), SIG)
    assert out_g[6] == np.inf and out_g[7] == np.inf
    out_u = rho(Until(iv(2, 4), p, p), SIG)
    assert out_u[7] == -np.inf


def test_horizon_interval_and_seconds() -> None:
    p = ge(X, 0.0)
    # hi=None → the horizon
    assert robustness_at(Always(iv(0), p), SIG, horizon_steps=3) == pytest.approx(1.0)
    assert robustness_at(Eventually(iv(0), p), SIG, horizon_steps=4) == pytest.approx(5.0)
    # seconds with 0.5 s steps: [1 s, 2 s] = steps 2..4
    f = Eventually(iv(1.0, 2.0), p)
    out = robustness(f, SIG, time_unit="s", time_step_s=0.5, horizon_steps=10)
    assert out[0] == pytest.approx(5.0)
    # open end [1 s, 2 s) = steps 2..3
    f_open = Eventually(iv(1.0, 2.0, hi_open=True), p)
    out = robustness(f_open, SIG, time_unit="s", time_step_s=0.5, horizon_steps=10)
    assert out[0] == pytest.approx(4.0)


def test_formula_horizon() -> None:
    p = ge(X, 0.0)
    f = And((Always(iv(0, 10), Eventually(iv(2, 5), p)), Until(iv(1, 3), p, Always(iv(0, 4), p))))
    assert formula_horizon(f, horizon_steps=60) == 15
    assert formula_horizon(Eventually(iv(0), p), horizon_steps=60) == 60
    assert (
        formula_horizon(Always(iv(0, 4), p), time_unit="s", time_step_s=0.5, horizon_steps=1) == 8
    )


# --------------------------------------------------------------------------- errors


def test_missing_variable_names_it_and_the_signals() -> None:
    with pytest.raises(SpecError) as err:
        rho(Always(iv(0, 2), le(Var("z"), 1.0)), {"x": np.zeros(3), "y": np.zeros(3)})
    text = str(err.value)
    assert "'z'" in text and "x, y" in text


def test_bad_signals() -> None:
    with pytest.raises(PreflightError, match="different lengths"):
        rho(le(X, 1.0), {"x": np.zeros(3), "y": np.zeros(4)})
    with pytest.raises(PreflightError, match="1-D"):
        rho(le(X, 1.0), {"x": np.zeros((3, 2))})
    with pytest.raises(PreflightError, match="no signals"):
        rho(BoolConst(True), {})
    with pytest.raises(PreflightError, match="outside the trajectory"):
        robustness_at(le(X, 1.0), {"x": np.zeros(3)}, t=3, horizon_steps=5)


def test_division_by_zero_is_quiet() -> None:
    f = Predicate(BinOp("/", Num(1.0), X), "<=", Num(1.0))
    out = rho(f, {"x": np.array([0.0, 2.0])})
    assert out[0] == -np.inf and out[1] == pytest.approx(0.5)


# --------------------------------------------------------------------------- windows


@settings(max_examples=200, deadline=None)
@given(
    st.lists(st.floats(-10, 10), min_size=1, max_size=25),
    st.integers(0, 30),
    st.integers(0, 30),
)
def test_window_filters_match_brute_force(values: list[float], a: int, b: int) -> None:
    x = np.array(values)
    n = len(x)
    lo_ref, hi_ref = [], []
    for t in range(n):
        win = x[t + a : min(t + b, n - 1) + 1] if t + a <= min(t + b, n - 1) else x[:0]
        lo_ref.append(win.min() if win.size else np.inf)
        hi_ref.append(win.max() if win.size else -np.inf)
    np.testing.assert_array_equal(window_min(x, a, b), lo_ref)
    np.testing.assert_array_equal(window_max(x, a, b), hi_ref)


# --------------------------------------------------------------------------- random formulas

N_VARS = ("x", "y")


def _linear_predicates() -> st.SearchStrategy[Predicate]:
    coeff = st.integers(-3, 3).map(float)

    def build(a: tuple[float, float], b: float) -> Predicate:
        lhs = BinOp("+", BinOp("*", Num(a[0]), X), BinOp("*", Num(a[1]), Y))
        return Predicate(lhs, ">=", Num(b))

    return st.builds(build, st.tuples(coeff, coeff), st.integers(-3, 3).map(float))


def _intervals() -> st.SearchStrategy[Interval]:
    return st.tuples(st.integers(0, 4), st.integers(0, 4)).map(
        lambda ab: Interval(float(min(ab)), float(max(ab)))
    )


def _pnf_formulas() -> st.SearchStrategy[Formula]:
    """Positive normal form (negation on predicates only): what stlpy can express."""
    leaves = st.one_of(_linear_predicates(), _linear_predicates().map(Not))

    def extend(inner: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        pair = st.tuples(inner, inner)
        return st.one_of(
            pair.map(And),
            pair.map(Or),
            st.builds(Always, _intervals(), inner),
            st.builds(Eventually, _intervals(), inner),
            st.builds(Until, _intervals(), inner, inner),
        )

    return st.recursive(leaves, extend, max_leaves=5)


def _naive(f: Formula, sig: dict[str, np.ndarray], t: int, n: int) -> float:
    """The definition, one step at a time, with the documented clipping."""
    if isinstance(f, Predicate):
        return float(robustness(f, sig, horizon_steps=0)[t])
    if isinstance(f, Not):
        return -_naive(f.arg, sig, t, n)
    if isinstance(f, And):
        return min(_naive(g, sig, t, n) for g in f.args)
    if isinstance(f, Or):
        return max(_naive(g, sig, t, n) for g in f.args)
    if isinstance(f, (Always, Eventually, Until)):
        a, b = int(f.interval.lo), int(f.interval.hi or 0)
        steps = [s for s in range(t + a, t + b + 1) if s < n]
        if isinstance(f, Always):
            return min((_naive(f.arg, sig, s, n) for s in steps), default=math.inf)
        if isinstance(f, Eventually):
            return max((_naive(f.arg, sig, s, n) for s in steps), default=-math.inf)
        return max(
            (
                min(
                    _naive(f.right, sig, s, n),
                    min(_naive(f.left, sig, u, n) for u in range(t, s + 1)),
                )
                for s in steps
            ),
            default=-math.inf,
        )
    raise TypeError(f)


def _signal(draw_values: list[float], n: int) -> dict[str, np.ndarray]:
    arr = np.array(draw_values[: 2 * n]).reshape(2, n)
    return {"x": arr[0], "y": arr[1]}


@settings(max_examples=150, deadline=None)
@given(_pnf_formulas(), st.integers(1, 12), st.lists(st.floats(-5, 5), min_size=24, max_size=24))
def test_vectorised_matches_naive_definition_at_every_step(
    f: Formula, n: int, values: list[float]
) -> None:
    """Including clipped windows near the signal end."""
    sig = _signal(values, n)
    out = robustness(f, sig, horizon_steps=10)
    for t in range(n):
        assert out[t] == pytest.approx(_naive(f, sig, t, n), abs=1e-9)


def _to_stlpy(f: Formula) -> Any:
    """Our AST → an equivalent stlpy formula.

    stlpy's ``φ1.until(φ2, a, b)`` needs φ1 only on ``[t+a, t')`` and not at ``t'``; the
    paper's until needs φ1 on all of ``[t, t']``. The equivalent stlpy formula is
    ``φ1.until(φ1 & φ2, a, b)``, conjoined with ``φ1.always(0, a-1)`` when ``a > 0``.
    """
    from stlpy.STL import LinearPredicate

    if isinstance(f, Predicate):
        assert isinstance(f.lhs, BinOp) and isinstance(f.rhs, Num)
        ax = f.lhs.left.left.value  # type: ignore[union-attr]
        ay = f.lhs.right.left.value  # type: ignore[union-attr]
        return LinearPredicate(np.array([ax, ay]), f.rhs.value)
    if isinstance(f, Not):
        return _to_stlpy(f.arg).negation()
    if isinstance(f, And):
        return _to_stlpy(f.args[0]) & _to_stlpy(f.args[1])
    if isinstance(f, Or):
        return _to_stlpy(f.args[0]) | _to_stlpy(f.args[1])
    a, b = int(f.interval.lo), int(f.interval.hi or 0)  # type: ignore[union-attr]
    if isinstance(f, Always):
        return _to_stlpy(f.arg).always(a, b)
    if isinstance(f, Eventually):
        return _to_stlpy(f.arg).eventually(a, b)
    assert isinstance(f, Until)
    left, right = _to_stlpy(f.left), _to_stlpy(f.right)
    out = left.until(left & right, a, b)
    return out if a == 0 else left.always(0, a - 1) & out


def _temporal_depth(f: Formula) -> int:
    if isinstance(f, Predicate):
        return 0
    if isinstance(f, Not):
        return _temporal_depth(f.arg)
    if isinstance(f, (And, Or)):
        return max(_temporal_depth(g) for g in f.args)
    if isinstance(f, (Always, Eventually)):
        return 1 + _temporal_depth(f.arg)
    assert isinstance(f, Until)
    return 1 + max(_temporal_depth(f.left), _temporal_depth(f.right))


@settings(max_examples=150, deadline=None)
@given(_pnf_formulas(), st.data())
def test_matches_stlpy_on_unclipped_signals(f: Formula, data: st.DataObject) -> None:
    assume(_temporal_depth(f) <= 3)  # stlpy unrolls every window: keep it small
    n = formula_horizon(f, horizon_steps=10) + 1
    values = data.draw(st.lists(st.floats(-5, 5), min_size=2 * n, max_size=2 * n))
    sig = _signal(values, n)
    ours = robustness_at(f, sig, horizon_steps=10)
    y = np.vstack([sig["x"], sig["y"]])
    theirs = float(np.asarray(_to_stlpy(f).robustness(y, 0)).reshape(-1)[0])
    assert ours == pytest.approx(theirs, abs=1e-9)


def test_stlpy_until_differs_from_paper_until() -> None:
    """Documented difference: stlpy's plain until does not need φ1 at the switch step."""
    from stlpy.STL import LinearPredicate

    sig = {"x": np.array([1.0, -1.0, -1.0]), "y": np.array([-1.0, 1.0, 1.0])}
    ours = robustness_at(Until(iv(0, 2), ge(X, 0.0), ge(Y, 0.0)), sig, horizon_steps=5)
    px = LinearPredicate(np.array([1.0, 0.0]), 0.0)
    py = LinearPredicate(np.array([0.0, 1.0]), 0.0)
    theirs = float(px.until(py, 0, 2).robustness(np.vstack([sig["x"], sig["y"]]), 0)[0])
    assert ours == pytest.approx(-1.0) and theirs == pytest.approx(1.0)
