"""Check one formula from the start state: witness, grid tube, verdict.

Order (cheapest first, each step decides only when it *proves* its answer):

0. a past-time operator (``O``, ``H``, ``S``) anywhere: no tube looks backwards, so the
   piece is ``marginal`` with method ``past-time`` (reason ``past_time``) and the joint
   planner check decides the spec (``tools.feasibility``).
1. state formula (no temporal operator): robustness at the start, exactly.
2. witness: if the vehicle can stay at the start (single integrator; double integrator
   at rest) outside every obstacle active during the piece's horizon, the constant
   trajectory is flyable; its robustness is that of ``f`` on a constant signal
   (``G p, F p → p``; ``p U q → p ∧ q``; empty windows: G true, F/U false). Positive ⇒
   feasible, proven by the witness (method ``witness``). In wind (``Vehicle.disturbance``
   below the speed or acceleration bound) the controller out-pushes the disturbance and
   holds the state within any distance of the start, which keeps a positive robustness
   positive: the witness stands (the caller sets ``Env.can_rest``).
3. an invariant that the start already violates: ``G[0,b] p`` with ``rho_p(x0) < 0`` is
   infeasible at step 0 (exact, no grid).
4. an empty target / one outside the workspace for reach pieces (``target_check``).
5. the exact shortest-path method (``reach.exact``) where the piece is a reach or a
   reach-avoid among convex polygons for a norm-bounded planar single integrator (for
   the double integrator's 2-D abstraction: infeasible sound, feasible necessary only);
6. for a piece on the 4-D model (it reads velocities): its position relaxation
   (``reach.relax``, weaker) proven infeasible by step 5's methods ⇒ infeasible (sound);
7. the move witness (``reach.moves``; the calm planar double integrator at rest, on its
   4-D model): one straight rest-to-rest flight to a point of the piece's target, judged on
   the continuous path with every obstacle avoided; positive ⇒ feasible, proven by that
   flight (method ``move-witness``); otherwise nothing is concluded;
8. the tube on the grid (``tubes.value_at_zero``), looked up at the start by
   ``grid.interpolate``; the verdict by ``verdicts.tolerance``.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from stl_preflight.errors import BudgetError
from stl_preflight.reach import exact, moves, relax
from stl_preflight.reach.dynamics import SingleIntegrator
from stl_preflight.reach.report import Method, PieceVerdict, Reason
from stl_preflight.reach.solver import interpolate
from stl_preflight.reach.surfaces import BIG, lipschitz_estimate, rho
from stl_preflight.reach.tubes import (
    PAST_TIME_REASON,
    ReachContext,
    Unsupported,
    clipped_window,
    horizon_steps,
    nnf,
    value_at_zero,
)
from stl_preflight.reach.verdicts import EXACT, Tolerance, tolerance
from stl_preflight.stl.ast import (
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Not,
    Or,
    Predicate,
    Ref,
    Until,
    has_past,
    is_temporal_free,
    state_vars,
    walk,
)
from stl_preflight.stl.printer import to_text

MOVE_METHOD: Method = "move-witness"
"""The method of a piece proven by one straight rest-to-rest flight (``reach.moves``)."""

PAST_TIME_METHOD: Method = "past-time"
"""The method of a piece with past-time operators: not decided by reachability."""


@dataclass
class Outcome:
    verdict: PieceVerdict
    value: float | None
    tol: Tolerance | None
    method: Method
    necessary_only: bool = False
    reasons: list[Reason] = field(default_factory=list)
    values: np.ndarray | None = None  # the tube at t = 0 on ctx's grid
    ctx: ReachContext | None = None
    cache_hit: bool = False
    seconds: float = 0.0


@dataclass
class Env:
    """What every check of one call shares: the start, the contexts per model."""

    start: dict[str, float]
    can_rest: bool
    context_for: Callable[[str], ReachContext]  # "position" | "4d"
    confirm_4d: bool = False
    use_exact: bool = True

    def start_point(self, ctx: ReachContext) -> list[float]:
        return [self.start.get(n, 0.0) for n in ctx.grid.names]


def constant_rho(f: Formula, x0: dict[str, float], ctx: ReachContext, at: int = 0) -> float:
    """Robustness at step ``at`` of ``f`` on the trajectory that stays at ``x0``, with every
    window cut at the horizon (a window past it: ``G`` true, ``F``/``U`` false).

    On a constant signal a state formula has one value; a temporal one depends on its
    evaluation step only through the cut, so each operator takes the max (``F``) / min
    (``G``) over its cut window, memoised per (node, step). ``-BIG`` (no witness) when that
    would take more than ``_WITNESS_BUDGET`` evaluations.
    """
    memo: dict[tuple[int, int], float] = {}
    count = [0]
    horizon = ctx.mission.horizon_steps

    def val(g: Formula, k: int) -> float:
        if is_temporal_free(g):
            return float(rho(g, x0))
        if isinstance(g, Ref):
            return val(g.body, k)
        if isinstance(g, Not):
            return -val(g.arg, k)
        if isinstance(g, And):
            return min(val(a, k) for a in g.args)
        if isinstance(g, Or):
            return max(val(a, k) for a in g.args)
        if not isinstance(g, (Always, Eventually, Until)):
            raise TypeError(f"not a formula: {g!r}")
        key = (id(g), k)
        if key in memo:
            return memo[key]
        a, b = ctx.steps(g.interval)
        a, b = max(a, 0), min(b, horizon - k)
        count[0] += max(0, b - a + 1)
        if count[0] > _WITNESS_BUDGET:
            raise _TooMuch
        if a > b:
            out = BIG if isinstance(g, Always) else -BIG
        elif isinstance(g, Always):
            out = min(val(g.arg, k + j) for j in range(a, b + 1))
        elif isinstance(g, Eventually):
            out = max(val(g.arg, k + j) for j in range(a, b + 1))
        else:  # p U q on a constant signal: q at some j in [a, b] and p on [k, k + j]
            out, held = -BIG, BIG
            for j in range(b + 1):
                held = min(held, val(g.left, k + j))
                if j >= a:
                    out = max(out, min(held, val(g.right, k + j)))
        memo[key] = out
        return out

    try:
        return val(f, at)
    except _TooMuch:
        return -BIG


_WITNESS_BUDGET = 200_000


class _TooMuch(Exception):
    pass


def start_obstacles(ctx: ReachContext, x0: dict[str, float], hi_s: float) -> list[str]:
    """Obstacles that contain the start (closed) while active during ``[0, hi_s]``."""
    out = []
    for o in ctx.obstacles:
        if o.name in ctx.removed or o.avoid.formula is None:
            continue
        if o.windows is not None and not any(a * ctx.dt <= hi_s and b >= 0 for a, b in o.windows):
            continue
        if float(rho(o.avoid.formula, x0)) >= 0.0:
            out.append(o.name)
    return out


def _nested(f: Formula) -> bool:
    """True when the tube is a composition (nested temporal operators or a Boolean of tubes)."""
    top = f
    while isinstance(top, Ref):
        top = top.body
    if isinstance(top, (Always, Eventually)):
        return not is_temporal_free(top.arg)
    if isinstance(top, Until):
        return not (is_temporal_free(top.left) and is_temporal_free(top.right))
    return not is_temporal_free(top)


def pick_model(f: Formula, env: Env) -> str:
    names = state_vars(f)
    return "4d" if names & {"vx", "vy", "vz"} else "position"


def check(f: Formula, env: Env, *, model: str | None = None) -> Outcome:
    """The verdict of ``f`` at mission time 0 from ``env.start`` (see module doc)."""
    t0 = time.perf_counter()
    out = _check(f, env, model)
    out.seconds = time.perf_counter() - t0
    return out


def _check(f: Formula, env: Env, model: str | None) -> Outcome:
    x0 = env.start
    if has_past(f):  # no backward-looking tube: undecided here, the joint check decides
        return Outcome(
            "marginal", None, None, PAST_TIME_METHOD,
            reasons=[Reason(kind="past_time", message=PAST_TIME_REASON)],
        )  # fmt: skip
    try:
        g = nnf(f)
    except Unsupported as exc:
        return Outcome(
            "marginal", None, None, "state", reasons=[Reason(kind="unsupported", message=str(exc))]
        )
    if is_temporal_free(g):
        r = float(rho(g, x0))
        verdict = EXACT.verdict(-r)
        reasons = []
        if verdict == "infeasible":
            reasons.append(
                Reason(
                    kind="start_violates",
                    message="the start state does not satisfy this state formula",
                )
            )
        return Outcome(verdict, -r, EXACT, "state", reasons=reasons)
    which = model or pick_model(g, env)
    ctx = env.context_for(which)
    if isinstance(g, (Eventually, Until)) and clipped_window(g, ctx, None) is None:
        return Outcome("infeasible", None, None, "horizon")  # its window lies past the flight
    hi_s = min(horizon_steps(g, ctx), ctx.mission.horizon_steps) * ctx.dt
    inside = start_obstacles(ctx, x0, 0.0)
    if inside:
        return Outcome(
            "infeasible", None, None, "state",
            reasons=[Reason(kind="start_violates", regions=inside, message=f"the start lies inside {', '.join(inside)}, active at step 0")],
        )  # fmt: skip
    if env.can_rest and not start_obstacles(ctx, x0, hi_s):
        r = constant_rho(g, x0, ctx)
        if r > 0:
            return Outcome("feasible", -r, EXACT, "witness")
    top = g
    if isinstance(top, Until) and is_temporal_free(top.left) and float(rho(top.left, x0)) < 0:
        return Outcome(
            "infeasible", -float(rho(top.left, x0)), EXACT, "state",
            reasons=[Reason(kind="start_violates", message="the start does not satisfy the left side of this until, which must hold from step 0")],
        )  # fmt: skip
    if isinstance(top, Always) and is_temporal_free(top.arg) and ctx.steps(top.interval)[0] == 0:
        a, b = ctx.steps(top.interval)
        r = float(rho(top.arg, x0))
        if a <= b and r < 0:
            return Outcome(
                "infeasible", -r, EXACT, "state",
                reasons=[Reason(kind="start_violates", message="the start already violates this invariant at step 0")],
            )  # fmt: skip
    return decide(g, env, ctx)


def decide(g: Formula, env: Env, ctx: ReachContext) -> Outcome:
    """The exact shortest-path verdict where it applies and decides, else a move witness
    (the 4-D model: ``reach.moves``), else the grid's."""
    out = exact_check(g, env, ctx)
    if out is None and ctx.speed_limit is not None:  # the 4-D model: a velocity piece
        out = relaxed_check(g, env, ctx)
    if out is None and env.can_rest:
        flight = moves.witness(g, ctx, env.start)
        if flight is not None:
            out = Outcome("feasible", -flight.robustness, EXACT, MOVE_METHOD, ctx=ctx)
    if out is None and env.use_exact and exact.shape(g) is None:
        out = chain_check(g, env, ctx)
    return out if out is not None else grid_check(g, env, ctx)


