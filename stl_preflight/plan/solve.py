"""Solver choice and the two-phase solve: a feasible plan first, then a better one.

Phase 1 solves the model with a zero objective and stops at the first feasible point
(any feasible point is optimal for it), so a plan exists as early as possible. Phase 2
solves the real objective within the remaining time (``warm_start``: from phase 1's
point); the best point found is returned (phase 1's if phase 2 finds nothing better in
time). A model without binaries is an LP and is solved once.

Feasibility solves (the robustness probe, phase 1, a model without objective such as the
joint check's) on HiGHS race two single-thread solves of the same feasible set
(:func:`.solve_highs.race_highs`): the plain zero objective and "use as few literals as
possible" (cost 1 on every binary: in the one-sided encoding a literal only *adds*
constraints, so this pulls the relaxation towards integral, least-committed points). The
two win on different problems (``bench/planning.py``: the nudge halves the corridor and
half-plane probes, the plain one is faster on narrow-passage); the race takes the better
on each. ``threads=1`` (the ``solver_threads`` setting) solves one of them only.

How long to improve (``improve_s``): a conversation needs a verified plan in seconds, and
proving a min-effort optimum can take minutes (the LP bound of a big-M model is weak: on
the bundled missions HiGHS' gap stays near 100 % for 30 s while the incumbent is already
good). So the tool gives phase 2 (and the robustness probe) at most ``improve_s`` seconds
after the first plan; ``None`` improves until the optimum is proven (within ``mip_gap``)
or ``time_limit_s`` runs out. A known feasible point (``start``: a stored plan of the
same spec completed on this model, :mod:`.warmstart`, or the guide's point, :mod:`.guide`)
replaces phase 1 and is phase 2's MIP start; when it already has the robustness column at
its upper bound (within the gap) it is the proven optimum and nothing is solved. The
solver never sees it as more than a candidate, and ``infeasible`` is only ever the
solver's own proof.

``solver``: ``"highs"`` (default backend), ``"gurobi"`` (needs ``gurobipy`` with a full
licence; a size-limited licence — the pip one refuses models over ~2000 variables or
constraints — or a missing package falls back to HiGHS with a note), ``"auto"``
(Gurobi when a full licence is present, else HiGHS).
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from stl_preflight.errors import SolverError
from stl_preflight.plan.model import MilpModel
from stl_preflight.plan.solution import SolveOutcome, Solver
from stl_preflight.progress import ProgressFn

SOLVERS = ("auto", "highs", "gurobi")


@dataclass(frozen=True)
class SolveReport:
    """The final outcome of a (two-phase) solve and how it came about."""

    outcome: SolveOutcome
    solver: str
    phases: tuple[SolveOutcome, ...]
    notes: tuple[str, ...] = field(default_factory=tuple)
    #: what cut the solve short: "" (nothing: optimal within the gap, infeasible, or the
    #: first plan of a feasibility model), "improve_budget" or "time_limit"
    stopped: str = ""

    @property
    def time_s(self) -> float:
        return float(sum(p.time_s for p in self.phases))

    @property
    def nodes(self) -> int:
        return int(sum(p.nodes for p in self.phases))


def _backend(name: str) -> Solver:
    if name == "gurobi":
        from stl_preflight.plan.solve_gurobi import solve_gurobi

        return solve_gurobi
    from stl_preflight.plan.solve_highs import solve_highs

    return solve_highs


def choose_solver(solver: str, model: MilpModel) -> tuple[str, list[str]]:
    """``(backend name, notes)`` for the requested ``solver`` and this model's size."""
    if solver not in SOLVERS:
        raise SolverError(
            f"unknown solver {solver!r}",
            fix="use solver='auto', 'highs' or 'gurobi'",
            code="bad_solver",
        )
    if solver == "highs":
        return "highs", []
    from stl_preflight.plan.solve_gurobi import licence_status

    status = licence_status()
    if status == "full":
        return "gurobi", []
    if status == "size_limited":
        if solver == "auto":
            return "highs", []
        limit = 2000
        if model.num_cols <= limit and model.num_rows <= limit:
            return "gurobi", ["gurobi licence is size-limited; this model fits it"]
        return "highs", [
            f"gurobi licence is size-limited ({model.num_cols} variables, {model.num_rows} "
            f"constraints > {limit}): used HiGHS"
        ]
    if solver == "gurobi":
        return "highs", [f"gurobi is not usable ({status}): used HiGHS"]
    return "highs", []


