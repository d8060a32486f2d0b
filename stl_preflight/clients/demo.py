"""``stl-preflight demo``: the paper's loop end to end through a real MCP client session.

The demo starts ``python -m stl_preflight serve`` on a temporary data folder, connects to
it with the MCP SDK's ``ClientSession`` over stdio (what Claude Desktop does) and plays
the SFF framework on every bundled mission, as an LLM client would:

1. the map (``describe_mission``) and an LLM-style translation of a command that cannot
   be done; ``decompose_stl`` gives the pieces their IDs;
2. ``check_feasibility`` → infeasible, with the IDs and reasons; the
   ``explain_infeasibility`` prompt rendered through ``prompts/get`` (what the client's LLM
   receives to write the feedback) and ``repair_spec`` saved next to it;
3. the person's edited command → ``check_feasibility`` passes → ``plan_mission`` (a
   verified plan) → ``execute_on_drone`` on the built-in simulator → the post-flight check
   of the flown trajectory, and the stored flight read back as ``flight://{flight_id}``.

Tables per step with timings; pictures (maps, tubes, plans, flights) and the rendered
prompts are written to the output folder, whose path is printed. No network, no API key.
The translations are the bundled missions' example specs (``examples:`` in their YAML).
"""

from __future__ import annotations

import base64
import json
import sys
import tempfile
import time
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any, TextIO, cast

import anyio
from mcp import ClientSession
from mcp.shared.exceptions import MCPError
from mcp_types import CallToolResult, ImageContent, TextContent

from stl_preflight.clients.server import server_session
from stl_preflight.clients.tables import decomposition_table, table

LONG_CALL_S = 900.0
SIM_TIME_SCALE = 300.0  # simulated seconds per wall second: the 30-minute bus flight takes 6 s
PLAN_TIME_LIMIT_S = 10.0  # the best plan found within this (the first one comes much sooner)
FLIGHT_POLL_S = 1.0
FLIGHT_WAIT_MAX_S = 600.0
PASSES = ("feasible", "pieces_feasible")


@dataclass(frozen=True)
class Story:
    """One mission: a translation that fails, then the person's edited command."""

    mission: str
    infeasible: str  # example spec name: the LLM's translation of the first command
    repaired: str  # example spec name: the translation of the edited command
    edit: str  # what the person changed, after the feedback


STORIES: tuple[Story, ...] = (
    Story("school-bus", "llm-style", "without-g3", "skip g3 today (the bus cannot reach it)"),
    Story("corridor", "g2-in-r1", "correct", "reach g2 in corridor r2 (it is not in r1)"),
    Story("half-plane", "too-soon", "correct", "30 seconds instead of 5 (g1 needs at least 11)"),
)


@dataclass
class StepResult:
    name: str
    seconds: float
    ok: bool
    detail: str = ""


@dataclass
class Outcome:
    """What one story showed (the summary table's row)."""

    mission: str
    first: str = "-"
    repaired: str = "-"
    plan: str = "-"
    flight: str = "-"
    as_expected: bool = True


