"""A flight on the built-in simulator has the same outcome whatever the host's load.

Host load reaches a flight as stalls: the flight worker descheduled, or busy in its own
bookkeeping (a telemetry write that waits for the disk or for another writer), while the
vehicle flies on. These tests inject such stalls where they happen (``Store.add_telemetry``,
called by the worker between reading telemetry and judging its freshness) and check what
the brief of the fix asks: the flight completes, satisfies its spec (post-flight check),
flies the plan within the mission's declared tracking error, and the flown telemetry is
the same sample for sample as that of an unstalled flight of the same seed. A stalled
worker once made a fast-time-scale flight's telemetry look stale to a wall-clock watchdog
(the vehicle was fine, the worker was late) and landed it. A vehicle over a link
(Crazyflie, MAVLink) keeps the host's wall clock: it flies on whatever this host does, so
a late worker there *is* stale telemetry (their emulator flights exercise that watchdog).
"""

from __future__ import annotations

import time
from typing import Any

import pytest
from vehicle_helpers import MISSION, plan_record

from stl_preflight.config import Settings
from stl_preflight.store import Store
from stl_preflight.tools.execute import execute_on_drone
from stl_preflight.vehicle.base import TelemetrySample
from stl_preflight.vehicle.flights import make_backend
from stl_preflight.vehicle.models import FlightReport
from stl_preflight.vehicle.watchdog import Watchdog

DECLARED_M = 0.05  # the mission's tracking_error_m below
NOISY = {"noise_std": 0.05, "gust_mps": 0.05, "gust_period_s": 0.5, "seed": 11}


@pytest.fixture
def declared_plan(store: Store) -> str:
    vehicle = {**MISSION["vehicle"], "tracking_error_m": DECLARED_M}
    return store.put("plan", plan_record(mission={**MISSION, "vehicle": vehicle}))


def stall_writes(monkeypatch: pytest.MonkeyPatch, pattern: dict[int, float]) -> list[int]:
    """Make the worker's ``k``-th telemetry write (from 0) stall ``pattern[k]`` wall seconds."""
    calls: list[int] = []
    original = Store.add_telemetry

    def slow(self: Store, flight_id: str, samples: Any, start_seq: int) -> None:
        calls.append(len(calls))
        time.sleep(pattern.get(calls[-1], 0.0))
        original(self, flight_id, samples, start_seq)

    monkeypatch.setattr(Store, "add_telemetry", slow)
    return calls


def stall_in_path(monkeypatch: pytest.MonkeyPatch, at: dict[float, float]) -> list[float]:
    """Stall the worker ``at[t]`` wall seconds when it first reads a sample ``t`` seconds
    into the path (in ``Watchdog.sample``, between reading telemetry and judging it),
    whatever the time scale or the batching of the worker's writes."""
    stalled: list[float] = []
    first: list[float] = []
    original = Watchdog.sample

    def slow(self: Watchdog, s: TelemetrySample, *args: Any) -> Any:
        if s.mode == "path":
            first.append(first[0] if first else s.vehicle_time_s)
            for t, stall_s in at.items():
                if t not in stalled and s.vehicle_time_s - first[0] >= t:
                    stalled.append(t)
                    time.sleep(stall_s)
        return original(self, s, *args)

    monkeypatch.setattr(Watchdog, "sample", slow)
    return stalled


def path_telemetry(report: FlightReport, store: Store) -> list[tuple[float, ...]]:
    """The flight's stored samples from the path's start: (vehicle time since t0, x, y, z, mode)."""
    t0 = store.get("flight", report.flight_id)["t0_vehicle_s"]
    return [
        (round(s["vehicle_time_s"] - t0, 6), s["x"], s["y"], s["z"], s["mode"])
        for s in store.telemetry(report.flight_id)
        if s["vehicle_time_s"] >= t0 - 1e-9
    ]


def flown(plan_id: str, settings: Settings, store: Store, **kw: Any) -> FlightReport:
    return execute_on_drone(plan_id, "sim", None, True, settings=settings, store=store, **kw)


