"""Result models of the execution tools (pydantic, so MCP clients get an output schema).

Numbers that can be non-finite (robustness: −∞ when an ``F`` window was never flown,
+∞ for a vacuous ``G``) are ``jsonsafe.JsonFloat``: their JSON form is a number or the
string ``"Infinity"``/``"-Infinity"``/``"NaN"``, and the output schema says exactly that,
so a report validates against its own schema in every state.

``interrupted``: the server process that flew the flight stopped (crash, kill -9) before
the vehicle landed; found at the next start-up (``flights.mark_interrupted``), with the
last telemetry and what the vehicle's own failsafe is expected to do (``failsafe``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

from pydantic import BaseModel, Field, PrivateAttr

from stl_preflight.jsonsafe import JsonFloat

if TYPE_CHECKING:
    from stl_preflight.vehicle.base import FlightPlan

FlightStatus = Literal["completed", "aborted", "failed", "in_progress", "refused", "interrupted"]


class FlightProposal(BaseModel):
    """What would fly: the text a confirmation prompt shows, and the gates already passed."""

    plan_id: str
    backend: str
    uri: str | None = None
    summary: str = Field(
        description="mission, duration, max speed, area: for a confirmation prompt"
    )
    checks_passed: list[str] = Field(default_factory=list)
    duration_s: float
    max_speed_mps: float
    area: str
    _plan: FlightPlan | None = PrivateAttr(default=None)

    @property
    def plan(self) -> FlightPlan | None:
        """The plan the gates loaded and passed (not serialised): what ``execute_on_drone`` flies."""
        return self._plan


class TelemetrySummary(BaseModel):
    samples: int = 0
    duration_s: float = 0.0
    max_tracking_error_m: JsonFloat | None = Field(
        default=None, description="max distance flown↔planned at the spec's steps"
    )
    final_position: list[float] | None = None
    min_battery_fraction: float | None = None
    max_horizontal_error_m: JsonFloat | None = Field(
        default=None, description="max horizontal distance flown↔planned over the path's samples"
    )
    suggested_tracking_error_m: JsonFloat | None = Field(
        default=None,
        description="the vehicle.tracking_error_m this flight justifies (postflight.suggest_tracking_error)",
    )
    calibration: str = Field(default="", description="the suggestion in words")


class Violation(BaseModel):
    """A subformula (decomposition ID at the plan's level) the flown trajectory violated."""

    id: str
    text: str
    robustness: JsonFloat
    time_s: JsonFloat | None = Field(
        default=None, description="first time it was violated (G) / end of the window missed (F)"
    )
    window_s: list[JsonFloat] | None = None
    note: str = ""


class FlightReport(BaseModel):
    flight_id: str
    plan_id: str
    status: FlightStatus
    backend: str
    uri: str | None = None
    simulated: bool | None = Field(
        default=None, description="what the link reported, not what the URI suggests"
    )
    message: str = ""
    progress: float = Field(default=0.0, description="fraction of the planned path flown, 0..1")
    telemetry: TelemetrySummary = Field(default_factory=lambda: TelemetrySummary())
    robustness: JsonFloat | None = Field(
        default=None,
        description="robustness of the flown trajectory on the original spec "
        "(-Infinity: a deadline the flight never reached)",
    )
    satisfied: bool | None = None
    complete: bool = Field(
        default=False,
        description="the flown signal covers the whole plan (robustness is a verdict)",
    )
    violated_ids: list[str] = Field(default_factory=list)
    violations: list[Violation] = Field(default_factory=list)
    events: list[str] = Field(default_factory=list)
    pictures: list[str] = Field(default_factory=list)
    last_telemetry_time: float | None = Field(
        default=None, description="Unix time of the last telemetry sample stored (interrupted)"
    )
    failsafe: str = Field(
        default="",
        description="interrupted: what the vehicle's own failsafe is expected to do now",
    )
