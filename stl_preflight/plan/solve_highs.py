"""HiGHS (``highspy``) backend: the matrix is passed directly in CSC form.

One call of :func:`solve_highs` is one MILP solve with a time limit, relative MIP gap,
thread count, an optional warm start (a feasible point from an earlier phase) and a
progress callback fired on every improving incumbent (``kCallbackMipImprovingSolution``).
:func:`race_highs` runs equivalent models side by side and keeps the first answer (a
portfolio, as commercial solvers' concurrent MIP does).
"""

from __future__ import annotations

import dataclasses
import os
import queue
import sys
import threading
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from stl_preflight.errors import SolverError
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.solution import IncumbentFn, SolveOutcome, SolveStatus

_BANNER_LOCK = threading.Lock()
_BANNER_DONE = False


def _new_highs() -> Any:
    """A ``highspy.Highs`` whose one-time start-up banner goes to stderr, not stdout.

    The MCP stdio transport owns stdout; a stray banner there would corrupt it.
    """
    global _BANNER_DONE
    import highspy

    with _BANNER_LOCK:
        if _BANNER_DONE:
            return highspy.Highs()
        sys.stdout.flush()
        try:
            saved = os.dup(1)
        except OSError:  # no real stdout (embedded); nothing to protect
            _BANNER_DONE = True
            return highspy.Highs()
        try:
            os.dup2(2, 1)
            h = highspy.Highs()
        finally:
            os.dup2(saved, 1)
            os.close(saved)
        _BANNER_DONE = True
        return h


_STATUS: dict[str, SolveStatus] = {
    "kOptimal": "optimal",
    "kInfeasible": "infeasible",
    "kUnboundedOrInfeasible": "infeasible",
    "kTimeLimit": "timeout",
    "kSolutionLimit": "feasible",
    "kInterrupt": "timeout",
    "kHighsInterrupt": "timeout",
    "kIterationLimit": "timeout",
    "kObjectiveBound": "feasible",
    "kObjectiveTarget": "feasible",
    "kModelEmpty": "optimal",
}


SYMMETRY_MAX_COLS = 50_000  # larger models skip symmetry detection (see _prepared)


def _prepared(
    model: MilpModel,
    *,
    time_limit_s: float,
    mip_gap: float,
    threads: int,
    start: np.ndarray | None,
    first_solution: bool,
) -> Any:
    """A ``Highs`` holding ``model`` with the options set (not yet run)."""
    import highspy

    h = _new_highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("time_limit", float(max(time_limit_s, 0.01)))
    h.setOptionValue("mip_rel_gap", float(mip_gap))
    if threads > 0:
        h.setOptionValue("threads", int(threads))
    if first_solution:
        h.setOptionValue("mip_max_improving_sols", 1)
    if model.num_cols > SYMMETRY_MAX_COLS:
        # HiGHS 1.16's symmetry detection ignores the time limit and the interrupt: on a
        # 10,000-step plan (130k columns) it ran for minutes past a 20 s limit
        h.setOptionValue("mip_detect_symmetry", False)
    start_idx, index, value = model.csc()
    status = h.passModel(
        model.num_cols,
        model.num_rows,
        int(value.shape[0]),
        1,  # MatrixFormat.kColwise
        int(highspy.ObjSense.kMinimize if model.sense == 1 else highspy.ObjSense.kMaximize),
        float(model.offset),
        model.cost,
        model.col_lo,
        model.col_hi,
        model.row_lo,
        model.row_hi,
        start_idx.astype(np.int32),
        index.astype(np.int32),
        value,
        model.integrality.astype(np.int32),
    )
    if status == highspy.HighsStatus.kError:
        raise SolverError(
            "HiGHS refused the model (passModel failed)",
            fix="this is a bug in the encoder; report it",
        )
    if start is not None:
        sol = highspy.HighsSolution()
        sol.col_value = np.asarray(start, dtype=float).tolist()
        sol.value_valid = True
        h.setSolution(sol)
    return h


def _subscribe(h: Any, model: MilpModel, t0: float, on_incumbent: IncumbentFn | None) -> None:
    if not model.num_binaries or on_incumbent is None:
        return

    def _improving(e: object) -> None:
        out = e.data_out  # type: ignore[attr-defined]
        obj = float(out.objective_function_value)
        on_incumbent(
            obj,
            time.perf_counter() - t0,
            f"incumbent {obj:.6g} (gap {100 * float(out.mip_gap):.2g}%)",
        )

    h.cbMipImprovingSolution.subscribe(_improving)


def _outcome(h: Any, model: MilpModel, t0: float) -> SolveOutcome:
    ms = h.getModelStatus()
    info = h.getInfo()
    name = ms.name if hasattr(ms, "name") else str(ms).split(".")[-1]
    kind: SolveStatus = _STATUS.get(name, "error")
    x = None
    if info.primal_solution_status == 2:  # kSolutionStatusFeasible
        x = np.asarray(h.getSolution().col_value, dtype=float)
    if kind in ("optimal", "feasible") and x is None:
        kind = "error"
    if kind == "timeout" and x is not None:
        kind = "feasible"
    bound = (
        float(info.mip_dual_bound) if model.num_binaries else float(info.objective_function_value)
    )
    gap = float(info.mip_gap) if model.num_binaries else 0.0
    return SolveOutcome(
        status=kind,
        x=x,
        objective=float(info.objective_function_value) if x is not None else None,
        bound=bound if np.isfinite(bound) else None,
        gap=gap if np.isfinite(gap) else None,
        nodes=int(info.mip_node_count) if model.num_binaries else 0,
        time_s=time.perf_counter() - t0,
        solver="highs",
        raw_status=name,
        timed_out=name in ("kTimeLimit", "kInterrupt"),
    )


