"""``check_feasibility``: the reachability-based STL feasibility filter (the SFF), as a tool.

The tool's steps, each timed into ``report.timings``: ``tools.common.prepare`` (the level,
the mission, the spec parsed against it, its level-0/1/2 decomposition), the start
(``Mission.start_with``), lint (:mod:`stl_preflight.mission.lint`), then the reach run
(:class:`stl_preflight.reach.run.FeasibilityRun`: every piece checked with its reasons,
the un-split parents of infeasible conservative pieces re-checked, the overall verdict),
the pictures (:func:`stl_preflight.reach.pictures.draw_pieces`), and, when every piece is
feasible on its own, the joint check: all pieces planned together by the MILP planner
(:mod:`stl_preflight.plan.joint`), the only step that can say ``feasible`` (a plan accepted
on the original spec) or find pieces that cannot hold together. The report is stored.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from functools import partial
from pathlib import Path
from typing import Any

from stl_preflight.config import Settings
from stl_preflight.contracts.joint import JointCheck, JointRecheck
from stl_preflight.mission.lint import lint
from stl_preflight.mission.model import Mission, Start
from stl_preflight.reach.budget import check_horizon
from stl_preflight.reach.cache import ResultCache
from stl_preflight.reach.check import PAST_TIME_METHOD, Outcome
from stl_preflight.reach.pictures import Pictures, draw_pieces
from stl_preflight.reach.progress import CheckProgress
from stl_preflight.reach.report import FeasibilityReport, SubformulaResult
from stl_preflight.reach.run import FeasibilityRun, needs_parent, piece_result
from stl_preflight.reach.solver import ProgressFn, enable_compilation_cache
from stl_preflight.reach.tubes import horizon_steps
from stl_preflight.stl.ast import Spec
from stl_preflight.stl.decompose import Decomposition, decompose
from stl_preflight.store import Store
from stl_preflight.tools.common import picture_path, prepare

__all__ = ["Pictures", "check_feasibility"]


@contextmanager
def timed(timings: dict[str, float], key: str) -> Iterator[None]:
    """Add the wall-clock seconds of the ``with`` body to ``timings[key]``."""
    t = time.perf_counter()
    try:
        yield
    finally:
        timings[key] = timings.get(key, 0.0) + time.perf_counter() - t


def check_feasibility(
    spec: Mapping[str, Any] | str | Spec,
    mission: str | Mapping[str, Any] | Mission,
    level: int = 1,
    start: Mapping[str, float] | None = None,
    *,
    settings: Settings,
    store: Store | None = None,
    progress: ProgressFn | None = None,
    pictures: Pictures = "infeasible",
) -> FeasibilityReport:
    """Check every subformula of ``spec`` on ``mission`` from its start (or ``start``)."""
    timings: dict[str, float] = {}
    t_all = time.perf_counter()
    with timed(timings, "parse_s"):  # level, mission, spec and its decomposition
        m, sp, dec = prepare(spec, mission, level, settings=settings)
        x0 = m.start_with(start)
    with timed(timings, "lint_s"):
        diagnostics = lint(sp, m)

    if settings.reach_cache:
        enable_compilation_cache(Path(settings.data_dir) / "jax-cache")
    n = len(dec.subformulas)
    tracker = CheckProgress(progress, n)
    chunks = tracker.chunk if progress is not None else None
    cache = ResultCache(store, enabled=settings.reach_cache)
    run = FeasibilityRun(m, sp, x0, settings, cache, chunks)
    for sub in dec.subformulas:
        check_horizon(
            horizon_steps(sub.formula, run.context("position")), settings.max_horizon_steps, sub.id
        )

    results: list[SubformulaResult] = []
    outcomes: dict[str, Outcome] = {}
    with timed(timings, "pieces_s"):
        for i, sub in enumerate(dec.subformulas):
            tracker.piece(i, sub.id, f"checking {sub.id}: {sub.text}")
            outcomes[sub.id] = run.check_piece(sub.formula)
            results.append(piece_result(sub, outcomes[sub.id]))

    parents = []
    with timed(timings, "parents_s"):
        tracker.piece(n, "re-check", "re-checking parents of infeasible pieces, drawing pictures")
        for i, sub in enumerate(dec.subformulas):
            if needs_parent(sub, results[i]):
                parent, results[i] = run.parent_check(sub, results[i])
                parents.append(parent)

    with timed(timings, "pictures_s"):
        path_for = partial(picture_path, settings)
        results, picture_paths = draw_pieces(run, dec, results, outcomes, pictures, path_for)

    report = run.report(dec, results, parents, diagnostics, picture_paths)
    if settings.joint_check and (report.verdict == "pieces_feasible" or _past_only(report)):
        tracker.piece(n, "joint", "planning all pieces together (joint check)")
        with timed(timings, "joint_s"):
            joint = _joint_check(sp, m, x0, dec, settings=settings, store=store)
            report = _apply_joint(report, joint)
    timings["total_s"] = time.perf_counter() - t_all
    report.timings = {k: round(v, 4) for k, v in timings.items()}
    if store is not None:
        report.report_id = store.put("report", report.model_dump())
    tracker.finish(f"verdict: {report.verdict}")
    return report


def _joint_check(
    spec: Spec,
    mission: Mission,
    x0: Mapping[str, float],
    dec: Decomposition,
    *,
    settings: Settings,
    store: Store | None,
) -> JointCheck:
    """Plan every piece together: the joint witness (or conflict) the per-piece BRTs cannot see.

    A plan accepted by the monitor on the original spec proves ``feasible``. A proven-
    infeasible MILP of the decomposed conjunction proves the original infeasible only when
    every piece is exact; otherwise the exact level-0 decomposition is planned too, and only
    its answer speaks for the original spec (``conclusive``).
    """
    from stl_preflight.plan.wind import joint_in_wind  # lazy: HiGHS only when needed

    start = {k: float(v) for k, v in x0.items()}
    m = mission.model_copy(update={"start": Start(**start)})
    store = store if store is not None else Store(settings.db_path)
    limit = settings.joint_time_limit_s
    result = joint_in_wind(spec, m, dec, settings=settings, store=store, time_limit_s=limit)
    out = JointCheck(
        **result.model_dump(),
        level=dec.level,
        conclusive=result.status == "feasible" or (result.status == "infeasible" and dec.exact),
    )
    if result.status == "feasible" or dec.exact:
        return out
    # The decomposed conjunction is stronger than the original (conservative rewrites):
    # its conflict or tightness proves nothing. Plan the exact level-0 pieces instead.
    exact = decompose(spec, 0)
    again = joint_in_wind(spec, m, exact, settings=settings, store=store, time_limit_s=limit)
    # the level-0 IDs mean other formulas than this report's: quote the re-check by texts only
    texts0 = {p.id: p.text for p in exact.subformulas}
    conflict_texts = [texts0[i] for i in again.conflict_ids]
    recheck = JointRecheck(
        **again.model_dump(exclude={"conflict_ids", "message"}),
        conflict_texts=conflict_texts,
        message=_recheck_message(again.status, again.plan_id, conflict_texts),
    )
    update: dict[str, Any] = {"exact_recheck": recheck}
    if again.status == "feasible":
        update.update(
            status="feasible",
            plan_id=again.plan_id,
            conflict_ids=[],
            conclusive=True,
            message=(
                f"the level-{dec.level} pieces are too strong together (conservative rewrites), "
                f"but the original spec is feasible: {recheck.message}"
            ),
        )
    elif again.status == "infeasible":
        message = result.message
        if result.status != "infeasible":  # name the level-d pieces of the conflicting conjuncts
            origins = {p.origin for p in exact.subformulas if p.id in again.conflict_ids}
            conflict = [p.id for p in dec.subformulas if p.origin in origins]
            texts = {p.id: p.text for p in dec.subformulas}
            message = "these subformulas cannot all hold together: " + "; ".join(
                f"{i}: {texts[i]}" for i in conflict
            )
            update.update(conflict_ids=conflict, minimal=False)
        update.update(
            status="infeasible",
            conclusive=True,
            message=f"{message} (proven on the exact level-0 decomposition)",
        )
    else:
        update["message"] = (
            f"{result.message}; the exact level-0 re-check was undecided too: {recheck.message}"
        )
    return out.model_copy(update=update)


def _past_only(report: FeasibilityReport) -> bool:
    """Undecided only because of past-time pieces (``reach.check``): the joint check decides."""
    parent_ok = {p.id for p in report.parent_checks if p.verdict == "feasible"}
    marginal = [r for r in report.subformulas if r.verdict == "marginal"]
    return (
        report.verdict == "marginal"
        and all(i in parent_ok for i in report.inconclusive_ids)
        and all(r.method == PAST_TIME_METHOD for r in marginal)
    )


def _recheck_message(status: str, plan_id: str | None, conflict_texts: list[str]) -> str:
    """The level-0 re-check in words that name formulas, never level-0 IDs."""
    if status == "feasible":
        return f"plan {plan_id} satisfies the original spec (planned on the exact level-0 pieces)"
    if status == "infeasible":
        return "the exact level-0 pieces cannot all hold together: " + "; ".join(conflict_texts)
    return f"the exact level-0 joint check ended {status}, undecided"


def _apply_joint(report: FeasibilityReport, joint: JointCheck) -> FeasibilityReport:
    """``report`` with the joint check folded into its verdict (only a conclusive answer
    changes it)."""
    update: dict[str, Any] = {"joint": joint}
    past = _past_only(report)  # undecided only by past-time pieces, before the verdict changes
    if joint.status == "feasible":
        update.update(
            verdict="feasible",
            witness_plan_id=joint.plan_id,
            summary=f"feasible: {joint.message}",
        )
    elif joint.status == "infeasible" and joint.conclusive:
        conflict = list(joint.conflict_ids)
        alone = (
            "the joint (planner) check decides the past-time pieces:"
            if past
            else "every piece is feasible on its own, but"
        )
        update.update(
            verdict="infeasible",
            conflict_ids=conflict,
            infeasible_ids=list(conflict),
            summary=(
                f"infeasible: {alone} {', '.join(conflict)} cannot hold together. {joint.message}"
            ),
        )
    else:
        update["summary"] = f"{report.summary} Joint check: {joint.message}".strip()
    return report.model_copy(update=update)
