"""Assemble one planning MILP: vehicle, bounds, map obstacles, STL pieces, objective.

Variables (``N`` planning steps = mission steps × ``substeps``; step ``j`` is at
``j·dt_s`` with ``dt_s = time_step_s / substeps``; ``N`` never exceeds the horizon: the
flight ends there):

* states ``x[j]`` (``j = 0..N``) bounded by the workspace and ``±max_speed``; ``x[0]``
  fixed to the start; inputs ``u[j]`` (``j = 0..N−1``) bounded by ``±max_accel``
  (double integrator) or ``±max_speed`` (single integrator: the input is the velocity);
  with ``speed_limit``/``accel_limit: norm`` (the default) also an inscribed polygon of
  the horizontal norm (:mod:`.limits`);
* exact ZOH dynamics ``x[j+1] = Ad x[j] + Bd u[j]`` (:mod:`.dynamics`);
* ``r``: the robustness variable, in every robust predicate row (``a·x + r <= b``);
  fixed to the margin for ``min_effort``/``earliest``, ``r >= margin`` maximised for
  ``max_robustness``.

The plan is constrained on the continuous path the vehicle flies, not only at its
samples (:mod:`.path`: each segment's Bernstein control points): the workspace box on
every segment, map obstacles (``role: obstacle``, whatever the STL says) on every segment
while they are active, and the state part of every ``G`` body and ``U`` left side over its
whole interval (:meth:`.nnf.NNFBuilder.held`). ``F`` and the right side of ``U`` are met
at a sample. ``substeps`` > 1 refines the grid (waypoints every ``dt_s``; the STL is
still read at mission steps), which also brings the control points closer to the path.

Objectives (each with the margin ``m``; ``ε``-weighted effort breaks ties):

* ``min_effort``: ``Σ_j Σ_i |u_i[j]|·dt`` (L1 control effort, an LP via ``e >= ±u``);
* ``max_robustness``: ``max r`` (the spec's robustness lower bound, ``r >= m``);
* ``earliest``: the completion step ``τ`` — the last step at which an eventuality
  (an ``F`` or ``U`` of the spec) is witnessed; after ``τ`` only invariants remain.
  Encoded with a monotone continuous ``d_j`` ("complete by step j"), ``d_j <= d_{j+1}``,
  and ``z + d_{t'-1} <= 1`` for each witness binary ``z`` at ``t'``; ``τ = Σ_j (1 − d_j)``
  in mission steps.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from stl_preflight.errors import SpecError
from stl_preflight.mission.model import Mission, Region
from stl_preflight.plan.budget import BuildClock, estimate
from stl_preflight.plan.budget import check as check_size
from stl_preflight.plan.dynamics import LinearModel, discretise, reachable_box
from stl_preflight.plan.encode import Encoder
from stl_preflight.plan.limits import norm_rows
from stl_preflight.plan.model import INF, MilpModel, ModelBuilder
from stl_preflight.plan.nnf import NNFBuilder, Node, robustness_bound
from stl_preflight.plan.path import segment_of, workspace_rows
from stl_preflight.plan.rbound import robustness_bounds
from stl_preflight.stl.ast import Formula, TimeUnit

Objective = Literal["min_effort", "max_robustness", "earliest"]
OBJECTIVES: tuple[str, ...] = ("min_effort", "max_robustness", "earliest")

IntArray = NDArray[np.int64]
Array = NDArray[np.float64]


@dataclass(frozen=True)
class PlanProblem:
    """A built MILP and how to read a plan out of its solution."""

    model: MilpModel
    dynamics: LinearModel
    mission_steps: int
    substeps: int
    x_index: IntArray
    u_index: IntArray
    r_col: int
    completion_cols: IntArray
    switch_cols: dict[str, int]
    objective: str
    margin: float
    notes: tuple[str, ...] = ()
    approximated: bool = False
    has_equality: bool = False
    trivially_infeasible: tuple[str, ...] = ()

    @property
    def steps(self) -> int:
        """Planning steps ``N`` (the plan has ``N + 1`` samples)."""
        return int(self.x_index.shape[0]) - 1

    def states(self, x: Array) -> Array:
        return np.asarray(x[self.x_index], dtype=float)

    def inputs(self, x: Array) -> Array:
        return np.asarray(x[self.u_index], dtype=float)

    def signals(self, x: Array) -> dict[str, Array]:
        """Monitor signals at the *mission* steps 0..K (every ``substeps``-th sample)."""
        s = self.states(x)[:: self.substeps]
        out = {name: s[:, i] for i, name in enumerate(self.dynamics.state_names)}
        if not any(n.startswith("v") for n in self.dynamics.state_names):
            u = self.inputs(x)
            u = np.vstack([u, np.zeros((1, u.shape[1]))])[:: self.substeps]
            for i, name in enumerate(self.dynamics.input_names):
                out[name] = u[:, i]
        return out

    def completion_step(self, x: Array) -> float | None:
        if self.completion_cols.size == 0:
            return None
        return float(np.sum(1.0 - np.round(x[self.completion_cols]))) / self.substeps


@dataclass
class _Assembly:
    mb: ModelBuilder = field(default_factory=ModelBuilder)
    notes: list[str] = field(default_factory=list)


def build_problem(
    pieces: Sequence[tuple[str, Formula]],
    mission: Mission,
    *,
    time_unit: TimeUnit = "step",
    objective: str = "min_effort",
    margin: float = 0.05,
    steps: int | None = None,
    substeps: int = 1,
    switchable: bool = False,
    obstacles: bool = True,
    hull: bool = True,
    relaxed: bool = False,
    max_variables: int | None = None,
    clock: BuildClock | None = None,
) -> PlanProblem:
    """The MILP for "all ``pieces`` hold at step 0" on ``mission``.

    ``steps``: mission steps to plan (default: the mission horizon); ``switchable``: each
    piece is implied by a column fixed to 1 (``switch_cols[id]``) that a caller can fix to
    0 to drop the piece without rebuilding (the joint check's deletion filter); ``hull``:
    encode a required disjunction of a few boxes by its convex hull (:mod:`.hull`) rather
    than by big-M (the same plans; only the solve time differs); ``relaxed``: the
    *outer* model that proves infeasibility — every requirement and obstacle at the
    samples only, no workspace rows between them, norm bounds by circumscribed polygons —
    whose feasible set contains every plan that the continuous semantics accepts (the
    default, inner model's constraints imply that semantics; neither is exact);
    ``max_variables``: refuse (:class:`.errors.BudgetError`) a model whose size
    :func:`.budget.estimate` puts above it, before allocating anything; ``clock``: stop
    with :class:`.budget.BuildTimeout` when building runs past its deadline.
    """
    if objective not in OBJECTIVES:
        raise SpecError(
            f"unknown objective {objective!r}",
            where="objective",
            expected=" | ".join(OBJECTIVES),
            fix="use objective='min_effort', 'max_robustness' or 'earliest'",
            code="bad_objective",
        )
    if substeps < 1:
        raise SpecError(
            f"substeps must be >= 1, got {substeps}", where="substeps", fix="use substeps=1 or more"
        )
    k_steps = int(steps if steps is not None else mission.horizon_steps)
    if not 0 <= k_steps <= mission.horizon_steps:
        raise SpecError(
            f"cannot plan {k_steps} steps on a mission whose flight ends at step "
            f"{mission.horizon_steps}",
            where="steps",
            fix=f"plan at most horizon_steps={mission.horizon_steps} steps (or raise the "
            "mission's horizon_steps)",
        )
    n_fine = k_steps * substeps
    ws = {"x": mission.workspace.x, "y": mission.workspace.y}
    if mission.workspace.z is not None:
        ws["z"] = mission.workspace.z
    dyn = discretise(mission.vehicle, ws, mission.time_step_s / substeps)
    asm = _Assembly()
    mb = asm.mb
    n, m = dyn.n, dyn.m
    clock = clock or BuildClock()
    nnf = NNFBuilder(
        state_names=dyn.state_names,
        time_unit=time_unit,
        time_step_s=mission.time_step_s,
        horizon_steps=mission.horizon_steps,
        substeps=substeps,
        margin=margin,
        segment=segment_of(dyn),
        continuous=not relaxed,
    )
    nodes = [(pid, nnf.convert(formula)) for pid, formula in pieces]
    if max_variables is not None:
        sized = [(node, 1) for _, node in nodes]
        if obstacles:
            sized += [(nnf.held(a), max(n_fine, 1)) for a in _avoid_nodes(mission, nnf)]
        check_size(estimate(sized, n_fine, n, m), max_variables)

    # ---- states, inputs, dynamics
    lo = np.tile(dyn.state_lo, n_fine + 1)
    hi = np.tile(dyn.state_hi, n_fine + 1)
    start_d = mission.start.as_dict(dyn.state_names)
    start = np.array([start_d[s] for s in dyn.state_names], dtype=float)
    outside = [
        s
        for i, s in enumerate(dyn.state_names)
        if not dyn.state_lo[i] <= start[i] <= dyn.state_hi[i]
    ]
    if outside:
        asm.notes.append(f"the start state is outside the vehicle's bounds in {', '.join(outside)}")
    lo[:n] = start
    hi[:n] = start
    if not outside:  # implied per-step bounds from the start and the speed/accel limits
        box_lo, box_hi = reachable_box(dyn, start, n_fine)
        lo, hi = box_lo.ravel(), box_hi.ravel()
    x_index = mb.add_cols((n_fine + 1) * n, lo, hi).reshape(n_fine + 1, n)
    u_index = mb.add_cols(
        n_fine * m, np.tile(dyn.input_lo, n_fine), np.tile(dyn.input_hi, n_fine)
    ).reshape(n_fine, m)
    _dynamics_rows(mb, dyn, x_index, u_index)
    if not relaxed:
        workspace_rows(mb, dyn, x_index, first=1 if outside else 0)
    asm.notes.extend(norm_rows(mb, mission.vehicle, dyn, x_index, u_index, not relaxed))

    # ---- robustness variable
    r_col = int(mb.add_cols(1, margin, margin if objective != "max_robustness" else INF)[0])

    # ---- formulas
    clock.check("allocating the states")
    enc = Encoder(mb, x_index, hull=hull)
    roots: list[Node] = []
    if obstacles:
        roots.extend(_obstacles(mission, nnf, enc, k_steps, substeps))
        clock.check("encoding the map's obstacles")
    switch_cols: dict[str, int] = {}
    for pid, node in nodes:
        clock.check(f"encoding piece {pid}")
        roots.append(node)
        if switchable:
            col = int(mb.add_cols(1, 1.0, 1.0)[0])
            switch_cols[pid] = col
            enc.enc(node, np.array([0]), np.array([col]))
        else:
            enc.enc(node, np.array([0]), np.array([-1]))
    r_cap = INF
    if objective == "max_robustness" and not switchable:
        memo: dict[int, float] = {}
        r_cap = min([robustness_bound(n, dyn.state_lo, dyn.state_hi, memo) for n in roots] + [INF])
        step_memo: dict[int, Array] = {}
        box = (lo.reshape(n_fine + 1, n), hi.reshape(n_fine + 1, n))
        for node in roots:
            r_cap = min(r_cap, float(robustness_bounds(node, *box, step_memo)[0]))
    clock.check("bounding the robustness")
    r_hi = enc.finalize(r_col, margin, r_cap)
    clock.check("writing the predicate rows")
    if objective == "max_robustness":
        mb.set_upper(np.array([r_col]), r_hi)

    # ---- objective
    cost_parts: list[tuple[IntArray, Array]] = []
    completion = np.zeros(0, dtype=np.int64)
    offset = 0.0
    if objective in ("min_effort", "earliest"):
        e = _effort(mb, u_index)
        w = dyn.dt_s
        if objective == "earliest":
            umax = float(np.abs(np.concatenate([dyn.input_lo, dyn.input_hi])).max())
            w = 0.5 / max(n_fine * m * umax * dyn.dt_s, 1e-9) * dyn.dt_s
            completion = _completion(mb, enc, n_fine)
            cost_parts.append((completion, np.full(completion.size, -1.0 / substeps)))
            offset = (n_fine + 1) / substeps
        cost_parts.append((e.ravel(), np.full(e.size, w)))
    else:
        cost_parts.append((np.array([r_col]), np.array([-1.0])))
    cost = np.zeros(mb.num_cols)
    for cols, vals in cost_parts:
        cost[cols] += vals
    clock.check("adding the objective")
    model = mb.build(cost=cost, offset=offset)
    for a in nnf.approximations:
        asm.notes.append(a.note)
    asm.notes.extend(dict.fromkeys(nnf.past_horizon))
    if nnf.has_equality:
        asm.notes.append(
            "the spec has an equality predicate: planned without margin (its robustness is never > 0)"
        )
    if objective == "max_robustness" and nnf.approximations:
        asm.notes.append(
            "nonlinear predicates keep the fixed margin; only linear ones take part in max_robustness"
        )
    return PlanProblem(
        model=model,
        dynamics=dyn,
        mission_steps=k_steps,
        substeps=substeps,
        x_index=x_index,
        u_index=u_index,
        r_col=r_col,
        completion_cols=completion,
        switch_cols=switch_cols,
        objective=objective,
        margin=margin,
        notes=tuple(asm.notes),
        approximated=any(not a.exact for a in nnf.approximations),
        has_equality=nnf.has_equality,
        trivially_infeasible=tuple(enc.infeasible),
    )


def _dynamics_rows(mb: ModelBuilder, dyn: LinearModel, x: IntArray, u: IntArray) -> None:
    """``x[j+1] − Ad x[j] − Bd u[j] = 0`` for all ``j``, vectorised."""
    n_steps = u.shape[0]
    n = dyn.n
    if n_steps == 0:
        return
    ai, aj = np.nonzero(dyn.ad)
    bi, bj = np.nonzero(dyn.bd)
    j = np.arange(n_steps)
    rows_per = n
    # row index = j*n + i
    row_self = (j[:, None] * rows_per + np.arange(n)[None, :]).ravel()
    col_self = x[1:, :].ravel()
    row_a = (j[:, None] * rows_per + ai[None, :]).ravel()
    col_a = x[:-1][:, aj].ravel()
    val_a = np.tile(-dyn.ad[ai, aj], n_steps)
    row_b = (j[:, None] * rows_per + bi[None, :]).ravel()
    col_b = u[:, bj].ravel()
    val_b = np.tile(-dyn.bd[bi, bj], n_steps)
    mb.add_rows(
        n_steps * n,
        np.concatenate([row_self, row_a, row_b]),
        np.concatenate([col_self, col_a, col_b]),
        np.concatenate([np.ones(row_self.size), val_a, val_b]),
        0.0,
        0.0,
    )


def _effort(mb: ModelBuilder, u: IntArray) -> IntArray:
    """Columns ``e >= |u|`` (two rows each)."""
    flat = u.ravel()
    k = flat.size
    e = mb.add_cols(k, 0.0, INF)
    row = np.concatenate([np.arange(k), np.arange(k)])
    for sign in (1.0, -1.0):  # e − sign·u >= 0
        mb.add_rows(
            k,
            row,
            np.concatenate([e, flat]),
            np.concatenate([np.ones(k), -sign * np.ones(k)]),
            0.0,
            INF,
        )
    return e.reshape(u.shape)


def _completion(mb: ModelBuilder, enc: Encoder, n_fine: int) -> IntArray:
    d = mb.add_cols(n_fine + 1, 0.0, 1.0)
    if n_fine > 0:  # d_j − d_{j+1} <= 0
        k = n_fine
        mb.add_rows(
            k,
            np.concatenate([np.arange(k), np.arange(k)]),
            np.concatenate([d[:-1], d[1:]]),
            np.concatenate([np.ones(k), -np.ones(k)]),
            -INF,
            0.0,
        )
    if enc.witnesses:
        z = np.concatenate([w[0] for w in enc.witnesses])
        t = np.concatenate([w[1] for w in enc.witnesses])
        keep = t >= 1
        z, t = z[keep], t[keep]
        k = z.size
        if k:
            mb.add_rows(
                k,
                np.concatenate([np.arange(k), np.arange(k)]),
                np.concatenate([z, d[t - 1]]),
                np.ones(2 * k),
                -INF,
                1.0,
            )
    return d


def _obstacles(
    mission: Mission, nnf: NNFBuilder, enc: Encoder, k_steps: int, substeps: int
) -> list[Node]:
    """Every map obstacle avoided on the continuous path while it is active.

    An active window ``[a, b]`` (mission steps, :func:`_active_spans`, clipped to the plan)
    is the continuous interval ``[a·Δ, b·Δ]``: the planning segments ``a·s .. b·s − 1`` are held outside
    (:meth:`.nnf.NNFBuilder.held`, which covers their end samples too), a one-step window
    is the sample ``a·s``. An always-active obstacle is avoided on every segment. In a
    relaxed problem (``nnf.continuous`` off) every covered sample, and nothing between.
    """
    n_fine = k_steps * substeps
    roots: list[Node] = []
    for region, avoid in zip(mission.obstacles(), _avoid_nodes(mission, nnf), strict=True):
        spans = _active_spans(mission, region, k_steps)
        seg = np.zeros(max(n_fine, 0), dtype=bool)  # segment j → j+1 held outside
        point = np.zeros(n_fine + 1, dtype=bool)  # sample held outside
        for a, b in spans:
            lo, hi = max(a, 0), min(b, k_steps)
            if lo > hi:
                continue
            if lo == hi:
                point[lo * substeps] = True
            else:
                seg[lo * substeps : hi * substeps] = True
        ends = _segment_ends(seg, n_fine)
        covered = ends | point
        if not covered.any():
            continue
        samples = covered  # a relaxation: avoided at the samples only
        if nnf.continuous:
            ts = np.nonzero(seg)[0].astype(np.int64)
            enc.enc(nnf.held(avoid), ts, np.full(ts.size, -1, dtype=np.int64))
            samples = point & ~ends
        tp = np.nonzero(samples)[0].astype(np.int64)
        enc.enc(avoid, tp, np.full(tp.size, -1, dtype=np.int64))
        enc.mark_done(avoid, np.nonzero(covered)[0].astype(np.int64))  # the spec's "!o" is implied
        roots.append(avoid)
    return roots


def _active_spans(mission: Mission, region: Region, k_steps: int) -> list[tuple[int, int]]:
    """Integer step windows that cover every continuous instant the obstacle is active.

    ``active`` windows are given in (possibly fractional) steps: ``[⌊a⌋, ⌈b⌉]`` covers
    ``[a, b]``. The mission rounds clock windows inward to whole steps
    (:meth:`.Mission.active_windows`), so each is widened by one step on both sides.
    """
    if region.active is not None:
        return [(math.floor(a), math.ceil(b)) for a, b in region.active]
    windows = mission.active_windows(region)
    if windows is None:
        return [(0, k_steps)]
    return [(a - 1, b + 1) for a, b in windows]


def _avoid_nodes(mission: Mission, nnf: NNFBuilder) -> list[Node]:
    """ "Outside the obstacle" for every map obstacle, in ``mission.obstacles()`` order."""
    from stl_preflight.mission.geometry import region_formula
    from stl_preflight.stl.ast import Not

    return [nnf.convert(Not(region_formula(r, mission.state_vars))) for r in mission.obstacles()]


def _segment_ends(seg: NDArray[np.bool_], n_fine: int) -> NDArray[np.bool_]:
    """Samples ``0..n_fine`` that are an end of a segment flagged in ``seg``."""
    out = np.zeros(n_fine + 1, dtype=bool)
    out[:-1] |= seg
    out[1:] |= seg
    return out
