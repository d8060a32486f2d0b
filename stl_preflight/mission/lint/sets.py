"""Set checks: ``empty-predicate``, ``zero-area`` and ``outside-workspace``.

A state formula (no temporal operator) that is a box (a conjunction of single-variable
bounds) is checked exactly from its bounds; any other position-only formula on the
mission grid (cell centres, velocities 0), and on a grid nine times the workspace's size
to tell "outside the map" from "empty". Formulas that read velocities are checked only
when they are boxes (the velocity-0 grid would not show their set).
"""

from __future__ import annotations

import math
from collections.abc import Iterator

from stl_preflight.mission.geometry import (
    POSITION_VARS,
    expanded,
    formula_box,
    grid_over,
    mask,
    position_only,
)
from stl_preflight.mission.lint.diagnostic import Context, num, text
from stl_preflight.stl.ast import (
    And,
    Formula,
    Not,
    Or,
    Predicate,
    Ref,
    children,
    expr_vars,
    is_temporal_free,
    walk,
)

__all__ = ["check_inline", "check_set"]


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


def check_set(ctx: Context, f: Formula, label: str, names: tuple[str, ...]) -> bool:
    """empty-predicate / zero-area / outside-workspace for one state formula.
    Returns True if something was reported."""
    if not is_temporal_free(f):
        return False
    preds = list(walk(f)) if names else list(_own_predicates(f))
    for p in preds:
        if (
            isinstance(p, Predicate)
            and p.op == "=="
            and (expr_vars(p.lhs) | expr_vars(p.rhs)) & POSITION_VARS
        ):
            ptxt = text(p)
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
                    f"{label} is empty: it needs {var} >= {num(lo)} and {var} <= {num(hi)}",
                    names,
                    fix=f"check the bounds of {var}: the lower bound must not exceed the upper "
                    f"(swapped? {var} >= {num(hi)} & {var} <= {num(lo)})",
                )
                return True
        for var, (lo, hi) in box.items():
            if var in POSITION_VARS and lo == hi:
                ctx.add(
                    "zero-area",
                    "warning",
                    f"{label} pins {var} to {num(lo)}: a set of zero area",
                    names,
                    fix=f"give {var} a range, e.g. {var} >= {num(lo - 0.1)} & {var} <= {num(lo + 0.1)}",
                )
                return True
        for var, (lo, hi) in box.items():
            if var not in POSITION_VARS or getattr(ws, var, None) is None:
                continue
            wlo, whi = getattr(ws, var)
            if lo > whi or hi < wlo:
                ctx.add(
                    "outside-workspace",
                    "error",
                    f"{label} needs {var} in [{num(lo)}, {num(hi)}], but the workspace has "
                    f"{var} in [{num(wlo)}, {num(whi)}]: no point of the map satisfies it",
                    names,
                    fix=f"use coordinates inside the workspace ({var} from {num(wlo)} to {num(whi)})",
                )
                return True
        outside = [
            f"{var} in [{num(lo)}, {num(hi)}] vs workspace [{num(getattr(ws, var)[0])}, {num(getattr(ws, var)[1])}]"
            for var, (lo, hi) in box.items()
            if var in POSITION_VARS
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
    if not position_only(f) or ctx.mask(f).any():
        return False
    big = grid_over(expanded(ws, 9.0), ctx.grid.state_vars)
    if mask(f, big).any():
        ctx.add(
            "outside-workspace",
            "error",
            f"{label} has no point inside the workspace (x in [{num(ws.x[0])}, {num(ws.x[1])}], "
            f"y in [{num(ws.y[0])}, {num(ws.y[1])}])",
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
        return f"{var} >= {num(value - 0.1)} & {var} <= {num(value + 0.1)}"
    lhs, rhs = expr_text(p.lhs), expr_text(p.rhs)
    return f"{lhs} >= {rhs} - 0.1 & {lhs} <= {rhs} + 0.1"


def check_inline(ctx: Context, formula: Formula, flagged: set[Formula]) -> None:
    """``check_set`` on every state formula written inline in ``formula`` (not through an
    ``atomic_predicates`` entry: those are checked by name); a flagged one goes into
    ``flagged`` so the target checks do not report it twice."""
    if isinstance(formula, Ref):
        return
    if is_temporal_free(formula):
        core = _strip_not(formula)
        if any(True for _ in _own_predicates(core)) and check_set(ctx, core, text(core), ()):
            flagged.add(core)
        return
    for g in children(formula):
        check_inline(ctx, g, flagged)
