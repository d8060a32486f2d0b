"""The joint feasibility check: plan the whole conjunction of a decomposition's pieces.

What the per-piece reachability check cannot see (the paper's footnote: pieces feasible
one by one may be infeasible together):

* a plan of the conjunction that the monitor accepts on the original spec → ``feasible``
  with the stored plan as witness (``plan_id``);
* a proven-infeasible MILP → ``infeasible`` with the smallest set of subformula IDs that
  conflict: a deletion filter over the pieces. Every piece is encoded under a switch
  column (fixed to 1 = on, 0 = off; the model is built once); going through the pieces,
  a piece is dropped for good when the rest stays infeasible without it. What remains is
  *irreducible*: infeasible together, feasible without any one of them (each "feasible"
  is a found plan, so minimality is proven unless a re-solve timed out — then it says so);
* a timeout → ``unknown`` (the caller keeps ``pieces_feasible``).

Infeasibility is proven with margin 0 (robustness >= 0), not the planning margin, and on
the *relaxed* model (:func:`.problem.build_problem` ``relaxed``: requirements and
obstacles at the samples only, norm bounds by circumscribed polygons), whose feasible set
contains every plan that meets the pieces on the continuous path; the witness comes from
the planner's conservative model (safe between samples). A spec that is only feasible
with less robustness than the margin, or whose only plans need the room the conservative
path constraints give away, is ``unknown``, never ``infeasible``. A nonlinear predicate
planned on an inner approximation cannot prove infeasibility either (``unknown``).
Infeasible means: on the planning grid (the mission's steps, inputs held per step, exact
discretised dynamics, horizon = the end of the flight).

**One solve, one thread.** Every solve here is a feasibility solve (zero objective, first
feasible point or a proof of none). With ``solver_threads`` at its default (0) the planner
races two single-thread HiGHS variants (:mod:`.solve`: the plain model and "fewest
literals"); the joint check solves the plain one only (``JOINT_THREADS``). Measured on the
joint models of the bundled missions and of the joint-check tests (28 distinct models, one
thread each, same minute): the nudged variant was never faster by more than 0.03 s and
often 1.5-3x slower (corridor 0.43 vs 0.73 s, half-plane 0.36 vs 0.73 s), so its thread
bought nothing and, on two cores shared with other work, halved the plain solve's share of
the machine (corridor's joint check 0.6-1.0 s raced, 0.4-0.5 s alone). An explicit
``solver_threads`` (1, or n > 1 for HiGHS' own parallel search) is passed on unchanged.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from stl_preflight.config import Settings
from stl_preflight.contracts.joint import JointResult, JointStatus
from stl_preflight.errors import BudgetError
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.budget import BuildClock
from stl_preflight.plan.planner import Attempt, plan_key, plan_record, planning_steps, verify
from stl_preflight.plan.problem import PlanProblem, build_problem
from stl_preflight.plan.solve import SolveReport, solve_model
from stl_preflight.stl.ast import Spec
from stl_preflight.stl.decompose import Decomposition
from stl_preflight.stl.printer import to_spec_dict
from stl_preflight.store import Store

#: the thread count of the joint check's solves when ``solver_threads`` is 0 (the default):
#: one plain single-thread solve instead of the race (see the module docstring)
JOINT_THREADS = 1


def _raw(spec: Spec | Mapping[str, Any] | str, parsed: Spec) -> dict[str, Any]:
    if isinstance(spec, Mapping):
        return dict(spec)
    return dict(to_spec_dict(parsed.formula, parsed.predicate_dict(), time_unit=parsed.time_unit))


def joint_feasibility(
    spec: Spec | Mapping[str, Any] | str,
    mission: Mission | Mapping[str, Any] | str | Path,
    decomposition: Decomposition,
    *,
    settings: Settings,
    store: Store | None = None,
    time_limit_s: float,
) -> JointResult:
    """Plan the conjunction of ``decomposition``'s pieces (see the module docstring).

    ``time_limit_s``: the tools pass ``settings.joint_time_limit_s``."""
    t0 = time.perf_counter()
    m = load_mission(mission)
    parsed = parse_for_mission(spec, m)
    tu = parsed.time_unit
    pieces = [(s.id, s.formula) for s in decomposition.subformulas]
    ids = [p[0] for p in pieces]
    steps = planning_steps(m)
    margin = float(settings.min_robustness_margin)
    notes: list[str] = []
    solves = 0

    def left() -> float:
        return time_limit_s - (time.perf_counter() - t0)

    last: list[SolveReport] = []

    def feasible(problem: PlanProblem, on: set[str], limit: float) -> tuple[str, np.ndarray | None]:
        """Solve with the pieces ``on`` (a switchable problem) or all of them (a plain one)."""
        nonlocal solves
        model = problem.model
        if problem.switch_cols:
            cols = np.array([problem.switch_cols[i] for i in ids], dtype=np.int64)
            vals = np.array([1.0 if i in on else 0.0 for i in ids])
            model = model.with_col_bounds(cols, vals, vals)
        model = model.with_cost(np.zeros(model.num_cols))
        rep = solve_model(
            model,
            solver="highs",
            time_limit_s=max(limit, 0.05),
            mip_gap=settings.plan_mip_gap,
            threads=settings.solver_threads or JOINT_THREADS,
        )
        solves += 1
        last[:] = [rep]
        return rep.outcome.status, rep.outcome.x

    def done(status: JointStatus, message: str, **kw: Any) -> JointResult:
        return JointResult(
            status=status,
            message=message,
            time_s=round(time.perf_counter() - t0, 4),
            solves=solves,
            notes=notes,
            **kw,
        )

    def build(with_margin: float, switchable: bool = False, relaxed: bool = False) -> PlanProblem:
        return build_problem(
            pieces,
            m,
            time_unit=tu,
            objective="min_effort",
            margin=with_margin,
            steps=steps,
            switchable=switchable,
            relaxed=relaxed,
            max_variables=settings.max_plan_variables,
            clock=BuildClock.within(left()),
        )

    def search() -> JointResult:
        # 1. a witness with the planning margin (all pieces required: the planner's own model,
        #    which is tighter than the switchable one of the deletion filter)
        prob = build(margin)
        status, x = feasible(prob, set(ids), left())
        if x is not None:
            rho, map_rho = verify(prob, x, decomposition.original, m, tu)
            ok = rho >= -1e-6 and (map_rho is None or map_rho >= -1e-6)
            if ok:
                plans = store or Store(settings.db_path)
                attempt = Attempt(prob, last[0], 0.0, x, rho, map_rho, True)
                record = plan_record(
                    _raw(spec, parsed),
                    m,
                    attempt,
                    level=decomposition.level,
                    objective="feasibility",
                    steps=steps,
                    key=plan_key(parsed, m, margin=margin, substeps=1),
                )
                plan_id = plans.put("plan", record.model_dump())
                return done(
                    "feasible",
                    (
                        f"the pieces {', '.join(ids)} hold together"
                        if len(ids) > 1
                        else f"piece {ids[0]} holds on its own"
                    )
                    + f": plan {plan_id} satisfies the original spec "
                    f"(robustness {rho:.3g})",
                    plan_id=plan_id,
                    robustness=rho,
                )
            return done(
                "unknown",
                f"a joint plan was found but the monitor rejected it on the original spec (robustness {rho:.3g})",
            )
        if status != "infeasible":
            return done(
                "unknown",
                f"the joint check did not finish in {time_limit_s:g} s ({status}); the pieces may still conflict",
            )
        if prob.approximated:
            return done(
                "unknown",
                "the joint MILP is infeasible, but it plans a nonlinear predicate on an inner approximation, "
                "so this proves nothing",
            )

        # 2. prove it without the margin, on the relaxation (samples only, outer polygons)
        status, x = feasible(build(0.0, relaxed=True), set(ids), left())
        if x is not None:
            return done(
                "unknown",
                f"no joint plan with the margin {margin:g} on the continuous path was found, but a "
                "trajectory with robustness >= 0 at the samples exists: the pieces may hold together "
                "only below the margin (too tight to fly safely), or between samples the planner's "
                "conservative path constraints rule it out (a smaller time_step_s would tell)",
            )
        if status != "infeasible":
            return done(
                "unknown",
                f"the margin-free joint check did not finish in {time_limit_s:g} s ({status})",
            )

        # 3. deletion filter (one switchable model: a piece is dropped by fixing its switch to 0)
        prob0 = build(0.0, switchable=True, relaxed=True)
        keep = list(ids)
        minimal = True
        for sid in list(ids):
            trial = set(keep) - {sid}
            if not trial:
                continue
            budget = left() / max(len(keep), 1)
            if budget <= 0.05:
                minimal = False
                notes.append(
                    "time ran out in the deletion filter: the conflicting set may not be minimal"
                )
                break
            status, x = feasible(prob0, trial, budget)
            if status == "infeasible":
                keep = [k for k in keep if k != sid]
            elif x is None:
                minimal = False
                notes.append(f"re-solve without {sid} did not finish: kept it")
        texts = {s.id: s.text for s in decomposition.subformulas}
        listing = "; ".join(f"{k}: {texts[k]}" for k in keep)
        return done(
            "infeasible",
            f"these subformulas cannot all hold together (each is needed for the conflict): {listing}",
            conflict_ids=keep,
            minimal=minimal,
        )

    try:
        return search()
    except BudgetError as e:  # too large, or building ran out of time: no verdict
        return done("unknown", f"the joint check was not run to the end: {e.message}")
