"""The move witness: one straight rest-to-rest flight of the planar double integrator.

The rest witness (``check.constant_rho``) proves a piece feasible when staying at the
start satisfies it. A reach piece that reads velocities (``F[0,8](goal & |vx| <= 0.3 …)``)
needs the vehicle to *go* somewhere, and the 4-D grid that would decide it costs most of a
check (and its marginal band on CI grids is wider than the 0.3 m/s the velocity box gives).
This module tries an explicit flight instead and keeps it only when it *proves* the piece:

**The flight.** From the start ``p0`` at rest, along the straight segment to a candidate
point ``p1`` at distance ``d``, with the time-optimal rest-to-rest profile of the 1-D double
integrator ``s̈ = u, |u| <= a, |ṡ| <= v`` (``profile``): full acceleration for
``t1 = min(v/a, √(d/a))``, coasting at ``v_p = a·t1`` for ``c = max(0, d - v²/a)/v``, full
braking for ``t1``: arrival at rest at ``T = 2·t1 + c``; then at rest at ``p1`` until the
horizon. The acceleration vector is ``±a`` along the unit direction (or zero), so its norm
is at most ``a`` and every component at most ``a`` too; likewise the velocity and ``v``.
The flight is therefore admissible for both bound shapes (``norm`` and ``per_axis``) of
both the acceleration and the speed limit: it is a trajectory of the vehicle. It is exact
piecewise-quadratic, a ``stl.continuous.Trajectory``.

**The proof.** The piece is judged on that trajectory with ``stl.continuous.path_robustness``
(the semantics of the whole product: steps, with every ``G`` body and ``U`` left side also
held between the steps; exact for linear predicates, a lower bound otherwise), conjoined
with ``G ¬O`` over the whole flight for every obstacle ``O`` of the context — *whatever* its
active windows (avoiding an obstacle also when it is inactive is stronger than needed, so
still a proof). The segment joins two points of the workspace box, so the flight stays in
the workspace. A positive robustness is a trajectory of the vehicle that satisfies the piece
among the map's constraints: **feasible, sound**. Nothing else is concluded: a flight that
fails says nothing (the grid decides as before), so no "infeasible" comes from here.

**Candidates.** For each target of the piece (the state formula under an ``F`` or on the
right of a ``U``), its robustness at rest (velocities 0) on a ``CANDIDATE_POINTS``² lattice
over the workspace; the points within half of the best positive value, nearest first, at
most ``MAX_TRIES`` of them. Only the calm vehicle (``disturbance == 0``: an open-loop flight
proves nothing against wind) starting at rest inside the workspace, on a planar one, for
pieces over ``x, y, vx, vy`` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stl_preflight.reach.dynamics import DoubleIntegrator2D
from stl_preflight.reach.surfaces import rho
from stl_preflight.reach.tubes import ReachContext
from stl_preflight.stl.ast import (
    Always,
    And,
    Eventually,
    Formula,
    Interval,
    Not,
    Until,
    is_temporal_free,
    state_vars,
    walk,
)
from stl_preflight.stl.continuous import Trajectory, path_robustness

CANDIDATE_POINTS = 49
"""Lattice points per workspace axis at which the targets are scored (49² ≈ 2400)."""

MAX_TRIES = 8
"""Flights judged at most per piece (each is one continuous-path robustness evaluation)."""

_NAMES = ("x", "y", "vx", "vy")

_MIN_ROBUSTNESS = 1e-9  # a flight that only grazes the piece (rounding) proves nothing


def profile(d: float, a: float, v: float) -> tuple[float, float, float]:
    """``(t1, c, T)`` of the time-optimal rest-to-rest move over ``d`` metres (module doc):
    accelerate ``t1`` s, coast ``c`` s at the peak speed ``a·t1 <= v``, brake ``t1`` s."""
    if d <= 0:
        return 0.0, 0.0, 0.0
    if d <= v * v / a:  # never reaches the speed limit: a triangle
        t1 = math.sqrt(d / a)
        return t1, 0.0, 2.0 * t1
    t1 = v / a
    c = (d - v * v / a) / v
    return t1, c, 2.0 * t1 + c


def move(
    p0: tuple[float, float], p1: tuple[float, float], a: float, v: float, step_s: float,
    end_s: float,
) -> Trajectory:  # fmt: skip
    """The rest-to-rest flight ``p0 → p1`` (``profile``), at rest at ``p1`` until ``end_s``."""
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    d = math.hypot(dx, dy)
    ux, uy = (dx / d, dy / d) if d > 0 else (0.0, 0.0)
    t1, c, total = profile(d, a, v)
    vp = a * t1
    # (duration, s at start, speed at start, acceleration) along the line
    segs = [(t1, 0.0, 0.0, a), (c, a * t1 * t1 / 2, vp, 0.0), (t1, d - a * t1 * t1 / 2, vp, -a)]
    segs = [s for s in segs if s[0] > 1e-12]
    segs.append((max(end_s - total, step_s), d, 0.0, 0.0))
    times = [0.0]
    knots: dict[str, list[float]] = {n: [] for n in _NAMES}
    coeffs: dict[str, list[list[float]]] = {n: [] for n in _NAMES}
    for dur, s, sp, acc in segs:
        for n, u, p in (("x", ux, p0[0]), ("y", uy, p0[1])):
            coeffs[n].append([p + u * s, u * sp, u * acc / 2])
            coeffs["v" + n].append([u * sp, u * acc, 0.0])
            knots[n].append(p + u * s)
            knots["v" + n].append(u * sp)
        times.append(times[-1] + dur)
    for n, p in (("x", p1[0]), ("y", p1[1])):
        knots[n].append(p)
        knots["v" + n].append(0.0)
    return Trajectory(
        np.asarray(times),
        {n: np.asarray(k) for n, k in knots.items()},
        {n: np.asarray(c_) for n, c_ in coeffs.items()},
        float(step_s),
    )


def targets(g: Formula) -> list[Formula]:
    """The state formulas ``g`` must reach: under an ``F``, on the right of a ``U``."""
    out: list[Formula] = []
    for h in walk(g):
        q = h.arg if isinstance(h, Eventually) else h.right if isinstance(h, Until) else None
        if q is not None and is_temporal_free(q) and q not in out:
            out.append(q)
    return out


def candidates(g: Formula, ctx: ReachContext, p0: tuple[float, float]) -> list[tuple[float, float]]:
    """Points worth flying to (module doc), nearest first."""
    ws = ctx.mission.workspace
    xs = np.linspace(ws.x[0], ws.x[1], CANDIDATE_POINTS)
    ys = np.linspace(ws.y[0], ws.y[1], CANDIDATE_POINTS)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    zero = np.zeros_like(X)
    state = {"x": X, "y": Y, "vx": zero, "vy": zero}
    out: list[tuple[float, float]] = []
    for q in targets(g):
        r = np.asarray(rho(q, state), dtype=float) * np.ones_like(X)
        best = float(r.max())
        if best <= 0:
            continue
        ok = np.argwhere(r >= 0.5 * best)
        dist = np.hypot(X[tuple(ok.T)] - p0[0], Y[tuple(ok.T)] - p0[1])
        for i in np.argsort(dist, kind="stable")[:MAX_TRIES]:
            out.append((float(xs[ok[i, 0]]), float(ys[ok[i, 1]])))
    return out[:MAX_TRIES]


def applicable(ctx: ReachContext, x0: dict[str, float]) -> bool:
    """A calm planar double integrator (the 4-D grid's model) starting at rest inside the
    workspace box (so the straight flight to a workspace point stays inside it)."""
    dyn = ctx.dynamics
    ws = ctx.mission.workspace
    x, y = x0.get("x", 0.0), x0.get("y", 0.0)
    return (
        ctx.grid.names == _NAMES
        and ws.x[0] <= x <= ws.x[1]
        and ws.y[0] <= y <= ws.y[1]
        and isinstance(dyn, DoubleIntegrator2D)
        and dyn.disturbance == 0.0
        and ctx.mission.workspace.z is None
        and x0.get("vx", 0.0) == 0.0
        and x0.get("vy", 0.0) == 0.0
    )


@dataclass(frozen=True)
class Flight:
    """A proving flight: the target point, the trajectory, the robustness along it (> 0)."""

    target: tuple[float, float]
    trajectory: Trajectory
    robustness: float


def witness(g: Formula, ctx: ReachContext, x0: dict[str, float]) -> Flight | None:
    """The candidate flight with the largest robustness of ``g`` (with every obstacle
    avoided), when positive (a proof of feasibility, module doc); else None."""
    if not applicable(ctx, x0):
        return None
    dyn = ctx.dynamics
    if not isinstance(dyn, DoubleIntegrator2D):  # (applicable: for the type checker)
        return None
    a, v = dyn.max_accel, dyn.max_speed
    horizon = ctx.mission.horizon_steps
    end_s = horizon * ctx.dt
    avoid: list[Formula] = [
        Always(Interval(0.0, None), Not(o.avoid.formula))
        for o in ctx.obstacles
        if o.avoid.formula is not None and o.name not in ctx.removed
    ]
    f = And((g, *avoid)) if avoid else g
    if not state_vars(f) <= set(_NAMES):  # reads a signal the flight does not have
        return None
    p0 = (float(x0.get("x", 0.0)), float(x0.get("y", 0.0)))
    best: Flight | None = None
    for p1 in candidates(g, ctx, p0):
        traj = move(p0, p1, a, v, ctx.dt, end_s)
        r = path_robustness(f, traj, time_unit=ctx.time_unit, horizon_steps=horizon).value
        if r > _MIN_ROBUSTNESS and (best is None or r > best.robustness):
            best = Flight(p1, traj, r)
    return best
