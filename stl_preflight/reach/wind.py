"""What a verdict says about the wind, and why a piece fails only in wind.

With ``Vehicle.disturbance = D > 0`` the tubes play hj_reachability's control-disturbance
game (``dynamics.py``): ``infeasible`` then means *no controller wins against every
disturbance of up to D* — a wind within the bound exists that defeats each controller —
not that the piece is impossible in calm air. To say which, an infeasible piece is
re-checked on the same grid with the calm model (the same tubes with ``D = 0``): feasible
there means the wind alone makes it infeasible, and the reason says so; infeasible there
too means it is infeasible for every disturbance bound.

The double integrator's 2-D abstraction is calm already (``abstraction.py``: its
infeasibility is sound in every wind), so its verdicts need no re-check.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

from stl_preflight.mission.model import Vehicle
from stl_preflight.reach.dynamics import DoubleIntegrator2D, ReachDynamics, SingleIntegrator
from stl_preflight.reach.report import PieceVerdict, Reason
from stl_preflight.reach.tubes import ReachContext
from stl_preflight.stl.ast import Formula


def unit(vehicle: Vehicle) -> str:
    """The disturbance's unit: m/s² on a double integrator's acceleration, else m/s."""
    return "m/s^2" if vehicle.is_double else "m/s"


def bound_text(vehicle: Vehicle) -> str:
    return f"{vehicle.disturbance:g} {unit(vehicle)}"


def disturbance_of(ctx: ReachContext | None) -> float:
    """The disturbance bound the model of ``ctx`` plays against (0: calm)."""
    return 0.0 if ctx is None else float(ctx.dynamics.disturbance)


def calm_dynamics(dyn: ReachDynamics) -> ReachDynamics:
    """The same model with no disturbance."""
    if isinstance(dyn, SingleIntegrator):
        return SingleIntegrator(dyn.n, dyn.max_speed, dyn.limit)
    return DoubleIntegrator2D(dyn.max_accel, dyn.max_speed, dyn.v_bound, dyn.limit)


def calm(ctx: ReachContext) -> ReachContext | None:
    """``ctx`` in calm air (grid, obstacles and caches shared); None if it is calm already."""
    if disturbance_of(ctx) == 0.0:
        return None
    return dataclasses.replace(ctx, dynamics=calm_dynamics(ctx.dynamics))


def wind_reason(
    g: Formula,
    ctx: ReachContext,
    vehicle: Vehicle,
    decide_on: Callable[[Formula, ReachContext], PieceVerdict],
) -> Reason | None:
    """The wind's part in an infeasible verdict of ``g`` found on ``ctx`` (None if calm).

    ``decide_on(g, ctx)`` is the verdict of ``g`` on a context (``check.decide``).
    """
    still = calm(ctx)
    if still is None:
        return None
    bound = bound_text(vehicle)
    game = f"no controller wins against every disturbance of up to {bound}"
    calm_verdict = decide_on(g, still)
    if calm_verdict == "feasible":
        message = (
            f"feasible in calm air, but infeasible with the wind: {game} (vehicle.disturbance); "
            "a weaker bound, a faster vehicle or more time would help"
        )
    elif calm_verdict == "infeasible":
        message = f"{game}, and it is infeasible in calm air too: the wind is not the cause"
    else:
        message = f"{game}; in calm air it is undecided on this grid"
    return Reason(kind="wind", message=message, calm_verdict=calm_verdict)
