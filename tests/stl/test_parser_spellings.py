"""The spellings of other tools and datasets (issue 12): each reads as the formula written in
our core syntax, derived operators mean their textbook definitions (checked on random
Boolean traces against the definitions written out here), and each rejection's fix, applied,
is accepted."""

from __future__ import annotations

import numpy as np
import pytest

from stl_preflight.errors import SpecError, apply_edits
from stl_preflight.stl.parser import parse_entries, parse_formula, parse_spec
from stl_preflight.stl.printer import to_text
from stl_preflight.stl.robustness import robustness

P = {"a": "x >= 0.5", "b": "y >= 0.5", "c": "vx >= 0.5", "g1": "x >= 9"}


def same(text: str, core: str, **kw: object) -> None:
    assert parse_formula(text, predicates=P, **kw) == parse_formula(core, predicates=P, **kw)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("text", "core"),
    [
        # operator words of NL-to-STL datasets (NL2TL) and tools
        ("negation a", "!a"),
        ("a imply b", "a -> b"),
        ("a equal b", "a <-> b"),
        ("( ( a until [1,5] b ) and c ) equal a", "((a U[1,5] b) & c) <-> a"),
        ("a ==> b", "a -> b"),
        ("a <==> b", "a <-> b"),
        ("a implies b", "a -> b"),
        ("a iff b", "a <-> b"),
        ("globally [2,8] ( negation a )", "G[2,8] !a"),
        ("finally ( a or globally b )", "F (a | G b)"),
        # Breach / S-TaLiRo / FalCAuN
        ("alw_[0,5] a", "G[0,5] a"),
        ("ev_[0,5] (a)", "F[0,5] a"),
        ("alw (a => ev_[0,1] b)", "G (a -> F[0,1] b)"),
        ("[]_[0,5] a", "G[0,5] a"),
        ("<>_[0,5] a", "F[0,5] a"),
        ("[] (<> a)", "G F a"),
        ("<>[0,20] g1", "F[0,20] g1"),  # was "remove '<>'"
        ("a until_[0,3] b", "a U[0,3] b"),
        ("<>_(0,5] a", "F[1,5] a"),  # open start, in whole steps
        ("alw_[0,4] (x[t] < 2)", "G[0,4](x < 2)"),
        ("alw_[0,4] (x(t) < 2)", "G[0,4](x < 2)"),
        ("[] (signal(1) < 2)", "G (y < 2)"),
        ("[] (output(0) > 1 && signal(1) < 2)", "G (x > 1 & y < 2)"),
        # next, release, weak until by definition
        ("X a", "F[1,1] a"),
        ("next(a)", "F[1,1] a"),
        ("a R b", "!(!a U !b)"),
        ("a release[0,4] b", "!(!a U[0,4] !b)"),
        ("a W[1,4] b", "(a U[1,4] b) | G[0,4] a"),
        ("a unless b", "(a U b) | G a"),
        ("a xor b", "(a & !b) | (!a & b)"),
        # infinities
        ("F[2, inf] a", "F[2,inf] a"),
        ("F[2, ∞] a", "F[2,inf] a"),
        ("F[2, infty] a", "F[2,inf] a"),
        ("F[2, infinite] a", "F[2,inf] a"),
        ("F[2, \\infty] a", "F[2,inf] a"),
        # linear absolute values
        ("abs(x - 1) < 2", "-2 < x - 1 < 2"),
        ("|x - 1| <= 2", "-2 <= x - 1 <= 2"),
        ("G[0,5](|x| <= 2)", "G[0,5](-2 <= x <= 2)"),
        ("3 >= abs(y)", "-3 <= y <= 3"),
        ("abs(x) > 3", "x > 3 | x < -3"),
        ("abs(x) == 3", "x == 3 | x == -3"),
        # full stop, == true, white space
        ("F[0,5] a.", "F[0,5] a"),
        ("G[0,5] a;", "G[0,5] a"),
        ("F[0,5] (a == true)", "F[0,5] a"),
        ("F[0,5] (a == false)", "F[0,5] !a"),
        ("(a & b) == true", "a & b"),
        ("F[0, 5]\n  a\n& G [0,5] b", "F[0,5] a & G[0,5] b"),
        ("F[0,5] a &\\nG[0,5] b", "F[0,5] a & G[0,5] b"),  # an escaped line break
        ("\\neg a", "!a"),  # ... but a LaTeX command stays one
    ],
)
def test_spelling(text: str, core: str) -> None:
    same(text, core)


