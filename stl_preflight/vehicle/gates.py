"""Safety gates that run before anything moves (no vehicle link needed).

In order: (1) the plan exists, its record parses strictly (``FlightPlan.from_record``:
finite numbers, strictly increasing times, ``verified`` the JSON ``true``) and the
planner verified it; (2) every waypoint lies inside the geofence (workspace, altitude
band; ``base.geofence_for``) and its speeds and accelerations stay within the mission's
vehicle limits and the backend's hard limits; (3) the plan is *re-verified*: the
continuous-path monitor (``mission.pathcheck.check_path``) runs again on the stored spec
and on the mission as validated at planning, along the curve the vehicle will fly
(``FlightPlan.path``), so a record edited after planning does not fly.

Speeds: with ``speed_limit: norm`` (the default) the bound is on the horizontal norm
``sqrt(vx² + vy²)`` (vz on its own), with ``per_axis`` on each component. They are
checked on the waypoints' velocities and on the finite differences ``Δp/Δt``; along a
ZOH segment the velocity is linear in time, so its norm is largest at a segment end and
these checks are exact for the continuous path. Accelerations (double integrators):
``Δv/Δt``, the segment's constant acceleration, with ``accel_limit`` likewise. The
backends' hard limits are norms (what the autopilots enforce). A relative tolerance of
1e-3 absorbs solver round-off. The confirmation and real-vehicle gates follow in
``tools/execute.py`` and ``flights.py``.
"""

from __future__ import annotations

import itertools
import math

from stl_preflight.errors import VehicleError
from stl_preflight.mission.pathcheck import ACCEPT_TOL
from stl_preflight.store import Store
from stl_preflight.vehicle.base import FlightPlan, geofence_for

BACKENDS = ("sim", "crazyflie", "mavlink")
# hard limits of each backend on the horizontal speed norm, m/s (whatever the mission says)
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


def _velocities(plan: FlightPlan) -> list[tuple[float, float, float]]:
    """Every velocity the path has at a segment end: finite differences and (double) waypoints."""
    out = []
    for a, b in itertools.pairwise(plan.waypoints):
        h = b.t_s - a.t_s
        out.append((float((b.x - a.x) / h), float((b.y - a.y) / h), float((b.z - a.z) / h)))
    if plan.mission.vehicle.is_double:
        out.extend(w.vel for w in plan.waypoints)
    return out


def _size(v: tuple[float, float, float], shape: str) -> float:
    """The horizontal size of ``v`` under a bound's shape: the norm, or the largest component."""
    return math.hypot(v[0], v[1]) if shape == "norm" else max(abs(v[0]), abs(v[1]))


def max_speed_mps(plan: FlightPlan) -> float:
    """Largest horizontal speed of the plan, measured as the mission bounds it (norm or per axis)."""
    shape = plan.mission.vehicle.speed_limit
    return max(_size(v, shape) for v in _velocities(plan))


def check_speeds(plan: FlightPlan, backend: str) -> None:
    """Gate 2b: speeds (and accelerations) within the vehicle's and the backend's limits."""
    v = plan.mission.vehicle
    vels = _velocities(plan)
    speed = max_speed_mps(plan)
    norm_speed = max(_size(u, "norm") for u in vels)
    vertical = max(abs(u[2]) for u in vels)
    hard = BACKEND_MAX_SPEED_MPS.get(backend, math.inf)
    what = "horizontal speed" if v.speed_limit == "norm" else "speed on one axis"
    for value, limit, who, measure in (
        (speed, v.max_speed, "the mission's vehicle", what),
        (vertical, v.max_speed if v.is_3d else math.inf, "the mission's vehicle", "vertical speed"),
        (norm_speed, hard, f"the {backend} backend", "horizontal speed"),
    ):
        if value > limit * (1 + _TOL) + 1e-9:
            raise VehicleError(
                f"plan {plan.plan_id!r} needs a {measure} of {value:.3f} m/s, above {who}'s limit "
                f"of {limit:g} m/s"
                + (" (speed_limit: norm)" if measure == "horizontal speed" else ""),
                fix="lower vehicle.max_speed in the mission (or lengthen the deadlines) and plan again",
                code="speed_limit",
            )
    if v.is_double:
        wps = plan.waypoints
        for i, (a, b) in enumerate(itertools.pairwise(wps)):
            h = b.t_s - a.t_s
            acc_vec = ((b.vx - a.vx) / h, (b.vy - a.vy) / h, (b.vz - a.vz) / h)
            acc = max(_size(acc_vec, v.accel_limit), abs(acc_vec[2]))
            if acc > v.accel * (1 + _TOL) + 1e-9:
                raise VehicleError(
                    f"plan {plan.plan_id!r} accelerates at {acc:.3f} m/s² between waypoints {i} and {i + 1}, "
                    f"above the vehicle's max_accel {v.accel:g} m/s² (accel_limit: {v.accel_limit})",
                    fix="plan again with the mission's vehicle limits",
                    code="accel_limit",
                )


def check_path(plan: FlightPlan) -> str:
    """Gate 3: re-verify the stored plan on its continuous path; returns what was checked.

    The stored spec is parsed against the stored mission (validated again by
    ``FlightPlan.from_record``) and judged with the map constraints by the same monitor
    the planner used. Refuses (``VehicleError``) a spec that no longer parses, a path that
    runs past the end of the flight (``horizon_steps``), a record whose waypoints are not a
    path of the vehicle model, and any negative robustness.
    """
    from stl_preflight.errors import PreflightError
    from stl_preflight.mission.pathcheck import check_path as path_check
    from stl_preflight.mission.resolve import parse_for_mission

    try:
        spec = parse_for_mission(dict(plan.spec), plan.mission)
    except PreflightError as exc:
        raise VehicleError(
            f"plan {plan.plan_id!r}: its stored spec does not parse against its mission "
            f"({exc.message}); it cannot be re-verified",
            fix="plan the mission again with plan_mission and fly the new plan_id",
            code="plan_not_verified",
        ) from exc
    again = "plan the mission again with plan_mission and fly the new plan_id"
    m = plan.mission
    end_s = m.horizon_steps * m.time_step_s
    if plan.duration_s > end_s * (1 + 1e-9) + 1e-9:
        raise VehicleError(
            f"plan {plan.plan_id!r} runs for {plan.duration_s:g} s, past the end of the flight "
            f"at step {m.horizon_steps} ({end_s:g} s, the mission's horizon_steps); it does not fly",
            fix=again,
            code="plan_not_verified",
        )
    result = path_check(spec.formula, spec.time_unit, m, plan.path())
    if result.robustness < -ACCEPT_TOL:
        raise VehicleError(
            f"plan {plan.plan_id!r} fails re-verification: robustness {result.robustness:.4g} "
            "on its spec along the path the vehicle would fly (the stored record says "
            f"{plan.robustness!r}); it does not fly",
            fix=again,
            code="plan_not_verified",
        )
    if result.map_robustness < -ACCEPT_TOL:
        name = result.worst_map
        where = "leaves the workspace" if name == "workspace" else f"enters obstacle {name!r}"
        raise VehicleError(
            f"plan {plan.plan_id!r} fails re-verification: its path {where} "
            f"(robustness {result.map_robustness:.4g} m) between or at its waypoints; it does not fly",
            fix=again,
            code="plan_not_verified",
        )
    how = (
        "exact"
        if result.exact
        else f"certified lower bounds, within {result.error_bound:.3g} of the true values"
    )
    return (
        f"re-verified on the continuous path: robustness {result.robustness:.4g} on the spec, "
        f"{result.map_robustness:.4g} m to the map's limits ({how})"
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
