"""The printer is the parser's inverse: parse(to_text(f)) == f, and its text is canonical."""

from __future__ import annotations

import re

import pytest
from hypothesis import HealthCheck, given, settings
from strategies import NAMED, PREDICATE_TEXTS, exprs, formulas, specs, state_formulas

from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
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
    children,
    refs,
    walk,
)
from stl_preflight.stl.parser import parse_formula, parse_spec
from stl_preflight.stl.printer import expr_text, num_text, to_spec_dict, to_text
from stl_preflight.stl.sugar import iff, implies

P = PREDICATE_TEXTS
_SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _reparse(f: Formula) -> Formula:
    return parse_formula(to_text(f), predicates=P)


def _valid(f: Formula) -> bool:
    """The AST invariants the strategies promise."""
    return all(len(g.args) >= 2 for g in walk(f) if isinstance(g, (And, Or)))


@_SETTINGS
@given(formulas(max_depth=4))
def test_roundtrip_random_formulas(f: Formula) -> None:
    assert _valid(f)
    assert _reparse(f) == f


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(formulas(max_depth=3))
def test_printed_text_is_a_fixed_point(f: Formula) -> None:
    # equality ignores how an Or/And was written; the text does not: -> and <-> survive
    text = to_text(f)
    assert to_text(_reparse(f)) == text
    assert _arrows(f) == (len(re.findall(r"(?<!<)->", text)), text.count("<->"))


def _arrows(f: Formula) -> tuple[int, int]:
    """(implications, equivalences) the tree says were written (an independent count: an
    equivalence holds each side twice, counted once)."""
    if isinstance(f, Ref):
        return (0, 0)
    if isinstance(f, Or) and f.sugar == "->":
        a, b = _arrows(f.args[0]), _arrows(f.args[1])
        return (1 + a[0] + b[0], a[1] + b[1])
    if isinstance(f, And) and f.sugar == "<->":
        first = f.args[0]
        assert isinstance(first, Or)
        a, b = _arrows(first.args[0]), _arrows(first.args[1])
        return (a[0] + b[0], 1 + a[1] + b[1])
    counts = [_arrows(c) for c in children(f)]
    return (sum(c[0] for c in counts), sum(c[1] for c in counts))


@_SETTINGS
@given(formulas(max_depth=4))
def test_printed_text_has_no_loose_temporal(f: Formula) -> None:
    # the canonical text never has the shape the lint's temporal-precedence flags
    assert parse_spec({"stl_formula": to_text(f), "atomic_predicates": dict(P)}).loose == ()


@_SETTINGS
@given(state_formulas(max_depth=3, names=NAMED))
def test_roundtrip_state_formulas(f: Formula) -> None:
    assert _reparse(f) == f


@_SETTINGS
@given(exprs(max_depth=4))
def test_roundtrip_expressions(e: object) -> None:
    f = Predicate(e, "<=", Num(1.0))  # type: ignore[arg-type]
    assert _reparse(f) == f


@settings(max_examples=100, deadline=None)
@given(specs(max_depth=3))
def test_roundtrip_specs(spec: dict[str, object]) -> None:
    parsed = parse_spec(spec)
    assert to_text(parsed.formula) == spec["stl_formula"]
    again = to_spec_dict(parsed.formula, parsed.predicate_dict())
    assert parse_spec(again).formula == parsed.formula


a, b, c = (Ref(n, NAMED[n]) for n in ("o1", "g1", "left"))
x, y = Var("x"), Var("y")
I10 = Interval(0.0, 10.0)