def test_names_with_spaces() -> None:
    preds = {"white gazebo": "x >= 1", "gray pointed-roof building": "y >= 2", "o1": "x <= 0"}
    f = parse_formula("(!white gazebo) U[0:80] (gray pointed-roof building)", predicates=preds)
    assert to_text(f) == "!white gazebo U[0,80] gray pointed-roof building"
    assert parse_formula(to_text(f), predicates=preds) == f
    assert parse_formula("F \"white gazebo\" & G[0,5] 'o1'", predicates=preds) == parse_formula(
        "F white gazebo & G[0,5] o1", predicates=preds
    )


def test_undefined_name_with_spaces_says_how_to_write_it() -> None:
    with pytest.raises(SpecError) as info:
        parse_formula("F[0,9] red brick-house", predicates={"g1": "x >= 1"})
    assert "'red brick-house'" in info.value.message
    assert info.value.fix is not None and "define 'red brick-house'" in info.value.fix
    fixed = parse_formula("F[0,9] red brick-house", predicates={"red brick-house": "x >= 1"})
    assert to_text(fixed) == "F[0,9] red brick-house"


def test_not_equal_keeps_its_meaning_and_its_fix_applies() -> None:
    for text in ("x <> 3", "x != 3", "x !== 3"):
        with pytest.raises(SpecError) as info:
            parse_formula(text)
        err = info.value
        assert err.code == "not_equal"
        assert parse_formula(apply_edits(text, err.edits)) == parse_formula("!(x == 3)")


def test_round_interval_fix_applies() -> None:
    with pytest.raises(SpecError) as info:
        parse_formula("G(0, 5) a", predicates=P)
    assert apply_edits("G(0, 5) a", info.value.edits) == "G[0, 5] a"


def test_unknown_name_close_match_fix_applies() -> None:
    with pytest.raises(SpecError) as info:
        parse_formula("F[0,5] g11", predicates=P)
    assert parse_formula(apply_edits("F[0,5] g11", info.value.edits), predicates=P) == (
        parse_formula("F[0,5] g1", predicates=P)
    )


@pytest.mark.parametrize(
    ("text", "word"),
    [("G (rise(a) -> b)", "rise"), ("G (fall(a) -> b)", "fall"), ("G (a -> prev b)", "prev")],
)
def test_other_tools_operator_words_get_targeted_messages(text: str, word: str) -> None:
    with pytest.raises(SpecError) as info:
        parse_formula(text, predicates=P)
    err = info.value
    assert err.code == "unsupported_operator" and word in (err.fix or "")
    assert f"define '{word}'" not in (err.fix or "")


# --------------------------------------------------------------------------- units


def test_bounds_with_units_convert_with_the_mission_step() -> None:
    spec = parse_spec(
        {"stl_formula": "F[0, 5 s] a & G[1s, 2 min] b", "atomic_predicates": P}, time_step_s=0.5
    )
    assert spec.time_unit == "step"
    assert spec.formula == parse_formula("F[0,10] a & G[2,240] b", predicates=P)
    seconds = parse_spec(
        {"stl_formula": "F[500s:1500s] a & G[0:100ms] b", "atomic_predicates": P, "time_unit": "s"}
    )
    assert seconds.formula == parse_formula("F[500,1500] a & G[0,0.1] b", predicates=P)


def test_inexact_conversion_is_an_error_naming_the_neighbours() -> None:
    with pytest.raises(SpecError) as info:
        parse_spec({"stl_formula": "F[0, 0.3 s] a", "atomic_predicates": P}, time_step_s=0.25)
    assert "not a whole number" in info.value.message
    assert "0.25 s (1 steps) and 0.5 s (2 steps)" in info.value.message


