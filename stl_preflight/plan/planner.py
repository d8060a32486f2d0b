"""Plan a conjunction of formula pieces on a mission and verify the plan with the monitor.

This is the package's core entry point (``tools.planning.plan_mission`` and
:mod:`.joint` call it): build the MILP (:mod:`.problem`), solve it in two phases
(:mod:`.solve`), read the trajectory, and re-check it with the continuous-path monitor
(:mod:`stl_preflight.mission.pathcheck`) on a formula the caller names — the *original*
spec, not the decomposed pieces that were planned — and against the map (workspace,
obstacles while active) along the zero-order-hold curve the vehicle flies between
samples. A plan is ``verified`` when both robustness values are >= 0 (up to
:data:`ACCEPT_TOL`, the solver's feasibility tolerance).
"""

from __future__ import annotations

import hashlib
import json
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from stl_preflight.contracts.plan_record import PlanRecord
from stl_preflight.mission.model import Mission
from stl_preflight.mission.pathcheck import ACCEPT_TOL, check_path
from stl_preflight.plan.budget import BuildClock
from stl_preflight.plan.guide import guide_start
from stl_preflight.plan.problem import PlanProblem, build_problem
from stl_preflight.plan.solve import SolveReport, solve_model
from stl_preflight.progress import ProgressFn
from stl_preflight.stl.ast import And, Formula, Spec, TimeUnit
from stl_preflight.stl.continuous import Trajectory

Array = NDArray[np.float64]

#: the guide's restricted solves (:mod:`.guide`) get at most this share of the time limit,
#: and at most this many seconds: a failed guide costs little of the search's time
GUIDE_SHARE, GUIDE_MAX_S = 0.1, 1.0


@dataclass(frozen=True)
class Attempt:
    """One planning attempt: the problem, the solve, and the monitor's verdict."""

    problem: PlanProblem
    report: SolveReport
    build_s: float
    x: Array | None
    robustness: float | None
    map_robustness: float | None
    verified: bool
    #: which of ``plan_pieces``' ``start_from`` plans it started from (None: it searched)
    started_from: int | None = None
    #: whether its first plan came from the 2-D guide path (:mod:`.guide`)
    guided: bool = False

    @property
    def status(self) -> str:
        return self.report.outcome.status

    @property
    def total_s(self) -> float:
        return self.build_s + self.report.time_s


def planning_steps(mission: Mission) -> int:
    """Mission steps to plan: the horizon, which is the end of the flight.

    Every temporal window is intersected with ``[0, horizon_steps]`` (:meth:`.nnf.
    NNFBuilder.temporal`), so a requirement that could only be met later makes the MILP
    infeasible instead of lengthening the flight: no plan has more than ``H + 1`` samples.
    """
    return mission.horizon_steps


def plan_path(problem: PlanProblem, x: Array, mission: Mission) -> Trajectory:
    """The continuous zero-order-hold path of a solved plan (every planning step a breakpoint)."""
    s = problem.states(x)
    dyn = problem.dynamics
    values = {name: s[:, i] for i, name in enumerate(dyn.state_names)}
    if not mission.vehicle.is_double:  # the commanded velocity of each segment, 0 at the end
        u = np.vstack([problem.inputs(x), np.zeros((1, len(dyn.input_names)))])
        values.update({name: u[:, i] for i, name in enumerate(dyn.input_names)})
    times = np.arange(s.shape[0]) * dyn.dt_s
    return Trajectory.zoh(
        times, values, double=mission.vehicle.is_double, step_s=mission.time_step_s
    )


def verify(
    problem: PlanProblem, x: Array, check: Formula, mission: Mission, time_unit: TimeUnit
) -> tuple[float, float | None]:
    """``(robustness of check, robustness of the map constraints)`` along the continuous path.

    Both come from :func:`stl_preflight.mission.pathcheck.check_path`: ``check`` (the
    original spec) on ``[0, horizon_steps]``, with ``G`` bodies and ``U`` left sides
    holding between samples; the workspace and every obstacle while active, along the
    whole zero-order-hold curve. Exact for linear predicates; for nonlinear ones the
    values are certified lower bounds.
    """
    result = check_path(check, time_unit, mission, plan_path(problem, x, mission))
    return result.robustness, result.map_robustness


