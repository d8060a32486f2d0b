"""Temporal checks: ``interval-beyond-horizon``, ``empty-interval``, ``temporal-precedence``,
and the reach targets (``empty-target``, ``goal-inside-obstacle``).

One walk over the formula carries the absolute window ``[lo, hi]`` (steps from the start)
that the enclosing operators add up to, and whether the node sits under a negation (a
negated ``F`` is a ``G``: its target is not a reach target, its empty interval holds
vacuously). Each reach target (the body of an un-negated ``F``, the right side of an
un-negated ``U``) is then checked once on the mission grid against the map obstacles that
are active during the whole window.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stl_preflight.mission.geometry import formula_box, position_only, region_formulas
from stl_preflight.mission.lint.diagnostic import Context, num, text
from stl_preflight.stl.ast import (
    Always,
    And,
    Eventually,
    Formula,
    Not,
    Or,
    Ref,
    Until,
    is_temporal_free,
    refs,
)

__all__ = ["check_precedence", "check_temporal"]


@dataclass(frozen=True)
class _Reach:
    node: Eventually | Until
    target: Formula
    window: tuple[int, int]  # absolute steps


def _temporal(ctx: Context) -> list[_Reach]:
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
        ftext = text(f)
        short = ftext if len(ftext) <= 60 else ftext[:57] + "..."
        if a > b:
            is_g = isinstance(f, Always) != negated
            ctx.add(
                "empty-interval",
                "info" if is_g else "error",
                f"the interval of {short} contains no time step (steps {a}..{b} after converting "
                f"{ctx.spec.time_unit} with {num(dt)} s per step)"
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
                f"({num(horizon * dt)} s); the flight ends at step {horizon}",
                tuple(sorted(refs(f))),
                fix=f"keep interval ends within {horizon} steps"
                + ("" if own else " counting the enclosing intervals (they add up)")
                + (
                    f" ({num(horizon * dt)} s with time_unit s)"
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


def _check_targets(ctx: Context, reaches: list[_Reach], flagged: set[Formula]) -> None:
    m = ctx.mission
    regions = region_formulas(m)
    seen: set[Formula] = set()
    for reach in reaches:
        target = reach.target
        if target in seen or not is_temporal_free(target):
            continue
        seen.add(target)
        if _is_flagged(target, flagged):
            continue
        names = tuple(sorted(refs(target)))
        ttext = text(target)
        label = f"the target {ttext} of" if len(ttext) <= 24 else "the target of"
        where = text(reach.node)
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
                    f"{num(lo)} and <= {num(hi)}, so it can never be reached",
                    names,
                    fix=(
                        f"{' and '.join(names)} do not overlap on the map; ask for one of them, "
                        "or for regions that overlap"
                        if len(names) > 1
                        else "fix the bounds of the target"
                    ),
                )
                continue
        if not position_only(target):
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


def check_temporal(ctx: Context, flagged: set[Formula]) -> None:
    """The interval checks, then the reach targets that no set check flagged already."""
    _check_targets(ctx, _temporal(ctx), flagged)


def check_precedence(ctx: Context) -> None:
    """temporal-precedence for every loose ``G``/``F``/``U`` the parser recorded."""
    spec = ctx.spec
    for loose in spec.loose:
        op_t, body_t, bin_t, rest_t = loose.parts(spec.source)
        ctx.add(
            "temporal-precedence",
            "warning",
            f"{op_t} applies to {body_t} only: '{op_t} {body_t} {bin_t} {rest_t}' reads "
            f"({op_t} {body_t}) {bin_t} {rest_t}, because {loose.temporal} binds tighter "
            f"than {loose.op}; {rest_t} has no temporal operator of its own"
            + (
                ""
                if loose.op == "U"
                else ", so it is checked at the current step, not over the past window"
                if loose.temporal in ("O", "H")
                else ", so it is checked at the start only"
            ),
            (),
            fix=f"write {op_t}({body_t} {bin_t} {rest_t}) if {op_t} should cover both, or "
            f"({op_t} {body_t}) {bin_t} {rest_t} if it should not",
        )
