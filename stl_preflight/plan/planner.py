"""Plan a conjunction of formula pieces on a mission and verify the plan with the monitor.

This is the room's core entry point (``tools.planning.plan_mission`` and
:mod:`.joint` call it): build the MILP (:mod:`.problem`), solve it in two phases
(:mod:`.solve`), read the trajectory, and re-check it with the continuous-path monitor
(:mod:`stl_preflight.mission.pathcheck`) on a formula the caller names — the *original*
spec, not the decomposed pieces that were planned — and against the map (workspace,
obstacles while active) along the zero-order-hold curve the vehicle flies between
samples. A plan is ``verified`` when both robustness values are >= 0 (up to
:data:`ACCEPT_TOL`, the solver's feasibility tolerance).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.model import Mission
from stl_preflight.mission.pathcheck import ACCEPT_TOL, check_path
from stl_preflight.plan.budget import BuildClock
from stl_preflight.plan.problem import PlanProblem, build_problem
from stl_preflight.plan.solve import ProgressFn, SolveReport, solve_model
from stl_preflight.stl.ast import Formula, TimeUnit
from stl_preflight.stl.continuous import Trajectory

Array = NDArray[np.float64]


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
    margin: float = 0.05,
    steps: int | None = None,
    substeps: int = 1,
    solver: str = "auto",
    time_limit_s: float = 30.0,
    mip_gap: float = 1e-4,
    threads: int = 0,
    progress: ProgressFn | None = None,
    two_phase: bool = True,
    max_variables: int | None = None,
) -> Attempt:
    """Plan "every piece holds" and verify the plan on ``check`` (see the module docstring).

    Building the model counts against ``time_limit_s`` (:class:`.budget.BuildTimeout`
    past it); ``max_variables`` refuses an oversized model before it is built.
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
    )
    x = report.outcome.x
    rho: float | None = None
    map_rho: float | None = None
    ok = False
    if x is not None:
        rho, map_rho = verify(problem, x, check, mission, time_unit)
        ok = rho >= -ACCEPT_TOL and (map_rho is None or map_rho >= -ACCEPT_TOL)
    return Attempt(problem, report, build_s, x, rho, map_rho, ok)


def relaxed_status(
    pieces: Sequence[tuple[str, Formula]],
    mission: Mission,
    *,
    time_unit: TimeUnit,
    margin: float,
    steps: int,
    time_limit_s: float,
    threads: int = 0,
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
    return solve_model(model, solver="highs", time_limit_s=left, threads=threads).outcome.status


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
        "notes": list(rep.notes) + list(attempt.problem.notes),
    }


def plan_record(
    raw_spec: dict[str, Any],
    mission: Mission,
    attempt: Attempt,
    *,
    level: int,
    objective: str,
    steps: int,
) -> dict[str, Any]:
    """The ``plan`` record stored for a verified attempt (fields documented in store.py)."""
    prob = attempt.problem
    if attempt.x is None:
        raise ValueError("plan_record needs an attempt with a plan")
    return {
        "spec": raw_spec,
        "mission": mission.model_dump(mode="json"),
        "level": level,
        "objective": objective,
        "verified": bool(attempt.verified),
        "robustness": attempt.robustness,
        "map_robustness": attempt.map_robustness,
        "min_margin": prob.margin,
        "time_step_s": prob.dynamics.dt_s,
        "mission_time_step_s": mission.time_step_s,
        "substeps": prob.substeps,
        "horizon_steps": steps,
        "waypoints": waypoints(prob, attempt.x),
        "solver": solver_stats(attempt),
    }
