"""Parser: the exact trees it builds, precedence, name resolution, and its error messages."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stl_preflight.errors import SpecError
from stl_preflight.stl import (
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
    parse_formula,
    parse_spec,
    parse_state_predicate,
    to_text,
)

x, y, vx = Var("x"), Var("y"), Var("vx")
P = {"a": "x <= 1", "b": "y <= 1", "c": "x >= 9"}
A = Ref("a", Predicate(x, "<=", Num(1.0)))
B = Ref("b", Predicate(y, "<=", Num(1.0)))
C = Ref("c", Predicate(x, ">=", Num(9.0)))
H = Interval(0.0, None)
I5 = Interval(0.0, 5.0)


def f(text: str, **kw: object) -> object:
    return parse_formula(text, predicates=P, **kw)  # type: ignore[arg-type]


# ------------------------------------------------------------------ trees and precedence


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("a & b & c", And((A, B, C))),
        ("(a & b) & c", And((And((A, B)), C))),
        ("a | b & c", Or((A, And((B, C))))),
        ("G[0,5] a & b", And((Always(I5, A), B))),
        ("G[0,5](a & b)", Always(I5, And((A, B)))),
        ("!a & b", And((Not(A), B))),
        ("F[0,5] G[0,5] a", Eventually(I5, Always(I5, A))),
        ("a U[0,5] b U c", Until(I5, A, Until(H, B, C))),
        ("a U[0,5] b & c", And((Until(I5, A, B), C))),
        ("G[0,5] a U b", Until(H, Always(I5, A), B)),
        ("a -> b", Or((Not(A), B))),
        ("a -> b -> c", Or((Not(A), Or((Not(B), C))))),
        ("a | b -> c", Or((Not(Or((A, B))), C))),
        ("a <-> b", And((Or((Not(A), B)), Or((A, Not(B)))))),
        ("a -> b <-> c", And((Or((Not(Or((Not(A), B))), C)), Or((Or((Not(A), B)), Not(C)))))),
        ("true & false", And((BoolConst(True), BoolConst(False)))),
        ("G a", Always(H, A)),
        ("F[2,7) a", Eventually(Interval(2.0, 7.0, hi_open=True), A)),
        ("G[1.5,2.5] a", Always(Interval(1.5, 2.5), A)),
        ("!!a", Not(Not(A))),
    ],
)
def test_formula_trees(text: str, tree: object) -> None:
    assert f(text) == tree


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("x = 9", Predicate(x, "==", Num(9.0))),
        ("x >= -1", Predicate(x, ">=", Num(-1.0))),
        ("-x <= 1", Predicate(Neg(x), "<=", Num(1.0))),
        ("-x^2 <= 1", Predicate(Neg(BinOp("^", x, Num(2.0))), "<=", Num(1.0))),
        ("-2^2 <= x", Predicate(Neg(BinOp("^", Num(2.0), Num(2.0))), "<=", x)),
        ("x^2^3 <= 1", Predicate(BinOp("^", x, BinOp("^", Num(2.0), Num(3.0))), "<=", Num(1.0))),
        ("2x <= 1", Predicate(BinOp("*", Num(2.0), x), "<=", Num(1.0))),
        ("2 x y <= 1", Predicate(BinOp("*", BinOp("*", Num(2.0), x), y), "<=", Num(1.0))),
        ("2(x + 1) <= 1", Predicate(BinOp("*", Num(2.0), BinOp("+", x, Num(1.0))), "<=", Num(1.0))),
        ("x - y - 1 < 0", Predicate(BinOp("-", BinOp("-", x, y), Num(1.0)), "<", Num(0.0))),
        ("x / 2 > 1e-3", Predicate(BinOp("/", x, Num(2.0)), ">", Num(0.001))),
        ("1 <= x <= 4", And((Predicate(Num(1.0), "<=", x), Predicate(x, "<=", Num(4.0))))),
        (
            "0 < x < y < 4",
            And((Predicate(Num(0.0), "<", x), Predicate(x, "<", y), Predicate(y, "<", Num(4.0)))),
        ),
        ("(x + 1) <= 3", Predicate(BinOp("+", x, Num(1.0)), "<=", Num(3.0))),
        ("((x)) <= 3", Predicate(x, "<=", Num(3.0))),
        ("(x <= 3)", Predicate(x, "<=", Num(3.0))),
        ("dx/dt >= 0", Predicate(vx, ">=", Num(0.0))),
        ("d (x) / dt >= 0", Predicate(vx, ">=", Num(0.0))),
        ("x_dot + xdot + ẋ + x' + v_x + vel_x >= 0", None),
    ],
)
def test_comparison_trees(text: str, tree: object) -> None:
    got = f(text)
    if tree is None:  # every spelling is vx
        assert isinstance(got, Predicate)
        from stl_preflight.stl import expr_vars

        assert expr_vars(got.lhs) == {"vx"}
    else:
        assert got == tree


def test_parenthesised_comparison_inside_formula() -> None:
    assert f("((x + 1) <= 3 & a)") == And((Predicate(BinOp("+", x, Num(1.0)), "<=", Num(3.0)), A))
    assert f("!(x >= 1)") == Not(Predicate(x, ">=", Num(1.0)))
    assert f("(a) & ((b))") == And((A, B))


# ------------------------------------------------------------------ names


def test_spec_fields() -> None:
    spec = parse_spec(
        {
            "STL_formula": "G[0,60] !o1 & F[0,60] g1",
            "Atomic_Predicates": {"o1": "x >= 1 & x <= 4", "g1": "x >= 9", "spare": 3},
            "TIME_UNIT": "Seconds",
        }
    )
    assert spec.time_unit == "s"
    assert spec.predicates == (("o1", "x >= 1 & x <= 4"), ("g1", "x >= 9"), ("spare", "3"))
    assert spec.source == "G[0,60] !o1 & F[0,60] g1"
    o1 = Ref("o1", And((Predicate(x, ">=", Num(1.0)), Predicate(x, "<=", Num(4.0)))))
    assert spec.formula == And(
        (
            Always(Interval(0, 60), Not(o1)),
            Eventually(Interval(0, 60), Ref("g1", Predicate(x, ">=", Num(9.0)))),
        )
    )


def test_bare_formula_string_as_spec() -> None:
    spec = parse_spec("F[0,10] x >= 9")
    assert spec.formula == Eventually(Interval(0, 10), Predicate(x, ">=", Num(9.0)))
    assert spec.time_unit == "step" and spec.predicates == ()


def test_predicates_shadow_regions_and_regions_resolve() -> None:
    regions: dict[str, Formula] = {"home": Predicate(x, "<=", Num(1.0)), "a": BoolConst(False)}
    got = parse_formula("F home & a", predicates=P, regions=regions)
    assert got == And((Eventually(H, Ref("home", regions["home"])), A))


def test_predicate_referencing_predicate_keeps_refs() -> None:
    spec = parse_spec(
        {"stl_formula": "G safe", "atomic_predicates": {"o1": "x <= 1", "safe": "!o1"}}
    )
    assert spec.formula == Always(H, Ref("safe", Not(Ref("o1", Predicate(x, "<=", Num(1.0))))))


def test_expression_aliases() -> None:
    preds = {"vx": "dx/dt", "dist": "x + y", "d2": "2*dist", "pos": "px"}
    assert parse_formula("vx <= 1", predicates=preds) == Predicate(vx, "<=", Num(1.0))
    assert parse_formula("d2 <= 1", predicates=preds) == Predicate(
        BinOp("*", Num(2.0), BinOp("+", x, y)), "<=", Num(1.0)
    )
    assert parse_formula("pos >= 2", predicates=preds) == Predicate(x, ">=", Num(2.0))
    # an alias named like a variable for itself is fine, also self-referencing
    assert parse_formula("x <= 1", predicates={"x": "x"}) == Predicate(x, "<=", Num(1.0))


def test_state_vars_parameter() -> None:
    got = parse_formula("z >= 1 & vz <= 0", state_vars=("x", "y", "z", "vx", "vy", "vz"))
    assert got == And((Predicate(Var("z"), ">=", Num(1.0)), Predicate(Var("vz"), "<=", Num(0.0))))
    with pytest.raises(SpecError, match="unknown variable 'z'") as info:
        parse_formula("z >= 1")
    assert "x, y, vx, vy" in (info.value.fix or "")


def test_parse_state_predicate() -> None:
    assert parse_state_predicate("x >= 7 & y <= 2", ("x", "y")) == And(
        (Predicate(x, ">=", Num(7.0)), Predicate(y, "<=", Num(2.0)))
    )
    with pytest.raises(SpecError, match="temporal operator") as info:
        parse_state_predicate("F[0,5] x >= 7", ("x", "y"))
    assert info.value.code == "temporal_in_state_predicate"
    with pytest.raises(SpecError, match="unknown name"):
        parse_state_predicate("o1", ("x", "y"))


# ------------------------------------------------------------------ errors


def test_error_text_shows_position_and_fix() -> None:
    with pytest.raises(SpecError) as info:
        parse_spec(
            {
                "stl_formula": "G[0,10](!o1 & !o3)",
                "atomic_predicates": {"o1": "x <= 1", "o2": "y <= 1"},
            }
        )
    text = str(info.value)
    assert text.splitlines()[:3] == [
        "stl_formula, character 15: unknown name 'o3'",
        "  G[0,10](!o1 & !o3)",
        "                 ^",
    ]
    assert "Fix:" in text and "o1, o2" in text and "x, y, vx, vy" in text


def test_unknown_name_suggests_close_match_and_case() -> None:
    with pytest.raises(SpecError) as info:
        parse_formula("F goal1", predicates={"goal_1": "x >= 9", "o1": "x <= 1"})
    assert (info.value.fix or "").startswith("did you mean 'goal_1'?")
    with pytest.raises(SpecError) as info:
        parse_formula("F G1", predicates={"g1": "x >= 9"})
    assert (info.value.fix or "").startswith("did you mean 'g1'?")


@pytest.mark.parametrize(
    ("spec", "where", "message"),
    [
        ({"stl_formula": 5}, "stl_formula", "expected a text"),
        (
            {"stl_formula": "F a", "atomic_predicates": ["a"]},
            "atomic_predicates",
            "must be an object",
        ),
        (
            {"stl_formula": "F a", "atomic_predicates": {"a": {"x": 1}}},
            "atomic_predicates['a']",
            "expected a text",
        ),
        (
            {"stl_formula": "F a", "atomic_predicates": {"my goal!": "x >= 1"}},
            "atomic_predicates",
            "not a usable",
        ),
        (
            {"stl_formula": "F G", "atomic_predicates": {"G": "x >= 1"}},
            "atomic_predicates",
            "not a usable",
        ),
        ({"stl_formula": "F a", "atomic_predicates": {"a": ""}}, "atomic_predicates['a']", "empty"),
        ("[1, 2]", "spec", "must be a JSON object"),
        ('{"stl_formula": "F a",}', "spec", "not valid JSON"),
    ],
)
def test_bad_spec_values(spec: object, where: str, message: str) -> None:
    with pytest.raises(SpecError, match=message) as info:
        parse_spec(spec)  # type: ignore[arg-type]
    assert info.value.where == where


def test_json_list_is_not_a_spec() -> None:
    with pytest.raises(SpecError, match="must be a JSON object"):
        parse_spec([1, 2])  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("text", "position", "message"),
    [
        ("(a & b", 0, "never closed"),
        ("G[0,5] (a & (b | c)", 7, "never closed"),
        ("((x + 1) <= 3", 0, "never closed"),
        ("G[0,5 a", 6, "expected ']'"),
        ("F[0,10 a", 7, "expected ']'"),
        ("a & b)", 5, "unmatched ')'"),
        ("a &", 3, "ends after '&'"),
        ("a b", 2, "unexpected 'b'"),
        ("x >= ", 5, "ends after '>='"),
        ("G[0;] a", 4, "expected a number"),
        ("G[inf,5] a", 2, "cannot start at infinity"),
        ("G[0 10] a", 4, "expected ','"),
        ("x >= 1 <= 0", 7, "point one way"),
        ("a >= 1", 0, "'a' is a formula, not a number"),
        ("a + 1 <= 2", 0, "'a' is a formula, not a number"),
        ("x <= a", 5, "'a' is a formula, not a number"),
        ("$", 0, "unexpected character '$'"),
        ("\\foo a", 0, "unknown command"),
        ("G[0,5]", 6, "has no formula"),
        ("exp(x) <= 1", 0, "functions such as exp"),
        ("1 <= 2 x <= 3", 7, "ambiguous '2 x'"),
    ],
)
def test_syntax_errors(text: str, position: int, message: str) -> None:
    with pytest.raises(SpecError, match=re.escape(message)) as info:
        f(text)
    assert info.value.position == position
    assert info.value.where == "stl_formula"
    assert info.value.fix


def test_cycle_through_three_entries() -> None:
    with pytest.raises(SpecError, match="cyclic definition: p -> q -> r -> p") as info:
        parse_spec(
            {"stl_formula": "F p", "atomic_predicates": {"p": "q", "q": "r & x >= 1", "r": "!p"}}
        )
    assert info.value.code == "cycle" and info.value.where == "atomic_predicates['r']"


def test_self_reference_is_a_cycle() -> None:
    with pytest.raises(SpecError, match="cyclic definition: p -> p"):
        parse_spec({"stl_formula": "F p", "atomic_predicates": {"p": "p & x >= 1"}})


def test_time_units() -> None:
    for unit, want in [
        ("step", "step"),
        ("Steps", "step"),
        ("s", "s"),
        ("sec", "s"),
        ("seconds", "s"),
        (None, "step"),
    ]:
        assert (
            parse_spec({"stl_formula": "F a", "atomic_predicates": P, "time_unit": unit}).time_unit
            == want
        )


def test_deep_nesting_is_a_spec_error_not_a_crash() -> None:
    with pytest.raises(SpecError) as info:
        f("(" * 400 + "a" + ")" * 400)
    assert info.value.code == "too_deep"
    assert f("(" * 40 + "a" + ")" * 40) == A


def test_duplicate_keys_after_case_folding() -> None:
    with pytest.raises(SpecError, match="stl_formula twice"):
        parse_spec({"stl_formula": "F a", "STL_Formula": "G a"})


def test_membership_ranges() -> None:
    assert f("x in [1, 4)") == And((Predicate(Num(1.0), "<=", x), Predicate(x, "<", Num(4.0))))
    assert f("x ∈ (0, 2]") == And((Predicate(Num(0.0), "<", x), Predicate(x, "<=", Num(2.0))))


def test_latex_operators() -> None:
    got = f(r"\square_{[0,10)} \neg a \wedge \Diamond_{[0,5]} b \vee a \mathcal{U}_{[0,3]} c")
    assert got == Or(
        (
            And((Always(Interval(0.0, 10.0, hi_open=True), Not(A)), Eventually(I5, B))),
            Until(Interval(0.0, 3.0), A, C),
        )
    )


_PIECES = ["a", "b", "x", "vx", "G", "F", "U", "!", "&", "|", "->", "(", ")", "[", "]", ","]
_PIECES += ["0", "2.5", "-", "*", "^", "<=", ">", "=", "!=", "in", "inf", "_", "sqrt", "dx/dt", "∧"]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_PIECES), max_size=12), st.booleans())
def test_any_text_gives_a_tree_or_a_spec_error_with_a_fix(parts: list[str], spaced: bool) -> None:
    text = (" " if spaced else "").join(parts)
    try:
        got = parse_formula(text, predicates={**P, "d": "x + y"})
    except SpecError as exc:
        assert exc.fix
        assert exc.position is None or 0 <= exc.position <= len(text)
        return
    assert parse_formula(to_text(got), predicates={**P, "d": "x + y"}) == got


@pytest.mark.parametrize(
    ("text", "parts"),
    [
        ("G[0,30] !o1 & !o2", [("G[0,30]", "!o1", "&", "!o2")]),
        ("always[0,30] not o1 and not o2", [("always[0,30]", "not o1", "and", "not o2")]),
        ("G[0,5] F[0,2] o1 | o2 & o1", [("G[0,5]", "F[0,2] o1", "|", "o2 & o1")]),
        ("G[0,5] o1 -> o2", [("G[0,5]", "o1", "->", "o2")]),
        ("F[0,5] o1 U[0,3] o2", [("F[0,5]", "o1", "U[0,3]", "o2")]),
        ("G[0,30](!o1 & !o2)", []),
        ("(G[0,30] !o1) & !o2", []),
        ("G[0,30] !o1 & F[0,30] o2", []),  # a temporal right side: two conjuncts
        ("!o1 & G[0,30] !o2", []),
    ],
)
def test_loose_temporal_operators_are_recorded(text: str, parts: list[tuple[str, ...]]) -> None:
    spec = parse_spec({"stl_formula": text, "atomic_predicates": {"o1": "x >= 1", "o2": "y >= 1"}})
    assert [lt.parts(text) for lt in spec.loose] == parts
