"""The MCP Tasks extension (``io.modelcontextprotocol/tasks``, SEP-2663) for long tool calls.

A client that puts the extension in a ``tools/call``'s per-request capabilities
(``_meta["io.modelcontextprotocol/clientCapabilities"].extensions``, 2026-07-28 wire) may
get a ``CreateTaskResult`` (``resultType: "task"``) instead of the ``CallToolResult``, and
then follows the work with ``tasks/get`` (status, ``statusMessage`` = the latest progress
message, and once terminal the result or the error), stops it with ``tasks/cancel``
(``tasks/update`` is acknowledged: these tasks never ask for input). Only ``plan_mission``
and ``execute_on_drone`` (``wait=true``) become tasks; without the capability nothing
changes, and a handshake-era session never gets one (its results are sieved to the core
shapes).

**Where the task starts.** :class:`TasksExtension` intercepts ``tools/call`` and, when
the client declares the extension, leaves an :class:`Offer` in a context variable; the
tool handler runs as usual (argument checks, for a flight the confirmation dialog, the
approval code and every gate) and only at the point where the long work would start calls
:meth:`Offer.start`, which registers the task and raises :class:`TaskStarted` (an
``MCPError``, the one exception the SDK passes through a tool untouched); the interceptor
answers with the task. So a refusal is the same plain result as without tasks, and a
flight task is created only after the person confirmed: the task wraps the flight, never
the decision to fly.

**State machine** (no ``input_required``)::

    working --(work returns a CallToolResult, isError or not)--> completed (result)
    working --(work raises MCPError / a bug: -32603)-----------> failed    (error)
    working --(tasks/cancel, then the work ends)---------------> cancelled (statusMessage)

Cancel is cooperative and eventually consistent (the spec's ack-then-settle): for a plan it
sets the job's cancel flag, which the planner honours at its next progress report; for a
flight it runs the tool's abort (the vehicle holds and lands) and the task settles once
landed. Whatever ends after a cancel was asked reads ``cancelled``.

**Ownership and lifetime.** A task belongs to its caller: over HTTP the bearer token (its
hash) or, without one, the ``Mcp-Session-Id``; over stdio the one client. Another caller's
task id is answered as unknown (-32602). Task ids are 128-bit random. At most ``kept``
tasks are kept: finished ones past their TTL (``ttl_s`` from creation) are dropped first,
then the oldest finished ones; when every kept task is still working, the next call is
answered plainly (no task). (A call offered a task keeps its offer while the person answers
the flight's dialog, so concurrent calls may exceed ``kept`` by the calls in flight.)
"""

from __future__ import annotations

import asyncio
import hashlib
import logging
import secrets
import threading
import time
from collections.abc import Awaitable, Callable, Sequence
from contextvars import ContextVar
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any, Literal

from mcp.server.context import CallNext, HandlerResult, ServerRequestContext
from mcp.server.extension import Extension, MethodBinding
from mcp.server.mcpserver.exceptions import ToolError
from mcp.shared.exceptions import MCPError
from mcp_types import (
    INTERNAL_ERROR,
    INVALID_PARAMS,
    MISSING_REQUIRED_CLIENT_CAPABILITY,
    CallToolRequestParams,
    CallToolResult,
    RequestParams,
    TextContent,
)
from mcp_types.version import MODERN_PROTOCOL_VERSIONS
from pydantic import Field

from stl_preflight.server.arguments import excerpt
from stl_preflight.server.workers import Report

log = logging.getLogger("stl_preflight.server")

EXTENSION_ID = "io.modelcontextprotocol/tasks"
TASK_TOOLS = frozenset({"plan_mission", "execute_on_drone"})
TTL_S = 3600.0
POLL_MS = 1000
KEPT = 64

Status = Literal["working", "completed", "failed", "cancelled"]
# The long work of a task: (progress report, cancel flag) -> the tool's result.
Work = Callable[[Report, threading.Event], Awaitable[CallToolResult]]


def _iso(t: float) -> str:
    return datetime.fromtimestamp(t, UTC).isoformat().replace("+00:00", "Z")


def declares_tasks(ctx: ServerRequestContext[Any, Any]) -> bool:
    """Whether this 2026-07-28 request's client capabilities include the extension."""
    if ctx.protocol_version not in MODERN_PROTOCOL_VERSIONS:
        return False
    capabilities = ctx.session.client_capabilities
    extensions = capabilities.extensions if capabilities is not None else None
    return extensions is not None and EXTENSION_ID in extensions


def caller(ctx: ServerRequestContext[Any, Any]) -> str:
    """Who owns the tasks of this request (module docstring): token hash, session, or local."""
    request = ctx.request
    headers = getattr(request, "headers", None)
    if headers is None:
        return "local"
    token = headers.get("authorization")
    if token:
        return "token:" + hashlib.sha256(token.encode()).hexdigest()
    session = headers.get("mcp-session-id")
    return f"session:{session}" if session else "local"


