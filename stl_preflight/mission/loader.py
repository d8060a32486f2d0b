"""Load missions: a bundled name, a file path, JSON/YAML text, a dict, or a ``Mission``.

``load_mission("school-bus")`` (case-insensitive; ``-`` and ``_`` are interchangeable),
``load_mission("my/map.yaml")``, ``load_mission('{"name": ...}')``,
``load_mission({...})``. Validation problems become one ``MissionError`` whose text lists
each problem as ``field.path: message`` with a fix, so an LLM can repair the object
(:mod:`.validation_errors` writes it).

YAML is read with a safe loader that keeps ``8:30`` a string (plain YAML 1.1 would read
it as the sexagesimal integer 510), because clock times are written that way.

Tool arguments are hostile (an LLM can be prompt-injected), so a mission *file* is read
only if, after ``~``, ``..`` and symlinks are resolved, it is a regular ``.yaml``/``.yml``/
``.json`` file of at most ``Settings.max_mission_bytes`` inside one of
``Settings.missions_dirs`` (the working directory by default); the bundled missions are
always available by name. Anything else is refused with the same message whether it
exists or not, and no error quotes a file that is not an allowed mission: syntax and
validation errors show at most a short excerpt of the offending value. Before validation
the data's nesting depth and region count are checked against the input limits
(:class:`~stl_preflight.config.InputLimits`), so a hostile mission is refused before it
costs anything.
"""

from __future__ import annotations

import json
import os
import re
import stat
from collections.abc import Mapping
from functools import cache, lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from stl_preflight.config import InputLimits, Settings
from stl_preflight.errors import (
    TRUNCATED_FIX,
    BudgetError,
    MissionError,
    excerpt,
    json_truncated,
)
from stl_preflight.mission.model import Mission
from stl_preflight.mission.validation_errors import format_validation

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


def _too_deep(source: str, depth: str, limits: InputLimits) -> BudgetError:
    return BudgetError(
        f"{source} nests {depth} levels deep; the limit is max_nesting_depth = "
        f"{limits.max_nesting_depth} (a mission nests about 5)",
        fix="send the mission in the documented format (stl-preflight --schema); "
        "it needs no deep nesting",
        code="too_deep",
        setting="max_nesting_depth",
        limit=limits.max_nesting_depth,
    )


def _yaml_depth_ok(text: str, source: str, limits: InputLimits) -> None:
    """Refuse YAML nested deeper than the limit, from the parser's event stream.

    PyYAML's composer recurses once per level (a RecursionError near 300 levels), its event
    parser does not, so the depth is counted on the events before anything is composed.
    Syntax errors are left to the real load, which reports them.
    """
    depth = 0
    try:
        for event in yaml.parse(text, Loader=_Loader):
            if isinstance(event, yaml.CollectionStartEvent):
                depth += 1
                if depth > limits.max_nesting_depth:
                    raise _too_deep(source, f"more than {limits.max_nesting_depth}", limits)
            elif isinstance(event, yaml.CollectionEndEvent):
                depth -= 1
    except yaml.YAMLError:
        return


def _yaml_problem(exc: yaml.YAMLError, text: str) -> str:
    """What PyYAML objects to and where, with a short excerpt of that line (never more)."""
    if not isinstance(exc, yaml.MarkedYAMLError) or exc.problem_mark is None:
        return "invalid YAML"
    mark = exc.problem_mark
    lines = text.splitlines()
    line = lines[mark.line] if 0 <= mark.line < len(lines) else ""
    what = " ".join(p for p in (exc.context, exc.problem) if p) or "invalid YAML"
    return f"{what} at line {mark.line + 1}, column {mark.column + 1}: {excerpt(line.strip())}"


def _parse_text(text: str, source: str, limits: InputLimits) -> Any:
    """JSON or YAML text → Python data (JSON is tried first: it is also YAML, mostly).

    The text is at most ``max_mission_bytes`` long (checked by the caller); nesting deeper
    than ``max_nesting_depth`` is refused before the recursive part of either parser runs
    (JSON's C decoder stops itself with a RecursionError, which is turned into the same
    refusal).
    """
    stripped = text.strip()
    json_error: json.JSONDecodeError | None = None
    if stripped.startswith(("{", "[")):
        try:
            return json.loads(stripped)
        except json.JSONDecodeError as exc:
            json_error = exc
        except RecursionError:
            raise _too_deep(source, "hundreds of", limits) from None
    if json_error is not None and json_truncated(json_error):
        raise MissionError(
            f"{source} is truncated: its JSON ends before the mission object is complete "
            f"({json_error.msg} at line {json_error.lineno} column {json_error.colno}, "
            f"the end of the text)",
            fix=TRUNCATED_FIX,
            code="mission_syntax",
        )
    _yaml_depth_ok(text, source, limits)
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        where = (
            f" ({json_error.msg} at line {json_error.lineno} column {json_error.colno})"
            if json_error
            else ""
        )
        raise MissionError(
            f"{source} is neither valid JSON nor valid YAML{where}: {_yaml_problem(exc, text)}",
            fix="give a mission object (JSON or YAML) with name, workspace, horizon_steps, start, regions",
            code="mission_syntax",
        ) from None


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
    source = f"bundled mission {file_name}"
    return _validate(_parse_text(text, source, InputLimits()), source, InputLimits())


