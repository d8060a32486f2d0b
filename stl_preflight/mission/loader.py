"""Load missions: a bundled name, a file path, JSON/YAML text, a dict, or a ``Mission``.

``load_mission("school-bus")`` (case-insensitive; ``-`` and ``_`` are interchangeable),
``load_mission("my/map.yaml")``, ``load_mission('{"name": ...}')``,
``load_mission({...})``. Validation problems become one ``MissionError`` whose text lists
each problem as ``field.path: message`` with a fix, so an LLM can repair the object.

YAML is read with a safe loader that keeps ``8:30`` a string (plain YAML 1.1 would read
it as the sexagesimal integer 510), because clock times are written that way.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from functools import cache, lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from stl_preflight.errors import MissionError
from stl_preflight.mission.model import Mission

_SUFFIXES = (".yaml", ".yml", ".json")

# --------------------------------------------------------------------------- YAML


class _Loader(yaml.SafeLoader):
    """SafeLoader without YAML 1.1 sexagesimal numbers (``8:30`` stays a string)."""


_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_Loader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag not in (_INT, _FLOAT)]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver(
    _INT,
    re.compile(r"^(?:[-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(?:0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+)$"),
    list("-+0123456789"),
)
_Loader.add_implicit_resolver(
    _FLOAT,
    re.compile(
        r"^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?"
        r"|[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)"
        r"|\.[0-9_]+(?:[eE][-+]?[0-9]+)?"
        r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
    ),
    list("-+0123456789."),
)


def _parse_text(text: str, source: str) -> Any:
    """JSON or YAML text → Python data (JSON is tried first: it is also YAML, mostly)."""
    stripped = text.strip()
    if stripped.startswith(("{", "[")):
        try:
            return json.loads(stripped)
        except json.JSONDecodeError as exc:
            json_error = exc
        else:
            json_error = None
    else:
        json_error = None
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        where = (
            f" ({json_error.msg} at line {json_error.lineno} column {json_error.colno})"
            if json_error
            else ""
        )
        raise MissionError(
            f"{source} is neither valid JSON nor valid YAML{where}: {exc}",
            fix="give a mission object (JSON or YAML) with name, workspace, horizon_steps, start, regions",
            code="mission_syntax",
        ) from exc


# --------------------------------------------------------------------------- bundled


def _canonical(name: str) -> str:
    text = name.strip().lower().replace("_", "-").replace(" ", "-")
    for suffix in _SUFFIXES:
        if text.endswith(suffix):
            text = text[: -len(suffix)]
    return text


def _bundled_dir() -> Any:
    return resources.files("stl_preflight.mission").joinpath("bundled")


@lru_cache(maxsize=1)
def _bundled_texts() -> dict[str, tuple[str, str]]:
    """canonical name → (file name, text) of every bundled mission file."""
    out: dict[str, tuple[str, str]] = {}
    for entry in sorted(_bundled_dir().iterdir(), key=lambda e: e.name):
        if entry.is_file() and entry.name.endswith(_SUFFIXES):
            out[_canonical(entry.name)] = (entry.name, entry.read_text(encoding="utf-8"))
    return out


def bundled_names() -> list[str]:
    """Names of the bundled missions, sorted (``corridor``, ``half-plane``, ``school-bus``)."""
    return sorted(_bundled_texts())


@cache
def _load_bundled(canonical: str) -> Mission:
    file_name, text = _bundled_texts()[canonical]
    return _validate(
        _parse_text(text, f"bundled mission {file_name}"), f"bundled mission {file_name}"
    )


def bundled_missions() -> list[Mission]:
    """Every bundled mission, sorted by name."""
    return [_load_bundled(name) for name in bundled_names()]


# --------------------------------------------------------------------------- validation


def _fix_for(error: Mapping[str, Any]) -> str:
    kind = str(error.get("type", ""))
    if kind == "missing":
        return "add this field"
    if kind == "extra_forbidden":
        return "remove this field (or check its spelling against the mission schema)"
    if kind.startswith(("float", "int")):
        return "give a number"
    if kind.startswith(("tuple", "list")):
        return "give a list, e.g. [xmin, xmax] or [[a, b], ...]"
    if kind == "literal_error":
        expected = error.get("ctx", {}).get("expected")
        return f"use one of {expected}" if expected else "use one of the allowed values"
    if kind in ("greater_than", "greater_than_equal"):
        return "give a larger (positive) value"
    if kind == "string_pattern_mismatch":
        return "use a name made of letters, digits and _ that starts with a letter or _ (e.g. o1, goal_a)"
    if kind.startswith("string"):
        return "give a text value (quote it in YAML, e.g. '08:30')"
    if kind in ("dict_type", "model_type", "model_attributes_type"):
        return "give an object (mapping) here"
    return "correct this value (see the mission schema: stl-preflight --schema)"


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
                    label += f" ({node['name']})"
            else:
                node = None
            parts.append(label)
        else:
            parts.append(("." if parts else "") + str(item))
            node = node.get(item) if isinstance(node, Mapping) else None
    return "".join(parts) or "(mission)"


def _format_validation(exc: ValidationError, data: Any, source: str) -> MissionError:
    lines = [f"{source} is not a valid mission ({exc.error_count()} problem(s)):"]
    fixes: list[str] = []
    for error in exc.errors():
        loc = tuple(
            x for x in error["loc"] if not (isinstance(x, str) and x.startswith("function-"))
        )
        msg = str(error["msg"]).removeprefix("Value error, ")
        fix = _fix_for(error) if error["type"] != "value_error" else ""
        where = _location(loc, data)
        lines.append(f"- {where}: {msg}" + (f" (fix: {fix})" if fix else ""))
        if fix:
            fixes.append(f"{where}: {fix}")
    return MissionError(
        "\n".join(lines),
        fix="correct the fields listed above and send the whole mission again; "
        "`stl-preflight --schema` prints the mission JSON schema",
        code="mission_invalid",
    )


def _validate(data: Any, source: str) -> Mission:
    if not isinstance(data, Mapping):
        raise MissionError(
            f"{source} must be a mission object (a mapping), got {type(data).__name__}",
            fix="give an object with name, workspace, horizon_steps, start and regions",
            code="mission_invalid",
        )
    try:
        return Mission.model_validate(dict(data))
    except ValidationError as exc:
        raise _format_validation(exc, data, source) from None


# --------------------------------------------------------------------------- entry point


def _looks_like_text(text: str) -> bool:
    stripped = text.strip()
    return stripped.startswith(("{", "[")) or "\n" in stripped


def _looks_like_path(text: str) -> bool:
    return not _looks_like_text(text) and (
        text.strip().lower().endswith(_SUFFIXES) or "/" in text or "\\" in text
    )


def load_mission(ref: str | Path | Mapping[str, Any] | Mission) -> Mission:
    """The mission that ``ref`` names or spells out.

    ``ref``: a ``Mission`` (returned as is); a mapping (validated); a ``Path`` or a string
    ending in .yaml/.yml/.json or containing a slash (read from disk); JSON or YAML text
    (a string with ``{`` or a newline); otherwise a bundled mission's name.
    Raises ``MissionError`` naming every invalid field, or listing the bundled names.
    """
    if isinstance(ref, Mission):
        return ref
    if isinstance(ref, Mapping):
        return _validate(ref, "the mission object")
    if isinstance(ref, Path) or (isinstance(ref, str) and _looks_like_path(ref)):
        path = Path(ref).expanduser()
        if not path.is_file():
            canonical = _canonical(path.name)
            if isinstance(ref, str) and "/" not in ref and canonical in _bundled_texts():
                return _load_bundled(canonical)
            raise MissionError(
                f"mission file {str(path)!r} does not exist",
                fix=f"give an existing .yaml/.json path or a bundled mission name: {', '.join(bundled_names())}",
                code="mission_not_found",
            )
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise MissionError(
                f"cannot read mission file {str(path)!r}: {exc}",
                fix="give a readable UTF-8 .yaml or .json file",
                code="mission_not_found",
            ) from exc
        return _validate(
            _parse_text(text, f"mission file {path.name}"), f"mission file {path.name}"
        )
    if not isinstance(ref, str):
        raise MissionError(
            f"a mission is a name, a path, or an object; got {type(ref).__name__}",
            fix=f"give a bundled mission name ({', '.join(bundled_names())}), a file path, or a mission object",
            code="mission_invalid",
        )
    text = ref.strip()
    if _looks_like_text(text):
        return _validate(_parse_text(text, "the mission text"), "the mission text")
    canonical = _canonical(text)
    if canonical in _bundled_texts():
        return _load_bundled(canonical)
    raise MissionError(
        f"unknown mission {ref!r}; the bundled missions are: {', '.join(bundled_names())}",
        fix="use one of those names, a path to a .yaml/.json mission file, or an inline mission object",
        code="mission_not_found",
    )


# --------------------------------------------------------------------------- schema and dump

SCHEMA_ID = "https://stl-preflight.dev/schema/mission.json"


def mission_schema() -> dict[str, Any]:
    """The published JSON schema of the mission format (draft 2020-12)."""
    schema = Mission.model_json_schema()
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "stl-preflight mission",
        **{k: v for k, v in schema.items() if k != "title"},
    }


def dump_mission(mission: Mission) -> dict[str, Any]:
    """The mission as a JSON-ready dict in the documented format; ``load_mission`` of it
    gives an equal ``Mission`` (``None`` fields are left out, so ``active: []`` survives
    and an absent ``active`` stays absent)."""
    return mission.model_dump(mode="json", exclude_none=True)
