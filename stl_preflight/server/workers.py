"""Bounded worker pools for the synchronous core, with cancellation.

The core (parser, reachability, MILP, vehicle links) is synchronous and may run for
minutes. Each tool call runs it on a thread of a fixed-size pool, so a burst of heavy calls
queues instead of starving the server: the event loop keeps answering ``tools/list`` and
resources, and the *light* pool (describe, list, flight status, abort) and the *flight*
pool (flights waiting to land) keep going while the *heavy* pool (decompose, check, plan)
is busy (``core.Core``).

Cancellation: when the client cancels a call or disconnects, the awaiting task is
cancelled; the job's cancel flag is set, so

* a job still in the queue never starts (40 abandoned calls cost nothing once dropped);
* a running job stops at its next progress report: the progress callback raises
  :class:`CallCancelled` (the core reports progress between stages and per piece, which is
  where it can stop cleanly). A job without progress reports runs to its end on its thread,
  but the pool bounds how many such threads exist.

The threads are daemons: a job stuck in the core never keeps the process alive after the
transport closed.
"""

from __future__ import annotations

import asyncio
import logging
import queue
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeVar

import anyio.from_thread
import anyio.lowlevel

from stl_preflight.progress import ProgressFn

log = logging.getLogger("stl_preflight.server")

T = TypeVar("T")
Report = Callable[[float, float | None, str], Any]


class CallCancelled(Exception):
    """Raised inside a worker thread when the client gave up on the call."""


@dataclass
class _Job:
    fn: Callable[[], Any]
    loop: asyncio.AbstractEventLoop
    future: asyncio.Future[Any]
    cancelled: threading.Event = field(default_factory=threading.Event)


class WorkerPool:
    """``size`` daemon threads over one FIFO queue of jobs."""

    def __init__(self, name: str, size: int) -> None:
        if size < 1:
            raise ValueError(f"worker pool {name!r} needs at least one thread, got {size}")
        self.name = name
        self.size = size
        self._queue: queue.SimpleQueue[_Job] = queue.SimpleQueue()
        self._started = False
        self._start_lock = threading.Lock()

    def _start(self) -> None:
        with self._start_lock:
            if self._started:
                return
            for i in range(self.size):
                threading.Thread(target=self._work, name=f"{self.name}-{i}", daemon=True).start()
            self._started = True

    def _work(self) -> None:
        while True:
            job = self._queue.get()
            if job.cancelled.is_set():
                continue
            try:
                result: Any = job.fn()
            except Exception as exc:  # not handled here: the awaiting task re-raises it
                job.loop.call_soon_threadsafe(_settle, job.future, None, exc)
            else:
                job.loop.call_soon_threadsafe(_settle, job.future, result, None)

    async def run(self, fn: Callable[[threading.Event], T], cancelled: threading.Event) -> T:
        """``fn(cancelled)`` on a pool thread; cancelling the caller sets ``cancelled``.

        A job whose flag is set before a thread takes it never starts.
        """
        self._start()
        loop = asyncio.get_running_loop()
        future: asyncio.Future[Any] = loop.create_future()
        self._queue.put(
            _Job(fn=lambda: fn(cancelled), loop=loop, future=future, cancelled=cancelled)
        )
        try:
            result: T = await future
            return result
        finally:
            # Cancelled (client gone) or done: either way the job must not start or go on.
            cancelled.set()


def _settle(future: asyncio.Future[Any], result: Any, exc: BaseException | None) -> None:
    if future.done():
        return
    if exc is not None:
        future.set_exception(exc)
    else:
        future.set_result(result)


def progress_bridge(report: Report, cancelled: threading.Event) -> ProgressFn:
    """A ``ProgressFn`` for a pool thread: forwards to ``report`` on the event loop, stops on cancel.

    Must be made on the event loop (it captures the loop's token).
    """
    token = anyio.lowlevel.current_token()

    def progress(done: float, total: float | None, message: str) -> None:
        if cancelled.is_set():
            raise CallCancelled("the client cancelled the call")
        anyio.from_thread.run(report, done, total, message, token=token)

    return progress
