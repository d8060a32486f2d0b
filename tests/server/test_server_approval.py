"""One-time approvals (vehicle/approval.py): only the person sees the code; it works once."""

from __future__ import annotations

import time

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.vehicle import approval


@pytest.fixture
def real(settings: Settings) -> Settings:
    return settings.replace(allow_real_vehicle=True)


def test_needed_only_for_non_sim_backends_on_a_server_that_allows_real_vehicles(
    settings: Settings, real: Settings
) -> None:
    assert not approval.needed("sim", real)
    assert not approval.needed("mavlink", settings)  # real links are refused at connect there
    assert approval.needed("mavlink", real) and approval.needed("crazyflie", real)


def test_require_shows_the_code_only_to_the_person_and_keeps_a_hash(
    real: Settings, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(VehicleError) as refused:
        approval.require(real, "p-1", "mavlink", "udp:127.0.0.1:14550", None)
    shown = (real.data_dir / "approvals" / "p-1.txt").read_text()
    code = shown.splitlines()[0].rsplit(": ", 1)[1]
    assert len(code) == approval.CODE_LENGTH and set(code) <= set(approval.ALPHABET)
    assert refused.value.code == "approval_required" and code not in str(refused.value)
    assert code in capsys.readouterr().err
    assert code not in (real.data_dir / "approvals" / "pending.json").read_text()
    approval.require(real, "p-1", "mavlink", "udp:127.0.0.1:14550", code.lower())  # typed
    with pytest.raises(VehicleError, match="no valid approval"):  # once only
        approval.require(real, "p-1", "mavlink", "udp:127.0.0.1:14550", code)


@pytest.mark.parametrize(
    ("plan_id", "backend", "uri"),
    [("p-2", "mavlink", "udp:a:1"), ("p-1", "crazyflie", "udp:a:1"), ("p-1", "mavlink", "udp:b:1")],
)
def test_a_code_is_bound_to_its_plan_backend_and_uri(
    real: Settings, plan_id: str, backend: str, uri: str
) -> None:
    code = approval.issue(real, "p-1", "mavlink", "udp:a:1", announce=False)
    with pytest.raises(VehicleError, match="no valid approval"):
        approval.check(real, plan_id, backend, uri, code)
    approval.check(real, "p-1", "mavlink", "udp:a:1", code)


def test_a_code_expires(real: Settings) -> None:
    short = real.replace(approval_ttl_s=0.2)
    code = approval.issue(short, "p-1", "mavlink", None, announce=False)
    time.sleep(0.4)
    with pytest.raises(VehicleError, match="expired"):
        approval.check(short, "p-1", "mavlink", None, code)


def test_wrong_codes_void_the_approval_after_max_attempts(real: Settings) -> None:
    code = approval.issue(real, "p-1", "mavlink", None, announce=False)
    wrong = "".join("A" if c != "A" else "B" for c in code)
    for _ in range(approval.MAX_ATTEMPTS):
        with pytest.raises(VehicleError, match="not the one the server issued"):
            approval.check(real, "p-1", "mavlink", None, wrong)
    with pytest.raises(VehicleError, match="no valid approval"):
        approval.check(real, "p-1", "mavlink", None, code)  # the right code is void now
