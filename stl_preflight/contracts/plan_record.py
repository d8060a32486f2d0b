"""The stored ``plan`` record: one definition of its fields.

Written by the planner (:func:`stl_preflight.plan.planner.plan_record`, for ``plan_mission``
and the joint check's witness), stored signed (:mod:`stl_preflight.store`: the HMAC covers
the canonical JSON of ``model_dump()``), read back to fly
(:meth:`stl_preflight.vehicle.base.FlightPlan.from_record`), to warm-start a later plan of
the same spec (``key``) and to draw the map view.

The fields a reader relies on are required; the others default to ``None`` because records
written by older versions lack them (they still load: ``extra="allow"`` also keeps fields
this version does not know). ``mission`` is the mission as JSON, not a ``Mission``: this
leaf imports no layer, and the flight gate validates it again anyway. Numbers may be
``inf`` (a vacuous ``G``: robustness ``+inf``); the store writes them as the strings
``"Infinity"``/``"-Infinity"`` and ``float()`` reads them back, so validation accepts them.
"""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field


class PlanRecord(BaseModel):
    """A plan as stored (kind ``plan``, id ``p-…``)."""

    model_config = ConfigDict(extra="allow")

    spec: dict[str, Any] = Field(description="the raw spec dict as planned")
    mission: dict[str, Any] = Field(description="the mission as a dict (Mission fields)")
    level: int = Field(1, description="the decomposition level planned")
    verified: bool = Field(
        False, description="the robustness monitor accepted the plan on the original spec"
    )
    robustness: float | None = Field(None, description="on the original spec, continuous path")
    time_step_s: float | None = Field(
        None, description="the waypoints' step (the planning step; the mission's when absent)"
    )
    waypoints: list[dict[str, float]] = Field(
        description='timed states: {"t_s", "x", "y", ["z"], "vx", "vy", ["vz"]} and the inputs'
    )
    solver: dict[str, Any] = Field(default_factory=dict, description="solver statistics")
    key: str | None = Field(
        None, description="plan_key of the mission as planned: later plans of it start here"
    )
    objective: str | None = None
    map_robustness: float | None = Field(None, description="against the map's obstacles")
    min_margin: float | None = Field(None, description="the robustness margin planned with")
    mission_time_step_s: float | None = None
    substeps: int | None = Field(None, description="planning steps per mission step")
    horizon_steps: int | None = Field(None, description="mission steps planned")
