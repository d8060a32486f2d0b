"""Input budgets of specs: expanded size on the DAG, one depth limit, numbers, text sizes.

Every hostile spec of issue 18 must be refused with a ``SpecError`` that is also a
``BudgetError`` naming the setting (or a plain ``SpecError`` for a malformed number),
never a RecursionError, OverflowError or ZeroDivisionError, and never an echo of a huge
input. Expected sizes are computed here by closed forms or by independent recursion.
"""

from __future__ import annotations

import json
from functools import partial
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stl_preflight.config import InputLimits
from stl_preflight.errors import BudgetError, SpecBudgetError, SpecError
from stl_preflight.stl.ast import BinOp, Expr, Formula, Neg, Num, Predicate, Var, children
from stl_preflight.stl.budget import formula_size
from stl_preflight.stl.decompose import decompose
from stl_preflight.stl.parser import parse_entries, parse_formula, parse_spec
from stl_preflight.stl.printer import to_text
from stl_preflight.stl.robustness import robustness_at
from tests.stl.strategies import formulas

LIMITS = InputLimits()


def _doubling(n: int) -> dict[str, Any]:
    """``p_i = p_{i+1} & p_{i+1}`` for i < n, ``p_n = x >= 1``; the formula ``G[0,5] p0``."""
    preds = {f"p{i}": f"p{i + 1} & p{i + 1}" for i in range(n)}
    preds[f"p{n}"] = "x >= 1"
    return {"stl_formula": "G[0,5] p0", "atomic_predicates": preds}


def _doubling_nodes(n: int) -> int:
    """Closed form of the expanded size of :func:`_doubling`.

    ``Ref(p_n)`` is 4 nodes (Ref, Predicate, Var, Num); ``Ref(p_i)`` is the Ref, the And
    and twice ``Ref(p_{i+1})``: R_i = 2 R_{i+1} + 2, so R_i + 2 = 6·2^(n-i); the ``G`` adds 1.
    """
    return 6 * 2**n - 2 + 1


# --------------------------------------------------------------------------- DAG size


def test_doubling_predicates_are_refused_with_the_exact_expanded_size() -> None:
    with pytest.raises(SpecBudgetError) as err:
        parse_spec(_doubling(40))
    assert err.value.setting == "max_formula_nodes"
    assert err.value.estimate == _doubling_nodes(40)  # 6.6e12, counted without expanding
    assert err.value.limit == LIMITS.max_formula_nodes
    assert isinstance(err.value, BudgetError) and err.value.fix
    assert "6.6e+12" in str(err.value) and "max_formula_nodes" in str(err.value)


def test_shared_predicates_within_the_budget_are_fine() -> None:
    spec = parse_spec(_doubling(9))
    assert formula_size(spec.formula).nodes == _doubling_nodes(9) <= LIMITS.max_formula_nodes
    # p0 means x >= 1: the decomposition is one piece (512 copies, deduplicated)
    assert [s.text for s in decompose(spec, 1).subformulas] == ["G[0,5] p9"]


def _count(n: Formula | Expr) -> tuple[int, int]:
    """Expanded nodes and depth by plain recursion (the definition, not the DAG walk)."""
    if isinstance(n, (Num, Var)):
        kids: tuple[Formula | Expr, ...] = ()
    elif isinstance(n, Neg):
        kids = (n.arg,)
    elif isinstance(n, BinOp):
        kids = (n.left, n.right)
    elif isinstance(n, Predicate):
        kids = (n.lhs, n.rhs)
    else:
        kids = children(n)
    sizes = [_count(k) for k in kids]
    return 1 + sum(s for s, _ in sizes), 1 + max((d for _, d in sizes), default=0)


@settings(max_examples=150, deadline=None)
@given(formulas(max_depth=4))
def test_dag_size_equals_the_recursive_definition(f: Formula) -> None:
    size = formula_size(f)
    assert (size.nodes, size.depth) == _count(f)


def test_ten_thousand_way_or_is_refused() -> None:
    text = " | ".join(f"x >= {i}" for i in range(10_000))
    with pytest.raises(SpecBudgetError) as err:
        parse_spec({"stl_formula": text})
    assert err.value.setting == "max_spec_chars"
    assert err.value.estimate == len(text) + len("stl_formula")
    roomy = InputLimits(max_spec_chars=10**6)
    with pytest.raises(SpecBudgetError) as err:
        parse_spec({"stl_formula": text}, limits=roomy)
    # one Or and 10,000 comparisons of a Var and a Num
    assert err.value.setting == "max_formula_nodes" and err.value.estimate == 1 + 3 * 10_000


# --------------------------------------------------------------------------- depth