@dataclass
class Task:
    """One task's state (module docstring); ``wire()`` is its ``DetailedTask`` form."""

    task_id: str
    owner: str
    tool: str
    created: float
    ttl_s: float
    status: Status = "working"
    message: str | None = None
    updated: float = 0.0
    result: dict[str, Any] | None = None
    error: dict[str, Any] | None = None
    cancel_asked: bool = False
    cancelled: threading.Event = field(default_factory=threading.Event)
    on_cancel: Callable[[], Awaitable[Any]] | None = None
    runner: asyncio.Task[None] | None = None
    aborting: asyncio.Task[None] | None = None

    def wire(self, result_type: str = "complete") -> dict[str, Any]:
        out: dict[str, Any] = {
            "resultType": result_type,
            "taskId": self.task_id,
            "status": self.status,
            "createdAt": _iso(self.created),
            "lastUpdatedAt": _iso(self.updated or self.created),
            "ttlMs": int(self.ttl_s * 1000),
            "pollIntervalMs": POLL_MS,
        }
        if self.message is not None:
            out["statusMessage"] = self.message
        if self.status == "completed":
            out["result"] = self.result
        if self.status == "failed":
            out["error"] = self.error
        return out

    @property
    def finished(self) -> bool:
        return self.status != "working"

    def settle(self, status: Status, message: str | None = None, **payload: Any) -> None:
        if self.cancel_asked:  # whatever ends after a cancel was asked reads cancelled
            status, payload = "cancelled", {}
        self.status = status
        self.message = message if message is not None else self.message
        self.result = payload.get("result")
        self.error = payload.get("error")
        self.updated = time.time()

    async def report(self, done: float, total: float | None, message: str) -> None:
        """The progress callback of the task's job: the message becomes ``statusMessage``."""
        share = f" ({100 * done / total:.0f}%)" if total else ""
        self.message = f"{message}{share}"
        self.updated = time.time()


class TaskStarted(MCPError):
    """Raised by :meth:`Offer.start`: the interceptor answers the call with the task."""

    def __init__(self, task: Task) -> None:
        super().__init__(code=INTERNAL_ERROR, message="task started outside its interceptor")
        self.task = task


class TaskStore:
    """The kept tasks of this server process, by id (bounded, TTL; module docstring)."""

    def __init__(self, *, kept: int = KEPT, ttl_s: float = TTL_S) -> None:
        self.kept = kept
        self.ttl_s = ttl_s
        self._tasks: dict[str, Task] = {}

    def _expire(self) -> None:
        now = time.time()
        for task in list(self._tasks.values()):
            if task.finished and now > task.created + task.ttl_s:
                del self._tasks[task.task_id]

    def _finished(self) -> list[Task]:
        return sorted((t for t in self._tasks.values() if t.finished), key=lambda t: t.created)

    def has_room(self) -> bool:
        """Whether a new task can be kept (fewer than ``kept``, or a finished one to drop)."""
        self._expire()
        return len(self._tasks) < self.kept or bool(self._finished())

    def create(
        self,
        owner: str,
        tool: str,
        work: Work,
        *,
        message: str | None = None,
        on_cancel: Callable[[], Awaitable[Any]] | None = None,
    ) -> Task:
        """Register a task and start ``work`` on the event loop (``tasks/get`` finds it at once)."""
        self._expire()
        finished = self._finished()
        while len(self._tasks) >= self.kept and finished:  # the oldest finished make room
            del self._tasks[finished.pop(0).task_id]
        now = time.time()
        task = Task(
            task_id=secrets.token_hex(16),
            owner=owner,
            tool=tool,
            created=now,
            ttl_s=self.ttl_s,
            message=message,
            on_cancel=on_cancel,
        )
        self._tasks[task.task_id] = task
        task.runner = asyncio.get_running_loop().create_task(_run(task, work))
        return task

    def get(self, owner: str, task_id: str) -> Task:
        """The caller's task ``task_id``; unknown, expired or another caller's: -32602."""
        self._expire()
        task = self._tasks.get(task_id)
        if task is None or task.owner != owner:
            raise MCPError(
                code=INVALID_PARAMS,
                message=f"Failed to retrieve task: there is no task {excerpt(task_id)} of this "
                "caller (unknown, or dropped after its TTL). Fix: use the taskId returned by "
                "tools/call; call the tool again for a new task.",
            )
        return task

    async def cancel(self, owner: str, task_id: str) -> None:
        """Ask the task to stop (module docstring); a finished task is left as it is."""
        task = self.get(owner, task_id)
        if task.finished or task.cancel_asked:
            return
        task.cancel_asked = True
        task.cancelled.set()
        task.message = "cancelling: " + (task.message or "the work stops at its next step")
        task.updated = time.time()
        if task.on_cancel is not None:  # e.g. a flight's abort: it lands in the background
            task.aborting = asyncio.get_running_loop().create_task(_abort(task, task.on_cancel))