def bundled_missions() -> list[Mission]:
    """Every bundled mission, sorted by name."""
    return [_load_bundled(name) for name in bundled_names()]


def _nesting_depth(data: Any, limit: int) -> int:
    """Depth of nested mappings and lists in ``data`` (iterative; stops past ``limit``)."""
    deepest = 0
    stack: list[tuple[Any, int]] = [(data, 1)]
    while stack:
        node, depth = stack.pop()
        if isinstance(node, Mapping):
            children: Any = node.values()
        elif isinstance(node, list | tuple):
            children = node
        else:
            continue
        deepest = max(deepest, depth)
        if deepest > limit:
            return deepest
        stack.extend((child, depth + 1) for child in children)
    return deepest


def _check_size(data: Mapping[str, Any], source: str, limits: InputLimits) -> None:
    """Region count, then nesting depth, before the validator walks the data."""
    regions = data.get("regions")
    if isinstance(regions, list | tuple) and len(regions) > limits.max_regions:
        raise BudgetError(
            f"{source} has {len(regions):,} regions; the limit is max_regions = "
            f"{limits.max_regions:,}",
            fix="describe the map with fewer, larger regions (merge neighbouring boxes, use "
            "one polygon or predicate region for a whole area)",
            code="too_many_regions",
            setting="max_regions",
            estimate=len(regions),
            limit=limits.max_regions,
        )
    depth = _nesting_depth(data, limits.max_nesting_depth)
    if depth > limits.max_nesting_depth:
        raise _too_deep(source, f"more than {limits.max_nesting_depth}", limits)


def _validate(data: Any, source: str, limits: InputLimits) -> Mission:
    if not isinstance(data, Mapping):
        raise MissionError(
            f"{source} must be a mission object (a mapping), got {type(data).__name__}",
            fix="give an object with name, workspace, horizon_steps, start and regions",
            code="mission_invalid",
        )
    _check_size(data, source, limits)
    try:
        return Mission.model_validate(dict(data))
    except ValidationError as exc:
        raise format_validation(exc, data, source) from None


# --------------------------------------------------------------------------- entry point


def _looks_like_text(text: str) -> bool:
    stripped = text.strip()
    return stripped.startswith(("{", "[")) or "\n" in stripped


def _looks_like_path(text: str) -> bool:
    return not _looks_like_text(text) and (
        text.strip().lower().endswith(_SUFFIXES) or "/" in text or "\\" in text
    )


def _folders(settings: Settings) -> list[Path]:
    """The allowed folders, resolved (a folder that cannot be resolved allows nothing)."""
    out: list[Path] = []
    for folder in settings.missions_dirs:
        try:
            out.append(Path(folder).expanduser().resolve())
        except (OSError, RuntimeError):
            continue
    return out


def _not_allowed(ref: str | Path, folders: list[Path]) -> MissionError:
    where = ", ".join(str(f) for f in folders) or "(none configured)"
    return MissionError(
        f"{excerpt(str(ref), 200)} is not an allowed mission file: mission files are read only "
        f"from .yaml, .yml or .json files in the missions folders ({where}); the bundled "
        f"missions are {', '.join(bundled_names())}",
        fix="give a bundled mission name, the mission object inline (the format of "
        "describe_mission), or the name of a .yaml/.json file in a missions folder; the "
        "server's operator can add a folder with --missions-dir DIR or the environment "
        "variable STL_PREFLIGHT_MISSIONS_DIR",
        code="mission_not_allowed",
    )


def _allowed_path(ref: str | Path, settings: Settings) -> Path | None:
    """The regular mission file ``ref`` names inside an allowed folder; ``None`` if the
    place is allowed but holds no file; ``MissionError`` if it is not allowed.

    A relative path is looked up in each folder in turn. ``..`` and symlinks are resolved
    first, so neither can lead out of a folder; the resolved file must end in .yaml, .yml
    or .json.
    """
    folders = _folders(settings)
    raw = Path(ref).expanduser()
    candidates = [raw] if raw.is_absolute() else [folder / raw for folder in folders]
    allowed_somewhere = False
    for candidate in candidates:
        try:
            real = candidate.resolve()
        except (OSError, RuntimeError):
            continue
        if real.suffix.lower() not in _SUFFIXES or not any(
            real.is_relative_to(folder) for folder in folders
        ):
            continue
        allowed_somewhere = True
        try:
            mode = real.stat().st_mode
        except OSError:
            continue
        if stat.S_ISREG(mode):
            return real
    if not allowed_somewhere:
        raise _not_allowed(ref, folders)
    return None


