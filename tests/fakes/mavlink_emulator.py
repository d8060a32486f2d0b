"""A MAVLink 2 vehicle over UDP on 127.0.0.1 (pymavlink on this side too), PX4 or ArduPilot.

The client connects with ``udpout:127.0.0.1:<port>`` (``uri``); the emulator answers the
address its first packet came from. Both flavours:

* HEARTBEAT 1 Hz (autopilot PX4 / ARDUPILOTMEGA, quadrotor, armed flag, custom mode);
* SYS_STATUS and LOCAL_POSITION_NED at the rates asked with MAV_CMD_SET_MESSAGE_INTERVAL
  (LOCAL_POSITION_NED only once the EKF is ready: ``ekf_ready_s`` of vehicle time after
  boot; until then SYS_STATUS reports the pre-arm check unhealthy and arming is NACKed
  with MAV_RESULT_TEMPORARILY_REJECTED);
* COMMAND_LONG with COMMAND_ACK: SET_MESSAGE_INTERVAL, REQUEST_MESSAGE (GPS_GLOBAL_ORIGIN),
  COMPONENT_ARM_DISARM, DO_SET_MODE, NAV_TAKEOFF (ArduPilot GUIDED), NAV_LAND;
* the fence mission protocol: MISSION_COUNT → MISSION_REQUEST_INT × n → MISSION_ITEM_INT →
  MISSION_ACK (MAV_MISSION_TYPE_FENCE, polygon inclusion vertices kept in ``fence``);
* SIMSTATE (1 Hz) when ``simulated``: that is how the backend knows it is a simulator.

PX4 rules: OFFBOARD is DENIED unless SET_POSITION_TARGET_LOCAL_NED arrived at > 2 Hz over
the last second; in OFFBOARD a gap of more than 0.5 s in the stream → failsafe AUTO.LAND.
ArduPilot rules: NAV_TAKEOFF only in GUIDED and armed; position targets only in GUIDED.
Landing ends with an automatic disarm. A point mass tracks the target (ω = 3 rad/s,
speed ≤ 3 m/s). The vehicle clock runs ``time_scale`` times the wall clock.
``drop_link(s)`` silences both directions for ``s`` wall seconds. ``close()`` stops it.
"""

from __future__ import annotations

import os
import threading
import time

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil

PX4_OFFBOARD, PX4_AUTO, PX4_SUB_LOITER, PX4_SUB_LAND, PX4_SUB_TAKEOFF = 6, 4, 3, 6, 2
PX4_POSCTL = 3
AP_STABILIZE, AP_GUIDED, AP_LOITER, AP_LAND = 0, 4, 5, 9
ORIGIN = (47.397742, 8.545594, 488.0)


