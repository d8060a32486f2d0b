"""A first plan from a 2-D guide path: which side of each obstacle, at every step.

The hard part of a reach-avoid MILP is combinatorial: at every step, which face of each
obstacle the vehicle is beyond (narrow-passage: 452 binaries). The geometry already
answers it for one good plan: the exact shortest path from the start to the targets
among the obstacles grown by a clearance ``ρ`` (:mod:`.visibility`), flown along a
trapezoidal speed profile within the vehicle's limits, is at a known point ``p_k`` at
every planning sample ``k``. For each obstacle, the face with the largest signed distance
from ``p_k`` is the *face literal* of step ``k``; "sample ``k`` beyond that face by the
robustness ``r``" is one linear row (``x_k + r <= xmin`` for the left face, …), and
"the arrival sample inside the target shrunk by ``r``" four more.

**The restricted model** is the full model plus these rows (and, for the robustness
probe, ``r >= level``). Its feasible set is a subset of the full model's, so any point
it has is a feasible point of the full model: a valid incumbent, never a different
problem. With the faces given, presolve and propagation decide nearly every binary, so
the restricted model costs about a presolve. When the guide's timing or geometry does
not fit the dynamics the restricted model is infeasible and nothing is lost but that
presolve: the planner searches as without it. The point found is checked again against
the full model's rows and bounds (:meth:`.model.MilpModel.residual`).

**Levels.** For ``max_robustness`` the guide is first tried at the robustness probe's
level (:func:`.solve.probe_level`: the column's upper bound, within the gap): a point
there is optimal (no plan has ``r`` above the bound), which is the whole solve. Then at
the margin: a first plan that replaces phase 1. Other objectives try the margin only.

**Shape.** The guide reads specs that are a conjunction of ``G[0, ≥H]`` of negated x-y
boxes (obstacles for the whole flight), map obstacles active throughout, and one
``F[a,b]`` of a box or a disjunction of boxes (the targets). Any other shape, or a
vehicle that is not planar, gives no guide (``None``), and the planner searches as before.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.geometry import grown, xy_box
from stl_preflight.mission.model import Mission
from stl_preflight.mission.pathcheck import ACCEPT_TOL
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.problem import PlanProblem
from stl_preflight.plan.solve import probe_level
from stl_preflight.plan.solve_highs import solve_highs
from stl_preflight.plan.visibility import Box, shortest_polyline
from stl_preflight.stl.ast import Always, Eventually, Formula, Not, Or, TimeUnit
from stl_preflight.stl.decompose import conjuncts

Array = NDArray[np.float64]

#: the guide keeps this much more than the clearance asked for (rows hold with slack)
EXTRA = 1e-6
#: (fraction of max speed, fraction of max acceleration) of the guide's speed profiles,
#: tried in order: a gentle one first (the dynamics follow it easily), the full limits last
PROFILES = ((0.8, 0.5), (1.0, 1.0))


@dataclass(frozen=True)
class Layout:
    """The reach-avoid geometry of a spec (see the module docstring)."""

    obstacles: tuple[Box, ...]
    targets: tuple[Box, ...]
    window: tuple[int, int]  # the F window, mission steps


def layout(formula: Formula, mission: Mission, time_unit: TimeUnit) -> Layout | None:
    """The obstacles, targets and target window of ``formula``, or ``None`` (other shape)."""
    if mission.vehicle.is_3d or not {"x", "y"} <= set(mission.state_vars):
        return None
    horizon = mission.horizon_steps

    def steps(node: Always | Eventually) -> tuple[int, int]:
        return node.interval.to_steps(time_unit, mission.time_step_s, horizon)

    obstacles: list[Box] = []
    targets: list[Box] | None = None
    window = (0, horizon)
    for part in conjuncts(formula):
        if isinstance(part, Always):
            a, b = steps(part)
            body = conjuncts(part.arg)
            boxes = [xy_box(g.arg) if isinstance(g, Not) else None for g in body]
            if a != 0 or b < horizon or any(bx is None for bx in boxes):
                return None
            obstacles += [bx for bx in boxes if bx is not None]
        elif isinstance(part, Eventually) and targets is None:
            alts = part.arg.args if isinstance(part.arg, Or) else (part.arg,)
            found = [xy_box(g) for g in alts]
            if any(bx is None for bx in found):
                return None
            targets = [bx for bx in found if bx is not None]
            window = steps(part)
        else:
            return None
    for region in mission.regions:
        if region.role != "obstacle":
            continue
        if region.box is None or len(region.box) != 4 or region.active is not None:
            return None
        obstacles.append(tuple(float(v) for v in region.box))  # type: ignore[arg-type]
    if not targets:
        return None
    return Layout(tuple(obstacles), tuple(targets), window)


def _leg(length: float, speed: float, accel: float) -> tuple[float, float]:
    """``(duration, cruise speed)`` of the fastest rest-to-rest trapezoid over ``length``
    (a triangle when ``length < v²/a``; ``accel = inf``: constant speed, no ramps)."""
    cruise = min(speed, math.sqrt(length * accel)) if math.isfinite(accel) else speed
    if cruise <= 0:
        return 0.0, 0.0
    ramp = cruise / accel if math.isfinite(accel) else 0.0
    return length / cruise + ramp, cruise


def _along(tau: float, length: float, total: float, cruise: float, accel: float) -> float:
    """Distance covered at time ``tau`` of the leg ``_leg`` describes."""
    if tau >= total or cruise <= 0:
        return length
    ramp = cruise / accel if math.isfinite(accel) else 0.0
    if tau < ramp:
        return 0.5 * accel * tau**2
    if tau <= total - ramp:
        return cruise * (tau - 0.5 * ramp)
    return length - 0.5 * accel * (total - tau) ** 2


def timed(
    polyline: Sequence[tuple[float, float]], samples: int, dt_s: float, speed: float, accel: float
) -> tuple[Array, int] | None:
    """Points of the polyline at samples ``0..samples`` and the sample of arrival; ``None``
    if the polyline takes longer than ``samples``.

    Each leg is flown rest to rest along its fastest trapezoid within ``speed`` and
    ``accel`` (``L/v + v/a``, or ``2√(L/a)`` for a short leg): stopping at every bend is
    what a double integrator can follow there exactly (a bend at full speed overshoots
    into the obstacle the bend goes around). After arrival the guide waits at the end.
    """
    pts = np.asarray(polyline, dtype=float)
    legs = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
    timing = [_leg(float(length), speed, accel) for length in legs]
    ends = np.cumsum([0.0] + [d for d, _ in timing])
    arrive = max(1, math.ceil(ends[-1] / dt_s - 1e-9))
    if arrive > samples:
        return None
    out = np.repeat(pts[-1:], samples + 1, axis=0)
    for k in range(samples + 1):
        t = k * dt_s
        if t >= ends[-1]:
            break
        i = int(np.searchsorted(ends, t, side="right")) - 1
        d, cruise = timing[i]
        s = _along(t - ends[i], float(legs[i]), d, cruise, accel)
        out[k] = pts[i] + (pts[i + 1] - pts[i]) * (s / legs[i] if legs[i] > 0 else 0.0)
    return out, arrive


def face_rows(
    problem: PlanProblem, points: Array, arrive: int, lay: Layout, target: Box
) -> list[tuple[dict[int, float], float]]:
    """The restricted model's rows ``Σ a·x <= c`` (module docstring): per sample and
    obstacle the face literal of the guide point, and the arrival inside the target."""
    ix, iy = problem.dynamics.state_names.index("x"), problem.dynamics.state_names.index("y")
    r = problem.r_col
    rows: list[tuple[dict[int, float], float]] = []
    for k in range(1, points.shape[0]):
        cx, cy = int(problem.x_index[k, ix]), int(problem.x_index[k, iy])
        px, py = points[k]
        for b in lay.obstacles:
            dist = (b[0] - px, px - b[1], b[2] - py, py - b[3])
            face = int(np.argmax(dist))
            col, sign, bound = (
                (cx, 1.0, b[0]),
                (cx, -1.0, -b[1]),
                (cy, 1.0, b[2]),
                (cy, -1.0, -b[3]),
            )[face]
            rows.append(({col: sign, r: 1.0}, bound))
    cx, cy = int(problem.x_index[arrive, ix]), int(problem.x_index[arrive, iy])
    rows += [
        ({cx: -1.0, r: 1.0}, -target[0]),
        ({cx: 1.0, r: 1.0}, target[1]),
        ({cy: -1.0, r: 1.0}, -target[2]),
        ({cy: 1.0, r: 1.0}, target[3]),
    ]
    return rows


def guides(
    problem: PlanProblem, lay: Layout, mission: Mission, clearance: float
) -> list[tuple[Array, int, Box]]:
    """Timed guide paths with ``clearance`` (one per speed profile that fits the window)."""
    model = problem.model
    ix, iy = problem.dynamics.state_names.index("x"), problem.dynamics.state_names.index("y")
    start = (
        float(model.col_lo[problem.x_index[0, ix]]),
        float(model.col_lo[problem.x_index[0, iy]]),
    )
    ws = mission.workspace
    grow = clearance + EXTRA
    pairs = [(b, grown(b, -grow)) for b in lay.targets]
    pairs = [(b, t) for b, t in pairs if t[0] <= t[1] and t[2] <= t[3]]  # deep enough
    targets = [t for _, t in pairs]
    line = shortest_polyline(
        start,
        [grown(b, grow) for b in lay.obstacles],
        targets,
        (ws.x[0], ws.x[1], ws.y[0], ws.y[1]),
    )
    if line is None:
        return []
    end = np.array(line[-1])
    target = next(  # the original box whose shrunk copy the guide ends in
        (
            b
            for b, t in pairs
            if t[0] - 1e-9 <= end[0] <= t[1] + 1e-9 and t[2] - 1e-9 <= end[1] <= t[3] + 1e-9
        ),
        None,
    )
    if target is None:
        return []
    sub = problem.substeps
    first, last = lay.window[0] * sub, min(lay.window[1] * sub, problem.steps)
    accel = mission.vehicle.accel if mission.vehicle.is_double else math.inf
    out = []
    for fv, fa in PROFILES:
        got = timed(
            line,
            problem.steps,
            problem.dynamics.dt_s,
            fv * mission.vehicle.max_speed,
            fa * accel,
        )
        if got is None:
            continue
        pts, arrive = got
        arrive = max(first, -(-arrive // sub) * sub)  # on a mission step, inside the window
        if arrive <= last:
            out.append((pts, arrive, target))
    return out


def restricted(
    problem: PlanProblem, rows: list[tuple[dict[int, float], float]], level: float
) -> MilpModel:
    """The full model, zero objective, ``r >= level`` and the guide's ``rows`` added."""
    model = problem.model
    r = np.array([problem.r_col], dtype=np.int64)
    hi = model.col_hi[r]
    zero = model.with_cost(np.zeros(model.num_cols)).with_col_bounds(r, np.minimum([level], hi), hi)
    a_row = np.concatenate([np.full(len(c), i, dtype=np.int64) for i, (c, _) in enumerate(rows)])
    a_col = np.concatenate([np.fromiter(c.keys(), dtype=np.int64) for c, _ in rows])
    a_val = np.concatenate([np.fromiter(c.values(), dtype=float) for c, _ in rows])
    bound = np.array([b for _, b in rows], dtype=float)
    return zero.with_rows(np.full(len(rows), -np.inf), bound, a_row, a_col, a_val)


