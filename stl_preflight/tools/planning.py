"""The ``plan_mission`` tool: a verified MILP trajectory for a spec on a mission.

Plans from the level-``level`` decomposition of the spec (as the SFF paper does; the
rules being exact or conservative, a plan of the pieces satisfies the original; the paper
found the pieces faster to plan with stlpy's encoding, whose ``until`` is quadratic in the
horizon — with ours the original plans about as fast, see ``bench/planning.py``), re-checks the plan with the robustness monitor on the ORIGINAL
spec and the map's obstacles, and stores only an accepted plan (``plan_id``). If the
decomposition is infeasible but was not exact, the original spec is planned too before
saying ``infeasible`` (a conservative rewrite can lose plans). Statuses:

* ``planned``: a plan the monitor accepted (``plan_id`` set, stored);
* ``infeasible``: proven: the relaxed MILP (requirements at the samples only, which every
  plan that is safe on its continuous path meets) has no point with the margin on the
  planning grid; ``no_plan``: the planner's conservative model (continuous-path control
  points, inscribed speed polygons) has no plan, but the relaxation was not proven
  infeasible; ``timeout``: no plan found within ``time_limit_s``;
* ``error``: the solver failed, or its plan was rejected by the monitor (a bug: reported,
  never stored).

Speed (a conversation waits for the answer): the default asks for a *good* plan, not a
proven optimum. The solver finds a first plan, or starts from a stored plan of the same
spec on the same mission (``check_feasibility``'s joint witness, or an earlier
``plan_mission``: :func:`.plan.planner.plan_key`, :mod:`.plan.warmstart`), then improves
it for at most ``Settings.plan_improve_s`` seconds. ``optimal=True`` improves until the
optimum is proven (within ``Settings.plan_mip_gap``) or ``time_limit_s`` runs out. When a
budget or the limit stopped the solver, the headline says which, with the gap.

Just past 500 lines: the tool's result models (the outputSchema) sit beside the one
function that fills them, so a field and the line that sets it are read together.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, Field

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.mission.wind import is_calm, plan_margin, planning_mission
from stl_preflight.plan.budget import BuildTimeout
from stl_preflight.plan.planner import (
    Attempt,
    plan_key,
    plan_pieces,
    plan_record,
    planning_steps,
    relaxed_status,
    solver_stats,
    waypoints,
)
from stl_preflight.plan.problem import OBJECTIVES
from stl_preflight.plan.wind import reserve_note
from stl_preflight.progress import ProgressFn
from stl_preflight.stl.ast import Spec
from stl_preflight.stl.decompose import decompose
from stl_preflight.stl.parser import spec_object
from stl_preflight.stl.printer import to_spec_dict
from stl_preflight.store import RecordIntegrityError, Store
from stl_preflight.tools.common import check_level, picture_path

PlanStatus = Literal["planned", "infeasible", "no_plan", "timeout", "error"]


class Waypoint(BaseModel):
    """One planned sample: time from the start, position, velocity, (input)."""

    t_s: float
    x: float
    y: float
    z: float | None = None
    vx: float
    vy: float
    vz: float | None = None
    ax: float | None = None
    ay: float | None = None
    az: float | None = None


class SolverStats(BaseModel):
    solver: str
    status: str
    time_s: float = Field(description="build + solve, seconds")
    build_s: float
    solve_s: float
    nodes: int
    gap: float | None
    objective: float | None
    variables: int
    binaries: int
    constraints: int
    notes: list[str] = []


class DecompositionInfo(BaseModel):
    level: int
    planned_on: Literal["decomposed", "original"] = Field(
        description="which formula the MILP planned: the level's conjunction of pieces, or the original spec"
    )
    exact: bool = Field(
        description="the pieces are equivalent to the original (else they imply it)"
    )
    subformulas: list[dict[str, Any]] = Field(description="id, text, rule, exact of each piece")


class Comparison(BaseModel):
    """Planning the original spec next to the decomposed one (compare_original=True)."""

    original_status: str
    original_time_s: float
    decomposed_time_s: float
    original_robustness: float | None
    speedup: float | None


class PlanResult(BaseModel):
    """What plan_mission returns."""

    status: PlanStatus
    message: str
    plan_id: str | None = Field(
        None, description="set only for a plan the monitor accepted (stored)"
    )
    mission: str
    objective: str
    robustness: float | None = Field(
        None, description="robustness of the plan on the ORIGINAL spec (step 0)"
    )
    map_robustness: float | None = Field(
        None, description="min distance-like margin to active obstacles"
    )
    min_margin: float = Field(description="the robustness margin the planner demanded")
    completion_step: float | None = Field(
        None, description="objective=earliest: the step of the last eventuality"
    )
    time_step_s: float = Field(description="seconds between waypoints")
    horizon_steps: int = Field(description="mission steps planned")
    waypoints: list[Waypoint] = []
    decomposition: DecompositionInfo
    solver: SolverStats
    approximated: bool = Field(
        False, description="a nonlinear predicate was planned on an inner polyhedral approximation"
    )
    notes: list[str] = []
    comparison: Comparison | None = None
    pictures: list[str] = []


def _as_spec(spec: Spec | Mapping[str, Any] | str, mission: Mission) -> tuple[Spec, dict[str, Any]]:
    if isinstance(spec, Spec):
        raw = to_spec_dict(spec.formula, spec.predicate_dict(), time_unit=spec.time_unit)
        return spec, dict(raw)
    raw = spec_object(spec)
    return parse_for_mission(raw, mission), raw


def _stats(attempt: Attempt) -> SolverStats:
    s = solver_stats(attempt)
    return SolverStats(**{k: s[k] for k in SolverStats.model_fields})


def plan_mission(
    spec: Spec | Mapping[str, Any] | str,
    mission: Mission | Mapping[str, Any] | str | Path,
    level: int = 1,
    objective: str = "min_effort",
    time_limit_s: float | None = None,
    solver: str = "auto",
    *,
    settings: Settings | None = None,
    store: Store | None = None,
    progress: ProgressFn | None = None,
    compare_original: bool = False,
    substeps: int = 1,
    pictures: bool = True,
    optimal: bool = False,
) -> PlanResult:
    """Plan, verify on the original spec, store (see the module docstring).

    ``time_limit_s``: default ``settings.plan_time_limit_s``. ``substeps``: planning steps
    per mission step (a finer planning grid: waypoints every ``time_step_s / substeps``
    seconds; the STL is still evaluated at mission steps). ``optimal``: prove the optimum
    (up to the time limit) instead of improving the first plan for ``plan_improve_s``.
    """
    settings = settings or Settings()
    if time_limit_s is None:
        time_limit_s = settings.plan_time_limit_s
    store = store or Store(settings.db_path)
    t_start = time.perf_counter()
    level = check_level(level)
    if objective not in OBJECTIVES:
        from stl_preflight.errors import SpecError

        raise SpecError(
            f"unknown objective {objective!r}",
            where="objective",
            expected=" | ".join(OBJECTIVES),
            fix="use objective='min_effort' (default), 'max_robustness' or 'earliest'",
            code="bad_objective",
        )
    m = load_mission(mission, settings=settings)
    parsed, raw = _as_spec(spec, m)
    from stl_preflight.mission.geometry import set_size

    dec = decompose(parsed, level, set_size=lambda f: set_size(f, m))
    pieces = [(s.id, s.formula) for s in dec.subformulas]
    original = parsed.formula
    steps = planning_steps(m)
    # wind: plan with the reserve and the margins of mission.wind; verified and stored with m
    plan_m = planning_mission(m)
    margin = plan_margin(m.vehicle, settings.min_robustness_margin)
    # the stored plans (check_feasibility's joint witness, earlier plans) of the same problem
    key = plan_key(parsed, plan_m, margin=margin, substeps=substeps)
    stored = _stored_plans(store, key)
    common: dict[str, Any] = dict(
        check=original,
        time_unit=parsed.time_unit,
        objective=objective,
        margin=margin,
        steps=steps,
        substeps=substeps,
        solver=solver,
        mip_gap=settings.plan_mip_gap,
        threads=settings.solver_threads,
        progress=progress,
        max_variables=settings.max_plan_variables,
        improve_s=None if optimal else settings.plan_improve_s,
    )
    info = DecompositionInfo(
        level=level,
        planned_on="decomposed",
        exact=dec.exact,
        subformulas=[
            {"id": s.id, "text": s.text, "rule": s.rule, "exact": s.exact} for s in dec.subformulas
        ],
    )
    try:
        attempt = plan_pieces(
            pieces, plan_m, time_limit_s=time_limit_s, start_from=[w for _, w in stored], **common
        )
    except BuildTimeout as e:
        return _build_timeout(e, m, objective, margin, steps, substeps, info, t_start)
    planned_on: Literal["decomposed", "original"] = "decomposed"
    notes: list[str] = []
    if attempt.status == "infeasible" and not dec.exact:
        remaining = time_limit_s - (time.perf_counter() - t_start)
        notes.append(
            f"the level-{level} decomposition is infeasible but conservative; planned the original spec instead"
        )
        if remaining > 0.1:
            try:
                attempt = plan_pieces(
                    [("original", original)], plan_m, time_limit_s=remaining, **common
                )
                planned_on = "original"
            except BuildTimeout:
                notes.append("the original spec's model could not be built in the time left")
        else:
            notes.append("no time left to plan the original spec")
    comparison: Comparison | None = None
    other: Attempt | None = None
    if compare_original and planned_on == "decomposed":
        try:
            other = plan_pieces(
                [("original", original)], plan_m, time_limit_s=time_limit_s, **common
            )
        except BuildTimeout:
            notes.append("compare_original: the original spec's model could not be built in time")
    if other is not None:
        comparison = Comparison(
            original_status=other.status,
            original_time_s=round(other.total_s, 4),
            decomposed_time_s=round(attempt.total_s, 4),
            original_robustness=other.robustness,
            speedup=round(other.total_s / attempt.total_s, 3) if attempt.total_s > 0 else None,
        )
    info = info.model_copy(update={"planned_on": planned_on})
    prob = attempt.problem
    base: dict[str, Any] = dict(
        mission=m.name,
        objective=objective,
        min_margin=margin,
        time_step_s=prob.dynamics.dt_s,
        horizon_steps=steps,
        decomposition=info,
        solver=_stats(attempt),
        approximated=prob.approximated,
        comparison=comparison,
    )
    notes.extend(attempt.report.notes)
    if not is_calm(m.vehicle):
        notes.append(reserve_note(m, settings.min_robustness_margin))
    notes.extend(prob.notes)
    x = attempt.x
    if x is None:
        status: PlanStatus
        where = (
            "the original spec"
            if planned_on == "original" or dec.exact
            else f"the level-{level} pieces"
        )
        proof = "infeasible"
        if attempt.status == "infeasible":
            planned = [("original", original)] if planned_on == "original" else pieces
            try:
                proof = relaxed_status(
                    planned,
                    plan_m,
                    time_unit=parsed.time_unit,
                    margin=margin,
                    steps=steps,
                    time_limit_s=max(time_limit_s - (time.perf_counter() - t_start), 0.5),
                    threads=settings.solver_threads,
                    max_variables=settings.max_plan_variables,
                )
            except BuildTimeout:
                proof = "timeout"
        if attempt.status == "infeasible" and proof != "infeasible":
            status = "no_plan"
            message = (
                f"no plan satisfies {where} on mission {m.name!r} with margin {margin:g} on the "
                "continuous path the vehicle flies (the planner's path and speed constraints are "
                "conservative), but the spec is not proven infeasible: "
                + (
                    f"a trajectory meets it at the samples, {prob.dynamics.dt_s:g} s apart"
                    if proof in ("optimal", "feasible")
                    else f"the relaxed check ended with {proof}"
                )
                + "; run check_feasibility for the verdict, or give the plan more room "
                "(wider gaps, a later deadline, substeps=2)"
            )
        elif attempt.status == "infeasible":
            status = "infeasible"
            message = (
                f"no trajectory satisfies {where} on mission {m.name!r} with robustness margin {margin:g} "
                f"within {steps} steps (MILP proven infeasible"
                + (
                    ", on an inner approximation of a nonlinear predicate"
                    if prob.approximated
                    else ""
                )
                + "); run check_feasibility to see which subformulas cannot be met"
            )
        elif attempt.status == "timeout":
            status = "timeout"
            message = (
                f"no plan found within {time_limit_s:g} s; raise time_limit_s, or simplify the spec "
                "(each disjunction, F and U adds binary choices at every step it covers)"
            )
        else:
            status = "error"
            message = f"the solver failed ({attempt.report.outcome.raw_status}); try solver='highs' or another objective"
        return PlanResult(status=status, message=message, notes=notes, **base)
    wps = waypoints(prob, x)
    result_wps = [Waypoint(**w) for w in wps]
    completion = prob.completion_step(x)
    if not attempt.verified:
        return PlanResult(
            status="error",
            message=(
                f"the solver's plan was rejected by the monitor (robustness {attempt.robustness:.4g} on the "
                f"original spec, {attempt.map_robustness} against obstacles); it was not stored — this is a bug"
            ),
            robustness=attempt.robustness,
            map_robustness=attempt.map_robustness,
            notes=notes,
            **base,
        )
    record = plan_record(raw, m, attempt, level=level, objective=objective, steps=steps, key=key)
    plan_id = store.put("plan", record.model_dump())
    pics: list[str] = []
    if pictures:
        pics = _pictures(settings, plan_id, m, attempt, other)
    if attempt.started_from is not None and planned_on == "decomposed":
        notes.insert(
            0, f"started from the stored plan {stored[attempt.started_from][0]} of this spec"
        )
    rho = attempt.robustness if attempt.robustness is not None else float("nan")
    message = (
        f"planned and verified: robustness {rho:.3g} on the original spec (margin {margin:g}), "
        f"{len(wps)} waypoints every {prob.dynamics.dt_s:g} s"
        f"{_stopped_clause(attempt, settings, time_limit_s)}; fly it with "
        f"execute_on_drone(plan_id={plan_id!r})"
    )
    return PlanResult(
        status="planned",
        message=message,
        plan_id=plan_id,
        robustness=attempt.robustness,
        map_robustness=attempt.map_robustness,
        completion_step=completion,
        waypoints=result_wps,
        notes=notes,
        pictures=pics,
        **base,
    )


#: stored plans tried as the first plan (newest first); each costs one completion solve
MAX_STORED_STARTS = 3


def _stored_plans(store: Store, key: str) -> list[tuple[str, list[dict[str, Any]]]]:
    """``(plan_id, waypoints)`` of the newest verified stored plans under ``key``.

    A record that fails its signature (:class:`stl_preflight.store.RecordIntegrityError`)
    is skipped: it is not trusted, so it is not even a starting point.
    """
    out: list[tuple[str, list[dict[str, Any]]]] = []
    for plan_id in reversed(store.ids_where("plan", "key", key)):
        try:
            record = store.get("plan", plan_id)
        except RecordIntegrityError:
            continue
        if record.get("verified") is True and isinstance(record.get("waypoints"), list):
            out.append((plan_id, record["waypoints"]))
        if len(out) >= MAX_STORED_STARTS:
            break
    return out


def _stopped_clause(attempt: Attempt, settings: Settings, time_limit_s: float) -> str:
    """The headline's word on a solve that a budget cut short (empty when none did)."""
    rep = attempt.report
    if rep.outcome.status != "feasible" or not rep.stopped:
        return ""
    gap = rep.outcome.gap
    by = (
        f"its {settings.plan_improve_s:g} s improvement budget"
        if rep.stopped == "improve_budget"
        else f"the {time_limit_s:g} s time limit"
    )
    at = f" at a {100 * gap:.0f} % gap to the best bound" if gap is not None else ""
    return (
        f" (not proven optimal: {by} stopped the solver{at}; optimal=true asks for a proven "
        "optimum)"
    )


