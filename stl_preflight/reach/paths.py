"""Exact reach and reach-avoid verdicts for a norm-bounded planar single integrator.

**The problem.** ``ṗ = u``, ``|u| <= v`` (``speed_limit: norm``), start ``x0``; a closed
convex domain ``D`` (the workspace, intersected with the convex "stay in" parts of an
until's left side); obstacles ``O_i`` whose interiors must be avoided (the mission's
obstacles active during the window, and the convex parts of the complement of the
until's left side); a target ``T = ∪_j T_j`` of closed convex polygons inside ``D``
whose interiors miss every obstacle. Then ``F[a,b] T`` (or ``left U[a,b] T``) from time 0
is satisfiable iff the shortest path from ``x0`` to ``T`` in ``D \\ ∪ int O_i`` has length
``L <= v·b·Δt``: drive along it at full speed, then wait at the arrival point (inside
``T ∩ D``, outside every obstacle) until a step in ``[a, b]``. Conversely any flown
trajectory that meets ``T`` by ``b·Δt`` is a path of length ``<= v·b·Δt``.

**The shortest path.** Shortest paths among polygonal obstacles are polygonal chains that
bend only at obstacle vertices (Lozano-Pérez & Wesley 1979): Dijkstra over the visibility
graph of the start and the obstacle vertices inside ``D`` gives the distance ``d(u)`` to
every vertex, and ``L = min_u d(u) + |u - π_j(u)|`` over vertices ``u`` and target parts
``T_j`` whose nearest point ``π_j(u)`` is visible from ``u`` (the last leg of a shortest
path to a convex set ends at the nearest point of the set, unless it grazes a vertex,
which is then the last bend). ``D`` is convex, so a segment between two points of ``D``
stays in ``D``; vertices where an obstacle edge crosses ``∂D`` are convex corners of the
free space and never bend a shortest path.

**Two computations, one verdict.**

* ``L_lo``: obstacles grown by ``EPS`` (``1e-7`` m, so that touching obstacles close the
  zero-width slit between them, and an obstacle on the domain's edge the slit along it,
  as the grid's union surface does), the target grown by ``EPS`` too, obstacles active
  during only *part* of the window left out (a relaxation). ``L_lo > v·T + slack`` proves the piece infeasible: every real path is
  at least ``L_lo - slack`` long, ``slack = 10·EPS·(vertices + 1)`` bounding what the
  growth can add to a path (gaps narrower than ``2·EPS`` count as closed).
* ``L_hi``: obstacles grown by ``δ``, the target and the domain shrunk by ``δ``
  (``δ = min(DELTA, clearance of the start / 2)``), the partially active obstacles kept
  for the whole window. A path of that length keeps ``δ`` of clearance from every
  obstacle and ends ``δ`` inside the target, so ``L_hi <= v·T`` proves the piece feasible.

Between the two (a band of about ``δ``) the verdict is marginal; where the problem is
outside this class (nonlinear predicates, 3-D, a per-axis speed bound, a target that
overlaps an obstacle, a start on a boundary) ``None``: the caller uses the grid.

For a double integrator the position path obeys the same speed bound (the 2-D
abstraction, ``abstraction.py``): ``L_lo > v·T`` is then sound infeasibility, and
feasibility is necessary only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from stl_preflight.mission.geometry import Bounds, grown
from stl_preflight.mission.visibility import shortest_tree
from stl_preflight.reach.polygons import Convex, HalfPlane, convex_parts, degenerate, polygon
from stl_preflight.stl.ast import And, Formula

EPS = 1e-7
DELTA = 1e-3

Box = Bounds  # xmin, xmax, ymin, ymax


@dataclass(frozen=True)
class PathProblem:
    """The geometry of one reach piece (all half-planes unit-normal, ``n·p <= c``)."""

    start: tuple[float, float]
    domain: tuple[HalfPlane, ...]
    obstacles: tuple[tuple[HalfPlane, ...], ...]  # active throughout the window
    partial: tuple[tuple[HalfPlane, ...], ...]  # active during part of it
    targets: tuple[tuple[HalfPlane, ...], ...]
    box: Box  # the workspace (all geometry is clipped to a box around it)


@dataclass(frozen=True)
class PathBounds:
    lo: float  # every path to the target is at least this long (minus ``slack``)
    hi: float  # a path with clearance of at most this length exists (inf: none shown)
    slack: float


def left_parts(
    q: Formula,
) -> tuple[list[HalfPlane], list[list[HalfPlane]]] | None:
    """An until's left side as (domain half-planes, obstacle parts): each conjunct is either
    convex (stay inside it) or the complement of a union of convex sets (avoid them)."""
    conjuncts = list(q.args) if isinstance(q, And) else [q]
    domain: list[HalfPlane] = []
    obstacles: list[list[HalfPlane]] = []
    for c in conjuncts:
        parts = convex_parts(c)
        if parts is not None and len(parts) == 1:
            domain += parts[0]
            continue
        neg = convex_parts(c, negate=True)
        if neg is None:
            return None
        obstacles += neg
    return domain, obstacles


def _polys(parts: tuple[tuple[HalfPlane, ...], ...], delta: float, box: Box) -> list[Convex]:
    out = []
    for planes in parts:
        p = polygon([(a, b, c + delta) for a, b, c in planes], box)
        if p is not None:
            out.append(p)
    return out


def _blocked(a: np.ndarray, b: np.ndarray, obstacles: list[Convex]) -> np.ndarray:
    """``blocked[i, j]``: the open segment ``a[i] → b[j]`` meets an obstacle's interior."""
    out = np.zeros((len(a), len(b)), dtype=bool)
    if not len(a) or not len(b):
        return out
    d = b[None, :, :] - a[:, None, :]  # (I, J, 2)
    for o in obstacles:
        lo = np.zeros(out.shape)
        hi = np.ones(out.shape)
        inside = np.ones(out.shape, dtype=bool)
        for nx, ny, c in o.planes:
            f0 = np.broadcast_to((nx * a[:, 0] + ny * a[:, 1] - c)[:, None], out.shape)
            fd = nx * d[..., 0] + ny * d[..., 1]
            flat = np.abs(fd) < 1e-15
            inside &= ~(flat & (f0 >= -1e-12))
            with np.errstate(divide="ignore", invalid="ignore"):
                s = (-1e-12 - f0) / fd
            hi = np.where(~flat & (fd > 0), np.minimum(hi, s), hi)
            lo = np.where(~flat & (fd < 0), np.maximum(lo, s), lo)
        out |= inside & (lo < hi - 1e-12)
    return out


