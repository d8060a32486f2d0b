"""The ``decompose_stl`` tool: the spec rewritten into a conjunction of simpler pieces.

The rules (Leahy, Mann & Vasile 2023, as the SFF paper states them), applied to a fixpoint
and flattened into top-level conjuncts with stable IDs ``s1``, ``s2``, …:

* level 0  ``G(φ1 ∧ φ2) → Gφ1 ∧ Gφ2``                      exact
* level 1  ``φ1 U[a,b] φ2 → G[0,b]φ1 ∧ F[a,b]φ2``           conservative
* level 2  ``F[a,b](φ1 ∧ φ2) → G[a,b]φ1 ∧ F[a,b]φ2``         conservative

"Exact" means the conjunction of the pieces is equivalent to the original; "conservative"
means the pieces together are *stronger* than the original (every trajectory that
satisfies the pieces satisfies the original, not the other way round). So a piece that
was produced only by exact rules speaks for the original spec, while an infeasible piece
from a conservative rule proves nothing alone: its ``parent_text`` is the un-split formula
that ``check_feasibility`` re-checks.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, Field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission
from stl_preflight.stl.decompose import Rule
from stl_preflight.stl.parser import spec_object
from stl_preflight.tools.common import check_level, prepare

RULE_NOTES: dict[str, str] = {
    "conjunct": "conjunct: a top-level conjunct of the original, unchanged (exact).",
    "split_always": "split_always: G(φ1 & φ2) → Gφ1 & Gφ2 (exact: the pieces mean the same as the original).",
    "split_until": (
        "split_until: φ1 U[a,b] φ2 → G[0,b]φ1 & F[a,b]φ2 (conservative: the pieces are stronger than "
        "the original, so an infeasible piece is re-checked on its parent before it counts)."
    ),
    "split_eventually": (
        "split_eventually: F[a,b](φ1 & φ2) → G[a,b]φ1 & F[a,b]φ2 (conservative; the F part keeps the "
        "conjunct with the smallest satisfying set, the goal, and the others become G)."
    ),
}


class SubformulaInfo(BaseModel):
    """One piece of the decomposition."""

    id: str = Field(description="stable ID (s1, s2, …): the same spec and level give the same IDs")
    text: str = Field(description="the piece in the canonical STL syntax")
    rule: Rule = Field(description="the last rewrite rule that produced this piece")
    rules: list[Rule] = Field(description="every rule along its derivation, first to last")
    exact: bool = Field(
        description="true if only exact rules produced it: its verdict speaks for the original spec"
    )
    parent_text: str | None = Field(
        None,
        description="the un-split formula that the nearest conservative rule was applied to "
        "(re-checked when this piece is infeasible); null for exact pieces",
    )
    origin: int = Field(
        description="index (0-based) of the top-level conjunct of the original it comes from"
    )
    past_time: bool = Field(
        False,
        description="true if it uses a past-time operator (O, H, S): check_feasibility decides "
        "it through the joint planner check, not reachability",
    )


class DiagnosticInfo(BaseModel):
    """A lint finding about the spec against the mission map."""

    code: str
    severity: str
    message: str
    names: list[str] = Field(default_factory=list)
    fix: str | None = None


class DecomposeResult(BaseModel):
    """The decomposition of a spec at one level."""

    original: str = Field(description="the original formula in the canonical syntax")
    level: int
    time_unit: str = Field(description='"step" or "s": the unit of every interval')
    mission: str | None = Field(None, description="the mission the names were resolved against")
    subformulas: list[SubformulaInfo]
    counts: dict[str, int] = Field(
        description="number of pieces in total, exact, conservative, and per rule"
    )
    diagnostics: list[DiagnosticInfo] = Field(
        default_factory=list, description="lint findings (only when a mission is given)"
    )
    notes: list[str] = Field(description="what the rules used here mean for the verdicts")


def _diagnostic(d: Any) -> DiagnosticInfo:
    data = d.model_dump(mode="json") if isinstance(d, BaseModel) else dict(d)
    return DiagnosticInfo(
        code=str(data.get("code", "")),
        severity=str(data.get("severity", "")),
        message=str(data.get("message", "")),
        names=[str(n) for n in data.get("names", ()) or ()],
        fix=data.get("fix"),
    )


def _notes(level: int, rules_used: set[str], has_mission: bool) -> list[str]:
    notes = [
        f"Level {level}: "
        + {
            0: "only the exact rule G(φ1 & φ2) → Gφ1 & Gφ2 is applied.",
            1: "the exact G-split and the conservative U-split are applied.",
            2: "the exact G-split and the conservative U- and F-splits are applied.",
        }[level]
    ]
    notes += [
        RULE_NOTES[r]
        for r in ("conjunct", "split_always", "split_until", "split_eventually")
        if r in rules_used
    ]
    if not has_mission:
        notes.append(
            "No mission given: names resolve to atomic_predicates only, intervals without an end "
            "stay open-ended, and no lint was run."
        )
    return notes


def decompose_stl(
    spec: Mapping[str, Any] | str,
    level: int = 1,
    mission: str | Mapping[str, Any] | Mission | None = None,
    *,
    settings: Settings | None = None,
) -> DecomposeResult:
    """Decompose ``spec`` at ``level`` (0, 1 or 2) into subformulas with stable IDs.

    With a ``mission``, region names resolve against its map, the horizon closes open
    intervals, the level-2 split picks the goal by set size on the map, and the lint runs.
    ``settings`` (default ``Settings()``) give the missions folders and the input limits.
    Raises ``SpecError`` (position, expectation and fix) for a spec that does not parse,
    ``MissionError`` for an unknown or malformed mission and ``BudgetError`` for input
    beyond the limits.
    """
    from stl_preflight.stl.decompose import decompose

    settings = settings if settings is not None else Settings()
    level = check_level(level)
    data = spec_object(spec)
    diagnostics: list[DiagnosticInfo] = []
    mission_name: str | None = None
    if mission is not None:
        from stl_preflight.mission.lint import lint

        m, parsed, decomposition = prepare(data, mission, level, settings=settings)
        mission_name = m.name
        diagnostics = [_diagnostic(d) for d in lint(parsed, m)]
    else:
        from stl_preflight.stl.parser import parse_spec

        parsed = parse_spec(data, limits=settings.limits)
        decomposition = decompose(parsed, level)

    pieces = [
        SubformulaInfo(
            id=s.id,
            text=s.text,
            rule=s.rule,
            rules=list(s.rules),
            exact=s.exact,
            parent_text=s.parent_text,
            origin=s.origin,
            past_time=s.past_time,
        )
        for s in decomposition.subformulas
    ]
    per_rule: Counter[str] = Counter(p.rule for p in pieces)
    n_exact = sum(p.exact for p in pieces)
    counts = {
        "subformulas": len(pieces),
        "exact": n_exact,
        "conservative": len(pieces) - n_exact,
        **{rule: per_rule.get(rule, 0) for rule in RULE_NOTES},
    }
    rules_used: set[str] = {r for p in pieces for r in p.rules if r != "conjunct"} | {
        p.rule for p in pieces
    }
    return DecomposeResult(
        original=decomposition.original_text,
        level=level,
        time_unit=parsed.time_unit,
        mission=mission_name,
        subformulas=pieces,
        counts=counts,
        diagnostics=diagnostics,
        notes=_notes(level, rules_used, mission is not None),
    )
