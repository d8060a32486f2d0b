"""HiGHS (``highspy``) backend: the matrix is passed directly in CSC form.

One call of :func:`solve_highs` is one MILP solve with a time limit, relative MIP gap,
thread count, an optional warm start (a feasible point from an earlier phase) and a
progress callback fired on every improving incumbent (``kCallbackMipImprovingSolution``).
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from stl_preflight.errors import SolverError
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.solution import SolveOutcome

IncumbentFn = Callable[[float, float, str], None]  # (objective, elapsed_s, message)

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


_STATUS = {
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


def solve_highs(
    model: MilpModel,
    *,
    time_limit_s: float,
    mip_gap: float = 1e-4,
    threads: int = 0,
    start: np.ndarray | None = None,
    on_incumbent: IncumbentFn | None = None,
    first_solution: bool = False,
) -> SolveOutcome:
    """Solve ``model`` with HiGHS; ``first_solution`` stops at the first feasible point."""
    import highspy

    t0 = time.perf_counter()
    h = _new_highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("time_limit", float(max(time_limit_s, 0.01)))
    h.setOptionValue("mip_rel_gap", float(mip_gap))
    if threads > 0:
        h.setOptionValue("threads", int(threads))
    if first_solution:
        h.setOptionValue("mip_max_improving_sols", 1)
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
    incumbents: list[float] = []

    def _improving(e: object) -> None:
        out = e.data_out  # type: ignore[attr-defined]
        obj = float(out.objective_function_value)
        incumbents.append(obj)
        if on_incumbent is not None:
            on_incumbent(
                obj,
                time.perf_counter() - t0,
                f"incumbent {obj:.6g} (gap {100 * float(out.mip_gap):.2g}%)",
            )

    if model.num_binaries:
        h.cbMipImprovingSolution.subscribe(_improving)
    h.run()
    ms = h.getModelStatus()
    info = h.getInfo()
    name = ms.name if hasattr(ms, "name") else str(ms).split(".")[-1]
    kind = _STATUS.get(name, "error")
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
