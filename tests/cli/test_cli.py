"""The ``stl-preflight`` command line: scripts, errors as one line and exit status 2.

The command runs as ``python -m stl_preflight`` (the console script's own code path,
``stl_preflight.cli:main``), with this interpreter and this checkout's package.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
from cli_helpers import COMMAND, env_for, run

from stl_preflight import __version__
from stl_preflight.cli.main import main, one_line
from stl_preflight.stl.parser import parse_spec

pytestmark = pytest.mark.timeout(120)

SPEC = {
    "stl_formula": "G[0,60](!o1 & !o2) & (r1 U[0,30] g1)",
    "atomic_predicates": {"r1": "x >= 5", "o1": "x >= 1 & x <= 4 & y >= 3 & y <= 5"},
}


def test_cli_decompose_prints_ids_as_json_and_as_a_table(tmp_path: Path) -> None:
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps(SPEC))
    as_json = run("decompose", str(spec), "--mission", "school-bus", "--json", data_dir=tmp_path)
    assert as_json.returncode == 0, as_json.stderr
    data = json.loads(as_json.stdout)
    assert [(s["id"], s["text"], s["exact"]) for s in data["subformulas"]] == [
        ("s1", "G[0,60] !o1", True),
        ("s2", "G[0,60] !o2", True),
        ("s3", "G[0,30] r1", False),
        ("s4", "F[0,30] g1", False),
    ]
    as_table = run(
        "decompose", str(spec), "--mission", "school-bus", "--level", "0", data_dir=tmp_path
    )
    assert as_table.returncode == 0, as_table.stderr
    assert "s3  conjunct" in as_table.stdout and "r1 U[0,30] g1" in as_table.stdout


def test_cli_errors_are_one_line_on_stderr_with_exit_status_2(tmp_path: Path) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps({"stl_formula": "G[0,60](!o1 & F g1", "atomic_predicates": {}}))
    result = run("decompose", str(broken), "--mission", "school-bus", data_dir=tmp_path)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "never closed" in lines[0] and "Fix:" in lines[0]
    assert result.stdout == ""
    missing = run(
        "decompose",
        str(tmp_path / "nope.json"),
        "--mission",
        "school-bus",
        data_dir=tmp_path,
    )
    assert missing.returncode == 2 and "nope.json" in missing.stderr
    unknown = run("decompose", str(broken), "--mission", "moon-base", data_dir=tmp_path)
    assert unknown.returncode == 2 and "school-bus" in unknown.stderr


def test_cli_version_missions_and_schema(tmp_path: Path) -> None:
    version = run("--version", data_dir=tmp_path)
    assert version.returncode == 0 and version.stdout.strip() == f"stl-preflight {__version__}"
    missions = run("missions", data_dir=tmp_path)
    assert missions.returncode == 0
    assert [ln.split(":")[0] for ln in missions.stdout.splitlines() if not ln.startswith(" ")] == [
        "corridor",
        "corridor-windy",
        "half-plane",
        "half-plane-windy",
        "school-bus",
    ]
    schema = run("missions", "--schema", data_dir=tmp_path)
    assert schema.returncode == 0 and "regions" in json.loads(schema.stdout)["properties"]


def test_cli_python_dash_m_runs_the_same_command(tmp_path: Path) -> None:
    import sys

    result = subprocess.run(
        [sys.executable, "-m", "stl_preflight", "--version"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert result.returncode == 0 and result.stdout.strip() == f"stl-preflight {__version__}"


def test_cli_one_line_keeps_the_message_and_the_fix_but_not_the_caret() -> None:
    from stl_preflight.errors import SpecError

    with pytest.raises(SpecError) as caught:
        parse_spec({"stl_formula": "F[0,5] (g1", "atomic_predicates": {"g1": "x >= 1"}})
    line = one_line(caught.value)
    assert "\n" not in line and "^" not in line and "Fix:" in line


def test_cli_main_returns_2_without_a_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main([]) == 2
    assert "usage" in capsys.readouterr().err


def test_cli_missions_dir_opens_a_folder_and_nothing_else(tmp_path: Path) -> None:
    import shutil

    import stl_preflight.mission as mission_pkg

    folder, elsewhere = tmp_path / "missions", tmp_path / "elsewhere"
    folder.mkdir()
    elsewhere.mkdir()
    shutil.copy(
        Path(mission_pkg.__file__).parent / "bundled" / "corridor.yaml", folder / "mine.yaml"
    )
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"stl_formula": "F[0,10] g1"}))
    env = env_for(tmp_path)

    def decompose(ref: str, *extra: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(
            [*COMMAND, "decompose", str(spec), "--mission", ref, "--json", *extra],
            capture_output=True, text=True, timeout=100, env=env, cwd=elsewhere, check=False,
        )  # fmt: skip

    absent = decompose("mine.yaml")  # the working directory (elsewhere) holds no such file
    assert absent.returncode == 2 and "does not exist in the missions folders" in absent.stderr
    outside = decompose(str(folder / "mine.yaml"))  # a file outside the allowed folders
    assert outside.returncode == 2 and "not an allowed mission file" in outside.stderr
    assert "--missions-dir" in outside.stderr  # the fix names the flag that opens a folder
    for ref in ("mine.yaml", str(folder / "mine.yaml")):
        allowed = decompose(ref, "--missions-dir", str(folder))
        assert allowed.returncode == 0, allowed.stderr
        assert [s["text"] for s in json.loads(allowed.stdout)["subformulas"]] == ["F[0,10] g1"]
