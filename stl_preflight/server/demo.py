"""``stl-preflight demo``: the paper's loop end to end through a real MCP client session.

The demo starts ``python -m stl_preflight serve`` on a temporary data folder, connects to
it with the MCP SDK's ``ClientSession`` over stdio (exactly what Claude Desktop does) and,
on every bundled mission, calls the tools the way an LLM would: ``list_missions``,
``describe_mission`` (the map PNG is saved), then for every example spec of the mission
``decompose_stl`` at levels 0/1/2, ``check_feasibility``, and when the filter passes
``plan_mission`` and ``execute_on_drone`` on the built-in simulator with the post-flight
check. It prints a plain-text table per step with its timing and writes the pictures to
the output folder. No network, no API key.
"""

from __future__ import annotations

import base64
import json
import os
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import anyio
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client
from mcp.shared.exceptions import MCPError
from mcp_types import CallToolResult, ImageContent, TextContent

from stl_preflight.server.tables import decomposition_table, diagnostics_table, table

LONG_CALL_S = 900.0
SIM_TIME_SCALE = (
    100.0  # simulated seconds per wall second: the 30-minute school-bus flight takes 18 s
)
FLIGHT_POLL_S = 2.0
FLIGHT_WAIT_MAX_S = 600.0


@dataclass
class StepResult:
    name: str
    seconds: float
    ok: bool
    detail: str = ""


@dataclass
class Demo:
    """One client session and what the steps produced."""

    session: ClientSession
    out: Path
    stream: TextIO = sys.stdout
    steps: list[StepResult] = field(default_factory=list)
    pictures: list[Path] = field(default_factory=list)

    # ------------------------------------------------------------------ plumbing
    def say(self, text: str = "") -> None:
        print(text, file=self.stream, flush=True)

    def heading(self, text: str) -> None:
        self.say()
        self.say(f"== {text} " + "=" * max(0, 76 - len(text)))

    async def call(self, step: str, tool: str, arguments: dict[str, Any]) -> dict[str, Any] | None:
        """Call ``tool``; record the step; the structured result, or None on a tool error."""
        t0 = time.perf_counter()
        try:
            result = await self.session.call_tool(tool, arguments, read_timeout_seconds=LONG_CALL_S)
        except MCPError as exc:
            self._record(step, t0, ok=False, detail=f"protocol error: {exc}")
            return None
        if result.is_error:
            self._record(step, t0, ok=False, detail=_text(result))
            return None
        self._record(step, t0, ok=True)
        self._save_pictures(step, result)
        data = result.structured_content
        if data is None:
            text = _text(result)
            data = json.loads(text) if text.startswith("{") else {"text": text}
        return data

    def _record(self, step: str, t0: float, *, ok: bool, detail: str = "") -> None:
        seconds = time.perf_counter() - t0
        self.steps.append(StepResult(step, seconds, ok, detail))
        if not ok:
            self.say(f"[{step}] FAILED after {seconds:.2f} s:")
            for line in detail.splitlines():
                self.say(f"    {line}")

    def _save_pictures(self, step: str, result: CallToolResult) -> None:
        images = [c for c in result.content if isinstance(c, ImageContent)]
        for i, image in enumerate(images, start=1):
            stem = "".join(ch if ch.isalnum() or ch in "-_" else "-" for ch in step).strip("-")
            path = self.out / (f"{stem}.png" if len(images) == 1 else f"{stem}-{i}.png")
            path.write_bytes(base64.b64decode(image.data))
            self.pictures.append(path)

    # ------------------------------------------------------------------ steps
    async def list_missions(self) -> list[dict[str, Any]]:
        self.heading("list_missions")
        data = await self.call("list_missions", "list_missions", {})
        missions: list[dict[str, Any]] = [] if data is None else list(data.get("missions", []))
        rows = [
            (
                m["name"],
                m["vehicle"],
                f"{m['horizon_steps']} x {m['time_step_s']:g} s",
                ", ".join(m["examples"]),
            )
            for m in missions
        ]
        self.say(table(("mission", "vehicle", "horizon", "example specs"), rows))
        return missions

    async def describe_mission(self, name: str) -> dict[str, Any] | None:
        self.heading(f"describe_mission {name}")
        data = await self.call(f"{name}-map", "describe_mission", {"mission": name})
        if data is not None:
            self.say(str(data.get("summary", "")))
        return data

    async def decompose(self, mission: str, example: dict[str, Any]) -> None:
        for level in (0, 1, 2):
            self.heading(f"decompose_stl {mission}/{example['name']} level {level}")
            data = await self.call(
                f"{mission}-{example['name']}-decompose-L{level}",
                "decompose_stl",
                {"spec": example["spec"], "mission": mission, "level": level},
            )
            if data is None:
                continue
            if level == 0:
                self.say(f"command:  {' '.join(str(example.get('command', '')).split())}")
                self.say(f"original: {data['original']}")
            self.say(decomposition_table(data))
            if level == 0 and data.get("diagnostics"):
                self.say("lint:")
                self.say(diagnostics_table(data["diagnostics"]))

    async def check(self, mission: str, example: dict[str, Any]) -> dict[str, Any] | None:
        self.heading(f"check_feasibility {mission}/{example['name']}")
        data = await self.call(
            f"{mission}-{example['name']}-check",
            "check_feasibility",
            {"spec": example["spec"], "mission": mission, "level": 1},
        )
        if data is None:
            return None
        pieces = data.get("subformulas") or data.get("pieces") or []
        rows = [(p.get("id"), p.get("verdict"), p.get("text"), _reason(p)) for p in pieces]
        self.say(table(("ID", "verdict", "subformula", "reason"), rows, max_width=90))
        if data.get("summary"):
            self.say(str(data["summary"]))
        expected = example.get("expected")
        verdict = data.get("verdict")
        line = f"verdict: {verdict}"
        if data.get("infeasible_ids"):
            line += f"; infeasible IDs: {', '.join(data['infeasible_ids'])}"
        if expected:
            line += f"  (expected: {expected})"
        self.say(line)
        return data

    async def plan(self, mission: str, example: dict[str, Any]) -> dict[str, Any] | None:
        self.heading(f"plan_mission {mission}/{example['name']}")
        data = await self.call(
            f"{mission}-{example['name']}-plan",
            "plan_mission",
            {"spec": example["spec"], "mission": mission, "level": 1},
        )
        if data is None:
            return None
        rows = [
            (k, _short(data.get(k)))
            for k in ("plan_id", "status", "robustness", "objective", "message")
            if k in data
        ]
        self.say(table(("field", "value"), rows, max_width=100))
        return data

    async def execute(
        self, mission: str, example: dict[str, Any], plan_id: str
    ) -> dict[str, Any] | None:
        self.heading(f"execute_on_drone {mission}/{example['name']} (sim)")
        data = await self.call(
            f"{mission}-{example['name']}-flight",
            "execute_on_drone",
            {"plan_id": plan_id, "backend": "sim", "confirm": True},
        )
        if data is None:
            return None
        waited = 0.0
        while data.get("status") == "in_progress" and waited < FLIGHT_WAIT_MAX_S:
            await anyio.sleep(FLIGHT_POLL_S)
            waited += FLIGHT_POLL_S
            status = await self.call(
                f"{mission}-{example['name']}-flight-status",
                "flight_status",
                {"flight_id": data["flight_id"]},
            )
            if status is None:
                break
            data = status
        keys = (
            "flight_id",
            "status",
            "robustness",
            "satisfied",
            "complete",
            "violated_ids",
            "message",
        )
        rows = [(k, _short(data.get(k))) for k in keys if k in data]
        self.say(table(("field", "value"), rows, max_width=100))
        return data

    async def example(self, mission: str, example: dict[str, Any]) -> None:
        await self.decompose(mission, example)
        report = await self.check(mission, example)
        if report is not None:
            passes = report.get("verdict") in ("feasible", "pieces_feasible")
        else:
            passes = example.get("expected") in ("feasible", "pieces_feasible")
            if passes:
                self.say(
                    "(check_feasibility gave no verdict; planning because the example is expected feasible)"
                )
        if not passes:
            return
        plan = await self.plan(mission, example)
        if plan is None or not plan.get("plan_id"):
            return
        await self.execute(mission, example, str(plan["plan_id"]))

    def summary(self) -> None:
        self.heading("summary")
        rows = [(s.name, f"{s.seconds:.2f}", "ok" if s.ok else "FAILED") for s in self.steps]
        self.say(table(("step", "seconds", "result"), rows))
        failed = [s for s in self.steps if not s.ok]
        total = sum(s.seconds for s in self.steps)
        self.say(f"{len(self.steps)} tool calls in {total:.1f} s, {len(failed)} failed.")
        self.say(f"pictures: {self.out.resolve()} ({len(self.pictures)} PNG files)")


