"""One feasibility run: every piece of a decomposition checked from one start, the
un-split parents of infeasible conservative pieces re-checked, the overall verdict.

``FeasibilityRun`` holds what the pieces of one ``check_feasibility`` call share: the
reach contexts (one per model: the 2-D ``position`` abstraction, the ``4d`` double
integrator; built on first use, each with the mission's obstacles and one wall-clock
budget), the result cache and the start. Per piece (``check_piece``): the target check
(an empty or out-of-map target is infeasible before any tube), the proof-carrying check of
:mod:`stl_preflight.reach.check`, and for an infeasible piece its reasons
(:mod:`stl_preflight.reach.explain`). ``parent_check`` re-checks the un-split parent of an
infeasible piece that a conservative rule made; it returns the ``ParentCheck`` and the
piece's updated result and changes neither input. ``report`` folds the results into the
overall verdict:

* ``infeasible`` — some piece is infeasible and that speaks for the original spec (the
  piece came from exact rules only, or its re-checked parent is infeasible too and only one
  conservative rule lies between them);
* ``marginal`` — no proof either way for some piece (grid value inside the tolerance, or
  an infeasible conservative piece whose parent is not proven feasible);
* ``pieces_feasible`` — every piece is feasible on its own (necessary, not sufficient:
  the paper's footnote). Only a joint plan (the tools layer's joint check) makes the spec
  ``feasible``.
"""

from __future__ import annotations

import time
from collections.abc import Mapping

from stl_preflight.config import Settings
from stl_preflight.mission.geometry import region_formula
from stl_preflight.mission.lint import Diagnostic
from stl_preflight.mission.model import Mission
from stl_preflight.reach.abstraction import Model, double_integrator_model, position_model
from stl_preflight.reach.budget import check_time
from stl_preflight.reach.cache import ResultCache
from stl_preflight.reach.check import Env, Outcome, check, decide
from stl_preflight.reach.explain import nnf_target, reach_reasons
from stl_preflight.reach.reasons import past_horizon, target_check
from stl_preflight.reach.report import (
    FeasibilityReport,
    OverallVerdict,
    ParentCheck,
    PieceVerdict,
    Reason,
    SubformulaResult,
)
from stl_preflight.reach.sentences import necessary_text, sentence
from stl_preflight.reach.solver import ProgressFn, WallClock
from stl_preflight.reach.surfaces import AvoidRegion
from stl_preflight.reach.tubes import Obstacle, ReachContext, nnf
from stl_preflight.reach.wind import bound_text, disturbance_of, wind_reason
from stl_preflight.stl.ast import Formula, Spec
from stl_preflight.stl.decompose import Decomposition, Subformula
from stl_preflight.stl.printer import to_text

__all__ = [
    "FeasibilityRun",
    "needs_parent",
    "obstacles",
    "piece_result",
]


def obstacles(mission: Mission, ndim: int) -> tuple[Obstacle, ...]:
    """The mission's obstacle regions as reach constraints on an ``ndim``-position grid
    (a box keeps its first ``2·ndim`` bounds for the exact box distance), with their
    active windows."""
    out = []
    for r in mission.obstacles():
        box = None
        if r.box is not None and len(r.box) >= 2 * ndim:
            box = tuple(r.box[: 2 * ndim])
        formula = region_formula(r, mission.state_vars)
        out.append(Obstacle(r.name, AvoidRegion(r.name, formula, box), mission.active_windows(r)))
    return tuple(out)


def _round(v: float | None) -> float | None:
    return None if v is None else round(float(v), 4)


def needs_parent(sub: Subformula, r: SubformulaResult) -> bool:
    """An infeasible piece made by a conservative rule: only its parent can speak for the
    spec."""
    return r.verdict == "infeasible" and not sub.exact and sub.parent is not None