def test_units_without_a_mission_make_the_spec_count_seconds() -> None:
    spec = parse_spec({"stl_formula": "F[0, 5 s] a & G[0, 2 min] b", "atomic_predicates": P})
    assert spec.time_unit == "s"
    assert spec.formula == parse_formula("F[0,5] a & G[0,120] b", predicates=P)


def test_mixed_units_fix_applies() -> None:
    text = "F[0, 5 s] a & G[0, 10] b"
    with pytest.raises(SpecError) as info:
        parse_spec({"stl_formula": text, "atomic_predicates": P})
    fixed = apply_edits(text, info.value.edits)
    assert fixed == "F[0, 5 s] a & G[0, 10 s] b"
    assert parse_spec({"stl_formula": fixed, "atomic_predicates": P}).time_unit == "s"


def test_steps_spec_with_explicit_unit_and_no_mission_is_an_error() -> None:
    with pytest.raises(SpecError, match="time step"):
        parse_spec({"stl_formula": "F[0, 5 s] a", "atomic_predicates": P, "time_unit": "step"})


def test_next_in_seconds_is_one_mission_step() -> None:
    spec = parse_spec(
        {"stl_formula": "X a", "atomic_predicates": P, "time_unit": "s"}, time_step_s=0.5
    )
    assert spec.formula == parse_formula("F[0.5,0.5] a", predicates=P)


def test_named_constant_bounds() -> None:
    preds = {**P, "t_end": "40", "tau": "2"}
    same_f = parse_formula("alw_[0, t_end - tau] a", predicates=preds)
    assert same_f == parse_formula("G[0,38] a", predicates=preds)


# --------------------------------------------------------------------------- semantics

N, U = 24, 5


def _traces(seed: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {v: rng.integers(0, 2, N).astype(float) for v in ("x", "y", "vx", "vy")}


def _holds(text: str, sig: dict[str, np.ndarray]) -> bool:
    f = parse_formula(text, predicates=P)
    return bool(robustness(f, sig, horizon_steps=N - 1)[0] > 0)


def _until(a: np.ndarray, b: np.ndarray, lo: int, hi: int) -> bool:
    return any(b[k] and all(a[: k + 1]) for k in range(lo, hi + 1))


@pytest.mark.parametrize("seed", range(60))
def test_derived_operators_mean_their_definitions(seed: int) -> None:
    sig = _traces(seed)
    a, b = sig["x"] >= 0.5, sig["y"] >= 0.5
    release = all(b[k] or any(a[: k + 1]) for k in range(1, U + 1))
    assert _holds("a R[1,5] b", sig) == release
    assert _holds("a W[1,5] b", sig) == (_until(a, b, 1, U) or all(a[: U + 1]))
    assert _holds("X a", sig) == bool(a[1])
    assert _holds("next (a xor b)", sig) == bool(a[1] != b[1])
    assert _holds("a ==> X b", sig) == bool(not a[0] or b[1])
    assert _holds("a <==> b", sig) == bool(a[0] == b[0])


@pytest.mark.parametrize("value", [-3.5, -2.0, -1.0, 0.0, 0.5, 2.0, 2.5, 4.0])
def test_abs_band_means_abs(value: float) -> None:
    sig = {"x": np.array([value]), "y": np.array([0.0])}
    for op, want in (
        ("<", abs(value - 1) < 2),
        ("<=", abs(value - 1) <= 2),
        (">", abs(value - 1) > 2),
    ):
        f = parse_formula(f"abs(x - 1) {op} 2")
        rho = robustness(f, sig, horizon_steps=0)[0]
        assert (rho > 0 or (rho == 0 and op == "<=")) == want


def test_entries_read_in_the_spec_unit() -> None:
    spec = parse_spec(
        {"stl_formula": "G[0, 10 s] near", "atomic_predicates": {"near": "F[0, 5 s] x >= 1"}}
    )
    assert spec.time_unit == "s"
    entries = parse_entries(spec.predicate_dict(), time_unit=spec.time_unit)
    assert entries["near"] == parse_formula("F[0,5] x >= 1")
