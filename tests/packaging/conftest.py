"""Fixtures for the packaging tests: the built distributions and the repository root."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from packaging_helpers import ROOT

DIST_ENV = "STL_PREFLIGHT_DIST"


@pytest.fixture(scope="session")
def dist_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder with the wheel and the sdist: ``$STL_PREFLIGHT_DIST`` (what .ci/run built
    once with ``python -m build``), else built here the same way."""
    given = os.environ.get(DIST_ENV)
    if given:
        return Path(given)
    out = tmp_path_factory.mktemp("dist")
    subprocess.run(
        [sys.executable, "-m", "build", "--outdir", str(out), str(ROOT)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    return out


@pytest.fixture
def script() -> str:
    """The installed ``stl-preflight`` console script (next to the interpreter)."""
    here = Path(sys.executable).parent / "stl-preflight"
    if not here.is_file():
        pytest.fail(f"no stl-preflight console script next to {sys.executable} (run `make dev`)")
    return str(here)
