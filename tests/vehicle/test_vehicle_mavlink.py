"""Real pymavlink flies plans against the MAVLink emulator (PX4 and ArduPilot flavours)."""

from __future__ import annotations

import sys
import threading
from pathlib import Path

import pytest

pytest.importorskip("pymavlink")

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fakes"))
from mavlink_emulator import MavlinkEmulator

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.store import Store
from stl_preflight.tools.execute import execute_on_drone

SCALE = 4.0


def _emulator(flavour: str, **kw: object) -> MavlinkEmulator:
    # mission (x east, y north) = (0.5, 0.5) is NED (north, east) = (0.5, 0.5)
    return MavlinkEmulator(flavour=flavour, start_ned=(0.5, 0.5), time_scale=SCALE, **kw)  # type: ignore[arg-type]


@pytest.fixture
def mav_settings(settings: Settings) -> Settings:
    return settings.replace(
        vehicle_time_scale=SCALE, telemetry_timeout_s=0.6, hold_before_land_s=0.3
    )


@pytest.mark.parametrize("flavour", ["px4", "ardupilot"])
def test_pymavlink_flies_a_plan(
    flavour: str, plan_id: str, mav_settings: Settings, store: Store
) -> None:
    emu = _emulator(flavour)
    try:
        report = execute_on_drone(
            plan_id, "mavlink", emu.uri, confirm=True, settings=mav_settings, store=store
        )
    finally:
        emu.close()
    assert report.status == "completed", report.message + " | " + " | ".join(report.events)
    assert report.simulated is True
    assert report.robustness is not None and report.robustness >= 0 and report.complete
    assert (
        report.telemetry.max_tracking_error_m is not None
        and report.telemetry.max_tracking_error_m < 0.3
    )
    assert len(emu.fence) == 4 and any("geofence uploaded" in e for e in report.events)
    assert emu.arm_attempts[-1] == 0  # MAV_RESULT_ACCEPTED
    assert "landed, disarmed" in emu.events


def test_px4_rejects_offboard_without_a_stream_and_arming_before_the_ekf() -> None:
    from pymavlink import mavutil

    emu = _emulator("px4", ekf_ready_s=1000.0)
    conn = mavutil.mavlink_connection(emu.uri, source_system=255, dialect="ardupilotmega")
    try:
        conn.mav.heartbeat_send(6, 8, 0, 0, 4)
        assert conn.wait_heartbeat(timeout=5) is not None
        m = mavutil.mavlink
        conn.mav.command_long_send(1, 1, m.MAV_CMD_DO_SET_MODE, 0, 1, 6, 0, 0, 0, 0, 0)
        ack = conn.recv_match(type="COMMAND_ACK", blocking=True, timeout=5)
        assert ack is not None and ack.result == m.MAV_RESULT_DENIED
        conn.mav.command_long_send(1, 1, m.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0)
        ack = conn.recv_match(type="COMMAND_ACK", blocking=True, timeout=5)
        assert ack is not None and ack.result == m.MAV_RESULT_TEMPORARILY_REJECTED and not emu.armed
    finally:
        conn.close()
        emu.close()


def test_px4_stream_loss_failsafe_and_watchdog_land(
    plan_id: str, mav_settings: Settings, store: Store
) -> None:
    emu = _emulator("px4")

    def drop_when_offboard() -> None:
        for _ in range(500):
            if emu.in_offboard and emu.flying and emu.p[2] < -0.4:
                threading.Event().wait(0.2)
                emu.drop_link(1.5)
                return
            threading.Event().wait(0.02)

    threading.Thread(target=drop_when_offboard, daemon=True).start()
    try:
        report = execute_on_drone(
            plan_id, "mavlink", emu.uri, confirm=True, settings=mav_settings, store=store
        )
    finally:
        emu.close()
    text = " | ".join(report.events)
    assert report.status == "aborted", text
    assert "telemetry stale" in text and "→ hold" in text and "→ land" in text
    assert any("failsafe" in e for e in emu.events)  # the vehicle's own rule fired too
    assert "landed, disarmed" in emu.events


def test_real_autopilot_refused_and_never_armed(
    plan_id: str, mav_settings: Settings, store: Store
) -> None:
    emu = _emulator("ardupilot", simulated=False)
    try:
        with pytest.raises(VehicleError, match=r"(?s)not a simulator.*allow-real-vehicle"):
            execute_on_drone(
                plan_id, "mavlink", emu.uri, confirm=True, settings=mav_settings, store=store
            )
        assert emu.arm_attempts == [] and not emu.ever_armed
    finally:
        emu.close()
