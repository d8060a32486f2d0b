"""The execution tools: ``execute_on_drone``, ``flight_status``, ``abort_flight``.

Gates, in this order; each refusal raises a ``PreflightError`` subclass with the fix, and
nothing moves (no link is opened before gate 4):

1. the plan exists (``NotFoundError``) and the robustness monitor verified it;
2. it stays inside the geofence (workspace, altitude band) and within the speed and
   acceleration limits of the vehicle and the backend, and it is re-verified on the
   continuous path it will fly (``vehicle.gates.check_path``: the stored spec and mission);
3. confirmation: ``confirm`` must be True. The server asks the person through MCP
   elicitation where the client declares it and then passes ``confirm=True``; other
   clients must pass it explicitly after showing ``check_flight_gates``' summary;
4. a vehicle whose *link* does not prove it is a simulator is refused unless the server
   runs with ``--allow-real-vehicle`` (``Settings.allow_real_vehicle``);
5. preflight: battery, estimator converged, armable, standing at the plan's start.

**Waiting.** ``wait=True`` (the default) blocks with progress notifications until the
vehicle has landed, but never longer than ``Settings.flight_wait_max_s`` (wall clock):
after that it returns an ``in_progress`` report with the ``flight_id`` and the flight
goes on; ``wait=False`` returns that report at once. Why this hybrid: a short simulated
flight is then one tool call whose result already holds the post-flight verdict (what
an LLM handles best), while a long or real flight never runs into a client's request
timeout (many MCP clients give up after ~60 s and not all show progress) and leaves the
conversation free for ``flight_status`` and, above all, ``abort_flight``, which must
work while the vehicle is in the air. The flight runs on a worker thread either way.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import Any

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.progress import ProgressFn
from stl_preflight.store import Store
from stl_preflight.vehicle import approval as approvals
from stl_preflight.vehicle.base import FlightPlan
from stl_preflight.vehicle.flights import MANAGER, Flight, interrupt_if_orphaned
from stl_preflight.vehicle.gates import (
    check_backend,
    check_geofence,
    check_path,
    check_speeds,
    load_plan,
    summary,
)
from stl_preflight.vehicle.links import parse_vehicle_uri
from stl_preflight.vehicle.models import FlightProposal, FlightReport

__all__ = [
    "FlightProposal",
    "FlightReport",
    "abort_flight",
    "check_flight_gates",
    "execute_on_drone",
    "flight_status",
    "follow_flight",
]


def _offline_gates(
    plan_id: str, backend: str, uri: str | None, store: Store
) -> tuple[FlightPlan, list[str]]:
    check_backend(backend, uri)
    if backend != "sim":
        parse_vehicle_uri(backend, uri)  # allow-listed before any library or lock sees it
    plan = load_plan(plan_id, store)
    rho = "" if plan.robustness is None else f" (robustness {plan.robustness:.4g})"
    passed = [f"plan {plan_id} exists and was verified{rho}"]
    check_geofence(plan)
    passed.append("plan inside the geofence (workspace and altitude band)")
    check_speeds(plan, backend)
    passed.append("speeds and accelerations within the vehicle's limits")
    passed.append(check_path(plan))
    return plan, passed


def check_flight_gates(
    plan_id: str, backend: str = "sim", uri: str | None = None, *, settings: Settings, store: Store
) -> FlightProposal:
    """Gates 1-2 and the confirmation text; raises on refusal. Opens no link.

    The proposal carries the loaded, gated plan (``proposal.plan``, not serialised), so
    the flight that follows flies exactly what was checked and shown, read once.
    """
    plan, passed = _offline_gates(plan_id, backend, uri, store)
    text, speed, area = summary(plan, backend, uri)
    if backend != "sim":
        text += " The link must prove it is a simulator" + (
            " (real vehicles allowed on this server)."
            if settings.allow_real_vehicle
            else "; real vehicles are refused on this server."
        )
    proposal = FlightProposal(
        plan_id=plan_id,
        backend=backend,
        uri=uri,
        summary=text,
        checks_passed=passed,
        duration_s=plan.duration_s,
        max_speed_mps=speed,
        area=area,
    )
    proposal._plan = plan
    return proposal


def execute_on_drone(
    plan_id: str,
    backend: str = "sim",
    uri: str | None = None,
    confirm: bool = False,
    *,
    wait: bool = True,
    disturbance: Mapping[str, Any] | None = None,
    approval: str | None = None,
    settings: Settings,
    store: Store,
    progress: ProgressFn | None = None,
    proposal: FlightProposal | None = None,
) -> FlightReport:
    """Fly a verified plan (gates in the module docstring); returns the flight report.

    ``proposal``: the result of ``check_flight_gates`` for the same plan, backend and uri
    (e.g. the one a confirmation dialog showed); its plan is flown as loaded then, and
    the plan is not read again.
    """
    if (
        proposal is None
        or proposal.plan is None
        or ((proposal.plan_id, proposal.backend, proposal.uri) != (plan_id, backend, uri))
    ):
        proposal = check_flight_gates(plan_id, backend, uri, settings=settings, store=store)
    if confirm is not True:
        raise VehicleError(
            "the flight was not confirmed; nothing was sent to the vehicle. " + proposal.summary,
            fix="show this summary to the person, and only if they agree call execute_on_drone again with confirm=true",
            code="not_confirmed",
        )
    approvals.require(settings, plan_id, backend, uri, approval)  # links that may be real
    plan = proposal.plan
    if plan is None:  # check_flight_gates always attaches it
        raise VehicleError(f"plan {plan_id!r} was not loaded by the gates", code="bad_plan")
    flight = MANAGER.prepare(
        plan, backend, uri, settings=settings, store=store, disturbance=disturbance
    )
    MANAGER.start(flight)
    if not wait:
        return flight.live_report()
    return _wait_for_landing(flight, plan.duration_s, settings.flight_wait_max_s, progress)


def _wait_for_landing(
    flight: Flight, total: float, max_s: float, progress: ProgressFn | None
) -> FlightReport:
    """The flight's report once landed, with progress; after ``max_s`` an in_progress one."""
    deadline = time.monotonic() + max_s
    while not flight.done.wait(0.1):
        if progress is not None:
            progress(flight.progress * total, total, flight.message)
        if time.monotonic() > deadline:
            report = flight.live_report()
            report.message += (
                f" (still flying after {max_s:g} s; follow it with "
                f"flight_status('{flight.flight_id}'), stop it with abort_flight)"
            )
            return report
    if progress is not None:
        progress(total, total, flight.message)
    return flight.live_report()