def plan_pieces(
    pieces: Sequence[tuple[str, Formula]],
    mission: Mission,
    *,
    check: Formula,
    time_unit: TimeUnit = "step",
    objective: str = "min_effort",
    margin: float,
    steps: int | None = None,
    substeps: int = 1,
    solver: str = "auto",
    time_limit_s: float,
    mip_gap: float,
    threads: int,
    progress: ProgressFn | None = None,
    two_phase: bool = True,
    max_variables: int | None = None,
    improve_s: float | None = None,
    start_from: Sequence[Sequence[Mapping[str, Any]]] = (),
    guide: bool = True,
) -> Attempt:
    """Plan "every piece holds" and verify the plan on ``check`` (see the module docstring).

    Building the model counts against ``time_limit_s`` (:class:`.budget.BuildTimeout`
    past it); ``max_variables`` refuses an oversized model before it is built.
    ``margin``, ``time_limit_s``, ``mip_gap`` and ``threads`` have no defaults: the tools
    pass :class:`stl_preflight.config.Settings`' (the one place they live). ``improve_s``:
    seconds of improvement after the first plan (:func:`.solve.solve_model`; ``None``:
    until the optimum is proven). ``start_from``: the waypoints of stored plans of the same
    spec and mission, newest first; the first that completes to a feasible point of this
    model (:func:`.warmstart.complete`) replaces phase 1. ``guide``: without a stored plan,
    try a first plan from a 2-D guide path (:mod:`.guide`: at the robustness bound it is
    the optimum; else it replaces phase 1).
    """
    t0 = time.perf_counter()
    if steps is None:
        steps = planning_steps(mission)
    problem = build_problem(
        pieces,
        mission,
        time_unit=time_unit,
        objective=objective,
        margin=margin,
        steps=steps,
        substeps=substeps,
        max_variables=max_variables,
        clock=BuildClock.within(time_limit_s),
    )
    used, start = _stored_start(
        problem, start_from, time_limit_s - (time.perf_counter() - t0), threads
    )
    guided = False
    if start is None and guide:
        start = guide_start(
            problem,
            And(tuple(f for _, f in pieces)) if len(pieces) != 1 else pieces[0][1],
            mission,
            time_unit=time_unit,
            mip_gap=mip_gap,
            time_limit_s=min(GUIDE_SHARE * time_limit_s, GUIDE_MAX_S),
            threads=threads,
        )
        guided = start is not None
    build_s = time.perf_counter() - t0
    report = solve_model(
        problem.model,
        solver=solver,
        time_limit_s=max(time_limit_s - build_s, 0.05),
        mip_gap=mip_gap,
        threads=threads,
        progress=progress,
        two_phase=two_phase,
        maximize_col=problem.r_col if objective == "max_robustness" else None,
        improve_s=improve_s,
        start=start,
    )
    x = report.outcome.x
    rho: float | None = None
    map_rho: float | None = None
    ok = False
    if x is not None:
        rho, map_rho = verify(problem, x, check, mission, time_unit)
        ok = rho >= -ACCEPT_TOL and (map_rho is None or map_rho >= -ACCEPT_TOL)
    return Attempt(problem, report, build_s, x, rho, map_rho, ok, used, guided)


def _stored_start(
    problem: PlanProblem,
    start_from: Sequence[Sequence[Mapping[str, Any]]],
    limit_s: float,
    threads: int,
) -> tuple[int | None, Array | None]:
    """``(index, point)`` of the first plan in ``start_from`` that completes on ``problem``
    (:mod:`.warmstart`), or ``(None, None)``."""
    from stl_preflight.plan.warmstart import complete, stored_trajectory

    for i, wps in enumerate(start_from):
        traj = stored_trajectory(problem, wps)
        if traj is None or limit_s <= 0.1:
            continue
        x = complete(problem, *traj, time_limit_s=min(limit_s, 1.0) / 2, threads=threads)
        if x is not None:
            return i, x
    return None, None


