"""The feasibility report (pydantic): what ``check_feasibility`` returns.

Verdicts per subformula: ``feasible`` / ``infeasible`` / ``marginal`` (numerically
undecided). Overall: ``infeasible`` (some piece is infeasible and that speaks for the
original spec), ``marginal`` (undecided), ``pieces_feasible`` (every piece feasible on
its own: necessary, not sufficient), ``feasible`` (a joint witness exists).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from stl_preflight.contracts.joint import JointCheck
from stl_preflight.mission.lint import Diagnostic
from stl_preflight.stl.decompose import Rule

PieceVerdict = Literal["feasible", "infeasible", "marginal"]
OverallVerdict = Literal["infeasible", "pieces_feasible", "marginal", "feasible"]
Method = Literal[
    "witness",
    "move-witness",
    "state",
    "horizon",
    "shortest-path",
    "shortest-path-abstraction",
    "2d-grid",
    "3d-grid",
    "2d-abstraction",
    "3d-abstraction",
    "4d-grid",
    "target-check",
    "past-time",
]
"""How a piece was decided: staying at the start (``witness``), one
straight rest-to-rest flight (``move-witness``, ``reach.moves``), at the start alone
(``state``), its window past the flight (``horizon``), the exact shortest-path method, a
grid tube (the vehicle's own grid, or the speed-limited abstraction of a double
integrator), an empty/off-map target (``target-check``), or not here (``past-time``:
past-time operators have no tube; the joint check decides them)."""
ReasonKind = Literal[
    "blocked_by",
    "deadline",
    "past_horizon",
    "empty_target",
    "target_outside_workspace",
    "start_violates",
    "conservative_split",
    "necessary_only",
    "unsupported",
    "past_time",
    "wind",
]


class Reason(BaseModel):
    """One structured reason; ``message`` says it in words."""

    kind: ReasonKind
    message: str
    regions: list[str] = Field(
        default_factory=list, description="blocking regions (blocked_by, start_violates)"
    )
    earliest_step: int | None = Field(
        default=None,
        description="no deadline before this step can work (a proven bound); with "
        "lower_bound false it is also shown feasible (the exact earliest deadline)",
    )
    feasible_by_step: int | None = Field(
        default=None, description="a deadline (step) shown feasible, when one was found"
    )
    never_within_steps: int | None = Field(
        default=None, description="no deadline up to this many steps helps"
    )
    lower_bound: bool = Field(
        default=False,
        description="earliest_step is only a lower bound (not shown feasible at that step)",
    )
    horizon_step: int | None = Field(
        default=None, description="past_horizon: the mission's last step (the end of the flight)"
    )
    steps_past_horizon: int | None = Field(
        default=None, description="past_horizon: how many steps the interval runs past it"
    )
    parent_verdict: PieceVerdict | None = None
    calm_verdict: PieceVerdict | None = Field(
        default=None, description="wind: the verdict of the same piece in calm air"
    )


class ReachSet(BaseModel):
    """A piece's tube at ``t = 0`` as map coordinates (the data of its picture, for the map view).

    ``inside``: the rings of ``{x : h(0, x) < 0}`` in the x-y plane (4-D grids: the slice
    at the start velocity), the starts from which the piece can be satisfied (fill them
    with the even-odd rule); ``boundary``: its zero level lines; ``target``: the zero
    level lines of the piece's target, when it has one.
    """

    inside: list[list[tuple[float, float]]] = Field(default_factory=list)
    boundary: list[list[tuple[float, float]]] = Field(default_factory=list)
    target: list[list[tuple[float, float]]] = Field(default_factory=list)
    method: str = Field(description="the grid the tube was computed on (2d-grid, 4d-grid, ...)")


class SubformulaResult(BaseModel):
    id: str
    text: str
    rule: Rule
    exact: bool = Field(description="produced by exact rewrite rules only")
    verdict: PieceVerdict
    value_at_start: float | None = Field(
        default=None, description="grid value h at the start (negative: feasible)"
    )
    margin: float | None = Field(default=None, description="-value_at_start, metres of slack")
    tolerance: float | None = Field(
        default=None, description="|value| below this (upper side) is marginal"
    )
    conclusive: bool = Field(
        description="infeasible: this verdict speaks for the original spec; feasible: proven "
        "for this piece (a witness, the exact method, the grid beyond its tolerance), not "
        "only a necessary condition"
    )
    necessary_only: bool = Field(
        default=False, description="feasible shows a necessary condition only"
    )
    method: Method = Field(description="how the piece was decided (see Method)")
    reasons: list[Reason] = Field(default_factory=list)
    sentence: str = ""
    picture: str | None = None
    reach_set: ReachSet | None = Field(
        default=None, description="the tube at t = 0 as polygons (pieces with a grid tube)"
    )
    cache_hit: bool = False
    seconds: float = 0.0
    disturbance: float = Field(
        default=0.0,
        description="the disturbance bound the checking model played against (0: calm air; "
        "the double integrator's 2-D abstraction is calm, and its infeasibility holds in any wind)",
    )


class ParentCheck(BaseModel):
    """The automatic re-check of the un-split parent of an infeasible conservative piece."""

    id: str = Field(description="the piece whose parent was re-checked")
    parent_text: str
    verdict: PieceVerdict
    value_at_start: float | None = None
    method: Method
    speaks_for_original: bool
    sentence: str


class FeasibilityReport(BaseModel):
    verdict: OverallVerdict
    infeasible_ids: list[str]
    marginal_ids: list[str] = Field(default_factory=list)
    inconclusive_ids: list[str] = Field(
        default_factory=list,
        description="infeasible pieces whose verdict does not speak for the spec",
    )
    summary: str = ""
    mission: str
    level: int
    original: str
    start: dict[str, float]
    subformulas: list[SubformulaResult]
    parent_checks: list[ParentCheck] = Field(default_factory=list)
    lint: list[Diagnostic] = Field(default_factory=list)
    timings: dict[str, float] = Field(default_factory=dict)
    cache_hits: int = 0
    solves: int = 0
    grid: dict[str, Any] = Field(default_factory=dict)
    pictures: list[str] = Field(default_factory=list)
    joint: JointCheck | None = Field(
        default=None,
        description="the joint check: all pieces planned together (see conflict_ids, witness_plan_id)",
    )
    witness_plan_id: str | None = Field(
        default=None,
        description="verdict feasible: the stored plan that satisfies the original spec",
    )
    conflict_ids: list[str] = Field(
        default_factory=list,
        description="pieces each feasible alone that cannot hold together (minimal set)",
    )
    report_id: str | None = None
    mission_object: dict[str, Any] | None = Field(
        default=None, description="the mission as checked (Mission fields), for the map view"
    )
    disturbance: float = Field(
        default=0.0,
        description="the mission's vehicle.disturbance: verdicts mean 'a controller wins "
        "against every disturbance up to this bound' (m/s single integrator, m/s^2 double)",
    )
    tracking_error_m: float = Field(
        default=0.0, description="the mission's vehicle.tracking_error_m (plan margins)"
    )
