"""The wheel and the sdist carry what the server needs at run time, and no GPL/LGPL code.

Oracle: the list of package data is taken from git (every tracked non-Python file under
``stl_preflight/``), not from the build configuration, so a data file that the build
leaves out is caught; the licence rule is read from the wheel's own METADATA.
"""

from __future__ import annotations

import json
import subprocess
import tarfile
import zipfile
from email.parser import Parser

import pytest
from packaging_helpers import ROOT, only

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]

# Copyleft vehicle libraries: allowed only behind an extra, never in the default install.
COPYLEFT = {"cflib", "pymavlink"}


def tracked_package_data() -> set[str]:
    listed = subprocess.run(
        ["git", "ls-files", "stl_preflight"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.split()
    return {p for p in listed if not p.endswith(".py") and (ROOT / p).is_file()}


def test_the_wheel_has_every_data_file_and_the_console_script(dist_dir) -> None:
    wheel = only(dist_dir, "stl_preflight-*.whl")
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        entry_points = next(n for n in names if n.endswith(".dist-info/entry_points.txt"))
        scripts = z.read(entry_points).decode()
    data = tracked_package_data()
    assert {"stl_preflight/mission/bundled/school-bus.yaml"} <= data  # the oracle sees data
    assert data <= names, f"missing from the wheel: {sorted(data - names)}"
    assert "stl-preflight = stl_preflight.cli:main" in scripts
    assert not any(n.startswith(("tests/", "bench/")) for n in names)


def test_the_default_install_requires_no_copyleft_vehicle_library(dist_dir) -> None:
    wheel = only(dist_dir, "stl_preflight-*.whl")
    with zipfile.ZipFile(wheel) as z:
        meta = next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))
        message = Parser().parsestr(z.read(meta).decode())
    requires = message.get_all("Requires-Dist") or []
    default = [r for r in requires if "extra ==" not in r]
    assert default, "the wheel declares no dependencies at all"
    for req in default:
        name = req.split(";")[0].strip().split(" ")[0]
        for sep in "<>=!~[":
            name = name.split(sep)[0]
        assert name.lower() not in COPYLEFT, f"{req} is in the default install"
    gated = {r.split(";")[0].split(">")[0].strip().lower() for r in requires if "extra ==" in r}
    assert gated >= COPYLEFT  # still installable, as opt-in extras
    # The MCP Registry proves ownership of a PyPI package by this marker in its description.
    name = json.loads((ROOT / "server.json").read_text(encoding="utf-8"))["name"]
    assert f"mcp-name: {name}" in str(message.get_payload())


def test_the_sdist_carries_the_listing_and_the_bundle_manifest(dist_dir) -> None:
    sdist = only(dist_dir, "stl_preflight-*.tar.gz")
    with tarfile.open(sdist) as t:
        names = {n.split("/", 1)[1] for n in t.getnames() if "/" in n}
    assert {"server.json", "mcpb/manifest.json", "pyproject.toml", "README.md"} <= names
    assert tracked_package_data() <= names