def solve_model(
    model: MilpModel,
    *,
    solver: str = "auto",
    time_limit_s: float,
    mip_gap: float,
    threads: int,
    progress: ProgressFn | None = None,
    two_phase: bool = True,
    warm_start: bool = False,
    maximize_col: int | None = None,
    improve_s: float | None = None,
    start: NDArray[np.float64] | None = None,
) -> SolveReport:
    """Solve ``model`` (see the module docstring); never raises for infeasible/timeout.

    ``maximize_col``: the objective is "maximise this column" (the robustness variable);
    before phase 1 the column's upper bound is probed with a feasibility solve (see
    :func:`_probe`); a plan there is feasible and optimal at once. ``improve_s``: seconds
    of improvement after the first plan (``None``: until proven or the time limit);
    ``start``: a feasible point of ``model`` known beforehand (replaces phase 1).
    """
    t0 = time.perf_counter()
    name, notes = choose_solver(solver, model)
    backend = _backend(name)

    def say(fraction_s: float, message: str) -> None:
        if progress is not None:
            progress(min(fraction_s, time_limit_s), time_limit_s, message)

    def incumbent(phase: str) -> Callable[[float, float, str], None]:
        def cb(obj: float, elapsed: float, msg: str) -> None:
            say(time.perf_counter() - t0, f"{phase}: {msg}")

        return cb

    def run(m: MilpModel, limit: float, **kw: Any) -> SolveOutcome:
        nonlocal name, backend
        try:
            return backend(m, time_limit_s=limit, mip_gap=mip_gap, threads=threads, **kw)
        except SolverError as exc:
            if name != "gurobi" or exc.code not in ("gurobi_size_limited", "gurobi_unavailable"):
                raise
            notes.append(f"{exc.message}: used HiGHS")
            name, backend = "highs", _backend("highs")
            return backend(m, time_limit_s=limit, mip_gap=mip_gap, threads=threads, **kw)

    def find(m: MilpModel, limit: float, **kw: Any) -> SolveOutcome:
        """A first feasible point of the zero-objective ``m`` (or a proof that there is none)."""
        if name == "highs" and m.num_binaries and threads != 1 and (os.cpu_count() or 1) > 1:
            from stl_preflight.plan.solve_highs import race_highs

            nudged = m.with_cost(m.integrality.astype(float))
            t_race = time.perf_counter()
            out = race_highs([m, nudged], time_limit_s=limit, mip_gap=mip_gap, **kw)
            if out.status != "error":
                return out
            notes.append(f"the HiGHS race failed ({out.raw_status}); solved once instead")
            limit -= time.perf_counter() - t_race
        return run(m, max(limit, 0.05), first_solution=True, **kw)

    phases: list[SolveOutcome] = []
    has_cost = bool(np.any(model.cost != 0.0))
    if model.num_binaries and not has_cost:
        say(0.0, f"solving with {name}")
        out = find(model, time_limit_s, on_incumbent=incumbent("solve"))
        phases.append(out)
        return SolveReport(out, name, tuple(phases), tuple(notes))
    if model.num_binaries == 0 or not two_phase:
        say(0.0, f"solving with {name}")
        out = run(model, time_limit_s, on_incumbent=incumbent("solve"))
        phases.append(out)
        return SolveReport(out, name, tuple(phases), tuple(notes), _stopped(out, None))

    def left() -> float:
        return time_limit_s - (time.perf_counter() - t0)

    if maximize_col is not None:  # not cut by improve_s: a plan here is the proven optimum
        probed = _probe(model, maximize_col, mip_gap, 0.25 * left(), find, say, phases, start)
        if probed is not None:
            return SolveReport(probed, name, tuple(phases), tuple(notes))
    if start is not None:
        first_obj = float(model.cost @ start + model.offset)
        p1 = SolveOutcome(
            status="feasible",
            x=np.asarray(start, dtype=float),
            objective=first_obj,
            bound=None,
            gap=None,
            nodes=0,
            time_s=0.0,
            solver=name,
            raw_status="stored plan",
        )
        say(0.0, f"starting from a stored plan (objective {first_obj:.6g}); improving")
    else:
        say(0.0, f"phase 1 ({name}): looking for a feasible plan")
        p1 = find(model.with_cost(np.zeros(model.num_cols)), left())
        if p1.x is None:
            phases.append(p1)
            return SolveReport(p1, name, tuple(phases), tuple(notes))
        first_obj = float(model.cost @ p1.x + model.offset)
        say(
            time.perf_counter() - t0,
            f"phase 1: feasible plan found (objective {first_obj:.6g}); improving",
        )
    phases.append(p1)
    remaining = left() if improve_s is None else min(left(), improve_s)
    if remaining <= 0.05:
        notes.append("no time left to improve the first feasible plan")
        best = _replace(p1, status="feasible", objective=first_obj, bound=None, gap=None)
        stopped = "time_limit" if left() <= 0.05 else "improve_budget"
        return SolveReport(best, name, tuple(phases), tuple(notes), stopped)
    mip_start = p1.x if (warm_start or start is not None) else None
    if maximize_col is not None:
        return _bisect(
            model,
            maximize_col,
            p1,
            first_obj,
            remaining,
            mip_gap,
            lambda m, limit: run(m, limit, start=mip_start),
            name,
            phases,
            notes,
            _budget_kind(improve_s, left),
        )
    p2 = run(model, remaining, start=mip_start, on_incumbent=incumbent("phase 2"))
    phases.append(p2)
    if p2.x is not None and (p2.objective is None or p2.objective <= first_obj + 1e-9):
        final = p2
    else:
        if p2.status == "error":
            notes.append(f"phase 2 failed ({p2.raw_status}); returning the first feasible plan")
        else:
            notes.append("phase 2 found nothing better in time; returning the first feasible plan")
        final = _replace(
            p1,
            status="feasible",
            objective=first_obj,
            bound=p2.bound,
            gap=_gap(first_obj, p2.bound, model.sense),
        )
    stopped = _stopped(p2, _budget_kind(improve_s, left))
    if final.status == "feasible" and p2.timed_out:
        notes.append(
            "improvement budget reached: best plan found so far (optimality not proven)"
            if stopped == "improve_budget"
            else "time limit reached: best plan found so far (optimality not proven)"
        )
    return SolveReport(final, name, tuple(phases), tuple(notes), stopped)


