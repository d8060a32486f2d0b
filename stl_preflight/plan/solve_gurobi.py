"""Gurobi (``gurobipy``) backend, imported lazily; licence detection.

``gurobipy`` is an optional extra (``pip install 'stl-preflight[gurobi]'``). The licence
bundled with the pip package is size-limited (models over 2000 variables or constraints
fail with error 10010); :func:`licence_status` finds out once per process by optimising a
tiny model that is just over that limit. A size-limited or missing licence raises
:class:`SolverError` with code ``gurobi_size_limited`` / ``gurobi_unavailable``, which
:func:`stl_preflight.plan.solve.solve_model` turns into a fall-back to HiGHS with a note.
"""

from __future__ import annotations

import time
from functools import lru_cache
from typing import Any

import numpy as np

from stl_preflight.errors import SolverError
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.solution import IncumbentFn, SolveOutcome, SolveStatus

_SIZE_LIMIT_ERRNO = 10010


def _gurobipy() -> Any:
    try:
        import gurobipy
    except ImportError as exc:
        raise SolverError(
            "gurobipy is not installed",
            fix="pip install 'stl-preflight[gurobi]' (and a Gurobi licence), or use solver='highs'",
            code="gurobi_unavailable",
        ) from exc
    return gurobipy


@lru_cache(maxsize=1)
def licence_status() -> str:
    """``"full"``, ``"size_limited"``, ``"missing"`` (no gurobipy) or ``"no_licence"``."""
    try:
        gp = _gurobipy()
    except SolverError:
        return "missing"
    try:
        env = gp.Env(empty=True)
        env.setParam("OutputFlag", 0)
        env.start()
        m = gp.Model(env=env)
        x = m.addMVar(2001, lb=0.0, ub=1.0)
        m.setObjective(x.sum())
        m.optimize()
        m.dispose()
        env.dispose()
    except gp.GurobiError as exc:
        if getattr(exc, "errno", None) == _SIZE_LIMIT_ERRNO:
            return "size_limited"
        return "no_licence"
    return "full"


def _csr_matrix(model: MilpModel) -> Any:
    from scipy import sparse  # gurobipy's matrix API takes scipy sparse matrices

    start, index, value = model.csr()
    return sparse.csr_matrix((value, index, start), shape=(model.num_rows, model.num_cols))


def build_gurobi(model: MilpModel, env: Any | None = None) -> tuple[Any, Any]:
    """``(gurobipy.Model, MVar)`` of ``model`` (not optimised)."""
    gp = _gurobipy()
    m = gp.Model(env=env) if env is not None else gp.Model()
    vtype = np.where(model.integrality > 0, gp.GRB.BINARY, gp.GRB.CONTINUOUS)
    x = m.addMVar(model.num_cols, lb=model.col_lo, ub=model.col_hi, vtype=vtype, obj=model.cost)
    m.ObjCon = model.offset
    a = _csr_matrix(model)
    fin_hi = np.isfinite(model.row_hi)
    fin_lo = np.isfinite(model.row_lo)
    eq = fin_hi & fin_lo & (model.row_lo == model.row_hi)
    if eq.any():
        m.addMConstr(a[eq], x, "=", model.row_hi[eq])
    le = fin_hi & ~eq
    if le.any():
        m.addMConstr(a[le], x, "<", model.row_hi[le])
    ge = fin_lo & ~eq
    if ge.any():
        m.addMConstr(a[ge], x, ">", model.row_lo[ge])
    m.ModelSense = gp.GRB.MINIMIZE if model.sense == 1 else gp.GRB.MAXIMIZE
    return m, x


def solve_gurobi(
    model: MilpModel,
    *,
    time_limit_s: float,
    mip_gap: float,
    threads: int,
    start: np.ndarray | None = None,
    on_incumbent: IncumbentFn | None = None,
    first_solution: bool = False,
) -> SolveOutcome:
    """Solve ``model`` with Gurobi (a :class:`.solution.Solver`, as :func:`.solve_highs.solve_highs`)."""
    gp = _gurobipy()
    t0 = time.perf_counter()
    try:
        env = gp.Env(empty=True)
        env.setParam("OutputFlag", 0)
        env.start()
        m, x = build_gurobi(model, env)
        m.Params.TimeLimit = float(max(time_limit_s, 0.01))
        m.Params.MIPGap = float(mip_gap)
        if threads > 0:
            m.Params.Threads = int(threads)
        if first_solution:
            m.Params.SolutionLimit = 1
        if start is not None and model.num_binaries:
            x.Start = np.asarray(start, dtype=float)

        def cb(mod: Any, where: int) -> None:
            if on_incumbent is not None and where == gp.GRB.Callback.MIPSOL:
                obj = float(mod.cbGet(gp.GRB.Callback.MIPSOL_OBJ))
                on_incumbent(obj, time.perf_counter() - t0, f"incumbent {obj:.6g}")

        m.optimize(cb)
    except gp.GurobiError as exc:
        if getattr(exc, "errno", None) == _SIZE_LIMIT_ERRNO:
            raise SolverError(
                f"gurobi licence is size-limited ({model.num_cols} variables, {model.num_rows} constraints)",
                fix="use solver='highs' or install a full Gurobi licence",
                code="gurobi_size_limited",
            ) from exc
        raise SolverError(
            f"gurobi failed: {exc}", fix="use solver='highs'", code="gurobi_unavailable"
        ) from exc
    grb = gp.GRB
    st = m.Status
    has_x = m.SolCount > 0
    statuses: dict[int, SolveStatus] = {
        grb.OPTIMAL: "optimal",
        grb.INFEASIBLE: "infeasible",
        grb.INF_OR_UNBD: "infeasible",
        grb.TIME_LIMIT: "feasible" if has_x else "timeout",
        grb.SOLUTION_LIMIT: "feasible",
        grb.INTERRUPTED: "feasible" if has_x else "timeout",
    }
    kind = statuses.get(st, "feasible" if has_x else "error")
    xv = np.asarray(x.X, dtype=float) if has_x else None
    is_mip = bool(model.num_binaries)
    out = SolveOutcome(
        status=kind,
        x=xv,
        objective=float(m.ObjVal) if has_x else None,
        bound=float(m.ObjBound) if (has_x and is_mip) else None,
        gap=float(m.MIPGap) if (has_x and is_mip) else None,
        nodes=int(m.NodeCount) if is_mip else 0,
        time_s=time.perf_counter() - t0,
        solver="gurobi",
        raw_status=str(st),
        timed_out=st == grb.TIME_LIMIT,
    )
    m.dispose()
    env.dispose()
    return out
