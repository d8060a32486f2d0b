"""The sentences of a feasibility report: one per piece, in words a person reads.

A feasible piece says how (staying at the start, or the slack of its value at the start,
and whether only a necessary condition was checked); a marginal one gives its grid value
and tolerance band and what would decide it; an infeasible one names the first reason of
each kind that applies: an empty or out-of-map target, a start that already violates it,
an interval past the horizon, the regions that block it, the earliest deadline.
"""

from __future__ import annotations

from stl_preflight.reach.check import Outcome
from stl_preflight.reach.explain import formula_name
from stl_preflight.reach.reasons import reach_target
from stl_preflight.reach.tubes import Unsupported, nnf
from stl_preflight.stl.ast import Formula, Until, unref
from stl_preflight.stl.decompose import Subformula

__all__ = ["necessary_text", "sentence", "target_name"]


def necessary_text(method: str) -> str:
    """Why a ``feasible`` from ``method`` is a necessary condition only."""
    if method.endswith("abstraction"):
        return "feasible for the speed-limited single-integrator abstraction: necessary for the double integrator, not sufficient"
    return "feasible as a composition of value functions: a necessary condition"


def target_name(f: Formula) -> str:
    """The name (or text) of the reach target of ``f`` as written (not of its NNF, which
    may unfold a name); "its target" if it has none or the tubes do not support ``f``."""
    try:
        nnf(f)
    except Unsupported:
        return "its target"
    tgt = reach_target(f)
    return "its target" if tgt is None else formula_name(tgt.target)


def sentence(sub: Subformula, out: Outcome) -> str:
    """One sentence for piece ``sub`` checked as ``out`` (module docstring)."""
    head = f"{sub.id} ({sub.text})"
    if out.verdict == "feasible":
        if out.method == "witness":
            return f"{head} is feasible: staying at the start satisfies it."
        if out.method == "move-witness":
            return f"{head} is feasible: one straight flight, braking to rest, satisfies it."
        slack = "" if out.value is None else f" with {-out.value:.2f} of slack"
        note = " (necessary condition only)" if out.necessary_only else ""
        return f"{head} is feasible from the start{slack}{note}."
    if out.verdict == "marginal":
        if out.value is None or out.tol is None:
            return f"{head} could not be decided: {out.reasons[0].message if out.reasons else 'unsupported'}."
        return (f"{head} is marginal: its grid value {out.value:.3f} lies inside the numerical tolerance "
                f"(+{out.tol.hi:.3f}/-{out.tol.lo:.3f}); a finer grid (Settings.reach_spacing_m) may decide it.")  # fmt: skip
    kinds = {r.kind: r for r in out.reasons}
    tname = target_name(sub.formula)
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
        keep = f" while keeping {formula_name(top.left)}" if isinstance(top, Until) else ""
        if d.earliest_step is not None:
            parts.append(f"{tname} cannot be reached{keep} before step {d.earliest_step}")
        elif d.never_within_steps is None:
            parts.append(d.message)
        elif "blocked_by" not in kinds:
            parts.append(f"{tname} cannot be reached{keep} within {d.never_within_steps} steps")
    if "wind" in kinds:
        parts.append(kinds["wind"].message)
    if not parts:
        parts.append("no trajectory of the vehicle satisfies it")
    return f"{head} is infeasible: " + "; ".join(parts) + "."
