"""The MCP Inspector CLI (pinned) against the console script over stdio.

Needs Node (``npx``). Without it the test is skipped locally, with the reason; in CI
(``CI`` set) a missing ``npx`` is a failure, never a skip.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Any

import pytest

from stl_preflight.config import Settings

pytestmark = [pytest.mark.e2e, pytest.mark.slow, pytest.mark.timeout(600)]

INSPECTOR = "@modelcontextprotocol/inspector@2.12.0"


def npx() -> str:
    found = shutil.which("npx")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("npx (Node 20+) is required in CI for the MCP Inspector test")
        pytest.skip("npx not found: install Node 20+ to run the MCP Inspector CLI test")
    return found


def inspector(script: str, settings: Settings, *args: str, status: int = 0) -> Any:
    """Run the Inspector CLI; its JSON output. ``status``: the expected exit status
    (the CLI exits 5 when a tool result has ``isError: true``)."""
    command = [
        npx(),
        "--yes",
        INSPECTOR,
        "--cli",
        "-e",
        f"STL_PREFLIGHT_DATA_DIR={settings.data_dir}",
        script,
        "serve",
        *args,
    ]
    result = subprocess.run(command, capture_output=True, text=True, timeout=500, check=False)
    assert result.returncode == status, result.stderr[-3000:]
    return json.loads(result.stdout)


def test_inspector_cli_lists_the_tools_and_calls_decompose_stl(
    script: str, settings: Settings, tmp_path: Path
) -> None:
    listed = inspector(script, settings, "--method", "tools/list")
    names = {t["name"] for t in listed["tools"]}
    assert {
        "decompose_stl",
        "describe_mission",
        "list_missions",
        "check_feasibility",
        "plan_mission",
    } <= names
    decompose = next(t for t in listed["tools"] if t["name"] == "decompose_stl")
    assert decompose["annotations"]["readOnlyHint"] is True and "outputSchema" in decompose

    spec = {
        "stl_formula": "G[0,60](!o1 & !o2) & (r1 U[0,30] g1)",
        "atomic_predicates": {"r1": "x >= 5"},
    }
    called = inspector(
        script,
        settings,
        "--method",
        "tools/call",
        "--tool-name",
        "decompose_stl",
        "--tool-args-json",
        json.dumps({"spec": spec, "mission": "school-bus", "level": 1}),
    )
    assert not called.get("isError"), called
    assert [
        (s["id"], s["rule"], s["exact"]) for s in called["structuredContent"]["subformulas"]
    ] == [
        ("s1", "split_always", True),
        ("s2", "split_always", True),
        ("s3", "split_until", False),
        ("s4", "split_until", False),
    ]

    broken = inspector(
        script,
        settings,
        "--method",
        "tools/call",
        "--tool-name",
        "decompose_stl",
        "--tool-arg",
        'spec={"stl_formula": "G[0,10](!o1", "atomic_predicates": {}}',
        "mission=school-bus",
        status=5,
    )
    assert broken["isError"] is True and "never closed" in broken["content"][0]["text"]


CORRIDOR_EMPTY_TARGET = {
    "stl_formula": "G[0,30](r1 | r2) & F[0,30](g2 & r1)",
    "atomic_predicates": {},
}
CORRIDOR_REACH = {"stl_formula": "G[0,30](r1 | r2) & F[0,30](g1)", "atomic_predicates": {}}


def call(script: str, settings: Settings, tool: str, args: dict[str, Any]) -> Any:
    """tools/call through the Inspector; the structured result (the call must succeed)."""
    result = inspector(
        script,
        settings,
        "--sim-time-scale",
        "100",
        "--method",
        "tools/call",
        "--tool-name",
        tool,
        "--tool-args-json",
        json.dumps(args),
    )
    assert not result.get("isError"), result
    return result


def test_inspector_cli_calls_every_tool_and_reads_a_resource_and_a_prompt(
    script: str, settings: Settings
) -> None:
    listed = {t["name"] for t in inspector(script, settings, "--method", "tools/list")["tools"]}
    called: set[str] = set()

    def structured(tool: str, args: dict[str, Any]) -> dict[str, Any]:
        called.add(tool)
        data: dict[str, Any] = call(script, settings, tool, args)["structuredContent"]
        return data

    missions = structured("list_missions", {})
    assert [m["name"] for m in missions["missions"]] == [
        "corridor", "corridor-windy", "half-plane", "half-plane-windy", "school-bus",
    ]  # fmt: skip
    described = structured("describe_mission", {"mission": "corridor"})
    assert described["mission"]["name"] == "corridor" and described["pictures"]
    pieces = structured("decompose_stl", {"spec": CORRIDOR_EMPTY_TARGET, "mission": "corridor"})
    assert [s["id"] for s in pieces["subformulas"]] == ["s1", "s2"]

    checked = call(
        script,
        settings,
        "check_feasibility",
        {"spec": CORRIDOR_EMPTY_TARGET, "mission": "corridor", "pictures": "none"},
    )
    called.add("check_feasibility")
    report = checked["structuredContent"]
    assert report["verdict"] == "infeasible" and report["infeasible_ids"] == ["s2"]
    # small by default: no grid statistics; the stored report is linked as a resource
    assert "grid" not in report
    links = [c for c in checked["content"] if c["type"] == "resource_link"]
    assert [c["uri"] for c in links] == [f"report://{report['report_id']}"]

    stored = inspector(
        script, settings, "--method", "resources/read", "--uri", f"report://{report['report_id']}"
    )
    assert json.loads(stored["contents"][0]["text"])["infeasible_ids"] == ["s2"]
    prompt = inspector(
        script,
        settings,
        "--method",
        "prompts/get",
        "--prompt-name",
        "explain_infeasibility",
        "--prompt-args",
        f"report={report['report_id']}",
    )
    text = prompt["messages"][0]["content"]["text"]
    assert "Infeasible IDs: s2" in text and "F[0,30](g2 & r1)" in text and "Empty target" in text

    plan = structured(
        "plan_mission", {"spec": CORRIDOR_REACH, "mission": "corridor", "time_limit_s": 60}
    )
    assert plan["status"] == "planned" and plan["waypoints"] == []  # details on request
    flight = structured(
        "execute_on_drone", {"plan_id": plan["plan_id"], "backend": "sim", "confirm": True}
    )
    assert flight["status"] == "completed" and flight["satisfied"] is True
    status = structured("flight_status", {"flight_id": flight["flight_id"]})
    assert status["status"] == "completed" and status["violated_ids"] == []
    aborted = structured("abort_flight", {"flight_id": flight["flight_id"]})
    assert aborted["status"] == "completed" and "already finished" in aborted["message"]
    assert called == listed  # every tool, through the Inspector
