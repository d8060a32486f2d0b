"""What every flight backend provides, and the frames and plan it flies.

**Frames.** Plans live in the *mission frame*: ENU metres (x east, y north, z up) of the
mission's workspace, z = ``vehicle.flight_altitude_m`` for 2-D missions. A vehicle has its
own local frame: ENU for the Crazyflie (the positioning system's world frame) and NED for
MAVLink autopilots (x north, y east, z down, origin at the EKF origin). ``Frame`` maps

    p_vehicle_enu = origin + R(yaw) · p_mission,      p_ned = (p_enu.y, p_enu.x, -p_enu.z)

with ``origin`` (``Settings.vehicle_origin_m``: where the mission's (0, 0, 0) lies in the
vehicle frame) and ``yaw`` (``Settings.vehicle_yaw_deg``, counter-clockwise). Velocities
map with ``R`` alone. Telemetry is converted back, so everything above ``vehicle/`` sees
the mission frame only.

**Plan.** ``FlightPlan`` is a stored plan record as timed waypoints; ``reference(t)``
interpolates it at mission time ``t``: cubic Hermite through positions and velocities for
double integrators (exact for a zero-order-hold plan, and it hits every waypoint), linear
for single integrators (the piecewise-constant velocity the plan assumed).

**Backend protocol.** A backend executes the timed path *in the vehicle's own clock*
(``start_path`` returns the vehicle time at which mission time 0 begins); the flight
runner only monitors telemetry freshness, the geofence and abort requests and calls
``hold``/``land``/``emergency_stop``, on the clock the backend names
(``flight_clock``, :mod:`stl_preflight.vehicle.clock`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from stl_preflight import jsonsafe
from stl_preflight.contracts.plan_record import PlanRecord
from stl_preflight.errors import VehicleError
from stl_preflight.mission.model import Mission
from stl_preflight.stl.continuous import Trajectory

if TYPE_CHECKING:  # clock.py reads TelemetrySample from here
    from stl_preflight.vehicle.clock import FlightClock

Vec3 = tuple[float, float, float]
ZOH_TOL_M = 1e-4
"""Largest mismatch between stored positions and the velocities' ZOH path, metres."""


# --------------------------------------------------------------------------- frames
@dataclass(frozen=True)
class Frame:
    """Mission frame ↔ vehicle frame (see the module docstring)."""

    origin_enu_m: Vec3 = (0.0, 0.0, 0.0)
    yaw_deg: float = 0.0

    def _rot(self, v: Vec3, sign: float) -> Vec3:
        c, s = math.cos(math.radians(self.yaw_deg)), sign * math.sin(math.radians(self.yaw_deg))
        return (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])

    def to_enu(self, p: Vec3) -> Vec3:
        r = self._rot(p, 1.0)
        o = self.origin_enu_m
        return (r[0] + o[0], r[1] + o[1], r[2] + o[2])

    def from_enu(self, p: Vec3) -> Vec3:
        o = self.origin_enu_m
        return self._rot((p[0] - o[0], p[1] - o[1], p[2] - o[2]), -1.0)

    def vel_to_enu(self, v: Vec3) -> Vec3:
        return self._rot(v, 1.0)

    def vel_from_enu(self, v: Vec3) -> Vec3:
        return self._rot(v, -1.0)

    def to_ned(self, p: Vec3) -> Vec3:
        e = self.to_enu(p)
        return (e[1], e[0], -e[2])

    def from_ned(self, p: Vec3) -> Vec3:
        return self.from_enu((p[1], p[0], -p[2]))

    def vel_to_ned(self, v: Vec3) -> Vec3:
        e = self.vel_to_enu(v)
        return (e[1], e[0], -e[2])

    def vel_from_ned(self, v: Vec3) -> Vec3:
        return self.vel_from_enu((v[1], v[0], -v[2]))


# --------------------------------------------------------------------------- samples
@dataclass(frozen=True)
class TelemetrySample:
    """One telemetry sample, in the mission frame.

    ``host_time_s``: the host's monotonic clock when the sample arrived (freshness);
    ``vehicle_time_s``: the vehicle's clock (what the post-flight check resamples on).
    """

    host_time_s: float
    vehicle_time_s: float
    x: float
    y: float
    z: float
    vx: float = 0.0
    vy: float = 0.0
    vz: float = 0.0
    battery_v: float | None = None
    battery_fraction: float | None = None
    armed: bool = False
    mode: str = ""

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class LinkInfo:
    """What the link reported about the vehicle; ``simulated`` decides the real-vehicle gate."""

    simulated: bool
    evidence: str  # what proved (or failed to prove) it is a simulator
    name: str = ""  # platform / autopilot as reported


