"""Hypothesis strategies for random STL formulas and specs.

Trees respect the AST invariants (``And``/``Or`` have >= 2 args, intervals
``0 <= lo <= hi``) and use the state variables ``x, y, vx, vy`` with small constants, so
robustness and rewrite tests stay fast. ``Ref`` nodes use :data:`NAMED`, whose bodies
are the parsed :data:`PREDICATE_TEXTS`, so ``parse_formula(to_text(f),
predicates=PREDICATE_TEXTS) == f``.

Usage::

    from strategies import formulas, state_formulas   # tests/stl is on sys.path under pytest

    @given(formulas(max_depth=3))
    def test_something(f): ...
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from hypothesis import strategies as st

from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    CompareOp,
    Eventually,
    Expr,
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
from stl_preflight.stl.parser import parse_formula
from stl_preflight.stl.printer import to_text
from stl_preflight.stl.sugar import iff, implies

VARS: tuple[str, ...] = ("x", "y", "vx", "vy")

#: predicate texts for the names the strategies use (a box, a half-plane, a disc, a
#: predicate built from another one)
PREDICATE_TEXTS: dict[str, str] = {
    "o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5",
    "g1": "1 <= x <= 2 & y >= 8",
    "slow": "vx^2 + vy^2 <= 1",
    "left": "x <= 5",
    "safe": "!o1 & left",
}

#: the named formulas: ``name -> parsed body``
NAMED: dict[str, Formula] = {
    name: parse_formula(text, predicates=PREDICATE_TEXTS) for name, text in PREDICATE_TEXTS.items()
}

_CMP_OPS: tuple[CompareOp, ...] = ("<=", "<", ">=", ">", "==")


def constants() -> st.SearchStrategy[float]:
    """Small integers and halves in [-10, 10], sometimes a small float."""
    ints = st.integers(-10, 10).map(float)
    return st.one_of(
        ints,
        ints,
        st.integers(-20, 20).map(lambda k: k / 2),
        st.floats(-10, 10, allow_nan=False, allow_infinity=False),
    )


def exprs(names: Sequence[str] = VARS, max_depth: int = 2) -> st.SearchStrategy[Expr]:
    """Arithmetic expressions over ``names`` (``+ - * / ^`` and unary minus)."""
    leaves: st.SearchStrategy[Expr] = st.one_of(
        st.sampled_from(list(names)).map(Var), constants().map(Num)
    )
    if max_depth <= 0:
        return leaves

    def extend(inner: st.SearchStrategy[Expr]) -> st.SearchStrategy[Expr]:
        return st.one_of(
            inner.map(Neg),
            st.builds(BinOp, st.sampled_from(["+", "-", "*"]), inner, inner),
            st.builds(BinOp, st.just("/"), inner, st.integers(1, 4).map(lambda k: Num(float(k)))),
            st.builds(BinOp, st.just("^"), inner, st.integers(1, 3).map(lambda k: Num(float(k)))),
        )

    return st.recursive(leaves, extend, max_leaves=2**max_depth)


def linear_predicates(names: Sequence[str] = VARS) -> st.SearchStrategy[Predicate]:
    """``c*v op k`` / ``v op k`` / ``v + w op k``: the predicates missions mostly use."""
    var = st.sampled_from(list(names)).map(Var)
    lhs = st.one_of(
        var,
        st.builds(lambda c, v: BinOp("*", Num(c), v), st.integers(-3, 3).map(float), var),
        st.builds(lambda a, b: BinOp("+", a, b), var, var),
    )
    return st.builds(Predicate, lhs, st.sampled_from(_CMP_OPS), constants().map(Num))


def predicates(names: Sequence[str] = VARS) -> st.SearchStrategy[Predicate]:
    """Linear predicates mostly, sometimes polynomial (``vx^2 + vy^2 <= 1``) ones."""
    return st.one_of(
        linear_predicates(names),
        st.builds(Predicate, exprs(names, 2), st.sampled_from(_CMP_OPS), exprs(names, 1)),
    )


def intervals(
    *, max_end: int = 10, allow_horizon: bool = True, allow_open: bool = True
) -> st.SearchStrategy[Interval]:
    """``[lo, hi]`` with small integer bounds, sometimes ``[lo, hi)`` or the horizon."""

    def build(lo: int, width: int, kind: str) -> Interval:
        if kind == "horizon":
            return Interval(float(lo) if lo % 3 == 0 else 0.0, None)
        if kind == "open" and width > 0:
            return Interval(float(lo), float(lo + width), hi_open=True)
        return Interval(float(lo), float(lo + width))

    kinds = ["closed", "closed", "closed"]
    kinds += ["horizon"] if allow_horizon else []
    kinds += ["open"] if allow_open else []
    half = max(max_end // 2, 0)
    return st.builds(build, st.integers(0, half), st.integers(0, half), st.sampled_from(kinds))


def _atoms(
    names: Mapping[str, Formula] | None, var_names: Sequence[str]
) -> st.SearchStrategy[Formula]:
    options: list[st.SearchStrategy[Formula]] = [
        predicates(var_names),
        st.booleans().map(BoolConst),
    ]
    if names:
        items = sorted(names.items())
        options.append(st.sampled_from(items).map(lambda kv: Ref(kv[0], kv[1])))
    return st.one_of(*options)


def _nary(
    cls: type[And] | type[Or], inner: st.SearchStrategy[Formula]
) -> st.SearchStrategy[Formula]:
    return st.lists(inner, min_size=2, max_size=3).map(lambda xs: cls(tuple(xs)))


def state_formulas(
    max_depth: int = 2,
    names: Mapping[str, Formula] | None = None,
    var_names: Sequence[str] = VARS,
) -> st.SearchStrategy[Formula]:
    """Formulas without temporal operators (predicates, ``! & |``, optionally ``Ref``)."""
    atoms = _atoms(names, var_names)
    if max_depth <= 0:
        return atoms
    return st.recursive(
        atoms,
        lambda inner: st.one_of(_nary(And, inner), _nary(Or, inner), inner.map(Not)),
        max_leaves=2 ** (max_depth + 1),
    )


def formulas(
    max_depth: int = 3,
    names: Mapping[str, Formula] | None = None,
    *,
    var_names: Sequence[str] = VARS,
    max_end: int = 10,
    allow_horizon: bool = True,
    allow_open: bool = True,
) -> st.SearchStrategy[Formula]:
    """STL formulas of nesting depth <= ``max_depth`` over the nine node types.

    ``names`` (default :data:`NAMED`; pass ``{}`` for none) are the ``Ref`` targets.
    Intervals end at most at ``max_end``; ``allow_horizon`` adds ``hi=None`` intervals.
    """
    refs = NAMED if names is None else names
    iv = intervals(max_end=max_end, allow_horizon=allow_horizon, allow_open=allow_open)
    atoms = _atoms(refs, var_names)

    def level(depth: int) -> st.SearchStrategy[Formula]:
        if depth <= 0:
            return atoms
        inner = level(depth - 1)
        return st.one_of(
            _nary(And, inner),
            st.builds(Always, iv, inner),
            st.builds(Eventually, iv, inner),
            _nary(Or, inner),
            st.builds(Until, iv, inner, inner),
            inner.map(Not),
            st.builds(implies, inner, inner),  # an Or / And the printer writes as -> / <->
            st.builds(iff, inner, inner),
            atoms,
        )

    return level(max_depth)


def specs(max_depth: int = 3) -> st.SearchStrategy[dict[str, object]]:
    """Spec JSON dicts (``stl_formula`` text + all of :data:`PREDICATE_TEXTS`)."""
    return formulas(max_depth).map(
        lambda f: {"stl_formula": to_text(f), "atomic_predicates": dict(PREDICATE_TEXTS)}
    )
