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
