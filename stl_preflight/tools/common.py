"""Argument types and small helpers shared by the tools.

The tools are plain functions over pydantic models (the MCP server, the CLI and the tests
call the same functions). Their arguments use the annotated types below so that every
front end publishes the same JSON schema with the same descriptions:

* ``SpecInput``  the paper's LLM output, ``{"stl_formula", "atomic_predicates",
  "time_unit"}``, as an object or as JSON text (some clients send objects as strings);
* ``MissionRef`` a bundled mission's name, a path to a .yaml/.json file, or the mission
  object inline;
* ``Level``      the decomposition level 0, 1 or 2.

``prepare(spec, mission, level, settings=…)`` is the one way a tool turns its raw
arguments into typed objects (the level checked, the mission loaded, the spec parsed
against it within the input limits, the decomposition): inner layers take the
``Mission``, the ``Spec`` and the ``Decomposition`` it returns.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, NamedTuple

from pydantic import Field

from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError

if TYPE_CHECKING:
    from stl_preflight.mission.model import Mission
    from stl_preflight.stl.ast import Spec
    from stl_preflight.stl.decompose import Decomposition

SpecInput = Annotated[
    dict[str, Any] | str,
    Field(
        description=(
            "The STL spec in the paper's format: an object "
            '{"stl_formula": "G[0,60](!o1 & !o2) & F[0,60](g1)", '
            '"atomic_predicates": {"o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5"}, '
            '"time_unit": "step"} (or the same as JSON text). Names that are not in '
            "atomic_predicates resolve to the mission's region names. time_unit is "
            '"step" (default) or "s".'
        )
    ),
]

MissionRef = Annotated[
    str | dict[str, Any],
    Field(
        description=(
            "The mission: a bundled mission's name (school-bus, corridor, half-plane; see "
            "list_missions), a path to a .yaml/.json mission file, or the mission object inline "
            "(the format of describe_mission)."
        )
    ),
]

Level = Annotated[
    int,
    Field(
        ge=0,
        le=2,
        description=(
            "Decomposition level: 0 = split G over & only (exact); 1 = also split U into "
            "G and F (conservative); 2 = also split F over & into G and F (conservative)."
        ),
    ),
]

LEVELS = (0, 1, 2)


def check_level(level: int) -> int:
    """``level`` if it is 0, 1 or 2, else a ``PreflightError`` that says which are allowed."""
    if isinstance(level, bool) or level not in LEVELS:
        raise PreflightError(
            f"decomposition level {level!r} does not exist",
            fix="use level 0 (exact rules only), 1 (default: also split U) or 2 (also split F over &)",
            code="bad_level",
        )
    return int(level)


class Prepared(NamedTuple):
    """A tool's arguments as typed objects (see :func:`prepare`)."""

    mission: Mission
    spec: Spec
    decomposition: Decomposition


def prepare(
    spec: Mapping[str, Any] | str | Spec,
    mission: str | Mapping[str, Any] | Mission,
    level: int,
    *,
    settings: Settings,
) -> Prepared:
    """Check ``level``, load ``mission`` (from the settings' missions folders), parse
    ``spec`` against its map within ``settings.limits``, and decompose it (the level-2
    split by set size on the map; intervals stay in the spec's units).

    Raises ``PreflightError`` (bad level), ``MissionError``, ``SpecError`` or
    ``SpecBudgetError``, each with its fix.
    """
    from stl_preflight.mission.geometry import set_size
    from stl_preflight.mission.loader import load_mission
    from stl_preflight.mission.resolve import parse_for_mission
    from stl_preflight.stl.decompose import decompose

    level = check_level(level)
    m = load_mission(mission, settings=settings)
    parsed = parse_for_mission(spec, m, limits=settings.limits)
    dec = decompose(parsed, level, set_size=lambda f: set_size(f, m))
    return Prepared(m, parsed, dec)


_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")
#: the longest file-name stem kept as written (file systems allow 255 bytes per name)
_MAX_STEM = 80


def picture_path(settings: Settings, stem: str) -> Path:
    """``settings.pictures_dir / <stem>.png`` with a file-system-safe stem; folder created.

    Characters other than letters, digits, ``_ . -`` become ``-``. A stem that was changed
    that way or is longer than 80 characters keeps its first 80 safe characters and gets
    12 hex digits of its SHA-256, so different names never share a file and no name is
    too long for the file system (a mission name may be any text).
    """
    settings.pictures_dir.mkdir(parents=True, exist_ok=True)
    safe = _UNSAFE.sub("-", stem).strip("-.") or "picture"
    if safe != stem or len(safe) > _MAX_STEM:
        digest = hashlib.sha256(stem.encode("utf-8", "surrogatepass")).hexdigest()[:12]
        safe = f"{safe[:_MAX_STEM].rstrip('-.')}-{digest}"
    return settings.pictures_dir / f"{safe}.png"