def relaxed_check(g: Formula, env: Env, ctx: ReachContext) -> Outcome | None:
    """Infeasible when the position relaxation of ``g`` (``reach.relax``: every velocity
    part made true, a weaker piece) is proven infeasible by the exact methods on the
    abstraction; None otherwise (a feasible relaxation says nothing about ``g``)."""
    weaker = relax.relax(g)
    if not env.use_exact or relax.reads_velocity(weaker) or is_temporal_free(weaker):
        return None
    try:
        pos = env.context_for("position").without(sorted(ctx.removed))  # the same map
    except BudgetError:
        return None
    calm = dataclasses.replace(env, confirm_4d=False)
    out = exact_check(weaker, calm, pos)
    if out is None and exact.shape(weaker) is None:
        out = chain_check(weaker, calm, pos)
    return out if out is not None and out.verdict == "infeasible" else None


def chain_check(g: Formula, env: Env, ctx: ReachContext) -> Outcome | None:
    """Infeasible when a reach that ``g`` implies is proven impossible (``exact.obligations``:
    "g1, then g2, then g3" must reach g3 by the end of the flight at the latest)."""
    hit = exact.chain_infeasible(g, ctx, env.start)
    if hit is None:
        return None
    p, k, ev = hit
    name = p.name if isinstance(p, Ref) else to_text(p)
    reason = Reason(
        kind="deadline",
        message=f"{name} must be reached by step {k} at the latest, and no path reaches it by then",
    )
    value = ev.value if math.isfinite(ev.value) else None
    method = _exact_method(ctx.method.endswith("abstraction"))
    return Outcome(
        "infeasible", value, Tolerance(hi=ev.slack, lo=0.0), method, reasons=[reason], ctx=ctx
    )


