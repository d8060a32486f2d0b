"""Lint a spec against a mission's map: mistakes an LLM makes when it writes STL.

``lint(spec, mission) -> list[Diagnostic]``. Sets are compared exactly when both sides
are boxes (conjunctions of single-variable bounds) and on the mission grid otherwise
(:mod:`stl_preflight.mission.geometry`: 200 × 200 cell centres over the workspace,
velocities 0, closed sets).

Modules, in the order ``lint`` runs them: :mod:`.diagnostic` (``Diagnostic``, the
``LintCode`` literal, the context the checks write into), :mod:`.regions` (the spec's
entries against the map, each entry's set), :mod:`.sets` (empty / zero-area /
outside-workspace sets, also for state formulas written inline), :mod:`.temporal`
(intervals, reach targets, operator precedence), then unused entries (:mod:`.regions`).
A new code goes into ``LintCode``, into the list below, and into the module of its
concern.

Codes (severity):

``region-mismatch`` (warning)
    An ``atomic_predicates`` entry named like a map region (same name, or the same up to
    case) describes a different set; says which bounds differ and the intersection over
    union (IoU), e.g. ``o1 is [1,4,3,5] on the map but [1,4,3,6] in the spec: ymax
    differs (6 vs 5), IoU 0.67``.
``shadowed-region`` (info)
    An entry has exactly the name of a map region, so the spec's definition is used.
``empty-predicate`` (error; warning when only the grid says so)
    No state satisfies a predicate (``x >= 4 & x <= 3``).
``zero-area`` (warning)
    A position predicate with an equality (``x == 9``) or equal bounds: a measure-zero
    set that no trajectory meets robustly (robustness ``<= 0``).
``outside-workspace`` (error when no point of the set is in the workspace; warning when
    a bounded set sticks out of it)
``empty-target`` (error; warning when only the grid says so)
    The target of ``F`` (or the right side of ``U``) has no point in the workspace, e.g.
    ``F(g2 & r1)`` with disjoint ``g2`` and ``r1``.
``goal-inside-obstacle`` (error)
    A reach target lies entirely inside map obstacles that are active during the whole
    window of the reach.
``unused-predicate`` (warning)
    An entry that the formula never uses (directly or through other entries).
``undefined-name`` (error)
    Only for a spec given as text/dict that names something that does not exist (the
    parser's ``unknown_name`` error, reported as a diagnostic).
``temporal-precedence`` (warning)
    ``G``/``F`` with an unparenthesised body followed by a binary operator whose right
    side has no temporal operator: ``G[0,30] !o1 & !o2`` is ``(G[0,30] !o1) & !o2``, so
    ``!o2`` holds at the start only (the parser's precedence, found by the parser).
``interval-beyond-horizon`` (warning)
    An interval ends after the mission horizon, on its own or because nested intervals
    add up (``G[0,50] F[0,20]`` needs 70 steps).
``empty-interval`` (error under ``F``/``U``, info under ``G``)
    An interval that contains no time step after unit conversion (``[0.2,0.4]`` seconds
    with 1 s steps).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from stl_preflight.errors import SpecError
from stl_preflight.mission.geometry import grid_for, region_formulas
from stl_preflight.mission.lint.diagnostic import CODES, Context, Diagnostic, LintCode, Severity
from stl_preflight.mission.lint.regions import check_entries, check_unused
from stl_preflight.mission.lint.sets import check_inline
from stl_preflight.mission.lint.temporal import check_precedence, check_temporal
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission
from stl_preflight.stl.ast import Spec

__all__ = ["CODES", "Diagnostic", "LintCode", "Severity", "lint"]

_ORDER: dict[Severity, int] = {"error": 0, "warning": 1, "info": 2}


def lint(
    spec: Spec | Mapping[str, Any] | str,
    mission: Mission | Mapping[str, Any] | str | Path,
    *,
    resolution: int | None = None,
) -> list[Diagnostic]:
    """Diagnostics for ``spec`` on ``mission`` (errors first, then warnings, then info).

    ``spec`` may be a parsed ``Spec`` or the raw JSON/dict; a raw spec that names
    something undefined gives one ``undefined-name`` diagnostic (other parse errors are
    raised as ``SpecError``).
    """
    from stl_preflight.mission.resolve import parse_for_mission

    m = load_mission(mission)
    if not isinstance(spec, Spec):
        try:
            spec = parse_for_mission(spec, m)
        except SpecError as exc:
            if exc.code != "unknown_name":
                raise
            return [
                Diagnostic(
                    code="undefined-name",
                    severity="error",
                    message=exc.message,
                    names=tuple(n for n in re.findall(r"'([^']+)'", exc.message)[:1]),
                    fix=exc.fix,
                )
            ]
    ctx = Context(m, spec, grid_for(m, resolution), [])
    flagged = check_entries(ctx, region_formulas(m))
    check_inline(ctx, spec.formula, flagged)
    check_temporal(ctx, flagged)
    check_precedence(ctx)
    check_unused(ctx)
    return sorted(ctx.out, key=lambda d: _ORDER[d.severity])