@dataclass
class Demo:
    """One client session and what the steps produced."""

    session: ClientSession
    out: Path
    stream: TextIO = sys.stdout
    steps: list[StepResult] = field(default_factory=list)
    pictures: list[Path] = field(default_factory=list)
    outcomes: list[Outcome] = field(default_factory=list)

    # ------------------------------------------------------------------ plumbing
    def say(self, text: str = "") -> None:
        print(text, file=self.stream, flush=True)

    def heading(self, text: str) -> None:
        self.say()
        self.say(f"== {text} " + "=" * max(0, 76 - len(text)))

    async def call(
        self, step: str, tool: str, arguments: dict[str, Any], *, pictures_as: str | None = None
    ) -> dict[str, Any] | None:
        """Call ``tool``; record the step; the structured result, or None on a tool error.

        Its pictures are saved as ``<pictures_as or step>.png``.
        """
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
        self._save_pictures(pictures_as or step, result)
        data = result.structured_content
        if data is None:
            text = _text(result)
            data = json.loads(text) if text.startswith("{") else {"text": text}
        return cast("dict[str, Any] | None", data)

    async def prompt(self, step: str, name: str, arguments: dict[str, str]) -> str | None:
        """Render prompt ``name`` through ``prompts/get``; its text, also saved as Markdown."""
        t0 = time.perf_counter()
        try:
            result = await self.session.get_prompt(name, arguments)
        except MCPError as exc:
            self._record(step, t0, ok=False, detail=f"prompts/get {name}: {exc}")
            return None
        self._record(step, t0, ok=True)
        text = "\n\n".join(
            m.content.text for m in result.messages if isinstance(m.content, TextContent)
        )
        (self.out / f"{step}.md").write_text(text + "\n", encoding="utf-8")
        return text

    async def resource(self, step: str, uri: str) -> dict[str, Any] | None:
        t0 = time.perf_counter()
        try:
            result = await self.session.read_resource(uri)
        except MCPError as exc:
            self._record(step, t0, ok=False, detail=f"resources/read {uri}: {exc}")
            return None
        self._record(step, t0, ok=True)
        texts = [c.text for c in result.contents if hasattr(c, "text")]
        data: dict[str, Any] = json.loads(texts[0]) if texts else {}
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
            path = self.out / (f"{step}.png" if len(images) == 1 else f"{step}-{i}.png")
            path.write_bytes(base64.b64decode(image.data))
            self.pictures.append(path)

    # ------------------------------------------------------------------ steps
    async def list_missions(self) -> dict[str, dict[str, Any]]:
        self.heading("list_missions")
        data = await self.call("missions", "list_missions", {})
        missions = [] if data is None else list(data.get("missions", []))
        rows = [
            (m["name"], m["vehicle"], f"{m['horizon_steps']} x {m['time_step_s']:g} s")
            for m in missions
        ]
        self.say(table(("mission", "vehicle", "horizon"), rows))
        return {m["name"]: m for m in missions}

    async def describe(self, name: str) -> dict[str, Any]:
        self.heading(f"{name}: the map (describe_mission)")
        data = await self.call(f"{name}-0-map", "describe_mission", {"mission": name})
        if data is None:
            return {}
        summary = str(data.get("summary", "")).splitlines()
        self.say("\n".join(summary[1:5]))  # workspace, vehicle, start, clock
        regions = data["mission"].get("regions", [])
        self.say(
            f"{len(regions)} regions: " + ", ".join(f"{r['name']} ({r['role']})" for r in regions)
        )
        examples: dict[str, Any] = {e["name"]: e for e in data["mission"].get("examples", [])}
        return examples

    def show_spec(self, title: str, example: dict[str, Any]) -> None:
        self.say(f'{title}: "{" ".join(str(example.get("command", "")).split())}"')
        self.say("LLM's STL:  " + json.dumps(example["spec"], ensure_ascii=False))

    async def decompose(self, step: str, mission: str, spec: dict[str, Any]) -> None:
        data = await self.call(
            step, "decompose_stl", {"spec": spec, "mission": mission, "level": 1}
        )
        if data is not None:
            self.say(f"decompose_stl (level 1): {data['original']}")
            self.say(decomposition_table(data))
            warnings = [d for d in data.get("diagnostics", []) if d.get("severity") != "info"]
            for d in warnings:
                self.say(f"lint {d['severity']} {d['code']}: {d['message']}")

    async def check(self, step: str, mission: str, spec: dict[str, Any]) -> dict[str, Any] | None:
        data = await self.call(
            step, "check_feasibility", {"spec": spec, "mission": mission, "level": 1}
        )
        if data is None:
            return None
        pieces = data.get("subformulas") or []
        rows = [(p.get("id"), p.get("verdict"), p.get("text"), _reason(p)) for p in pieces]
        self.say(table(("ID", "verdict", "subformula", "reason"), rows, max_width=84))
        line = f"verdict: {data.get('verdict')}"
        if data.get("infeasible_ids"):
            line += f"; infeasible IDs: {', '.join(data['infeasible_ids'])}"
        line += f"  ({self.steps[-1].seconds:.1f} s, report://{data.get('report_id')})"
        self.say(line)
        return data

    async def feedback(self, story: Story, report: dict[str, Any], example: dict[str, Any]) -> None:
        """The two feedback prompts, rendered by the server from the stored report."""
        report_id = str(report.get("report_id"))
        command = " ".join(str(example.get("command", "")).split())
        text = await self.prompt(
            f"{story.mission}-3-explain_infeasibility",
            "explain_infeasibility",
            {"report": report_id, "command": command},
        )
        repair = await self.prompt(
            f"{story.mission}-3-repair_spec",
            "repair_spec",
            {"spec": json.dumps(example["spec"]), "report": report_id},
        )
        if text is None:
            return
        self.say(
            f"prompts/get explain_infeasibility(report={report_id}) → the request the client's "
            f"LLM answers with feedback to the person ({len(text.splitlines())} lines"
            + (", full text below" if story is STORIES[0] else "; its findings")
            + "):"
        )
        lines = text.splitlines() if story is STORIES[0] else _section(text, "What cannot be done")
        self.say("\n".join(f"  | {ln}" for ln in lines))
        if repair is not None:
            self.say(
                f"(repair_spec rendered too: {len(repair.splitlines())} lines, saved to "
                f"{self.out / (story.mission + '-3-repair_spec.md')})"
            )

    async def plan(self, step: str, mission: str, spec: dict[str, Any]) -> dict[str, Any] | None:
        data = await self.call(
            step,
            "plan_mission",
            {"spec": spec, "mission": mission, "level": 1, "time_limit_s": PLAN_TIME_LIMIT_S},
        )
        if data is None:
            return None
        solver = data.get("solver") or {}
        rows = [
            ("plan_id", data.get("plan_id")),
            ("status", data.get("status")),
            ("robustness", _short(data.get("robustness"))),
            ("solver", f"{solver.get('solver')} {solver.get('status')}, {solver.get('time_s', 0):.2f} s, "
                       f"{solver.get('binaries')} binaries / {solver.get('variables')} variables"),
            ("message", data.get("message")),
        ]  # fmt: skip
        self.say(f"plan_mission (time_limit_s={PLAN_TIME_LIMIT_S:g}):")
        self.say(table(("field", "value"), rows, max_width=100))
        return data

    async def fly(self, step: str, plan_id: str) -> dict[str, Any] | None:
        data = await self.call(
            step, "execute_on_drone", {"plan_id": plan_id, "backend": "sim", "confirm": True}
        )
        waited = 0.0
        while (
            data is not None and data.get("status") == "in_progress" and waited < FLIGHT_WAIT_MAX_S
        ):
            await anyio.sleep(FLIGHT_POLL_S)
            waited += FLIGHT_POLL_S
            data = await self.call(  # a flight longer than the server's wait: its pictures
                f"{step}-status", "flight_status", {"flight_id": data["flight_id"]},
                pictures_as=step,
            )  # fmt: skip
        if data is None:
            return None
        tele = data.get("telemetry") or {}
        rows = [
            ("flight_id", data.get("flight_id")),
            ("status", data.get("status")),
            ("telemetry", f"{tele.get('samples')} samples over {tele.get('duration_s', 0):g} s, "
                          f"max tracking error {_short(tele.get('max_tracking_error_m'))} m"),
            ("flown robustness", _short(data.get("robustness"))),
            ("satisfied", data.get("satisfied")),
            ("violated_ids", ", ".join(data.get("violated_ids") or []) or "none"),
            ("message", data.get("message")),
        ]  # fmt: skip
        self.say("execute_on_drone (sim, confirm=true) and the post-flight check:")
        self.say(table(("field", "value"), rows, max_width=100))
        return data

    # ------------------------------------------------------------------ a story
    async def story(self, story: Story) -> Outcome:
        outcome = Outcome(story.mission)
        self.outcomes.append(outcome)
        examples = await self.describe(story.mission)
        first, second = examples.get(story.infeasible), examples.get(story.repaired)
        if first is None or second is None:
            self.say(f"mission {story.mission} lacks the example specs of this story")
            outcome.as_expected = False
            return outcome
        m = story.mission

        self.heading(f"{m}: 1. the person's command, the LLM's translation")
        self.show_spec("command", first)
        await self.decompose(f"{m}-1-decompose", m, first["spec"])

        self.heading(f"{m}: 2. check_feasibility")
        report = await self.check(f"{m}-2-check", m, first["spec"])
        if report is None:
            outcome.as_expected = False
            return outcome
        ids = ", ".join(report.get("infeasible_ids") or [])
        outcome.first = f"{report.get('verdict')} ({ids})" if ids else str(report.get("verdict"))
        if report.get("verdict") != "infeasible":
            self.say(f"UNEXPECTED: the demo expected 'infeasible' for {story.infeasible}")
            outcome.as_expected = False

        self.heading(f"{m}: 3. feedback to the person (explain_infeasibility prompt)")
        await self.feedback(story, report, first)

        self.heading(f"{m}: 4. the edited command → check → plan → fly (sim)")
        self.say(f"the person's edit: {story.edit}")
        self.show_spec("command", second)
        repaired = await self.check(f"{m}-4-check", m, second["spec"])
        if repaired is None:
            outcome.as_expected = False
            return outcome
        outcome.repaired = str(repaired.get("verdict"))
        if repaired.get("verdict") not in PASSES:
            self.say(f"UNEXPECTED: the demo expected the edited spec {story.repaired} to pass")
            outcome.as_expected = False
            return outcome
        plan = await self.plan(f"{m}-5-plan", m, second["spec"])
        if plan is None or not plan.get("plan_id"):
            outcome.plan = "-" if plan is None else str(plan.get("status"))
            outcome.as_expected = False
            return outcome
        outcome.plan = f"{plan['plan_id']} (robustness {_short(plan.get('robustness'))})"
        flight = await self.fly(f"{m}-6-flight", str(plan["plan_id"]))
        if flight is None:
            outcome.as_expected = False
            return outcome
        outcome.flight = (
            f"{flight.get('status')}, robustness {_short(flight.get('robustness'))}, "
            f"{'satisfied' if flight.get('satisfied') else 'VIOLATED'}"
        )
        if not flight.get("satisfied"):
            outcome.as_expected = False
        stored = await self.resource(f"{m}-7-flight-record", f"flight://{flight['flight_id']}")
        if stored is not None:
            self.say(
                f"flight://{flight['flight_id']}: stored with {stored.get('telemetry_samples')} "
                "telemetry samples"
            )
        return outcome

    def summary(self, wall_s: float) -> None:
        self.heading("summary: the SFF loop on every bundled mission")
        rows = [(o.mission, o.first, o.repaired, o.plan, o.flight) for o in self.outcomes]
        self.say(
            table(
                ("mission", "LLM translation", "edited command", "plan", "flight on sim"),
                rows,
                max_width=60,
            )
        )
        self.heading("timings")
        rows2 = [(s.name, f"{s.seconds:.2f}", "ok" if s.ok else "FAILED") for s in self.steps]
        self.say(table(("step", "seconds", "result"), rows2))
        failed = [s for s in self.steps if not s.ok]
        unexpected = [o.mission for o in self.outcomes if not o.as_expected]
        self.say(
            f"{len(self.steps)} MCP requests, {len(failed)} failed; {wall_s:.1f} s in all "
            "(server start included)."
        )
        if unexpected:
            self.say(f"UNEXPECTED outcomes on: {', '.join(unexpected)}")
        self.say(
            f"pictures and prompts: {self.out.resolve()} ({len(self.pictures)} PNG, "
            f"{len(list(self.out.glob('*.md')))} prompt files)"
        )

    @property
    def ok(self) -> bool:
        return all(s.ok for s in self.steps) and all(o.as_expected for o in self.outcomes)


