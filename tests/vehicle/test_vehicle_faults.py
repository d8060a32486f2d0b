"""Flights under faults: exclusion per plan and per link, interrupted flights, honest reports."""

from __future__ import annotations

import json
import sys
import threading
import time
from pathlib import Path

import jsonschema
import pytest
from vehicle_helpers import plan_record

from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError, VehicleError
from stl_preflight.store import Store, owner_info
from stl_preflight.tools.execute import (
    abort_flight,
    check_flight_gates,
    execute_on_drone,
    flight_status,
)
from stl_preflight.vehicle.flights import mark_interrupted
from stl_preflight.vehicle.models import FlightReport, TelemetrySummary, Violation


def test_four_concurrent_flights_of_one_plan_one_flies(
    plan_id: str, settings: Settings, store: Store
) -> None:
    barrier = threading.Barrier(4)
    results: list[object] = []
    slow = settings.replace(sim_time_scale=4.0)  # the winner flies >= 1 s: the others overlap

    def fly() -> None:
        barrier.wait()
        try:
            results.append(execute_on_drone(plan_id, "sim", None, True, settings=slow, store=store))
        except PreflightError as exc:
            results.append(exc)

    threads = [threading.Thread(target=fly) for _ in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join(timeout=120)
    flown = [r for r in results if isinstance(r, FlightReport)]
    refused = [r for r in results if isinstance(r, VehicleError)]
    assert len(flown) == 1 and flown[0].status == "completed", results
    assert len(refused) == 3 and all(e.code == "flight_in_progress" for e in refused)
    assert all(flown[0].flight_id in str(e) and "abort_flight" in (e.fix or "") for e in refused)
    assert store.list_ids("flight") == [flown[0].flight_id]
    # the lock went with the landing: the same plan flies again
    again = execute_on_drone(plan_id, "sim", None, True, settings=settings, store=store)
    assert again.status == "completed"


def test_a_refused_preflight_releases_the_plan(settings: Settings, store: Store) -> None:
    far = store.put("plan", plan_record())
    # the sim stands at the plan's start; a vehicle elsewhere fails preflight
    tight = settings.replace(start_tolerance_m=-1.0)
    with pytest.raises(VehicleError, match="preflight failed"):
        execute_on_drone(far, "sim", None, True, settings=tight, store=store)
    assert store.lock_holder(f"plan:{far}") is None
    assert execute_on_drone(far, "sim", None, True, settings=settings, store=store).status == (
        "completed"
    )


def test_two_flights_on_one_mavlink_link_second_refused(settings: Settings, store: Store) -> None:
    pytest.importorskip("pymavlink")
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fakes"))
    from mavlink_emulator import MavlinkEmulator

    scale = 4.0
    mav = settings.replace(vehicle_time_scale=scale, telemetry_timeout_s=0.6)
    emu = MavlinkEmulator(flavour="px4", start_ned=(0.5, 0.5), time_scale=scale)
    first_plan, second_plan = store.put("plan", plan_record()), store.put("plan", plan_record())
    try:
        first = execute_on_drone(
            first_plan, "mavlink", emu.uri, True, wait=False, settings=mav, store=store
        )
        same_link = emu.uri.replace("127.0.0.1", "localhost")  # another spelling, same link
        with pytest.raises(VehicleError) as err:
            execute_on_drone(second_plan, "mavlink", same_link, True, settings=mav, store=store)
        assert err.value.code == "flight_in_progress"
        assert "vehicle link" in str(err.value) and first.flight_id in str(err.value)
        arms_before = list(emu.arm_attempts)
        done = abort_flight(first.flight_id, settings=mav, store=store)
        assert done.status == "aborted"
    finally:
        emu.close()
    assert emu.arm_attempts == arms_before  # the refused flight never commanded the vehicle
    assert store.list_ids("flight") == [first.flight_id]


def _orphan(store: Store, plan_id: str, backend: str = "sim") -> str:
    """A flight record as a killed server leaves it: in progress, owner gone, telemetry."""
    dead = {**owner_info(), "pid": 999_999_999, "start": "gone"}
    report = FlightReport(
        flight_id="f-orphan0001", plan_id=plan_id, status="in_progress", backend=backend
    )
    fid = store.put(
        "flight",
        {
            "plan_id": plan_id,
            "backend": backend,
            "status": "in_progress",
            "owner": dead,
            "report": report.model_dump(mode="json"),
        },
        "f-orphan0001",
    )
    store.add_telemetry(
        fid,
        [
            {"vehicle_time_s": 3.0, "x": 1.0, "y": 1.5, "z": 0.5, "wall_time_s": 1.7e9},
            {"vehicle_time_s": 3.05, "x": 1.1, "y": 1.6, "z": 0.5, "wall_time_s": 1.7e9 + 0.05},
        ],
        0,
    )
    store.acquire_locks([f"plan:{plan_id}"], "f-placeholder")
    store.release_locks("f-placeholder")
    return fid


def test_startup_marks_orphaned_flights_interrupted(
    plan_id: str, settings: Settings, store: Store
) -> None:
    fid = _orphan(store, plan_id, backend="mavlink")
    live = store.put(
        "flight",
        {
            "plan_id": plan_id,
            "status": "in_progress",
            "owner": owner_info(),  # this live process (another server on the folder)
            "report": FlightReport(
                flight_id="f-live", plan_id=plan_id, status="in_progress", backend="sim"
            ).model_dump(mode="json"),
        },
        "f-live",
    )
    assert mark_interrupted(store) == [fid]
    status = flight_status(fid, settings=settings, store=store)
    assert status.status == "interrupted"
    assert status.last_telemetry_time == pytest.approx(1.7e9 + 0.05)
    assert status.telemetry.final_position == [1.1, 1.6, 0.5]
    assert "COM_OF_LOSS_T" in status.failsafe and "GCS failsafe" in status.failsafe
    assert "2023-11-14 22:13:20 UTC" in status.message  # time.gmtime(1.7e9 + 0.05)
    aborted = abort_flight(fid, settings=settings, store=store)
    assert aborted.status == "interrupted" and "nothing to abort" in aborted.message
    assert store.get("flight", live)["status"] == "in_progress"  # its owner still runs
    with pytest.raises(VehicleError) as err:
        abort_flight(live, settings=settings, store=store)
    assert err.value.code == "flight_elsewhere"


def test_flight_status_marks_an_orphan_without_a_restart(
    plan_id: str, settings: Settings, store: Store
) -> None:
    fid = _orphan(store, plan_id)
    report = flight_status(fid, settings=settings, store=store)
    assert report.status == "interrupted" and "simulator ran inside" in report.failsafe
    assert json.loads(json.dumps(store.get("flight", fid)))["status"] == "interrupted"


def test_flight_reports_validate_against_their_schema_in_every_state(
    plan_id: str, settings: Settings, store: Store
) -> None:
    schema = FlightReport.model_json_schema()
    inf = float("inf")
    report = FlightReport(
        flight_id="f-inf000001",
        plan_id=plan_id,
        status="aborted",
        backend="sim",
        robustness=-inf,
        telemetry=TelemetrySummary(max_tracking_error_m=inf),
        violations=[Violation(id="s1", text="F[0,8] g", robustness=-inf, window_s=[0.0, inf])],
    )
    store.put(
        "flight",
        {"plan_id": plan_id, "status": "aborted", "report": report.model_dump(mode="json")},
        report.flight_id,
    )
    states = [flight_status(report.flight_id, settings=settings, store=store)]
    states.append(execute_on_drone(plan_id, "sim", None, True, settings=settings, store=store))
    states.append(abort_flight(report.flight_id, settings=settings, store=store))
    states.append(flight_status(_orphan(store, plan_id), settings=settings, store=store))
    for state in states:
        data = json.loads(state.model_dump_json())  # what reaches a client, as JSON
        jsonschema.validate(data, schema)
    assert states[0].robustness == -inf and states[0].violations[0].robustness == -inf
    assert json.loads(states[0].model_dump_json())["robustness"] == "-Infinity"


def test_sim_time_scale_zero_is_as_fast_as_possible(
    plan_id: str, settings: Settings, store: Store
) -> None:
    unpaced = settings.replace(sim_time_scale=0.0)
    t0 = time.monotonic()
    fast = execute_on_drone(plan_id, "sim", None, True, settings=unpaced, store=store)
    wall = time.monotonic() - t0
    paced = execute_on_drone(plan_id, "sim", None, True, settings=settings, store=store)
    assert fast.status == paced.status == "completed"
    assert fast.robustness == pytest.approx(paced.robustness, abs=1e-9)
    # the plan lasts 4 s plus takeoff and landing; "10x slower" (the bug) took > 40 s; the
    # bound leaves room for a loaded machine (measured ~0.6 s, post-flight check included)
    assert wall < 20.0


def test_check_flight_gates_hands_on_the_loaded_plan(
    plan_id: str, settings: Settings, store: Store
) -> None:
    proposal = check_flight_gates(plan_id, settings=settings, store=store)
    assert proposal.plan is not None and proposal.plan.plan_id == plan_id
    assert proposal.plan.duration_s == proposal.duration_s == 4.0
    assert "plan" not in proposal.model_dump()


def test_execute_on_drone_reads_the_plan_once(
    plan_id: str, settings: Settings, store: Store, monkeypatch: pytest.MonkeyPatch
) -> None:
    reads: list[str] = []
    original = Store.get

    def counting(self: Store, kind: str, record_id: str) -> dict[str, object]:
        if kind == "plan":
            reads.append(record_id)
        return original(self, kind, record_id)

    monkeypatch.setattr(Store, "get", counting)
    report = execute_on_drone(plan_id, "sim", None, True, settings=settings, store=store)
    assert report.status == "completed" and reads == [plan_id]
    # the proposal a confirmation dialog showed: flown as loaded, not read again
    proposal = check_flight_gates(plan_id, settings=settings, store=store)
    assert len(reads) == 2
    report = execute_on_drone(
        plan_id, "sim", None, True, settings=settings, store=store, proposal=proposal
    )
    assert report.status == "completed" and len(reads) == 2
    # a proposal for another plan is not trusted for this one
    other = store.put("plan", plan_record())
    report = execute_on_drone(
        other, "sim", None, True, settings=settings, store=store, proposal=proposal
    )
    assert report.plan_id == other and reads[-1] == other
