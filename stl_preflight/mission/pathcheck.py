"""One question, asked by the planner, the joint witness, the flight gates and the post-flight
check alike: does this path satisfy the spec and the map, along the continuous curve?

The map constraints are STL formulas too, judged by the same continuous monitor
(:mod:`stl_preflight.stl.continuous`):

* ``workspace``: ``G[0, K] (x_min <= x <= x_max & …)`` over the whole path (``K`` its
  last step, the path held at its end up to a whole step; also ``z`` for 3-D vehicles);
* each obstacle ``o`` with active steps ``[a, b]``: ``G[a, b] !o`` (continuous time
  ``[aΔ, bΔ]``); always-active obstacles over the whole path.

The spec is judged on ``[0, horizon_steps]`` (the flight ends there); the map on the
whole path (the vehicle flies all of it). A path is accepted when both robustness
values are ``>= -tol``; the planner and the flight gates both use :data:`ACCEPT_TOL`.
"""

from __future__ import annotations

from dataclasses import dataclass

from stl_preflight.mission.geometry import region_formula
from stl_preflight.mission.model import Mission
from stl_preflight.stl.ast import Always, And, Formula, Interval, Not, Num, Predicate, TimeUnit, Var
from stl_preflight.stl.continuous import PathRobustness, Trajectory, path_robustness

#: robustness accepted as satisfied: the MILP solver's feasibility tolerance, so a plan that
#: meets its constraints up to solver round-off is not refused (planner and gates alike)
ACCEPT_TOL = 1e-6

__all__ = ["PathCheck", "check_path", "map_constraints", "plan_trajectory"]


def map_constraints(mission: Mission, last_step: int) -> list[tuple[str, Formula]]:
    """``(name, formula)`` of every map constraint over steps ``0..last_step`` (docstring)."""
    ws = mission.workspace
    axes = [("x", ws.x), ("y", ws.y)]
    if ws.z is not None and "z" in mission.state_vars:
        axes.append(("z", ws.z))
    inside: list[Formula] = []
    for axis, (lo, hi) in axes:
        inside.append(Predicate(Var(axis), ">=", Num(float(lo))))
        inside.append(Predicate(Var(axis), "<=", Num(float(hi))))
    out: list[tuple[str, Formula]] = [
        ("workspace", Always(Interval(0, float(last_step)), And(tuple(inside))))
    ]
    for region in mission.obstacles():
        body = Not(region_formula(region, mission.state_vars))
        windows = mission.active_windows(region)
        spans = [(0, last_step)] if windows is None else windows
        for a, b in spans:
            lo, hi = max(a, 0), min(b, last_step)
            if lo <= hi:
                out.append((region.name, Always(Interval(float(lo), float(hi)), body)))
    return out


@dataclass(frozen=True)
class PathCheck:
    """The spec's and the map's continuous robustness along one path.

    ``spec``: the spec on ``[0, horizon]``; ``map_values``: per constraint name the
    worst robustness (``workspace`` and each obstacle); ``worst_map``: the name of the
    worst one. ``error_bound``: 0 when every predicate is linear (exact); otherwise the
    values are lower bounds within this much of the truth.
    """

    spec: PathRobustness
    map_values: dict[str, float]
    error_bound: float

    @property
    def robustness(self) -> float:
        return self.spec.value

    @property
    def map_robustness(self) -> float:
        return min(self.map_values.values())

    @property
    def worst_map(self) -> str:
        return min(self.map_values, key=lambda k: self.map_values[k])

    @property
    def exact(self) -> bool:
        return self.error_bound == 0.0

    def accepted(self, tol: float) -> bool:
        return self.robustness >= -tol and self.map_robustness >= -tol


def check_path(
    formula: Formula, time_unit: TimeUnit, mission: Mission, traj: Trajectory
) -> PathCheck:
    """The spec ``formula`` and the map constraints along ``traj`` (module docstring)."""
    spec = path_robustness(formula, traj, time_unit=time_unit, horizon_steps=mission.horizon_steps)
    bound = spec.error_bound
    values: dict[str, float] = {}
    flown = traj.held_to_next_step()
    for name, f in map_constraints(mission, flown.last_step):
        r = path_robustness(f, flown, time_unit="step")
        values[name] = min(values.get(name, r.value), r.value)
        bound = max(bound, r.error_bound)
    return PathCheck(spec, values, bound)


def plan_trajectory(
    mission: Mission,
    times_s: list[float],
    values: dict[str, list[float]],
) -> Trajectory:
    """The zero-order-hold path of a plan with samples at ``times_s`` (mission frame).

    ``values`` has the mission's state variables (single integrators may add the
    commanded velocities ``vx, vy``); times are shifted so that the path starts at 0.
    """
    t0 = times_s[0]
    return Trajectory.zoh(
        [t - t0 for t in times_s],
        values,
        double=mission.vehicle.is_double,
        step_s=mission.time_step_s,
    )