def _text(result: CallToolResult) -> str:
    return "\n".join(c.text for c in result.content if isinstance(c, TextContent))


def _section(text: str, title: str) -> list[str]:
    """The lines of the Markdown section ``## title`` (without the heading)."""
    lines = text.splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if ln.strip() == f"## {title}")
    except StopIteration:
        return lines
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    return [ln for ln in lines[start + 1 : end] if ln.strip()]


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


async def run_session(out: Path, stream: TextIO = sys.stdout, *, keep: bool = False) -> Demo:
    """Start the server, play every story, and return what happened.

    The server's data folder (plans, reports, flights) is temporary and removed at the end,
    unless ``keep``: then it is ``out/data`` and stays, so the printed IDs can be opened
    (``stl-preflight fly PLAN_ID --data-dir out/data``, ``serve --data-dir out/data``).
    """
    t0 = time.perf_counter()
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="stl-preflight-demo-") as tmp:
        data_dir = (out / "data") if keep else Path(tmp)
        data_dir.mkdir(parents=True, exist_ok=True)
        async with server_session(
            data_dir,
            extra_args=["--sim-time-scale", str(SIM_TIME_SCALE)],
            errlog=out / "server.log",
        ) as session:
            init = session.server_info  # set by initialize()
            demo = Demo(session, out, stream)
            tools = [t.name for t in (await session.list_tools()).tools]
            prompts = [p.name for p in (await session.list_prompts()).prompts]
            name = f"{init.name} {init.version}" if init is not None else "the server"
            demo.say(
                f"connected to {name} over stdio (MCP), data folder {data_dir}"
                + ("" if keep else " (temporary: --keep keeps it)")
            )
            demo.say(f"tools: {', '.join(tools)}")
            demo.say(f"prompts: {', '.join(prompts)}")
            await demo.list_missions()
            for story in STORIES:
                await demo.story(story)
            demo.summary(time.perf_counter() - t0)
            if keep:
                demo.say(
                    f"data folder kept: {data_dir.resolve()} (e.g. stl-preflight fly PLAN_ID "
                    f"--data-dir {data_dir})"
                )
            return demo


def run_demo(out: Path, *, keep: bool = False) -> int:
    """The ``demo`` command: 0 when every step worked and every story ended as expected."""
    demo = anyio.run(partial(run_session, out, keep=keep))
    return 0 if demo.ok else 1