def _text(result: CallToolResult) -> str:
    return "\n".join(c.text for c in result.content if isinstance(c, TextContent))


def _reason(piece: dict[str, Any]) -> str:
    """The plain sentence of a piece's verdict (or its first structured reason)."""
    if piece.get("sentence"):
        return str(piece["sentence"])
    reasons = piece.get("reasons") or []
    return str(reasons[0].get("message", "")) if reasons else ""


def _short(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, (dict, list)):
        return json.dumps(value)
    return "" if value is None else str(value)


async def run_session(out: Path, stream: TextIO = sys.stdout) -> Demo:
    """Start the server, run every step, and return what happened."""
    out.mkdir(parents=True, exist_ok=True)
    with (
        tempfile.TemporaryDirectory(prefix="stl-preflight-demo-") as data_dir,
        open(out / "server.log", "w", encoding="utf-8") as errlog,
    ):
        params = StdioServerParameters(
            command=sys.executable,
            args=[
                "-m",
                "stl_preflight",
                "serve",
                "--data-dir",
                data_dir,
                "--log-level",
                "WARNING",
                "--sim-time-scale",
                str(SIM_TIME_SCALE),
            ],
            env=dict(os.environ),
        )
        async with (
            stdio_client(params, errlog=errlog) as (read, write),
            ClientSession(read, write) as session,
        ):
            await session.initialize()
            demo = Demo(session, out, stream)
            demo.say(f"connected to stl-preflight over stdio (MCP); data folder {data_dir}")
            for mission in await demo.list_missions():
                description = await demo.describe_mission(mission["name"])
                examples = [] if description is None else description["mission"].get("examples", [])
                for example in examples:
                    await demo.example(mission["name"], example)
            demo.summary()
            return demo


def run_demo(out: Path) -> int:
    """The ``demo`` command: 0 when every step worked, 1 otherwise."""
    demo = anyio.run(run_session, out)
    return 0 if all(s.ok for s in demo.steps) else 1
