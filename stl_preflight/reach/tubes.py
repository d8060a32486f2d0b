"""STL shapes as backward reachable tubes, with the mission's time-windowed obstacles.

Time: STL step ``k`` is mission time ``k·dt`` seconds (``dt = time_step_s``); the BRT is
solved in continuous time ``t`` (seconds). Value functions are ``h`` (negative = the
formula can be satisfied from there), ``h_p = -rho_p`` for a state formula ``p``, and
the mission's avoid set ``C(t)`` (the obstacles active at ``t``, the outside of the
workspace and, for the double integrator, ``|v_i| > v_max``) is a constraint of every
tube. With windows ``[a,b]`` in seconds (``a·dt``, ``b·dt``) and ``T = b·dt``:

* ``F[a,b] p``  reach:      ``V(T) = max(h_p, h_C(T))``; backwards
  ``V <- max(min(V + dt·H, h_p if t ∈ [a,b] else +inf), h_C(t))`` (target only
  inside the window — the paper's ``T_{φ2}`` — so ``h(0, x0) < 0`` iff some control
  enters ``S_p`` at a time ``s ∈ [a·dt, b·dt]`` avoiding ``C`` on ``[0, s]``).
* ``G[a,b] p``  invariance: ``V(T) = max(h_p, h_C)``; ``V <- max(V + dt·H,
  max(h_C(t), h_p if t ∈ [a,b]))``: stay in ``S_p`` for all ``t ∈ [a·dt, b·dt]``.
* ``p U[a,b] q`` reach-avoid: target ``max(h_q, h_p)`` inside ``[a,b]``, constraint
  ``max(h_C, h_p)`` on ``[0, b]`` (Chen et al. 2018; ``p`` holds up to and at the
  reach time, as in the discrete semantics' ``t'' ∈ [t, t']``).
* nested temporal operators: the inner formula's value function becomes the outer
  target/constraint (Chen et al. 2018, composition of value functions). An inner formula
  is evaluated at a range of times ``[e0, e1]`` (the sums of the enclosing windows); its
  tube is solved once with the obstacles active during the *whole* span its trajectory
  can occupy (``[e0, e1 + b·dt]``, cut at the horizon); obstacles active only part of that
  span are dropped there (and kept in the outer tube), which enlarges the inner
  satisfiable set.
* **the horizon** ``H = horizon_steps·dt`` is the end of the flight: every window is cut
  at it (``clipped_window``); a window that lies wholly past it makes ``F``/``U`` false and
  ``G`` true. For an inner formula evaluated over ``[e0, e1]`` the cut takes the larger
  satisfying set (``F``/``U`` to ``H - e0``, ``G`` to ``H - e1``), so the composition stays
  an over-approximation (sound for infeasibility), exact for top-level pieces.
* Boolean combinations: ``h(φ1 ∨ φ2) = min`` (exact: either may be chosen);
  ``h(φ1 ∧ φ2) = max`` of the separately solved tubes (a *necessary* condition: one
  control must serve both, which max does not check — the paper's footnote).
* negation is pushed to the predicates first (``¬G p = F ¬p``, ``¬F p = G ¬p``);
  ``¬(p U q)`` has no tube here (:class:`Unsupported`).

**What is proven (continuous vs discrete time).** The discrete semantics asks for
``x(k·dt) ∈ S_p`` at some integer step ``k ∈ [a, b]``; the tube asks for entry at some
real ``s ∈ [a·dt, b·dt]``. A discrete witness flown continuously (as the vehicle flies)
*is* a continuous witness, so ``h(0, x0) > 0`` (no continuous witness) proves that no
flyable trajectory satisfies the piece: infeasibility is sound for the flown mission.
Conversely a continuous witness may enter ``S_p`` between steps; the single integrator
(and the double integrator's 2-D abstraction) can stop and wait inside ``S_p`` for the
next step, but the double integrator cannot stop instantly, and a discrete planner
checks constraints only at steps. So ``h < 0`` shows the *flown* piece feasible (exact
for flat F/G/U of state formulas, necessary for compositions); the discrete plan is the
planner's business. Obstacles are enforced at every instant (a drone cannot jump over
the school zone between two samples).

What each piece claims about obstacles: the constraint holds on ``[0, s]`` for a reach
(until the target is entered), on ``[0, b·dt]`` for invariance and until. What happens
after the piece's own horizon is another piece's (and the joint check's) business, so
the check is a relaxation of "piece ∧ avoid obstacles for the whole mission" — again
sound for infeasibility.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from stl_preflight.mission.model import Mission
from stl_preflight.reach.cache import ResultCache, array_digest, make_key
from stl_preflight.reach.dynamics import ReachDynamics
from stl_preflight.reach.grids import GridSpec
from stl_preflight.reach.report import Method
from stl_preflight.reach.solver import Problem, ProgressFn, SolveStats, Stretch, WallClock, solve
from stl_preflight.reach.surfaces import BIG, AvoidRegion, avoid_surface, outside_slabs, surface
from stl_preflight.stl.ast import (
    PAST,
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Historically,
    Interval,
    Not,
    Once,
    Or,
    Predicate,
    Ref,
    Since,
    TimeUnit,
    Until,
    is_temporal_free,
)

VERSION = "tubes-2"  # tubes-2: windows cut at the horizon; norm speed sets


class Unsupported(Exception):
    """A formula shape this module has no tube for (the caller reports it as marginal)."""


PAST_TIME_REASON = (
    "it uses a past-time operator (O, H or S), for which reachability has no tube: the "
    "piece is left undecided here and the spec is decided by the joint (planner) check"
)


# --------------------------------------------------------------------------- NNF


def nnf(f: Formula, negate: bool = False) -> Formula:
    """Negation normal form: ``Not`` only directly above state formulas."""
    if isinstance(f, Ref):
        if is_temporal_free(f.body):
            return Not(f) if negate else f
        return nnf(f.body, negate)
    if isinstance(f, (BoolConst, Predicate)):
        if isinstance(f, BoolConst) and negate:
            return BoolConst(not f.value)
        return Not(f) if negate else f
    if isinstance(f, Not):
        return nnf(f.arg, not negate)
    if isinstance(f, And):
        args = tuple(nnf(a, negate) for a in f.args)
        return Or(args) if negate else And(args)
    if isinstance(f, Or):
        args = tuple(nnf(a, negate) for a in f.args)
        return And(args) if negate else Or(args)
    if isinstance(f, Always):
        inner = nnf(f.arg, negate)
        return Eventually(f.interval, inner) if negate else Always(f.interval, inner)
    if isinstance(f, Eventually):
        inner = nnf(f.arg, negate)
        return Always(f.interval, inner) if negate else Eventually(f.interval, inner)
    if isinstance(f, Until):
        if negate:
            raise Unsupported("a negated until (¬(p U q)) has no reachability tube here")
        return Until(f.interval, nnf(f.left), nnf(f.right))
    if isinstance(f, PAST):
        raise Unsupported(PAST_TIME_REASON)
    raise TypeError(f"not a formula: {f!r}")


# --------------------------------------------------------------------------- context


@dataclass(frozen=True)
class Obstacle:
    name: str
    avoid: AvoidRegion
    windows: tuple[tuple[int, int], ...] | None  # inclusive steps; None = always

    def active_during(self, lo_s: float, hi_s: float, dt: float) -> bool:
        """Active at every instant of [lo_s, hi_s]."""
        if self.windows is None:
            return True
        return any(a * dt <= lo_s + 1e-9 and hi_s - 1e-9 <= b * dt for a, b in self.windows)

    def active_at(self, t_s: float, dt: float) -> bool:
        if self.windows is None:
            return True
        return any(a * dt - 1e-9 <= t_s <= b * dt + 1e-9 for a, b in self.windows)


@dataclass
class SolveRecord:
    key: str
    cache_hit: bool
    stats: SolveStats | None


@dataclass
class ReachContext:
    """Everything a tube needs: the grid, the model, the obstacles, the clock, the cache."""

    mission: Mission
    grid: GridSpec
    dynamics: ReachDynamics
    method: Method  # a grid method: "2d-abstraction", "2d-grid", "3d-grid", "4d-grid", ...
    obstacles: tuple[Obstacle, ...]
    time_unit: TimeUnit
    accuracy: str
    cache: ResultCache
    early_stop: bool = True
    removed: frozenset[str] = frozenset()
    speed_limit: float | None = None  # the speed bound as a state constraint (4-D)
    speed_shape: str = "norm"  # |(vx, vy)| <= speed_limit, or per axis (Vehicle.speed_limit)
    progress: ProgressFn | None = None
    position_names: tuple[str, ...] = ("x", "y")
    budget: WallClock | None = None
    solves: list[SolveRecord] = field(default_factory=list)
    _mesh: dict[str, np.ndarray] | None = None
    _surfaces: dict[Any, np.ndarray] = field(default_factory=dict)
    _digests: dict[int, str] = field(default_factory=dict)
    _values: dict[Any, np.ndarray] = field(default_factory=dict)

    @property
    def dt(self) -> float:
        return float(self.mission.time_step_s)

    @property
    def mesh(self) -> dict[str, np.ndarray]:
        if self._mesh is None:
            self._mesh = self.grid.mesh()
        return self._mesh

    def without(self, names: Sequence[str]) -> ReachContext:
        """The same context with some obstacles removed (for "what blocks it")."""
        return ReachContext(
            self.mission, self.grid, self.dynamics, self.method, self.obstacles, self.time_unit,
            self.accuracy, self.cache, self.early_stop, self.removed | frozenset(names),
            self.speed_limit, self.speed_shape, self.progress, self.position_names, self.budget,
            self.solves, self._mesh, self._surfaces, self._digests, self._values,
        )  # fmt: skip

    def extended(self, horizon_steps: int) -> ReachContext:
        """The same context with the flight ending at ``horizon_steps`` (for deadline
        suggestions past the mission's horizon: "it would take until step k")."""
        if horizon_steps <= self.mission.horizon_steps:
            return self
        longer = self.mission.model_copy(update={"horizon_steps": int(horizon_steps)})
        return dataclasses.replace(self, mission=longer)

    def steps(self, interval: Interval) -> tuple[int, int]:
        return interval.to_steps(self.time_unit, self.dt, self.mission.horizon_steps)

    # ------------------------------------------------------------------ arrays (memoised)
    def surface(self, f: Formula) -> np.ndarray:
        key = ("s", f)
        if key not in self._surfaces:
            self._surfaces[key] = surface(f, self.mesh).astype(np.float32)
        return self._surfaces[key]

    def avoid(self, names: frozenset[str]) -> np.ndarray:
        """``h_C`` for the named active obstacles plus the outside of the workspace (+ speed)."""
        key = ("c", names)
        if key not in self._surfaces:
            ws = self.mission.workspace
            bounds = [ws.x, ws.y] + ([ws.z] if len(self.position_names) == 3 and ws.z else [])
            pad = 10.0 * max(b[1] - b[0] for b in bounds)
            regions = [o.avoid for o in self.obstacles if o.name in names]
            regions += outside_slabs(bounds, pad)
            h = avoid_surface(regions, self.mesh, self.position_names)
            if self.speed_limit is not None:
                vx, vy = self.mesh["vx"], self.mesh["vy"]
                if self.speed_shape == "norm":
                    speed = np.hypot(vx, vy) - self.speed_limit
                else:
                    speed = np.maximum(np.abs(vx), np.abs(vy)) - self.speed_limit
                h = np.maximum(h, speed)
            self._surfaces[key] = h.astype(np.float32)
        return self._surfaces[key]

    def active(self, t_s: float) -> frozenset[str]:
        return frozenset(
            o.name
            for o in self.obstacles
            if o.name not in self.removed and o.active_at(t_s, self.dt)
        )

    def active_throughout(self, lo_s: float, hi_s: float) -> frozenset[str]:
        return frozenset(
            o.name
            for o in self.obstacles
            if o.name not in self.removed and o.active_during(lo_s, hi_s, self.dt)
        )

    def change_points(self, hi_s: float) -> set[float]:
        pts: set[float] = set()
        for o in self.obstacles:
            for a, b in o.windows or ():
                for t in (a * self.dt, b * self.dt):
                    if 0.0 < t < hi_s:
                        pts.add(float(t))
        return pts

    def const(self, value: float) -> np.ndarray:
        key = ("k", value)
        if key not in self._surfaces:
            self._surfaces[key] = np.full(self.grid.shape, value, dtype=np.float32)
        return self._surfaces[key]

    def digest(self, a: np.ndarray) -> str:
        k = id(a)
        if k not in self._digests:
            self._digests[k] = array_digest(a)
        return self._digests[k]

    def _combine(self, op: Callable[..., np.ndarray], a: np.ndarray, b: np.ndarray) -> np.ndarray:
        key = (op.__name__, id(a), id(b))
        if key not in self._surfaces:
            self._surfaces[key] = op(a, b).astype(np.float32)
        return self._surfaces[key]

    # ------------------------------------------------------------------ solving
    def run(self, problem: Problem, label: str) -> np.ndarray:
        parts: list[Any] = [
            VERSION, self.grid.key(), repr(self.dynamics), self.accuracy, self.early_stop,
            self.digest(problem.terminal),
        ]  # fmt: skip
        for s in problem.stretches:
            parts.append((
                round(s.t_hi, 9), round(s.t_lo, 9),
                None if s.target is None else self.digest(s.target),
                None if s.constraint is None else self.digest(s.constraint),
            ))  # fmt: skip
        key = make_key(parts)
        if key in self._values:
            self.solves.append(SolveRecord(key, True, None))
            return self._values[key]
        hit = self.cache.get(key)
        if hit is not None:
            self.solves.append(SolveRecord(key, True, None))
            self._values[key] = hit["value"]
            return hit["value"]
        value, stats = solve(
            problem, self.grid, self.dynamics, accuracy=self.accuracy,
            early_stop=self.early_stop, progress=self.progress, label=label, budget=self.budget,
        )  # fmt: skip
        self.solves.append(SolveRecord(key, False, stats))
        self.cache.put(key, {"value": value})
        self._values[key] = value
        return value


# --------------------------------------------------------------------------- tubes


def horizon_steps(f: Formula, ctx: ReachContext) -> int:
    """Steps of trajectory ``f`` reads beyond its evaluation time (sum of nested window ends)."""
    if isinstance(f, (BoolConst, Predicate)):
        return 0
    if isinstance(f, (Ref, Not)):
        return horizon_steps(f.body if isinstance(f, Ref) else f.arg, ctx)
    if isinstance(f, (And, Or)):
        return max(horizon_steps(a, ctx) for a in f.args)
    if isinstance(f, (Always, Eventually)):
        return max(0, ctx.steps(f.interval)[1]) + horizon_steps(f.arg, ctx)
    if isinstance(f, (Once, Historically)):  # past time: looks back only
        return horizon_steps(f.arg, ctx)
    if isinstance(f, Since):
        return max(horizon_steps(f.left, ctx), horizon_steps(f.right, ctx))
    return max(0, ctx.steps(f.interval)[1]) + max(
        horizon_steps(f.left, ctx), horizon_steps(f.right, ctx)
    )


def value_at_zero(f: Formula, ctx: ReachContext) -> np.ndarray:
    """``h_f(0, ·)`` on the grid for a formula evaluated at mission time 0.

    ``f`` is first put in negation normal form; the top-level temporal operators see the
    obstacles with their time windows, nested ones the obstacles static over their span.
    """
    return _value(nnf(f), ctx, span=None)


def _value(f: Formula, ctx: ReachContext, span: tuple[float, float] | None) -> np.ndarray:
    if is_temporal_free(f):
        return ctx.surface(f)
    if isinstance(f, And):
        out = _value(f.args[0], ctx, span)
        for a in f.args[1:]:
            out = ctx._combine(np.maximum, out, _value(a, ctx, span))
        return out
    if isinstance(f, Or):
        out = _value(f.args[0], ctx, span)
        for a in f.args[1:]:
            out = ctx._combine(np.minimum, out, _value(a, ctx, span))
        return out
    if isinstance(f, (Always, Eventually, Until)):
        return _temporal(f, ctx, span)
    raise Unsupported(f"no tube for {type(f).__name__}")


def clipped_window(
    f: Always | Eventually | Until, ctx: ReachContext, span: tuple[float, float] | None
) -> tuple[float, float] | None:
    """The window of ``f`` in seconds relative to its evaluation time, cut at the horizon.

    The flight ends at ``H = horizon_steps·Δt``: a window ``[a, b]`` evaluated at time ``e``
    covers ``[e + a, min(e + b, H)]``. ``span = (e0, e1)`` is the range of times ``f`` is
    evaluated at (None: only 0). One tube serves the whole range, so it takes the window
    that makes the satisfying set *larger* (an over-approximation, exact at ``e0 = e1``):
    ``b' = min(b, H - e0)`` for ``F`` and ``U`` (the longest window), ``min(b, H - e1)`` for
    ``G`` (the shortest). None: the window is empty (``F``/``U`` false, ``G`` true).
    """
    e0, e1 = (0.0, 0.0) if span is None else span
    dt = ctx.dt
    a, b = ctx.steps(f.interval)
    end = ctx.mission.horizon_steps * dt - (e1 if isinstance(f, Always) else e0)
    lo_s, hi_s = max(a, 0) * dt, min(b * dt, end)
    if a > b or lo_s > hi_s + 1e-9:
        return None
    return lo_s, max(lo_s, hi_s)


def _temporal(
    f: Always | Eventually | Until, ctx: ReachContext, span: tuple[float, float] | None
) -> np.ndarray:
    window = clipped_window(f, ctx, span)
    if window is None:  # an empty window: G is vacuously true, F / U false
        return ctx.const(-BIG if isinstance(f, Always) else BIG)
    lo_s, hi_s = window
    e0, e1 = (0.0, 0.0) if span is None else span

    # inner values: evaluated at e + [lo, hi]; nested tubes see the obstacles static there
    def inner(g: Formula, lo: float, hi: float) -> np.ndarray:
        if is_temporal_free(g):
            return ctx.surface(g)
        return _value(g, ctx, (e0 + lo, e1 + hi))

    if isinstance(f, Eventually):
        target, path, path_window = inner(f.arg, lo_s, hi_s), None, None
    elif isinstance(f, Always):
        target, path, path_window = None, inner(f.arg, lo_s, hi_s), (lo_s, hi_s)
    else:
        p = inner(f.left, 0.0, hi_s)
        target = ctx._combine(np.maximum, inner(f.right, lo_s, hi_s), p)
        path, path_window = p, (0.0, hi_s)

    if span is None:
        constraint_at: Callable[[float], np.ndarray] = lambda t: ctx.avoid(ctx.active(t))  # noqa: E731
        cuts = ctx.change_points(hi_s)
    else:  # the trajectory of f occupies [e0, e1 + hi_s] (cut at the horizon)
        end = min(e1 + hi_s, ctx.mission.horizon_steps * ctx.dt)
        static = ctx.avoid(ctx.active_throughout(e0, max(e0, end)))
        constraint_at = lambda t: static  # noqa: E731
        cuts = set()
    cuts |= {lo_s, hi_s, 0.0}
    if path_window is not None:
        cuts |= {path_window[0]}
    times = sorted((t for t in cuts if 0.0 <= t <= hi_s), reverse=True)
    stretches: list[Stretch] = []
    for t_hi, t_lo in itertools.pairwise(times):
        mid = 0.5 * (t_hi + t_lo)
        stretches.append(
            _stretch(ctx, t_hi, t_lo, mid, constraint_at, target, (lo_s, hi_s), path, path_window)
        )
    if not stretches:  # a window [0, 0]: only the post-processing at t = 0
        stretches.append(
            _stretch(ctx, 0.0, 0.0, 0.0, constraint_at, target, (lo_s, hi_s), path, path_window)
        )
    # value at T = b·dt: the last instant of the window
    terminal = target if target is not None else ctx.const(-BIG)
    first = stretches[0]
    end_constraint = _constraint(ctx, hi_s, constraint_at, path, path_window)
    if first.constraint is not end_constraint and end_constraint is not None:
        terminal = ctx._combine(np.maximum, terminal, end_constraint)
    label = type(f).__name__
    return ctx.run(Problem(terminal, tuple(stretches)), label)


def _constraint(
    ctx: ReachContext,
    t: float,
    constraint_at: Callable[[float], np.ndarray],
    path: np.ndarray | None,
    path_window: tuple[float, float] | None,
) -> np.ndarray:
    c = constraint_at(t)
    if (
        path is not None
        and path_window is not None
        and path_window[0] - 1e-9 <= t <= path_window[1] + 1e-9
    ):
        c = ctx._combine(np.maximum, c, path)
    return c


def _stretch(
    ctx: ReachContext,
    t_hi: float,
    t_lo: float,
    mid: float,
    constraint_at: Callable[[float], np.ndarray],
    target: np.ndarray | None,
    window: tuple[float, float],
    path: np.ndarray | None,
    path_window: tuple[float, float] | None,
) -> Stretch:
    in_window = window[0] - 1e-9 <= mid <= window[1] + 1e-9
    return Stretch(
        t_hi,
        t_lo,
        target if (target is not None and in_window) else None,
        _constraint(ctx, mid, constraint_at, path, path_window),
    )
