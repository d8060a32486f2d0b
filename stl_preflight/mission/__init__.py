"""The world the STL talks about: workspace, named regions, hazards, vehicle, start.

``load_mission(ref)`` (bundled name, path, text, dict), ``region_formulas(mission)``,
``parse_for_mission(spec, mission)``, ``lint(spec, mission)``; drawing lives in
:mod:`stl_preflight.mission.draw` (imported on first use: it needs matplotlib);
:mod:`stl_preflight.mission.visibility` is the visibility-graph shortest path that the exact
reach verdicts and the planner's guide share.
"""

from __future__ import annotations

from typing import Any

from stl_preflight.mission.geometry import region_bounds, region_formula, region_formulas, set_size
from stl_preflight.mission.lint import Diagnostic, lint
from stl_preflight.mission.loader import (
    bundled_missions,
    bundled_names,
    dump_mission,
    load_mission,
    mission_schema,
)
from stl_preflight.mission.model import Example, Mission, Region, Start, Vehicle, Workspace
from stl_preflight.mission.resolve import parse_for_mission

__all__ = [
    "Diagnostic",
    "Example",
    "Mission",
    "Region",
    "Start",
    "Vehicle",
    "Workspace",
    "bundled_missions",
    "bundled_names",
    "draw_map",
    "dump_mission",
    "lint",
    "load_mission",
    "mission_schema",
    "parse_for_mission",
    "region_bounds",
    "region_formula",
    "region_formulas",
    "render_mission_png",
    "set_size",
]


def __getattr__(name: str) -> Any:
    if name in ("draw_map", "render_mission_png"):
        from stl_preflight.mission import draw

        return getattr(draw, name)
    raise AttributeError(f"module 'stl_preflight.mission' has no attribute {name!r}")
