"""Rewrite-based decomposition of an STL formula into a conjunction of simpler pieces.

The rules of Leahy, Mann & Vasile (2023), as the SFF paper states them::

    G[a,b](φ1 ∧ … ∧ φn)  →  G[a,b]φ1 ∧ … ∧ G[a,b]φn           split_always     exact
    φ1 U[a,b] φ2         →  G[0,b]φ1 ∧ F[a,b]φ2                 split_until      conservative
    F[a,b](φ1 ∧ … ∧ φn)  →  G[a,b]φi (i ≠ k) ∧ F[a,b]φk          split_eventually conservative

Levels (the paper's): 0 = {split_always}, 1 = {split_always, split_until},
2 = {split_always, split_until, split_eventually}.

"Exact" means the conjunction of the pieces is equivalent to what was split (min/max
robustness is equal: ``min_t min(r1, r2) = min(min_t r1, min_t r2)``). "Conservative"
means the pieces *imply* what was split (``rho(pieces) <= rho(split)``: any trajectory
satisfying the pieces satisfies the original), not the converse. So a piece derived
by exact rules only is implied by the original spec — its infeasibility proves the spec
infeasible — while a piece below a conservative rule proves nothing alone: its ``parent``
is the un-split formula to re-check.

Algorithm:

* The top-level conjunction is flattened (rule ``conjunct``, exact); every top-level
  conjunct is rewritten to a fixpoint: the pieces a rule produces are rewritten again,
  depth first, so ``(a ∧ b) U c → G(a ∧ b) ∧ F c → G a ∧ G b ∧ F c``. Rules apply to the
  top of a piece only, never under another operator (``G(a ∧ (b U c)) → G a ∧ G(b U c)``;
  ``G(b U c)`` stays): a rewrite under ``¬`` would not be sound.
* Nested conjunctions inside a split are flattened (``G(a ∧ (b ∧ c))`` gives three
  pieces).
* ``Ref`` nodes: a rule looks through a named formula when it needs to see the
  conjunction inside (``G safe`` with ``safe := !o1 & !o2`` splits into ``G !o1``,
  ``G !o2``); otherwise Refs are kept, so pieces read as the LLM wrote them. A Ref whose
  body is a conjunction of bare comparisons (a box, a convex polygon: a *region*) is an
  atom and is never opened: ``F g1`` does not split into half-planes.
* Level-2 choice of the ``F`` part: the conjunct with the smallest satisfying set (the
  goal). With ``set_size`` (e.g. an area estimate from the mission) the smallest value
  wins; without it, a proxy: the conjunct with the most comparisons in conjunctive,
  positive position (a box has 4, a half-plane 1, a negated region 0 — its complement is
  unbounded; ``false`` is empty and wins). Ties go to the first conjunct.
* Exact duplicates (structural equality) are dropped, keeping the first occurrence's
  position; if a later duplicate was derived exactly and the kept one was not, the kept
  piece takes the exact provenance (the piece is then implied by the original).
* IDs are ``s1, s2, …`` in output order; the procedure is deterministic, so the same
  formula and level give the same IDs.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Literal, TypeAlias

from stl_preflight.errors import NotFoundError, SpecError
from stl_preflight.stl.ast import (
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Interval,
    Not,
    Or,
    Predicate,
    Ref,
    Spec,
    TimeUnit,
    Until,
    conj,
    has_past,
    unref,
)
from stl_preflight.stl.printer import to_text

Rule: TypeAlias = Literal["conjunct", "split_always", "split_until", "split_eventually"]
SetSizeFn: TypeAlias = Callable[[Formula], float]

EXACT_RULES: frozenset[str] = frozenset({"conjunct", "split_always"})
LEVEL_RULES: dict[int, frozenset[str]] = {
    0: frozenset({"split_always"}),
    1: frozenset({"split_always", "split_until"}),
    2: frozenset({"split_always", "split_until", "split_eventually"}),
}

__all__ = [
    "EXACT_RULES",
    "LEVEL_RULES",
    "Decomposition",
    "Rule",
    "Subformula",
    "decompose",
    "with_ids",
]


@dataclass(frozen=True)
class Subformula:
    """One conjunct of the decomposed formula, with its provenance.

    ``rule``: the last rule that produced it; ``rules``: every rule along its derivation,
    in order (always starting with ``"conjunct"``); ``exact``: only exact rules were used
    (the piece is implied by the original); ``parent``: the formula the nearest
    conservative rule was applied to (``None`` when exact); ``origin``: index of the
    original's top-level conjunct it comes from.
    """

    id: str
    formula: Formula
    text: str
    rule: Rule
    rules: tuple[Rule, ...]
    exact: bool
    parent: Formula | None
    parent_text: str | None
    origin: int

    @property
    def past_time(self) -> bool:
        """The piece uses a past-time operator (``O``, ``H``, ``S``): no reachability
        tube looks backwards, so ``check_feasibility`` leaves it to the joint planner check.
        The rewrite rules themselves are pointwise identities and stay sound with them."""
        return has_past(self.formula)


@dataclass(frozen=True)
class Decomposition:
    """``original`` ≡/⇐ ``∧ subformulas`` (≡ when every piece is exact)."""

    original: Formula
    original_text: str
    level: int
    subformulas: tuple[Subformula, ...]
    time_unit: TimeUnit = "step"

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(s.id for s in self.subformulas)

    @property
    def exact(self) -> bool:
        """True when the conjunction of the pieces is equivalent to the original."""
        return all(s.exact for s in self.subformulas)

    def as_conjunction(self) -> Formula:
        """The decomposed formula ``φ'1 ∧ … ∧ φ'p`` (the single piece if ``p = 1``)."""
        return conj([s.formula for s in self.subformulas])

    def by_id(self, sub_id: str) -> Subformula:
        """The subformula with this ID; :class:`NotFoundError` listing the IDs otherwise."""
        for s in self.subformulas:
            if s.id == sub_id:
                return s
        raise NotFoundError(
            f"no subformula {sub_id!r} in this decomposition (IDs: {', '.join(self.ids)})",
            fix=f"use one of {', '.join(self.ids)} (from the same spec and level)",
            code="unknown_subformula",
        )


# --------------------------------------------------------------------------- helpers


@dataclass(frozen=True)
class _Piece:
    formula: Formula
    rules: tuple[Rule, ...]
    parent: Formula | None
    origin: int

    @property
    def exact(self) -> bool:
        return all(r in EXACT_RULES for r in self.rules)


def _is_comparison(f: Formula) -> bool:
    if isinstance(f, Not):
        f = f.arg
    return isinstance(f, (Predicate, BoolConst))


def _is_region(ref: Ref) -> bool:
    """A Ref naming a conjunction of bare comparisons (box, convex polygon): an atom."""
    body = unref(ref.body)
    if not isinstance(body, And):
        return False
    stack: list[Formula] = list(body.args)
    while stack:
        g = stack.pop()
        if isinstance(g, And):
            stack.extend(g.args)
        elif not _is_comparison(g):
            return False
    return True


def _open(f: Formula) -> Formula:
    """``f`` with Refs stripped where that exposes structure a rule can use."""
    while isinstance(f, Ref) and not _is_region(f):
        f = f.body
    return f


def conjuncts(f: Formula) -> list[Formula]:
    """The flattened conjuncts of ``f`` (looking through non-region Refs); ``[f]`` if none."""
    g = _open(f)
    if isinstance(g, And):
        return [c for arg in g.args for c in conjuncts(arg)]
    return [f]


def _constraint_count(f: Formula) -> float:
    """Comparisons in conjunctive, positive position: a proxy for "small satisfying set"."""
    if isinstance(f, Predicate):
        return 2.0 if f.op == "==" else 1.0
    if isinstance(f, BoolConst):
        return 0.0 if f.value else math.inf
    if isinstance(f, Ref):
        return _constraint_count(f.body)
    if isinstance(f, And):
        return sum(_constraint_count(g) for g in f.args)
    if isinstance(f, Or):
        return min(_constraint_count(g) for g in f.args)
    return 0.0  # negations (unbounded complements) and temporal operators


def _choose_goal(parts: Sequence[Formula], set_size: SetSizeFn | None) -> int:
    """Index of the conjunct kept under ``F``: smallest set; ties → the first."""
    if set_size is not None:
        sizes = [float(set_size(p)) for p in parts]
        return min(range(len(parts)), key=lambda i: (sizes[i], i))
    counts = [_constraint_count(p) for p in parts]
    return min(range(len(parts)), key=lambda i: (-counts[i], i))


def _rewrite(piece: _Piece, rules: frozenset[str], set_size: SetSizeFn | None) -> list[_Piece]:
    """Apply the first applicable rule to the top of ``piece``, recursively (fixpoint)."""
    f = _open(piece.formula)
    out: list[Formula]
    if isinstance(f, Always) and "split_always" in rules:
        parts = conjuncts(f.arg)
        if len(parts) >= 2:
            children = [
                _Piece(
                    Always(f.interval, p),
                    (*piece.rules, "split_always"),
                    piece.parent,
                    piece.origin,
                )
                for p in parts
            ]
            return [q for c in children for q in _rewrite(c, rules, set_size)]
    if isinstance(f, Until) and "split_until" in rules:
        head = Interval(0.0, f.interval.hi, f.interval.hi_open)
        out = [Always(head, f.left), Eventually(f.interval, f.right)]
        return _children(piece, f, out, "split_until", rules, set_size)
    if isinstance(f, Eventually) and "split_eventually" in rules:
        parts = conjuncts(f.arg)
        if len(parts) >= 2:
            k = _choose_goal(parts, set_size)
            out = [Always(f.interval, p) for i, p in enumerate(parts) if i != k]
            out.append(Eventually(f.interval, parts[k]))
            return _children(piece, f, out, "split_eventually", rules, set_size)
    return [piece]


def _children(
    piece: _Piece,
    split: Formula,
    formulas: list[Formula],
    rule: Rule,
    rules: frozenset[str],
    set_size: SetSizeFn | None,
) -> list[_Piece]:
    """Pieces from a conservative rule applied to ``split`` (their new parent)."""
    out: list[_Piece] = []
    for g in formulas:
        out.extend(_rewrite(_Piece(g, (*piece.rules, rule), split, piece.origin), rules, set_size))
    return out


def _dedupe(pieces: list[_Piece]) -> list[_Piece]:
    kept: list[_Piece] = []
    index: dict[Formula, int] = {}
    for p in pieces:
        i = index.get(p.formula)
        if i is None:
            index[p.formula] = len(kept)
            kept.append(p)
        elif p.exact and not kept[i].exact:
            kept[i] = p
    return kept


# --------------------------------------------------------------------------- public


def decompose(
    spec: Spec | Formula,
    level: int,
    *,
    set_size: SetSizeFn | None = None,
) -> Decomposition:
    """Decompose ``spec`` at ``level`` (0, 1 or 2) into a conjunction of subformulas.

    ``set_size(formula)`` (optional) estimates the size of a state formula's satisfying
    set; the level-2 split keeps the smallest under ``F``. Intervals stay symbolic, in the
    spec's units (``hi=None``, the horizon, is kept as ``None`` in ``G[0,b]`` from an
    until), so no mission horizon is needed here.
    """
    if isinstance(level, bool) or level not in LEVEL_RULES:
        raise SpecError(
            f"decomposition level must be 0, 1 or 2, got {level!r}",
            where="level",
            expected="0 (exact G splits only), 1 (+ until splits) or 2 (+ eventually splits)",
            fix="pass level=0, 1 or 2 (1 is the usual choice)",
            code="bad_level",
        )
    if isinstance(spec, Spec):
        original, time_unit = spec.formula, spec.time_unit
    else:
        original, time_unit = spec, "step"
    rules = LEVEL_RULES[level]
    pieces: list[_Piece] = []
    for origin, top in enumerate(conjuncts(original)):
        pieces.extend(_rewrite(_Piece(top, ("conjunct",), None, origin), rules, set_size))
    subs: list[Subformula] = []
    for i, p in enumerate(_dedupe(pieces), start=1):
        parent = None if p.exact else p.parent
        subs.append(
            Subformula(
                id=f"s{i}",
                formula=p.formula,
                text=to_text(p.formula),
                rule=p.rules[-1],
                rules=p.rules,
                exact=p.exact,
                parent=parent,
                parent_text=None if parent is None else to_text(parent),
                origin=p.origin,
            )
        )
    return Decomposition(
        original=original,
        original_text=to_text(original),
        level=level,
        subformulas=tuple(subs),
        time_unit=time_unit,
    )


def with_ids(decomposition: Decomposition, ids: Sequence[str]) -> Decomposition:
    """The decomposition restricted to ``ids`` (IDs unchanged), e.g. for a joint re-check."""
    chosen = [decomposition.by_id(i) for i in ids]
    return replace(decomposition, subformulas=tuple(chosen))
