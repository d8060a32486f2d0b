"""The agent loop with a scripted model: the REAL loop code, the real server, no network.

The Anthropic client gets an ``httpx2.MockTransport`` whose handler plays a scripted model:
each step reads the request the loop sent (system prompt, tools, the last tool results)
and answers with canned Messages API content (``tool_use`` blocks, then text). The final
answers are derived from the real tool results, so a wrong ID from the server fails the
test.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import anthropic
import httpx2
import pytest

from stl_preflight.clients.agent import (
    AgentError,
    anthropic_client,
    model_name,
    run_agent,
    server_session,
)
from stl_preflight.config import Settings

pytestmark = [pytest.mark.anyio, pytest.mark.e2e, pytest.mark.timeout(600)]

Block = dict[str, Any]
Step = Callable[[dict[str, Any]], list[Block]]

SCHOOL_BUS = (
    "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[0,60](g3) & F[60,60](start)"
)
CORRIDOR_REACH = {"stl_formula": "G[0,30](r1 | r2) & F[0,30](g1)", "atomic_predicates": {}}


class ScriptedModel:
    """An ``httpx2`` handler that answers the Messages API with one scripted step per call."""

    def __init__(self, steps: list[Step]) -> None:
        self.steps = steps
        self.requests: list[dict[str, Any]] = []

    def __call__(self, request: httpx2.Request) -> httpx2.Response:
        assert request.url.path == "/v1/messages", request.url
        body = json.loads(request.content)
        self.requests.append(body)
        index = len(self.requests) - 1
        assert index < len(self.steps), "the loop called the model more often than scripted"
        content = self.steps[index](body)
        stop = "tool_use" if any(b["type"] == "tool_use" for b in content) else "end_turn"
        return httpx2.Response(
            200,
            json={
                "id": f"msg_{index}",
                "type": "message",
                "role": "assistant",
                "model": body["model"],
                "content": content,
                "stop_reason": stop,
                "stop_sequence": None,
                "usage": {"input_tokens": 10, "output_tokens": 10},
            },
        )

    def client(self) -> anthropic.Anthropic:
        transport = httpx2.MockTransport(self)
        return anthropic.Anthropic(
            api_key="test", http_client=httpx2.Client(transport=transport), max_retries=0
        )


def use(name: str, arguments: dict[str, Any], n: int) -> Block:
    return {"type": "tool_use", "id": f"toolu_{n}", "name": name, "input": arguments}


def say(text: str) -> Block:
    return {"type": "text", "text": text}


def last_results(body: dict[str, Any]) -> list[Block]:
    """The tool_result blocks of the request's last (user) message."""
    message = body["messages"][-1]
    assert message["role"] == "user"
    return [b for b in message["content"] if b.get("type") == "tool_result"]


def result_json(result: Block) -> dict[str, Any]:
    """The JSON object in a tool_result's text (the tool's structured result)."""
    for block in result["content"]:
        for line in block.get("text", "").splitlines():
            if line.startswith("{"):
                data: dict[str, Any] = json.loads(line)
                return data
    raise AssertionError(f"no JSON in the tool result: {result}")


def result_text(result: Block) -> str:
    return "\n".join(b.get("text", "") for b in result["content"])


