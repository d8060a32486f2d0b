"""Real cflib flies plans against the CRTP emulator (tests/fakes/crtp_emulator.py)."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("cflib")

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fakes"))
from crtp_emulator import CrazyflieEmulator

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.store import Store
from stl_preflight.tools.execute import execute_on_drone

SCALE = 4.0


@pytest.fixture
def cf_settings(settings: Settings) -> Settings:
    return settings.replace(
        vehicle_time_scale=SCALE, telemetry_timeout_s=0.6, hold_before_land_s=0.3
    )


@pytest.fixture
def emulator() -> Iterator[CrazyflieEmulator]:
    emu = CrazyflieEmulator(start=(0.5, 0.5, 0.0), time_scale=SCALE)
    yield emu
    emu.close()


def test_cflib_flies_a_plan_on_the_emulator(
    plan_id: str, cf_settings: Settings, store: Store, emulator: CrazyflieEmulator
) -> None:
    report = execute_on_drone(
        plan_id, "crazyflie", emulator.uri, confirm=True, settings=cf_settings, store=store
    )
    assert report.status == "completed", report.message + " | " + " | ".join(report.events)
    assert report.simulated is True
    assert report.robustness is not None and report.robustness >= 0 and report.complete
    assert (
        report.telemetry.max_tracking_error_m is not None
        and report.telemetry.max_tracking_error_m < 0.25
    )
    assert any(c.startswith("param kalman.resetEstimation=1") for c in emulator.commands)
    assert sum(c.startswith("go_to") for c in emulator.commands) == 8
    assert not emulator.flying and emulator.true_position()[2] == 0.0
    assert report.pictures


def test_unconfirmed_flight_never_arms_the_emulator(
    plan_id: str, cf_settings: Settings, store: Store, emulator: CrazyflieEmulator
) -> None:
    with pytest.raises(VehicleError, match="not confirmed"):
        execute_on_drone(
            plan_id, "crazyflie", emulator.uri, confirm=False, settings=cf_settings, store=store
        )
    assert emulator.arm_requests == 0 and emulator.peer is None  # no link was even opened


def test_real_crazyflie_is_refused_without_allow_real_vehicle(
    plan_id: str, settings: Settings, store: Store
) -> None:
    emu = CrazyflieEmulator(start=(0.5, 0.5, 0.0), simulated=False)
    try:
        with pytest.raises(VehicleError, match=r"(?s)not a simulator.*allow-real-vehicle"):
            execute_on_drone(
                plan_id, "crazyflie", emu.uri, confirm=True, settings=settings, store=store
            )
        assert emu.arm_requests == 0 and not emu.ever_armed
    finally:
        emu.close()


@pytest.mark.slow
def test_crazyflie_link_loss_holds_and_lands(
    plan_id: str, cf_settings: Settings, store: Store, emulator: CrazyflieEmulator
) -> None:
    import threading

    # silence the radio 0.4 s (wall) into the path, long enough for the watchdog to land
    def drop_when_flying() -> None:
        for _ in range(400):
            if any(c.startswith("go_to") for c in emulator.commands):
                emulator.drop_link(1.2)
                return
            threading.Event().wait(0.02)

    threading.Thread(target=drop_when_flying, daemon=True).start()
    report = execute_on_drone(
        plan_id, "crazyflie", emulator.uri, confirm=True, settings=cf_settings, store=store
    )
    text = " | ".join(report.events)
    assert report.status == "aborted", text
    assert "telemetry stale" in text and "→ hold" in text and "→ land" in text
    assert any(c.startswith("land") for c in emulator.commands)
    assert not emulator.flying
