"""Wind and tracking error: what a disturbance bound costs a plan, in metres and in authority.

``Vehicle.disturbance`` ``D`` bounds the horizontal norm of an input added to the
vehicle's own: ``ṗ = u + d`` (single integrator, m/s) or ``p̈ = u + d`` (double
integrator, m/s²), ``|d| <= D``. ``Vehicle.tracking_error_m`` is what else makes the flown
path stray from the plan (estimation, latency), declared by the user or suggested by a
flight report (``vehicle.postflight.suggest_tracking_error``).

**The tracking loop.** A plan is a reference ``(p_ref, v_ref, a_ref)``; the vehicle tracks
it with a linear feedback (the built-in simulator's, :mod:`stl_preflight.vehicle.sim`,
which takes its gains from here):

* single integrator: ``u = v_ref + k (p_ref - p)``, ``k = 2 s⁻¹``. The error
  ``e = p - p_ref`` obeys ``ė = -k e + d``, so ``|e(t)| <= ∫ e^{-ks} |d| ds <= D / k``
  whatever the disturbance does, and the feedback ``k|e| <= D``: a reference with speed
  ``<= v_max - D`` never saturates the command.
* double integrator: ``u = a_ref + λ² (p_ref - p) + 2λ (v_ref - v)``, ``λ = 2 s⁻¹`` (a
  critically damped double pole). ``ë = -λ² e - 2λ ė + d``, impulse response
  ``h(t) = t e^{-λt} >= 0``, so ``|e| <= ‖h‖₁ D = D / λ²``, ``|ė| <= ‖h'‖₁ D = 2D/(eλ)`` and
  the feedback ``|λ² e + 2λ ė| <= (1 + 2e^{-2}) D`` (the L1 norm of ``λ e^{-λt}(2 - λt)``).
  A reference with acceleration ``<= a_max - (1 + 2e^{-2}) D`` and speed
  ``<= v_max - 2D/(eλ)`` never saturates.

These are bounds for every disturbance within ``D`` (L1 norms of the loop's impulse
responses), not averages. Hence a plan

* flies with the reduced bounds (:func:`planning_vehicle`): the authority the loop needs
  to cancel the worst wind is kept in reserve;
* keeps ``margin + tracking_error_m + push_m`` of robustness from every boundary
  (:func:`plan_margin`), where :func:`push_m` is the error bound above (``D/k``, ``D/λ²``):
  what the disturbance can push the vehicle before the loop cancels it;
* stays ``tracking_error_m + push_m`` inside the workspace (:func:`planning_mission`).

Then every flight within the bounds keeps the plan's robustness above ``margin`` minus the
error, i.e. satisfies the spec (for predicates whose robustness is a distance in metres:
boxes and normalised half-planes). With ``D = 0`` and ``tracking_error_m = 0`` nothing
changes.
"""

from __future__ import annotations

import math

from stl_preflight.errors import MissionError
from stl_preflight.mission.model import Mission, Vehicle, Workspace

#: the single integrator's tracking gain (s⁻¹)
SI_GAIN = 2.0
#: the double integrator's loop pole (s⁻¹): gains ``kp = λ²``, ``kd = 2λ``
DI_POLE = 2.0
#: ``‖λ² h + 2λ h'‖₁``: the feedback the double integrator needs per unit of disturbance
DI_FEEDBACK_GAIN = 1.0 + 2.0 * math.exp(-2.0)
#: ``‖h'‖₁ · λ``: the velocity error per unit of ``D/λ``
DI_VELOCITY_GAIN = 2.0 / math.e


def push_m(vehicle: Vehicle) -> float:
    """The largest tracking error (m) a disturbance within ``vehicle.disturbance`` causes."""
    d = vehicle.disturbance
    return d / DI_POLE**2 if vehicle.is_double else d / SI_GAIN


def reserve(vehicle: Vehicle) -> tuple[float, float]:
    """``(speed, accel)`` the tracking loop keeps in reserve against the worst disturbance."""
    d = vehicle.disturbance
    if vehicle.is_double:
        return DI_VELOCITY_GAIN * d / DI_POLE, DI_FEEDBACK_GAIN * d
    return d, 0.0


def is_calm(vehicle: Vehicle) -> bool:
    return vehicle.disturbance == 0.0 and vehicle.tracking_error_m == 0.0


def plan_margin(vehicle: Vehicle, base: float) -> float:
    """The robustness margin a plan needs: ``base + tracking_error_m + push_m``."""
    return float(base) + vehicle.tracking_error_m + push_m(vehicle)


def planning_vehicle(vehicle: Vehicle) -> Vehicle:
    """The vehicle with the reserve (:func:`reserve`) taken off its bounds.

    A ``MissionError`` when the disturbance leaves no authority: the wind is at least as
    strong as the vehicle.
    """
    if vehicle.disturbance == 0.0:
        return vehicle
    dv, da = reserve(vehicle)
    speed = vehicle.max_speed - dv
    accel = vehicle.accel - da
    if speed <= 0.0 or (vehicle.is_double and accel <= 0.0):
        unit = "m/s^2" if vehicle.is_double else "m/s"
        need = da if vehicle.is_double and accel <= 0.0 else dv
        have = vehicle.accel if vehicle.is_double and accel <= 0.0 else vehicle.max_speed
        raise MissionError(
            f"vehicle.disturbance {vehicle.disturbance:g} {unit} needs {need:.3g} of the vehicle's "
            f"{have:g} to cancel the worst wind: no authority is left to fly a plan",
            fix="lower vehicle.disturbance, or give a vehicle with a larger max_speed / max_accel",
            code="disturbance_too_strong",
        )
    update: dict[str, float] = {"max_speed": speed}
    if vehicle.is_double:
        update["max_accel"] = accel
    return vehicle.model_copy(update=update)


def planning_mission(mission: Mission) -> Mission:
    """The mission the planner plans on: reduced bounds, workspace shrunk by the error bound.

    The plan is still verified on (and stored with) the original mission and spec; this
    copy only makes the planner leave room for the wind. Unchanged in calm air.
    """
    veh = mission.vehicle
    if is_calm(veh):
        return mission
    shrink = veh.tracking_error_m + push_m(veh)
    ws = mission.workspace

    def cut(bounds: tuple[float, float] | None) -> tuple[float, float] | None:
        if bounds is None or bounds[1] - bounds[0] <= 2.0 * shrink:
            return bounds
        return (bounds[0] + shrink, bounds[1] - shrink)

    x, y = cut(ws.x), cut(ws.y)
    if x is None or y is None:  # the workspace always has x and y; kept for type narrowing
        raise ValueError("a workspace has x and y bounds")
    inner = Workspace(x=x, y=y, z=ws.z)
    return mission.model_copy(update={"vehicle": planning_vehicle(veh), "workspace": inner})
