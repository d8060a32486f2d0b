"""The bounded worker pool: at most ``size`` jobs at once, cancelled jobs stop or never start."""

from __future__ import annotations

import threading
import time
from typing import Any

import anyio
import pytest

from stl_preflight.server.workers import CallCancelled, WorkerPool, progress_bridge

pytestmark = [pytest.mark.anyio, pytest.mark.timeout(60)]


async def test_no_more_than_size_jobs_run_at_once() -> None:
    pool = WorkerPool("t", 2)
    running, peak, lock = 0, 0, threading.Lock()

    def job(cancelled: threading.Event) -> int:
        nonlocal running, peak
        with lock:
            running += 1
            peak = max(peak, running)
        time.sleep(0.05)
        with lock:
            running -= 1
        return 1

    results: list[int] = []

    async def one() -> None:
        results.append(await pool.run(job, threading.Event()))

    async with anyio.create_task_group() as tg:
        for _ in range(8):
            tg.start_soon(one)
    assert results == [1] * 8 and peak == 2


async def test_a_cancelled_call_stops_its_job_at_the_next_progress_report() -> None:
    pool = WorkerPool("t", 1)
    reports: list[float] = []
    stopped = threading.Event()
    started = threading.Event()

    async def report(done: float, total: float | None, message: str) -> None:
        reports.append(done)

    def job(cancelled: threading.Event, progress: Any) -> None:
        started.set()
        try:
            for i in range(10_000):  # 100 s of work unless stopped
                progress(float(i), None, "working")
                time.sleep(0.01)
        except CallCancelled:
            stopped.set()
            raise

    cancelled = threading.Event()
    progress = progress_bridge(report, cancelled)
    with anyio.move_on_after(0.3):
        await pool.run(lambda c: job(c, progress), cancelled)
    assert started.is_set() and reports  # it ran and reported
    assert await anyio.to_thread.run_sync(stopped.wait, 5.0)  # and stopped soon after

    # The pool's one thread is free again: a new job runs at once.
    assert await pool.run(lambda c: "next", threading.Event()) == "next"


async def test_a_job_cancelled_while_queued_never_starts() -> None:
    pool = WorkerPool("t", 1)
    gate = threading.Event()
    ran: list[str] = []

    def blocker(cancelled: threading.Event) -> None:
        gate.wait(5)

    def queued(cancelled: threading.Event) -> None:
        ran.append("queued")

    async with anyio.create_task_group() as tg:
        tg.start_soon(pool.run, blocker, threading.Event())
        await anyio.sleep(0.05)
        with anyio.move_on_after(0.1):
            await pool.run(queued, threading.Event())
        gate.set()
    assert await pool.run(lambda c: "after", threading.Event()) == "after"
    assert ran == []
