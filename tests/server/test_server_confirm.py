"""The person decides: the dialog on every client that can ask, in both protocol eras.

Through the SDK's own client (in process, ``mode="legacy"`` for a handshake-era session,
``mode="2026-07-28"`` for a modern one, where the dialog travels as an
``InputRequiredResult`` and a retry). The plan is written to the store by hand (the verified
path of ``test_server_flight_gates``), so these tests exercise the edge, not the planner.
What the person cares about: a dialog is shown even when the model passed ``confirm=true``;
nothing but a "yes" moves the vehicle; the refusal says what happened.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import anyio
import mcp_types as types
import pytest
from mcp import Client
from test_server_flight_gates import put_plan, text_of

from stl_preflight.config import Settings
from stl_preflight.server.app import build_server
from stl_preflight.store import Store

pytestmark = [pytest.mark.anyio, pytest.mark.timeout(180)]

ERAS = ["legacy", "2026-07-28"]


@pytest.fixture
def fast(settings: Settings) -> Settings:
    return settings.replace(sim_time_scale=40.0, confirm_timeout_s=5.0)


def answering(action: str, content: dict[str, Any] | None, delay_s: float = 0.0) -> Any:
    asked: list[str] = []

    async def callback(context: Any, params: types.ElicitRequestParams) -> types.ElicitResult:
        asked.append(params.message)
        if delay_s:
            await anyio.sleep(delay_s)
        return types.ElicitResult(action=action, content=content)  # type: ignore[arg-type]

    callback.asked = asked  # type: ignore[attr-defined]
    return callback


@pytest.mark.parametrize("era", ERAS)
@pytest.mark.parametrize("confirm", [None, True])
async def test_the_dialog_is_shown_whatever_confirm_says_and_yes_flies(
    era: str, confirm: bool | None, fast: Settings, store: Store
) -> None:
    plan_id = put_plan(store)
    yes = answering("accept", {"fly": True})
    args: dict[str, Any] = {"plan_id": plan_id}
    if confirm is not None:
        args["confirm"] = confirm
    async with Client(build_server(fast), mode=era, elicitation_callback=yes) as client:
        result = await client.call_tool("execute_on_drone", args)
    assert not result.is_error, text_of(result)
    assert len(yes.asked) == 1 and plan_id in yes.asked[0] and "Fly this plan now?" in yes.asked[0]
    report = result.structured_content or {}
    assert report["status"] == "completed" and report["satisfied"] is True
    assert store.list_ids("flight") == [report["flight_id"]]


ANSWERS = [
    ("decline", None, "declined"),
    ("cancel", None, "dismissed"),
    ("accept", {"fly": False}, "answered no"),
    ("accept", {"fly": "maybe"}, "does not accept"),
    ("accept", None, "does not accept"),
]


@pytest.mark.parametrize("era", ERAS)
@pytest.mark.parametrize(("action", "content", "says"), ANSWERS)
async def test_anything_but_yes_moves_nothing_and_says_which(
    era: str,
    action: str,
    content: dict[str, Any] | None,
    says: str,
    fast: Settings,
    store: Store,
) -> None:
    plan_id = put_plan(store)
    answer = answering(action, content)
    async with Client(build_server(fast), mode=era, elicitation_callback=answer) as client:
        result = await client.call_tool("execute_on_drone", {"plan_id": plan_id, "confirm": True})
    text = text_of(result)
    assert result.is_error and says in text and "nothing moved" in text, text
    assert len(answer.asked) == 1
    assert store.list_ids("flight") == []


async def test_a_handshake_era_dialog_left_open_times_out_and_nothing_moves(
    fast: Settings, store: Store
) -> None:
    plan_id = put_plan(store)
    slow = answering("accept", {"fly": True}, delay_s=3.0)
    server = build_server(fast.replace(confirm_timeout_s=0.5))
    async with Client(server, mode="legacy", elicitation_callback=slow) as client:
        result = await client.call_tool("execute_on_drone", {"plan_id": plan_id, "confirm": True})
    assert result.is_error and "in time" in text_of(result), text_of(result)
    assert store.list_ids("flight") == []


@pytest.mark.parametrize("era", ERAS)
async def test_a_client_without_dialog_flies_sim_only_with_a_strict_confirm(
    era: str, fast: Settings, store: Store
) -> None:
    plan_id = put_plan(store)
    async with Client(build_server(fast), mode=era) as client:
        unconfirmed = await client.call_tool("execute_on_drone", {"plan_id": plan_id})
        as_text = await client.call_tool("execute_on_drone", {"plan_id": plan_id, "confirm": "yes"})
        as_one = await client.call_tool("execute_on_drone", {"plan_id": plan_id, "confirm": 1})
        assert store.list_ids("flight") == []
        flown = await client.call_tool("execute_on_drone", {"plan_id": plan_id, "confirm": True})
    assert unconfirmed.is_error and "confirm=true" in text_of(unconfirmed)
    for refused in (as_text, as_one):
        text = text_of(refused)
        assert refused.is_error and "confirm" in text and "true or false" in text, text
        assert "pydantic" not in text and "https://" not in text
    assert not flown.is_error, text_of(flown)
    assert (flown.structured_content or {})["status"] == "completed"


def code_in(settings: Settings, plan_id: str) -> str:
    """The code as the person reads it from the file the server wrote."""
    line = (settings.data_dir / "approvals" / f"{plan_id}.txt").read_text().splitlines()[0]
    return line.rsplit(": ", 1)[1].strip()


@pytest.fixture
def emulator() -> Any:
    pytest.importorskip("pymavlink")
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "fakes"))
    from mavlink_emulator import MavlinkEmulator

    emu = MavlinkEmulator(flavour="px4", start_ned=(0.5, 0.5), time_scale=4.0)
    yield emu
    emu.close()


@pytest.mark.e2e
async def test_a_real_link_without_dialog_needs_the_one_time_code_the_person_sees(
    fast: Settings, store: Store, emulator: Any
) -> None:
    settings = fast.replace(
        allow_real_vehicle=True, vehicle_time_scale=4.0, telemetry_timeout_s=0.6
    )
    plan_id = put_plan(store)
    flight = {"plan_id": plan_id, "backend": "mavlink", "uri": emulator.uri, "confirm": True}
    async with Client(build_server(settings), mode="2026-07-28") as client:
        first = await client.call_tool("execute_on_drone", flight)
        code = code_in(settings, plan_id)
        guessed = await client.call_tool("execute_on_drone", {**flight, "approval": "AAAAAAAA"})
        other_uri = await client.call_tool(
            "execute_on_drone", {**flight, "uri": "udpout:127.0.0.1:9", "approval": code}
        )
        assert store.list_ids("flight") == []
        flown = await client.call_tool("execute_on_drone", {**flight, "approval": code})
        replayed = await client.call_tool("execute_on_drone", {**flight, "approval": code})
    assert first.is_error and "approval" in text_of(first) and code not in text_of(first)
    assert guessed.is_error and "not the one the server issued" in text_of(guessed)
    assert other_uri.is_error and "no valid approval" in text_of(other_uri)
    assert not flown.is_error, text_of(flown)
    assert (flown.structured_content or {})["status"] == "completed"
    assert replayed.is_error and "no valid approval" in text_of(replayed)  # single use
    assert len(store.list_ids("flight")) == 1


@pytest.mark.e2e
@pytest.mark.parametrize("era", ERAS)
async def test_on_a_real_link_the_dialog_answer_is_the_approval(
    era: str, fast: Settings, store: Store, emulator: Any
) -> None:
    settings = fast.replace(
        allow_real_vehicle=True, vehicle_time_scale=4.0, telemetry_timeout_s=0.6
    )
    plan_id = put_plan(store)
    yes = answering("accept", {"fly": True})
    flight = {"plan_id": plan_id, "backend": "mavlink", "uri": emulator.uri, "confirm": True}
    async with Client(build_server(settings), mode=era, elicitation_callback=yes) as client:
        flown = await client.call_tool("execute_on_drone", flight)
    assert not flown.is_error, text_of(flown)
    assert (flown.structured_content or {})["status"] == "completed" and len(yes.asked) == 1
    assert not (settings.data_dir / "approvals" / f"{plan_id}.txt").exists()  # nothing shown