async def _abort(task: Task, on_cancel: Callable[[], Awaitable[Any]]) -> None:
    try:
        await on_cancel()
    except ToolError as exc:  # e.g. the flight had just landed: the task settles as it ends
        log.info("task %s: cancel: %s", task.task_id, exc)


async def _run(task: Task, work: Work) -> None:
    try:
        result = await work(task.report, task.cancelled)
    except ToolError as exc:  # the plain call's isError result, in the SDK's words
        text = f"Error executing tool {task.tool}: {exc}"  # (mcpserver/tools/base.py)
        task.settle(
            "completed",
            text,
            result=CallToolResult(
                content=[TextContent(type="text", text=text)], is_error=True
            ).model_dump(by_alias=True, exclude_none=True, mode="json"),
        )
    except MCPError as exc:
        task.settle("failed", exc.error.message, error=exc.error.model_dump(exclude_none=True))
    except Exception:  # the top of a background job: a bug must not leave it working for ever
        log.exception("task %s failed", task.task_id)
        task.settle(
            "failed",
            "internal error",
            error={"code": INTERNAL_ERROR, "message": "internal error (see the server log)"},
        )
    else:
        dumped = result.model_dump(by_alias=True, exclude_none=True, mode="json")
        lead = next((c.text for c in result.content if isinstance(c, TextContent)), None)
        task.settle("completed", lead, result=dumped)


@dataclass
class Offer:
    """The interceptor's permission for this tool call to become a task."""

    store: TaskStore
    owner: str
    tool: str

    def start(
        self,
        work: Work,
        *,
        message: str | None = None,
        on_cancel: Callable[[], Awaitable[Any]] | None = None,
    ) -> None:
        """Create the task for ``work`` and hand it to the interceptor (never returns)."""
        task = self.store.create(self.owner, self.tool, work, message=message, on_cancel=on_cancel)
        raise TaskStarted(task)


_OFFER: ContextVar[Offer | None] = ContextVar("stl_preflight_task_offer", default=None)


def offered() -> Offer | None:
    """The offer of the tool call being handled (None: answer it plainly)."""
    return _OFFER.get()


class TaskIdParams(RequestParams):
    task_id: str = Field(min_length=1, max_length=200)


class UpdateParams(TaskIdParams):
    input_responses: dict[str, Any] = Field(default_factory=dict)


class TasksExtension(Extension):
    """Wires the store into the server: the ``tools/call`` interceptor and ``tasks/*``."""

    identifier = EXTENSION_ID

    def __init__(self, store: TaskStore | None = None) -> None:
        self.store = store or TaskStore()

    async def intercept_tool_call(
        self,
        params: CallToolRequestParams,
        ctx: ServerRequestContext[Any, Any],
        call_next: CallNext,
    ) -> HandlerResult:
        if params.name not in TASK_TOOLS or not declares_tasks(ctx) or not self.store.has_room():
            return await call_next(ctx)
        token = _OFFER.set(Offer(self.store, caller(ctx), params.name))
        try:
            return await call_next(ctx)
        except TaskStarted as started:
            return started.task.wire("task")
        finally:
            _OFFER.reset(token)

    def _owner(self, ctx: ServerRequestContext[Any, Any]) -> str:
        if not declares_tasks(ctx):
            raise MCPError(
                code=MISSING_REQUIRED_CLIENT_CAPABILITY,
                message=f"Missing required client capability: {EXTENSION_ID}. Fix: put it in "
                "the request's _meta clientCapabilities.extensions (2026-07-28).",
                data={"requiredCapabilities": {"extensions": {EXTENSION_ID: {}}}},
            )
        return caller(ctx)

    async def _get(
        self, ctx: ServerRequestContext[Any, Any], params: TaskIdParams
    ) -> HandlerResult:
        return self.store.get(self._owner(ctx), params.task_id).wire()

    async def _update(
        self, ctx: ServerRequestContext[Any, Any], params: UpdateParams
    ) -> HandlerResult:
        self.store.get(self._owner(ctx), params.task_id)  # no task of ours asks for input
        return {"resultType": "complete"}

    async def _cancel(
        self, ctx: ServerRequestContext[Any, Any], params: TaskIdParams
    ) -> HandlerResult:
        await self.store.cancel(self._owner(ctx), params.task_id)
        return {"resultType": "complete"}

    def methods(self) -> Sequence[MethodBinding]:
        modern = frozenset(MODERN_PROTOCOL_VERSIONS)
        return (
            MethodBinding("tasks/get", TaskIdParams, self._get, modern),
            MethodBinding("tasks/update", UpdateParams, self._update, modern),
            MethodBinding("tasks/cancel", TaskIdParams, self._cancel, modern),
        )
