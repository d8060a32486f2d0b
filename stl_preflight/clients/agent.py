"""The agent loop: translate → check → feedback or plan → fly (sim), driven by an LLM.

    person's command ──▶ model ──tool_use──▶ session.call_tool ──▶ stl-preflight server
                           ▲                                            │
                           └──────────── tool_result (is_error) ◀───────┘

* the model's tools are the server's tools (``tools/list`` → Anthropic tool schemas:
  name, description, the tool's JSON input schema);
* the system prompt is the agent's rules, the server's instructions and the
  ``translate_command`` prompt rendered by the server for the command and mission (the
  map, the spec format, worked examples);
* each ``tool_use`` block becomes ``session.call_tool(name, input)``; the result's text
  goes back as a ``tool_result`` with ``is_error`` set for tool errors, so the model reads
  the error's fix and retries;
* the loop ends when the model answers without a tool call (its text is the answer to the
  person) or after ``max_turns`` model calls.

Safety: the agent flies only on the built-in simulator. A ``tool_use`` of
``execute_on_drone`` with another backend (or any flight with ``fly=False``) is refused
by the loop itself and never reaches the server. Starting the agent with a command counts
as the person's agreement to a simulated flight, so the rules tell the model to pass
``confirm=true`` for ``backend="sim"``.

The model client is ``anthropic.Anthropic`` (sync, called in a worker thread); the key
comes from ``ANTHROPIC_API_KEY`` and the model from ``STL_PREFLIGHT_MODEL`` (default
``DEFAULT_MODEL``). Tests pass a client whose HTTP transport replays canned responses.
"""

from __future__ import annotations

import json
import os
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any, Literal

import anyio
import anyio.to_thread
from mcp import ClientSession
from mcp.shared.exceptions import MCPError
from mcp_types import CallToolResult, ImageContent, ResourceLink, TextContent

from stl_preflight.clients.server import server_session
from stl_preflight.errors import MissingExtraError, PreflightError

DEFAULT_MODEL = "claude-sonnet-4-6"
MODEL_ENV = "STL_PREFLIGHT_MODEL"
KEY_ENV = "ANTHROPIC_API_KEY"
DEFAULT_MAX_TURNS = 12
TOOL_TIMEOUT_S = 900.0

AGENT_RULES = """\
You are the mission assistant of a drone operator, connected to the stl-preflight tools.
The operator gave you the command below for mission {mission}. Work one tool call at a time:

1. Translate the command into a spec in the format below and call decompose_stl with it
   and "mission": "{mission}". On an error, apply the fix it names and call it again.
2. Call check_feasibility with the same spec and mission.
3. If the verdict is infeasible or marginal: do not plan. Answer the operator (no tool
   call) with feedback: what cannot be done, naming each infeasible subformula by its ID
   (e.g. s7) and what it asks for; why, in terms of the map (the blocking regions and when
   they are active, the earliest feasible deadline, an empty target); and one or two
   changes to the command that would make it feasible. Then stop.
4. If the verdict is feasible or pieces_feasible: call plan_mission. {fly_rule}
5. Finish with a short answer to the operator (no tool call): the verdict, the plan and
   {finish}.
"""

FLY_RULE = (
    'Then call execute_on_drone with the plan_id, backend "sim" and confirm true (the operator '
    "agreed to simulated flights by starting you; never use another backend)."
)
NO_FLY_RULE = "Do not call execute_on_drone: the operator asked for a plan only."


class AgentError(PreflightError):
    """The agent cannot start (no API key, no model client) or its model call failed."""


@dataclass(frozen=True)
class ToolCall:
    """One tool call the model asked for, and what came back."""

    name: str
    arguments: dict[str, Any]
    is_error: bool
    text: str
    structured: dict[str, Any] | None = None
    refused_by_agent: bool = False


@dataclass
class AgentRun:
    """What a run of the loop did."""

    command: str
    mission: str
    model: str
    answer: str = ""
    turns: int = 0
    stopped: Literal["answered", "max_turns"] = "answered"
    tool_calls: list[ToolCall] = field(default_factory=list)

    def calls(self, name: str) -> list[ToolCall]:
        return [c for c in self.tool_calls if c.name == name]


Log = Callable[[str], None]


# --------------------------------------------------------------------------- set-up


