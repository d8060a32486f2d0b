"""Derived operators, built from the core nodes by their definitions.

=====================  ==================================================================
written                core formula
=====================  ==================================================================
``a -> b``             ``!a | b``  (``Or`` with ``sugar="->"``: printed back as ``->``)
``a <-> b``            ``(!a | b) & (a | !b)``  (``And`` with ``sugar="<->"``)
``a xor b``            ``(a & !b) | (!a & b)``
``X a``                ``F[d,d] a``, ``d`` one time step (1 step, or ``time_step_s``)
``a R[I] b``           ``!(!a U[I] !b)``: ``b`` holds until and including the step where
                       ``a`` releases it, or throughout ``I``
``a W[l,u] b``         ``(a U[l,u] b) | G[0,u] a``: until, or ``a`` all the way to ``u``
                       (``G a`` to the horizon when ``I`` has no end)
``abs(e) < c``         ``-c < e & e < c`` (``<=`` alike); ``abs(e) > c``: ``e > c | e < -c``;
                       ``abs(e) == c``: ``e == c | e == -c``
=====================  ==================================================================

Each is a definition, so every semantics of the core (robustness, planning,
reachability) is the semantics of the derived operator; tests check the robustness
identities against direct evaluations.
"""

from __future__ import annotations

from stl_preflight.stl.ast import (
    Always,
    And,
    CompareOp,
    Eventually,
    Expr,
    Formula,
    Interval,
    Not,
    Num,
    Or,
    Predicate,
    Until,
)


def implies(a: Formula, b: Formula) -> Formula:
    return Or((Not(a), b), sugar="->")


def iff(a: Formula, b: Formula) -> Formula:
    return And((Or((Not(a), b)), Or((a, Not(b)))), sugar="<->")


def xor(a: Formula, b: Formula) -> Formula:
    return Or((And((a, Not(b))), And((Not(a), b))))


def next_step(a: Formula, step: float) -> Formula:
    return Eventually(Interval(step, step), a)


def release(interval: Interval, a: Formula, b: Formula) -> Formula:
    return Not(Until(interval, Not(a), Not(b)))


def weak_until(interval: Interval, a: Formula, b: Formula) -> Formula:
    whole = Interval(0.0, interval.hi, hi_open=interval.hi_open)
    return Or((Until(interval, a, b), Always(whole, a)))


def abs_band(e: Expr, op: CompareOp, c: float) -> Formula:
    """``abs(e) op c`` for a constant ``c``, without ``abs``."""
    if op in ("<", "<="):
        return And((Predicate(Num(-c), op, e), Predicate(e, op, Num(c))))
    if op in (">", ">="):
        flip: CompareOp = "<" if op == ">" else "<="
        return Or((Predicate(e, op, Num(c)), Predicate(e, flip, Num(-c))))
    return Or((Predicate(e, "==", Num(c)), Predicate(e, "==", Num(-c))))


def unsugar(f: Formula) -> tuple[str, Formula, Formula] | None:
    """``("->", a, b)`` / ``("<->", a, b)`` if ``f`` is an implication or equivalence as
    the parser builds it (the printer's inverse of :func:`implies` / :func:`iff`)."""
    if isinstance(f, Or) and f.sugar == "->" and len(f.args) == 2 and isinstance(f.args[0], Not):
        return "->", f.args[0].arg, f.args[1]
    if isinstance(f, And) and f.sugar == "<->" and len(f.args) == 2:
        first, second = f.args
        if (
            isinstance(first, Or)
            and isinstance(second, Or)
            and len(first.args) == 2
            and len(second.args) == 2
            and isinstance(first.args[0], Not)
            and isinstance(second.args[1], Not)
        ):
            return "<->", first.args[0].arg, first.args[1]
    return None
