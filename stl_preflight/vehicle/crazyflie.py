"""Crazyflie backend on cflib (``radio://…``, ``udp://…``, ``usb://N``; optional extra ``crazyflie``).

The uri is parsed and allow-listed by ``links.parse_vehicle_uri`` when the backend is built
and again right before ``open_link`` (defence in depth); cflib only ever receives the
normalised string built from the parsed parts.

Sequence: open the link (TOCs and parameter values downloaded) → stop cflib's latency
pinger (a non-daemon thread that would also take part in the UDP deadlock below) → log
blocks ``stateEstimate.{x,y,z,vx,vy,vz}`` (50 ms) and ``pm.vbat``, ``kalman.varP{X,Y,Z}``,
``supervisor.info`` (100 ms) → preflight: ``kalman.resetEstimation`` 1 then 0, wait until
``max(varPX, varPY, varPZ) < 1e-3`` for 10 consecutive samples, battery state of charge
``(vbat − 3.0 V) / 1.2 V``, supervisor "can be armed", position at the plan's start →
``supervisor.send_arming_request(True)`` (confirmed by the ``is armed`` bit) → high-level
commander ``takeoff`` → one ``go_to(x, y, z, 0, Δt, linear=True)`` per plan segment at the
plan's timing (linear: the piecewise-constant velocity the plan assumed, never faster than
a segment's mean speed; the waypoint is reached exactly at its time) → ``land``, re-sent
every 0.5 s until the ``is flying`` bit clears (a dropped radio packet must not leave it
in the air).

Motion capture: pass ``extpos`` (a callable returning the vehicle's position in its ENU
frame, or None) and it is streamed with ``cf.extpos.send_extpos`` at 50 Hz.

**Deadlock guard.** cflib 0.1.34 can deadlock when a UDP peer's port closes during a send
(the send lock is held while the error callback closes the link and joins threads that
wait for that lock). So every cflib call runs on one daemon worker thread with a timeout
(``_Worker.call``): a wedged library makes our call raise ``VehicleError`` instead of
hanging the flight, the flight watchdog (telemetry freshness on the host clock) lands or
reports, and interpreter exit is never blocked.

**Simulated.** The link proves it is a simulator when the parameter TOC holds the
read-only ``sim.simulated`` (uint8) and it reads 1 — the convention of
``tests/fakes/crtp_emulator.py``; real firmware has no ``sim`` group, so a real Crazyflie
always counts as real.
"""

from __future__ import annotations

import contextlib
import functools
import itertools
import queue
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
from stl_preflight.vehicle.links import parse_vehicle_uri

VAR_CONVERGED = 1e-3
BIT_CAN_BE_ARMED, BIT_IS_ARMED, BIT_IS_FLYING = 0, 1, 4
TAKEOFF_MPS = 0.4
LAND_MPS = 0.3


def _cflib() -> Any:
    try:
        import cflib.crtp
        from cflib.crazyflie import Crazyflie
        from cflib.crazyflie.log import LogConfig
    except ImportError as exc:
        raise MissingExtraError("cflib", "crazyflie") from exc
    return cflib.crtp, Crazyflie, LogConfig


class _Worker:
    """One daemon thread that runs library calls; ``call`` waits at most ``timeout_s``."""

    def __init__(self, name: str) -> None:
        self._q: queue.Queue[tuple[Callable[[], Any], dict[str, Any], threading.Event] | None] = (
            queue.Queue()
        )
        self._thread = threading.Thread(target=self._loop, name=name, daemon=True)
        self._thread.start()

    def _loop(self) -> None:
        while True:
            item = self._q.get()
            if item is None:
                return
            fn, box, done = item
            try:
                box["value"] = fn()
            except Exception as exc:  # handed to the caller, which raises it on its own thread
                box["error"] = exc
            done.set()

    def call(self, fn: Callable[[], Any], timeout_s: float, what: str) -> Any:
        box: dict[str, Any] = {}
        done = threading.Event()
        self._q.put((fn, box, done))
        if not done.wait(timeout_s):
            raise VehicleError(
                f"cflib did not finish {what} within {timeout_s:g} s (link wedged?)",
                code="link_timeout",
            )
        if "error" in box:
            raise VehicleError(
                f"cflib failed during {what}: {box['error']}", code="link_error"
            ) from box["error"]
        return box.get("value")

    def stop(self) -> None:
        self._q.put(None)