def _exact_method(abstraction: bool) -> Method:
    """The exact method's name, on the vehicle or on its abstraction."""
    return "shortest-path-abstraction" if abstraction else "shortest-path"


def exact_check(g: Formula, env: Env, ctx: ReachContext) -> Outcome | None:
    """``reach.exact``'s verdict as an outcome; None where it does not apply or is marginal."""
    ev = exact.decide(g, ctx, env.start) if env.use_exact else None
    if ev is None or ev.verdict == "marginal":
        return None
    abstraction = ctx.method.endswith("abstraction")
    method = _exact_method(abstraction)
    necessary = ev.verdict == "feasible" and abstraction
    value = ev.value if math.isfinite(ev.value) else None  # no path at all: no number
    tol = Tolerance(hi=ev.slack, lo=0.0)
    out = Outcome(ev.verdict, value, tol, method, necessary, ctx=ctx)  # type: ignore[arg-type]
    if necessary and env.confirm_4d and not _nested(g):
        try:
            ctx4 = env.context_for("4d")
        except BudgetError:
            return out
        return grid_check(g, env, ctx4)
    return out


def grid_check(g: Formula, env: Env, ctx: ReachContext) -> Outcome:
    n_before = len(ctx.solves)
    values = value_at_zero(g, ctx)
    recs = ctx.solves[n_before:]
    hit = bool(recs) and all(r.cache_hit for r in recs)
    point = env.start_point(ctx)
    v0 = interpolate(ctx.grid, values, point)
    tol = piece_tolerance(g, ctx)
    verdict = tol.verdict(v0)
    method = ctx.method
    necessary = False
    if verdict == "feasible":
        necessary = _nested(g) or method.endswith("abstraction")
    out = Outcome(verdict, v0, tol, method, necessary, values=values, ctx=ctx, cache_hit=hit)
    if (
        verdict == "feasible"
        and method.endswith("abstraction")
        and env.confirm_4d
        and not _nested(g)
    ):
        try:
            ctx4 = env.context_for("4d")
        except BudgetError:
            return out
        return grid_check(g, env, ctx4)  # the 4-D verdict replaces the necessary-only one
    return out


