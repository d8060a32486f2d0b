"""A mission's validation errors in words an LLM can act on: where, what, and the fix.

Pydantic locates a problem as ``('regions', 2, 'box')``; :func:`format_validation` writes
``- regions[2] (o1).box: <message> (fix: …)``: a location names a region by its ``name``,
a misspelt key gets the field it probably meant (``did_you_mean`` over every field of the
mission models), a section key such as ``obstacles:`` gets "list them under ``regions:``
with ``role: obstacle``", and a wrong literal the allowed values. Names are quoted as short
excerpts only (tool arguments are hostile, ``loader.py``).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from functools import cache
from typing import Any

from pydantic import BaseModel, ValidationError

from stl_preflight.errors import MissionError, did_you_mean, excerpt
from stl_preflight.mission.model import ROLE_MEANINGS

#: top-level keys that mean "regions of this role" (``obstacles:`` instead of regions)
_SECTION_ROLES = {
    "obstacles": "obstacle",
    "obstacle": "obstacle",
    "hazards": "obstacle",
    "no_fly_zones": "obstacle",
    "goals": "goal",
    "goal": "goal",
    "targets": "goal",
    "areas": "area",
    "zones": "zone",
}


@cache
def _field_names() -> frozenset[str]:
    """Every field name of the mission models (the spellings a misspelt key is matched to)."""
    from stl_preflight.mission import model as models

    return frozenset(
        name
        for obj in vars(models).values()
        if isinstance(obj, type)
        and issubclass(obj, BaseModel)
        and obj.__module__ == models.__name__
        for name in obj.model_fields
    )


def _value_at(loc: tuple[Any, ...], data: Any) -> Any:
    """The input value at an error's location (None where the path does not lead)."""
    node = data
    for item in loc:
        in_list = isinstance(item, int) and isinstance(node, list | tuple) and 0 <= item < len(node)
        if not (in_list or (isinstance(node, Mapping) and item in node)):
            return None
        node = node[item]
    return node


def _extra_fix(loc: tuple[Any, ...]) -> str:
    key = str(loc[-1]) if loc else ""
    role = _SECTION_ROLES.get(key.lower().replace("-", "_"))
    if len(loc) == 1 and role is not None:
        return (
            f"a mission has no {key!r} key: list them under `regions:` with `role: {role}`, "
            f"e.g. regions: [{{name: o1, box: [1, 4, 3, 5], role: {role}}}]"
        )
    meant = did_you_mean(key, _field_names(), cutoff=0.75)
    if meant is not None and meant != key:
        return f"did you mean {meant!r}? rename the field (see the mission schema)"
    return "remove this field (or check its spelling against the mission schema)"


def _literal_fix(error: Mapping[str, Any], loc: tuple[Any, ...], data: Any) -> str:
    expected = str(error.get("ctx", {}).get("expected") or "")
    options = re.findall(r"'([^']*)'", expected)
    value = _value_at(loc, data)
    meant = did_you_mean(str(value), options) if isinstance(value, str) and options else None
    text = f"did you mean {meant!r}? " if meant is not None else ""
    text += f"use one of {expected}" if expected else "use one of the allowed values"
    if loc and loc[-1] == "role":
        text += f" ({ROLE_MEANINGS})"
    return text


def _fix_for(error: Mapping[str, Any], data: Any = None) -> str:
    kind = str(error.get("type", ""))
    loc = tuple(error.get("loc") or ())
    if kind == "missing":
        return "add this field"
    if kind == "extra_forbidden":
        return _extra_fix(loc)
    if kind.startswith(("float", "int")):
        return "give a number"
    if kind.startswith(("tuple", "list")):
        return "give a list, e.g. [xmin, xmax] or [[a, b], ...]"
    if kind == "literal_error":
        return _literal_fix(error, loc, data)
    if kind == "finite_number":
        return "give a finite number (not NaN or Infinity)"
    if kind in ("greater_than", "greater_than_equal"):
        limit = error.get("ctx", {}).get("ge", error.get("ctx", {}).get("gt"))
        return (
            f"give a larger value (at least {limit})" if limit else "give a larger (positive) value"
        )
    if kind in ("less_than", "less_than_equal"):
        limit = error.get("ctx", {}).get("le", error.get("ctx", {}).get("lt"))
        return (
            f"give a smaller value (at most {limit})"
            if limit is not None
            else "give a smaller value"
        )
    if kind == "string_too_long":
        return "give a shorter text"
    if kind == "too_long":
        limit = error.get("ctx", {}).get("max_length")
        return f"give at most {limit} items" if limit is not None else "give fewer items"
    if kind == "string_pattern_mismatch":
        return "use a name made of letters, digits and _ that starts with a letter or _ (e.g. o1, goal_a)"
    if kind.startswith("string"):
        return "give a text value (quote it in YAML, e.g. '08:30')"
    if kind in ("dict_type", "model_type", "model_attributes_type"):
        return "give an object (mapping) here"
    return "correct this value (see the mission schema: stl-preflight --schema)"


def _label(value: object) -> str:
    """A key or name as it appears in an error location: short, whatever the input."""
    text = str(value)
    return text if len(text) <= 40 else excerpt(text, 40)


def _location(loc: tuple[Any, ...], data: Any) -> str:
    """``('regions', 2, 'box')`` → ``regions[2] (o1).box`` using the region's name if it has one."""
    parts: list[str] = []
    node = data
    for item in loc:
        if isinstance(item, int):
            label = f"[{item}]"
            if isinstance(node, list | tuple) and 0 <= item < len(node):
                node = node[item]
                if isinstance(node, Mapping) and isinstance(node.get("name"), str):
                    label += f" ({_label(node['name'])})"
            else:
                node = None
            parts.append(label)
        else:
            parts.append(("." if parts else "") + _label(item))
            node = node.get(item) if isinstance(node, Mapping) else None
    return "".join(parts) or "(mission)"


#: problems listed in one validation error (the rest are counted)
_MAX_PROBLEMS = 20


def format_validation(exc: ValidationError, data: Any, source: str) -> MissionError:
    """One ``MissionError`` listing ``exc``'s problems (at most ``_MAX_PROBLEMS``), each
    located by names and with its fix."""
    lines = [f"{source} is not a valid mission ({exc.error_count()} problem(s)):"]
    fixes: list[str] = []
    errors = exc.errors(include_input=False, include_url=False)
    for error in errors[:_MAX_PROBLEMS]:
        loc = tuple(
            x for x in error["loc"] if not (isinstance(x, str) and x.startswith("function-"))
        )
        msg = str(error["msg"]).removeprefix("Value error, ")
        fix = _fix_for({**error, "loc": loc}, data) if error["type"] != "value_error" else ""
        where = _location(loc, data)
        lines.append(f"- {where}: {msg}" + (f" (fix: {fix})" if fix else ""))
        if fix:
            fixes.append(f"{where}: {fix}")
    if len(errors) > _MAX_PROBLEMS:
        lines.append(f"- … and {len(errors) - _MAX_PROBLEMS} more")
    return MissionError(
        "\n".join(lines),
        fix="correct the fields listed above and send the whole mission again; "
        "`stl-preflight --schema` prints the mission JSON schema",
        code="mission_invalid",
    )
