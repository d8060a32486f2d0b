"""The ``translate_command`` prompt: the map, the spec format and worked examples."""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

from stl_preflight.mission.model import Mission, Region
from stl_preflight.prompts import render
from stl_preflight.tools.missions import mission_summary


def _num(value: float) -> str:
    return f"{value:g}"


def region_formula_text(region: Region) -> str:
    """The region's set as a predicate text (boxes spelled out; polygons as vertices)."""
    if region.box is not None:
        b = region.box
        parts = [
            f"x >= {_num(b[0])}",
            f"x <= {_num(b[1])}",
            f"y >= {_num(b[2])}",
            f"y <= {_num(b[3])}",
        ]
        if len(b) == 6:
            parts += [f"z >= {_num(b[4])}", f"z <= {_num(b[5])}"]
        return " & ".join(parts)
    if region.polygon is not None:
        return "convex polygon with vertices " + ", ".join(
            f"({_num(x)}, {_num(y)})" for x, y in region.polygon
        )
    return str(region.predicate)


def _examples(mission: Mission) -> str:
    if not mission.examples:
        return ""
    lines = [f"Examples for mission {mission.name}:", ""]
    for ex in mission.examples:
        command = " ".join(ex.command.split())
        lines.append(f'Command: "{command}"')
        lines.append("")
        lines.append("    " + json.dumps(ex.spec, ensure_ascii=False))
        lines.append("")
    return "\n".join(lines)


def translate_command_prompt(command: str, mission: str | Mapping[str, Any] | Mission) -> str:
    """The prompt text asking an LLM to translate ``command`` into STL for ``mission``."""
    from stl_preflight.mission.loader import load_mission

    m = load_mission(mission)
    formulas = "\n".join(f"- `{r.name}` ({r.role}): `{region_formula_text(r)}`" for r in m.regions)
    return render(
        "translate_command",
        command=command.strip() or "(no command given)",
        map=mission_summary(m),
        region_formulas=formulas or "(this map has no named regions)",
        state_vars=", ".join(m.state_vars),
        time_step_s=_num(m.time_step_s),
        horizon_steps=str(m.horizon_steps),
        region_names=", ".join(r.name for r in m.regions) or "none",
        mission_examples=_examples(m),
        mission_name=m.name,
    )