def piece_result(sub: Subformula, out: Outcome) -> SubformulaResult:
    """The report's entry for one piece.

    ``conclusive``: an infeasible piece speaks for the spec when it came from exact rules
    (else the parent re-check decides); a feasible one is proven for the piece (a witness,
    the exact method, the grid beyond its tolerance) unless only a necessary condition was
    checked.
    """
    conclusive = (out.verdict == "infeasible" and sub.exact) or (
        out.verdict == "feasible" and not out.necessary_only
    )
    reasons = list(out.reasons)
    if out.verdict == "feasible" and out.necessary_only:
        reasons.append(Reason(kind="necessary_only", message=necessary_text(out.method)))
    return SubformulaResult(
        id=sub.id, text=sub.text, rule=sub.rule, exact=sub.exact, verdict=out.verdict,
        value_at_start=_round(out.value), margin=None if out.value is None else _round(-out.value),
        tolerance=None if out.tol is None else _round(out.tol.hi), conclusive=conclusive,
        necessary_only=out.necessary_only, method=out.method, reasons=reasons,
        sentence=sentence(sub, out), cache_hit=out.cache_hit, seconds=round(out.seconds, 4),
        disturbance=disturbance_of(out.ctx),
    )  # fmt: skip


class FeasibilityRun:
    """The shared state of one call's piece checks (see the module docstring)."""

    def __init__(
        self,
        mission: Mission,
        spec: Spec,
        x0: Mapping[str, float],
        settings: Settings,
        cache: ResultCache,
        progress: ProgressFn | None,
    ) -> None:
        self.mission = mission
        self.spec = spec
        self.x0 = dict(x0)
        self.settings = settings
        self.cache = cache
        self.progress = progress
        self.budget = WallClock(settings.reach_time_limit_s)
        self._contexts: dict[str, ReachContext] = {}
        self.models: dict[str, Model] = {}
        veh = mission.vehicle
        can_rest = not veh.is_double or all(
            abs(self.x0.get(v, 0.0)) < 1e-12 for v in ("vx", "vy", "vz")
        )
        # in wind the vehicle can hold the start (within any distance) while it out-pushes
        # the disturbance: D below its speed (single) or acceleration (double) bound
        can_rest = can_rest and veh.disturbance < (veh.accel if veh.is_double else veh.max_speed)
        self.env = Env(
            self.x0, can_rest, self.context, settings.reach_confirm_4d, settings.reach_exact
        )

    def context(self, which: str) -> ReachContext:
        """The reach context of model ``which`` (``position`` or ``4d``), built on first use
        (a ``ReachBudgetError`` first if its estimated cost exceeds the time limit)."""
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
                self.mission, model.grid, model.dynamics, model.method, obstacles(self.mission, npos),
                self.spec.time_unit, model.accuracy, self.cache, speed_limit=model.speed_limit,
                speed_shape=self.mission.vehicle.speed_limit, progress=self.progress, position_names=model.grid.names[:npos],
                budget=self.budget,
            )  # fmt: skip
        return self._contexts[which]

    # ------------------------------------------------------------------ one piece
    def check_piece(self, f: Formula) -> Outcome:
        """Target check, proof-carrying check, and the reasons of an infeasible verdict."""
        t0 = time.perf_counter()
        target = nnf_target(f)
        if target is not None:
            reason = target_check(target.target, self.context("position"))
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
            out.reasons += reach_reasons(self, f, target, out)
        if out.verdict == "infeasible" and out.ctx is not None:  # the wind's part (reach.wind)
            why = wind_reason(nnf(f), out.ctx, self.mission.vehicle, self._verdict_on)
            out.reasons += [why] if why is not None else []
        out.seconds = time.perf_counter() - t0
        return out

    def _verdict_on(self, g: Formula, ctx: ReachContext) -> PieceVerdict:
        return decide(g, self.env, ctx).verdict

    # ------------------------------------------------------------------ parents
    def parent_check(
        self, sub: Subformula, r: SubformulaResult
    ) -> tuple[ParentCheck, SubformulaResult]:
        """Re-check ``sub``'s un-split parent: the ``ParentCheck`` and ``r`` updated with its
        verdict (``conclusive``, a ``conservative_split`` reason, the sentence); ``r`` itself
        is not changed."""
        if sub.parent is None:  # needs_parent only passes pieces with a parent
            raise ValueError(f"{sub.id} has no un-split parent to re-check")
        out = self.check_piece(sub.parent)
        conservative = [x for x in sub.rules if x not in ("conjunct", "split_always")]
        speaks = len(conservative) == 1
        text = sub.parent_text or to_text(sub.parent)
        if out.verdict == "infeasible":
            conclusive = speaks
            said = f"Its un-split parent {text} is infeasible too" + (
                ", so the original spec is infeasible."
                if speaks
                else " (itself below another conservative split)."
            )
        elif out.verdict == "feasible":
            conclusive = False
            said = f"Its un-split parent {text} is feasible: only the conservative split made {sub.id} infeasible."
        else:
            conclusive = False
            said = f"Its un-split parent {text} is marginal (undecided on this grid)."
        reason = Reason(kind="conservative_split", parent_verdict=out.verdict, message=said)
        updated = r.model_copy(
            update={
                "conclusive": conclusive,
                "reasons": [*r.reasons, reason],
                "sentence": f"{r.sentence} {said}",
            }
        )
        check = ParentCheck(
            id=sub.id, parent_text=text, verdict=out.verdict, value_at_start=_round(out.value),
            method=out.method, speaks_for_original=speaks, sentence=said,
        )  # fmt: skip
        return check, updated

    # ------------------------------------------------------------------ the verdict
    def report(
        self,
        dec: Decomposition,
        results: list[SubformulaResult],
        parents: list[ParentCheck],
        lint: list[Diagnostic],
        pictures: list[str],
    ) -> FeasibilityReport:
        """The overall verdict over the pieces (module docstring), with the run's solve and
        cache counts and grids."""
        infeasible = [r.id for r in results if r.verdict == "infeasible" and r.conclusive]
        inconclusive = [r.id for r in results if r.verdict == "infeasible" and not r.conclusive]
        marginal = [r.id for r in results if r.verdict == "marginal"]
        parent_of = {p.id: p for p in parents}
        undecided = [
            i
            for i in inconclusive
            if parent_of.get(i) is None or parent_of[i].verdict != "feasible"
        ]
        verdict: OverallVerdict
        if infeasible:
            verdict = "infeasible"
        elif marginal or undecided:
            verdict = "marginal"
        else:
            verdict = "pieces_feasible"
        ctxs = self._contexts.values()
        solves = sum(len(c.solves) for c in ctxs)
        hits = self.cache.hits + sum(1 for c in ctxs for s in c.solves if s.cache_hit)
        grid = {
            k: {"method": mo.method, "shape": list(mo.grid.shape), "spacings": [round(s, 4) for s in mo.grid.spacings],
                "points": mo.grid.points, "accuracy": mo.accuracy}
            for k, mo in self.models.items()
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
        m = self.mission
        veh = m.vehicle
        if veh.disturbance > 0:
            summary += (f" Verdicts hold for a disturbance of up to {bound_text(veh)} (vehicle.disturbance): "
                        "infeasible means no controller wins against every such disturbance.")  # fmt: skip
        return FeasibilityReport(
            disturbance=veh.disturbance, tracking_error_m=veh.tracking_error_m,
            verdict=verdict, infeasible_ids=infeasible, marginal_ids=marginal, inconclusive_ids=inconclusive,
            summary=summary, mission=m.name, level=dec.level, original=dec.original_text, start=self.x0,
            subformulas=results, parent_checks=parents, lint=lint, cache_hits=hits, solves=solves,
            grid=grid, pictures=pictures, mission_object=m.model_dump(mode="json"),
        )  # fmt: skip
