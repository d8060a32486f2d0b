"""MAVLink 2 backend on pymavlink (optional extra ``mavlink``): PX4 OFFBOARD, ArduPilot GUIDED.

Connection strings: the allow-listed forms of ``links.py`` (``udpin:0.0.0.0:14540``,
``udpout:host:port``, ``tcp:host:port``, ``/dev/ttyACM0,57600``, ...). The uri is parsed
again here (defence in depth: whoever builds a ``MavlinkBackend`` gets the same check) and
the transport class that matches the parsed kind is opened directly (``mavudp``,
``mavtcp``, ``mavtcpin``, ``mavserial``): ``mavutil.mavlink_connection``, which executes
programs and opens files named by its argument, is never called. Sequence:

1. GCS heartbeat at 1 Hz (also tells a ``udpin`` vehicle where we are); wait for the
   vehicle's HEARTBEAT: ``autopilot`` PX4 → the OFFBOARD flow, ARDUPILOTMEGA → GUIDED.
2. ``MAV_CMD_SET_MESSAGE_INTERVAL``: LOCAL_POSITION_NED 20 Hz, SYS_STATUS 2 Hz (ACK
   checked); ``MAV_CMD_REQUEST_MESSAGE`` GPS_GLOBAL_ORIGIN (for the fence's lat/lon).
3. **Simulated** iff a SIMSTATE (ardupilotmega #164) or SIM_STATE (#108) message arrives
   within ``SIM_PROBE_S`` (we also ask for SIM_STATE with SET_MESSAGE_INTERVAL). These
   messages carry a simulator's ground truth: ArduPilot SITL sends SIMSTATE, simulators
   that bridge into PX4 can send SIM_STATE; a flight controller on real hardware has
   nothing to put in them. No message → real vehicle.
4. Preflight: LOCAL_POSITION_NED flowing (the estimator has a position), SYS_STATUS
   pre-arm check healthy (MAV_SYS_STATUS_PREARM_CHECK), battery_remaining ≥ the minimum,
   position at the plan's start.
5. Geofence: the workspace as a 4-vertex MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION
   polygon through the mission protocol with MAV_MISSION_TYPE_FENCE (MISSION_COUNT →
   MISSION_REQUEST_INT → MISSION_ITEM_INT → MISSION_ACK), lat/lon from the EKF origin on a
   flat earth (R = 6 378 137 m). No origin → not uploaded (an event says so); the altitude
   band is enforced by the host watchdog.
6. PX4: stream SET_POSITION_TARGET_LOCAL_NED (position + velocity feed-forward) at
   ``STREAM_HZ`` for ``PRESTREAM_S`` → arm (COMMAND_LONG 400, retried while
   TEMPORARILY_REJECTED) → DO_SET_MODE OFFBOARD (ACK) with the target at flight altitude.
   ArduPilot: DO_SET_MODE GUIDED → arm → NAV_TAKEOFF → position targets.
7. Hold = stream the current position; land = MAV_CMD_NAV_LAND, re-sent until the
   vehicle disarms on the ground; emergency stop = forced disarm (param2 = 21196).

pymavlink selects MAVLink 2 through the ``MAVLINK20`` environment variable, read when the
dialect loads; this module sets it (``setdefault``) before importing pymavlink.

One module past 500 lines on purpose: it is one backend class over one protocol session
(connect, preflight, arm, offboard stream, land, disarm), the shape of the other backends.
"""

from __future__ import annotations

import contextlib
import math
import os
import queue
import stat
import threading
import time
from collections.abc import Callable
from typing import Any

from stl_preflight.errors import MissingExtraError, VehicleError
from stl_preflight.vehicle.base import (
    FlightPlan,
    Frame,
    Geofence,
    LinkInfo,
    Preflight,
    TelemetrySample,
    Vec3,
)
from stl_preflight.vehicle.clock import FlightClock, HostClock
from stl_preflight.vehicle.links import VehicleLink, parse_vehicle_uri

