"""The ``translate_command`` prompt: the map, the spec format and worked examples that fit it."""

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


def mission_argument(mission: str | Mapping[str, Any] | Mission) -> str:
    """How the tools' ``mission`` argument refers to this mission, as the prompt says it.

    The tools resolve a string exactly as this prompt did (a bundled name, or a file in
    the allowed folders), so a string is repeated as given: ``"warehouse.yaml"`` stays
    the file, never the ``name:`` written inside it (which names no bundled mission). A
    mission given inline has no name the tools could look up: the object is passed again.
    """
    if isinstance(mission, str):
        return f'`"mission": {json.dumps(mission.strip(), ensure_ascii=False)}`'
    return '`"mission"` set to the same mission object (inline) that you were given'


def _variable_examples(state_vars: tuple[str, ...]) -> str:
    """Example predicates that use only this vehicle's state variables."""
    examples = ["`x >= 1 & x <= 4 & y >= 3 & y <= 5`", "`1 <= x <= 4`", "`2*x + y <= 3`"]
    if "vx" in state_vars and "vy" in state_vars:
        examples.append("`vx^2 + vy^2 <= 1`")
    if "z" in state_vars:
        examples.append("`z >= 0.5`")
    return ", ".join(examples)


def _own_predicate_example(state_vars: tuple[str, ...]) -> str:
    """A worked example with predicates of its own, over this vehicle's state variables."""
    if "vx" in state_vars:
        command = (
            "Go to the charging pad (x between 2 and 3, y between 0 and 1) within 40\n"
            "steps while never flying faster than 0.5 m/s along x."
        )
        spec = (
            '{"stl_formula": "F[0,40](pad) & G[0,40](slow)",\n'
            '     "atomic_predicates": {"pad": "2 <= x <= 3 & 0 <= y <= 1", '
            '"slow": "vx <= 0.5 & vx >= -0.5"}}'
        )
    else:  # a single integrator: positions only (its velocity is the control, not a state)
        command = (
            "Go to the charging pad (x between 2 and 3, y between 0 and 1) within 40\n"
            "steps while staying below the line y = 8."
        )
        spec = (
            '{"stl_formula": "F[0,40](pad) & G[0,40](low)",\n'
            '     "atomic_predicates": {"pad": "2 <= x <= 3 & 0 <= y <= 1", "low": "y <= 8"}}'
        )
    return f'Command: "{command}"\n\n    {spec}'


def translate_command_prompt(command: str, mission: str | Mapping[str, Any] | Mission) -> str:
    """The prompt text asking an LLM to translate ``command`` into STL for ``mission``.

    Every example predicate uses only the mission's own state variables (a
    single-integrator mission has no ``vx``), and the closing instruction refers to the
    mission the way the tools accept it (``mission_argument``).
    """
    from stl_preflight.mission.loader import load_mission

    m = load_mission(mission)
    velocities = any(v.startswith("v") for v in m.state_vars)
    formulas = "\n".join(f"- `{r.name}` ({r.role}): `{region_formula_text(r)}`" for r in m.regions)
    return render(
        "translate_command",
        command=command.strip() or "(no command given)",
        map=mission_summary(m),
        region_formulas=formulas or "(this map has no named regions)",
        state_vars=", ".join(m.state_vars),
        state_units="positions in metres, velocities in m/s"
        if velocities
        else "positions in metres",
        variable_examples=_variable_examples(m.state_vars),
        own_predicate_example=_own_predicate_example(m.state_vars),
        mission_argument=mission_argument(mission),
        time_step_s=_num(m.time_step_s),
        horizon_steps=str(m.horizon_steps),
        region_names=", ".join(r.name for r in m.regions) or "none",
        mission_examples=_examples(m),
        mission_name=m.name,
    )
