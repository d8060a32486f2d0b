"""The read-only mission tools: ``list_missions`` and ``describe_mission``.

``describe_mission`` hands the LLM what the paper assumes every party shares: the map
(workspace, regions with their boxes, roles and active windows), the vehicle model, the
start state and the clock (time step, horizon). As structured content it is the mission
object itself, in the mission format; as text, a summary that a translation prompt can
quote; and a PNG of the map with labelled regions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from pydantic import BaseModel, Field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission, Region
from stl_preflight.tools.common import picture_path


class MissionSummary(BaseModel):
    """One bundled mission, in brief."""

    name: str
    description: str
    vehicle: str = Field(description="vehicle model, e.g. double_integrator")
    state_vars: list[str] = Field(description="the state variables an STL predicate may use")
    time_step_s: float
    horizon_steps: int
    regions: dict[str, list[str]] = Field(description="region names by role")
    examples: list[str] = Field(description="names of the example specs bundled with the mission")


class MissionList(BaseModel):
    """The bundled missions."""

    missions: list[MissionSummary]


class MissionDescription(BaseModel):
    """A mission: the object, a text summary and a map picture."""

    name: str
    mission: dict[str, Any] = Field(description="the mission object in the mission format")
    summary: str = Field(description="the map, vehicle, start and clock as text")
    pictures: list[str] = Field(description="paths of the saved PNG files (the map)")


# --------------------------------------------------------------------------- text


def _num(value: float) -> str:
    return f"{value:g}"


def _clock(minutes: float) -> str:
    total = round(minutes) % (24 * 60)
    return f"{total // 60:02d}:{total % 60:02d}"


def region_shape(region: Region) -> str:
    """``box [1, 4, 3, 5]`` / ``polygon [(0, 0), …]`` / ``predicate x > 0``."""
    if region.box is not None:
        return "box [" + ", ".join(_num(v) for v in region.box) + "]"
    if region.polygon is not None:
        return "polygon [" + ", ".join(f"({_num(x)}, {_num(y)})" for x, y in region.polygon) + "]"
    return f"predicate {region.predicate}"


def region_activity(mission: Mission, region: Region) -> str:
    """When an obstacle blocks: ``always``, ``never (inactive)``, or step windows with clock times."""
    windows = mission.active_windows(region)
    if windows is None:
        return "always"
    horizon = mission.horizon_steps
    inside = [(max(a, 0), min(b, horizon)) for a, b in windows if b >= 0 and a <= horizon]
    if not inside:
        return "never during this mission (inactive)"
    parts = []
    for a, b in inside:
        text = f"steps {a}-{b}"
        if mission.clock_start is not None:
            h, m = mission.clock_start.split(":")
            t0 = int(h) * 60 + int(m)
            dt_min = mission.time_step_s / 60.0
            text += f" ({_clock(t0 + a * dt_min)}-{_clock(t0 + b * dt_min)})"
        parts.append(text)
    return "active " + ", ".join(parts)


_ROLE_ORDER = ("start", "goal", "obstacle", "area", "zone")


def regions_by_role(mission: Mission) -> dict[str, list[Region]]:
    out: dict[str, list[Region]] = {}
    for role in _ROLE_ORDER:
        members = [r for r in mission.regions if r.role == role]
        if members:
            out[role] = members
    return out


def _bound(what: str, shape: str, value: float, unit: str) -> str:
    """``horizontal |velocity| <= 1 m/s`` (norm, the default) or ``… per axis``."""
    if shape == "per_axis":
        return f"|{what}| <= {_num(value)} {unit} per axis"
    return f"horizontal |{what}| (the norm) <= {_num(value)} {unit}"


def mission_summary(mission: Mission) -> str:
    """The mission as a few lines of text (what an LLM needs to write STL for it)."""
    ws = mission.workspace
    v = mission.vehicle
    lines = [f"Mission {mission.name}: {mission.description.strip()}".rstrip(": ")]
    bounds = f"x in [{_num(ws.x[0])}, {_num(ws.x[1])}] m, y in [{_num(ws.y[0])}, {_num(ws.y[1])}] m"
    if ws.z is not None:
        bounds += f", z in [{_num(ws.z[0])}, {_num(ws.z[1])}] m"
    lines.append(f"Workspace: {bounds}.")
    vehicle = f"Vehicle: {v.model}, {_bound('velocity', v.speed_limit, v.max_speed, 'm/s')}"
    if v.is_double:
        vehicle += f", {_bound('acceleration', v.accel_limit, v.accel, 'm/s^2')}"
    lines.append(vehicle + f"; state variables {', '.join(mission.state_vars)}.")
    start = mission.start.as_dict(mission.state_vars)
    lines.append("Start: " + ", ".join(f"{k} = {_num(val)}" for k, val in start.items()) + ".")
    horizon_s = mission.horizon_steps * mission.time_step_s
    clock = (
        f"One time step = {_num(mission.time_step_s)} s; horizon {mission.horizon_steps} steps "
        f"({_num(horizon_s)} s = {_num(horizon_s / 60.0)} min)"
    )
    if mission.clock_start is not None:
        h, m = mission.clock_start.split(":")
        t0 = int(h) * 60 + int(m)
        clock += f"; the mission starts at {mission.clock_start} and ends at {_clock(t0 + horizon_s / 60.0)}"
    lines.append(clock + ".")
    lines.append("Regions (box = [xmin, xmax, ymin, ymax]):")
    for role, members in regions_by_role(mission).items():
        lines.append(f"  {role}:")
        for r in members:
            text = f"    {r.name}: {region_shape(r)}"
            if role == "obstacle":
                text += f", {region_activity(mission, r)}"
            if r.description:
                text += f" — {r.description.strip()}"
            lines.append(text)
    if mission.obstacles():
        lines.append(
            "Obstacles are avoided by every check and plan while they are active, whatever the spec says."
        )
    if mission.examples:
        lines.append("Example specs: " + ", ".join(e.name for e in mission.examples) + ".")
    return "\n".join(lines)


# --------------------------------------------------------------------------- tools


def _summary(mission: Mission) -> MissionSummary:
    return MissionSummary(
        name=mission.name,
        description=mission.description.strip(),
        vehicle=mission.vehicle.model,
        state_vars=list(mission.state_vars),
        time_step_s=mission.time_step_s,
        horizon_steps=mission.horizon_steps,
        regions={
            role: [r.name for r in members] for role, members in regions_by_role(mission).items()
        },
        examples=[e.name for e in mission.examples],
    )


def list_missions() -> MissionList:
    """The bundled missions with their vehicle, clock, regions by role and example names."""
    from stl_preflight.mission.loader import bundled_missions

    return MissionList(missions=[_summary(m) for m in bundled_missions()])


def describe_mission(
    mission: str | Mapping[str, Any] | Mission,
    *,
    settings: Settings,
    picture: bool = True,
) -> MissionDescription:
    """The mission object, a text summary, and (``picture``) the map saved as a PNG.

    Mission files are read only from the settings' missions folders (see
    :func:`~stl_preflight.mission.loader.load_mission`).
    """
    from stl_preflight.mission.loader import dump_mission, load_mission

    m = load_mission(mission, settings=settings)
    pictures: Sequence[str] = ()
    if picture:
        from stl_preflight.mission.draw import render_mission_png

        path = render_mission_png(m, picture_path(settings, f"mission-{m.name}"))
        pictures = [str(path)]
    return MissionDescription(
        name=m.name,
        mission=dump_mission(m),
        summary=mission_summary(m),
        pictures=list(pictures),
    )
