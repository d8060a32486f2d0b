"""Safety gates that run before anything moves (no vehicle link needed).

In order: (1) the plan exists and the robustness monitor verified it; (2) every waypoint
lies inside the geofence (workspace, altitude band; ``base.geofence_for``) and its speeds
and accelerations stay within the mission's vehicle limits and the backend's hard limits.
Speeds are checked on the waypoints' velocities and on the finite differences
``|Δp|/Δt`` per axis; accelerations (double integrators) on ``|Δv|/Δt``, with a relative
tolerance of 1e-3 for solver round-off. The confirmation and real-vehicle gates follow in
``tools/execute.py`` and ``flights.py``.
"""

from __future__ import annotations

import itertools
import math

from stl_preflight.errors import VehicleError
from stl_preflight.store import Store
from stl_preflight.vehicle.base import FlightPlan, geofence_for

BACKENDS = ("sim", "crazyflie", "mavlink")
# per-axis hard limits of each backend, m/s (whatever the mission says)
BACKEND_MAX_SPEED_MPS = {"sim": math.inf, "crazyflie": 2.0, "mavlink": 12.0}
_TOL = 1e-3


def load_plan(plan_id: str, store: Store) -> FlightPlan:
    """Gate 1: the plan exists (``NotFoundError``) and is verified (``VehicleError``)."""
    record = store.get("plan", plan_id)
    plan = FlightPlan.from_record(plan_id, record)
    if not plan.verified:
        rho = plan.robustness
        raise VehicleError(
            f"plan {plan_id!r} was not verified by the robustness monitor"
            + (
                f" (robustness {rho:.3g} on the original spec)"
                if isinstance(rho, int | float)
                else ""
            )
            + "; only verified plans fly",
            fix="repair the spec or mission (check_feasibility gives the reasons), plan again with plan_mission, "
            "and fly the new plan_id",
            code="plan_not_verified",
        )
    return plan


def check_backend(backend: str, uri: str | None) -> None:
    if backend not in BACKENDS:
        raise VehicleError(
            f"unknown backend {backend!r}",
            fix=f"use one of {list(BACKENDS)}",
            code="unknown_backend",
        )
    if backend != "sim" and not uri:
        example = (
            "udp://127.0.0.1:19850 or radio://0/80/2M/E7E7E7E7E7"
            if backend == "crazyflie"
            else "udpin:0.0.0.0:14540"
        )
        raise VehicleError(
            f"backend {backend!r} needs a uri", fix=f"pass uri, e.g. {example}", code="missing_uri"
        )


def check_geofence(plan: FlightPlan) -> None:
    """Gate 2a: all waypoints inside the workspace and the altitude band."""
    fence = geofence_for(plan.mission)
    for i, w in enumerate(plan.waypoints):
        for axis, value, (lo, hi) in (
            ("x", w.x, fence.x),
            ("y", w.y, fence.y),
            ("z", w.z, fence.z),
        ):
            if not (lo - 1e-6 <= value <= hi + 1e-6):
                what = "altitude band" if axis == "z" else "workspace"
                raise VehicleError(
                    f"plan {plan.plan_id!r} leaves the geofence: waypoint {i} (t={w.t_s:g} s) has "
                    f"{axis}={value:.3f}, outside the {what} [{lo:g}, {hi:g}]",
                    fix="plan again so that the path stays inside the mission's workspace and altitude limits "
                    "(vehicle.altitude_limits_m / flight_altitude_m)",
                    code="geofence",
                )


def max_speed_mps(plan: FlightPlan) -> float:
    """Largest per-axis speed of the plan (waypoint velocities and finite differences)."""
    best = 0.0
    wps = plan.waypoints
    for a, b in itertools.pairwise(wps):
        h = b.t_s - a.t_s
        if h > 0:
            best = max(best, *(abs(pb - pa) / h for pa, pb in zip(a.pos, b.pos, strict=True)))
    if plan.mission.vehicle.is_double:
        best = max(best, *(max(abs(w.vx), abs(w.vy), abs(w.vz)) for w in wps))
    return best


def check_speeds(plan: FlightPlan, backend: str) -> None:
    """Gate 2b: speeds (and accelerations) within the vehicle's and the backend's limits."""
    v = plan.mission.vehicle
    limit = min(v.max_speed, BACKEND_MAX_SPEED_MPS.get(backend, math.inf))
    speed = max_speed_mps(plan)
    if speed > limit * (1 + _TOL) + 1e-9:
        who = "the mission's vehicle" if limit == v.max_speed else f"the {backend} backend"
        raise VehicleError(
            f"plan {plan.plan_id!r} needs {speed:.3f} m/s on one axis, above {who}'s limit of {limit:g} m/s",
            fix="lower vehicle.max_speed in the mission (or lengthen the deadlines) and plan again",
            code="speed_limit",
        )
    if v.is_double:
        wps = plan.waypoints
        for i, (a, b) in enumerate(itertools.pairwise(wps)):
            h = b.t_s - a.t_s
            acc = (
                max(abs(vb - va) / h for va, vb in zip(a.vel, b.vel, strict=True)) if h > 0 else 0.0
            )
            if acc > v.accel * (1 + _TOL) + 1e-9:
                raise VehicleError(
                    f"plan {plan.plan_id!r} accelerates at {acc:.3f} m/s² between waypoints {i} and {i + 1}, "
                    f"above the vehicle's max_accel {v.accel:g} m/s²",
                    fix="plan again with the mission's vehicle limits",
                    code="accel_limit",
                )


def summary(plan: FlightPlan, backend: str, uri: str | None) -> tuple[str, float, str]:
    """(confirmation text, max speed, area text)."""
    m = plan.mission
    speed = max_speed_mps(plan)
    xs = [w.x for w in plan.waypoints]
    ys = [w.y for w in plan.waypoints]
    zs = [w.z for w in plan.waypoints]
    area = (
        f"x {min(xs):.2f}..{max(xs):.2f} m, y {min(ys):.2f}..{max(ys):.2f} m, "
        f"altitude {min(zs):.2f}..{max(zs):.2f} m (workspace x {list(m.workspace.x)}, y {list(m.workspace.y)})"
    )
    where = "the built-in simulator" if backend == "sim" else f"{backend} at {uri}"
    text = (
        f"Fly plan {plan.plan_id} of mission {m.name!r} on {where}: {len(plan.waypoints)} waypoints over "
        f"{plan.duration_s:g} s (plus takeoff and landing), max speed {speed:.2f} m/s, area {area}. "
        f"Start ({plan.start[0]:.2f}, {plan.start[1]:.2f}), end ({plan.waypoints[-1].x:.2f}, {plan.waypoints[-1].y:.2f})."
    )
    return text, speed, area