STREAM_HZ = 10.0  # setpoints per vehicle second (PX4 needs > 2 Hz)
PRESTREAM_S = 1.2  # vehicle seconds of setpoints before OFFBOARD
SIM_PROBE_S = 1.5  # wall seconds to wait for SIMSTATE / SIM_STATE
EARTH_R_M = 6378137.0
PX4_OFFBOARD = 6
AP_GUIDED = 4
FORCE_DISARM = 21196


def _mavutil() -> Any:
    os.environ.setdefault("MAVLINK20", "1")
    try:
        from pymavlink import mavutil
    except ImportError as exc:
        raise MissingExtraError("pymavlink", "mavlink") from exc
    return mavutil


def _open(mu: Any, link: VehicleLink) -> Any:
    """The pymavlink transport of ``link`` (never ``mavlink_connection``'s dispatcher)."""
    ids = {"source_system": 255, "source_component": 190}
    mu.set_dialect("ardupilotmega")
    address = f"{link.host}:{link.port}"
    if link.kind in ("udpin", "udpout", "udpbcast"):
        return mu.mavudp(
            address, input=link.kind == "udpin", broadcast=link.kind == "udpbcast", **ids
        )
    if link.kind == "tcp":
        return mu.mavtcp(address, **ids)
    if link.kind == "tcpin":
        return mu.mavtcpin(address, **ids)
    if link.kind != "serial":
        raise VehicleError(f"unknown MAVLink transport {link.kind!r}", code="bad_uri")
    device = link.connection
    if (
        device.startswith("/dev/")
        and os.path.exists(device)
        and not stat.S_ISCHR(os.stat(device).st_mode)
    ):
        raise VehicleError(
            f"{device} is not a serial device (not a character device)",
            fix="pass the autopilot's serial port, e.g. /dev/ttyACM0,57600",
            code="bad_uri",
        )
    try:
        import serial  # noqa: F401  (pyserial: mavserial imports it inside)
    except ImportError as exc:
        raise MissingExtraError("pyserial", "mavlink") from exc
    return mu.mavserial(device, baud=link.baud or 115200, **ids)