def shortest(
    start: np.ndarray, domain: Convex, obstacles: list[Convex], targets: list[Convex]
) -> float:
    """Length of the shortest path from ``start`` to ``∪ targets`` in ``domain \\ ∪ int obstacles``."""
    if not targets:
        return math.inf
    if any(o.contains(start, -1e-12) for o in obstacles):
        return math.inf
    verts = [start]
    for o in obstacles:
        for v in o.vertices:
            if domain.contains(v) and not any(p.contains(v, -1e-12) for p in obstacles):
                verts.append(v)
    nodes = np.array(verts, dtype=float)
    free = ~_blocked(nodes, nodes, obstacles)  # every pair at once: one vectorised test
    dist, _ = shortest_tree(nodes, lambda u, w: bool(free[u, w]))
    best = math.inf
    reach = np.isfinite(dist)
    for t in targets:
        near = np.array([t.nearest(p) for p in nodes[reach]])
        ok = ~np.diagonal(_blocked(nodes[reach], near, obstacles))
        legs = np.hypot(*(near - nodes[reach]).T)
        cand = dist[reach] + legs
        if ok.any():
            best = min(best, float(cand[ok].min()))
    return best


def _clearance(p: np.ndarray, sets: list[Convex], domain: Convex) -> float:
    """Distance from ``p`` to the nearest obstacle and to the domain's boundary."""
    c = min((-max(a * p[0] + b * p[1] - cc for a, b, cc in domain.planes),), default=math.inf)
    for s in sets:
        q = s.nearest(p)
        c = min(c, float(np.hypot(*(q - p))))
    return c


def bounds(prob: PathProblem) -> PathBounds | None:
    """``L_lo`` and ``L_hi`` (module doc); None when a target overlaps an obstacle or is degenerate."""
    box = prob.box
    clip = grown(box, 1.0 + 0.1 * max(box[1] - box[0], box[3] - box[2]))
    start = np.array(prob.start, dtype=float)
    every = prob.obstacles + prob.partial
    targets: list[tuple[HalfPlane, ...]] = []
    for t in prob.targets:
        planes = [*t, *prob.domain]
        if polygon(planes, box) is None:
            if degenerate(planes, box):
                return None
            continue  # empty part
        for o in every:  # interiors must not overlap: the target would not be convex
            if polygon([*planes, *((a, b, c - 1e-9) for a, b, c in o)], box) is not None:
                return None
        targets.append(t)
    dom_lo = polygon(list(prob.domain), box)  # not grown: an obstacle on its edge closes it
    if dom_lo is None or not dom_lo.contains(start):
        return None
    obst_lo = _polys(prob.obstacles, EPS, clip)
    tgt_lo = _polys(tuple(tuple([*t, *prob.domain]) for t in targets), EPS, grown(box, EPS))
    lo = shortest(start, dom_lo, obst_lo, tgt_lo)
    slack = 10.0 * EPS * (sum(len(o.vertices) for o in obst_lo) + 1)
    true_dom = polygon(list(prob.domain), box)
    hi = math.inf
    if true_dom is not None and math.isfinite(lo):
        clear = _clearance(start, _polys(every, 0.0, clip), true_dom)
        delta = min(DELTA, 0.5 * clear)
        if delta > 10 * EPS:
            dom_hi = polygon([(a, b, c - delta) for a, b, c in prob.domain], grown(box, -delta))
            tgt_hi = _polys(
                tuple(tuple([*t, *prob.domain]) for t in targets), -delta, grown(box, -delta)
            )
            if dom_hi is not None:
                hi = shortest(start, dom_hi, _polys(every, delta, clip), tgt_hi)
    return PathBounds(lo, max(hi, lo), slack)