DEEP = {
    "not": lambda n: "!" * n + "x >= 1",
    "paren": lambda n: "(" * n + "x >= 1" + ")" * n,
    "always": lambda n: "G[0,1] " * n + "x >= 1",
    "implies": lambda n: " -> ".join(["x >= 1"] * n),
    "until": lambda n: " U[0,1] ".join(["x >= 1"] * n),
    "iff": lambda n: " <-> ".join(["x >= 1"] * n),
    "prefix-until": lambda n: "U[0,1](x >= 1, " * n + "x >= 1" + ")" * n,
    "and-or": lambda n: "(x >= 1 & (y >= 1 | " * (n // 2) + "x >= 1" + "))" * (n // 2),
    "minus": lambda n: "-" * n + "x >= 1",
    "power-parens": lambda n: "(" * n + "x" + ")" * n + " >= 1",
    "sum": lambda n: " + ".join(["x"] * n) + " >= 1",
}


@pytest.mark.parametrize("kind", sorted(DEEP))
@pytest.mark.parametrize("n", [150, 1000, 5000])
def test_deep_nesting_is_a_budget_error_not_a_recursion_error(kind: str, n: int) -> None:
    with pytest.raises(SpecBudgetError) as err:
        parse_spec({"stl_formula": DEEP[kind](n)}, limits=InputLimits(max_spec_chars=10**6))
    assert err.value.code == "too_deep" and err.value.setting == "max_nesting_depth"
    assert err.value.fix and "max_nesting_depth = 100" in str(err.value)


def test_predicate_chains_count_across_entries() -> None:
    preds = {f"p{i}": f"!p{i + 1}" for i in range(300)}
    preds["p300"] = "x >= 1"
    with pytest.raises(SpecBudgetError) as err:
        parse_spec({"stl_formula": "p0", "atomic_predicates": preds})
    assert err.value.setting == "max_nesting_depth" and "atomic_predicates" in err.value.where


def _deep_caller(levels: int, fn: Any) -> Any:
    """``fn()`` called from ``levels`` frames down (a server's stack is not empty)."""
    return fn() if levels == 0 else _deep_caller(levels - 1, fn)


def test_at_the_limit_every_recursive_pass_still_works() -> None:
    """The deepest accepted formula goes through printer, decomposition and robustness
    with 150 frames of caller stack: the limit leaves them room below Python's 1000."""
    # 98 Nots over x >= 1: 98 levels, the comparison one, its Var and Num one: 100
    accepted = parse_spec({"stl_formula": "!" * 98 + "x >= 1"})
    assert formula_size(accepted.formula).depth == LIMITS.max_nesting_depth
    with pytest.raises(SpecBudgetError):
        parse_spec({"stl_formula": "!" * 99 + "x >= 1"})
    alternating = parse_spec({"stl_formula": DEEP["and-or"](94)})
    signals = {"x": np.array([2.0, 0.0]), "y": np.array([0.0, 0.0])}
    for spec in (accepted, alternating):
        f = spec.formula
        assert parse_formula(_deep_caller(150, partial(to_text, f))) == f
        _deep_caller(150, partial(decompose, spec, 2))
        _deep_caller(
            150,
            partial(
                robustness_at, f, signals, t=0, time_unit="step", time_step_s=1.0, horizon_steps=1
            ),
        )
    # 98 negations of x >= 1 at x = 2: an even count, so robustness is 2 - 1
    value = robustness_at(
        accepted.formula,
        {"x": np.array([2.0]), "y": np.array([0.0])},
        t=0,
        time_unit="step",
        time_step_s=1.0,
        horizon_steps=0,
    )
    assert value == pytest.approx(1.0)


# --------------------------------------------------------------------------- numbers


@pytest.mark.parametrize(
    ("text", "code", "setting"),
    [
        ("x^2^2^2^2^2 <= 1", "bad_exponent", "max_exponent"),  # x^65536
        ("x^2^2^2^2^2^2^2^2^2^2^2^2 <= 1", "bad_exponent", "max_exponent"),
        ("2^2^2^2^2^2 <= x", "bad_exponent", "max_exponent"),
        ("x^(-20) <= 1", "bad_exponent", "max_exponent"),
        ("2^x <= 1", "bad_exponent", None),
        ("1e300^16 <= x", "bad_number", None),
        ("1e300 * 1e300 <= x", "bad_number", None),
        ("x <= 1/0", "bad_number", None),
        ("x/(2 - 2) <= 1", "bad_number", None),
        ("(-8)^0.5 <= x", "bad_number", None),
    ],
)
def test_exponents_and_constants_never_overflow(text: str, code: str, setting: str | None) -> None:
    with pytest.raises(SpecError) as err:
        parse_spec({"stl_formula": f"G[0,5]({text})"})
    assert err.value.code == code and err.value.fix
    assert getattr(err.value, "setting", None) == setting


def test_powers_within_the_budget_parse() -> None:
    f = parse_formula("x^2^2^2 <= 1")  # x^(2^(2^2)) = x^16
    assert isinstance(f, Predicate)
    signals = {"x": np.array([2.0]), "y": np.array([0.0])}
    value = robustness_at(f, signals, t=0, time_unit="step", time_step_s=1.0, horizon_steps=0)
    assert value == 1.0 - 2.0**16


# --------------------------------------------------------------------------- text sizes and echoes


def test_huge_formula_is_refused_before_it_is_read() -> None:
    text = "G " + "a" * 10_000_000
    with pytest.raises(SpecBudgetError) as err:
        parse_spec({"stl_formula": text})
    assert err.value.setting == "max_spec_chars"
    assert err.value.estimate == len(text) + len("stl_formula")
    assert len(str(err.value)) < 1000


def test_predicate_texts_and_names_count_towards_the_size() -> None:
    preds = {f"p{i}": "x >= 1 & " * 200 + "x >= 1" for i in range(40)}
    with pytest.raises(SpecBudgetError, match="max_spec_chars"):
        parse_spec({"stl_formula": "p0", "atomic_predicates": preds})
    names = {f"p{i}_{'n' * 1000}": "x >= 1" for i in range(100)}
    with pytest.raises(SpecBudgetError, match="max_spec_chars"):
        parse_spec({"stl_formula": "x >= 1", "atomic_predicates": names})


def test_unknown_names_are_echoed_as_short_excerpts() -> None:
    name = "zq" * 15_000
    preds = {f"entry{i}_{'n' * 80}": "x >= 1" for i in range(100)}
    with pytest.raises(SpecError) as err:
        parse_spec(
            {"stl_formula": f"G[0,5] {name} & entry0_{'n' * 80}", "atomic_predicates": preds}
        )
    text = str(err.value)
    assert err.value.code == "unknown_name" and err.value.position == 7
    assert name not in text and len(text) < 3000
    assert "30,000 characters" in text and "(70 more)" in text


def test_error_window_points_at_the_position_in_a_long_line() -> None:
    text = "x >= 1 & " * 1000 + "x >= 1 & )" + " & x >= 1" * 1000
    with pytest.raises(SpecError) as err:
        parse_spec({"stl_formula": text}, limits=InputLimits(max_spec_chars=10**6))
    lines = str(err.value).splitlines()
    shown, caret = lines[1], lines[2]
    assert len(shown) < 200
    assert shown[caret.index("^")] == ")"


def test_deep_json_and_deep_values_are_refused() -> None:
    with pytest.raises(SpecBudgetError, match="max_nesting_depth"):
        parse_spec('{"stl_formula": ' + "[" * 100_000 + "]" * 100_000 + "}")
    nested: Any = "x"
    for _ in range(5000):
        nested = [nested]
    with pytest.raises(SpecError, match="expected a text") as err:
        parse_spec({"stl_formula": "G a", "atomic_predicates": {"a": nested}})
    assert len(str(err.value)) < 500
    with pytest.raises(SpecError, match="unknown key") as err:
        parse_spec(json.dumps({"k" * 100_000: 1, "stl_formula": "x >= 1"}))
    assert len(str(err.value)) < 500


def test_parse_entries_reads_each_entry_once_like_parse_formula() -> None:
    """The lint's one-pass entry parse gives what parsing each name on its own gives."""
    preds = {"a": "x >= 1 & b", "b": "y <= 2", "speed2": "vx^2 + vy^2", "c": "speed2 <= 1"}
    parsed = parse_entries(preds)
    assert parsed["speed2"] == parse_formula("vx^2 + vy^2 <= 0").lhs  # type: ignore[union-attr]
    for name in ("a", "b", "c"):
        ref = parse_formula(name, predicates=preds)
        assert parsed[name] == ref.body  # type: ignore[union-attr]
    many = {f"p{i}": "x >= 1" for i in range(40)} | _doubling(30)["atomic_predicates"]
    with pytest.raises(SpecBudgetError, match="max_formula_nodes"):
        parse_entries(many)


_HOSTILE = ["!", "(", ")", "G[0,1] ", "F[0,1] ", " U[0,1] ", " -> ", " <-> ", " & ", " | ", "-"]
_HOSTILE += ["x", " >= ", "1", "^2", "^", "p", "q", "1e300", " * ", "/0", "[", "]"]


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(_HOSTILE), st.integers(1, 400)), min_size=1, max_size=8))
def test_repeated_hostile_pieces_give_a_tree_or_a_spec_error(parts: list[tuple[str, int]]) -> None:
    """Long runs of one piece (the shapes of issue 18): a parse or a SpecError with a fix,
    never RecursionError/OverflowError/ZeroDivisionError; what parses prints and decomposes."""
    text = "".join(piece * times for piece, times in parts)
    preds = {"p": "q & q", "q": "x >= 1 | y <= 2"}
    try:
        spec = parse_spec({"stl_formula": text, "atomic_predicates": preds})
    except SpecError as exc:
        assert exc.fix
        return
    assert parse_formula(to_text(spec.formula), predicates=preds) == spec.formula
    decompose(spec, 2)
