"""Canonical text of formulas and expressions (the inverse of the parser).

``parse_formula(to_text(f), predicates=..., regions=...) == f`` for every formula whose
``Ref`` names resolve to the same bodies. The text is canonical and uses the fewest
parentheses that keep it unambiguous to a reader as well as to the parser:

* ``&`` / ``|`` chains print flat: ``a & b & c``; a nested ``And`` inside an ``And``
  (or ``Or`` inside ``Or``) keeps its parentheses, so does any mix of ``&`` and ``|``
  and any ``U`` (or ``S``) that is an operand: ``(a | b) & c``, ``(a U[0,5] b) & c``.
* past-time operators print like the future ones: ``O[0,5] b``, ``H a``, ``a S[0,5] b``.
* unary operators print tight: ``!o1``, ``G[0,10] !o1``, ``F[0,5] G[0,2] g1``; a binary
  body or a comparison under them is parenthesised: ``G[0,60](!o1 & !o2)``,
  ``!(x >= 1)``; a ``G``/``F`` with a bare body followed by an operand without temporal
  operators is parenthesised too: ``(G[0,30] !o1) & !o2`` (see ``LooseTemporal``).
* implications and equivalences print as written: ``a -> b``, ``a <-> b`` (the parser's
  ``Or``/``And`` with ``sugar``, see :mod:`stl_preflight.stl.sugar`); both are right-
  associative and looser than ``|`` (``<->`` loosest), so only an implication on the left
  of ``->`` (or an equivalence on either side of ``->``, or on the left of ``<->``) is
  parenthesised: ``(a -> b) -> c``, ``a -> b -> c``, ``a & b -> c``.
* intervals ``[a,b]``, ``[a,b)``, ``[a,inf]``; the horizon interval ``[0,inf]`` prints as
  nothing (``G !o1``).
* numbers in shortest form, integers without ``.0``: ``x >= 1``, ``y <= 2.5``;
  arithmetic ``2*x + y <= 3``, ``vx^2 + vy^2 <= 1``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Expr,
    Formula,
    Historically,
    Interval,
    Neg,
    Not,
    Num,
    Once,
    Or,
    Predicate,
    Ref,
    Since,
    TimeUnit,
    Until,
    Var,
    is_temporal_free,
    refs,
)
from stl_preflight.stl.lexer import is_multiword_name, tokenize
from stl_preflight.stl.sugar import unsugar

__all__ = ["expr_text", "interval_text", "num_text", "to_spec_dict", "to_text"]


def num_text(value: float) -> str:
    """Shortest text that reads back as ``value``: ``1``, ``-2``, ``0.5``, ``1e-07``."""
    v = float(value)
    if not math.isfinite(v):
        raise ValueError(f"cannot print the non-finite number {v}")
    if v.is_integer() and abs(v) < 1e16:
        return str(int(v))
    return repr(v)


def interval_text(interval: Interval) -> str:
    """``[a,b]``, ``[a,b)``, ``[a,inf]``, or ``""`` for the horizon ``[0,inf]``."""
    if interval.hi is None:
        return "" if interval.lo == 0 else f"[{num_text(interval.lo)},inf]"
    close = ")" if interval.hi_open else "]"
    return f"[{num_text(interval.lo)},{num_text(interval.hi)}{close}"


# --------------------------------------------------------------------------- expressions

_ADD, _MUL, _NEG, _POW, _ATOM = 1, 2, 3, 4, 5


def _expr_prec(e: Expr) -> int:
    if isinstance(e, BinOp):
        return {"+": _ADD, "-": _ADD, "*": _MUL, "/": _MUL, "^": _POW}[e.op]
    if isinstance(e, Neg) or (isinstance(e, Num) and e.value < 0):
        return _NEG
    return _ATOM


def _wrap(e: Expr, min_prec: int) -> str:
    text = expr_text(e)
    return text if _expr_prec(e) >= min_prec else f"({text})"


def expr_text(e: Expr) -> str:
    """Canonical text of an arithmetic expression."""
    if isinstance(e, Num):
        return num_text(e.value)
    if isinstance(e, Var):
        return e.name
    if isinstance(e, Neg):
        # "-3" would read back as the number -3, so a negated number keeps parentheses
        inner = f"({expr_text(e.arg)})" if isinstance(e.arg, Num) else _wrap(e.arg, _NEG)
        return "-" + inner
    if e.op in "+-":
        return f"{_wrap(e.left, _ADD)} {e.op} {_wrap(e.right, _MUL)}"
    if e.op in "*/":
        return f"{_wrap(e.left, _MUL)}{e.op}{_wrap(e.right, _NEG)}"
    return f"{_wrap(e.left, _ATOM)}^{_wrap(e.right, _NEG)}"


# --------------------------------------------------------------------------- formulas


def _is_tight(f: Formula) -> bool:
    """Formulas that need no parentheses as the operand of a unary operator."""
    return isinstance(f, (BoolConst, Ref, Not, Always, Eventually, Once, Historically))


def _unary_operand(f: Formula) -> str:
    text = to_text(f)
    return text if _is_tight(f) else f"({text})"


def _chain_arg(f: Formula) -> str:
    """An argument of an ``&``/``|`` chain: nested chains and ``U`` are parenthesised."""
    text = to_text(f)
    return f"({text})" if isinstance(f, (And, Or, Until, Since)) else text


def _until_arg(f: Formula) -> str:
    text = to_text(f)
    return text if isinstance(f, (BoolConst, Ref, Not)) else f"({text})"


def _ends_loose(f: Formula) -> bool:
    """Printed, ``f`` ends in a ``G``/``F`` whose body has no parentheses (``!G[0,5] a``)."""
    if isinstance(f, Not):
        return isinstance(f.arg, (Not, Always, Eventually, Once, Historically)) and _ends_loose(
            f.arg
        )
    if isinstance(f, (Always, Eventually, Once, Historically)):
        return _is_tight(f.arg)
    return False


def _guard(text: str, left: Formula, right: Formula) -> str:
    """``(G[0,5] a) & b`` rather than ``G[0,5] a & b``: the parser reads both the same,
    but a reader (and the lint's ``temporal-precedence``) takes the bare form for a slip."""
    if _ends_loose(left) and is_temporal_free(right) and not text.startswith("("):
        return f"({text})"
    return text


def _arrow(f: Formula) -> str:
    """``->`` / ``<->`` if ``f`` prints as an implication or equivalence, else ``""``."""
    parts = unsugar(f)
    return parts[0] if parts else ""


def _arrow_text(op: str, left: Formula, right: Formula) -> str:
    # both are right-associative and <-> is the looser: a -> b -> c, a -> b <-> c
    wrap_left = _arrow(left) != "" if op == "->" else _arrow(left) == "<->"
    wrap_right = op == "->" and _arrow(right) == "<->"
    lt = to_text(left)
    lt = f"({lt})" if wrap_left else _guard(lt, left, right)
    rt = to_text(right)
    return f"{lt} {op} {f'({rt})' if wrap_right else rt}"


def to_text(f: Formula) -> str:
    """Canonical text of ``f`` (``Ref`` prints as its name)."""
    parts = unsugar(f)
    if parts is not None:
        return _arrow_text(*parts)
    if isinstance(f, BoolConst):
        return "true" if f.value else "false"
    if isinstance(f, Predicate):
        return f"{expr_text(f.lhs)} {f.op} {expr_text(f.rhs)}"
    if isinstance(f, Ref):
        return f.name
    if isinstance(f, Not):
        return "!" + _unary_operand(f.arg)
    if isinstance(f, (Always, Eventually)):
        head = ("G" if isinstance(f, Always) else "F") + interval_text(f.interval)
        body = _unary_operand(f.arg)
        return head + body if body.startswith("(") else f"{head} {body}"
    if isinstance(f, Until):
        left = _guard(_until_arg(f.left), f.left, f.right)
        return f"{left} U{interval_text(f.interval)} {_until_arg(f.right)}"
    # past-time operators (O, H, S): printed like F, G, U
    if isinstance(f, (Once, Historically)):
        head = ("O" if isinstance(f, Once) else "H") + interval_text(f.interval)
        body = _unary_operand(f.arg)
        return head + body if body.startswith("(") else f"{head} {body}"
    if isinstance(f, Since):
        left = _guard(_until_arg(f.left), f.left, f.right)
        return f"{left} S{interval_text(f.interval)} {_until_arg(f.right)}"
    sep = " & " if isinstance(f, And) else " | "
    args = f.args
    return sep.join(
        _guard(_chain_arg(a), a, args[i + 1]) if i + 1 < len(args) else _chain_arg(a)
        for i, a in enumerate(args)
    )


# --------------------------------------------------------------------------- spec


def to_spec_dict(
    f: Formula, predicates: Mapping[str, str], *, time_unit: TimeUnit = "step"
) -> dict[str, object]:
    """A spec JSON for ``f`` with only the ``predicates`` entries it needs.

    An entry is needed if ``f`` refers to it, or a needed entry's text names it
    (transitively; this covers expression aliases, which the AST inlines). Region names
    stay bare: the mission defines them. Entries keep the order of ``predicates``.
    """
    needed: set[str] = {name for name in refs(f) if name in predicates}
    todo = list(needed)
    while todo:
        name = todo.pop()
        multiword = [n for n in predicates if is_multiword_name(n)]
        where = f"atomic_predicates['{name}']"
        for tok in tokenize(predicates[name], where=where, multiword=multiword):
            if tok.kind == "name" and tok.value in predicates and tok.value not in needed:
                needed.add(tok.value)
                todo.append(tok.value)
    return {
        "stl_formula": to_text(f),
        "atomic_predicates": {k: v for k, v in predicates.items() if k in needed},
        "time_unit": time_unit,
    }