def plan_key(spec: Spec, mission: Mission, *, margin: float, substeps: int) -> str:
    """What makes two plans interchangeable as MIP starts: spec, mission, margin, grid.

    A SHA-256 of the canonical text of the spec (printed from its AST: spellings and key
    order do not matter), the mission as planned (its map, vehicle, clock and start with
    every state variable; not its description or examples), the robustness margin and the
    planning substeps. Stored in every plan record (``key``) so that ``plan_mission`` finds
    ``check_feasibility``'s witness (:mod:`.warmstart`); a wrong match costs one failed
    completion, never a wrong plan (the start is completed and verified on the new model).
    """
    from stl_preflight.stl.printer import to_spec_dict

    text = to_spec_dict(spec.formula, spec.predicate_dict(), time_unit=spec.time_unit)
    world = mission.model_dump(mode="json", exclude={"description", "examples"})
    world["start"] = mission.start.as_dict(mission.state_vars)
    body = {"spec": text, "mission": world, "margin": margin, "substeps": substeps}
    blob = json.dumps(body, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def relaxed_status(
    pieces: Sequence[tuple[str, Formula]],
    mission: Mission,
    *,
    time_unit: TimeUnit,
    margin: float,
    steps: int,
    time_limit_s: float,
    threads: int,
    max_variables: int | None = None,
) -> str:
    """Solve the relaxed model of "every piece holds" (:func:`.problem.build_problem`).

    The planner's own model is conservative (control points, inscribed polygons), so its
    infeasibility proves nothing by itself; the relaxation contains every plan that the
    continuous semantics accepts, so ``"infeasible"`` here is a proof (on the planning
    grid). Returns the solve status (``infeasible``, ``optimal``/``feasible``, ``timeout``).
    """
    t0 = time.perf_counter()
    problem = build_problem(
        pieces,
        mission,
        time_unit=time_unit,
        objective="min_effort",
        margin=margin,
        steps=steps,
        relaxed=True,
        max_variables=max_variables,
        clock=BuildClock.within(time_limit_s),
    )
    model = problem.model.with_cost(np.zeros(problem.model.num_cols))
    left = max(time_limit_s - (time.perf_counter() - t0), 0.05)
    return solve_model(
        model, solver="highs", time_limit_s=left, mip_gap=1.0, threads=threads
    ).outcome.status  # a feasibility model: any point is optimal (the gap plays no part)


def waypoints(problem: PlanProblem, x: Array) -> list[dict[str, float]]:
    """Timed waypoints at every planning step: ``t_s``, positions, velocities, inputs."""
    s = problem.states(x)
    u = problem.inputs(x)
    u = np.vstack([u, np.zeros((1, u.shape[1]))])
    dyn = problem.dynamics
    out: list[dict[str, float]] = []
    names = dyn.state_names
    for j in range(s.shape[0]):
        w: dict[str, float] = {"t_s": round(j * dyn.dt_s, 9)}
        for i, n in enumerate(names):
            w[n] = float(s[j, i])
        for i, n in enumerate(dyn.input_names):
            w[n] = float(u[j, i])  # single integrator: the commanded velocity
        out.append(w)
    return out


def solver_stats(attempt: Attempt) -> dict[str, Any]:
    """Solver statistics for results and the plan record."""
    rep = attempt.report
    o = rep.outcome
    m = attempt.problem.model
    return {
        "solver": rep.solver,
        "status": o.status,
        "time_s": round(attempt.total_s, 4),
        "build_s": round(attempt.build_s, 4),
        "solve_s": round(rep.time_s, 4),
        "phases": [
            {
                "status": p.status,
                "time_s": round(p.time_s, 4),
                "nodes": p.nodes,
                "objective": p.objective,
            }
            for p in rep.phases
        ],
        "nodes": rep.nodes,
        "gap": o.gap,
        "objective": o.objective,
        "bound": o.bound,
        "variables": m.num_cols,
        "binaries": m.num_binaries,
        "constraints": m.num_rows,
        "nonzeros": m.nnz,
        "notes": list(rep.notes)
        + (["first plan from the 2-D guide path (plan/guide.py)"] if attempt.guided else [])
        + list(attempt.problem.notes),
    }


def plan_record(
    raw_spec: dict[str, Any],
    mission: Mission,
    attempt: Attempt,
    *,
    level: int,
    objective: str,
    steps: int,
    key: str,
) -> PlanRecord:
    """The ``plan`` record stored for a verified attempt (its fields:
    :class:`stl_preflight.contracts.PlanRecord`; ``key``: :func:`plan_key`, under which a
    later plan of the same spec finds it). Store it as ``record.model_dump()``."""
    prob = attempt.problem
    if attempt.x is None:
        raise ValueError("plan_record needs an attempt with a plan")
    return PlanRecord(
        spec=raw_spec,
        key=key,
        mission=mission.model_dump(mode="json"),
        level=level,
        objective=objective,
        verified=bool(attempt.verified),
        robustness=attempt.robustness,
        map_robustness=attempt.map_robustness,
        min_margin=prob.margin,
        time_step_s=prob.dynamics.dt_s,
        mission_time_step_s=mission.time_step_s,
        substeps=prob.substeps,
        horizon_steps=steps,
        waypoints=waypoints(prob, attempt.x),
        solver=solver_stats(attempt),
    )
