"""Which pieces the exact shortest-path method decides, and its verdicts and deadlines.

A piece qualifies when, in negation normal form, it is ``F[a,b] p`` or ``q U[a,b] p`` at
mission time 0 with state formulas ``p``, ``q`` over ``(x, y)`` that are unions of convex
polygons (``polygons.convex_parts``; ``q`` as convex "stay in" parts and complements of
convex sets), the model is the planar position model with ``speed_limit: norm``, and the
mission's obstacles are boxes or convex polygons. ``paths.bounds`` then gives the
shortest-path lengths ``L_lo <= L <= L_hi`` and, with ``T = b·Δt`` (``b`` clipped to the
horizon, ``window``):

* ``L_lo - slack > v·T`` → infeasible (sound for the single and the double integrator),
* ``L_hi <= v·T``        → feasible (single integrator; necessary only for a double one),
* otherwise marginal (a band of a millimetre).

The value reported is ``(L - v·T)`` in metres of path (``L_lo`` when infeasible, ``L_hi``
when feasible): positive means that much too far. The earliest deadline is exact too:
the smallest step ``k`` with ``L_lo(k) <= v·k·Δt`` (obstacles classified over ``[0, k·Δt]``)
is a true lower bound (every smaller deadline is proven infeasible), and it is exact
when ``L_hi(k) <= v·k·Δt`` as well.

**Wind** (``Vehicle.disturbance`` ``D``, a disc of m/s added to the velocity): ``v`` is
the ground speed ``v - D`` that a controller makes good against every disturbance
(``SingleIntegrator.ground_speed``). It is exact for the game: the controller can fly
the shortest path at ``v - D`` by cancelling ``d`` (``u = (v - D)·tangent - d``), and the
disturbance ``d = -D·u/|u|`` (chosen after the control, as in hj_reachability) keeps every
ground speed at ``<= v - D``, so no controller covers more than ``(v - D)·T``. With
``D >= v`` the method does not apply (the grid decides).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from stl_preflight.reach.dynamics import SingleIntegrator
from stl_preflight.reach.paths import PathBounds, PathProblem, bounds, left_parts
from stl_preflight.reach.polygons import HalfPlane, convex_parts
from stl_preflight.reach.tubes import Obstacle, ReachContext
from stl_preflight.stl.ast import And, Eventually, Formula, Interval, Until, is_temporal_free


@dataclass(frozen=True)
class ExactVerdict:
    verdict: str  # feasible | infeasible | marginal
    value: float  # L - v·T (metres of path; positive: too far)
    slack: float
    bounds: PathBounds


def applicable(ctx: ReachContext) -> bool:
    dyn = ctx.dynamics
    return (
        isinstance(dyn, SingleIntegrator)
        and dyn.n == 2
        and dyn.limit == "norm"
        and dyn.ground_speed > 0
        and ctx.position_names == ("x", "y")
    )


def speed(ctx: ReachContext) -> float:
    """The speed made good against every disturbance (``max_speed`` in calm air)."""
    dyn = ctx.dynamics
    return dyn.ground_speed if isinstance(dyn, SingleIntegrator) else dyn.max_speed


def shape(g: Formula) -> tuple[Eventually | Until, Formula, Formula | None] | None:
    """``(node, target, left)`` for ``F p`` / ``q U p`` with state formulas, else None."""
    if isinstance(g, Eventually) and is_temporal_free(g.arg):
        return g, g.arg, None
    if isinstance(g, Until) and is_temporal_free(g.left) and is_temporal_free(g.right):
        return g, g.right, g.left
    return None


def window(ctx: ReachContext, node: Eventually | Until) -> tuple[int, int]:
    """The node's window in steps, clipped to the horizon (``a > b``: empty)."""
    a, b = ctx.steps(node.interval)
    return max(a, 0), min(b, ctx.mission.horizon_steps)


def problem(
    g: Formula, ctx: ReachContext, x0: dict[str, float], end_s: float
) -> PathProblem | None:
    """The piece ``g`` as a path problem with obstacles classified over ``[0, end_s]``."""
    sh = shape(g)
    if sh is None or not applicable(ctx):
        return None
    _, p, q = sh
    ws = ctx.mission.workspace
    box = (float(ws.x[0]), float(ws.x[1]), float(ws.y[0]), float(ws.y[1]))
    domain: list[HalfPlane] = [(-1.0, 0.0, -box[0]), (1.0, 0.0, box[1]),
                               (0.0, -1.0, -box[2]), (0.0, 1.0, box[3])]  # fmt: skip
    static: list[tuple[HalfPlane, ...]] = []
    partial: list[tuple[HalfPlane, ...]] = []
    if q is not None:
        parts = left_parts(q)
        if parts is None:
            return None
        domain += parts[0]
        static += [tuple(o) for o in parts[1]]
    for o in ctx.obstacles:
        if o.name in ctx.removed or o.avoid.formula is None:
            continue
        if o.windows is not None and not any(a * ctx.dt <= end_s + 1e-9 for a, _ in o.windows):
            continue  # never active on [0, end_s]
        cp = convex_parts(o.avoid.formula)
        if cp is None:
            return None
        into = static if o.active_during(0.0, end_s, ctx.dt) else partial
        into += [tuple(c) for c in cp]
    targets = convex_parts(p)
    if targets is None:
        return None
    return PathProblem(
        (float(x0["x"]), float(x0["y"])), tuple(domain), tuple(static), tuple(partial),
        tuple(tuple(t) for t in targets), box,
    )  # fmt: skip


