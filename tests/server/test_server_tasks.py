"""The Tasks extension (server/tasks.py) over streamable HTTP, as raw 2026-07-28 JSON-RPC.

The SDK's client cannot declare the extension per request nor read a ``CreateTaskResult``,
so these tests speak the wire with httpx2, to the console script (``serve --transport
http``). Oracles: the extension's own JSON Schema (vendored, ``tasks-schema.json``) for
every task-shaped answer; the plain call (no capability) for the result a task ends with;
the flight's own report (``flight_status``) for a cancelled flight.
"""

from __future__ import annotations

import itertools
import json
import os
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx2 as httpx
import jsonschema
import pytest
from test_server_flight_gates import MISSION
from test_server_http import free_port, http_server, wait_for_port

from stl_preflight.config import Settings

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(600)]

__all__ = ["http_server"]  # the fixture, imported for this module's tests

VERSION = "2026-07-28"
EXTENSION = "io.modelcontextprotocol/tasks"
SCHEMA = json.loads((Path(__file__).parent / "tasks-schema.json").read_text(encoding="utf-8"))
SPEC = {"stl_formula": "F[0,8] g & G[0,8] !o", "atomic_predicates": {}}
_ids = itertools.count(1)


def conforms(value: dict[str, Any], definition: str) -> None:
    """``value`` validates against ``$defs[definition]`` of the extension's schema."""
    jsonschema.validate(value, {"$ref": f"#/$defs/{definition}", **SCHEMA})


class Wire:
    """A 2026-07-28 client without handshake; ``tasks``: declare the extension per request."""

    def __init__(self, url: str, *, tasks: bool, dialog: bool = False) -> None:
        self.url = url
        self.tasks = tasks
        self.dialog = dialog  # declares form elicitation: the flight is confirmed in a form
        self.http = httpx.Client(timeout=120)

    def __enter__(self) -> Wire:
        return self

    def __exit__(self, *exc: object) -> None:
        self.http.close()

    def request(self, method: str, params: dict[str, Any], *, name: str | None = None) -> Any:
        capabilities: dict[str, Any] = {"extensions": {EXTENSION: {}}} if self.tasks else {}
        if self.dialog:
            capabilities["elicitation"] = {"form": {}}
        meta = {
            "io.modelcontextprotocol/protocolVersion": VERSION,
            "io.modelcontextprotocol/clientInfo": {"name": "tasks-test", "version": "0"},
            "io.modelcontextprotocol/clientCapabilities": capabilities,
        }
        body = {
            "jsonrpc": "2.0",
            "id": next(_ids),
            "method": method,
            "params": {**params, "_meta": meta},
        }
        headers = {
            "Accept": "application/json, text/event-stream",
            "MCP-Protocol-Version": VERSION,
            "Mcp-Method": method,
        }
        if name is not None:
            headers["Mcp-Name"] = name
        response = self.http.post(self.url, json=body, headers=headers)
        return _last_message(response)

    def call(self, tool: str, arguments: dict[str, Any], **more: Any) -> dict[str, Any]:
        params = {"name": tool, "arguments": arguments, **more}
        answer = self.request("tools/call", params, name=tool)
        assert "result" in answer, answer
        result: dict[str, Any] = answer["result"]
        return result

    def task(self, method: str, task_id: str) -> Any:
        return self.request(method, {"taskId": task_id}, name=task_id)

    def poll(self, task_id: str, limit_s: float = 300) -> dict[str, Any]:
        """``tasks/get`` at the advertised interval until the task is terminal."""
        deadline = time.monotonic() + limit_s
        while True:
            answer = self.task("tasks/get", task_id)
            assert "result" in answer, answer
            task: dict[str, Any] = answer["result"]
            conforms(task, "GetTaskResult")
            if task["status"] != "working" or time.monotonic() > deadline:
                return task
            time.sleep(task.get("pollIntervalMs", 1000) / 1000)


def _last_message(response: httpx.Response) -> Any:
    """The JSON-RPC answer of a JSON or SSE response (the last ``data:`` event)."""
    if response.headers.get("content-type", "").startswith("text/event-stream"):
        events = [
            json.loads(line[5:]) for line in response.text.splitlines() if line.startswith("data:")
        ]
        answers = [e for e in events if "id" in e]
        return answers[-1]
    return response.json()


