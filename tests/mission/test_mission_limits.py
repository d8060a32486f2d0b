"""Hostile missions: files outside the missions folders, oversize, deep, non-finite, huge.

Every case must end in a ``PreflightError`` with a fix (never a RecursionError, an
OverflowError or a hang), and no error may quote a file that is not an allowed mission.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import pytest
import yaml

from stl_preflight.config import Settings
from stl_preflight.errors import BudgetError, MissionError, PreflightError
from stl_preflight.mission.loader import dump_mission, load_mission

TINY: dict[str, Any] = {
    "name": "tiny",
    "workspace": {"x": [0, 4], "y": [0, 4]},
    "horizon_steps": 10,
    "start": {"x": 1, "y": 1},
    "regions": [{"name": "g", "box": [2, 3, 2, 3], "role": "goal"}],
}


def _settings(tmp_path: Path, *folders: Path, **changes: Any) -> Settings:
    return Settings.for_tests(tmp_path / "data").replace(missions_dirs=folders, **changes)


def _file_lines(path: str) -> list[str]:
    """The non-trivial lines of a system file, to assert that none of them is echoed."""
    text = Path(path).read_text(encoding="utf-8", errors="replace")
    return [line for line in text.splitlines() if len(line.strip()) >= 8]


# --------------------------------------------------------------------------- allowed folders


@pytest.mark.skipif(not os.access("/etc/passwd", os.R_OK), reason="needs a readable /etc/passwd")
def test_etc_passwd_is_refused_without_echoing_a_line(tmp_path: Path) -> None:
    lines = _file_lines("/etc/passwd")
    assert lines  # the marker file has content to leak
    settings = _settings(tmp_path, tmp_path / "missions")
    for ref in ("/etc/passwd", Path("/etc/passwd"), "../../../../../../etc/passwd"):
        with pytest.raises(MissionError) as err:
            load_mission(ref, settings=settings)
        text = str(err.value)
        assert err.value.code == "mission_not_allowed"
        assert "not an allowed mission file" in text and str(tmp_path / "missions") in text
        assert err.value.fix and "--missions-dir" in err.value.fix
        for line in lines:
            assert line not in text
        assert "root:x:0:0" not in text and "/bin/bash" not in text


def test_symlink_and_dotdot_cannot_leave_the_folder(tmp_path: Path) -> None:
    folder = tmp_path / "missions"
    folder.mkdir()
    outside = tmp_path / "secret.yaml"
    outside.write_text(yaml.safe_dump({**TINY, "name": "secret-mission-name"}))
    (folder / "link.yaml").symlink_to(outside)
    settings = _settings(tmp_path, folder)
    for ref in (
        "link.yaml",
        str(folder / "link.yaml"),
        "../secret.yaml",
        f"{folder}/../secret.yaml",
    ):
        with pytest.raises(MissionError, match="not an allowed mission file") as err:
            load_mission(ref, settings=settings)
        assert "secret-mission-name" not in str(err.value)
    # the same file inside the folder is read, by relative or absolute name
    (folder / "ok.yaml").write_text(outside.read_text())
    assert load_mission("ok.yaml", settings=settings).name == "secret-mission-name"
    assert load_mission(folder / "ok.yaml", settings=settings).name == "secret-mission-name"


def test_only_mission_suffixes_are_read(tmp_path: Path) -> None:
    folder = tmp_path / "missions"
    folder.mkdir()
    (folder / "notes.txt").write_text(yaml.safe_dump(TINY))
    with pytest.raises(MissionError, match="not an allowed mission file"):
        load_mission(str(folder / "notes.txt"), settings=_settings(tmp_path, folder))


def test_missions_dir_from_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir()
    second.mkdir()
    (second / "tiny.json").write_text(json.dumps(TINY))
    monkeypatch.setenv("STL_PREFLIGHT_MISSIONS_DIR", os.pathsep.join([str(first), str(second)]))
    settings = Settings(data_dir=tmp_path / "data")
    assert settings.missions_dirs == (first, second)
    assert load_mission("tiny.json", settings=settings).name == "tiny"
    # the working directory is no longer allowed once folders are configured
    monkeypatch.chdir(tmp_path)
    (tmp_path / "cwd.json").write_text(json.dumps(TINY))
    with pytest.raises(MissionError, match="not an allowed mission file"):
        load_mission(str(tmp_path / "cwd.json"), settings=settings)


def test_a_server_started_in_the_root_folder_reads_no_files(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Claude Desktop often starts servers in "/": the working-directory default must not
    # turn into "every .yaml/.json file on the machine".
    monkeypatch.delenv("STL_PREFLIGHT_MISSIONS_DIR", raising=False)
    monkeypatch.chdir("/")
    settings = Settings(data_dir=tmp_path / "data")
    assert settings.missions_dirs == ()
    (tmp_path / "tiny.json").write_text(json.dumps(TINY))
    with pytest.raises(MissionError, match="not an allowed mission file") as err:
        load_mission(str(tmp_path / "tiny.json"), settings=settings)
    assert "STL_PREFLIGHT_MISSIONS_DIR" in str(err.value)
    assert load_mission("school-bus", settings=settings).name == "school-bus"
    monkeypatch.chdir(tmp_path)  # any other folder is the default, as documented
    assert Settings(data_dir=tmp_path / "data").missions_dirs == (tmp_path,)


def test_bundled_missions_need_no_folder(tmp_path: Path) -> None:
    settings = _settings(tmp_path)  # no folder at all
    assert load_mission("school-bus", settings=settings).name == "school-bus"
    assert load_mission("school_bus.yaml", settings=settings).name == "school-bus"


def test_oversize_file_is_refused_with_its_size(tmp_path: Path) -> None:
    folder = tmp_path / "missions"
    folder.mkdir()
    big = {**TINY, "description": "x" * 5000}
    (folder / "big.json").write_text(json.dumps(big))
    size = (folder / "big.json").stat().st_size
    settings = _settings(tmp_path, folder, max_mission_bytes=2000)
    with pytest.raises(BudgetError) as err:
        load_mission("big.json", settings=settings)
    assert err.value.setting == "max_mission_bytes" and err.value.estimate == size
    assert "max_mission_bytes" in str(err.value) and err.value.fix
    assert "xxxxxxxxxx" not in str(err.value)
    # inline text is capped the same way
    with pytest.raises(BudgetError, match="max_mission_bytes"):
        load_mission(json.dumps(big), settings=settings)
    assert load_mission("big.json", settings=_settings(tmp_path, folder)).name == "tiny"


def test_syntax_and_validation_errors_show_short_excerpts(tmp_path: Path) -> None:
    folder = tmp_path / "missions"
    folder.mkdir()
    secret = "s3cr3t" * 500
    (folder / "bad.yaml").write_text(f"name: [unclosed {secret}\nworkspace: {{\n")
    settings = _settings(tmp_path, folder)
    with pytest.raises(MissionError, match="line") as err:
        load_mission("bad.yaml", settings=settings)
    assert secret not in str(err.value) and len(str(err.value)) < 1000
    key = "k" * 100_000
    with pytest.raises(MissionError, match="remove this field") as err:
        load_mission({**TINY, key: 1}, settings=settings)
    assert key not in str(err.value) and len(str(err.value)) < 2000
    many = {**TINY, "regions": [{"name": f"r{i}", "box": [1, 0, 0, 1]} for i in range(150)]}
    with pytest.raises(MissionError, match="and 130 more") as err:
        load_mission(many, settings=settings)
    assert "150 problem(s)" in str(err.value)


# --------------------------------------------------------------------------- sizes


def test_region_count_is_refused_before_validation(tmp_path: Path) -> None:
    data = {**TINY, "regions": [{"name": f"r{i}", "box": [0, 1, 0, 1]} for i in range(100_000)]}
    with pytest.raises(BudgetError) as err:
        load_mission(data, settings=_settings(tmp_path))
    assert err.value.setting == "max_regions" and err.value.estimate == 100_000
    assert err.value.limit == Settings().max_regions and err.value.fix


def test_duplicate_region_names_at_the_limit(tmp_path: Path) -> None:
    regions = [{"name": f"r{i % 100}", "box": [0, 1, 0, 1]} for i in range(Settings().max_regions)]
    with pytest.raises(MissionError, match="region names must be unique") as err:
        load_mission({**TINY, "regions": regions}, settings=_settings(tmp_path))
    assert "'r0'" in str(err.value) and "'r99'" in str(err.value)


def _deep_list(levels: int) -> Any:
    value: Any = 1
    for _ in range(levels):
        value = [value]
    return value


@pytest.mark.parametrize("levels", [150, 5000, 100_000])
def test_deep_nesting_is_a_budget_error(tmp_path: Path, levels: int) -> None:
    settings = _settings(tmp_path)
    as_json = json.dumps({**TINY, "examples": "PLACEHOLDER"}).replace(
        '"PLACEHOLDER"', "[" * levels + "]" * levels
    )
    as_yaml = "name: deep\nexamples:\n" + "".join(
        " " * (i + 1) + "- \n" for i in range(min(levels, 400))
    )
    as_flow = "name: deep\nexamples: " + "[" * levels + "]" * levels
    inputs: list[Any] = [as_json, as_yaml, as_flow]
    if levels <= 5000:
        inputs.append({**TINY, "examples": _deep_list(levels)})
    for ref in inputs:
        with pytest.raises(BudgetError) as err:
            load_mission(ref, settings=settings)
        assert err.value.setting == "max_nesting_depth" and err.value.fix


# --------------------------------------------------------------------------- finite numbers


def _school_bus() -> dict[str, Any]:
    return json.loads(json.dumps(dump_mission(load_mission("school-bus"))))


def _with(path: str, value: Any) -> dict[str, Any]:
    data = _school_bus()
    node = data
    keys = path.split(".")
    for key in keys[:-1]:
        node = node[int(key)] if isinstance(node, list) else node[key]
    last = keys[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return data


@pytest.mark.parametrize(
    ("path", "value", "where", "fix"),
    [
        ("workspace.x", [0, math.inf], "workspace.x[1]", "finite number"),
        ("workspace.y", [-math.inf, 10], "workspace.y[0]", "finite number"),
        ("workspace.x", [0, 1e9], "workspace", "within"),
        ("vehicle.max_speed", math.inf, "vehicle.max_speed", "finite number"),
        ("vehicle.max_speed", math.nan, "vehicle.max_speed", "finite number"),
        ("vehicle.max_accel", 1e300, "vehicle.max_accel", "at most 1000"),
        ("time_step_s", 1e12, "time_step_s", "at most 3600"),
        ("time_step_s", 1e-9, "time_step_s", "at least 0.001"),
        ("time_step_s", math.nan, "time_step_s", "finite number"),
        ("horizon_steps", 10**9, "horizon_steps", "at most 1000000"),
        ("start.x", math.nan, "start.x", "finite number"),
        ("regions.1.active", [[0, math.inf]], "regions[1] (o1).active[0][1]", "finite number"),
        ("regions.1.active", [[math.nan, 5]], "regions[1] (o1).active[0][0]", "finite number"),
        ("regions.1.box", [1, 4, 3, 1e300], "regions[1] (o1)", "within"),
        ("regions.1.box", list(range(100_000)), "regions[1] (o1)", "100000 numbers"),
        (
            "regions.4.polygon",
            [[0, 0], [1, 0], [1, 1]] * 100,
            "regions[4] (g1).polygon",
            "at most 256",
        ),
    ],
)
def test_non_finite_and_absurd_numbers_are_refused(
    tmp_path: Path, path: str, value: Any, where: str, fix: str
) -> None:
    data = _with(path, value)
    with pytest.raises(MissionError) as err:
        load_mission(data, settings=_settings(tmp_path))
    text = str(err.value)
    assert where in text and fix in text, text
    assert err.value.fix
    # the same numbers as JSON/YAML text (NaN, Infinity, .inf) are refused as well
    with pytest.raises(MissionError):
        load_mission(json.dumps(data), settings=_settings(tmp_path))


def test_yaml_inf_is_refused(tmp_path: Path) -> None:
    text = yaml.safe_dump(TINY).replace("- 4\n", "- .inf\n", 1)
    assert ".inf" in text
    with pytest.raises(MissionError, match="finite number"):
        load_mission(text, settings=_settings(tmp_path))


def test_every_bundled_mission_is_within_the_limits(tmp_path: Path) -> None:
    for name in ("school-bus", "corridor", "half-plane"):
        m = load_mission(name)
        assert load_mission(json.dumps(dump_mission(m)), settings=_settings(tmp_path)) == m


def test_errors_are_preflight_errors_with_fixes(tmp_path: Path) -> None:
    """A sweep of degenerate values: every one is refused with a fix, none crashes."""
    settings = _settings(tmp_path)
    for path in ("workspace.x", "time_step_s", "horizon_steps", "vehicle.max_speed", "start.y"):
        for value in (math.inf, -math.inf, math.nan, 1e308, -1e308, 0, -1, "x", None, [], {}):
            try:
                load_mission(_with(path, value), settings=settings)
            except PreflightError as exc:
                assert exc.fix, (path, value)