def decide(g: Formula, ctx: ReachContext, x0: dict[str, float]) -> ExactVerdict | None:
    """The exact verdict of ``g`` from ``x0`` at time 0, or None outside the method's class."""
    sh = shape(g)
    if sh is None:
        return None
    a, b = window(ctx, sh[0])
    if a > b:
        return None  # the whole window lies past the horizon: the tubes' empty-window rule
    end_s = b * ctx.dt
    prob = problem(g, ctx, x0, end_s)
    if prob is None:
        return None
    bd = bounds(prob)
    if bd is None:
        return None
    reach = speed(ctx) * end_s
    if bd.lo - bd.slack > reach:
        return ExactVerdict("infeasible", bd.lo - reach, bd.slack, bd)
    if bd.hi <= reach:
        return ExactVerdict("feasible", bd.hi - reach, bd.slack, bd)
    return ExactVerdict("marginal", bd.lo - reach, bd.slack, bd)


def earliest(
    g: Formula, ctx: ReachContext, x0: dict[str, float], limit: int
) -> tuple[int | None, bool] | None:
    """``(k, exact)``: the earliest deadline ``k`` (``> b``, ``<= limit``) not proven
    infeasible, and whether it is proven feasible; ``(None, True)``: no deadline up to
    ``limit`` can work; None outside the method's class. Deadlines past the horizon are
    reported as they are (the caller says that the flight ends before them)."""
    sh = shape(g)
    if sh is None:
        return None
    a, b = ctx.steps(sh[0].interval)
    v, dt = speed(ctx), ctx.dt
    memo: dict[tuple[int, ...], PathBounds | None] = {}
    always = all(o.windows is None for o in ctx.obstacles if o.name not in ctx.removed)
    for k in range(max(a, b + 1, 0), limit + 1):
        key = tuple(_state(o, k * dt, dt) for o in ctx.obstacles)
        if key not in memo:
            prob = problem(g, ctx, x0, k * dt)
            memo[key] = None if prob is None else bounds(prob)
        bd = memo[key]
        if bd is None:
            return None
        if not math.isfinite(bd.lo) and always:
            return None, True  # static obstacles: no later deadline helps
        if bd.lo - bd.slack <= v * k * dt:
            return k, bd.hi <= v * k * dt
    return None, True


def _state(o: Obstacle, end_s: float, dt: float) -> int:
    """0: never active on ``[0, end_s]``, 1: part of it, 2: throughout."""
    if o.windows is None or o.active_during(0.0, end_s, dt):
        return 2
    return 1 if any(a * dt <= end_s + 1e-9 for a, _ in o.windows) else 0


def obligations(g: Formula, ctx: ReachContext) -> list[tuple[Formula, int]]:
    """Reach obligations ``(p, k)`` implied by ``g`` at time 0: the trajectory must be in the
    state set ``p`` at some step ``<= k`` (``k`` cut at the horizon).

    Walks conjunctions and ``F``/``U`` (for ``q U[a,b] φ`` the right side ``φ``): an
    ``F[a,b] φ`` reached through enclosing windows ending at ``e`` makes every state
    conjunct of ``φ`` an obligation by ``min(e + b, H)``; its temporal conjuncts are walked
    with ``e + b``. Each obligation is necessary for ``g``, so one proven infeasible
    (``decide`` on ``F[0,k] p``) proves ``g`` infeasible; ``G`` and ``∨`` are not walked.
    """
    horizon = ctx.mission.horizon_steps
    out: list[tuple[Formula, int]] = []

    def walk(f: Formula, end: int) -> None:
        if isinstance(f, And):
            for arg in f.args:
                walk(arg, end)
        elif isinstance(f, (Eventually, Until)):
            body = f.arg if isinstance(f, Eventually) else f.right
            k = min(end + max(0, ctx.steps(f.interval)[1]), horizon)
            for c in body.args if isinstance(body, And) else (body,):
                if is_temporal_free(c):
                    out.append((c, k))
                else:
                    walk(c, k)

    walk(g, 0)
    return out


def chain_infeasible(
    g: Formula, ctx: ReachContext, x0: dict[str, float]
) -> tuple[Formula, int, ExactVerdict] | None:
    """The first obligation of ``g`` (``obligations``) that is proven infeasible, if any."""
    if not applicable(ctx):
        return None
    scale = 1.0 if ctx.time_unit == "step" else ctx.dt
    for p, k in obligations(g, ctx):
        ev = decide(Eventually(Interval(0.0, k * scale), p), ctx, x0)
        if ev is not None and ev.verdict == "infeasible":
            return p, k, ev
    return None
