"""Flights on worker threads, so the server never blocks on a vehicle.

``FlightManager.prepare`` runs the link gates synchronously (connect, the real-vehicle
gate, preflight): each refusal raises ``VehicleError`` with the link closed and nothing
armed. ``start`` hands the flight to a worker thread:

    geofence upload → arm → takeoff → timed path (watchdog, abort, progress) → land
    → close link → post-flight check → flight record + telemetry in SQLite

The worker polls telemetry once per period of the backend's flight clock
(``vehicle.clock``: ``POLL_S`` wall seconds over a link; one ``LOCKSTEP_S`` step of
simulated time on the built-in sim, which moves only then, so host load cannot change a
sim flight), feeds the watchdog (freshness, geofence) on that clock and honours
``abort`` (land now, or stop the motors if it is not flying). It stores the telemetry in
batches at most ``POLL_S`` wall seconds apart (and the live report in the flight record
every ``SAVE_EVERY_S``, so a crash loses at most that). Whatever goes wrong inside the
worker, its last act is to land the vehicle and record the flight as ``failed`` with the
reason: that is why its top level catches every exception (a silent thread death would
leave a vehicle in the air).

**One flight per plan and per vehicle link.** ``prepare`` takes the store's locks
``plan:<plan_id>`` and, for a real link, ``link:<key>`` (``links.VehicleLink.key``: the
physical link, whatever spelling of the uri) for the new flight id, all or nothing, in one
SQLite transaction — so they exclude across threads and server processes. The worker
releases them after the flight record is final (landed, aborted or failed); a refused
``prepare`` releases them at once; a process that dies holding them loses them to the next
taker (``Store.acquire_locks``). The built-in sim has no link lock: each sim flight has
its own simulated vehicle.

**Interrupted flights.** A flight record carries its ``owner`` (pid, host, process start
time). At start-up (``mark_interrupted``, called by the server) and whenever
``flight_status``/``abort_flight`` meet an ``in_progress`` record that no live process
owns, the flight becomes ``interrupted``: the report says when the last telemetry was
stored, where the vehicle was, and what its own failsafe is expected to do
(``FAILSAFE``), since nothing on this host commands it any more.

One module past 500 lines on purpose: a flight's life (locks, the worker that flies it,
its record, interruption and abort) is one state machine over one store record; its
states and transitions are easier to check side by side than across files.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError, VehicleError
from stl_preflight.store import Store, new_id, owner_alive, owner_info
from stl_preflight.vehicle.base import (
    FlightPlan,
    Frame,
    LinkInfo,
    TelemetrySample,
    VehicleBackend,
    geofence_for,
)
from stl_preflight.vehicle.clock import POLL_S, FlightClock
from stl_preflight.vehicle.links import parse_vehicle_uri
from stl_preflight.vehicle.models import FlightReport, FlightStatus, TelemetrySummary
from stl_preflight.vehicle.watchdog import Watchdog

log = logging.getLogger(__name__)
SAVE_EVERY_S = 1.0  # the flight record follows the live report this often (wall s)
FAILSAFE = {
    "sim": "nothing: the built-in simulator ran inside the server process and stopped with it",
    "mavlink": "the autopilot no longer receives setpoints or ground-station heartbeats: PX4 "
    "leaves OFFBOARD after COM_OF_LOSS_T and flies its offboard-loss failsafe (COM_OBL_RC_ACT: "
    "hold, return or land, as configured); ArduPilot in GUIDED holds at the last target until "
    "its GCS failsafe (FS_GCS_ENABLE, if enabled) returns or lands it. Check the vehicle and "
    "land it from a ground station if it is still in the air",
    "crazyflie": "the Crazyflie's high-level commander finishes its last go_to and hovers "
    "there (the stock firmware does not land when the radio link is lost); land it with "
    "cfclient, or cut its power, if it is still in the air",
}


def make_backend(
    name: str, uri: str | None, settings: Settings, disturbance: Mapping[str, Any] | None
) -> VehicleBackend:
    frame = Frame(origin_enu_m=settings.vehicle_origin_m, yaw_deg=settings.vehicle_yaw_deg)
    if name == "sim":
        from stl_preflight.vehicle.sim import Disturbance, SimBackend

        return SimBackend(
            time_scale=settings.sim_time_scale,  # <= 0: unpaced, as fast as possible
            disturbance=Disturbance.from_mapping(disturbance),
            lockstep=True,  # it moves when the worker has judged its telemetry (vehicle.clock)
        )
    if disturbance:
        raise VehicleError(
            f"a disturbance can only be injected into the sim backend, not {name!r}",
            fix="drop the disturbance argument, or fly on backend='sim'",
            code="bad_disturbance",
        )
    if name == "crazyflie":
        from stl_preflight.vehicle.crazyflie import CrazyflieBackend

        return CrazyflieBackend(str(uri), frame=frame, time_scale=settings.vehicle_time_scale)
    if name == "mavlink":
        from stl_preflight.vehicle.mavlink import MavlinkBackend

        return MavlinkBackend(str(uri), frame=frame, time_scale=settings.vehicle_time_scale)
    raise VehicleError(
        f"unknown backend {name!r}", fix="use sim, crazyflie or mavlink", code="unknown_backend"
    )


@dataclass
class Flight:
    flight_id: str
    plan: FlightPlan
    backend_name: str
    uri: str | None
    backend: VehicleBackend
    link: LinkInfo
    settings: Settings
    store: Store
    status: FlightStatus = "in_progress"
    message: str = "preflight passed; flight starting"
    events: list[str] = field(default_factory=list)
    progress: float = 0.0
    t0: float | None = None
    samples: list[TelemetrySample] = field(default_factory=list)
    abort_requested: threading.Event = field(default_factory=threading.Event)
    done: threading.Event = field(default_factory=threading.Event)
    report: FlightReport | None = None
    lock: threading.Lock = field(default_factory=threading.Lock)
    watchdog_seen: int = 0
    seq: int = 0
    saved_at: float = 0.0  # wall clock of the last _save
    unstored: list[TelemetrySample] = field(default_factory=list)  # not yet in the store
    stored_at: float = 0.0  # wall clock of the last telemetry write

    def event(self, text: str) -> None:
        with self.lock:
            self.events.append(text)
        log.info("flight %s: %s", self.flight_id, text)

    def live_report(self) -> FlightReport:
        if self.report is not None:
            return self.report
        with self.lock:
            last = self.samples[-1] if self.samples else None
            return FlightReport(
                flight_id=self.flight_id,
                plan_id=self.plan.plan_id,
                status=self.status,
                backend=self.backend_name,
                uri=self.uri,
                simulated=self.link.simulated,
                message=self.message,
                progress=self.progress,
                telemetry=TelemetrySummary(
                    samples=len(self.samples),
                    final_position=None if last is None else [last.x, last.y, last.z],
                ),
                events=list(self.events),
            )


class FlightManager:
    """All flights of this process, by ``flight_id``."""

    def __init__(self) -> None:
        self._flights: dict[str, Flight] = {}
        self._lock = threading.Lock()

    def get(self, flight_id: str) -> Flight | None:
        with self._lock:
            return self._flights.get(flight_id)

    def prepare(
        self,
        plan: FlightPlan,
        backend_name: str,
        uri: str | None,
        *,
        settings: Settings,
        store: Store,
        disturbance: Mapping[str, Any] | None = None,
    ) -> Flight:
        """Lock, connect and run the link gates; raises ``VehicleError`` (nothing moved).

        On refusal the link is closed and the plan/link locks are released.
        """
        flight_id = new_id("flight")
        held = store.acquire_locks(lock_names(plan.plan_id, backend_name, uri), flight_id)
        if held:
            raise _in_use(plan.plan_id, held)
        try:
            return self._connect(plan, backend_name, uri, flight_id, settings, store, disturbance)
        except BaseException:
            store.release_locks(flight_id)
            raise

    def _connect(
        self,
        plan: FlightPlan,
        backend_name: str,
        uri: str | None,
        flight_id: str,
        settings: Settings,
        store: Store,
        disturbance: Mapping[str, Any] | None,
    ) -> Flight:
        backend = make_backend(backend_name, uri, settings, disturbance)
        try:
            link = backend.connect(settings.link_timeout_s)
            if not link.simulated and not settings.allow_real_vehicle:
                raise VehicleError(
                    f"the vehicle at {uri} is not a simulator ({link.evidence}); real vehicles are refused",
                    fix="fly it only after reading docs/flying.md, with the server started with --allow-real-vehicle "
                    "(settings.allow_real_vehicle=True), or point uri at a simulator",
                    code="real_vehicle_refused",
                )
            if not link.simulated and backend.time_scale != 1.0:
                raise VehicleError(
                    f"vehicle_time_scale is {backend.time_scale:g} but a real vehicle's clock runs at 1",
                    fix="set vehicle_time_scale=1 for real vehicles",
                    code="time_scale",
                )
            pre = backend.preflight(
                plan,
                min_battery_fraction=settings.min_battery_fraction,
                start_tolerance_m=settings.start_tolerance_m,
            )
            if not pre.ok:
                raise VehicleError(
                    "preflight failed: " + "; ".join(pre.problems),
                    fix="fix the vehicle (charge the battery, wait for the estimator, place it at the plan's start) "
                    "and call execute_on_drone again",
                    code="preflight_failed",
                )
        except BaseException:
            backend.close()
            raise
        flight = Flight(
            flight_id=flight_id,
            plan=plan,
            backend_name=backend_name,
            uri=uri,
            backend=backend,
            link=link,
            settings=settings,
            store=store,
        )
        flight.event(
            f"link: {link.name or backend_name} — simulated={link.simulated} ({link.evidence})"
        )
        bat = "?" if pre.battery_fraction is None else f"{pre.battery_fraction:.0%}"
        flight.event(f"preflight ok: battery {bat}, estimator converged, armable")
        return flight

    def start(self, flight: Flight) -> None:
        with self._lock:
            self._flights[flight.flight_id] = flight
        _save(flight)
        threading.Thread(
            target=_run, args=(flight,), name=f"flight-{flight.flight_id}", daemon=True
        ).start()

    def abort(self, flight_id: str) -> Flight | None:
        flight = self.get(flight_id)
        if flight is not None and not flight.done.is_set():
            flight.event("abort requested")
            flight.abort_requested.set()
        return flight


MANAGER = FlightManager()


def lock_names(plan_id: str, backend_name: str, uri: str | None) -> list[str]:
    """The locks a flight holds: its plan, and the physical link of a real backend."""
    names = [f"plan:{plan_id}"]
    if backend_name != "sim":
        names.append("link:" + parse_vehicle_uri(backend_name, uri).key)
    return names


def _in_use(plan_id: str, held: Mapping[str, str]) -> VehicleError:
    parts = [
        f"plan {plan_id!r} is already flying as flight {holder}"
        if name.startswith("plan:")
        else f"the vehicle link {name.removeprefix('link:')} is in use by flight {holder}"
        for name, holder in held.items()
    ]
    holder = next(iter(held.values()))
    return VehicleError(
        "; ".join(parts) + " (one flight per plan and per vehicle link at a time); nothing was "
        "sent to the vehicle",
        fix=f"wait until flight {holder} has landed (flight_status) or stop it with "
        f"abort_flight('{holder}'), then call execute_on_drone again",
        code="flight_in_progress",
    )


# --------------------------------------------------------------------------- interruptions
def mark_interrupted(store: Store) -> list[str]:
    """Start-up: every ``in_progress`` flight no live process owns becomes ``interrupted``."""
    return [
        fid
        for fid in store.ids_where("flight", "status", "in_progress")
        if interrupt_if_orphaned(store, fid) is not None
    ]


def interrupt_if_orphaned(store: Store, flight_id: str) -> FlightReport | None:
    """Mark ``flight_id`` interrupted if it is in progress and its process is gone.

    Returns the interrupted report, or None (not in progress, flown by this process, or
    by another process that still runs).
    """
    if MANAGER.get(flight_id) is not None:
        return None
    record = store.get("flight", flight_id)
    owner = record.get("owner")
    if record.get("status") != "in_progress" or (isinstance(owner, Mapping) and owner_alive(owner)):
        return None
    report = FlightReport.model_validate(record["report"])
    backend = str(record.get("backend", report.backend))
    failsafe = FAILSAFE.get(backend, "unknown: check the vehicle")
    last = store.last_telemetry(flight_id)
    pid = owner.get("pid") if isinstance(owner, Mapping) else None
    who = "the server process that flew it" + (f" (pid {pid})" if pid is not None else "")
    if last is None:
        seen = "no telemetry had been stored"
        when = None
    else:
        wall = last.get("wall_time_s")
        when = float(wall) if isinstance(wall, int | float) else None
        stamp = (
            "at an unknown time"
            if when is None
            else time.strftime("at %Y-%m-%d %H:%M:%S UTC", time.gmtime(when))
        )
        seen = (
            f"last telemetry {stamp} (vehicle time {float(last['vehicle_time_s']):.2f} s), "
            f"position ({float(last['x']):.2f}, {float(last['y']):.2f}, {float(last['z']):.2f}) m"
        )
        report.telemetry.final_position = [float(last["x"]), float(last["y"]), float(last["z"])]
        report.telemetry.samples = len(store.telemetry(flight_id))
    report.status = "interrupted"
    report.failsafe = failsafe
    report.last_telemetry_time = when
    report.message = (
        f"interrupted: {who} stopped before the vehicle landed; {seen}. Nothing on this server "
        f"commands the vehicle any more. Expected now: {failsafe}."
    )
    report.events.append(f"interrupted: found in progress by pid {owner_info()['pid']}")
    store.put(
        "flight",
        {**record, "status": "interrupted", "report": report.model_dump(mode="json")},
        flight_id,
    )
    store.release_locks(flight_id)
    log.warning("flight %s %s", flight_id, report.message)
    return report


# --------------------------------------------------------------------------- the worker
def _run(f: Flight) -> None:
    b = f.backend
    s = f.settings
    clock = b.flight_clock()
    status: FlightStatus = "completed"
    flying = False
    watchdog = Watchdog(
        timeout_s=s.telemetry_timeout_s,
        hold_s=s.hold_before_land_s,
        fence=geofence_for(f.plan.mission),
        margin_m=s.geofence_margin_m,
    )
    try:
        f.event(b.upload_geofence(watchdog.fence))  # type: ignore[arg-type]
        if f.abort_requested.is_set():
            raise _Aborted()
        b.arm()
        f.event("armed")
        alt = f.plan.start[2]
        flying = True
        b.takeoff(alt, timeout_s=clock.span(alt / 0.3, slack_s=10.0))
        f.event(f"took off to {alt:g} m")
        _drain(f, watchdog, clock)
        if f.abort_requested.is_set():
            raise _Aborted()
        f.t0 = b.start_path(f.plan)
        f.message = "flying the plan"
        watchdog.arm(clock.now())
        landing = False
        while not b.path_done() or watchdog.state == "hold":
            _drain(f, watchdog, clock)
            action = watchdog.tick(clock.now())
            _forward(f, watchdog)
            if action == "hold" and not landing:
                b.hold()
            if watchdog.state == "land" and not landing:
                landing = True
                status = "aborted"
                f.message = "watchdog: " + watchdog.events[-1]
                b.land()
                break
            if f.abort_requested.is_set():
                status = "aborted"
                f.message = "aborted on request; landing"
                b.land()
                landing = True
                break
            clock.wait()
        if not landing:
            f.event("path complete")
            b.land()
            f.message = "landing"  # (else the message keeps why it lands early)
        if not _wait_landed(f, watchdog, clock, alt) and status == "completed":
            status = "failed"
        flying = False
    except _Aborted:
        status = "aborted"
        f.message = "aborted on request before the path started"
        if flying:
            b.land()
            _wait_landed(f, watchdog, clock, f.plan.start[2])
    except Exception as exc:  # the worker's last duty is to get the vehicle down (module docstring)
        status = "failed"
        f.message = f"flight failed: {exc}"
        f.event(f.message)
        log.exception("flight %s failed", f.flight_id)
        if flying:
            try:
                b.land()
            except PreflightError as land_exc:
                f.event(f"land after failure failed: {land_exc}; emergency stop")
                b.emergency_stop()
    finally:
        b.close()
    try:
        _finish(f, status)
    finally:
        if not f.done.is_set():  # _finish itself failed: still free the plan and the link
            f.store.release_locks(f.flight_id)
            f.done.set()


class _Aborted(Exception):
    pass


def _wait_landed(f: Flight, watchdog: Watchdog, clock: FlightClock, alt: float) -> bool:
    b = f.backend
    deadline = clock.now() + clock.span(alt / 0.2 + 5.0, slack_s=15.0)
    while not b.landed() and clock.now() < deadline:
        _drain(f, watchdog, clock)
        watchdog.tick(clock.now())
        _forward(f, watchdog)
        clock.wait()
    _drain(f, watchdog, clock)
    if b.landed():
        f.event("landed")
        return True
    f.event("landing not confirmed by telemetry before the timeout")
    return False


def _drain(f: Flight, watchdog: Watchdog, clock: FlightClock) -> None:
    new = f.backend.poll()
    if new:
        for smp in new:
            watchdog.sample(smp, clock.stamp(smp))
        _forward(f, watchdog)
        with f.lock:
            f.samples.extend(new)
            if f.t0 is not None and f.plan.duration_s > 0:
                f.progress = max(0.0, min(1.0, (new[-1].vehicle_time_s - f.t0) / f.plan.duration_s))
        f.unstored.extend(new)
    if time.time() - f.stored_at >= POLL_S:
        _store_telemetry(f)


def _store_telemetry(f: Flight) -> None:
    """Write the telemetry not yet stored (one transaction), and the live report when due."""
    now = f.stored_at = time.time()
    if f.unstored:
        batch, f.unstored = f.unstored, []
        f.store.add_telemetry(
            f.flight_id, [{**smp.to_dict(), "wall_time_s": now} for smp in batch], f.seq
        )
        f.seq += len(batch)
    if now - f.saved_at >= SAVE_EVERY_S:
        _save(f)


def _forward(f: Flight, watchdog: Watchdog) -> None:
    while f.watchdog_seen < len(watchdog.events):
        f.event(watchdog.events[f.watchdog_seen])
        f.watchdog_seen += 1


def _finish(f: Flight, status: FlightStatus) -> None:
    from stl_preflight.vehicle.postflight import check_flight, draw_flight

    _store_telemetry(f)  # what the last polls brought
    pictures: list[str] = []
    robustness = None
    complete = False
    satisfied: bool | None = None
    violations = []
    summary = TelemetrySummary(samples=len(f.samples))
    if f.t0 is not None:
        try:
            result = check_flight(f.plan, f.samples, f.t0)
            robustness, complete, violations, summary, satisfied = (
                result.robustness,
                result.complete,
                list(result.violations),
                result.summary,
                result.satisfied,
            )
            path = f.settings.pictures_dir / f"{f.flight_id}-flown.png"
            pictures.append(
                str(
                    draw_flight(
                        f.plan,
                        f.samples,
                        f.t0,
                        path,
                        highlight=[v.id[4:] for v in violations if v.id.startswith("map:")],
                    )
                )
            )
        except PreflightError as exc:
            f.event(f"post-flight check failed: {exc}")
    if status == "completed" and f.progress < 0.999:
        status = "aborted"
    verdict = (
        ""
        if robustness is None
        else f"; flown robustness {robustness:.3g} on the original spec"
        + ("" if complete else " (partial trajectory: not a verdict)")
    )
    if violations:
        verdict += "; violated: " + ", ".join(v.id for v in violations)
    if status == "completed":
        f.message = "flight completed" + verdict
    else:
        f.message = f"{f.message}{verdict}"
    f.progress = f.progress if f.t0 is not None else 0.0
    report = FlightReport(
        flight_id=f.flight_id,
        plan_id=f.plan.plan_id,
        status=status,
        backend=f.backend_name,
        uri=f.uri,
        simulated=f.link.simulated,
        message=f.message,
        progress=f.progress,
        telemetry=summary,
        robustness=robustness,
        satisfied=satisfied,
        complete=complete,
        violated_ids=[v.id for v in violations],
        violations=violations,
        events=list(f.events),
        pictures=pictures,
    )
    f.status = status
    f.report = report
    _save(f)
    f.store.release_locks(f.flight_id)
    f.done.set()


def _save(f: Flight) -> None:
    f.saved_at = time.time()
    report = f.live_report()
    f.store.put(
        "flight",
        {
            "plan_id": f.plan.plan_id,
            "backend": f.backend_name,
            "uri": f.uri,
            "status": report.status,
            "t0_vehicle_s": f.t0,
            "owner": owner_info(),
            "report": report.model_dump(mode="json"),
        },
        f.flight_id,
    )