def _budget_kind(improve_s: float | None, left: Callable[[], float]) -> str:
    """What stops a solve that runs out of time now: the improvement budget or the limit."""
    if improve_s is not None and left() > 0.05:
        return "improve_budget"
    return "time_limit"


def _stopped(out: SolveOutcome, kind: str | None) -> str:
    """``SolveReport.stopped``: ``""`` unless a time budget cut the solve short."""
    if not out.timed_out:
        return ""
    return kind or "time_limit"


def _gap(objective: float, bound: float | None, sense: int) -> float | None:
    """HiGHS' relative gap ``|primal − dual| / |primal|`` of a plan against a dual bound."""
    if bound is None or not np.isfinite(bound):
        return None
    diff = objective - bound if sense == 1 else bound - objective
    return max(diff, 0.0) / max(abs(objective), 1e-9)


def probe_level(model: MilpModel, col: int, mip_gap: float) -> float | None:
    """The least value of column ``col`` that counts as its upper bound ``hi`` within the
    gap: ``hi − tol/2``, ``tol = max(mip_gap·|hi|, 1e-4)`` (:func:`_probe`); ``None`` when
    the column has no finite upper bound above its lower one."""
    hi = float(model.col_hi[col])
    if not np.isfinite(hi) or hi <= float(model.col_lo[col]):
        return None
    tol = max(mip_gap * abs(hi), 1e-4)
    return max(hi - 0.5 * tol, float(model.col_lo[col]))