def _read_file(path: Path, limits: InputLimits) -> str:
    """The text of an allowed mission file, at most ``max_mission_bytes`` of it."""
    cap = limits.max_mission_bytes
    try:
        size = path.stat().st_size
        with path.open("rb") as handle:
            data = handle.read(cap + 1)
    except OSError as exc:
        raise MissionError(
            f"cannot read mission file {excerpt(path.name)}: {os.strerror(exc.errno or 0)}",
            fix="give a readable UTF-8 .yaml or .json file",
            code="mission_not_found",
        ) from None
    if len(data) > cap:
        raise BudgetError(
            f"mission file {excerpt(path.name)} is {max(size, len(data)):,} bytes; the limit "
            f"is max_mission_bytes = {cap:,}",
            fix="a mission is a few kilobytes: describe the map with fewer regions",
            code="mission_too_large",
            setting="max_mission_bytes",
            estimate=max(size, len(data)),
            limit=cap,
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise MissionError(
            f"mission file {excerpt(path.name)} is not UTF-8 text (byte {exc.start})",
            fix="save the mission as UTF-8 YAML or JSON",
            code="mission_syntax",
        ) from None


def _check_text_size(text: str, limits: InputLimits) -> None:
    if len(text) > limits.max_mission_bytes:
        raise BudgetError(
            f"the mission text is {len(text):,} characters; the limit is max_mission_bytes = "
            f"{limits.max_mission_bytes:,}",
            fix="a mission is a few kilobytes: describe the map with fewer regions",
            code="mission_too_large",
            setting="max_mission_bytes",
            estimate=len(text),
            limit=limits.max_mission_bytes,
        )


def load_mission(
    ref: str | Path | Mapping[str, Any] | Mission, *, settings: Settings | None = None
) -> Mission:
    """The mission that ``ref`` names or spells out.

    ``ref``: a ``Mission`` (returned as is); a mapping (validated); a ``Path`` or a string
    ending in .yaml/.yml/.json or containing a slash (read from disk, only from the
    ``settings.missions_dirs``; see the module docstring); JSON or YAML text (a string with
    ``{`` or a newline); otherwise a bundled mission's name. ``settings`` default to
    ``Settings()`` (the environment's missions folder, else the working directory).
    Raises ``MissionError`` naming every invalid field, or listing the bundled names, and
    ``BudgetError`` for a mission beyond the input limits.
    """
    if isinstance(ref, Mission):
        return ref
    settings = settings if settings is not None else Settings()
    limits = settings.limits
    if isinstance(ref, Mapping):
        return _validate(ref, "the mission object", limits)
    if isinstance(ref, Path) or (isinstance(ref, str) and _looks_like_path(ref)):
        canonical = _canonical(Path(ref).name)
        bundled = isinstance(ref, str) and not re.search(r"[/\\]", ref)
        bundled = bundled and canonical in _bundled_texts()
        try:
            path = _allowed_path(ref, settings)
        except MissionError:
            if bundled:  # "school_bus.yaml": a bundled mission's file name
                return _load_bundled(canonical)
            raise
        if path is None:
            if bundled:
                return _load_bundled(canonical)
            folders = ", ".join(str(f) for f in _folders(settings))
            raise MissionError(
                f"mission file {excerpt(str(ref), 200)} does not exist in the missions folders "
                f"({folders})",
                fix=f"give an existing .yaml/.json file there or a bundled mission name: {', '.join(bundled_names())}",
                code="mission_not_found",
            )
        source = f"mission file {excerpt(path.name)}"
        return _validate(_parse_text(_read_file(path, limits), source, limits), source, limits)
    if not isinstance(ref, str):
        raise MissionError(
            f"a mission is a name, a path, or an object; got {type(ref).__name__}",
            fix=f"give a bundled mission name ({', '.join(bundled_names())}), a file path, or a mission object",
            code="mission_invalid",
        )
    text = ref.strip()
    if _looks_like_text(text):
        _check_text_size(text, limits)
        return _validate(_parse_text(text, "the mission text", limits), "the mission text", limits)
    canonical = _canonical(text)
    if canonical in _bundled_texts():
        return _load_bundled(canonical)
    raise MissionError(
        f"unknown mission {excerpt(ref)}; the bundled missions are: {', '.join(bundled_names())}",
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
