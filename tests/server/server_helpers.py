"""Helpers of the end-to-end server tests (a module, not ``conftest``: test files import it
by name, and ``from conftest import`` resolves to whichever conftest pytest imported first)."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

from stl_preflight.config import Settings


def console_script() -> str:
    """The installed ``stl-preflight`` console script (next to the interpreter, else on PATH)."""
    here = Path(sys.executable).parent / "stl-preflight"
    if here.is_file():
        return str(here)
    found = shutil.which("stl-preflight")
    if found is None:
        pytest.fail("the stl-preflight console script is not installed (run `make dev`)")
    return found


def server_env(settings: Settings) -> dict[str, str]:
    env = dict(os.environ)
    env["STL_PREFLIGHT_DATA_DIR"] = str(settings.data_dir)
    return env