@pytest.mark.slow
async def test_agent_replay_infeasible_spec_ends_in_feedback_naming_the_infeasible_ids(
    settings: Settings,
) -> None:
    broken = {
        "stl_formula": SCHOOL_BUS.replace("F[0,60](g1)", "F[0,60](g1"),
        "atomic_predicates": {},
    }
    spec = {"stl_formula": SCHOOL_BUS, "atomic_predicates": {}}
    seen: dict[str, Any] = {}

    def first(body: dict[str, Any]) -> list[Block]:
        seen["system"] = body["system"]
        seen["tools"] = {t["name"] for t in body["tools"]}
        return [
            say("Translating."),
            use("decompose_stl", {"spec": broken, "mission": "school-bus"}, 1),
        ]

    def retry(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        seen["error"] = (result["is_error"], result_text(result))
        return [use("decompose_stl", {"spec": spec, "mission": "school-bus"}, 2)]

    def check(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        assert result["is_error"] is False
        return [use("check_feasibility", {"spec": spec, "mission": "school-bus"}, 3)]

    def feedback(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        report = result_json(result)
        pieces = {p["id"]: p for p in report["subformulas"]}
        lines = [f"The mission is {report['verdict']}."]
        lines += [f"({i}) {pieces[i]['sentence']}" for i in report["infeasible_ids"]]
        return [say(" ".join(lines))]

    model = ScriptedModel([first, retry, check, feedback])
    async with server_session(settings.data_dir) as session:
        run = await run_agent(
            session,
            "Pick up the children at g1, g2 and g3 and be back at the depot by 9:00.",
            "school-bus",
            client=model.client(),
            model="scripted",
        )

    # the system prompt is the rules + server instructions + the rendered translate_command prompt
    assert "decompose_stl" in seen["system"] and "Region formulas" in seen["system"]
    assert "o1: box [1, 4, 3, 5]" in seen["system"]
    assert seen["tools"] == {
        "decompose_stl", "describe_mission", "list_missions", "check_feasibility",
        "plan_mission", "execute_on_drone", "flight_status", "abort_flight",
    }  # fmt: skip
    # the parse error went back as is_error with the fix, and the model retried
    assert seen["error"][0] is True and "never closed" in seen["error"][1]
    assert [(c.name, c.is_error) for c in run.tool_calls] == [
        ("decompose_stl", True),
        ("decompose_stl", False),
        ("check_feasibility", False),
    ]
    assert run.tool_calls[2].arguments == {"spec": spec, "mission": "school-bus"}
    assert run.stopped == "answered" and run.turns == 4 and run.model == "scripted"
    # the answer names the infeasible ID the server found, with the map's reason
    assert run.tool_calls[2].structured is not None
    assert run.tool_calls[2].structured["infeasible_ids"] == ["s7"]
    assert "(s7)" in run.answer and "school" in run.answer and "g3" in run.answer
    assert not run.calls("plan_mission") and not run.calls("execute_on_drone")


@pytest.mark.slow
async def test_agent_replay_feasible_spec_is_planned_and_flown_on_sim_only(
    settings: Settings,
) -> None:
    def check(body: dict[str, Any]) -> list[Block]:
        return [use("check_feasibility", {"spec": CORRIDOR_REACH, "mission": "corridor"}, 1)]

    def plan(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        assert result_json(result)["verdict"] in ("feasible", "pieces_feasible")
        return [use("plan_mission", {"spec": CORRIDOR_REACH, "mission": "corridor"}, 2)]

    def fly_real(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        plan_id = result_json(result)["plan_id"]
        args = {"plan_id": plan_id, "backend": "crazyflie", "confirm": True}
        return [use("execute_on_drone", args, 3)]

    def fly_sim(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        assert result["is_error"] is True and "simulator" in result_text(result)
        plan_id = body["messages"][-2]["content"][-1]["input"]["plan_id"]
        return [use("execute_on_drone", {"plan_id": plan_id, "backend": "sim", "confirm": True}, 4)]

    def answer(body: dict[str, Any]) -> list[Block]:
        [result] = last_results(body)
        flight = result_json(result)
        return [say(f"Flown on sim: {flight['status']}, robustness {flight['robustness']:.3f}.")]

    model = ScriptedModel([check, plan, fly_real, fly_sim, answer])
    async with server_session(settings.data_dir, extra_args=["--sim-time-scale", "100"]) as session:
        run = await run_agent(
            session, "Go to g1 within 30 s in the corridors.", "corridor", client=model.client()
        )
    names = [c.name for c in run.tool_calls]
    assert names == ["check_feasibility", "plan_mission", "execute_on_drone", "execute_on_drone"]
    refused, flown = run.calls("execute_on_drone")
    assert refused.refused_by_agent and refused.is_error  # never reached the server
    assert not flown.is_error and flown.structured is not None
    assert flown.structured["status"] == "completed" and flown.structured["satisfied"] is True
    assert flown.arguments["plan_id"] == run.tool_calls[1].structured["plan_id"]  # type: ignore[index]
    assert run.answer.startswith("Flown on sim: completed")


async def test_agent_stops_at_the_turn_limit(settings: Settings) -> None:
    def again(body: dict[str, Any]) -> list[Block]:
        return [use("list_missions", {}, len(body["messages"]))]

    model = ScriptedModel([again, again])
    async with server_session(settings.data_dir) as session:
        run = await run_agent(session, "Anything.", "corridor", client=model.client(), max_turns=2)
    assert run.stopped == "max_turns" and run.turns == 2 and len(model.requests) == 2
    assert [c.name for c in run.tool_calls] == ["list_missions", "list_missions"]
    # the second request carried the first tool result back, paired with its tool_use id
    [result] = last_results(model.requests[1])
    assert result["tool_use_id"] == "toolu_1" and "school-bus" in result_text(result)


def test_agent_without_a_key_fails_clearly_before_anything_starts(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.delenv("ANTHROPIC_API_KEY", raising=False)
    with pytest.raises(AgentError) as caught:
        anthropic_client()
    assert "ANTHROPIC_API_KEY" in str(caught.value) and "Fix:" in str(caught.value)
    monkeypatch.setenv("STL_PREFLIGHT_MODEL", "my-model")
    assert model_name() == "my-model" and model_name("other") == "other"

    env = {k: v for k, v in os.environ.items() if k != "ANTHROPIC_API_KEY"}
    env["STL_PREFLIGHT_DATA_DIR"] = str(tmp_path)
    cli = subprocess.run(
        [sys.executable, "-m", "stl_preflight", "agent", "Go to g1.", "--mission", "corridor"],
        capture_output=True, text=True, timeout=120, env=env, check=False,
    )  # fmt: skip
    assert cli.returncode == 2 and "ANTHROPIC_API_KEY" in cli.stderr and cli.stdout == ""
