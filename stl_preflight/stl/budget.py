"""Input budgets of a parsed formula: its expanded size, its depth, its numbers.

Most passes over a formula (printer, decomposition, lint, tubes, the MILP encoders)
walk the *expanded* tree: a predicate reference means its body, wherever it is
referenced. The parser does not copy bodies: every reference to an ``atomic_predicates``
entry holds the one parsed body, so the parsed formula is a DAG whose size is linear in
the text. Expanded, it can be exponential (``p1 = "p2 & p2"``, ``p2 = "p3 & p3"``, …: 40
entries mean 2⁴⁰ leaves). So the budgets are measured here on the DAG, each distinct node
once (memoised by identity, iteratively: no recursion, whatever the depth):

    nodes(n) = 1 + Σ nodes(c)        depth(n) = 1 + max depth(c)     (c: children of n)

where a ``Ref`` has its body as child and a comparison its two expressions, and
expressions count too (``x + 1 <= 2`` is five nodes, three levels). The expanded node
count is exact, in time linear in the DAG, and refused above ``max_formula_nodes``; the
depth above ``max_nesting_depth`` (:class:`~stl_preflight.config.InputLimits`).

Numbers: every constant subexpression must evaluate to a finite real number (``1e300^16``
overflows, ``1/0`` divides by zero, ``(-8)^0.5`` is not real) and every exponent must be
a constant of magnitude at most ``max_exponent`` (``x^2^2^2^2`` is ``x^65536``): the
passes fold constants with Python floats, which raise on overflow, and evaluate powers on
arrays, where a huge exponent silently gives ``inf``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import TypeAlias

from stl_preflight.config import InputLimits
from stl_preflight.errors import SpecBudgetError, SpecError
from stl_preflight.stl.ast import BinOp, Expr, Formula, Neg, Num, Predicate, Var, children
from stl_preflight.stl.printer import expr_text

__all__ = ["FormulaSize", "check_formula", "check_texts", "formula_size", "too_deep"]

Node: TypeAlias = Formula | Expr


@dataclass(frozen=True)
class FormulaSize:
    """``nodes``: the node count of the expanded tree; ``depth``: its levels."""

    nodes: int
    depth: int


def _kids(n: Node) -> tuple[Node, ...]:
    if isinstance(n, (Num, Var)):
        return ()
    if isinstance(n, Neg):
        return (n.arg,)
    if isinstance(n, BinOp):
        return (n.left, n.right)
    if isinstance(n, Predicate):
        return (n.lhs, n.rhs)
    return children(n)


def formula_size(*roots: Node, memo: dict[int, FormulaSize] | None = None) -> FormulaSize:
    """The expanded size of ``roots`` (the largest node count and depth among them).

    Iterative post-order over the DAG, each distinct node visited once (by identity: the
    nodes are alive for the whole call, so their ids are unique); ``memo`` (node id → size)
    may be shared between calls over parts of one DAG.
    """
    memo = {} if memo is None else memo
    best = FormulaSize(0, 0)
    for root in roots:
        stack: list[tuple[Node, bool]] = [(root, False)]
        while stack:
            node, done = stack.pop()
            key = id(node)
            if key in memo and not done:
                continue
            kids = _kids(node)
            if not done:
                stack.append((node, True))
                stack.extend((k, False) for k in kids if id(k) not in memo)
                continue
            sizes = [memo[id(k)] for k in kids]
            memo[key] = FormulaSize(
                1 + sum(s.nodes for s in sizes), 1 + max((s.depth for s in sizes), default=0)
            )
        size = memo[id(root)]
        best = FormulaSize(max(best.nodes, size.nodes), max(best.depth, size.depth))
    return best


def too_deep(where: str, limit: int, depth: int | None = None) -> SpecBudgetError:
    """The refusal of a spec nested deeper than ``limit`` (``depth`` if it was measured;
    the parser stops at ``limit + 1`` without measuring further)."""
    levels = f"{depth:,}" if depth is not None else f"more than {limit}"
    return SpecBudgetError(
        f"the formula nests {levels} levels deep with its predicates resolved (brackets, "
        f"operators, predicate references and arithmetic each count one); the limit is "
        f"max_nesting_depth = {limit}",
        where=where,
        fix="flatten it: write long conjunctions as a & b & c rather than nesting them, "
        "and do not chain predicates that refer to one another many times over",
        code="too_deep",
        setting="max_nesting_depth",
        estimate=depth if depth is not None else limit + 1,
        limit=limit,
    )


def check_texts(texts: Mapping[str, str], limits: InputLimits) -> None:
    """Refuse a spec whose texts (``where`` → text) are longer than ``max_spec_chars``
    together; the ``where`` labels count too (they hold the predicate names)."""
    total = sum(len(w) + len(t) for w, t in texts.items())
    if total > limits.max_spec_chars:
        longest = max(texts, key=lambda k: len(texts[k]))
        raise SpecBudgetError(
            f"the spec's {len(texts):,} texts (the formula and the predicate entries, names "
            f"included) are {total:,} characters long, the longest {len(texts[longest]):,}; "
            f"the limit is max_spec_chars = {limits.max_spec_chars:,}",
            where=longest,
            fix="write the mission as a short formula over named predicates and map regions "
            "(a spec is usually a few hundred characters)",
            code="spec_too_long",
            setting="max_spec_chars",
            estimate=total,
            limit=limits.max_spec_chars,
        )


def check_formula(
    formula: Formula,
    limits: InputLimits,
    *,
    where: str = "stl_formula",
    entries: Iterable[Node] = (),
) -> FormulaSize:
    """Refuse ``formula`` (and the parsed ``entries`` of atomic_predicates, used or not)
    beyond the node, depth and exponent budgets; its size otherwise."""
    others = list(entries)
    memo: dict[int, FormulaSize] = {}
    size = formula_size(formula, memo=memo)
    extra = formula_size(*others, memo=memo)
    nodes, depth = max(size.nodes, extra.nodes), max(size.depth, extra.depth)
    if depth > limits.max_nesting_depth:
        raise too_deep(where, limits.max_nesting_depth, depth)
    if nodes > limits.max_formula_nodes:
        raise SpecBudgetError(
            f"the formula has {float(nodes):.3g} nodes with its predicate references "
            f"expanded (every operator, comparison, number and variable counts one); the "
            f"limit is max_formula_nodes = {limits.max_formula_nodes:,}",
            where=where,
            fix="use fewer, larger regions and predicates, and refer to each predicate "
            "directly instead of through entries that repeat one another",
            code="too_large",
            setting="max_formula_nodes",
            estimate=nodes,
            limit=limits.max_formula_nodes,
        )
    _check_numbers([formula, *others], limits, where)
    return FormulaSize(nodes, depth)


def _check_numbers(roots: list[Node], limits: InputLimits, where: str) -> None:
    """Every constant finite and real, every exponent a constant within ``max_exponent``,
    no division by a constant zero.

    Runs after the depth check, so the recursion of :func:`_const` is bounded.
    """
    seen: set[int] = set()
    values: dict[int, float | None] = {}
    stack: list[Node] = list(roots)
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, (Num, Var, Neg, BinOp)):
            _const(node, values, limits, where)
        stack.extend(_kids(node))


def _const(
    e: Expr, values: dict[int, float | None], limits: InputLimits, where: str
) -> float | None:
    """The value of ``e`` if it is constant (None otherwise), after checking its exponents
    and divisors; a ``SpecError`` if that value is not a finite real number."""
    key = id(e)
    if key in values:
        return values[key]
    value: float | None
    if isinstance(e, Num):
        value = float(e.value)
    elif isinstance(e, Var):
        value = None
    elif isinstance(e, Neg):
        inner = _const(e.arg, values, limits, where)
        value = None if inner is None else -inner
    else:
        left = _const(e.left, values, limits, where)
        right = _const(e.right, values, limits, where)
        if e.op == "^":
            _check_exponent(e, right, limits, where)
        if e.op == "/" and right == 0.0:
            raise _bad_number(e, "divides by zero", where)
        value = None if left is None or right is None else _fold(e, left, right, where)
    values[key] = value
    return value


def _check_exponent(e: BinOp, exponent: float | None, limits: InputLimits, where: str) -> None:
    if exponent is None:
        raise SpecError(
            f"the exponent of {expr_text(e)[:60]} is not a number",
            where=where,
            fix="use a constant exponent, e.g. vx^2 + vy^2 <= 1 (predicates are polynomials)",
            code="bad_exponent",
        )
    if abs(exponent) > limits.max_exponent:
        raise SpecBudgetError(
            f"the exponent {exponent:g} of {expr_text(e)[:60]} is larger than max_exponent = "
            f"{limits.max_exponent:g} (powers chain to the right: x^2^2^2 is x^(2^(2^2)) = x^16)",
            where=where,
            fix="write the power you mean with parentheses, e.g. (x^2)^2 or x^4",
            code="bad_exponent",
            setting="max_exponent",
            estimate=exponent,
            limit=limits.max_exponent,
        )


def _bad_number(e: BinOp, problem: str, where: str) -> SpecError:
    return SpecError(
        f"the expression {expr_text(e)[:60]} {problem}",
        where=where,
        fix="use numbers of sensible size (metres, m/s, steps) and no division by zero",
        code="bad_number",
    )


def _fold(e: BinOp, left: float, right: float, where: str) -> float:
    """``left op right`` in Python floats, which raise where arrays would give inf/nan."""
    try:
        if e.op == "+":
            result: float | complex = left + right
        elif e.op == "-":
            result = left - right
        elif e.op == "*":
            result = left * right
        elif e.op == "/":
            result = left / right
        else:
            result = left**right
    except OverflowError:
        raise _bad_number(e, "is too large for a floating-point number", where) from None
    if isinstance(result, complex):
        raise _bad_number(e, "is not a real number", where)
    if not math.isfinite(result):
        raise _bad_number(e, "is too large for a floating-point number", where)
    return float(result)
