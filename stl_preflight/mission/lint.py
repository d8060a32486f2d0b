"""Lint a spec against a mission's map: mistakes an LLM makes when it writes STL.

``lint(spec, mission) -> list[Diagnostic]``. Sets are compared exactly when both sides
are boxes (conjunctions of single-variable bounds) and on the mission grid otherwise
(:mod:`stl_preflight.mission.geometry`: 200 × 200 cell centres over the workspace,
velocities 0, closed sets).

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

import math
import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict

from stl_preflight.errors import SpecError
from stl_preflight.mission.geometry import (
    Grid,
    box_bounds,
    formula_box,
    grid_for,
    grid_over,
    mask,
)
from stl_preflight.mission.geometry import region_formulas as _region_formulas
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission, Workspace
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    Eventually,
    Formula,
    Neg,
    Not,
    Num,
    Or,
    Predicate,
    Ref,
    Spec,
    Until,
    Var,
    expr_vars,
    is_temporal_free,
    refs,
    walk,
)

Severity = Literal["error", "warning", "info"]
CODES = (
    "region-mismatch",
    "shadowed-region",
    "empty-predicate",
    "zero-area",
    "outside-workspace",
    "empty-target",
    "goal-inside-obstacle",
    "unused-predicate",
    "undefined-name",
    "interval-beyond-horizon",
    "empty-interval",
    "temporal-precedence",
)
_POSITION = frozenset({"x", "y", "z"})
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")

__all__ = ["CODES", "Diagnostic", "lint"]


class Diagnostic(BaseModel):
    """One finding: ``code`` (see the module docstring), ``severity``, a sentence that
    names the values, the names involved, and a fix the LLM can apply."""

    model_config = ConfigDict(frozen=True)

    code: str
    severity: Severity
    message: str
    names: tuple[str, ...] = ()
    fix: str | None = None


# --------------------------------------------------------------------------- helpers


def _num(v: float) -> str:
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if float(v).is_integer():
        return str(int(v))
    return f"{v:.4g}"


def _text(f: Formula) -> str:
    from stl_preflight.stl.printer import to_text

    return to_text(f)


def _box_list(b: tuple[float, float, float, float]) -> str:
    return "[" + ",".join(_num(v) for v in b) + "]"


def _box_area(b: tuple[float, float, float, float]) -> float:
    return max(0.0, b[1] - b[0]) * max(0.0, b[3] - b[2])


def _xy_box(f: Formula) -> tuple[float, float, float, float] | None:
    """Finite x-y box of ``f`` if it is a conjunction of bounds on x and y only."""
    box = formula_box(f)
    if box is None or not set(box) <= {"x", "y"}:
        return None
    b = box_bounds(box)
    return b if all(math.isfinite(v) for v in b) else None


def _positional(f: Formula) -> bool:
    return any(
        isinstance(g, Predicate) and (expr_vars(g.lhs) | expr_vars(g.rhs)) & _POSITION
        for g in walk(f)
    )


def _position_only(f: Formula) -> bool:
    """Every comparison reads only x, y, z: the grid (velocities 0) shows its true set."""
    preds = [g for g in walk(f) if isinstance(g, Predicate)]
    return bool(preds) and all((expr_vars(p.lhs) | expr_vars(p.rhs)) <= _POSITION for p in preds)


def _own_predicates(f: Formula) -> Iterator[Predicate]:
    """Predicates of ``f`` that are not inside a named formula."""
    stack = [f]
    while stack:
        g = stack.pop()
        if isinstance(g, Predicate):
            yield g
        elif not isinstance(g, Ref):
            if isinstance(g, Not):
                stack.append(g.arg)
            elif isinstance(g, (And, Or)):
                stack.extend(g.args)


def _strip_not(f: Formula) -> Formula:
    while isinstance(f, Not):
        f = f.arg
    return f


@dataclass
class _Ctx:
    mission: Mission
    spec: Spec
    grid: Grid
    out: list[Diagnostic]

    def add(
        self,
        code: str,
        severity: Severity,
        message: str,
        names: tuple[str, ...] = (),
        fix: str | None = None,
    ) -> None:
        self.out.append(
            Diagnostic(code=code, severity=severity, message=message, names=names, fix=fix)
        )

    def mask(self, f: Formula) -> NDArray[np.bool_]:
        return mask(f, self.grid)

    def steps(self, f: Always | Eventually | Until) -> tuple[int, int]:
        m = self.mission
        return f.interval.to_steps(self.spec.time_unit, m.time_step_s, m.horizon_steps)


def _expanded(ws: Workspace, factor: float) -> Workspace:
    def grow(lo: float, hi: float) -> tuple[float, float]:
        mid, half = (lo + hi) / 2, (hi - lo) / 2 * factor
        return (mid - half, mid + half)

    return Workspace(x=grow(*ws.x), y=grow(*ws.y), z=None if ws.z is None else grow(*ws.z))


# --------------------------------------------------------------------------- set checks


def _check_set(ctx: _Ctx, f: Formula, label: str, names: tuple[str, ...]) -> bool:
    """empty-predicate / zero-area / outside-workspace for one state formula.
    Returns True if something was reported."""
    if not is_temporal_free(f):
        return False
    preds = list(walk(f)) if names else list(_own_predicates(f))
    for p in preds:
        if (
            isinstance(p, Predicate)
            and p.op == "=="
            and (expr_vars(p.lhs) | expr_vars(p.rhs)) & _POSITION
        ):
            ptxt = _text(p)
            ctx.add(
                "zero-area",
                "warning",
                f"{label} contains the equality {ptxt}: a set of zero area that no flight "
                "meets with positive robustness",
                names,
                fix=f"use a band or a small box instead of {ptxt}, e.g. " + _band_hint(p),
            )
            return True
    box = formula_box(f)
    ws = ctx.mission.workspace
    if box is not None:
        for var, (lo, hi) in box.items():
            if lo > hi:
                ctx.add(
                    "empty-predicate",
                    "error",
                    f"{label} is empty: it needs {var} >= {_num(lo)} and {var} <= {_num(hi)}",
                    names,
                    fix=f"check the bounds of {var}: the lower bound must not exceed the upper "
                    f"(swapped? {var} >= {_num(hi)} & {var} <= {_num(lo)})",
                )
                return True
        for var, (lo, hi) in box.items():
            if var in _POSITION and lo == hi:
                ctx.add(
                    "zero-area",
                    "warning",
                    f"{label} pins {var} to {_num(lo)}: a set of zero area",
                    names,
                    fix=f"give {var} a range, e.g. {var} >= {_num(lo - 0.1)} & {var} <= {_num(lo + 0.1)}",
                )
                return True
        for var, (lo, hi) in box.items():
            if var not in _POSITION or getattr(ws, var, None) is None:
                continue
            wlo, whi = getattr(ws, var)
            if lo > whi or hi < wlo:
                ctx.add(
                    "outside-workspace",
                    "error",
                    f"{label} needs {var} in [{_num(lo)}, {_num(hi)}], but the workspace has "
                    f"{var} in [{_num(wlo)}, {_num(whi)}]: no point of the map satisfies it",
                    names,
                    fix=f"use coordinates inside the workspace ({var} from {_num(wlo)} to {_num(whi)})",
                )
                return True
        outside = [
            f"{var} in [{_num(lo)}, {_num(hi)}] vs workspace [{_num(getattr(ws, var)[0])}, {_num(getattr(ws, var)[1])}]"
            for var, (lo, hi) in box.items()
            if var in _POSITION
            and getattr(ws, var, None) is not None
            and math.isfinite(lo)
            and math.isfinite(hi)
            and (lo < getattr(ws, var)[0] - 1e-9 or hi > getattr(ws, var)[1] + 1e-9)
        ]
        if outside:
            ctx.add(
                "outside-workspace",
                "warning",
                f"{label} reaches outside the workspace ({'; '.join(outside)}); only the part "
                "inside the map counts",
                names,
                fix="clip the bounds to the workspace",
            )
            return True
        return False
    if not _position_only(f) or ctx.mask(f).any():
        return False
    big = grid_over(_expanded(ws, 9.0), ctx.grid.state_vars)
    if mask(f, big).any():
        ctx.add(
            "outside-workspace",
            "error",
            f"{label} has no point inside the workspace (x in [{_num(ws.x[0])}, {_num(ws.x[1])}], "
            f"y in [{_num(ws.y[0])}, {_num(ws.y[1])}])",
            names,
            fix="use coordinates inside the workspace",
        )
    else:
        ctx.add(
            "empty-predicate",
            "warning",
            f"{label} looks empty: no point of a {len(ctx.grid.axes[0])}-per-axis grid over "
            "the workspace (or far beyond it) satisfies it",
            names,
            fix="check the comparisons and their directions (<= vs >=)",
        )
    return True


def _band_hint(p: Predicate) -> str:
    from stl_preflight.stl.printer import expr_text

    box = formula_box(p)
    if box is not None and len(box) == 1:
        ((var, (value, _)),) = box.items()
        return f"{var} >= {_num(value - 0.1)} & {var} <= {_num(value + 0.1)}"
    lhs, rhs = expr_text(p.lhs), expr_text(p.rhs)
    return f"{lhs} >= {rhs} - 0.1 & {lhs} <= {rhs} + 0.1"


# --------------------------------------------------------------------------- entries vs map


def _iou_text(iou: float) -> str:
    return f"{iou:.2f}"


def _compare_region(
    ctx: _Ctx, name: str, body: Formula, region_name: str, region_f: Formula
) -> None:
    """region-mismatch when the entry ``name`` and the map region disagree."""
    spec_box, map_box = _xy_box(body), _xy_box(region_f)
    label = name if name == region_name else f"{name} (named like the map's {region_name})"
    fix = (
        f"delete the atomic_predicates entry {name!r} so that {region_name} means the map "
        f"region, or copy the map's definition"
    )
    if spec_box is not None and map_box is not None:
        if all(abs(a - b) <= 1e-9 for a, b in zip(spec_box, map_box, strict=True)):
            return
        inter = (
            max(spec_box[0], map_box[0]),
            min(spec_box[1], map_box[1]),
            max(spec_box[2], map_box[2]),
            min(spec_box[3], map_box[3]),
        )
        shared = _box_area(inter) if inter[0] < inter[1] and inter[2] < inter[3] else 0.0
        union = _box_area(spec_box) + _box_area(map_box) - shared
        iou = shared / union if union > 0 else 0.0
        diffs = [
            f"{key} differs ({_num(s)} vs {_num(m)})"
            for key, s, m in zip(("xmin", "xmax", "ymin", "ymax"), spec_box, map_box, strict=True)
            if abs(s - m) > 1e-9
        ]
        ctx.add(
            "region-mismatch",
            "warning",
            f"{label} is {_box_list(map_box)} on the map but {_box_list(spec_box)} in the spec: "
            f"{', '.join(diffs)}, IoU {_iou_text(iou)}",
            (name,) if name == region_name else (name, region_name),
            fix=fix + f" {_box_list(map_box)}",
        )
        return
    a, b = ctx.mask(body), ctx.mask(region_f)
    inter_n = int(np.count_nonzero(a & b))
    union_n = int(np.count_nonzero(a | b))
    if union_n == 0 or inter_n == union_n:
        return
    iou = inter_n / union_n
    if iou >= 0.995:  # grid noise on slanted edges
        return
    cell = ctx.grid.cell
    ctx.add(
        "region-mismatch",
        "warning",
        f"{label} covers a different set in the spec than on the map: IoU {_iou_text(iou)} "
        f"(map {np.count_nonzero(b) * cell:.3g} m², spec {np.count_nonzero(a) * cell:.3g} m², "
        f"shared {inter_n * cell:.3g} m², on the workspace grid)",
        (name,) if name == region_name else (name, region_name),
        fix=fix + ".",
    )


def _entries(ctx: _Ctx, regions: Mapping[str, Formula]) -> dict[str, Formula]:
    """Every formula entry of atomic_predicates → its parsed body (expression aliases skipped).

    The spec was parsed already (every entry, used or not), so this cannot fail on a spec
    from ``parse_spec``; a hand-built ``Spec`` whose entries do not parse gets no entries.
    """
    from stl_preflight.stl.parser import parse_entries

    try:
        parsed = parse_entries(
            ctx.spec.predicate_dict(), regions=regions, state_vars=ctx.mission.state_vars
        )
    except SpecError:
        return {}
    return {name: f for name, f in parsed.items() if not isinstance(f, (Num, Var, Neg, BinOp))}


def _used_names(spec: Spec) -> set[str]:
    """Entries the formula uses: as Refs, by name in its text, or through other entries."""
    texts = spec.predicate_dict()
    used: set[str] = set()
    todo = [n for n in set(_IDENT.findall(spec.source)) | set(refs(spec.formula)) if n in texts]
    while todo:
        name = todo.pop()
        if name in used:
            continue
        used.add(name)
        todo.extend(other for other in _IDENT.findall(texts[name]) if other in texts)
    return used


# --------------------------------------------------------------------------- temporal walk


@dataclass(frozen=True)
class _Reach:
    node: Eventually | Until
    target: Formula
    window: tuple[int, int]  # absolute steps


def _temporal(ctx: _Ctx) -> list[_Reach]:
    """interval-beyond-horizon, empty-interval; collects reach targets with their windows."""
    horizon = ctx.mission.horizon_steps
    dt = ctx.mission.time_step_s
    reaches: list[_Reach] = []
    reported: set[int] = set()

    def visit(f: Formula, lo: int, hi: int, negated: bool) -> None:
        if isinstance(f, Ref):
            visit(f.body, lo, hi, negated)
            return
        if isinstance(f, Not):
            visit(f.arg, lo, hi, not negated)
            return
        if isinstance(f, (And, Or)):
            for g in f.args:
                visit(g, lo, hi, negated)
            return
        if not isinstance(f, (Always, Eventually, Until)):
            return
        a, b = ctx.steps(f)
        text = _text(f)
        short = text if len(text) <= 60 else text[:57] + "..."
        if a > b:
            is_g = isinstance(f, Always) != negated
            ctx.add(
                "empty-interval",
                "info" if is_g else "error",
                f"the interval of {short} contains no time step (steps {a}..{b} after converting "
                f"{ctx.spec.time_unit} with {_num(dt)} s per step)"
                + (": it holds vacuously" if is_g else ": it can never be satisfied"),
                tuple(sorted(refs(f))),
                fix="widen the interval so that it contains at least one whole step"
                + (" (time_unit is seconds)" if ctx.spec.time_unit == "s" else ""),
            )
            return
        end = hi + b
        if end > horizon and id(f) not in reported:
            reported.add(id(f))
            own = b > horizon
            why = (
                f"ends at step {b}"
                if own
                else f"is nested so that it reaches step {end} (outer intervals add {hi} steps)"
            )
            ctx.add(
                "interval-beyond-horizon",
                "warning",
                f"{short} {why}, beyond the mission horizon of {horizon} steps "
                f"({_num(horizon * dt)} s); the flight ends at step {horizon}",
                tuple(sorted(refs(f))),
                fix=f"keep interval ends within {horizon} steps"
                + ("" if own else " counting the enclosing intervals (they add up)")
                + (
                    f" ({_num(horizon * dt)} s with time_unit s)"
                    if ctx.spec.time_unit == "s"
                    else ""
                ),
            )
        if isinstance(f, Always):
            visit(f.arg, lo + a, hi + b, negated)
        elif isinstance(f, Eventually):
            if not negated:
                reaches.append(_Reach(f, f.arg, (lo + a, hi + b)))
            visit(f.arg, lo + a, hi + b, negated)
        else:
            if not negated:
                reaches.append(_Reach(f, f.right, (lo + a, hi + b)))
            visit(f.left, lo, hi + b, negated)
            visit(f.right, lo + a, hi + b, negated)

    visit(ctx.spec.formula, 0, 0, False)
    return reaches


def _is_flagged(f: Formula, flagged: set[Formula]) -> bool:
    while True:
        if f in flagged:
            return True
        if not isinstance(f, Ref):
            return False
        f = f.body


def _check_targets(ctx: _Ctx, reaches: list[_Reach], flagged: set[Formula]) -> None:
    m = ctx.mission
    regions = _region_formulas(m)
    seen: set[Formula] = set()
    for reach in reaches:
        target = reach.target
        if target in seen or not is_temporal_free(target):
            continue
        seen.add(target)
        if _is_flagged(target, flagged):
            continue
        names = tuple(sorted(refs(target)))
        ttext = _text(target)
        label = f"the target {ttext} of" if len(ttext) <= 24 else "the target of"
        where = _text(reach.node)
        where = where if len(where) <= 60 else where[:57] + "..."
        box = formula_box(target)
        inside = ctx.mask(target)
        if box is not None:
            empty_var = next(((v, lo, hi) for v, (lo, hi) in box.items() if lo > hi), None)
            if empty_var is not None:
                var, lo, hi = empty_var
                ctx.add(
                    "empty-target",
                    "error",
                    f"{label} {where} is empty: {var} would have to be >= "
                    f"{_num(lo)} and <= {_num(hi)}, so it can never be reached",
                    names,
                    fix=(
                        f"{' and '.join(names)} do not overlap on the map; ask for one of them, "
                        "or for regions that overlap"
                        if len(names) > 1
                        else "fix the bounds of the target"
                    ),
                )
                continue
        if not _position_only(target):
            continue
        if not inside.any():
            ctx.add(
                "empty-target",
                "warning" if box is None else "error",
                f"{label} {where} has no point in the workspace"
                + (" (on the workspace grid)" if box is None else "")
                + ", so it can never be reached",
                names,
                fix="ask for a target that exists on the map (regions that overlap, inside the workspace)",
            )
            continue
        a, b = reach.window
        b = min(b, m.horizon_steps)
        if a > b:
            continue
        blocking = [r for r in m.obstacles() if r.name in regions and m.active_throughout(r, a, b)]
        if not blocking:
            continue
        covered = np.zeros_like(inside)
        used: list[str] = []
        for r in blocking:
            om = ctx.mask(regions[r.name])
            if (om & inside).any():
                covered |= om
                used.append(r.name)
        if used and not (inside & ~covered).any():
            ctx.add(
                "goal-inside-obstacle",
                "error",
                f"{label} {where} lies entirely inside the obstacle"
                f"{'s' if len(used) > 1 else ''} {', '.join(used)}, active during the whole "
                f"window (steps {a}..{b}): it can never be reached",
                tuple(dict.fromkeys([*names, *used])),
                fix="pick a target outside the obstacles, or a time window in which they are inactive",
            )


# --------------------------------------------------------------------------- entry point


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
    ctx = _Ctx(m, spec, grid_for(m, resolution), [])
    regions = _region_formulas(m)
    entries = _entries(ctx, regions)
    lower_regions = {n.lower(): n for n in regions}
    flagged: set[Formula] = set()

    # entries: shadowing, mismatch with the map, and their sets
    for name, body in entries.items():
        region_name = name if name in regions else lower_regions.get(name.lower())
        if name in regions:
            ctx.add(
                "shadowed-region",
                "info",
                f"the spec defines {name}, which is also a map region: the spec's definition is used",
                (name,),
                fix=f"delete the entry {name!r} to use the map's {name}, or rename it",
            )
        if region_name is not None and is_temporal_free(body):
            _compare_region(ctx, name, body, region_name, regions[region_name])
        if _check_set(
            ctx, body, f"the predicate {name} ({ctx.spec.predicate_dict()[name]})", (name,)
        ):
            flagged.add(body)
            flagged.add(Ref(name, body))

    # inline state formulas of the stl_formula
    def inline(f: Formula) -> None:
        if isinstance(f, Ref):
            return
        if is_temporal_free(f):
            core = _strip_not(f)
            if any(True for _ in _own_predicates(core)) and _check_set(ctx, core, _text(core), ()):
                flagged.add(core)
            return
        for g in _children(f):
            inline(g)

    inline(spec.formula)

    reaches = _temporal(ctx)
    _check_targets(ctx, reaches, flagged)

    for loose in spec.loose:
        op_t, body_t, bin_t, rest_t = loose.parts(spec.source)
        ctx.add(
            "temporal-precedence",
            "warning",
            f"{op_t} applies to {body_t} only: '{op_t} {body_t} {bin_t} {rest_t}' reads "
            f"({op_t} {body_t}) {bin_t} {rest_t}, because {loose.temporal} binds tighter "
            f"than {loose.op}; {rest_t} has no temporal operator of its own"
            + (", so it is checked at the start only" if loose.op != "U" else ""),
            (),
            fix=f"write {op_t}({body_t} {bin_t} {rest_t}) if {op_t} should cover both, or "
            f"({op_t} {body_t}) {bin_t} {rest_t} if it should not",
        )

    used = _used_names(spec)
    for name in spec.predicate_dict():
        if name not in used:
            ctx.add(
                "unused-predicate",
                "warning",
                f"the predicate {name} is defined in atomic_predicates but the formula never uses it",
                (name,),
                fix=f"use {name} in stl_formula (did you forget a part of the command?) or delete it",
            )
    order = {"error": 0, "warning": 1, "info": 2}
    return sorted(ctx.out, key=lambda d: order[d.severity])


def _children(f: Formula) -> tuple[Formula, ...]:
    if isinstance(f, (Not, Always, Eventually)):
        return (f.arg,)
    if isinstance(f, (And, Or)):
        return f.args
    if isinstance(f, Until):
        return (f.left, f.right)
    return ()