@pytest.mark.parametrize("scale", [40.0, 0.0])  # fast paced, and unpaced
def test_a_stalled_worker_does_not_abort_a_sim_flight(
    declared_plan: str,
    settings: Settings,
    store: Store,
    monkeypatch: pytest.MonkeyPatch,
    scale: float,
) -> None:
    # two stalls of 1.2 s wall in the path, each longer than the watchdog's 0.5 s
    # (conftest); at 40x the vehicle would fly 48 s of its 4 s plan meanwhile
    stalled = stall_in_path(monkeypatch, {1.0: 1.2, 2.5: 1.2})
    report = flown(declared_plan, settings.replace(sim_time_scale=scale), store)
    assert stalled == [1.0, 2.5]
    assert report.status == "completed", (report.message, report.events)
    assert not any("stale" in e for e in report.events), report.events
    assert report.satisfied is True and report.complete
    assert report.robustness is not None and report.robustness >= 0
    err = report.telemetry.max_tracking_error_m
    assert err is not None and err <= DECLARED_M


def test_the_flown_telemetry_is_the_same_whatever_the_host_does(
    declared_plan: str, settings: Settings, store: Store, monkeypatch: pytest.MonkeyPatch
) -> None:
    calm = flown(declared_plan, settings, store, disturbance=NOISY)
    stall_writes(monkeypatch, {1: 0.3, 3: 0.05, 4: 0.2, 7: 0.4, 9: 0.1})
    stall_in_path(monkeypatch, {0.5: 0.2, 2.0: 0.7, 3.9: 0.6})
    stalled = flown(declared_plan, settings, store, disturbance=NOISY)
    assert calm.status == stalled.status == "completed", (calm.message, stalled.message)
    assert not any("stale" in e for e in calm.events + stalled.events), stalled.events
    a, b = path_telemetry(calm, store), path_telemetry(stalled, store)
    assert len(a) > 80  # 4 s of path at 20 Hz, and the landing
    assert a == b
    assert calm.robustness == stalled.robustness and calm.satisfied and stalled.satisfied


def test_link_loss_is_judged_in_vehicle_time_on_the_sim(
    plan_id: str, settings: Settings, store: Store, monkeypatch: pytest.MonkeyPatch
) -> None:
    # telemetry goes silent 1.5 s into the path: the watchdog holds 0.5 s (vehicle time)
    # later and lands 0.3 s after that, whether or not the worker was late meanwhile
    lossy = {"link_loss_at_s": 1.5, "link_loss_s": 60.0}
    first = flown(plan_id, settings, store, disturbance=lossy)
    stall_writes(monkeypatch, {k: 0.15 for k in range(1, 40, 3)})
    stall_in_path(monkeypatch, {0.2: 0.3, 1.4: 0.6})
    second = flown(plan_id, settings, store, disturbance=lossy)
    for report in (first, second):
        assert report.status == "aborted" and not report.complete
        stale = [e for e in report.events if "stale" in e]
        assert [e.rsplit("→", 1)[1].strip() for e in stale] == ["hold", "land"], stale
    assert [e for e in first.events if "stale" in e] == [e for e in second.events if "stale" in e]
    assert path_telemetry(first, store) == path_telemetry(second, store)


@pytest.mark.parametrize(
    ("backend", "uri", "kind"),
    [
        ("sim", None, "vehicle"),  # lockstep: the flight is watched in simulated time
        ("crazyflie", "udp://127.0.0.1:19850", "host"),  # over a link: the host's wall clock
        ("mavlink", "udpin:0.0.0.0:14540", "host"),
    ],
)
def test_only_the_built_in_sim_is_watched_on_its_own_clock(
    settings: Settings, backend: str, uri: str | None, kind: str
) -> None:
    b = make_backend(backend, uri, settings, None)  # nothing connects before connect()
    clock = b.flight_clock()
    assert clock.kind == kind
    if kind == "host":  # staleness counts from a sample's arrival, spans in wall seconds
        smp = TelemetrySample(host_time_s=7.0, vehicle_time_s=3.0, x=0, y=0, z=0)
        assert clock.stamp(smp) == 7.0
        assert clock.span(2.0, slack_s=1.0) == pytest.approx(1.0 + 2.0 / b.time_scale)
