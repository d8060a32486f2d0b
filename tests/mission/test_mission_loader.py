"""Loading missions: bundled names, paths, inline text and objects, and error texts."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

import jsonschema
import pytest
import yaml

from stl_preflight.errors import MissionError
from stl_preflight.mission import (
    bundled_missions,
    bundled_names,
    dump_mission,
    load_mission,
    mission_schema,
)
from stl_preflight.mission.model import Mission

SMALL = {
    "name": "tiny",
    "workspace": {"x": [0, 4], "y": [0, 4]},
    "horizon_steps": 10,
    "start": {"x": 1, "y": 1},
    "regions": [{"name": "g", "box": [2, 3, 2, 3], "role": "goal"}],
}


def test_bundled_names_and_package_data() -> None:
    assert bundled_names() == [
        "corridor", "corridor-windy", "half-plane", "half-plane-windy", "school-bus",
    ]  # fmt: skip
    files = {p.name for p in resources.files("stl_preflight.mission").joinpath("bundled").iterdir()}
    assert {"school-bus.yaml", "corridor.yaml", "half-plane.yaml"} <= files
    assert [m.name for m in bundled_missions()] == bundled_names()


@pytest.mark.parametrize("ref", ["school-bus", "School_Bus", " SCHOOL-BUS ", "school_bus.yaml"])
def test_load_by_name_is_tolerant(ref: str) -> None:
    assert load_mission(ref).name == "school-bus"


def test_unknown_name_lists_bundled() -> None:
    with pytest.raises(MissionError) as err:
        load_mission("school-van")
    text = str(err.value)
    for name in ("corridor", "half-plane", "school-bus"):
        assert name in text
    assert "Fix:" in text


def test_load_from_yaml_and_json_paths(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)  # files are read only from the missions folders (default: cwd)
    y = tmp_path / "tiny.yaml"
    y.write_text(yaml.safe_dump(SMALL))
    j = tmp_path / "tiny.json"
    j.write_text(json.dumps(SMALL))
    assert load_mission(y) == load_mission(str(j)) == load_mission(SMALL)
    assert load_mission(str(y)).region("g") is not None


def test_missing_path_says_so(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    with pytest.raises(MissionError, match="does not exist"):
        load_mission(str(tmp_path / "nope.yaml"))


def test_inline_json_and_yaml_text() -> None:
    assert load_mission(json.dumps(SMALL)).name == "tiny"
    assert load_mission(yaml.safe_dump(SMALL)).name == "tiny"


def test_mission_passes_through() -> None:
    m = load_mission("corridor")
    assert load_mission(m) is m


def test_yaml_clock_times_stay_text() -> None:
    text = (
        "name: clock\nworkspace: {x: [0, 1], y: [0, 1]}\nhorizon_steps: 5\ntime_step_s: 60\n"
        "clock_start: 8:30\nstart: {x: 0.5, y: 0.5}\n"
        "regions:\n  - {name: s, box: [0, 1, 0, 1], role: obstacle, active_clock: [[8:00, 9:00]]}\n"
    )
    m = load_mission(text)
    assert m.clock_start == "8:30"
    assert m.active_windows(m.regions[0])[0] == (-30, 30)


def test_validation_error_names_fields_and_fixes() -> None:
    bad = {
        "name": "bad",
        "workspace": {"x": [0, 10]},
        "horizon_steps": 0,
        "start": {"x": 1, "y": 1},
        "regions": [
            {"name": "o1", "box": [1, 2, 3]},
            {"name": "a", "box": [0, 1, 0, 1], "colour": "red"},
            {"name": "b", "box": [0, 1, 0, 1], "role": "wall"},
        ],
    }
    with pytest.raises(MissionError) as err:
        load_mission(bad)
    text = str(err.value)
    assert "workspace.y: Field required (fix: add this field)" in text
    assert "horizon_steps:" in text and "greater than or equal to 1" in text
    assert "regions[0] (o1)" in text and "[xmin, xmax, ymin, ymax]" in text
    assert "regions[1] (a).colour" in text and "remove this field" in text
    assert "regions[2] (b).role" in text and "use one of" in text
    assert "Fix:" in text


def test_bad_yaml_text() -> None:
    with pytest.raises(MissionError, match="neither valid JSON nor valid YAML"):
        load_mission("name: [unclosed\nworkspace: {")


def test_not_a_mapping() -> None:
    with pytest.raises(MissionError, match="mapping"):
        load_mission("- just\n- a list\n")


def test_dump_round_trips_every_bundled_mission() -> None:
    for m in bundled_missions():
        data = dump_mission(m)
        json.dumps(data)  # JSON-ready
        again = load_mission(data)
        assert again == m
        assert load_mission(json.dumps(data)) == m
    sb = dump_mission(load_mission("school-bus"))
    construction = next(r for r in sb["regions"] if r["name"] == "construction")
    assert construction["active"] == []
    assert "active" not in next(r for r in sb["regions"] if r["name"] == "o1")


def test_schema_is_valid_json_schema_and_accepts_bundled() -> None:
    schema = mission_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$id"].endswith("mission.json")
    assert schema["title"]
    for key in ("workspace", "regions", "vehicle", "start", "horizon_steps", "time_step_s"):
        assert key in schema["properties"]
    validator = jsonschema.Draft202012Validator(schema)
    for m in bundled_missions():
        validator.validate(dump_mission(m))
    assert list(validator.iter_errors({"name": "x"}))  # missing workspace etc.


def test_schema_matches_model() -> None:
    assert mission_schema()["properties"].keys() == Mission.model_json_schema()["properties"].keys()