class MavlinkEmulator:
    def __init__(
        self,
        *,
        flavour: str = "px4",
        start_ned: tuple[float, float] = (0.0, 0.0),
        time_scale: float = 1.0,
        simulated: bool = True,
        ekf_ready_s: float = 1.0,
        battery_pct: int = 90,
    ) -> None:
        self.flavour = flavour
        self.time_scale = time_scale
        self.simulated = simulated
        self.ekf_ready_s = ekf_ready_s
        self.battery_pct = battery_pct
        self.m = mavutil.mavlink_connection(
            "udpin:127.0.0.1:0", source_system=1, source_component=1, dialect="ardupilotmega"
        )
        self.port = self.m.port.getsockname()[1]
        self.mav = self.m.mav
        self.lock = threading.Lock()
        self.stop_event = threading.Event()
        self.t = 0.0
        self.p = [start_ned[0], start_ned[1], 0.0]  # NED
        self.v = [0.0, 0.0, 0.0]
        self.target = list(self.p)
        self.target_v = [0.0, 0.0, 0.0]
        self.armed = False
        self.ever_armed = False
        self.arm_attempts: list[int] = []  # MAV_RESULT of each arming attempt
        self.mode = PX4_POSCTL if flavour == "px4" else AP_STABILIZE
        self.sub_mode = 0
        self.flying = False
        self.landing = False
        self.setpoint_times: list[float] = []
        self.events: list[str] = []
        self.intervals = {0: 1.0}  # msg id -> period (vehicle s); heartbeat always
        self.next_send: dict[int, float] = {}
        self.fence: list[tuple[float, float]] = []
        self._fence_count = 0
        self.drop_until = 0.0
        self._thread = threading.Thread(target=self._loop, name="mavlink-emu", daemon=True)
        self._thread.start()

    @property
    def uri(self) -> str:
        return f"udpout:127.0.0.1:{self.port}"

    def drop_link(self, wall_s: float) -> None:
        self.drop_until = time.monotonic() + wall_s

    def close(self) -> None:
        self.stop_event.set()
        self._thread.join(timeout=2.0)
        self.m.close()

    @property
    def in_offboard(self) -> bool:
        return self.flavour == "px4" and self.mode == PX4_OFFBOARD

    # ------------------------------------------------------------------ loop
    def _loop(self) -> None:
        dt = 0.01
        wall0 = time.monotonic()
        while not self.stop_event.is_set():
            dropped = time.monotonic() < self.drop_until
            for _ in range(50):
                msg = self.m.recv_match(blocking=False)
                if msg is None:
                    break
                if not dropped:
                    with self.lock:
                        self._handle(msg)
            with self.lock:
                for _ in range(2):
                    self._step(dt)
                if not dropped:
                    self._stream()
            lag = self.t / self.time_scale - (time.monotonic() - wall0)
            time.sleep(min(max(lag, 0.0005), 0.02))

    def _send(self, fn_name: str, *args: object) -> None:
        if self.m.clients:
            getattr(self.mav, fn_name)(*args)

    def _ack(self, cmd: int, result: int) -> None:
        self._send("command_ack_send", cmd, result)

    # ------------------------------------------------------------------ messages
    def _handle(self, msg: object) -> None:
        kind = msg.get_type()  # type: ignore[attr-defined]
        M = mavutil.mavlink
        if kind == "COMMAND_LONG":
            self._command(msg)
        elif kind == "SET_POSITION_TARGET_LOCAL_NED":
            self.setpoint_times.append(self.t)
            self.setpoint_times = [t for t in self.setpoint_times if self.t - t <= 1.0]
            accepted = (
                self.in_offboard
                or self.flavour == "px4"
                or (self.mode == AP_GUIDED and self.flying)
            )
            if accepted and not self.landing:
                self.target = [msg.x, msg.y, msg.z]  # type: ignore[attr-defined]
                mask = msg.type_mask  # type: ignore[attr-defined]
                vel_ignored = mask & (M.POSITION_TARGET_TYPEMASK_VX_IGNORE)
                self.target_v = [0.0, 0.0, 0.0] if vel_ignored else [msg.vx, msg.vy, msg.vz]  # type: ignore[attr-defined]
        elif kind == "MISSION_COUNT" and msg.mission_type == M.MAV_MISSION_TYPE_FENCE:  # type: ignore[attr-defined]
            self._fence_count = msg.count  # type: ignore[attr-defined]
            self.fence = []
            self._send("mission_request_int_send", 255, 0, 0, M.MAV_MISSION_TYPE_FENCE)
        elif kind == "MISSION_ITEM_INT" and msg.mission_type == M.MAV_MISSION_TYPE_FENCE:  # type: ignore[attr-defined]
            if (
                msg.seq == len(self.fence)
                and msg.command == M.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION
            ):  # type: ignore[attr-defined]
                self.fence.append((msg.x / 1e7, msg.y / 1e7))  # type: ignore[attr-defined]
            if len(self.fence) < self._fence_count:
                self._send(
                    "mission_request_int_send", 255, 0, len(self.fence), M.MAV_MISSION_TYPE_FENCE
                )
            else:
                self._send(
                    "mission_ack_send", 255, 0, M.MAV_MISSION_ACCEPTED, M.MAV_MISSION_TYPE_FENCE
                )
                self.events.append(f"fence {len(self.fence)} vertices")

    def _command(self, msg: object) -> None:
        M = mavutil.mavlink
        cmd = msg.command  # type: ignore[attr-defined]
        p = [getattr(msg, f"param{i}") for i in range(1, 8)]
        if cmd == M.MAV_CMD_SET_MESSAGE_INTERVAL:
            mid, us = int(p[0]), p[1]
            if mid == M.MAVLINK_MSG_ID_SIM_STATE or (
                mid == M.MAVLINK_MSG_ID_SIMSTATE and not self.simulated
            ):
                self._ack(cmd, M.MAV_RESULT_UNSUPPORTED)
                return
            if us < 0:
                self.intervals.pop(mid, None)
            else:
                self.intervals[mid] = us / 1e6 if us > 0 else 0.1
            self._ack(cmd, M.MAV_RESULT_ACCEPTED)
        elif cmd == M.MAV_CMD_REQUEST_MESSAGE:
            if int(p[0]) == M.MAVLINK_MSG_ID_GPS_GLOBAL_ORIGIN:
                self._ack(cmd, M.MAV_RESULT_ACCEPTED)
                self._send(
                    "gps_global_origin_send",
                    int(ORIGIN[0] * 1e7),
                    int(ORIGIN[1] * 1e7),
                    int(ORIGIN[2] * 1000),
                )
            else:
                self._ack(cmd, M.MAV_RESULT_UNSUPPORTED)
        elif cmd == M.MAV_CMD_COMPONENT_ARM_DISARM:
            if p[0] == 1:
                if not self._ekf_ready() or self.battery_pct < 20:
                    result = M.MAV_RESULT_TEMPORARILY_REJECTED
                elif self.flavour == "ardupilot" and self.mode not in (
                    AP_GUIDED,
                    AP_LOITER,
                    AP_STABILIZE,
                ):
                    result = M.MAV_RESULT_DENIED
                else:
                    self.armed = self.ever_armed = True
                    result = M.MAV_RESULT_ACCEPTED
                self.arm_attempts.append(result)
                self._ack(cmd, result)
            else:
                if self.flying and p[1] != 21196:
                    self._ack(cmd, M.MAV_RESULT_DENIED)
                    return
                self.armed = self.flying = False
                self.p[2] = 0.0
                self._ack(cmd, M.MAV_RESULT_ACCEPTED)
        elif cmd == M.MAV_CMD_DO_SET_MODE:
            self._set_mode(int(p[1]), int(p[2]), cmd)
        elif cmd == M.MAV_CMD_NAV_TAKEOFF:
            if self.flavour == "ardupilot" and self.mode == AP_GUIDED and self.armed:
                self.flying = True
                self.target = [self.p[0], self.p[1], -abs(p[6])]
                self.target_v = [0.0, 0.0, 0.0]
                self._ack(cmd, M.MAV_RESULT_ACCEPTED)
            else:
                self._ack(cmd, M.MAV_RESULT_DENIED)
        elif cmd == M.MAV_CMD_NAV_LAND:
            self._land("commanded")
            self._ack(cmd, M.MAV_RESULT_ACCEPTED)
        else:
            self._ack(cmd, M.MAV_RESULT_UNSUPPORTED)

    def _set_mode(self, main: int, sub: int, cmd: int) -> None:
        M = mavutil.mavlink
        if self.flavour == "px4":
            if main == PX4_OFFBOARD:
                rate_ok = len([t for t in self.setpoint_times if self.t - t <= 1.0]) > 2
                if not rate_ok:
                    self.events.append("OFFBOARD rejected: no setpoint stream")
                    self._ack(cmd, M.MAV_RESULT_DENIED)
                    return
                self.mode, self.sub_mode = PX4_OFFBOARD, 0
                if self.armed:
                    self.flying = True
            elif main == PX4_AUTO and sub == PX4_SUB_LAND:
                self._land("AUTO.LAND")
            else:
                self.mode, self.sub_mode = main, sub
        else:
            if main == AP_LAND:
                self._land("LAND mode")
            else:
                self.mode = main
        self._ack(cmd, M.MAV_RESULT_ACCEPTED)

    def _land(self, why: str) -> None:
        if not self.landing:
            self.events.append(f"land: {why}")
        self.landing = True
        if self.flavour == "px4":
            self.mode, self.sub_mode = PX4_AUTO, PX4_SUB_LAND
        else:
            self.mode = AP_LAND

    def _ekf_ready(self) -> bool:
        return self.t >= self.ekf_ready_s

    # ------------------------------------------------------------------ physics and streams
    def _step(self, dt: float) -> None:
        if (
            self.in_offboard
            and self.flying
            and not self.landing
            and self.setpoint_times
            and self.t - self.setpoint_times[-1] > 0.5
        ):
            self._land("failsafe: offboard setpoint stream lost > 0.5 s")
        if self.in_offboard and self.armed and not self.flying and not self.landing:
            self.flying = True
        if self.flying:
            if self.landing:
                tgt, tv = [self.p[0], self.p[1], 0.0], [0.0, 0.0, 0.7]
            else:
                tgt, tv = self.target, self.target_v
            w = 3.0
            for i in range(3):
                a = w * w * (tgt[i] - self.p[i]) + 2 * w * (tv[i] - self.v[i])
                self.v[i] = max(-3.0, min(3.0, self.v[i] + a * dt))
                self.p[i] += self.v[i] * dt
            if self.landing:
                self.v[2] = min(self.v[2], 0.7)
            if self.p[2] > 0.0:  # NED: below ground
                self.p[2] = 0.0
                if self.landing or self.target[2] >= 0.0:
                    self.flying = self.armed = self.landing = False
                    self.v = [0.0, 0.0, 0.0]
                    self.events.append("landed, disarmed")
        self.t += dt

    def _stream(self) -> None:
        M = mavutil.mavlink
        for mid, period in list(self.intervals.items()):
            if self.t < self.next_send.get(mid, 0.0):
                continue
            self.next_send[mid] = self.t + period
            if mid == 0:
                self._heartbeat()
            elif mid == M.MAVLINK_MSG_ID_LOCAL_POSITION_NED and self._ekf_ready():
                self._send("local_position_ned_send", int(self.t * 1000), *self.p, *self.v)
            elif mid == M.MAVLINK_MSG_ID_SYS_STATUS:
                prearm = M.MAV_SYS_STATUS_PREARM_CHECK
                health = prearm if self._ekf_ready() else 0
                self._send(
                    "sys_status_send",
                    prearm,
                    prearm,
                    health,
                    100,
                    16000,
                    1000,
                    self.battery_pct,
                    0,
                    0,
                    0,
                    0,
                    0,
                    0,
                )
        if self.simulated and self.t >= self.next_send.get(-1, 0.0):
            self.next_send[-1] = self.t + 1.0
            self._send(
                "simstate_send",
                0,
                0,
                0,
                0,
                0,
                0,
                0,
                0,
                0,
                int(ORIGIN[0] * 1e7),
                int(ORIGIN[1] * 1e7),
            )

    def _heartbeat(self) -> None:
        M = mavutil.mavlink
        base = M.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | (
            M.MAV_MODE_FLAG_SAFETY_ARMED if self.armed else 0
        )
        if self.flavour == "px4":
            custom, autopilot = (self.mode << 16) | (self.sub_mode << 24), M.MAV_AUTOPILOT_PX4
        else:
            custom, autopilot = self.mode, M.MAV_AUTOPILOT_ARDUPILOTMEGA
        state = M.MAV_STATE_ACTIVE if self.flying else M.MAV_STATE_STANDBY
        self._send("heartbeat_send", M.MAV_TYPE_QUADROTOR, autopilot, base, custom, state)
