"""Result models of the execution tools (pydantic, so MCP clients get an output schema)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

FlightStatus = Literal["completed", "aborted", "failed", "in_progress", "refused"]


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


class TelemetrySummary(BaseModel):
    samples: int = 0
    duration_s: float = 0.0
    max_tracking_error_m: float | None = Field(
        default=None, description="max distance flown↔planned at the spec's steps"
    )
    final_position: list[float] | None = None
    min_battery_fraction: float | None = None


class Violation(BaseModel):
    """A subformula (decomposition ID at the plan's level) the flown trajectory violated."""

    id: str
    text: str
    robustness: float
    time_s: float | None = Field(
        default=None, description="first time it was violated (G) / end of the window missed (F)"
    )
    window_s: list[float] | None = None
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
    robustness: float | None = Field(
        default=None, description="robustness of the flown trajectory on the original spec"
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
