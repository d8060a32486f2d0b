"""Running the command line as a user does: ``python -m stl_preflight`` in a bare environment.

``python -m stl_preflight`` runs ``stl_preflight.cli:main``, the console script's entry
point, with this interpreter and this checkout's package (``PYTHONPATH`` is passed on).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

COMMAND = [sys.executable, "-m", "stl_preflight"]


def env_for(data_dir: Path) -> dict[str, str]:
    """A bare environment (no user settings), with this checkout importable."""
    env = {"PATH": "/usr/bin:/bin", "STL_PREFLIGHT_DATA_DIR": str(data_dir), "HOME": str(data_dir)}
    if os.environ.get("PYTHONPATH"):
        env["PYTHONPATH"] = os.environ["PYTHONPATH"]
    return env


def run(*args: str, data_dir: Path, stdin: str | None = None) -> subprocess.CompletedProcess[str]:
    """``stl-preflight ARGS`` with ``stdin`` as its input (none: end of file at once)."""
    return subprocess.run(
        [*COMMAND, *args],
        capture_output=True,
        text=True,
        timeout=200,
        env=env_for(data_dir),
        input=stdin if stdin is not None else "",
        check=False,
    )