def _build_timeout(
    error: BuildTimeout,
    m: Mission,
    objective: str,
    margin: float,
    steps: int,
    substeps: int,
    info: DecompositionInfo,
    t_start: float,
) -> PlanResult:
    """The ``timeout`` result of a model that could not be built within the time limit."""
    took = round(time.perf_counter() - t_start, 4)
    stats = SolverStats(
        solver="none",
        status="timeout",
        time_s=took,
        build_s=took,
        solve_s=0.0,
        nodes=0,
        gap=None,
        objective=None,
        variables=0,
        binaries=0,
        constraints=0,
    )
    return PlanResult(
        status="timeout",
        message=f"{error.message}; {error.fix}",
        mission=m.name,
        objective=objective,
        min_margin=margin,
        time_step_s=m.time_step_s / substeps,
        horizon_steps=steps,
        decomposition=info,
        solver=stats,
        plan_id=None,
        robustness=None,
        map_robustness=None,
        completion_step=None,
        approximated=False,
    )


def _pictures(
    settings: Settings, plan_id: str, m: Mission, attempt: Attempt, other: Attempt | None
) -> list[str]:
    from stl_preflight.plan.pictures import Track, render_plan_png

    def track(label: str, a: Attempt) -> Track | None:
        if a.x is None:
            return None
        return Track.of_plan(label, a.problem, a.x, m)

    tracks = [t for t in (track("plan", attempt),) if t is not None]
    out = [
        str(
            render_plan_png(
                m, tracks, picture_path(settings, f"{plan_id}"), f"{m.name}: plan {plan_id}"
            )
        )
    ]
    if other is not None:
        both = [
            t for t in (track("decomposed", attempt), track("original", other)) if t is not None
        ]
        out.append(
            str(
                render_plan_png(
                    m,
                    both,
                    picture_path(settings, f"{plan_id}-compare"),
                    f"{m.name}: decomposed vs original",
                )
            )
        )
    return out
