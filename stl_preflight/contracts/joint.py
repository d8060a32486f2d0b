"""The joint check's answers: all pieces of a decomposition planned together.

``JointResult`` is what one run of :func:`stl_preflight.plan.joint.joint_feasibility` (or
its wind wrapper) returns. ``JointCheck`` is the report's ``joint`` field
(:class:`stl_preflight.reach.report.FeasibilityReport`): the result of the decomposition
checked, its ``level``, ``conclusive`` (the answer speaks for the original spec: a feasible
witness always does, a conflict only when every piece is exact or the exact level-0 pieces
were re-checked), and ``exact_recheck``: the level-0 re-check, whose pieces have other IDs
than the report's, so it quotes its conflict by formula texts (``conflict_texts``) only.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

JointStatus = Literal["feasible", "infeasible", "unknown"]
"""``feasible``: a plan the monitor accepts on the original spec; ``infeasible``: a proven
infeasible MILP of the conjunction; ``unknown``: a timeout or a relaxation that proves
nothing."""


class _JointAnswer(BaseModel):
    """The fields every joint answer has."""

    status: JointStatus
    plan_id: str | None = Field(None, description="the witness plan (feasible only)")
    minimal: bool = Field(
        False, description="the conflict proven irreducible (every re-solve finished)"
    )
    message: str
    robustness: float | None = None
    time_s: float = 0.0
    solves: int = 0
    notes: list[str] = Field(default_factory=list)


class JointResult(_JointAnswer):
    """The verdict of one joint check."""

    conflict_ids: list[str] = Field(
        default_factory=list, description="minimal conflicting subformula IDs"
    )


class JointRecheck(_JointAnswer):
    """The joint check of the exact level-0 pieces, quoted by formula texts (their IDs are
    not the report's)."""

    conflict_texts: list[str] = Field(
        default_factory=list, description="the conflicting level-0 pieces, as formula texts"
    )


class JointCheck(JointResult):
    """The report's joint check (see the module docstring)."""

    level: int = Field(description="the decomposition level whose pieces were planned")
    conclusive: bool = Field(description="the answer speaks for the original spec")
    exact_recheck: JointRecheck | None = Field(
        None,
        description="the exact level-0 re-check (only when this level's is not exact)",
        exclude_if=lambda v: v is None,  # absent, not null, as in the dict this model replaced
    )
