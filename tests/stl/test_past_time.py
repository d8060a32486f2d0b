"""Past-time operators O (once), H (historically), S (since): parsing, printing, semantics.

Oracles: rtamt's discrete-time monitor (an independent implementation of the same
past-time semantics; the dev extra installs it), a brute-force evaluator written here
straight from the definitions, and closed forms.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stl_preflight.errors import SpecError
from stl_preflight.stl import (
    Historically,
    Interval,
    Once,
    Ref,
    Since,
    has_past,
    parse_formula,
    to_text,
)
from stl_preflight.stl.continuous import Trajectory, path_robustness
from stl_preflight.stl.robustness import formula_horizon, past_max, past_min, robustness

PREDS = {"a": "x >= 0", "b": "y >= 0", "c": "x <= 0.5"}


def parse(text: str, **preds: str) -> object:
    return parse_formula(text, predicates={**PREDS, **preds})


# --------------------------------------------------------------------------- syntax


@pytest.mark.parametrize(
    ("text", "canonical"),
    [
        ("O[0,5] b", "O[0,5] b"),
        ("once[0,5] b", "O[0,5] b"),
        ("Once[0,5] b", "O[0,5] b"),
        ("O_[0,5] b", "O[0,5] b"),
        ("H[1,3] a", "H[1,3] a"),
        ("historically a", "H a"),
        ("a S[0,5] b", "a S[0,5] b"),
        ("a since[2,4] b", "a S[2,4] b"),
        ("a SINCE b", "a S b"),
        ("G(a -> O[0,5] b)", "G(a -> O[0,5] b)"),  # the printer keeps the writer's ->
        ("H[0,2) a", "H[0,2) a"),
        ("a S b S c", "a S (b S c)"),
        ("(a S b) & c", "(a S b) & c"),
        ("O(a S[1,2] b)", "O(a S[1,2] b)"),
        ("!O[0,3](a & b) | H[0,2] a", "!O[0,3](a & b) | H[0,2] a"),
    ],
)
def test_spellings_parse_and_round_trip(text: str, canonical: str) -> None:
    f = parse(text)
    assert to_text(f) == canonical  # type: ignore[arg-type]
    assert parse(canonical) == f
    assert has_past(f)  # type: ignore[arg-type]


def test_node_shapes() -> None:
    f = parse("a S[1,4] O[0,2] H b")
    assert isinstance(f, Since) and f.interval == Interval(1, 4)
    assert isinstance(f.right, Once) and isinstance(f.right.arg, Historically)
    assert f.right.arg.interval == Interval(0, None)


def test_a_defined_letter_stays_a_name() -> None:
    """``H`` defined as a predicate (home) keeps meaning that predicate."""
    f = parse("F[0,5] H & a", H="y >= 5")
    assert to_text(f) == "(F[0,5] H) & a"  # type: ignore[arg-type]
    assert not has_past(f)  # type: ignore[arg-type]
    assert isinstance(f.args[0].arg, Ref)  # type: ignore[union-attr]
    with pytest.raises(SpecError):  # and is then not the operator
        parse("H[0,2] a", H="y >= 5")


def test_prefix_since_gets_the_infix_fix() -> None:
    with pytest.raises(SpecError) as err:
        parse("S[0,2](a, b)")
    assert "a S[0,5] b" in (err.value.fix or "")
    assert isinstance(parse("a S[0,2] b"), Since)  # the fix, applied


def test_a_bare_past_body_followed_by_a_state_formula_is_noted_and_printed_guarded() -> None:
    """``O[0,3] a & x >= 1`` reads ``(O[0,3] a) & x >= 1``, like ``G``/``F`` (lint warns)."""
    from stl_preflight.stl import parse_spec

    spec = parse_spec({"stl_formula": "G(b -> O[0,3] a & x >= 1)", "atomic_predicates": PREDS})
    assert [(lo.temporal, lo.op) for lo in spec.loose] == [("O", "&")]
    printed = to_text(spec.formula)
    assert "(O[0,3] a) & x >= 1" in printed
    again = parse_spec({"stl_formula": printed, "atomic_predicates": PREDS})
    assert again.formula == spec.formula and not again.loose


def _past_formulas(depth: int) -> st.SearchStrategy[object]:
    """Random trees mixing the future operators with O, H, S (tests/stl/strategies.py atoms)."""
    from strategies import NAMED, intervals, state_formulas

    from stl_preflight.stl.ast import Always, And, Eventually, Not, Or, Until

    iv = intervals(max_end=8)
    atoms = state_formulas(1, NAMED)
    if depth <= 0:
        return atoms
    inner = _past_formulas(depth - 1)
    pair = st.lists(inner, min_size=2, max_size=3).map(tuple)
    return st.one_of(
        st.builds(Once, iv, inner),
        st.builds(Historically, iv, inner),
        st.builds(Since, iv, inner, inner),
        st.builds(Always, iv, inner),
        st.builds(Until, iv, inner, inner),
        st.builds(Eventually, iv, inner),
        pair.map(And),
        pair.map(Or),
        inner.map(Not),
        atoms,
    )


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_past_formulas(3))
def test_print_parse_round_trip_with_past_operators(f: object) -> None:
    from strategies import PREDICATE_TEXTS

    text = to_text(f)  # type: ignore[arg-type]
    assert parse_formula(text, predicates=PREDICATE_TEXTS) == f, text


# --------------------------------------------------------------------------- semantics


def brute(text_f: object, x: np.ndarray, y: np.ndarray, t: int) -> float:
    """Robustness straight from the definitions (no sliding windows, no recursion tricks)."""
    from stl_preflight.stl.ast import (
        And,
        Not,
        Or,
        Predicate,
        Ref,
    )

    f = text_f
    n = len(x)
    if isinstance(f, Ref):
        return brute(f.body, x, y, t)
    if isinstance(f, Predicate):
        sig = {"x": x, "y": y}
        name = f.lhs.name  # type: ignore[union-attr]
        val = f.rhs.value  # type: ignore[union-attr]
        return float(sig[name][t] - val) if f.op in (">=", ">") else float(val - sig[name][t])
    if isinstance(f, Not):
        return -brute(f.arg, x, y, t)
    if isinstance(f, And):
        return min(brute(g, x, y, t) for g in f.args)
    if isinstance(f, Or):
        return max(brute(g, x, y, t) for g in f.args)
    if isinstance(f, (Once, Historically, Since)):
        a = int(f.interval.lo)
        b = t if f.interval.hi is None else int(f.interval.hi)
        window = [s for s in range(t - b, t - a + 1) if 0 <= s <= t]
        if isinstance(f, Once):
            return max((brute(f.arg, x, y, s) for s in window), default=-math.inf)
        if isinstance(f, Historically):
            return min((brute(f.arg, x, y, s) for s in window), default=math.inf)
        return max(
            (
                min(
                    [brute(f.right, x, y, s)]
                    + [brute(f.left, x, y, u) for u in range(s + 1, t + 1)]
                )
                for s in window
            ),
            default=-math.inf,
        )
    raise AssertionError(f"brute() has no case for {f!r} (n={n})")


_LEAVES = {"a": "(x>=0)", "b": "(y>=0)", "c": "(x<=0.5)", "!a": "not(x>=0)"}


def random_past_formula(rng: np.random.Generator, depth: int) -> tuple[str, str]:
    """A random past-time formula in our spelling and in rtamt's."""
    if depth == 0 or rng.random() < 0.25:
        leaf = str(rng.choice(list(_LEAVES)))
        return leaf, _LEAVES[leaf]
    k = int(rng.integers(0, 6))
    lo = int(rng.integers(0, 4))
    hi = lo + int(rng.integers(0, 5))
    iv = "" if rng.random() < 0.25 else f"[{lo},{hi}]"
    ours, theirs = random_past_formula(rng, depth - 1)
    if k == 0:
        return f"O{iv}({ours})", f"once{iv}({theirs})"
    if k == 1:
        return f"H{iv}({ours})", f"historically{iv}({theirs})"
    ours2, theirs2 = random_past_formula(rng, depth - 1)
    if k in (2, 3):
        return f"({ours}) S{iv} ({ours2})", f"({theirs}) since{iv} ({theirs2})"
    op, word = (" & ", " and ") if k == 4 else (" | ", " or ")
    return f"({ours}){op}({ours2})", f"({theirs}){word}({theirs2})"


