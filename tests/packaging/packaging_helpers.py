"""Helpers shared by the packaging tests (imported by name, like tests/reach/reach_helpers)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def only(folder: Path, pattern: str) -> Path:
    """The one file in ``folder`` matching ``pattern`` (else the test fails, naming them)."""
    found = sorted(folder.glob(pattern))
    if len(found) != 1:
        pytest.fail(f"expected one {pattern} in {folder}, found {[f.name for f in found]}")
    return found[0]


def substitute(text: str, values: dict[str, str]) -> str:
    """``${name}`` → ``values[name]`` (an MCP host's substitution; unknown names are an error)."""
    return re.sub(r"\$\{([^}]+)\}", lambda m: values[m.group(1)], text)