def guide_start(
    problem: PlanProblem,
    formula: Formula,
    mission: Mission,
    *,
    time_unit: TimeUnit,
    mip_gap: float,
    time_limit_s: float,
    threads: int,
) -> Array | None:
    """A feasible point of ``problem.model`` from a guide path, or ``None`` (module doc).

    The point of the highest level that works; each restricted solve is a feasibility
    solve stopped at its first point, within what is left of ``time_limit_s``.
    """
    lay = layout(formula, mission, time_unit)
    if lay is None or problem.model.num_binaries == 0:
        return None
    t0 = time.perf_counter()
    model = problem.model
    levels = [float(model.col_lo[problem.r_col])]
    top = probe_level(model, problem.r_col, mip_gap)
    if top is not None and problem.objective == "max_robustness":
        levels.insert(0, top)
    for level in levels:
        for points, arrive, target in guides(problem, lay, mission, level):
            left = time_limit_s - (time.perf_counter() - t0)
            if left <= 0.02:
                return None
            trial = restricted(problem, face_rows(problem, points, arrive, lay, target), level)
            out = solve_highs(
                trial, time_limit_s=left, mip_gap=1.0, threads=threads, first_solution=True
            )
            if out.x is not None and model.residual(out.x) <= ACCEPT_TOL:
                return out.x
    return None
