"""Which reachability model checks a piece: the vehicle itself, or a sound abstraction.

**The 2-D speed-limited abstraction of the double integrator.** The double integrator
``ẍ = a`` with its speed bound (``|ẋ| <= v_max``, the horizontal norm by default, or
``|ẋ_i| <= v_max`` per axis) moves its position ``p(t)`` along a Lipschitz path with
``ṗ(t) = v(t)`` inside the same set: every position path of the double integrator is a
path of the single integrator ``ṗ = u`` with ``u`` in the vehicle's speed set (the disc
for ``speed_limit: norm``, the box for ``per_axis``; ``dynamics.control_set``). A piece that
reads only positions is a property of the position path, so

    no single-integrator path satisfies the piece  ⇒  no double-integrator path does.

Hence *infeasible on the abstraction is infeasible for the vehicle* (sound; the
marginal band of ``verdicts.py`` still applies to the grid value). The converse fails
(the abstraction can turn on the spot; the vehicle needs ``v/a`` seconds and
``v²/2a`` metres to brake), so a feasible abstraction verdict is *necessary only*: the
report says so (``necessary_only``), and with ``Settings.reach_confirm_4d`` the piece is
confirmed on the 4-D grid when the budget allows. We chose "necessary only" by default
because the 4-D grid costs seconds to minutes per piece while the joint planner check
(a MILP witness, which is exact for the whole spec) follows anyway.

**Wind** (``Vehicle.disturbance``). The single integrator's grid plays the disturbance
game (``dynamics.py``); the double integrator's abstraction stays calm — every path that
beats the wind is a calm path, so its infeasibility is still sound, and its feasibility
was necessary only anyway — and the 4-D grid plays the game with the acceleration
disturbance.

Pieces that read velocities go to the 4-D grid directly. 3-D double integrators use
the 3-D single-integrator abstraction (a 6-D grid is out of reach).
"""

from __future__ import annotations

from dataclasses import dataclass

from stl_preflight.config import Settings
from stl_preflight.errors import BudgetError
from stl_preflight.mission.model import Mission
from stl_preflight.reach.budget import Estimate, check_grid, estimate
from stl_preflight.reach.dynamics import (
    DoubleIntegrator2D,
    ReachDynamics,
    SingleIntegrator,
    cfl_time_step_s,
)
from stl_preflight.reach.grids import GridSpec, double_integrator_grid, position_grid
from stl_preflight.reach.report import Method


@dataclass(frozen=True)
class Model:
    method: Method
    grid: GridSpec
    dynamics: ReachDynamics
    accuracy: str
    speed_limit: float | None
    exact_for_vehicle: bool  # feasible here ⇒ feasible for the vehicle (modulo numerics)
    effective_spacing_m: float
    estimate: Estimate

    @property
    def names(self) -> tuple[str, ...]:
        return self.grid.names


def _bounds(mission: Mission) -> dict[str, tuple[float, float]]:
    ws = mission.workspace
    out = {"x": ws.x, "y": ws.y}
    if ws.z is not None:
        out["z"] = ws.z
    return out


def _substeps(mission: Mission, dyn: ReachDynamics, grid: GridSpec) -> int:
    ws = mission.workspace
    diameter = max(ws.x[1] - ws.x[0], ws.y[1] - ws.y[0])
    v = mission.vehicle.max_speed
    t_conv = 2.0 * diameter / v
    if isinstance(dyn, DoubleIntegrator2D):
        t_conv += 2.0 * v / dyn.max_accel
    t_conv = min(t_conv, mission.horizon_steps * mission.time_step_s)
    return max(1, int(t_conv / cfl_time_step_s(dyn, grid.spacings)))


def position_model(mission: Mission, settings: Settings) -> Model:
    """The single-integrator grid over the positions (the vehicle or its abstraction)."""
    veh = mission.vehicle
    names = ("x", "y", "z") if veh.is_3d else ("x", "y")
    grid = position_grid(_bounds(mission), names, settings.reach_spacing_m)
    # the double integrator's abstraction stays calm: wind only removes trajectories, so
    # "no calm path" still proves "no path in wind" (the 4-D grid plays the wind game)
    wind = 0.0 if veh.is_double else veh.disturbance
    dyn = SingleIntegrator(len(names), veh.max_speed, veh.speed_limit, wind)
    accuracy = settings.reach_accuracy_2d
    est = estimate(grid.points, grid.ndim, _substeps(mission, dyn, grid), accuracy)
    method: Method
    if veh.is_double:
        method = "3d-abstraction" if veh.is_3d else "2d-abstraction"
    else:
        method = "3d-grid" if veh.is_3d else "2d-grid"
    check_grid(est, settings.max_grid_points, f"{len(names)}-D position grid", "reach_spacing_m")
    return Model(method, grid, dyn, accuracy, None, not veh.is_double, max(grid.spacings), est)


def double_integrator_model(mission: Mission, settings: Settings) -> Model:
    """The 4-D (x, y, vx, vy) grid of the planar double integrator."""
    veh = mission.vehicle
    if veh.is_3d or not veh.is_double:
        raise BudgetError(
            f"a 4-D grid is only available for the planar double integrator, not {veh.model}",
            fix="write the piece over positions only (it is then checked on the position grid)",
            code="grid_budget",
        )
    grid = double_integrator_grid(
        _bounds(mission), settings.reach_spacing_4d_m, veh.max_speed, settings.reach_velocity_points
    )
    v_bound = max(abs(grid.lo[2]), abs(grid.hi[2]))
    dyn = DoubleIntegrator2D(veh.accel, veh.max_speed, v_bound, veh.accel_limit, veh.disturbance)
    est = estimate(grid.points, grid.ndim, _substeps(mission, dyn, grid), settings.reach_accuracy)
    check_grid(est, settings.max_grid_points, "4-D double-integrator grid", "reach_spacing_4d_m")
    dx = max(grid.spacings[:2])
    dv = max(grid.spacings[2:])
    eff = max(dx, dv * veh.max_speed / veh.accel)
    return Model("4d-grid", grid, dyn, settings.reach_accuracy, veh.max_speed, True, eff, est)
