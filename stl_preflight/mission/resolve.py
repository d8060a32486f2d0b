"""Parse a spec against a mission: its region names and its vehicle's state variables.

Names in the spec resolve to its ``atomic_predicates`` first, then to the mission's
regions (so ``!o1`` works without defining ``o1``). Interval ends are converted to steps
with the mission's clock: ``time_unit: "s"`` divides by ``time_step_s``; an interval the
LLM left open (``G φ``) ends at ``horizon_steps``.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from stl_preflight.config import InputLimits
from stl_preflight.mission.geometry import region_formulas
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission
from stl_preflight.stl.ast import Interval, Spec

__all__ = ["interval_steps", "parse_for_mission", "spec_horizon_steps"]


def parse_for_mission(
    spec: Spec | Mapping[str, Any] | str,
    mission: Mission | Mapping[str, Any] | str | Path,
    *,
    limits: InputLimits | None = None,
) -> Spec:
    """``spec`` (the paper's JSON as a dict or text, or an already parsed ``Spec``) parsed
    with the mission's regions, state variables and time step, within ``limits`` (default
    ``InputLimits()``). Raises ``SpecError`` (bad spec), ``MissionError`` (bad mission) or
    ``SpecBudgetError`` (beyond the limits)."""
    from stl_preflight.stl.parser import parse_spec

    if isinstance(spec, Spec):
        return spec
    m = load_mission(mission)
    return parse_spec(
        spec,
        regions=region_formulas(m),
        state_vars=m.state_vars,
        limits=limits,
        time_step_s=m.time_step_s,  # converts [0, 5 s] bounds; X is one step in seconds
    )


def interval_steps(interval: Interval, spec: Spec, mission: Mission) -> tuple[int, int]:
    """The inclusive step range of ``interval`` under the spec's unit and the mission clock."""
    return interval.to_steps(spec.time_unit, mission.time_step_s, mission.horizon_steps)


def spec_horizon_steps(spec: Spec, mission: Mission) -> int:
    """Steps of trajectory the spec needs beyond step 0 (nested interval ends add up)."""
    from stl_preflight.stl.robustness import formula_horizon

    return formula_horizon(
        spec.formula,
        time_unit=spec.time_unit,
        time_step_s=mission.time_step_s,
        horizon_steps=mission.horizon_steps,
    )
