"""A stored plan as the first plan (the MIP start) of a new planning model.

``check_feasibility``'s joint check stores a verified witness plan for the spec and the
mission (a ``plan`` record, :func:`.planner.plan_record`), and every ``plan_mission`` stores
its own; a later ``plan_mission`` of the same spec on the same mission (same
:func:`.planner.plan_key`) starts from it instead of searching for a first plan (phase 1
of :func:`.solve.solve_model`), which leaves its time budget to improving the plan.

A record holds the trajectory only (states and inputs at every planning step); the model
also has literal, binary, effort and robustness columns. :func:`complete` fixes the state
and input columns to the stored values and solves the zero-objective model: with the
trajectory fixed, every binary is decided by bound propagation, so this costs a presolve,
not a search. Its answer is a feasible point *of this model* found by the solver itself
(checked again with :meth:`.model.MilpModel.residual`), or ``None`` when the stored plan
does not fit this model (another margin, grid, objective bound or set of pieces): then the
planner searches as it would without it. A stored plan only ever makes a plan available
sooner; ``infeasible`` is still a full solve's proof, and the returned plan is still
re-checked on the continuous path (:func:`.planner.verify`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.pathcheck import ACCEPT_TOL
from stl_preflight.plan.problem import PlanProblem

Array = NDArray[np.float64]

#: a stored value may sit this far outside the new model's column bounds (rounding), and
#: is clipped onto them; farther, the plan does not fit
BOUND_SLACK = 1e-7


def stored_trajectory(
    problem: PlanProblem, waypoints: Sequence[Mapping[str, Any]]
) -> tuple[Array, Array] | None:
    """``(states, inputs)`` of a stored plan's waypoints if they fit ``problem``'s grid.

    The waypoints (:func:`.planner.waypoints`) must have one sample per planning step at
    ``j·dt_s`` and every state and input name of the problem's dynamics; else ``None``.
    """
    dyn = problem.dynamics
    n_steps = problem.steps
    if len(waypoints) != n_steps + 1:
        return None
    names = (*dyn.state_names, *dyn.input_names)
    try:
        times = np.array([float(w["t_s"]) for w in waypoints])
        table = np.array([[float(w[n]) for n in names] for w in waypoints])
    except (KeyError, TypeError, ValueError):
        return None
    if not np.all(np.isfinite(table)) or not np.allclose(
        times, np.arange(n_steps + 1) * dyn.dt_s, rtol=0.0, atol=1e-6
    ):
        return None
    n = len(dyn.state_names)
    return table[:, :n], table[:-1, n:]


def complete(
    problem: PlanProblem,
    states: Array,
    inputs: Array,
    *,
    time_limit_s: float,
    threads: int,
) -> Array | None:
    """A feasible point of ``problem.model`` with this trajectory, or ``None`` (see the module doc)."""
    from stl_preflight.plan.solve_highs import solve_highs

    model = problem.model
    cols = np.concatenate([problem.x_index.ravel(), problem.u_index.ravel()])
    vals = np.concatenate([np.asarray(states, float).ravel(), np.asarray(inputs, float).ravel()])
    if cols.size != vals.size:
        return None
    lo, hi = model.col_lo[cols], model.col_hi[cols]
    if np.any(vals < lo - BOUND_SLACK) or np.any(vals > hi + BOUND_SLACK):
        return None
    vals = np.clip(vals, lo, hi)
    fixed = model.with_col_bounds(cols, vals, vals).with_cost(np.zeros(model.num_cols))
    out = solve_highs(
        fixed,
        time_limit_s=time_limit_s,
        mip_gap=1.0,  # a feasibility solve: any point is optimal
        threads=threads,
        first_solution=True,
    )
    if out.x is None or model.residual(out.x) > ACCEPT_TOL:  # the solver's own tolerance
        return None
    return out.x
