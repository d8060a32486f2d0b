"""Why an infeasible reach piece is infeasible: blocking regions and the earliest deadline.

For an infeasible ``F[a,b] p`` or ``q U[a,b] p`` (``p``, ``q`` state formulas) of a
:class:`~stl_preflight.reach.run.FeasibilityRun`:

* the start outside ``q`` (for ``U``) is the whole reason (``start_violates``);
* **blocking regions** (``blocked_by``): obstacles whose removal makes the piece feasible
  (:func:`stl_preflight.reach.reasons.blocking`, on the 2-D position grid only);
* **deadline** (``deadline``): proven bounds on the earliest deadline that works. From the
  exact shortest-path method where it applies (``reach.exact.earliest``; exact for the
  single integrator when it says "proven", a lower bound otherwise), else from the grid: the
  forward-set estimate (``reasons.earliest_step``) seeds :func:`bracket_deadline`, a
  bisection with the piece's own tube (``F[a,k]`` is monotone in ``k``), which reports only
  what the tube proves. Deadlines are searched up to ``max(2·horizon, 2·b, b + 10)`` steps
  (capped by ``Settings.max_horizon_steps``), past the end of the flight too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from stl_preflight.reach import exact
from stl_preflight.reach.check import Outcome, decide, pick_model
from stl_preflight.reach.reasons import (
    ReachTarget,
    blocking,
    candidates,
    earliest_step,
    reach_target,
)
from stl_preflight.reach.report import Reason
from stl_preflight.reach.surfaces import rho
from stl_preflight.reach.tubes import ReachContext, Unsupported, horizon_steps, nnf
from stl_preflight.reach.verdicts import Tolerance
from stl_preflight.stl.ast import Eventually, Formula, Interval, Ref, Until, is_temporal_free, unref
from stl_preflight.stl.printer import to_text

if TYPE_CHECKING:
    from stl_preflight.reach.run import FeasibilityRun

__all__ = [
    "bracket_deadline",
    "deadline_reasons",
    "formula_name",
    "nnf_target",
    "reach_reasons",
]


def formula_name(f: Formula) -> str:
    """A predicate's name, or the formula's text."""
    return f.name if isinstance(f, Ref) else to_text(f)


def nnf_target(f: Formula) -> ReachTarget | None:
    """``reach_target`` of ``f``'s negation normal form; None when the tubes do not
    support ``f`` or it is not a reach piece."""
    try:
        g = nnf(f)
    except Unsupported:
        return None
    return reach_target(g)


def _deadline_shape(node: Eventually | Until) -> bool:
    """``F[a,b] p`` or ``left U[a,b] p`` with state formulas (``reach_target`` checked ``p``)."""
    return isinstance(node, Eventually) or is_temporal_free(node.left)


def reach_reasons(
    run: FeasibilityRun, f: Formula, target: ReachTarget, out: Outcome
) -> list[Reason]:
    """The reasons of the infeasible reach piece ``f`` (module docstring)."""
    p, node = target
    reasons: list[Reason] = []
    pos = run.context("position")
    g = nnf(f)
    hi_s = horizon_steps(g, pos) * pos.dt
    a, b = pos.steps(node.interval)
    b = min(b, run.mission.horizon_steps)  # the flight ends there
    tol = out.tol

    def feasible_without(ctx: ReachContext) -> bool:
        return decide(g, run.env, ctx).verdict == "feasible"

    if isinstance(node, Until) and _deadline_shape(node) and float(rho(node.left, run.x0)) < 0:
        return [Reason(
            kind="start_violates",
            message=f"the start does not satisfy {formula_name(node.left)}, which must hold until {formula_name(p)}",
        )]  # fmt: skip
    if out.ctx is pos or pick_model(g, run.env) == "position":
        cands = candidates(pos, run.x0, p, hi_s, run.settings.reach_max_blocking_candidates)
        blocked = blocking(pos, feasible_without, cands) if cands else None
        if blocked:
            names = ", ".join(blocked)
            single = len(blocked) > 0 and all(
                feasible_without(pos.without([c])) for c in blocked[:1]
            )
            how = "each of them alone" if single and len(blocked) > 1 else "together"
            reasons.append(Reason(
                kind="blocked_by", regions=sorted(blocked),
                message=f"removing {names} ({how if len(blocked) > 1 else 'alone'}) would make it feasible",
            ))  # fmt: skip
        if isinstance(unref(g), type(node)) and _deadline_shape(node):
            reasons += deadline_reasons(run, node, p, a, b, tol)
    return reasons


def deadline_reasons(
    run: FeasibilityRun,
    node: Eventually | Until,
    p: Formula,
    a: int,
    b: int,
    tol: Tolerance | None,
) -> list[Reason]:
    """The earliest deadline for ``F[a,b] p`` / ``left U[a,b] p``, as proven bounds.

    ``earliest_step`` is a step before which no deadline works (every smaller one is
    proven infeasible); ``feasible_by_step`` a deadline shown feasible. Where both the
    exact method and the grid give a lower bound, the larger holds (both are true bounds).
    """
    path = node.left if isinstance(node, Until) else None
    keeping = "" if path is None else f" while keeping {formula_name(path)}"
    mission, settings = run.mission, run.settings
    limit = min(settings.max_horizon_steps, max(2 * mission.horizon_steps, 2 * b, b + 10))
    pos = run.context("position").extended(limit)  # deadlines past the horizon too
    double = mission.vehicle.is_double
    ex = exact.earliest(node, pos, run.x0, limit) if settings.reach_exact else None
    lo: int | None
    k_ok: int | None = None
    if ex is not None:
        lo, proven = ex
        k_ok = lo if proven and not double else None
    if ex is None or (lo is not None and k_ok is None and not double):
        # the exact bound is only a lower bound (obstacles active part of the time): the
        # grid may prove a later one; both are true bounds, so the larger one holds
        tol_lo = tol.lo if tol is not None else 0.05
        est = earliest_step(pos, run.x0, p, a, limit, tol_lo, path=path)
        g_lo, k_ok = (
            (None, None) if est is None else bracket_deadline(run, pos, node, a, b, est, limit)
        )
        lo = g_lo if ex is None else max(x for x in (lo, g_lo) if x is not None)
    if lo is None:
        return [Reason(
            kind="deadline", never_within_steps=limit,
            message=f"the target cannot be reached{keeping} at any step up to {limit}",
        )]  # fmt: skip
    if lo <= b:
        return []
    exact_k = k_ok == lo
    shown = "" if k_ok is None or exact_k else f"; step {k_ok} is shown feasible"
    horizon = mission.horizon_steps
    past = f"; the flight ends at step {horizon}" if lo > horizon else ""
    return [Reason(
        kind="deadline", earliest_step=lo, feasible_by_step=k_ok, lower_bound=not exact_k,
        message=(f"no deadline before step {lo} can work{keeping} (the window ends at step {b}"
                 f"{past}){shown}"),
    )]  # fmt: skip


def bracket_deadline(
    run: FeasibilityRun, pos: ReachContext, node: Eventually | Until, a: int, b: int,
    k_est: int, limit: int, tries: int = 6,
) -> tuple[int, int | None]:  # fmt: skip
    """``(lo, ok)``: every deadline below ``lo`` is proven infeasible by the tube, and
    ``ok`` (if found) is proven feasible.

    ``F[a,k]`` / ``U[a,k]`` is monotone in ``k`` and proven infeasible at ``k = b``; the
    forward-set estimate ``k_est`` only seeds the search (its front lags on the grid).
    A bisection over ``(b, ok]`` with the piece's own tube (each try one solve, cached)
    moves ``lo`` up to one past the largest deadline the tube proves infeasible.
    """
    scale = 1.0 if pos.time_unit == "step" else pos.dt

    def verdict(k: int) -> str:
        iv = Interval(a * scale, k * scale)
        f = (
            Eventually(iv, node.arg)
            if isinstance(node, Eventually)
            else Until(iv, node.left, node.right)
        )
        return decide(nnf(f), run.env, pos).verdict

    inf_k = b  # proven infeasible
    ok: int | None = None
    k = max(k_est, b + 1)
    for _ in range(tries):  # find a feasible deadline at or above the estimate
        if k > limit:
            break
        v = verdict(k)
        if v == "feasible":
            ok = k
            break
        if v == "infeasible":
            inf_k = k
        k = k + max(1, (k - b) // 2)
    hi = ok if ok is not None else min(k, limit + 1)
    for _ in range(tries):  # bisect (inf_k, hi): the first deadline not proven infeasible
        if hi - inf_k <= 1:
            break
        mid = (inf_k + hi) // 2
        v = verdict(mid)
        if v == "infeasible":
            inf_k = mid
        else:
            hi = mid
            if v == "feasible":
                ok = mid
    return inf_k + 1, ok