@pytest.mark.parametrize(
    ("formula", "text"),
    [
        (And((a, b, c)), "o1 & g1 & left"),
        (And((And((a, b)), c)), "(o1 & g1) & left"),
        (And((a, And((b, c)))), "o1 & (g1 & left)"),
        (Or((And((a, b)), c)), "(o1 & g1) | left"),
        (And((Or((a, b)), c)), "(o1 | g1) & left"),
        (Always(Interval(0.0, 60.0), And((Not(a), Not(b)))), "G[0,60](!o1 & !g1)"),
        (Always(I10, Not(a)), "G[0,10] !o1"),
        (And((Always(I10, Not(a)), b)), "(G[0,10] !o1) & g1"),
        (And((Always(I10, Not(a)), Eventually(I10, b))), "G[0,10] !o1 & F[0,10] g1"),
        (Eventually(Interval(0.0, None), b), "F g1"),
        (Eventually(Interval(2.0, None), b), "F[2,inf] g1"),
        (Eventually(Interval(0.0, 5.0, hi_open=True), b), "F[0,5) g1"),
        (Eventually(I10, Always(Interval(0.0, 2.0), b)), "F[0,10] G[0,2] g1"),
        (Until(Interval(0.0, 5.0), Not(a), b), "!o1 U[0,5] g1"),
        (And((Until(I10, a, b), c)), "(o1 U[0,10] g1) & left"),
        (Until(I10, a, Until(I10, b, c)), "o1 U[0,10] (g1 U[0,10] left)"),
        (Until(I10, Always(I10, a), b), "(G[0,10] o1) U[0,10] g1"),
        (Not(Predicate(x, ">=", Num(1.0))), "!(x >= 1)"),
        (implies(a, b), "o1 -> g1"),
        (implies(Not(a), b), "!o1 -> g1"),
        (Or((Not(a), b)), "!o1 | g1"),
        (iff(a, b), "o1 <-> g1"),
        (implies(implies(a, b), c), "(o1 -> g1) -> left"),
        (implies(a, implies(b, c)), "o1 -> g1 -> left"),
        (implies(And((a, b)), c), "o1 & g1 -> left"),
        (iff(implies(a, b), c), "o1 -> g1 <-> left"),
        (implies(a, iff(b, c)), "o1 -> (g1 <-> left)"),
        (And((implies(a, b), c)), "(o1 -> g1) & left"),
        (Always(I10, implies(a, Eventually(I10, b))), "G[0,10](o1 -> F[0,10] g1)"),
        (implies(Always(I10, a), b), "(G[0,10] o1) -> g1"),
        (Predicate(BinOp("+", BinOp("*", Num(2.0), x), y), "<=", Num(3.0)), "2*x + y <= 3"),
        (Predicate(Var("vx"), "==", Num(0.5)), "vx == 0.5"),
        (Predicate(x, ">=", Num(-1.0)), "x >= -1"),
        (Predicate(Neg(Num(1.0)), "<=", x), "-(1) <= x"),
        (Predicate(BinOp("^", Num(-2.0), Num(2.0)), "<=", x), "(-2)^2 <= x"),
        (Predicate(Neg(BinOp("^", x, Num(2.0))), "<=", y), "-x^2 <= y"),
        (Predicate(BinOp("-", x, BinOp("-", y, Num(1.0))), "<", Num(0.0)), "x - (y - 1) < 0"),
        (Predicate(BinOp("*", x, BinOp("+", y, Num(1.0))), ">", Num(1e-07)), "x*(y + 1) > 1e-07"),
    ],
)
def test_canonical_text(formula: Formula, text: str) -> None:
    assert to_text(formula) == text
    assert parse_formula(text, predicates=P) == formula


def test_numbers_print_shortest() -> None:
    assert [num_text(v) for v in (1.0, -2.0, 0.5, 0.1, 1e20, -0.0)] == [
        "1",
        "-2",
        "0.5",
        "0.1",
        "1e+20",
        "0",
    ]
    assert expr_text(BinOp("^", Var("vx"), Num(2.0))) == "vx^2"
    with pytest.raises(ValueError, match="non-finite"):
        num_text(float("inf"))


def test_to_spec_dict_keeps_only_needed_predicates() -> None:
    preds = {
        "o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5",
        "o2": "x >= 6",
        "dist": "x + y",
        "near": "dist <= 3",
        "both": "o1 | near",
        "unused": "y <= 0",
    }
    spec = parse_spec({"stl_formula": "G[0,10] !both & F[0,5] o2", "atomic_predicates": preds})
    assert isinstance(spec.formula, And)
    piece = spec.formula.args[0]
    out = to_spec_dict(piece, preds, time_unit="s")
    assert out == {
        "stl_formula": "G[0,10] !both",
        "atomic_predicates": {k: preds[k] for k in ("o1", "dist", "near", "both")},
        "time_unit": "s",
    }
    # the sub-spec parses on its own to the same formula
    assert parse_spec(out).formula == piece
    # regions stay bare names
    region = Ref("school", Predicate(x, ">=", Num(7.0)))
    out2 = to_spec_dict(Always(I10, Not(region)), preds)
    assert out2["atomic_predicates"] == {} and refs(Always(I10, Not(region))) == {"school"}