def model_name(model: str | None = None) -> str:
    """``model``, else ``$STL_PREFLIGHT_MODEL``, else ``DEFAULT_MODEL``."""
    return model or os.environ.get(MODEL_ENV) or DEFAULT_MODEL


def anthropic_client(api_key: str | None = None) -> Any:
    """An ``anthropic.Anthropic`` client; a clear ``AgentError`` when the key is missing."""
    key = api_key or os.environ.get(KEY_ENV)
    if not key:
        raise AgentError(
            f"{KEY_ENV} is not set: the agent loop needs an Anthropic API key to call the model",
            fix=f"export {KEY_ENV}=sk-ant-... (and optionally {MODEL_ENV}=<model>, default "
            f"{DEFAULT_MODEL}); `stl-preflight demo` shows the whole loop without a key (scripted translations)",
            code="no_api_key",
        )
    try:
        import anthropic
    except ImportError as exc:
        raise MissingExtraError("anthropic", "agent") from exc
    return anthropic.Anthropic(api_key=key)


async def tool_schemas(session: ClientSession) -> list[dict[str, Any]]:
    """The server's tools as Anthropic tool definitions."""
    tools = (await session.list_tools()).tools
    return [
        {"name": t.name, "description": t.description or t.name, "input_schema": t.input_schema}
        for t in tools
    ]


async def system_prompt(session: ClientSession, command: str, mission: str, *, fly: bool) -> str:
    """The agent's rules, the server's instructions and the rendered translate_command prompt."""
    prompt = await session.get_prompt("translate_command", {"command": command, "mission": mission})
    translate = "\n\n".join(
        m.content.text for m in prompt.messages if isinstance(m.content, TextContent)
    )
    rules = AGENT_RULES.format(
        mission=mission,
        fly_rule=FLY_RULE if fly else NO_FLY_RULE,
        finish="the post-flight check (flown robustness, violated IDs)"
        if fly
        else "its robustness",
    )
    parts = [rules]
    if session.instructions:
        parts.append("## The server's instructions\n\n" + session.instructions.strip())
    parts.append(translate)
    return "\n\n".join(parts)


# --------------------------------------------------------------------------- the loop


def _block_param(block: Any) -> dict[str, Any]:
    """A response content block as a request parameter (only the fields the API accepts)."""
    if block.type == "text":
        return {"type": "text", "text": block.text}
    if block.type == "tool_use":
        return {"type": "tool_use", "id": block.id, "name": block.name, "input": block.input}
    data: dict[str, Any] = block.model_dump(mode="json", exclude_none=True)
    return data


def _result_text(result: CallToolResult) -> str:
    parts: list[str] = []
    for c in result.content:
        if isinstance(c, TextContent):
            parts.append(c.text)
        elif isinstance(c, ResourceLink):
            parts.append(f"(stored as {c.uri})")
    return "\n".join(parts)


def _result_blocks(result: CallToolResult, text: str, images: bool) -> list[dict[str, Any]]:
    blocks: list[dict[str, Any]] = [{"type": "text", "text": text or "(no text)"}]
    if images:
        blocks += [
            {
                "type": "image",
                "source": {"type": "base64", "media_type": c.mime_type, "data": c.data},
            }
            for c in result.content
            if isinstance(c, ImageContent)
        ]
    return blocks


def _refusal(name: str, arguments: dict[str, Any], fly: bool) -> str | None:
    """Why the loop refuses this call itself (flights other than on sim), or None."""
    if name not in ("execute_on_drone",):
        return None
    if not fly:
        return "Refused by the agent: the operator asked for a plan only; do not fly. Answer now."
    backend = str(arguments.get("backend", "sim"))
    if backend != "sim":
        return (
            f"Refused by the agent: it flies only on the simulator (backend 'sim'), not {backend!r}. "
            'Call execute_on_drone again with backend "sim", or answer without flying.'
        )
    return None


async def call_tool(
    session: ClientSession, name: str, arguments: dict[str, Any], *, fly: bool = True
) -> tuple[ToolCall, CallToolResult | None]:
    """One ``tool_use`` through the session (or refused by the loop's flight rule)."""
    refusal = _refusal(name, arguments, fly)
    if refusal is not None:
        return ToolCall(name, arguments, True, refusal, refused_by_agent=True), None
    try:
        result = await session.call_tool(name, arguments, read_timeout_seconds=TOOL_TIMEOUT_S)
    except MCPError as exc:
        return ToolCall(name, arguments, True, f"MCP error: {exc}"), None
    text = _result_text(result)
    return ToolCall(name, arguments, bool(result.is_error), text, result.structured_content), result


