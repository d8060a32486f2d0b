"""The task store of the Tasks extension (server/tasks.py) without a transport.

Oracles: the extension's JSON Schema (vendored ``tasks-schema.json``) for every state's wire
form, and the state machine of the module docstring (which outcome gives which status).
"""

from __future__ import annotations

import asyncio
import threading
import time
from types import SimpleNamespace

import pytest
from mcp.server.mcpserver.exceptions import ToolError
from mcp.shared.exceptions import MCPError
from mcp_types import CallToolResult, ClientCapabilities, TextContent
from test_server_tasks import conforms

from stl_preflight.server import tasks
from stl_preflight.server.workers import Report

pytestmark = pytest.mark.anyio


async def _ok(report: Report, cancelled: threading.Event) -> CallToolResult:
    await report(1, 2, "half way")
    return CallToolResult(content=[TextContent(type="text", text="done")], is_error=False)


async def _settled(store: tasks.TaskStore, task: tasks.Task) -> dict[str, object]:
    assert task.runner is not None
    await asyncio.wait_for(asyncio.shield(task.runner), 5)
    return store.get(task.owner, task.task_id).wire()


async def test_each_outcome_reads_as_its_status_in_the_schemas_shape() -> None:
    store = tasks.TaskStore()

    async def refused(report: Report, cancelled: threading.Event) -> CallToolResult:
        raise ToolError("the plan was not found. Fix: plan it first")

    async def protocol(report: Report, cancelled: threading.Event) -> CallToolResult:
        raise MCPError(code=-32602, message="bad params")

    async def bug(report: Report, cancelled: threading.Event) -> CallToolResult:
        raise KeyError("oops")

    done = await _settled(store, store.create("me", "plan_mission", _ok))
    assert done["status"] == "completed" and done["statusMessage"] == "done"
    assert done["result"] == {
        "content": [{"type": "text", "text": "done"}],
        "isError": False,
        "resultType": "complete",  # what the plain call answers on the 2026-07-28 wire
    }
    conforms(done, "CompletedTask")
    tool_error = await _settled(store, store.create("me", "plan_mission", refused))
    assert tool_error["status"] == "completed"  # a tool error is a result, not a failure
    assert tool_error["result"] == {  # the plain call's text (the SDK's prefix)
        "content": [
            {
                "type": "text",
                "text": "Error executing tool plan_mission: the plan was not found. "
                "Fix: plan it first",
            }
        ],
        "isError": True,
        "resultType": "complete",
    }
    conforms(tool_error, "CompletedTask")
    failed = await _settled(store, store.create("me", "plan_mission", protocol))
    assert failed["status"] == "failed" and failed["error"] == {
        "code": -32602,
        "message": "bad params",
    }
    conforms(failed, "FailedTask")
    internal = await _settled(store, store.create("me", "plan_mission", bug))
    assert internal["status"] == "failed" and internal["error"]["code"] == -32603  # type: ignore[index]
    conforms(internal, "FailedTask")


async def test_cancel_sets_the_flag_runs_the_abort_and_reads_cancelled() -> None:
    store = tasks.TaskStore()
    aborted = asyncio.Event()

    async def waits(report: Report, cancelled: threading.Event) -> CallToolResult:
        while not cancelled.is_set():
            await asyncio.sleep(0.01)
        await aborted.wait()  # like a flight: it ends once the abort has landed it
        return CallToolResult(content=[TextContent(type="text", text="landed")])

    async def abort() -> None:
        aborted.set()

    task = store.create("me", "plan_mission", waits, on_cancel=abort)
    working = store.get("me", task.task_id).wire("task")
    conforms(working, "CreateTaskResult")
    await store.cancel("me", task.task_id)
    settled = await _settled(store, task)
    assert settled["status"] == "cancelled" and "result" not in settled
    conforms(settled, "CancelledTask")
    assert aborted.is_set()
    await store.cancel("me", task.task_id)  # a finished task: acknowledged, left as it is
    assert store.get("me", task.task_id).status == "cancelled"


async def test_tasks_belong_to_their_caller() -> None:
    store = tasks.TaskStore()
    task = store.create("token:a", "plan_mission", _ok)
    with pytest.raises(MCPError) as refused:
        store.get("token:b", task.task_id)
    assert refused.value.error.code == -32602
    with pytest.raises(MCPError):
        await store.cancel("token:b", task.task_id)
    assert store.get("token:a", task.task_id).task_id == task.task_id
    assert len(task.task_id) == 32  # 128 random bits, hex


async def test_the_store_is_bounded_and_drops_finished_tasks_first_and_after_their_ttl() -> None:
    store = tasks.TaskStore(kept=3, ttl_s=3600)
    first = [store.create("me", "plan_mission", _ok) for _ in range(3)]
    for task in first:
        await _settled(store, task)
    newest = store.create("me", "plan_mission", _ok)  # the oldest finished one makes room
    ids = {t.task_id for t in first[1:]} | {newest.task_id}
    for task_id in ids:
        store.get("me", task_id)
    with pytest.raises(MCPError):
        store.get("me", first[0].task_id)
    await _settled(store, newest)
    expired = tasks.TaskStore(kept=3, ttl_s=0.05)
    old = expired.create("me", "plan_mission", _ok)
    await _settled(expired, old)
    time.sleep(0.1)
    with pytest.raises(MCPError) as gone:
        expired.get("me", old.task_id)
    assert "TTL" in gone.value.error.message


async def test_a_full_store_of_working_tasks_offers_no_more() -> None:
    store = tasks.TaskStore(kept=1)
    release = asyncio.Event()

    async def blocked(report: Report, cancelled: threading.Event) -> CallToolResult:
        await release.wait()
        return CallToolResult(content=[])

    task = store.create("me", "plan_mission", blocked)
    assert not store.has_room()  # the interceptor then answers the call plainly
    release.set()
    await _settled(store, task)
    assert store.has_room()


async def test_progress_is_the_status_message_while_working() -> None:
    store = tasks.TaskStore()
    release = asyncio.Event()

    async def reports(report: Report, cancelled: threading.Event) -> CallToolResult:
        await report(3, 4, "piece s2: solving")
        await release.wait()
        return CallToolResult(content=[TextContent(type="text", text="planned")])

    task = store.create("me", "plan_mission", reports, message="planning")
    assert store.get("me", task.task_id).wire("task")["statusMessage"] == "planning"
    await asyncio.sleep(0.05)
    working = store.get("me", task.task_id).wire()
    assert working["status"] == "working"
    assert working["statusMessage"] == "piece s2: solving (75%)"
    conforms(working, "WorkingTask")
    release.set()
    assert (await _settled(store, task))["statusMessage"] == "planned"


@pytest.mark.parametrize(
    ("version", "extensions", "offered"),
    [
        ("2026-07-28", {tasks.EXTENSION_ID: {}}, True),
        ("2026-07-28", {}, False),
        ("2026-07-28", None, False),
        ("2025-11-25", {tasks.EXTENSION_ID: {}}, False),  # handshake era: core shapes only
    ],
)
def test_only_a_2026_request_that_declares_the_extension_gets_tasks(
    version: str, extensions: dict[str, dict[str, object]] | None, offered: bool
) -> None:
    capabilities = ClientCapabilities(extensions=extensions)
    ctx = SimpleNamespace(
        protocol_version=version, session=SimpleNamespace(client_capabilities=capabilities)
    )
    assert tasks.declares_tasks(ctx) is offered  # type: ignore[arg-type]