def rtamt_values(text: str, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    rtamt = pytest.importorskip("rtamt")
    spec = rtamt.StlDiscreteTimeSpecification()
    for v in ("x", "y", "out"):
        spec.declare_var(v, "float")
    spec.spec = "out = " + text
    spec.parse()
    rows = spec.evaluate({"time": list(range(len(x))), "x": list(x), "y": list(y)})
    return np.array([v for _, v in rows], dtype=float)


@pytest.mark.parametrize("seed", range(6))
def test_monitor_matches_brute_force_and_rtamt(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 14
    for _ in range(12):
        x = np.round(rng.normal(size=n), 3)
        y = np.round(rng.normal(size=n), 3)
        text, rt_text = random_past_formula(rng, 3)
        f = parse(text)
        ours = robustness(f, {"x": x, "y": y}, horizon_steps=n - 1)  # type: ignore[arg-type]
        expected = [brute(f, x, y, t) for t in range(n)]
        np.testing.assert_allclose(ours, expected, err_msg=text)
        theirs = rtamt_values(rt_text, x, y)
        np.testing.assert_allclose(ours, theirs, err_msg=f"{text} / {rt_text}")


def test_future_of_past_matches_rtamt() -> None:
    """``G[0,10](a -> O[0,3] b)`` at every step where its window is inside the signal."""
    rng = np.random.default_rng(7)
    n = 30
    x, y = rng.normal(size=n), rng.normal(size=n)
    f = parse("G[0,10](a -> O[0,3] b)")
    ours = robustness(f, {"x": x, "y": y}, horizon_steps=n - 1)  # type: ignore[arg-type]
    theirs = rtamt_values("always[0,10]((x>=0) implies once[0,3](y>=0))", x, y)
    np.testing.assert_allclose(ours[: n - 10], theirs[: n - 10])
    assert formula_horizon(f, horizon_steps=n) == 10  # type: ignore[arg-type]


def test_closed_forms_on_a_ramp() -> None:
    """x(t) = t: O[a,b](x >= 0) = t - a, H[a,b](x >= 0) = max(t - b, 0), empty windows ±inf."""
    t = np.arange(10.0)
    o = robustness(parse("O[2,4] a"), {"x": t, "y": t}, horizon_steps=9)  # type: ignore[arg-type]
    h = robustness(parse("H[2,4] a"), {"x": t, "y": t}, horizon_steps=9)  # type: ignore[arg-type]
    assert o[:2].tolist() == [-math.inf, -math.inf] and h[:2].tolist() == [math.inf, math.inf]
    np.testing.assert_allclose(o[2:], t[2:] - 2)
    np.testing.assert_allclose(h[2:], np.maximum(t[2:] - 4, 0))
    # unbounded H: the minimum since the start; x = -t makes H (x >= 0) = -t
    hu = robustness(parse("H a"), {"x": -t, "y": t}, horizon_steps=3)  # type: ignore[arg-type]
    np.testing.assert_allclose(hu, -t)  # reaches back past horizon_steps: [0, ∞)


def test_since_closed_form() -> None:
    """b only at step 2 (margin 1, else -1), a with margin 5 - t.

    From t = 3 on: max(b(t) = -1, min(1, min_{(2, t]} a)); the later t' have b = -1.
    """
    n = 8
    y = np.full(n, -1.0)
    y[2] = 1.0
    x = 5.0 - np.arange(n)
    r = robustness(parse("a S b"), {"x": x, "y": y}, horizon_steps=n - 1)  # type: ignore[arg-type]
    expected = [-1.0, -1.0, 1.0] + [max(-1.0, min(1.0, min(x[3 : t + 1]))) for t in range(3, n)]
    np.testing.assert_allclose(r, expected)


def test_past_windows_reverse_the_future_ones() -> None:
    rng = np.random.default_rng(3)
    x = rng.normal(size=23)
    for a, b in ((0, 0), (0, 3), (2, 5), (4, 30)):
        expect_min = [
            min((x[s] for s in range(t - b, t - a + 1) if s >= 0), default=math.inf)
            for t in range(23)
        ]
        np.testing.assert_allclose(past_min(x, a, b), expect_min)
        np.testing.assert_allclose(past_max(x, a, b), [-v for v in past_min(-x, a, b)])
    np.testing.assert_allclose(past_min(x, 0, None), np.minimum.accumulate(x))


# --------------------------------------------------------------------------- continuous path


def _line_path() -> Trajectory:
    """Single integrator, x: 0 → 2 in step 0→1, then it stays; y = 1 throughout."""
    return Trajectory.zoh(
        [0.0, 1.0, 2.0, 3.0],
        {"x": [0.0, 2.0, 2.0, 2.0], "y": [1.0, 1.0, 1.0, 1.0]},
        double=False,
        step_s=1.0,
    )


def test_historically_checks_between_samples() -> None:
    """``H (x <= 0.2 | x >= 1.8)``: every sample has margin 0.2, x = 1 halfway has -0.8."""
    f = parse("H[0,3] (x <= 0.2 | x >= 1.8)")
    traj = _line_path()
    sampled = robustness(f, traj.step_signals(), horizon_steps=3)  # type: ignore[arg-type]
    path = path_robustness(f, traj, horizon_steps=3)  # type: ignore[arg-type]
    assert sampled[3] == pytest.approx(0.2)
    assert path.values[3] == pytest.approx(-0.8)
    assert path.values[0] == pytest.approx(0.2)  # window [0,0]: the sample only
    # O stays at samples; its negation is H of the negation, so checked on the path too
    g = parse("!O[0,3] (x > 0.2 & x < 1.8)")
    assert path_robustness(g, traj, horizon_steps=3).values[3] == pytest.approx(-0.8)  # type: ignore[arg-type]


def test_since_left_side_between_samples() -> None:
    """``(x <= 0.2 | x >= 1.8) S b``: b from step 0; the left side fails at x = 1 on (0, 1]."""
    f = parse("(x <= 0.2 | x >= 1.8) S[1,3] (y >= 0 & x <= 0.1)")
    traj = _line_path()
    path = path_robustness(f, traj, horizon_steps=3)  # type: ignore[arg-type]
    sampled = robustness(f, traj.step_signals(), horizon_steps=3)  # type: ignore[arg-type]
    assert sampled[2] == pytest.approx(0.1)  # t' = 0: min(0.1, left at 1, 2 = 0.2)
    assert path.values[2] == pytest.approx(-0.8)


# --------------------------------------------------------------------------- decomposition


def test_decomposition_splits_around_past_operators_and_marks_pieces() -> None:
    """G(a & O[0,3] b) → G a, G O[0,3] b (exact: the rule is a pointwise identity)."""
    from stl_preflight.stl.ast import Spec
    from stl_preflight.stl.decompose import decompose

    f = parse("G[0,8](a & O[0,3] b) & F[0,8] c")
    dec = decompose(Spec(f), 0)  # type: ignore[arg-type]
    texts = {s.text: s.past_time for s in dec.subformulas}
    assert texts == {"G[0,8] a": False, "G[0,8] O[0,3] b": True, "F[0,8] c": False}
    assert dec.exact
    rng = np.random.default_rng(11)
    for _ in range(20):
        sig = {"x": rng.normal(size=12), "y": rng.normal(size=12)}
        whole = robustness(f, sig, horizon_steps=8)[0]  # type: ignore[arg-type]
        parts = robustness(dec.as_conjunction(), sig, horizon_steps=8)[0]
        assert whole == pytest.approx(parts)
