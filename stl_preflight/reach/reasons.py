"""Why a piece is infeasible: empty targets, blocking regions, deadlines.

* **Target checks** (reach pieces ``F[a,b] p`` / ``q U p``): if ``h_p > L·Δ·√n/2`` at
  every grid point of the workspace, ``S_p ∩ workspace`` is empty (``h_p`` is
  L-Lipschitz, so no point between grid points can be negative); a second look on a
  grid three times the workspace tells "outside the workspace" from "empty".
* **Blocking regions**: re-solve with each candidate obstacle removed (candidates:
  obstacles active during the piece's horizon, nearest to the start–target segment
  first, at most ``Settings.reach_max_blocking_candidates``); a region blocks if the piece
  becomes *feasible* without it. If no single removal helps, remove all candidates; if
  that helps, a deletion filter shrinks the set to a minimal blocking set.
* **Deadline**: the forward reachable set ``R(t)`` from the start (value
  ``‖x - x0‖_∞`` at ``t = 0`` — the exact reach metric of the box-bounded single
  integrator — evolved forward with the obstacles at their mission times) is solved
  once; the earliest step ``k >= a`` at which ``R(k·dt) ∩ S_p ≠ ∅`` is the earliest
  deadline that makes ``F[a,k] p`` feasible (the single integrator can wait inside
  ``S_p`` for the next step). The start is a ball of one cell (a point has no negative
  values on a grid), which alone would make ``k`` early by at most ``Δ / v_max``
  seconds; but the ball's value has a plateau at ``-Δ`` whose edge the first-order
  scheme's diffusion rounds, so the front lags and ``k`` comes out late (about a second
  at Δ = 0.25 m). ``check_feasibility`` therefore only uses ``k`` to seed a bisection with
  the piece's own tube (``reach.explain.bracket_deadline``), which reports proven bounds only; where
  the exact shortest-path method applies, its deadline is used instead (``exact.earliest``). For ``q U[a,b] p`` the
  forward set is confined to ``S_q`` (``path``). For the box-bounded single integrator the forward problem is
  the backward one with the same dynamics (the control set is symmetric), so the same
  solver runs it with solver time ``τ = -t``. For a double integrator this is computed
  on the 2-D abstraction and is a lower bound. With a disturbance (``Vehicle.disturbance``)
  the forward set of the game is not the backward one, so ``k`` is only an estimate there
  too; the bisection with the piece's own (game) tube is what proves the bounds.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from stl_preflight.reach.grids import position_grid
from stl_preflight.reach.report import Reason
from stl_preflight.reach.solver import Problem, Stretch, solve
from stl_preflight.reach.surfaces import rho, surface
from stl_preflight.reach.tubes import ReachContext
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
    unref,
)
from stl_preflight.stl.printer import to_text


class ReachTarget(NamedTuple):
    """The state formula a reach piece must get to, and the ``F``/``U`` node that asks."""

    target: Formula
    node: Eventually | Until


def reach_target(f: Formula) -> ReachTarget | None:
    """``(p, node)`` when ``f`` is ``F[a,b] p`` or ``q U[a,b] p`` with a state formula ``p``."""
    top = unref(f)
    if isinstance(top, Eventually) and is_temporal_free(top.arg):
        return ReachTarget(top.arg, top)
    if isinstance(top, Until) and is_temporal_free(top.right):
        return ReachTarget(top.right, top)
    return None


def target_check(p: Formula, ctx: ReachContext) -> Reason | None:
    """``empty_target`` / ``target_outside_workspace`` when ``S_p`` misses the workspace."""
    if not state_positional(p):
        return None
    ws = ctx.mission.workspace
    names = ctx.position_names
    bounds = {"x": ws.x, "y": ws.y, "z": ws.z or (0.0, 1.0)}
    same = ctx.grid.names == names
    mesh = ctx.mesh if same else position_grid(bounds, names, max(ctx.grid.spacings[:2])).mesh()
    inside = np.ones(next(iter(mesh.values())).shape, dtype=bool)
    for n in names:
        lo, hi = bounds[n]
        inside &= (mesh[n] >= lo - 1e-9) & (mesh[n] <= hi + 1e-9)
    h = ctx.surface(p) if same else surface(p, mesh)
    spacing = max(ctx.grid.spacings[: len(names)])
    slack = spacing * math.sqrt(len(names)) / 2
    if float(h[inside].min()) <= slack:
        return None
    big = {
        n: (
            bounds[n][0] - (bounds[n][1] - bounds[n][0]),
            bounds[n][1] + (bounds[n][1] - bounds[n][0]),
        )
        for n in names
    }
    coarse = position_grid(big, names, 3 * spacing).mesh()
    if float(surface(p, coarse).min()) <= 3 * slack:
        return Reason(
            kind="target_outside_workspace", message="the target lies outside the workspace"
        )
    return Reason(
        kind="empty_target", message="no state satisfies the target (its satisfying set is empty)"
    )


def state_positional(p: Formula) -> bool:
    from stl_preflight.stl.ast import state_vars

    return state_vars(p) <= {"x", "y", "z"}


def blocking(
    ctx: ReachContext,
    feasible_without: Callable[[ReachContext], bool],
    candidates: list[str],
) -> list[str] | None:
    """Regions whose removal makes the piece feasible (singles first, else a minimal set)."""
    singles = [c for c in candidates if feasible_without(ctx.without([c]))]
    if singles:
        return singles
    if len(candidates) < 2 or not feasible_without(ctx.without(candidates)):
        return None
    # deletion filter over the *removed* set: drop members whose return keeps it feasible
    removed = list(candidates)
    for c in list(candidates):
        trial = [n for n in removed if n != c]
        if trial and feasible_without(ctx.without(trial)):
            removed = trial
    return removed


def candidates(
    ctx: ReachContext, x0: dict[str, float], p: Formula, hi_s: float, limit: int
) -> list[str]:
    """Obstacles active during ``[0, hi_s]``, nearest to the start–target segment first."""
    mesh = ctx.mesh
    h = ctx.surface(p)
    idx = np.unravel_index(int(np.argmin(h)), h.shape)
    target = np.array([float(mesh[n][idx]) for n in ctx.position_names[:2]])
    start = np.array([x0[n] for n in ctx.position_names[:2]])
    scored = []
    for o in ctx.obstacles:
        if o.name in ctx.removed:
            continue
        if o.windows is not None and not any(a * ctx.dt <= hi_s and b >= 0 for a, b in o.windows):
            continue
        if o.windows is not None and not o.windows:
            continue
        centre = _centre(o.avoid.box, o.avoid.formula, ctx)
        if centre is None:
            continue
        scored.append((_segment_distance(centre, start, target), o.name))
    scored.sort()
    return [name for _, name in scored[:limit]]


def _centre(
    box: tuple[float, ...] | None, formula: Formula | None, ctx: ReachContext
) -> np.ndarray | None:
    if box is not None:
        return np.array([(box[0] + box[1]) / 2, (box[2] + box[3]) / 2])
    if formula is None:
        return None
    mesh = ctx.mesh
    r = np.asarray(rho(formula, mesh))
    if not (r >= 0).any():
        return None
    return np.array([float(mesh[n][r >= 0].mean()) for n in ctx.position_names[:2]])


def _segment_distance(c: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    t = 0.0 if not ab.any() else float(np.clip(np.dot(c - a, ab) / np.dot(ab, ab), 0.0, 1.0))
    return float(np.linalg.norm(c - (a + t * ab)))


class _Found(Exception):
    pass


def earliest_step(
    ctx: ReachContext,
    x0: dict[str, float],
    p: Formula,
    a_step: int,
    max_steps: int,
    tol_lo: float,
    path: Formula | None = None,
) -> int | None:
    """The earliest step ``k >= a_step`` (``<= max_steps``) at which the forward reachable
    set meets ``S_p``; None if it never does within ``max_steps``.

    ``path`` (for ``path U[a,b] p``): the forward set is also confined to ``S_path``
    (a state constraint ``max(h_C, h_path)``, as in the until tube), and it must meet
    ``S_p ∩ S_path`` (``path`` holds up to and at the reach time).
    """
    mesh = ctx.mesh
    names = ctx.position_names
    # the value must go negative inside the reachable set, so start from a ball of one cell
    radius = max(ctx.grid.spacings[: len(names)])
    dist = (np.max(np.stack([np.abs(mesh[n] - x0[n]) for n in names]), axis=0) - radius).astype(
        np.float32
    )
    target = ctx.surface(p)
    h_path = None if path is None else ctx.surface(path)
    if h_path is not None:
        target = ctx._combine(np.maximum, target, h_path)
    dt = ctx.dt
    found: list[int] = []

    def meets(values: np.ndarray) -> bool:
        return float(np.min(np.maximum(values, target))) < 0.0

    def constraint(t_s: float) -> np.ndarray:
        c = ctx.avoid(ctx.active(t_s))
        return c if h_path is None else ctx._combine(np.maximum, c, h_path)

    if a_step <= 0 and meets(np.maximum(dist, constraint(0.0))):
        return 0
    stretches = []
    for k in range(max_steps):
        mid = (k + 0.5) * dt
        stretches.append(Stretch(-k * dt, -(k + 1) * dt, None, constraint(mid), label=str(k + 1)))

    def on_boundary(stretch: Stretch, values: np.ndarray) -> None:
        k = int(stretch.label)
        if k >= a_step and meets(values):
            found.append(k)
            raise _Found

    try:
        solve(
            Problem(dist, tuple(stretches)), ctx.grid, ctx.dynamics, accuracy=ctx.accuracy,
            on_boundary=on_boundary, progress=ctx.progress, label="deadline", budget=ctx.budget,
        )  # fmt: skip
    except _Found:
        return found[0]
    return None


def past_horizon(f: Formula, ctx: ReachContext) -> Reason | None:
    """``past_horizon`` when some interval of ``f`` (evaluated at step 0) runs past the
    mission's last step: the flight ends there, so what it asks for after that cannot be
    met. A temporal node spans from the sum of the window starts above and at it to the
    sum of the window ends."""
    horizon = ctx.mission.horizon_steps
    over: list[tuple[int, int, Formula]] = []

    def walk_ends(g: Formula, first: int, last: int) -> None:
        if isinstance(g, Ref):
            walk_ends(g.body, first, last)
        elif isinstance(g, Not):
            walk_ends(g.arg, first, last)
        elif isinstance(g, (And, Or)):
            for arg in g.args:
                walk_ends(arg, first, last)
        elif isinstance(g, (Always, Eventually, Until)):
            lo, hi = ctx.steps(g.interval)
            start, end = first + max(0, lo), last + max(0, hi)
            if end > horizon:
                over.append((end, start, g))
            for child in (g.arg,) if isinstance(g, (Always, Eventually)) else (g.left, g.right):
                walk_ends(child, start, end)

    walk_ends(f, 0, 0)
    if not over:
        return None
    worst = max(end for end, _, _ in over)
    parts = [
        f"{to_text(g)} starts at step {start}, {start - horizon} steps after it"
        if start > horizon
        else f"{to_text(g)} reaches step {end}, {end - horizon} steps past it"
        for end, start, g in over
    ]
    return Reason(
        kind="past_horizon", horizon_step=horizon, steps_past_horizon=worst - horizon,
        message=(f"the flight ends at step {horizon} (the mission's horizon_steps): "
                 + "; ".join(parts) + "; within the flight it cannot be met"),
    )  # fmt: skip
