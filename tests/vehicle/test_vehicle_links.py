"""Vehicle URIs are allow-listed before any vehicle library sees them (issue 18, critical).

pymavlink's ``mavlink_connection`` executes a path that contains ``/bin/`` or ends in
``.elf``. The first test shows that it does (so the marker script is a real threat, and
the tests below could fail); the others show that our tools refuse such a uri before
pymavlink is even imported, and that the marker never runs.
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.store import Store
from stl_preflight.tools.execute import check_flight_gates, execute_on_drone
from stl_preflight.vehicle.links import parse_vehicle_uri

ROOT = Path(__file__).resolve().parents[2]


def _marker_script(folder: Path, name: str) -> tuple[Path, Path]:
    """An executable script that, if anyone runs it, creates ``marker``."""
    marker = folder / "marker-ran"
    script = folder / name
    script.parent.mkdir(parents=True, exist_ok=True)
    script.write_text(f"#!/bin/sh\necho ran > {marker}\nsleep 5\n")
    script.chmod(script.stat().st_mode | stat.S_IEXEC)
    return script, marker


def _wait_for(path: Path, seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if path.exists():
            return True
        time.sleep(0.05)
    return path.exists()


@pytest.mark.slow
def test_pymavlink_itself_executes_a_bin_path(tmp_path: Path) -> None:
    """The threat is real: handed straight to pymavlink, the marker script runs."""
    pytest.importorskip("pymavlink")
    script, marker = _marker_script(tmp_path / "bin", "marker.sh")
    code = textwrap.dedent(
        f"""
        import os, time
        from pymavlink import mavutil
        conn = mavutil.mavlink_connection({str(script)!r})
        deadline = time.monotonic() + 20
        while not os.path.exists({str(marker)!r}) and time.monotonic() < deadline:
            time.sleep(0.05)  # close() would kill the child before it writes
        conn.close()
        """
    )
    subprocess.run([sys.executable, "-c", code], timeout=60, capture_output=True, check=False)
    assert _wait_for(marker, 10.0), "pymavlink did not execute the script: the threat model changed"


@pytest.mark.parametrize("where", ["bin/marker.sh", "marker.elf"])
def test_marker_script_uri_is_refused_and_never_runs(
    where: str, tmp_path: Path, settings: Settings, store: Store, plan_id: str
) -> None:
    script, marker = _marker_script(tmp_path, where)
    for uri in (str(script), f"/usr/bin/../..{script}"):
        with pytest.raises(VehicleError) as err:
            execute_on_drone(plan_id, "mavlink", uri, confirm=True, settings=settings, store=store)
        assert err.value.code == "bad_uri" and err.value.fix
        assert "udpin:" in err.value.fix  # the fix names forms that work
    assert not _wait_for(marker, 1.0)
    assert store.list_ids("flight") == []


def test_refused_before_pymavlink_or_cflib_is_imported(tmp_path: Path) -> None:
    """In a fresh interpreter: the refusals leave both libraries unimported."""
    script, marker = _marker_script(tmp_path / "bin", "m.sh")
    code = textwrap.dedent(
        f"""
        import sys
        from pathlib import Path
        from stl_preflight.config import Settings
        from stl_preflight.errors import VehicleError
        from stl_preflight.store import Store
        from stl_preflight.tools.execute import execute_on_drone
        settings = Settings.for_tests(Path({str(tmp_path / "data")!r}))
        store = Store(settings.db_path)
        for backend, uri in (("mavlink", {str(script)!r}), ("mavlink", "/dev/null"),
                             ("crazyflie", {str(script)!r}), ("crazyflie", "debug://0/0")):
            try:
                execute_on_drone("p-none", backend, uri, confirm=True, settings=settings, store=store)
            except VehicleError as exc:
                assert exc.code == "bad_uri", exc
            else:
                raise SystemExit("not refused: " + uri)
        print(sorted(m for m in ("pymavlink", "cflib", "serial") if m in sys.modules))
        """
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, timeout=120, capture_output=True, text=True
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"
    assert not marker.exists()


@pytest.mark.parametrize(
    ("backend", "uri"),
    [
        ("mavlink", "/dev/null"),
        ("mavlink", "/bin/sh"),
        ("mavlink", "/usr/bin/../../bin/sh"),
        ("mavlink", "/tmp/flight.tlog"),
        ("mavlink", "/tmp/x.elf"),
        ("mavlink", "/dev/tty../null"),
        ("mavlink", "/dev/ttyS0.elf"),
        ("mavlink", "/dev/ttyACM0,12345"),
        ("mavlink", "csv:/etc/passwd:a=b"),
        ("mavlink", "uds:/tmp/sock"),
        ("mavlink", "ws://127.0.0.1:80"),
        ("mavlink", "udpin:0.0.0.0:0"),
        ("mavlink", "udpout:127.0.0.1:70000"),
        ("mavlink", "tcp:999.1.1.1:5760"),
        ("mavlink", "tcp:a..b:5760"),
        ("mavlink", "udpin:0.0.0.0:14540 ; rm -rf /"),
        ("mavlink", "udp:" + "a" * 300 + ":1"),
        ("mavlink", "127.0.0.1:14550"),
        ("crazyflie", "radio://0/126/2M/E7E7E7E7E7"),
        ("crazyflie", "radio://0/80/3M"),
        ("crazyflie", "radio://0/80/2M/E7E7E7E7E7E7"),
        ("crazyflie", "debug://0/0"),
        ("crazyflie", "serial://ttyUSB0"),
        ("crazyflie", "udp://127.0.0.1"),
        ("crazyflie", "/bin/sh"),
    ],
)
def test_uris_outside_the_allow_list_are_refused(backend: str, uri: str) -> None:
    with pytest.raises(VehicleError) as err:
        parse_vehicle_uri(backend, uri)
    assert err.value.code == "bad_uri" and err.value.fix
    assert len(str(err.value)) < 600  # a long uri is not echoed in full


@pytest.mark.parametrize(
    ("backend", "uri", "connection", "key"),
    [
        ("mavlink", "udp:0.0.0.0:14540", "udpin:0.0.0.0:14540", "mavlink:udp-listen:14540"),
        ("mavlink", "udpin:127.0.0.1:14540", "udpin:127.0.0.1:14540", "mavlink:udp-listen:14540"),
        (
            "mavlink",
            "udpout:localhost:14580",
            "udpout:127.0.0.1:14580",
            "mavlink:udp:127.0.0.1:14580",
        ),
        ("mavlink", "udpbcast:192.168.1.255:14550", "udpbcast:192.168.1.255:14550", None),
        (
            "mavlink",
            "tcp:sitl.example:5760",
            "tcp:sitl.example:5760",
            "mavlink:tcp:sitl.example:5760",
        ),
        ("mavlink", "tcpin:0.0.0.0:5760", "tcpin:0.0.0.0:5760", "mavlink:tcp-listen:5760"),
        ("mavlink", "/dev/ttyACM0,57600", "/dev/ttyACM0", "serial:/dev/ttyACM0"),
        ("mavlink", "/dev/ttyUSB1?baud=921600", "/dev/ttyUSB1", "serial:/dev/ttyUSB1"),
        ("mavlink", "COM3", "COM3", "serial:COM3"),
        (
            "crazyflie",
            "radio://0/80/2M/e7e7e7e7e7",
            "radio://0/80/2M/E7E7E7E7E7",
            "crazyflie:radio:80:E7E7E7E7E7",
        ),
        ("crazyflie", "radio://1/80/250K", "radio://1/80/250K/E7E7E7E7E7", None),
        ("crazyflie", "udp://127.0.0.1:19850", "udp://127.0.0.1:19850", None),
        ("crazyflie", "usb://0", "usb://0", "usb:0"),
    ],
)
def test_allowed_uris_are_normalised(
    backend: str, uri: str, connection: str, key: str | None
) -> None:
    link = parse_vehicle_uri(backend, uri)
    assert link.connection == connection
    if key is not None:
        assert link.key == key


def test_serial_baud_is_parsed() -> None:
    assert parse_vehicle_uri("mavlink", "/dev/ttyACM0,57600").baud == 57600
    assert parse_vehicle_uri("mavlink", "/dev/ttyACM0").baud == 115200


def test_backends_check_again_defence_in_depth() -> None:
    from stl_preflight.vehicle.crazyflie import CrazyflieBackend
    from stl_preflight.vehicle.mavlink import MavlinkBackend

    for make in (MavlinkBackend, CrazyflieBackend):
        with pytest.raises(VehicleError, match="not allowed"):
            make("/usr/bin/env")


def test_gates_refuse_a_bad_uri_before_loading_anything(settings: Settings, store: Store) -> None:
    with pytest.raises(VehicleError) as err:
        check_flight_gates("p-unknown", "mavlink", "/bin/sh", settings=settings, store=store)
    assert err.value.code == "bad_uri"