@dataclass(frozen=True)
class Preflight:
    """Preflight verdict: battery, estimator, armable, position at the plan's start."""

    ok: bool
    battery_fraction: float | None
    estimator_ok: bool
    armable: bool
    problems: tuple[str, ...] = ()


@dataclass(frozen=True)
class Geofence:
    """The inclusion box uploaded to the vehicle (mission frame) and the altitude band."""

    x: tuple[float, float]
    y: tuple[float, float]
    z: tuple[float, float]

    def contains(self, p: Vec3, margin_m: float = 0.0) -> bool:
        return all(
            lo - margin_m <= v <= hi + margin_m
            for v, (lo, hi) in zip(p, (self.x, self.y, self.z), strict=True)
        )


# --------------------------------------------------------------------------- plan
@dataclass(frozen=True)
class Waypoint:
    t_s: float
    x: float
    y: float
    z: float
    vx: float = 0.0
    vy: float = 0.0
    vz: float = 0.0

    @property
    def pos(self) -> Vec3:
        return (self.x, self.y, self.z)

    @property
    def vel(self) -> Vec3:
        return (self.vx, self.vy, self.vz)


@dataclass(frozen=True)
class FlightPlan:
    """A stored plan as the vehicle layer flies it (mission frame, mission time)."""

    plan_id: str
    mission: Mission
    spec: Mapping[str, Any]
    level: int
    time_step_s: float
    waypoints: tuple[Waypoint, ...]
    verified: bool
    robustness: float | None = None
    meta: Mapping[str, Any] = field(default_factory=dict)

    @classmethod
    def from_record(cls, plan_id: str, record: Mapping[str, Any] | PlanRecord) -> FlightPlan:
        """Build from a ``plan`` record (its fields: :class:`stl_preflight.contracts.PlanRecord`),
        strictly.

        The record is data from disk, not a promise: every number must be a finite JSON
        number (not a string, not a boolean, not NaN), waypoint times must strictly
        increase, ``verified`` must be the JSON ``true`` itself (``"false"`` is not true),
        and the mission is validated again. Anything else is a ``VehicleError``. These checks
        are stricter than ``PlanRecord``'s validation (which coerces ``"0.5"`` and
        ``"false"``), so the raw mapping is read here; a ``PlanRecord`` is read as its dump.
        """
        if isinstance(record, PlanRecord):
            record = record.model_dump()

        def refuse(what: str) -> VehicleError:
            return VehicleError(
                f"plan {plan_id!r} is malformed ({what}); it cannot be flown",
                fix="plan the mission again with plan_mission and use the new plan_id",
                code="bad_plan",
            )

        def number(value: object, what: str) -> float:
            if isinstance(value, str) and value in jsonsafe.TOKENS:  # the store's spelling
                raise refuse(f"{what} is {value}, not a finite number")
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise refuse(f"{what} is {value!r}, not a number")
            if not math.isfinite(value):
                raise refuse(f"{what} is {value!r}, not a finite number")
            return float(value)

        try:
            mission = record["mission"]
            if not isinstance(mission, Mission):
                mission = Mission.model_validate(mission)
            raw_dt = record.get("time_step_s")
            dt = number(raw_dt, "time_step_s") if raw_dt is not None else mission.time_step_s
            alt = mission.vehicle.flight_altitude_m
            raw = record["waypoints"]
            if not isinstance(raw, list | tuple):
                raise refuse(f"waypoints is {type(raw).__name__}, not a list")
            wps = []
            for i, w in enumerate(raw):
                if not isinstance(w, Mapping):
                    raise refuse(f"waypoint {i} is {type(w).__name__}, not an object")

                def field_(key: str, default: float, w: Mapping[str, Any] = w, i: int = i) -> float:
                    value = w.get(key)
                    return default if value is None else number(value, f"waypoint {i} {key}")

                wps.append(
                    Waypoint(
                        t_s=field_("t_s", i * dt),
                        x=number(w.get("x"), f"waypoint {i} x"),
                        y=number(w.get("y"), f"waypoint {i} y"),
                        z=field_("z", alt),
                        vx=field_("vx", 0.0),
                        vy=field_("vy", 0.0),
                        vz=field_("vz", 0.0),
                    )
                )
        except (KeyError, TypeError, ValueError) as exc:
            raise refuse(str(exc)) from exc
        if len(wps) < 2:
            raise VehicleError(
                f"plan {plan_id!r} has {len(wps)} waypoint(s); a flight needs at least 2",
                fix="plan the mission again with plan_mission",
                code="bad_plan",
            )
        for i in range(1, len(wps)):
            if not wps[i].t_s > wps[i - 1].t_s:
                raise refuse(
                    f"waypoint {i} has t_s={wps[i].t_s:g}, not after waypoint {i - 1} "
                    f"(t_s={wps[i - 1].t_s:g}); times must strictly increase"
                )
        verified = record.get("verified", False)
        level = record.get("level", 1)
        if isinstance(level, bool) or not isinstance(level, int):
            raise refuse(f"level is {level!r}, not an integer")
        rho = record.get("robustness")
        if rho in ("Infinity", "-Infinity"):  # a vacuous G or an unmeetable F (jsonsafe)
            rho = float(rho)
        if rho is not None and (
            isinstance(rho, bool) or not isinstance(rho, int | float) or math.isnan(rho)
        ):
            raise refuse(f"robustness is {rho!r}, not a number")
        spec = record.get("spec") or {}
        if not isinstance(spec, Mapping):
            raise refuse(f"spec is {type(spec).__name__}, not an object")
        return cls(
            plan_id=plan_id,
            mission=mission,
            spec=spec,
            level=level,
            time_step_s=dt,
            waypoints=tuple(wps),
            verified=verified is True,
            robustness=None if rho is None else float(rho),
        )

    def path(self) -> Trajectory:
        """The continuous path :meth:`reference` flies, as the monitor's :class:`Trajectory`.

        Double integrator: the cubic Hermite reference through ``(p_k, v_k)`` is the ZOH
        parabola ``p_k + v_k τ + a_k τ²/2`` exactly when ``p_{k+1} − p_k = (v_k + v_{k+1}) h/2``
        (one constant acceleration per segment); single integrator: straight lines at
        ``(p_{k+1} − p_k)/h``, which must be the stored velocity. A record that breaks
        this (ZOH_TOL_M, a tenth of a millimetre) is not a plan of the mission's vehicle,
        and is refused rather than flown on a curve nobody checked.
        """
        wps = self.waypoints
        double = self.mission.vehicle.is_double
        for k in range(len(wps) - 1):
            a, b = wps[k], wps[k + 1]
            h = b.t_s - a.t_s
            for axis, pa, pb, va, vb in zip("xyz", a.pos, b.pos, a.vel, b.vel, strict=True):
                if axis == "z" and "z" not in self.mission.state_vars:
                    continue
                drift = pb - pa - ((va + vb) * h / 2 if double else va * h)
                if abs(drift) > ZOH_TOL_M:
                    raise VehicleError(
                        f"plan {self.plan_id!r}: waypoints {k} and {k + 1} are not a "
                        f"{self.mission.vehicle.model} path ({axis} moves {pb - pa:.6g} m in "
                        f"{h:g} s, the velocities give {pb - pa - drift:.6g} m)",
                        fix="plan the mission again with plan_mission and fly the new plan_id",
                        code="bad_plan",
                    )
        names = self.mission.state_vars
        t0 = wps[0].t_s
        values = {n: [float(getattr(w, n)) for w in wps] for n in names}
        if not double:
            values.update({"v" + n: [float(getattr(w, "v" + n)) for w in wps] for n in names})
        return Trajectory.zoh(
            [w.t_s - t0 for w in wps], values, double=double, step_s=self.mission.time_step_s
        )

    @property
    def duration_s(self) -> float:
        return self.waypoints[-1].t_s - self.waypoints[0].t_s

    @property
    def start(self) -> Vec3:
        return self.waypoints[0].pos

    def reference(self, t_s: float) -> tuple[Vec3, Vec3]:
        """Planned (position, velocity) at mission time ``t_s`` (clamped to the plan)."""
        wps = self.waypoints
        t = t_s + wps[0].t_s
        if t <= wps[0].t_s:
            return wps[0].pos, (0.0, 0.0, 0.0)
        if t >= wps[-1].t_s:
            return wps[-1].pos, (0.0, 0.0, 0.0)
        k = _segment(wps, t)
        a, b = wps[k], wps[k + 1]
        h = b.t_s - a.t_s
        s = (t - a.t_s) / h
        if not self.mission.vehicle.is_double:
            pos = tuple(pa + s * (pb - pa) for pa, pb in zip(a.pos, b.pos, strict=True))
            vel = tuple((pb - pa) / h for pa, pb in zip(a.pos, b.pos, strict=True))
            return _v3(pos), _v3(vel)
        h00, h10, h01, h11 = (
            2 * s**3 - 3 * s**2 + 1,
            s**3 - 2 * s**2 + s,
            -2 * s**3 + 3 * s**2,
            s**3 - s**2,
        )
        d00, d10, d01, d11 = (
            6 * s**2 - 6 * s,
            3 * s**2 - 4 * s + 1,
            -6 * s**2 + 6 * s,
            3 * s**2 - 2 * s,
        )
        pos = tuple(
            h00 * pa + h10 * h * va + h01 * pb + h11 * h * vb
            for pa, va, pb, vb in zip(a.pos, a.vel, b.pos, b.vel, strict=True)
        )
        vel = tuple(
            (d00 * pa + d10 * h * va + d01 * pb + d11 * h * vb) / h
            for pa, va, pb, vb in zip(a.pos, a.vel, b.pos, b.vel, strict=True)
        )
        return _v3(pos), _v3(vel)