def piece_tolerance(g: Formula, ctx: ReachContext) -> Tolerance:
    """``verdicts.tolerance`` for ``g`` on ``ctx``: the surfaces' Lipschitz constant, the
    effective spacing and the distance the vehicle can travel within ``g``'s horizon."""
    lip = 1.0
    for h in walk(g):
        if isinstance(h, (Predicate, Ref)) and is_temporal_free(h) and not isinstance(h, BoolConst):
            arr = ctx.surface(h)
            lip = max(lip, lipschitz_estimate(arr, ctx.grid.spacings))
            if not math.isfinite(lip):
                lip = 1.0
    spacing = max(ctx.grid.spacings[: len(ctx.position_names)])
    if ctx.speed_limit is not None:
        dv = max(ctx.grid.spacings[2:])
        accel = ctx.dynamics.max_accel if hasattr(ctx.dynamics, "max_accel") else 1.0
        # in wind the net authority is a - D (and the scheme's dissipation grows with a + D):
        # the velocity cells cost more position, so the band widens (never narrows; at most
        # tenfold, where the wind takes 90 % of the authority or more)
        accel = max(accel - ctx.dynamics.disturbance, 0.1 * accel)
        spacing = max(spacing, dv * ctx.speed_limit / accel)
    steps = min(horizon_steps(g, ctx), ctx.mission.horizon_steps)
    dyn = ctx.dynamics
    wind = dyn.disturbance if isinstance(dyn, SingleIntegrator) else 0.0  # adds to the speed
    travel = (dyn.max_speed + wind) * steps * ctx.dt
    return tolerance(spacing, travel, lip, ctx.grid.ndim)