def _probe(
    model: MilpModel,
    col: int,
    mip_gap: float,
    limit: float,
    find: Callable[..., SolveOutcome],
    say: Callable[[float, str], None],
    phases: list[SolveOutcome],
    start: NDArray[np.float64] | None = None,
) -> SolveOutcome | None:
    """Maximise column ``col`` by a feasibility solve at its upper bound, if that works.

    For a bottleneck objective (``max r`` with ``r`` in every predicate row) the optimum
    often equals the column's upper bound, which the encoder set to what any plan can
    reach (e.g. a goal box's half-width, or the start's distance to an obstacle that must
    always be avoided), and a feasibility MILP is much easier for branch and bound than
    the optimisation. So before phase 1 the solver asks for a plan with
    ``r >= hi − tol/2`` (``tol = max(mip_gap·|hi|, 1e-4)``) within ``limit`` seconds (a
    quarter of the time limit; the improvement budget does not cut it, since what it finds
    is the optimum itself): such a plan is the first feasible plan *and* optimal within
    ``tol``. ``None`` (the probe was proven infeasible
    or ran out of time): the caller goes on with phase 1 and phase 2 (:func:`_bisect`).
    """
    t0 = time.perf_counter()
    lo = probe_level(model, col, mip_gap)
    if lo is None:
        return None
    hi = float(model.col_hi[col])
    if start is not None and float(start[col]) >= lo:  # a known plan already at the bound
        x = np.asarray(start, dtype=float)
        probe = SolveOutcome(
            status="feasible",
            x=x,
            objective=0.0,
            bound=None,
            gap=None,
            nodes=0,
            time_s=0.0,
            solver="start",
            raw_status="start at the bound",
        )
        phases.append(probe)
    else:
        zero = model.with_cost(np.zeros(model.num_cols))
        cols = np.array([col], dtype=np.int64)
        trial = zero.with_col_bounds(cols, np.array([lo]), np.array([hi]))
        say(0.0, f"probing robustness {hi:.4g} (its upper bound)")
        probe = find(trial, limit)
        phases.append(probe)
        if probe.x is None:
            return None
        x = probe.x
    obj = float(model.cost @ x + model.offset)
    say(time.perf_counter() - t0, f"robustness {x[col]:.4g} reaches the bound {hi:.4g}")
    return _replace(
        probe,
        status="optimal",
        objective=obj,
        bound=float(model.cost[col]) * hi,
        gap=(hi - float(x[col])) / max(abs(hi), 1e-9),
    )


def _bisect(
    model: MilpModel,
    col: int,
    p1: SolveOutcome,
    first_obj: float,
    remaining: float,
    mip_gap: float,
    run: Callable[[MilpModel, float], SolveOutcome],
    name: str,
    phases: list[SolveOutcome],
    notes: list[str],
    budget_kind: str,
) -> SolveReport:
    """Maximise column ``col`` after phase 1 (the bound probe of :func:`_probe` failed).

    If phase 1's plan already reaches the bound (within ``tol``) it is optimal; otherwise
    ``max r`` is optimised for ``remaining`` seconds, keeping phase 1's plan as the
    fallback.
    """
    hi = float(model.col_hi[col])
    tol = max(mip_gap * abs(hi), 1e-4)
    if np.isfinite(hi) and float(p1.x[col]) >= hi - tol:  # type: ignore[index]
        return SolveReport(
            _replace(p1, status="optimal", objective=first_obj, bound=float(model.cost[col]) * hi),
            name,
            tuple(phases),
            tuple(notes),
        )
    p2 = run(model, remaining)
    phases.append(p2)
    stopped = _stopped(p2, budget_kind)
    if p2.x is not None and (p2.objective is None or p2.objective <= first_obj + 1e-9):
        return SolveReport(p2, name, tuple(phases), tuple(notes), stopped)
    notes.append("phase 2 found nothing better in time; returning the first feasible plan")
    return SolveReport(
        _replace(
            p1,
            status="feasible",
            objective=first_obj,
            bound=p2.bound,
            gap=_gap(first_obj, p2.bound, model.sense),
        ),
        name,
        tuple(phases),
        tuple(notes),
        stopped,
    )


def _replace(o: SolveOutcome, **changes: object) -> SolveOutcome:
    import dataclasses

    return dataclasses.replace(o, **changes)  # type: ignore[arg-type]
