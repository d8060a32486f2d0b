"""How every tool handler runs its core function: worker pools, errors with fixes.

``Core.run`` puts a synchronous ``stl_preflight.tools`` function on a bounded worker pool
(``workers.py``) and bridges its ``progress=`` to the client; ``tool_errors`` turns the
anticipated failures (``PreflightError``, pydantic validation, and what hostile input does
to a recursive numeric core: recursion, memory, overflow) into a ``ToolError`` that says
what went wrong and how to fix it; anything else is a bug and is not caught. Shared by the
planning tools (``app.py``) and the flight tools (``flight_tools.py``).
"""

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Annotated, Any, Literal, TypeVar

from mcp.server.mcpserver import Context
from mcp.server.mcpserver.exceptions import ToolError
from mcp_types import ToolAnnotations
from pydantic import Field, ValidationError

from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError
from stl_preflight.server.arguments import bounded, input_error
from stl_preflight.server.workers import CallCancelled, Report, WorkerPool, progress_bridge

T = TypeVar("T")


def read_only(title: str) -> ToolAnnotations:
    """Annotations of a tool that changes nothing the client can see (caches aside)."""
    return ToolAnnotations(
        title=title, read_only_hint=True, idempotent_hint=True, open_world_hint=False
    )


StrictFlag = Annotated[bool, Field(strict=True)]

# What hostile input (deep nesting, huge numbers) does to a recursive, numeric core, named
# for what it is, with a fix: (message, fix, code).
_RESOURCE_FAILURES: dict[type[Exception], tuple[str, str, str]] = {
    RecursionError: (
        "the input is nested too deeply for this server",
        "write the formula or mission with less nesting (split it into atomic_predicates, "
        "flatten repeated operators)",
        "too_deep",
    ),
    MemoryError: (
        "the input needs more memory than this server has",
        "make the spec or mission smaller (fewer regions, a shorter horizon, fewer repeated "
        "sub-formulas)",
        "too_large",
    ),
    OverflowError: (
        "a number in the input is too large to compute with",
        "use numbers of ordinary size (metres, seconds, steps)",
        "overflow",
    ),
}


@contextmanager
def tool_errors() -> Iterator[None]:
    """Anticipated failures → ``ToolError`` with the actionable text; nothing else is caught."""
    try:
        yield
    except PreflightError as exc:
        raise ToolError(bounded(exc)) from exc
    except ValidationError as exc:
        raise ToolError(str(input_error(exc))) from exc
    except (RecursionError, MemoryError, OverflowError) as exc:
        message, fix, code = next(v for k, v in _RESOURCE_FAILURES.items() if isinstance(exc, k))
        raise ToolError(str(PreflightError(message, fix=fix, code=code))) from exc


class Core:
    """Runs core functions on the server's bounded worker pools (see ``workers.py``).

    ``heavy``: decompose, check, plan; ``light``: describe, list, status, abort and the
    flight gates; ``flight``: execute_on_drone waiting for a landing. ``abort_flight``
    therefore never waits behind a computation or another flight.
    """

    def __init__(self, settings: Settings) -> None:
        self.pools = {
            "heavy": WorkerPool("stl-preflight-heavy", settings.server_workers),
            "light": WorkerPool("stl-preflight-light", settings.server_light_workers),
            # a flight waits (mostly asleep) for its landing: not in the way of the others
            "flight": WorkerPool("stl-preflight-flight", settings.server_light_workers),
        }

    async def run(
        self,
        fn: Callable[..., T],
        /,
        *args: Any,
        pool: Literal["heavy", "light", "flight"] = "heavy",
        ctx: Context | None = None,
        report: Report | None = None,
        cancelled: threading.Event | None = None,
        **kwargs: Any,
    ) -> T:
        """``fn(*args, **kwargs)`` on a pool thread, ``progress=`` forwarded to ``ctx``'s client
        (or to ``report``, a task's, which also brings the task's ``cancelled`` flag)."""
        cancelled = cancelled or threading.Event()
        sink = report if report is not None else ctx.report_progress if ctx is not None else None
        if sink is not None:
            kwargs["progress"] = progress_bridge(sink, cancelled)

        with tool_errors():
            try:
                return await self.pools[pool].run(lambda _: fn(*args, **kwargs), cancelled)
            except CallCancelled as exc:  # a progress report after the client left
                raise ToolError("the call was cancelled") from exc