@pytest.fixture
def slow_sim_server(script: str, settings: Settings, tmp_path: Path) -> Iterator[str]:
    """``serve --transport http`` whose simulator flies at half real time (a 4 s plan takes
    8 s), so that a cancel reaches the flight in the air."""
    port = free_port()
    with open(tmp_path / "http-server.log", "wb") as log:
        process = subprocess.Popen(
            [
                script,
                "serve",
                "--transport",
                "http",
                "--port",
                str(port),
                "--data-dir",
                str(settings.data_dir),
                "--sim-time-scale",
                "0.5",
            ],
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        try:
            wait_for_port(port, process)
            yield f"http://127.0.0.1:{port}/mcp"
        finally:
            process.terminate()
            process.wait(timeout=10)


def comparable(result: dict[str, Any]) -> dict[str, Any]:
    """What two plans of one spec share: all but the ids, the solver's timings and notes
    (the second plan starts from the stored first one) and the picture's bytes."""
    plan_id = result["structuredContent"]["plan_id"]
    structured = {
        k: v
        for k, v in result["structuredContent"].items()
        if k not in ("plan_id", "solver", "notes", "pictures")
    }
    return {
        "isError": result.get("isError"),
        "kinds": [c["type"] for c in result["content"]],
        "lead": result["content"][0]["text"].replace(plan_id, "ID"),
        "structured": json.loads(json.dumps(structured).replace(plan_id, "ID")),
    }


def test_plan_task_polls_to_the_plain_result(http_server: str, settings: Settings) -> None:
    with Wire(http_server, tasks=True) as tasks, Wire(http_server, tasks=False) as plain:
        args = {"spec": SPEC, "mission": MISSION, "time_limit_s": 30}
        created = tasks.call("plan_mission", args)
        conforms(created, "CreateTaskResult")
        assert created["resultType"] == "task" and created["status"] == "working"
        done = tasks.poll(created["taskId"])
        assert done["status"] == "completed", done
        assert done["resultType"] == "complete"
        conforms(done, "CompletedTask")
        direct = plain.call("plan_mission", args)  # no capability: the plain CallToolResult
        assert direct.get("resultType") == "complete" and "taskId" not in direct
        assert not direct.get("isError"), direct
        assert comparable(done["result"]) == comparable(direct)
        schema = next(
            t["outputSchema"]
            for t in plain.request("tools/list", {})["result"]["tools"]
            if t["name"] == "plan_mission"
        )
        jsonschema.validate(done["result"]["structuredContent"], schema)
        # Another caller (another bearer) does not see the task.
        with Wire(http_server, tasks=True) as other:
            other.http.headers["Authorization"] = "Bearer someone-else-entirely"
            unknown = other.task("tasks/get", created["taskId"])
        assert unknown["error"]["code"] == -32602


def test_unknown_task_and_missing_capability_are_clear_errors(http_server: str) -> None:
    with Wire(http_server, tasks=True) as tasks, Wire(http_server, tasks=False) as plain:
        for method in ("tasks/get", "tasks/cancel"):
            answer = tasks.task(method, "no-such-task")
            assert answer["error"]["code"] == -32602, answer
            assert "no task" in answer["error"]["message"] and "Fix:" in answer["error"]["message"]
        answer = plain.task("tasks/get", "no-such-task")
        assert answer["error"]["code"] == -32021, answer
        assert answer["error"]["data"] == {"requiredCapabilities": {"extensions": {EXTENSION: {}}}}


def test_flight_task_is_created_after_the_gates_and_cancel_lands(slow_sim_server: str) -> None:
    with Wire(slow_sim_server, tasks=True) as tasks:
        plan = tasks.call("plan_mission", {"spec": SPEC, "mission": MISSION, "time_limit_s": 30})
        if plan.get("resultType") == "task":
            plan = tasks.poll(plan["taskId"])["result"]
        plan_id = plan["structuredContent"]["plan_id"]
        # Not confirmed: the gate answers the call plainly, no task is made, nothing flies.
        refused = tasks.call("execute_on_drone", {"plan_id": plan_id})
        assert refused.get("resultType") != "task" and refused["isError"] is True, refused
        # wait=false keeps its plain answer (then flight_status / abort_flight).
        started = tasks.call(
            "execute_on_drone", {"plan_id": plan_id, "confirm": True, "wait": False}
        )
        assert started.get("resultType") == "complete", started
        flight_id = started["structuredContent"]["flight_id"]
        tasks.call("abort_flight", {"flight_id": flight_id})
        # Confirmed, wait=true: a task wraps the flight; cancelling it aborts the flight.
        created = tasks.call("execute_on_drone", {"plan_id": plan_id, "confirm": True})
        conforms(created, "CreateTaskResult")
        flight_id = created["statusMessage"].split()[1]
        ack = tasks.task("tasks/cancel", created["taskId"])
        assert ack["result"]["resultType"] == "complete", ack
        conforms(ack["result"], "CancelTaskResult")
        done = tasks.poll(created["taskId"], limit_s=120)
        assert done["status"] == "cancelled", done
        conforms(done, "CancelledTask")
        report = tasks.call("flight_status", {"flight_id": flight_id})["structuredContent"]
        assert report["status"] == "aborted", report


def test_flight_task_polls_to_the_landed_report_of_the_plain_call(http_server: str) -> None:
    with Wire(http_server, tasks=True) as tasks, Wire(http_server, tasks=False) as plain:
        plan = plain.call("plan_mission", {"spec": SPEC, "mission": MISSION, "time_limit_s": 30})
        plan_id = plan["structuredContent"]["plan_id"]
        direct = plain.call("execute_on_drone", {"plan_id": plan_id, "confirm": True})
        created = tasks.call("execute_on_drone", {"plan_id": plan_id, "confirm": True})
        conforms(created, "CreateTaskResult")
        done = tasks.poll(created["taskId"], limit_s=120)
        conforms(done, "CompletedTask")
        flown, landed = done["result"]["structuredContent"], direct["structuredContent"]
        assert landed["status"] == "completed", landed  # the oracle: a plain wait=true call
        for key in ("status", "plan_id", "backend", "simulated", "satisfied", "complete"):
            assert flown[key] == landed[key], key
        assert flown["violated_ids"] == landed["violated_ids"] == []
        assert flown["flight_id"] in created["statusMessage"]
        assert [c["type"] for c in done["result"]["content"]] == [
            c["type"] for c in direct["content"]
        ]


@pytest.mark.parametrize("fly", [False, True])
def test_the_person_answers_the_dialog_before_a_flight_task_exists(
    fly: bool, http_server: str
) -> None:
    with Wire(http_server, tasks=True, dialog=True) as tasks:
        plan = tasks.call("plan_mission", {"spec": SPEC, "mission": MISSION, "time_limit_s": 30})
        plan_id = tasks.poll(plan["taskId"])["result"]["structuredContent"]["plan_id"]
        asked = tasks.call("execute_on_drone", {"plan_id": plan_id, "confirm": True})
        assert asked["resultType"] == "input_required", asked  # the dialog, not a task
        (key, question), *_ = asked["inputRequests"].items()
        assert question["method"] == "elicitation/create"
        retry: dict[str, Any] = {
            "inputResponses": {key: {"action": "accept", "content": {"fly": fly}}}
        }
        if "requestState" in asked:
            retry["requestState"] = asked["requestState"]
        answered = tasks.call("execute_on_drone", {"plan_id": plan_id, "confirm": True}, **retry)
        if not fly:  # "no": the plain refusal, no task, nothing flies
            assert answered["resultType"] == "complete" and answered["isError"] is True
            assert "taskId" not in answered
            return
        conforms(answered, "CreateTaskResult")
        done = tasks.poll(answered["taskId"], limit_s=120)
        assert done["status"] == "completed", done
        assert done["result"]["structuredContent"]["status"] == "completed"


def test_over_stdio_a_tool_error_completes_the_task_with_the_plain_result(
    script: str, settings: Settings, tmp_path: Path
) -> None:
    """stdio (the one client owns every task): a plan of an unknown mission is a tool error,
    so the task completes (not fails) with exactly the plain call's isError result."""
    env = {**os.environ, "STL_PREFLIGHT_DATA_DIR": str(settings.data_dir)}
    with (
        open(tmp_path / "stderr.log", "w", encoding="utf-8") as errors,
        subprocess.Popen(
            [script, "serve"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=errors,
            env=env,
            text=True,
        ) as server,
    ):
        assert server.stdin is not None and server.stdout is not None
        stdin, stdout = server.stdin, server.stdout

        def request(method: str, params: dict[str, Any], declare: bool) -> Any:
            extensions = {EXTENSION: {}} if declare else {}
            meta = {
                "io.modelcontextprotocol/protocolVersion": VERSION,
                "io.modelcontextprotocol/clientInfo": {"name": "tasks-test", "version": "0"},
                "io.modelcontextprotocol/clientCapabilities": {"extensions": extensions},
            }
            ident = next(_ids)
            message = {"jsonrpc": "2.0", "id": ident, "method": method}
            stdin.write(json.dumps({**message, "params": {**params, "_meta": meta}}) + "\n")
            stdin.flush()
            while True:
                answer = json.loads(stdout.readline())
                if answer.get("id") == ident:
                    return answer

        call = {"name": "plan_mission", "arguments": {"spec": SPEC, "mission": "no-such-map"}}
        try:
            created = request("tools/call", call, declare=True)["result"]
            conforms(created, "CreateTaskResult")
            deadline = time.monotonic() + 60
            while (task := request("tasks/get", {"taskId": created["taskId"]}, True)["result"])[
                "status"
            ] == "working" and time.monotonic() < deadline:
                time.sleep(0.2)
            conforms(task, "CompletedTask")
            plain = request("tools/call", call, declare=False)["result"]
            assert plain["isError"] is True and "no-such-map" in plain["content"][0]["text"]
            assert task["result"]["content"] == plain["content"]
            assert task["result"]["isError"] is True
        finally:
            stdin.close()
            server.terminate()