def solve_highs(
    model: MilpModel,
    *,
    time_limit_s: float,
    mip_gap: float,
    threads: int,
    start: np.ndarray | None = None,
    on_incumbent: IncumbentFn | None = None,
    first_solution: bool = False,
) -> SolveOutcome:
    """Solve ``model`` with HiGHS (a :class:`.solution.Solver`); ``first_solution`` stops at
    the first feasible point."""
    t0 = time.perf_counter()
    h = _prepared(
        model,
        time_limit_s=time_limit_s,
        mip_gap=mip_gap,
        threads=threads,
        start=start,
        first_solution=first_solution,
    )
    _subscribe(h, model, t0, on_incumbent)
    _run_released(h)
    return _outcome(h, model, t0)


def _run_released(h: Any) -> None:
    """Run ``h``, then shut down the task scheduler HiGHS started for this thread.

    HiGHS keeps one task scheduler per calling thread, started by the thread's first solve
    with that solve's ``threads`` (0: HiGHS' automatic count). A later solve on the same
    thread asking for another count fails at once ("Option 'threads' is set to 1 but the
    scheduler has already been initialized to use 2 threads", ``kError``): in a server whose
    pooled threads run plans (``threads=0``) and joint checks (``threads=1``) one after
    another, a check would end "unknown (error)" for no reason of its own. Releasing the
    scheduler after each solve lets every solve start with the count it asked for (the cost
    is starting its worker threads again: about a millisecond).
    """
    import highspy

    try:
        h.run()
    finally:
        highspy.Highs.resetThreadScheduler(False)


def race_highs(
    models: Sequence[MilpModel],
    *,
    time_limit_s: float,
    mip_gap: float,
    on_incumbent: IncumbentFn | None = None,
    first_solution: bool = True,
) -> SolveOutcome:
    """Solve equivalent ``models`` side by side, one HiGHS thread each; the first answer wins.

    The models must have the same feasible set (they may differ in their objective, e.g.
    a feasibility problem with and without a nudge), so whichever racer first finds a
    plan or proves infeasibility answers for all; the others are interrupted. A racer's
    own answer that is not conclusive (time limit, error) waits for the others. Each racer
    runs on a fresh thread with ``threads=1`` (HiGHS keeps one task scheduler per thread,
    so the caller's own solver threads are untouched); incumbent reports are handed to
    ``on_incumbent`` on the calling thread (an MCP progress bridge must run there).
    """
    t0 = time.perf_counter()
    hs = [
        _prepared(
            m,
            time_limit_s=time_limit_s,
            mip_gap=mip_gap,
            threads=1,
            start=None,
            first_solution=first_solution,
        )
        for m in models
    ]
    events: queue.Queue[tuple[str, int, float, float, str]] = queue.Queue()

    def forward(i: int) -> IncumbentFn:
        def put(obj: float, elapsed: float, msg: str) -> None:
            events.put(("incumbent", i, obj, elapsed, msg))

        return put

    for i, (h, m) in enumerate(zip(hs, models, strict=True)):
        h.HandleUserInterrupt = True
        if on_incumbent is not None:
            _subscribe(h, m, t0, forward(i))

    def racer(i: int) -> None:
        try:
            _run_released(hs[i])
        finally:
            events.put(("done", i, 0.0, 0.0, ""))

    threads_ = [threading.Thread(target=racer, args=(i,), daemon=True) for i in range(len(hs))]
    for th in threads_:
        th.start()
    outcomes: dict[int, SolveOutcome] = {}
    winner: int | None = None
    deadline = t0 + time_limit_s
    cancelled = False

    def cancel_rest() -> None:
        for j, h in enumerate(hs):
            if j not in outcomes:
                h.cancelSolve()

    while len(outcomes) < len(hs):
        try:  # a racer past its time limit (HiGHS misses it in some phases) is cancelled
            kind, i, obj, elapsed, msg = events.get(
                timeout=max(deadline - time.perf_counter(), 0.01)
            )
        except queue.Empty:
            if not cancelled:
                cancel_rest()
                cancelled = True
            continue
        if kind == "incumbent":
            if winner is None and on_incumbent is not None:
                on_incumbent(obj, elapsed, msg)
            continue
        threads_[i].join()
        outcomes[i] = _outcome(hs[i], models[i], t0)
        if winner is None and outcomes[i].status in ("optimal", "feasible", "infeasible"):
            winner = i
            cancel_rest()
    for th in threads_:
        th.join()
    if winner is None:  # nobody conclusive: the first racer's answer (a timeout or an error)
        winner = 0
    out = outcomes[winner]
    ref = models[0]  # the caller's model: its objective, not a racer's nudge
    return dataclasses.replace(
        out,
        objective=float(ref.cost @ out.x + ref.offset) if out.x is not None else None,
        bound=out.bound if winner == 0 else None,
        gap=out.gap if winner == 0 else None,
        time_s=time.perf_counter() - t0,
        nodes=int(sum(o.nodes for o in outcomes.values())),
    )