async def run_agent(
    session: ClientSession,
    command: str,
    mission: str,
    *,
    client: Any,
    model: str | None = None,
    max_turns: int = DEFAULT_MAX_TURNS,
    max_tokens: int = 4096,
    fly: bool = True,
    images: bool = False,
    log: Log | None = None,
) -> AgentRun:
    """Run the tool-use loop until the model answers without a tool call or ``max_turns``."""
    if max_turns < 1:
        raise AgentError(f"max_turns must be at least 1, not {max_turns}", fix="use --max-turns 12")
    say = log or (lambda _text: None)
    run = AgentRun(command=command, mission=mission, model=model_name(model))
    tools = await tool_schemas(session)
    system = await system_prompt(session, command, mission, fly=fly)
    messages: list[dict[str, Any]] = [
        {"role": "user", "content": f"Mission {mission}. Command: {command}"}
    ]
    for turn in range(1, max_turns + 1):
        run.turns = turn
        request = partial(
            client.messages.create,
            model=run.model, max_tokens=max_tokens, system=system, tools=tools, messages=messages,
        )  # fmt: skip
        response = await anyio.to_thread.run_sync(request)
        messages.append(
            {"role": "assistant", "content": [_block_param(b) for b in response.content]}
        )
        text = "\n".join(b.text for b in response.content if b.type == "text").strip()
        uses = [b for b in response.content if b.type == "tool_use"]
        if text:
            say(f"[turn {turn}] model: {text}")
        if not uses:
            run.answer = text
            run.stopped = "answered"
            return run
        results = []
        for use in uses:
            arguments = dict(use.input) if isinstance(use.input, dict) else {}
            say(
                f"[turn {turn}] tool_use {use.name} {json.dumps(arguments, ensure_ascii=False)[:300]}"
            )
            call, result = await call_tool(session, use.name, arguments, fly=fly)
            run.tool_calls.append(call)
            first = call.text.splitlines()[0] if call.text else ""
            say(f"[turn {turn}]   → {'ERROR ' if call.is_error else ''}{first[:200]}")
            blocks = (
                _result_blocks(result, call.text, images)
                if result is not None
                else [{"type": "text", "text": call.text}]
            )
            results.append(
                {"type": "tool_result", "tool_use_id": use.id, "content": blocks,
                 "is_error": call.is_error}
            )  # fmt: skip
        messages.append({"role": "user", "content": results})
        run.answer = text
    run.stopped = "max_turns"
    return run


# --------------------------------------------------------------------------- CLI


def main(
    command: str,
    mission: str,
    *,
    model: str | None = None,
    max_turns: int = DEFAULT_MAX_TURNS,
    fly: bool = True,
    data_dir: Path | None = None,
    stream: Any = sys.stdout,
) -> int:
    """``stl-preflight agent``: run the loop against a fresh server; 0 when the model answered."""
    client = anthropic_client()  # fails fast, before the server starts, without a key

    def say(text: str) -> None:
        print(text, file=stream, flush=True)

    try:
        from anthropic import APIError
    except ImportError as exc:
        raise MissingExtraError("anthropic", "agent") from exc

    async def go() -> AgentRun | PreflightError:
        # errors are returned, not raised: raised inside the session they would come out
        # wrapped in the transport's exception group
        async with server_session(data_dir) as session:
            try:
                return await run_agent(
                    session, command, mission, client=client, model=model, max_turns=max_turns,
                    fly=fly, log=say,
                )  # fmt: skip
            except PreflightError as exc:
                return exc
            except APIError as exc:
                return AgentError(
                    f"the model call failed: {exc}",
                    fix=f"check {KEY_ENV}, the model name ({MODEL_ENV}) and the network",
                    code="model_call_failed",
                )

    run = anyio.run(go)
    if isinstance(run, PreflightError):
        raise run
    say("")
    say(f"== answer ({run.model}, {run.turns} turns, {len(run.tool_calls)} tool calls)")
    say(run.answer or "(no answer)")
    if run.stopped == "max_turns":
        say(f"(stopped after --max-turns {max_turns})")
        return 1
    return 0