class CrazyflieBackend:
    name = "crazyflie"

    def __init__(
        self,
        uri: str,
        *,
        frame: Frame | None = None,
        time_scale: float = 1.0,
        extpos: Callable[[], Vec3 | None] | None = None,
    ) -> None:
        self.link = parse_vehicle_uri("crazyflie", uri)
        self.uri = uri
        self.frame = frame or Frame()
        self.time_scale = float(time_scale)
        self.extpos = extpos
        self._worker = _Worker("cflib-calls")
        self._cf: Any = None
        self._lock = threading.Lock()
        self._samples: list[TelemetrySample] = []
        self._last: TelemetrySample | None = None
        self._health: dict[str, float] = {}
        self._var_ok = 0
        self._ts_base = 0.0
        self._ts_prev = -1
        self._stop = threading.Event()
        self._path_thread: threading.Thread | None = None
        self._path_end_wall: float | None = None
        self._cancel_path = threading.Event()
        self._landing = threading.Event()
        self._aux: list[threading.Thread] = []
        self._alt = 0.0

    # ------------------------------------------------------------------ link
    def flight_clock(self) -> FlightClock:
        return HostClock(self.time_scale)  # over a link: staleness as this host sees it

    def connect(self, timeout_s: float) -> LinkInfo:
        connection = parse_vehicle_uri("crazyflie", self.uri).connection  # again, before cflib
        crtp, crazyflie_cls, log_config = _cflib()
        self._worker.call(lambda: crtp.init_drivers(), 5.0, "driver init")
        connected, failed = threading.Event(), threading.Event()
        reason: list[str] = []
        cf = crazyflie_cls(rw_cache=None)
        cf.fully_connected.add_callback(lambda uri: connected.set())

        def on_failed(uri: str, msg: object) -> None:
            reason.append(str(msg))
            failed.set()

        cf.connection_failed.add_callback(on_failed)
        cf.connection_lost.add_callback(lambda uri, msg: reason.append(f"connection lost: {msg}"))
        self._cf = cf
        self._worker.call(lambda: cf.open_link(connection), 5.0, "open_link")
        deadline = time.monotonic() + timeout_s
        while not (connected.is_set() or failed.is_set()) and time.monotonic() < deadline:
            time.sleep(0.01)
        if not connected.is_set():
            why = reason[-1] if reason else f"no answer within {timeout_s:g} s"
            raise VehicleError(
                f"could not connect to the Crazyflie at {self.uri}: {why}",
                fix="check the URI (radio://0/80/2M/E7E7E7E7E7, udp://host:port), the radio, and that "
                "the vehicle is on",
                code="connect_failed",
            )
        self._worker.call(lambda: cf.link_statistics.stop(), 3.0, "stopping the latency pinger")
        self._start_logs(log_config)
        toc = cf.param.toc.toc
        if "sim" in toc and "simulated" in toc["sim"]:
            value = cf.param.values.get("sim", {}).get("simulated")
            simulated = str(value) == "1"
            evidence = f"param sim.simulated = {value}"
        else:
            simulated, evidence = False, "no sim.simulated param: real Crazyflie firmware"
        if self.extpos is not None:
            self._spawn(self._extpos_loop, "cf-extpos")
        return LinkInfo(
            simulated=simulated,
            evidence=evidence,
            name=f"Crazyflie (CRTP protocol {cf.platform.get_protocol_version()})",
        )

    def _start_logs(self, log_config: Any) -> None:
        state = log_config(name="state", period_in_ms=50)
        for v in ("x", "y", "z", "vx", "vy", "vz"):
            state.add_variable(f"stateEstimate.{v}", "float")
        health = log_config(name="health", period_in_ms=100)
        for v in ("pm.vbat", "kalman.varPX", "kalman.varPY", "kalman.varPZ"):
            health.add_variable(v, "float")
        health.add_variable("supervisor.info", "uint16_t")
        state.data_received_cb.add_callback(self._on_state)
        health.data_received_cb.add_callback(self._on_health)

        def start() -> None:
            for conf in (state, health):
                self._cf.log.add_config(conf)
                conf.start()

        self._worker.call(start, 5.0, "starting log blocks")

    def _vehicle_time(self, ts_ms: int) -> float:
        if self._ts_prev >= 0 and ts_ms < self._ts_prev - (1 << 23):
            self._ts_base += (1 << 24) / 1000.0  # 24-bit millisecond counter wrapped
        self._ts_prev = ts_ms
        return self._ts_base + ts_ms / 1000.0

    def _on_health(self, ts: int, data: dict[str, float], conf: Any) -> None:
        with self._lock:
            self._health = dict(data)
            var = max(data["kalman.varPX"], data["kalman.varPY"], data["kalman.varPZ"])
            self._var_ok = self._var_ok + 1 if var < VAR_CONVERGED else 0

    def _on_state(self, ts: int, data: dict[str, float], conf: Any) -> None:
        p = self.frame.from_enu(
            (data["stateEstimate.x"], data["stateEstimate.y"], data["stateEstimate.z"])
        )
        v = self.frame.vel_from_enu(
            (data["stateEstimate.vx"], data["stateEstimate.vy"], data["stateEstimate.vz"])
        )
        with self._lock:
            vbat = self._health.get("pm.vbat")
            bits = int(self._health.get("supervisor.info", 0))
            s = TelemetrySample(
                host_time_s=time.monotonic(),
                vehicle_time_s=self._vehicle_time(ts),
                x=p[0],
                y=p[1],
                z=p[2],
                vx=v[0],
                vy=v[1],
                vz=v[2],
                battery_v=vbat,
                battery_fraction=None if vbat is None else min(max((vbat - 3.0) / 1.2, 0.0), 1.0),
                armed=bool(bits >> BIT_IS_ARMED & 1),
                mode="flying" if bits >> BIT_IS_FLYING & 1 else "ground",
            )
            self._samples.append(s)
            self._last = s

    def _bits(self) -> int:
        with self._lock:
            return int(self._health.get("supervisor.info", 0))

    def _wait(self, cond: Callable[[], bool], timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not self._stop.is_set():
            if cond():
                return True
            time.sleep(0.01)
        return cond()

    # ------------------------------------------------------------------ preflight
    def preflight(
        self, plan: FlightPlan, *, min_battery_fraction: float, start_tolerance_m: float
    ) -> Preflight:
        cf = self._cf
        self._worker.call(
            lambda: cf.param.set_value("kalman.resetEstimation", "1"), 5.0, "estimator reset"
        )
        time.sleep(0.1 / self.time_scale)
        self._worker.call(
            lambda: cf.param.set_value("kalman.resetEstimation", "0"), 5.0, "estimator reset"
        )
        with self._lock:
            self._var_ok = 0
        converged = self._wait(lambda: self._var_ok >= 10, 10.0)
        self._wait(lambda: self._last is not None and self._health.get("pm.vbat") is not None, 2.0)
        problems = []
        with self._lock:
            last = self._last
            vbat = self._health.get("pm.vbat")
        frac = None if vbat is None else min(max((vbat - 3.0) / 1.2, 0.0), 1.0)
        if not converged:
            problems.append(
                "the Kalman estimator did not converge (kalman.varP* >= 1e-3): check the positioning "
                "system / motion-capture feed"
            )
        if frac is None or frac < min_battery_fraction:
            problems.append(
                f"battery {vbat} V ({'?' if frac is None else f'{frac:.0%}'}) is below "
                f"{min_battery_fraction:.0%}"
            )
        armable = self._wait(lambda: bool(self._bits() >> BIT_CAN_BE_ARMED & 1), 1.0)
        if not armable:
            problems.append("the supervisor says the Crazyflie cannot be armed")
        if last is None:
            problems.append("no position telemetry")
        else:
            d = ((last.x - plan.start[0]) ** 2 + (last.y - plan.start[1]) ** 2) ** 0.5
            if d > start_tolerance_m:
                problems.append(
                    f"the Crazyflie is at ({last.x:.2f}, {last.y:.2f}) in the mission frame, "
                    f"{d:.2f} m from the plan's start ({plan.start[0]:.2f}, {plan.start[1]:.2f})"
                )
        return Preflight(
            ok=not problems,
            battery_fraction=frac,
            estimator_ok=converged,
            armable=armable,
            problems=tuple(problems),
        )

    def upload_geofence(self, fence: Geofence) -> str:
        return "the Crazyflie has no onboard geofence: the host watchdog lands it on a breach"

    # ------------------------------------------------------------------ flight
    def arm(self) -> None:
        cf = self._cf
        self._worker.call(lambda: cf.supervisor.send_arming_request(True), 3.0, "arming request")
        if not self._wait(lambda: bool(self._bits() >> BIT_IS_ARMED & 1), 3.0):
            raise VehicleError(
                "the Crazyflie refused to arm (supervisor)",
                fix="check preflight state",
                code="arm_refused",
            )

    def takeoff(self, altitude_m: float, timeout_s: float) -> None:
        self._alt = altitude_m
        z = self.frame.to_enu((0.0, 0.0, altitude_m))[2]
        dur = max(altitude_m / TAKEOFF_MPS, 1.0)
        cf = self._cf
        self._worker.call(lambda: cf.high_level_commander.takeoff(z, dur), 3.0, "takeoff")
        ok = self._wait(
            lambda: self._last is not None and abs(self._last.z - altitude_m) < 0.05,
            min(timeout_s, dur / self.time_scale + 5.0),
        )
        if not ok:
            raise VehicleError(
                f"takeoff to {altitude_m} m not confirmed by telemetry", code="takeoff_timeout"
            )

    def _now_vehicle(self) -> float:
        with self._lock:
            last = self._last
        if last is None:
            return 0.0
        return last.vehicle_time_s + (time.monotonic() - last.host_time_s) * self.time_scale

    def start_path(self, plan: FlightPlan) -> float:
        t0 = self._now_vehicle()
        wall0 = time.monotonic()
        self._path_end_wall = wall0 + plan.duration_s / self.time_scale
        self._cancel_path.clear()

        def run() -> None:
            wps = plan.waypoints
            for a, b in itertools.pairwise(wps):
                at = wall0 + (a.t_s - wps[0].t_s) / self.time_scale
                while time.monotonic() < at:
                    if self._cancel_path.wait(min(0.01, max(at - time.monotonic(), 0.0))):
                        return
                if self._cancel_path.is_set():
                    return
                x, y, z = self.frame.to_enu(b.pos)
                try:
                    self._worker.call(
                        functools.partial(
                            self._cf.high_level_commander.go_to,
                            x,
                            y,
                            z,
                            0.0,
                            b.t_s - a.t_s,
                            linear=True,
                        ),
                        1.0,
                        "go_to",
                    )
                except VehicleError:
                    return  # the watchdog sees the stale link and lands

        self._path_thread = self._spawn(run, "cf-path")
        return t0

    def path_done(self) -> bool:
        return self._path_end_wall is not None and time.monotonic() >= self._path_end_wall

    def hold(self) -> None:
        self._cancel_path.set()
        with self._lock:
            last = self._last
        if last is not None:
            x, y, z = self.frame.to_enu((last.x, last.y, last.z))
            self._try(lambda: self._cf.high_level_commander.go_to(x, y, z, 0.0, 0.5), "hold")

    def land(self) -> None:
        self._cancel_path.set()
        self._path_end_wall = time.monotonic()
        if self._landing.is_set():
            return
        self._landing.set()

        def run() -> None:
            while not self._stop.is_set() and not self.landed():
                with self._lock:
                    z = self._last.z if self._last is not None else self._alt
                dur = max(z / LAND_MPS, 0.5)
                self._try(functools.partial(self._cf.high_level_commander.land, 0.0, dur), "land")
                self._stop.wait(0.5)

        self._spawn(run, "cf-land")

    def emergency_stop(self) -> None:
        self._cancel_path.set()
        self._try(lambda: self._cf.supervisor.send_emergency_stop(), "emergency stop")

    def landed(self) -> bool:
        with self._lock:
            last = self._last
            fresh = last is not None and time.monotonic() - last.host_time_s < 1.0
            bits = int(self._health.get("supervisor.info", 0))
        return bool(fresh and last is not None and last.z < 0.1 and not bits >> BIT_IS_FLYING & 1)

    def poll(self) -> list[TelemetrySample]:
        with self._lock:
            out, self._samples = self._samples, []
        return out

    def close(self) -> None:
        self._stop.set()
        self._cancel_path.set()
        for th in self._aux:
            th.join(timeout=2.0)
        if self._cf is not None:
            self._try(lambda: self._cf.close_link(), "close_link", timeout_s=5.0)
        self._worker.stop()

    # ------------------------------------------------------------------ helpers
    def _try(self, fn: Callable[[], Any], what: str, timeout_s: float = 1.0) -> None:
        with contextlib.suppress(
            VehicleError
        ):  # a dead link: the watchdog and the landing loop deal with it
            self._worker.call(fn, timeout_s, what)

    def _spawn(self, fn: Callable[[], None], name: str) -> threading.Thread:
        th = threading.Thread(target=fn, name=name, daemon=True)
        th.start()
        self._aux.append(th)
        return th

    def _extpos_loop(self) -> None:
        feed = self.extpos
        while feed is not None and not self._stop.wait(0.02 / max(self.time_scale, 1.0)):
            p = feed()
            if p is not None:
                self._try(
                    functools.partial(self._cf.extpos.send_extpos, p[0], p[1], p[2]), "extpos"
                )