def _v3(t: Sequence[float]) -> Vec3:
    return (float(t[0]), float(t[1]), float(t[2]))


def _segment(wps: Sequence[Waypoint], t: float) -> int:
    lo, hi = 0, len(wps) - 2
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if wps[mid].t_s <= t:
            lo = mid
        else:
            hi = mid - 1
    return lo


def geofence_for(mission: Mission) -> Geofence:
    """The inclusion fence: the workspace and the altitude band.

    Altitude band: ``vehicle.altitude_limits_m`` if given, else ``workspace.z`` (3-D),
    else ``[0, flight_altitude_m + 1]``.
    """
    v = mission.vehicle
    if v.altitude_limits_m is not None:
        z = (float(v.altitude_limits_m[0]), float(v.altitude_limits_m[1]))
    elif mission.workspace.z is not None:
        z = (float(mission.workspace.z[0]), float(mission.workspace.z[1]))
    else:
        z = (0.0, v.flight_altitude_m + 1.0)
    return Geofence(x=mission.workspace.x, y=mission.workspace.y, z=z)


# --------------------------------------------------------------------------- protocol
class VehicleBackend(Protocol):
    """A flight backend. Every call returns within its timeout or raises ``VehicleError``."""

    name: str
    time_scale: float  # vehicle seconds per wall second (1 for real vehicles)

    def connect(self, timeout_s: float) -> LinkInfo: ...

    def flight_clock(self) -> FlightClock:
        """The clock the runner watches this vehicle on: ``HostClock`` over a link."""
        ...

    def preflight(
        self, plan: FlightPlan, *, min_battery_fraction: float, start_tolerance_m: float
    ) -> Preflight: ...

    def upload_geofence(self, fence: Geofence) -> str:
        """Upload the fence; returns an event text (what was uploaded, or why not)."""
        ...

    def arm(self) -> None: ...

    def takeoff(self, altitude_m: float, timeout_s: float) -> None:
        """Climb at the current x, y to ``altitude_m``; returns once there (or raises).

        ``timeout_s`` is on the ``flight_clock``."""
        ...

    def start_path(self, plan: FlightPlan) -> float:
        """Begin the timed path; returns the vehicle time of mission time 0."""
        ...

    def path_done(self) -> bool: ...

    def hold(self) -> None: ...

    def land(self) -> None: ...

    def emergency_stop(self) -> None: ...

    def landed(self) -> bool: ...

    def poll(self) -> list[TelemetrySample]:
        """New telemetry samples since the last call (mission frame)."""
        ...

    def close(self) -> None: ...