def follow_flight(
    flight_id: str,
    max_s: float,
    *,
    settings: Settings,
    store: Store,
    progress: ProgressFn | None = None,
) -> FlightReport:
    """What ``execute_on_drone(wait=True)`` waits for, for a flight already started by
    ``wait=False`` (the Tasks extension's flight task): the report once landed, with
    progress, or an in_progress one after ``max_s``. A flight this process does not fly:
    its stored report (``flight_status``)."""
    flight = MANAGER.get(flight_id)
    if flight is None:
        return _stored_report(flight_id, store)
    return _wait_for_landing(flight, flight.plan.duration_s, max_s, progress)


def _stored_report(flight_id: str, store: Store) -> FlightReport:
    """The report of a flight this process is not flying (interrupted if orphaned)."""
    interrupted = interrupt_if_orphaned(store, flight_id)  # NotFoundError if unknown
    if interrupted is not None:
        return interrupted
    record = store.get("flight", flight_id)
    report = FlightReport.model_validate(record["report"])
    if report.status == "in_progress":
        owner = record.get("owner") or {}
        report.message = (
            f"in progress on another server process (pid {owner.get('pid', '?')}) that shares "
            "this data folder; its live state and abort_flight are available there. "
            + report.message
        )
    return report


def flight_status(flight_id: str, *, settings: Settings, store: Store) -> FlightReport:
    """The live report of a flight in progress, or the stored report of a finished one."""
    flight = MANAGER.get(flight_id)
    if flight is not None:
        return flight.live_report()
    return _stored_report(flight_id, store)


def abort_flight(flight_id: str, *, settings: Settings, store: Store) -> FlightReport:
    """Land now (or stop the motors if not yet airborne); returns the report once landed."""
    flight = MANAGER.abort(flight_id)
    if flight is None:
        report = _stored_report(flight_id, store)
        if report.status == "interrupted":
            report.message = (
                "nothing to abort from this server: the flight was interrupted. " + report.message
            )
        elif report.status == "in_progress":
            raise VehicleError(
                f"flight {flight_id} is flown by another server process on this data folder, "
                "which alone can command its vehicle; nothing was aborted",
                fix="call abort_flight on the server that started the flight (or land the "
                "vehicle with its own ground station)",
                code="flight_elsewhere",
            )
        else:
            report.message = (
                f"flight already finished ({report.status}); nothing to abort. " + report.message
            )
        return report
    flight.done.wait(min(settings.flight_wait_max_s, 30.0))
    return flight.live_report()