class MavlinkBackend:
    name = "mavlink"

    def __init__(self, uri: str, *, frame: Frame | None = None, time_scale: float = 1.0) -> None:
        self.link = parse_vehicle_uri("mavlink", uri)
        self.uri = uri
        self.frame = frame or Frame()
        self.time_scale = float(time_scale)
        self._mu: Any = None
        self._conn: Any = None
        self._send_lock = threading.Lock()
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._acks: queue.Queue[Any] = queue.Queue()
        self._mission: queue.Queue[Any] = queue.Queue()
        self._samples: list[TelemetrySample] = []
        self._last: TelemetrySample | None = None
        self._hb: Any = None
        self._sys: Any = None
        self._sim_seen = ""
        self._origin: tuple[float, float] | None = None
        self._target_sys, self._target_comp = 1, 1
        self.flavour = ""
        self._setpoint: Callable[[], tuple[Vec3, Vec3]] | None = None
        self._path_end_wall: float | None = None
        self._landing = threading.Event()
        self._alt = 1.0

    # ------------------------------------------------------------------ link
    def flight_clock(self) -> FlightClock:
        return HostClock(self.time_scale)  # over a link: staleness as this host sees it

    def connect(self, timeout_s: float) -> LinkInfo:
        link = parse_vehicle_uri("mavlink", self.uri)  # again, right before the library sees it
        mu = self._mu = _mavutil()
        M = mu.mavlink
        try:
            self._conn = _open(mu, link)
        except (OSError, ValueError) as exc:
            raise VehicleError(
                f"cannot open MAVLink connection {link.connection!r}: {exc}",
                fix="check that the vehicle or simulator is reachable there (e.g. udpin:0.0.0.0:14540 "
                "or tcp:127.0.0.1:5760)",
                code="connect_failed",
            ) from exc
        self._spawn(self._reader, "mav-rx")
        self._spawn(self._gcs_heartbeat, "mav-hb")
        if not self._wait(lambda: self._hb is not None, timeout_s):
            raise VehicleError(
                f"no HEARTBEAT from a vehicle on {self.uri} within {timeout_s:g} s",
                fix="check the connection string and that the autopilot/simulator is running",
                code="connect_failed",
            )
        ap = self._hb.autopilot
        if ap == M.MAV_AUTOPILOT_PX4:
            self.flavour = "px4"
        elif ap == M.MAV_AUTOPILOT_ARDUPILOTMEGA:
            self.flavour = "ardupilot"
        else:
            raise VehicleError(
                f"autopilot type {ap} is neither PX4 nor ArduPilot", code="unsupported_autopilot"
            )
        self._command(
            M.MAV_CMD_SET_MESSAGE_INTERVAL,
            M.MAVLINK_MSG_ID_LOCAL_POSITION_NED,
            1e6 / 20,
            check=True,
        )
        self._command(
            M.MAV_CMD_SET_MESSAGE_INTERVAL, M.MAVLINK_MSG_ID_SYS_STATUS, 1e6 / 2, check=True
        )
        self._command(M.MAV_CMD_SET_MESSAGE_INTERVAL, M.MAVLINK_MSG_ID_SIM_STATE, 1e6, check=False)
        self._command(M.MAV_CMD_REQUEST_MESSAGE, M.MAVLINK_MSG_ID_GPS_GLOBAL_ORIGIN, check=False)
        self._wait(lambda: bool(self._sim_seen), SIM_PROBE_S)
        simulated = bool(self._sim_seen)
        evidence = (
            f"{self._sim_seen} message received"
            if simulated
            else "no SIMSTATE/SIM_STATE message: real autopilot"
        )
        return LinkInfo(
            simulated=simulated,
            evidence=evidence,
            name=f"{self.flavour} (system {self._target_sys})",
        )

    def _spawn(self, fn: Callable[[], None], name: str) -> None:
        th = threading.Thread(target=fn, name=name, daemon=True)
        th.start()
        self._threads.append(th)

    def _wait(self, cond: Callable[[], bool], timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not self._stop.is_set():
            if cond():
                return True
            time.sleep(0.01)
        return cond()

    def _send(self, name: str, *args: Any) -> None:
        # a dead link raises OSError: ignored, the watchdog notices the stale telemetry
        with self._send_lock, contextlib.suppress(OSError):
            getattr(self._conn.mav, name)(*args)

    def _gcs_heartbeat(self) -> None:
        M = self._mu.mavlink
        while not self._stop.is_set():
            self._send(
                "heartbeat_send", M.MAV_TYPE_GCS, M.MAV_AUTOPILOT_INVALID, 0, 0, M.MAV_STATE_ACTIVE
            )
            self._stop.wait(1.0 / max(self.time_scale, 1.0))

    def _reader(self) -> None:
        while not self._stop.is_set():
            try:
                msg = self._conn.recv_match(blocking=True, timeout=0.05)
            except (OSError, ValueError):
                time.sleep(0.05)
                continue
            if msg is not None:
                self._dispatch(msg)

    def _dispatch(self, msg: Any) -> None:
        kind = msg.get_type()
        M = self._mu.mavlink
        if kind == "HEARTBEAT":
            if msg.autopilot != M.MAV_AUTOPILOT_INVALID and msg.type != M.MAV_TYPE_GCS:
                with self._lock:
                    self._hb = msg
                    self._target_sys, self._target_comp = (
                        msg.get_srcSystem(),
                        msg.get_srcComponent(),
                    )
        elif kind == "LOCAL_POSITION_NED":
            p = self.frame.from_ned((msg.x, msg.y, msg.z))
            v = self.frame.vel_from_ned((msg.vx, msg.vy, msg.vz))
            with self._lock:
                sys_, hb = self._sys, self._hb
                pct = (
                    None
                    if sys_ is None or sys_.battery_remaining < 0
                    else sys_.battery_remaining / 100.0
                )
                s = TelemetrySample(
                    host_time_s=time.monotonic(),
                    vehicle_time_s=msg.time_boot_ms / 1000.0,
                    x=p[0],
                    y=p[1],
                    z=p[2],
                    vx=v[0],
                    vy=v[1],
                    vz=v[2],
                    battery_v=None if sys_ is None else sys_.voltage_battery / 1000.0,
                    battery_fraction=pct,
                    armed=bool(hb and hb.base_mode & M.MAV_MODE_FLAG_SAFETY_ARMED),
                    mode="" if hb is None else self._mu.mode_string_v10(hb),
                )
                self._samples.append(s)
                self._last = s
        elif kind == "SYS_STATUS":
            with self._lock:
                self._sys = msg
        elif kind == "COMMAND_ACK":
            self._acks.put(msg)
        elif kind in ("MISSION_REQUEST_INT", "MISSION_REQUEST", "MISSION_ACK"):
            self._mission.put(msg)
        elif kind in ("SIMSTATE", "SIM_STATE"):
            self._sim_seen = kind
        elif kind == "GPS_GLOBAL_ORIGIN" or (kind == "HOME_POSITION" and self._origin is None):
            self._origin = (msg.latitude / 1e7, msg.longitude / 1e7)

    def _command(
        self, cmd: int, *params: float, check: bool = True, timeout_s: float = 1.0, retries: int = 3
    ) -> int:
        """COMMAND_LONG and its COMMAND_ACK; ``check``: raise unless ACCEPTED."""
        M = self._mu.mavlink
        p = list(params) + [0.0] * (7 - len(params))
        result = -1
        for attempt in range(retries):
            self._send("command_long_send", self._target_sys, self._target_comp, cmd, attempt, *p)
            deadline = time.monotonic() + timeout_s
            while time.monotonic() < deadline:
                try:
                    ack = self._acks.get(timeout=max(deadline - time.monotonic(), 0.001))
                except queue.Empty:
                    break
                if ack.command == cmd:
                    result = ack.result
                    break
            if result != -1:
                break
        if check and result != M.MAV_RESULT_ACCEPTED:
            name = M.enums["MAV_CMD"][cmd].name if cmd in M.enums["MAV_CMD"] else str(cmd)
            why = "no COMMAND_ACK" if result == -1 else M.enums["MAV_RESULT"][result].name
            raise VehicleError(f"the vehicle did not accept {name}: {why}", code="command_rejected")
        return int(result)

    # ------------------------------------------------------------------ preflight
    def preflight(
        self, plan: FlightPlan, *, min_battery_fraction: float, start_tolerance_m: float
    ) -> Preflight:
        M = self._mu.mavlink
        estimator = self._wait(
            lambda: self._last is not None and time.monotonic() - self._last.host_time_s < 1.0, 10.0
        )
        prearm = M.MAV_SYS_STATUS_PREARM_CHECK

        def armable() -> bool:
            s = self._sys
            return s is not None and (
                not s.onboard_control_sensors_present & prearm
                or bool(s.onboard_control_sensors_health & prearm)
            )

        can_arm = self._wait(armable, 10.0)
        problems = []
        if not estimator:
            problems.append(
                "no LOCAL_POSITION_NED: the autopilot's estimator has no position (EKF not ready)"
            )
        if not can_arm:
            problems.append("SYS_STATUS reports the pre-arm checks failing")
        sys_ = self._sys
        frac = (
            None if sys_ is None or sys_.battery_remaining < 0 else sys_.battery_remaining / 100.0
        )
        if frac is None or frac < min_battery_fraction:
            problems.append(
                f"battery {'unknown' if frac is None else f'{frac:.0%}'} is below {min_battery_fraction:.0%}"
            )
        last = self._last
        if last is not None:
            d = math.hypot(last.x - plan.start[0], last.y - plan.start[1])
            if d > start_tolerance_m:
                problems.append(
                    f"the vehicle is at ({last.x:.2f}, {last.y:.2f}) in the mission frame, {d:.2f} m "
                    f"from the plan's start ({plan.start[0]:.2f}, {plan.start[1]:.2f})"
                )
        return Preflight(
            ok=not problems,
            battery_fraction=frac,
            estimator_ok=estimator,
            armable=can_arm,
            problems=tuple(problems),
        )

    def upload_geofence(self, fence: Geofence) -> str:
        M = self._mu.mavlink
        self._wait(lambda: self._origin is not None, 1.0)
        if self._origin is None:
            return "geofence not uploaded: the vehicle reported no GPS_GLOBAL_ORIGIN; the host watchdog enforces it"
        lat0, lon0 = self._origin
        corners = [
            (fence.x[0], fence.y[0]),
            (fence.x[1], fence.y[0]),
            (fence.x[1], fence.y[1]),
            (fence.x[0], fence.y[1]),
        ]
        latlon = []
        for x, y in corners:
            n, e, _ = self.frame.to_ned((x, y, 0.0))
            latlon.append(
                (
                    lat0 + math.degrees(n / EARTH_R_M),
                    lon0 + math.degrees(e / (EARTH_R_M * math.cos(math.radians(lat0)))),
                )
            )
        fence_type = M.MAV_MISSION_TYPE_FENCE
        while not self._mission.empty():
            self._mission.get_nowait()
        self._send(
            "mission_count_send", self._target_sys, self._target_comp, len(latlon), fence_type
        )
        deadline = time.monotonic() + 5.0
        while time.monotonic() < deadline:
            try:
                msg = self._mission.get(timeout=0.5)
            except queue.Empty:
                continue
            if msg.get_type() == "MISSION_ACK":
                if msg.type != M.MAV_MISSION_ACCEPTED:
                    raise VehicleError(
                        f"the vehicle rejected the geofence: {M.enums['MAV_MISSION_RESULT'][msg.type].name}",
                        code="fence_rejected",
                    )
                return (
                    f"geofence uploaded: inclusion polygon of the workspace ({len(latlon)} vertices, "
                    f"mission type FENCE); altitude band {list(fence.z)} m enforced by the host watchdog"
                )
            lat, lon = latlon[msg.seq]
            self._send(
                "mission_item_int_send",
                self._target_sys,
                self._target_comp,
                msg.seq,
                M.MAV_FRAME_GLOBAL,
                M.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION,
                0,
                0,
                len(latlon),
                0,
                0,
                0,
                int(lat * 1e7),
                int(lon * 1e7),
                0.0,
                fence_type,
            )
        raise VehicleError("geofence upload timed out (no MISSION_ACK)", code="fence_timeout")

    # ------------------------------------------------------------------ flight
    def _set_mode(self, custom: int) -> None:
        M = self._mu.mavlink
        self._command(M.MAV_CMD_DO_SET_MODE, M.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, custom, 0)

    def _streamer(self) -> None:
        M = self._mu.mavlink
        mask = (
            M.POSITION_TARGET_TYPEMASK_AX_IGNORE
            | M.POSITION_TARGET_TYPEMASK_AY_IGNORE
            | M.POSITION_TARGET_TYPEMASK_AZ_IGNORE
            | M.POSITION_TARGET_TYPEMASK_YAW_IGNORE
            | M.POSITION_TARGET_TYPEMASK_YAW_RATE_IGNORE
        )
        period = 1.0 / STREAM_HZ / self.time_scale
        while not self._stop.wait(period):
            fn = self._setpoint
            if fn is None:
                continue
            pos, vel = fn()
            n, e, d = self.frame.to_ned(pos)
            vn, ve, vd = self.frame.vel_to_ned(vel)
            self._send(
                "set_position_target_local_ned_send",
                0,
                self._target_sys,
                self._target_comp,
                M.MAV_FRAME_LOCAL_NED,
                mask,
                n,
                e,
                d,
                vn,
                ve,
                vd,
                0,
                0,
                0,
                0,
                0,
            )

    def _here(self, z: float | None = None) -> Vec3:
        last = self._last
        if last is None:
            raise VehicleError("no position telemetry", code="no_telemetry")
        return (last.x, last.y, last.z if z is None else z)

    def arm(self) -> None:
        M = self._mu.mavlink
        if self.flavour == "px4":
            ground = self._here()
            self._setpoint = lambda: (ground, (0.0, 0.0, 0.0))
            self._spawn(self._streamer, "mav-setpoints")
            time.sleep(PRESTREAM_S / self.time_scale)
        else:
            self._set_mode(AP_GUIDED)
        deadline = time.monotonic() + 10.0
        while True:
            result = self._command(M.MAV_CMD_COMPONENT_ARM_DISARM, 1, check=False)
            if result == M.MAV_RESULT_ACCEPTED:
                return
            if result != M.MAV_RESULT_TEMPORARILY_REJECTED or time.monotonic() > deadline:
                why = "no ACK" if result < 0 else M.enums["MAV_RESULT"][result].name
                raise VehicleError(
                    f"the vehicle refused to arm: {why}",
                    fix="check the pre-arm messages of the autopilot",
                    code="arm_refused",
                )
            time.sleep(0.2)

    def takeoff(self, altitude_m: float, timeout_s: float) -> None:
        M = self._mu.mavlink
        self._alt = altitude_m
        above = self._here(altitude_m)
        self._setpoint = lambda: (above, (0.0, 0.0, 0.0))
        if self.flavour == "px4":
            self._set_mode(PX4_OFFBOARD)
        else:
            self._command(
                M.MAV_CMD_NAV_TAKEOFF,
                0,
                0,
                0,
                0,
                0,
                0,
                self.frame.to_enu((0.0, 0.0, altitude_m))[2],
            )
            self._spawn(self._streamer, "mav-setpoints")
        if not self._wait(
            lambda: self._last is not None and abs(self._last.z - altitude_m) < 0.1, timeout_s
        ):
            raise VehicleError(
                f"takeoff to {altitude_m} m not confirmed by telemetry", code="takeoff_timeout"
            )

    def start_path(self, plan: FlightPlan) -> float:
        last = self._last
        wall0 = time.monotonic()
        t0 = (
            0.0
            if last is None
            else last.vehicle_time_s + (wall0 - last.host_time_s) * self.time_scale
        )
        self._path_end_wall = wall0 + plan.duration_s / self.time_scale
        self._setpoint = lambda: plan.reference((time.monotonic() - wall0) * self.time_scale)
        return t0

    def path_done(self) -> bool:
        return self._path_end_wall is not None and time.monotonic() >= self._path_end_wall

    def hold(self) -> None:
        if self._last is not None:
            here = self._here()
            self._setpoint = lambda: (here, (0.0, 0.0, 0.0))

    def land(self) -> None:
        self.hold()
        self._path_end_wall = time.monotonic()
        if self._landing.is_set():
            return
        self._landing.set()
        M = self._mu.mavlink

        def run() -> None:
            while not self._stop.is_set() and not self.landed():
                self._command(M.MAV_CMD_NAV_LAND, check=False, timeout_s=0.3, retries=1)
                self._stop.wait(0.5)

        self._spawn(run, "mav-land")

    def emergency_stop(self) -> None:
        M = self._mu.mavlink
        self._command(M.MAV_CMD_COMPONENT_ARM_DISARM, 0, FORCE_DISARM, check=False, retries=2)

    def landed(self) -> bool:
        last = self._last
        hb = self._hb
        if last is None or hb is None or time.monotonic() - last.host_time_s > 1.0:
            return False
        armed = bool(hb.base_mode & self._mu.mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
        return last.z < 0.1 and not armed

    def poll(self) -> list[TelemetrySample]:
        with self._lock:
            out, self._samples = self._samples, []
        return out

    def close(self) -> None:
        self._stop.set()
        for th in self._threads:
            th.join(timeout=2.0)
        if self._conn is not None:
            self._conn.close()
