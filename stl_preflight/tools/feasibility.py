"""``check_feasibility``: the reachability-based STL feasibility filter (the SFF).

Pipeline: load the mission, parse the spec against it, lint, decompose (level 0/1/2),
then per subformula a proof-carrying check (``reach.check``: state formula, witness,
empty target, the exact shortest-path method where it applies, tube on a grid; every
window cut at the mission's horizon, the end of the flight), reasons for infeasible
pieces (``reach.reasons``: blocking regions, proven deadline bounds, intervals that run
past the horizon), the
automatic re-check of the un-split parent of an infeasible piece that came from a
conservative rule, pictures, and the overall verdict:

* ``infeasible`` — some piece is infeasible and that speaks for the original spec
  (the piece came from exact rules only, or its re-checked parent is infeasible too);
* ``marginal`` — no proof either way for some piece (grid value inside the tolerance,
  or an infeasible conservative piece whose parent is undecided);
* ``pieces_feasible`` — every piece is feasible on its own (necessary, not sufficient:
  the paper's footnote);
* ``feasible`` — a joint witness exists. ``_joint_check`` is the hook where the joint
  planner check goes (it returns None until the planning room wires it in).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np

from stl_preflight.config import Settings
from stl_preflight.errors import MissionError
from stl_preflight.mission.geometry import region_formula, set_size
from stl_preflight.mission.lint import lint
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission, Start
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.reach import exact
from stl_preflight.reach.abstraction import Model, double_integrator_model, position_model
from stl_preflight.reach.budget import check_horizon, check_time
from stl_preflight.reach.cache import ResultCache
from stl_preflight.reach.check import Env, Outcome, check, decide, grid_check, pick_model
from stl_preflight.reach.pictures import render_tube
from stl_preflight.reach.progress import CheckProgress
from stl_preflight.reach.reasons import (
    blocking,
    candidates,
    earliest_step,
    past_horizon,
    reach_target,
    target_check,
)
from stl_preflight.reach.report import (
    FeasibilityReport,
    OverallVerdict,
    ParentCheck,
    Reason,
    SubformulaResult,
)
from stl_preflight.reach.solver import ProgressFn, WallClock, enable_compilation_cache
from stl_preflight.reach.surfaces import AvoidRegion, rho
from stl_preflight.reach.tubes import Obstacle, ReachContext, Unsupported, horizon_steps, nnf
from stl_preflight.reach.verdicts import Tolerance
from stl_preflight.stl.ast import (
    Eventually,
    Formula,
    Interval,
    Ref,
    Spec,
    Until,
    is_temporal_free,
    unref,
)
from stl_preflight.stl.decompose import Decomposition, Subformula, decompose
from stl_preflight.stl.printer import to_text
from stl_preflight.store import Store
from stl_preflight.tools.common import check_level, picture_path

Pictures = Literal["infeasible", "all", "none"] | Sequence[str]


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
    level = check_level(level)
    m = load_mission(mission, settings=settings)
    sp = parse_for_mission(spec, m, limits=settings.limits)
    x0 = start_state(m, start)
    timings["parse_s"] = time.perf_counter() - t_all
    t = time.perf_counter()
    diagnostics = [d.model_dump() for d in lint(sp, m)]
    timings["lint_s"] = time.perf_counter() - t
    t = time.perf_counter()
    dec = decompose(sp, level, horizon_steps=m.horizon_steps, set_size=lambda f: set_size(f, m))
    timings["decompose_s"] = time.perf_counter() - t

    if settings.reach_cache:
        enable_compilation_cache(Path(settings.data_dir) / "jax-cache")
    n = len(dec.subformulas)
    tracker = CheckProgress(progress, n)
    chunks = tracker.chunk if progress is not None else None
    run = _Run(m, sp, x0, settings, ResultCache(store, enabled=settings.reach_cache), chunks)
    for sub in dec.subformulas:
        check_horizon(
            horizon_steps(sub.formula, run.context("position")), settings.max_horizon_steps, sub.id
        )

    t = time.perf_counter()
    results: list[SubformulaResult] = []
    outcomes: dict[str, Outcome] = {}
    for i, sub in enumerate(dec.subformulas):
        tracker.piece(i, sub.id, f"checking {sub.id}: {sub.text}")
        out = run.check_piece(sub.formula)
        outcomes[sub.id] = out
        results.append(_result(sub, out))
    timings["pieces_s"] = time.perf_counter() - t

    t = time.perf_counter()
    tracker.piece(n, "re-check", "re-checking parents of infeasible pieces, drawing pictures")
    parents = [
        run.parent_check(sub, r)
        for sub, r in zip(dec.subformulas, results, strict=True)
        if _needs_parent(sub, r)
    ]
    timings["parents_s"] = time.perf_counter() - t

    t = time.perf_counter()
    picture_paths = run.pictures(dec, results, outcomes, pictures)
    timings["pictures_s"] = time.perf_counter() - t

    report = _assemble(m, sp, dec, x0, results, parents, diagnostics, run, picture_paths)
    if report.verdict == "pieces_feasible" and settings.joint_check:
        tracker.piece(n, "joint", "planning all pieces together (joint check)")
        t = time.perf_counter()
        _apply_joint(report, _joint_check(sp, m, x0, dec, settings=settings, store=store))
        timings["joint_s"] = time.perf_counter() - t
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
) -> dict[str, Any]:
    """Plan every piece together: the joint witness (or conflict) the per-piece BRTs cannot see.

    A plan accepted by the monitor on the original spec proves ``feasible``. A proven-
    infeasible MILP of the decomposed conjunction proves the original infeasible only when
    every piece is exact; otherwise the exact level-0 decomposition is planned too, and only
    its answer speaks for the original spec (``conclusive``).
    """
    from stl_preflight.plan.joint import joint_feasibility  # lazy: HiGHS only when needed

    start = {k: float(v) for k, v in x0.items()}
    m = mission.model_copy(update={"start": Start(**start)})
    store = store if store is not None else Store(settings.db_path)
    limit = settings.joint_time_limit_s
    result = joint_feasibility(spec, m, dec, settings=settings, store=store, time_limit_s=limit)
    out = result.model_dump()
    out["level"] = dec.level
    out["conclusive"] = result.status == "feasible" or (result.status == "infeasible" and dec.exact)
    if result.status == "feasible" or dec.exact:
        return out
    # The decomposed conjunction is stronger than the original (conservative rewrites):
    # its conflict or tightness proves nothing. Plan the exact level-0 pieces instead.
    exact = decompose(spec, 0)
    again = joint_feasibility(spec, m, exact, settings=settings, store=store, time_limit_s=limit)
    # the level-0 IDs mean other formulas than this report's: quote the re-check by texts only
    texts0 = {p.id: p.text for p in exact.subformulas}
    recheck = again.model_dump()
    recheck["conflict_texts"] = [texts0[i] for i in recheck.pop("conflict_ids", None) or ()]
    recheck["message"] = _recheck_message(again.status, again.plan_id, recheck["conflict_texts"])
    out["exact_recheck"] = recheck
    if again.status == "feasible":
        out.update(status="feasible", plan_id=again.plan_id, conflict_ids=[], conclusive=True)
        out["message"] = (
            f"the level-{dec.level} pieces are too strong together (conservative rewrites), but the "
            f"original spec is feasible: {recheck['message']}"
        )
    elif again.status == "infeasible":
        message = result.message
        if result.status != "infeasible":  # name the level-d pieces of the conflicting conjuncts
            origins = {p.origin for p in exact.subformulas if p.id in again.conflict_ids}
            out["conflict_ids"] = [p.id for p in dec.subformulas if p.origin in origins]
            out["minimal"] = False
            texts = {p.id: p.text for p in dec.subformulas}
            message = "these subformulas cannot all hold together: " + "; ".join(
                f"{i}: {texts[i]}" for i in out["conflict_ids"]
            )
        out.update(status="infeasible", conclusive=True)
        out["message"] = f"{message} (proven on the exact level-0 decomposition)"
    else:
        out["message"] = (
            f"{result.message}; the exact level-0 re-check was undecided too: {recheck['message']}"
        )
    return out


def _recheck_message(status: str, plan_id: str | None, conflict_texts: list[str]) -> str:
    """The level-0 re-check in words that name formulas, never level-0 IDs."""
    if status == "feasible":
        return f"plan {plan_id} satisfies the original spec (planned on the exact level-0 pieces)"
    if status == "infeasible":
        return "the exact level-0 pieces cannot all hold together: " + "; ".join(conflict_texts)
    return f"the exact level-0 joint check ended {status}, undecided"


def _apply_joint(report: FeasibilityReport, joint: Mapping[str, Any]) -> None:
    """Fold the joint check into the overall verdict (only a conclusive answer changes it)."""
    report.joint = dict(joint)
    status = joint.get("status")
    if status == "feasible":
        report.verdict = "feasible"
        report.witness_plan_id = joint.get("plan_id")
        report.summary = f"feasible: {joint.get('message', '')}"
    elif status == "infeasible" and joint.get("conclusive"):
        report.verdict = "infeasible"
        report.conflict_ids = list(joint.get("conflict_ids") or [])
        report.infeasible_ids = list(report.conflict_ids)
        report.summary = (
            f"infeasible: every piece is feasible on its own, but {', '.join(report.conflict_ids)} "
            f"cannot hold together. {joint.get('message', '')}"
        )
    else:
        report.summary = f"{report.summary} Joint check: {joint.get('message', '')}".strip()


# --------------------------------------------------------------------------- inputs


def start_state(mission: Mission, start: Mapping[str, float] | None) -> dict[str, float]:
    """The mission start overridden by ``start``; a ``MissionError`` if it leaves the workspace."""
    names = mission.state_vars
    x0 = mission.start.as_dict(names)
    for key, value in (start or {}).items():
        if key not in names:
            raise MissionError(
                f"start variable {key!r} is not a state of this vehicle",
                fix=f"use the state variables {', '.join(names)}",
                code="bad_start",
            )
        x0[key] = float(value)
    ws = mission.workspace
    for axis in ("x", "y", "z"):
        bounds = getattr(ws, axis)
        if axis in x0 and bounds is not None and not bounds[0] <= x0[axis] <= bounds[1]:
            raise MissionError(
                f"the start {axis}={x0[axis]:g} is outside the workspace {axis} in [{bounds[0]:g}, {bounds[1]:g}]",
                fix=f"give a start with {bounds[0]:g} <= {axis} <= {bounds[1]:g}",
                code="start_outside_workspace",
            )
    vmax = mission.vehicle.max_speed
    for v in ("vx", "vy", "vz"):
        if v in x0 and abs(x0[v]) > vmax + 1e-9:
            raise MissionError(
                f"the start velocity {v}={x0[v]:g} exceeds the vehicle's max_speed {vmax:g}",
                fix=f"give |{v}| <= {vmax:g}",
                code="bad_start",
            )
    speed = float(np.hypot(x0.get("vx", 0.0), x0.get("vy", 0.0)))
    if mission.vehicle.speed_limit == "norm" and speed > vmax + 1e-9:
        raise MissionError(
            f"the start's horizontal speed sqrt(vx^2 + vy^2) = {speed:g} exceeds the vehicle's "
            f"max_speed {vmax:g} (speed_limit: norm)",
            fix=f"give a start velocity with sqrt(vx^2 + vy^2) <= {vmax:g}",
            code="bad_start",
        )
    return x0


def _obstacles(mission: Mission, ndim: int) -> tuple[Obstacle, ...]:
    out = []
    for r in mission.obstacles():
        box = None
        if r.box is not None and len(r.box) >= 2 * ndim:
            box = tuple(r.box[: 2 * ndim])
        formula = region_formula(r, mission.state_vars)
        out.append(Obstacle(r.name, AvoidRegion(r.name, formula, box), mission.active_windows(r)))
    return tuple(out)


# --------------------------------------------------------------------------- the run


class _Run:
    def __init__(
        self,
        mission: Mission,
        spec: Spec,
        x0: dict[str, float],
        settings: Settings,
        cache: ResultCache,
        progress: ProgressFn | None,
    ) -> None:
        self.mission, self.spec, self.x0, self.settings, self.cache = (
            mission,
            spec,
            x0,
            settings,
            cache,
        )
        self.progress = progress
        self.budget = WallClock(settings.reach_time_limit_s)
        self._contexts: dict[str, ReachContext] = {}
        self.models: dict[str, Model] = {}
        veh = mission.vehicle
        can_rest = not veh.is_double or all(abs(x0.get(v, 0.0)) < 1e-12 for v in ("vx", "vy", "vz"))
        self.env = Env(x0, can_rest, self.context, settings.reach_confirm_4d, settings.reach_exact)

    def context(self, which: str) -> ReachContext:
        if which not in self._contexts:
            model = (
                position_model(self.mission, self.settings)
                if which == "position"
                else double_integrator_model(self.mission, self.settings)
            )
            check_time(model.estimate, self.settings.reach_time_limit_s, model.method)
            self.models[which] = model
            npos = 3 if model.grid.names[:3] == ("x", "y", "z") else 2
            self._contexts[which] = ReachContext(
                self.mission, model.grid, model.dynamics, model.method, _obstacles(self.mission, npos),
                self.spec.time_unit, model.accuracy, self.cache, speed_limit=model.speed_limit,
                speed_shape=self.mission.vehicle.speed_limit, progress=self.progress, position_names=model.grid.names[:npos],
                budget=self.budget,
            )  # fmt: skip
        return self._contexts[which]

    # ------------------------------------------------------------------ one piece
    def check_piece(self, f: Formula) -> Outcome:
        t0 = time.perf_counter()
        target = reach_target(nnf(f)) if _nnf_ok(f) else None
        if target is not None:
            reason = target_check(target[0], self.context("position"))
            if reason is not None:
                return Outcome(
                    "infeasible",
                    None,
                    None,
                    "target-check",
                    reasons=[reason],
                    seconds=time.perf_counter() - t0,
                )
        out = check(f, self.env)
        if out.verdict == "infeasible":
            late = past_horizon(f, self.context("position"))
            if late is not None:
                out.reasons.append(late)
        if out.verdict == "infeasible" and out.ctx is not None and target is not None:
            out.reasons += self.reach_reasons(f, target[0], target[2], out)
        out.seconds = time.perf_counter() - t0
        return out

    def reach_reasons(self, f: Formula, p: Formula, node: Any, out: Outcome) -> list[Reason]:
        reasons: list[Reason] = []
        pos = self.context("position")
        g = nnf(f)
        hi_s = horizon_steps(g, pos) * pos.dt
        a, b = pos.steps(node.interval)
        b = min(b, self.mission.horizon_steps)  # the flight ends there
        tol = out.tol

        def feasible_without(ctx: ReachContext) -> bool:
            return decide(g, self.env, ctx).verdict == "feasible"

        if isinstance(node, Until) and _deadline_shape(node) and float(rho(node.left, self.x0)) < 0:
            return [Reason(
                kind="start_violates",
                message=f"the start does not satisfy {_name(node.left)}, which must hold until {_name(p)}",
            )]  # fmt: skip
        if out.ctx is pos or pick_model(g, self.env) == "position":
            cands = candidates(pos, self.x0, p, hi_s, self.settings.reach_max_blocking_candidates)
            blocked = blocking(pos, feasible_without, cands) if cands else None
            if blocked:
                names = ", ".join(blocked)
                single = len(blocked) > 0 and all(
                    feasible_without(pos.without([c])) for c in blocked[:1]
                )
                how = "each of them alone" if single and len(blocked) > 1 else "together"
                reasons.append(Reason(
                    kind="blocked_by", regions=sorted(blocked),
                    message=f"removing {names} ({how if len(blocked) > 1 else 'alone'}) would make it feasible",
                ))  # fmt: skip
            if isinstance(unref(g), type(node)) and _deadline_shape(node):
                reasons += self.deadline_reasons(node, p, a, b, tol)
        return reasons

    def deadline_reasons(
        self, node: Eventually | Until, p: Formula, a: int, b: int, tol: Tolerance | None
    ) -> list[Reason]:
        """The earliest deadline for ``F[a,b] p`` / ``left U[a,b] p``, as proven bounds.

        ``earliest_step`` is a step before which no deadline works (every smaller one is
        proven infeasible); ``feasible_by_step`` a deadline shown feasible. From the exact
        shortest-path method where it applies (``reach.exact.earliest``), else from the
        grid: the forward-set estimate (``reasons.earliest_step``) and a bisection with the
        piece's own tube between the window end (proven infeasible) and that estimate.
        """
        path = node.left if isinstance(node, Until) else None
        keeping = "" if path is None else f" while keeping {_name(path)}"
        limit = min(
            self.settings.max_horizon_steps, max(2 * self.mission.horizon_steps, 2 * b, b + 10)
        )
        pos = self.context("position").extended(limit)  # deadlines past the horizon too
        double = self.mission.vehicle.is_double
        ex = exact.earliest(node, pos, self.x0, limit) if self.settings.reach_exact else None
        lo: int | None
        k_ok: int | None = None
        if ex is not None:
            lo, proven = ex
            k_ok = lo if proven and not double else None
        if ex is None or (lo is not None and k_ok is None and not double):
            # the exact bound is only a lower bound (obstacles active part of the time): the
            # grid may prove a later one; both are true bounds, so the larger one holds
            tol_lo = tol.lo if tol is not None else 0.05
            est = earliest_step(pos, self.x0, p, a, limit, tol_lo, path=path)
            g_lo, k_ok = (
                (None, None) if est is None else self.bracket_deadline(pos, node, a, b, est, limit)
            )
            lo = g_lo if ex is None else max(x for x in (lo, g_lo) if x is not None)
        if lo is None:
            return [Reason(
                kind="deadline", never_within_steps=limit,
                message=f"the target cannot be reached{keeping} at any step up to {limit}",
            )]  # fmt: skip
        if lo <= b:
            return []
        exact_k = k_ok == lo
        shown = "" if k_ok is None or exact_k else f"; step {k_ok} is shown feasible"
        horizon = self.mission.horizon_steps
        past = f"; the flight ends at step {horizon}" if lo > horizon else ""
        return [Reason(
            kind="deadline", earliest_step=lo, feasible_by_step=k_ok, lower_bound=not exact_k,
            message=(f"no deadline before step {lo} can work{keeping} (the window ends at step {b}"
                     f"{past}){shown}"),
        )]  # fmt: skip

    def bracket_deadline(
        self, pos: ReachContext, node: Eventually | Until, a: int, b: int, k_est: int, limit: int,
        tries: int = 6,
    ) -> tuple[int, int | None]:  # fmt: skip
        """``(lo, ok)``: every deadline below ``lo`` is proven infeasible by the tube, and
        ``ok`` (if found) is proven feasible.

        ``F[a,k]`` / ``U[a,k]`` is monotone in ``k`` and proven infeasible at ``k = b``; the
        forward-set estimate ``k_est`` only seeds the search (its front lags on the grid).
        A bisection over ``(b, ok]`` with the piece's own tube (each try one solve, cached)
        moves ``lo`` up to one past the largest deadline the tube proves infeasible.
        """
        scale = 1.0 if pos.time_unit == "step" else pos.dt

        def verdict(k: int) -> str:
            iv = Interval(a * scale, k * scale)
            f = (
                Eventually(iv, node.arg)
                if isinstance(node, Eventually)
                else Until(iv, node.left, node.right)
            )
            return decide(nnf(f), self.env, pos).verdict

        inf_k = b  # proven infeasible
        ok: int | None = None
        k = max(k_est, b + 1)
        for _ in range(tries):  # find a feasible deadline at or above the estimate
            if k > limit:
                break
            v = verdict(k)
            if v == "feasible":
                ok = k
                break
            if v == "infeasible":
                inf_k = k
            k = k + max(1, (k - b) // 2)
        hi = ok if ok is not None else min(k, limit + 1)
        for _ in range(tries):  # bisect (inf_k, hi): the first deadline not proven infeasible
            if hi - inf_k <= 1:
                break
            mid = (inf_k + hi) // 2
            v = verdict(mid)
            if v == "infeasible":
                inf_k = mid
            else:
                hi = mid
                if v == "feasible":
                    ok = mid
        return inf_k + 1, ok

    # ------------------------------------------------------------------ parents
    def parent_check(self, sub: Subformula, r: SubformulaResult) -> ParentCheck:
        if sub.parent is None:  # _needs_parent only passes pieces with a parent
            raise ValueError(f"{sub.id} has no un-split parent to re-check")
        out = self.check_piece(sub.parent)
        conservative = [x for x in sub.rules if x not in ("conjunct", "split_always")]
        speaks = len(conservative) == 1
        text = sub.parent_text or to_text(sub.parent)
        if out.verdict == "infeasible":
            r.conclusive = speaks
            sentence = f"Its un-split parent {text} is infeasible too" + (
                ", so the original spec is infeasible."
                if speaks
                else " (itself below another conservative split)."
            )
        elif out.verdict == "feasible":
            r.conclusive = False
            sentence = f"Its un-split parent {text} is feasible: only the conservative split made {sub.id} infeasible."
        else:
            r.conclusive = False
            sentence = f"Its un-split parent {text} is marginal (undecided on this grid)."
        r.reasons.append(
            Reason(kind="conservative_split", parent_verdict=out.verdict, message=sentence)
        )
        r.sentence += " " + sentence
        return ParentCheck(
            id=sub.id, parent_text=text, verdict=out.verdict, value_at_start=_round(out.value),
            method=out.method, speaks_for_original=speaks, sentence=sentence,
        )  # fmt: skip

    # ------------------------------------------------------------------ pictures
    def pictures(
        self,
        dec: Decomposition,
        results: list[SubformulaResult],
        outcomes: dict[str, Outcome],
        which: Pictures,
    ) -> list[str]:
        if which == "none":
            return []
        paths = []
        for sub, r in zip(dec.subformulas, results, strict=True):
            wanted = (
                which == "all"
                or (which == "infeasible" and r.verdict == "infeasible")
                or (not isinstance(which, str) and sub.id in which)
            )
            if not wanted:
                continue
            out = outcomes[sub.id]
            if out.values is None or out.ctx is None:
                try:
                    g = nnf(sub.formula)
                    out = grid_check(g, self.env, self.context(pick_model(g, self.env)))
                except (ValueError, TypeError, Unsupported):  # no tube to draw (e.g. ¬(p U q))
                    continue
                if out.values is None or out.ctx is None:
                    continue
            blocked = [
                n for reason in r.reasons if reason.kind == "blocked_by" for n in reason.regions
            ]
            target = None
            tgt = reach_target(nnf(sub.formula)) if _nnf_ok(sub.formula) else None
            if tgt is not None:
                target = out.ctx.surface(tgt[0])
            name = f"{self.mission.name}-{_slug(sub.text)}-{out.ctx.method}"
            path = render_tube(
                picture_path(self.settings, name), self.mission, out.ctx.grid, out.values, self.x0,
                title=f"{sub.id}: {sub.text} — {r.verdict}", target=target, highlight=blocked,
            )  # fmt: skip
            r.picture = str(path)
            paths.append(str(path))
        return paths


def _deadline_shape(node: Any) -> bool:
    """``F[a,b] p`` or ``left U[a,b] p`` with state formulas (``reach_target`` checked ``p``)."""
    return isinstance(node, Eventually) or (isinstance(node, Until) and is_temporal_free(node.left))


def _name(f: Formula) -> str:
    return f.name if isinstance(f, Ref) else to_text(f)


def _nnf_ok(f: Formula) -> bool:
    from stl_preflight.reach.tubes import Unsupported

    try:
        nnf(f)
    except Unsupported:
        return False
    return True


def _slug(text: str) -> str:
    import hashlib

    return hashlib.sha1(text.encode()).hexdigest()[:10]


def _round(v: float | None) -> float | None:
    return None if v is None else round(float(v), 4)


def _needs_parent(sub: Subformula, r: SubformulaResult) -> bool:
    return r.verdict == "infeasible" and not sub.exact and sub.parent is not None


def _target_name(f: Formula) -> str:
    tgt = reach_target(f) if _nnf_ok(f) else None
    if tgt is None:
        return "its target"
    p = tgt[0]
    return p.name if isinstance(p, Ref) else to_text(p)


def _result(sub: Subformula, out: Outcome) -> SubformulaResult:
    # infeasible: speaks for the spec when the piece came from exact rules (else the parent
    # re-check decides); feasible: proven for the piece (a witness, the exact method, the
    # grid beyond its tolerance), unless only a necessary condition was checked
    conclusive = (out.verdict == "infeasible" and sub.exact) or (
        out.verdict == "feasible" and not out.necessary_only
    )
    reasons = list(out.reasons)
    if out.verdict == "feasible" and out.necessary_only:
        reasons.append(Reason(kind="necessary_only", message=_necessary_text(out.method)))
    return SubformulaResult(
        id=sub.id, text=sub.text, rule=sub.rule, exact=sub.exact, verdict=out.verdict,
        value_at_start=_round(out.value), margin=None if out.value is None else _round(-out.value),
        tolerance=None if out.tol is None else _round(out.tol.hi), conclusive=conclusive,
        necessary_only=out.necessary_only, method=out.method, reasons=reasons,
        sentence=_sentence(sub, out), cache_hit=out.cache_hit, seconds=round(out.seconds, 4),
    )  # fmt: skip


def _necessary_text(method: str) -> str:
    if method.endswith("abstraction"):
        return "feasible for the speed-limited single-integrator abstraction: necessary for the double integrator, not sufficient"
    return "feasible as a composition of value functions: a necessary condition"


def _sentence(sub: Subformula, out: Outcome) -> str:
    head = f"{sub.id} ({sub.text})"
    if out.verdict == "feasible":
        if out.method == "witness":
            return f"{head} is feasible: staying at the start satisfies it."
        slack = "" if out.value is None else f" with {-out.value:.2f} of slack"
        note = " (necessary condition only)" if out.necessary_only else ""
        return f"{head} is feasible from the start{slack}{note}."
    if out.verdict == "marginal":
        if out.value is None or out.tol is None:
            return f"{head} could not be decided: {out.reasons[0].message if out.reasons else 'unsupported'}."
        return (f"{head} is marginal: its grid value {out.value:.3f} lies inside the numerical tolerance "
                f"(+{out.tol.hi:.3f}/-{out.tol.lo:.3f}); a finer grid (Settings.reach_spacing_m) may decide it.")  # fmt: skip
    kinds = {r.kind: r for r in out.reasons}
    tname = _target_name(sub.formula)
    if "empty_target" in kinds:
        return f"{head} is infeasible: no point satisfies {tname}."
    if "target_outside_workspace" in kinds:
        return f"{head} is infeasible: {tname} lies outside the workspace."
    if "start_violates" in kinds:
        where = kinds["start_violates"].regions
        return f"{head} is infeasible: the start already violates it" + (
            f" (it lies in {', '.join(where)})." if where else "."
        )
    parts = []
    if "past_horizon" in kinds:
        parts.append(kinds["past_horizon"].message)
    if "blocked_by" in kinds:
        parts.append(f"{' and '.join(kinds['blocked_by'].regions)} block every way to {tname}")
    if "deadline" in kinds:
        d = kinds["deadline"]
        top = unref(sub.formula)
        keep = f" while keeping {_name(top.left)}" if isinstance(top, Until) else ""
        if d.earliest_step is not None:
            parts.append(f"{tname} cannot be reached{keep} before step {d.earliest_step}")
        elif d.never_within_steps is None:
            parts.append(d.message)
        elif "blocked_by" not in kinds:
            parts.append(f"{tname} cannot be reached{keep} within {d.never_within_steps} steps")
    if not parts:
        parts.append("no trajectory of the vehicle satisfies it")
    return f"{head} is infeasible: " + "; ".join(parts) + "."


def _assemble(
    m: Mission, sp: Spec, dec: Decomposition, x0: dict[str, float], results: list[SubformulaResult],
    parents: list[ParentCheck], diagnostics: list[dict[str, Any]], run: _Run, pictures: list[str],
) -> FeasibilityReport:  # fmt: skip
    infeasible = [r.id for r in results if r.verdict == "infeasible" and r.conclusive]
    inconclusive = [r.id for r in results if r.verdict == "infeasible" and not r.conclusive]
    marginal = [r.id for r in results if r.verdict == "marginal"]
    parent_of = {p.id: p for p in parents}
    undecided = [
        i for i in inconclusive if parent_of.get(i) is None or parent_of[i].verdict != "feasible"
    ]
    verdict: OverallVerdict
    if infeasible:
        verdict = "infeasible"
    elif marginal or undecided:
        verdict = "marginal"
    else:
        verdict = "pieces_feasible"
    solves = sum(len(c.solves) for c in run._contexts.values())
    hits = run.cache.hits + sum(1 for c in run._contexts.values() for s in c.solves if s.cache_hit)
    grid = {
        k: {"method": mo.method, "shape": list(mo.grid.shape), "spacings": [round(s, 4) for s in mo.grid.spacings],
            "points": mo.grid.points, "accuracy": mo.accuracy}
        for k, mo in run.models.items()
    }  # fmt: skip
    if verdict == "infeasible":
        summary = "Infeasible: " + " ".join(r.sentence for r in results if r.id in infeasible)
    elif verdict == "marginal":
        summary = "Undecided: " + " ".join(
            r.sentence for r in results if r.id in marginal + undecided
        )
    else:
        summary = (f"Every one of the {len(results)} pieces is feasible on its own; this is necessary, not "
                   "sufficient: a joint plan is the witness that makes the spec feasible.")  # fmt: skip
    return FeasibilityReport(
        verdict=verdict, infeasible_ids=infeasible, marginal_ids=marginal, inconclusive_ids=inconclusive,
        summary=summary, mission=m.name, level=dec.level, original=dec.original_text, start=x0,
        subformulas=results, parent_checks=parents, lint=diagnostics, cache_hits=hits, solves=solves,
        grid=grid, pictures=pictures,
    )  # fmt: skip
