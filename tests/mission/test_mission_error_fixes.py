"""Errors whose fix sends the caller the right way: the corrected input then loads.

Each case is a mistake LLMs and people make; the test applies the fix the error gives (as
a retrying model would) and checks that the result is accepted.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import MissionError, SpecError, did_you_mean, json_truncated
from stl_preflight.mission import load_mission
from stl_preflight.mission.model import ROLE_MEANINGS
from stl_preflight.stl.parser import parse_spec

MISSION: dict[str, Any] = {
    "name": "w",
    "workspace": {"x": [0, 10], "y": [0, 10]},
    "time_step_s": 1,
    "horizon_steps": 20,
    "vehicle": {"model": "single_integrator", "max_speed": 1},
    "start": {"x": 1, "y": 1},
    "regions": [{"name": "g1", "box": [8, 9, 8, 9], "role": "goal"}],
}


def fix_of(exc: pytest.ExceptionInfo[Exception]) -> str:
    return str(exc.value)


def test_an_obstacles_key_is_sent_to_regions_with_role_obstacle() -> None:
    bad = {**MISSION, "obstacles": [{"name": "o1", "box": [2, 3, 2, 3]}]}
    with pytest.raises(MissionError) as caught:
        load_mission(bad)
    text = fix_of(caught)
    assert "list them under `regions:` with `role: obstacle`" in text
    assert "remove this field" not in text
    fixed = {**MISSION, "regions": [*MISSION["regions"], {"name": "o1", "box": [2, 3, 2, 3],
                                                         "role": "obstacle"}]}  # fmt: skip
    assert [r.name for r in load_mission(fixed).obstacles()] == ["o1"]


def test_a_misspelt_role_and_field_get_did_you_mean_and_roles_are_explained() -> None:
    gaol = {**MISSION, "regions": [{"name": "g1", "box": [8, 9, 8, 9], "role": "gaol"}]}
    with pytest.raises(MissionError) as caught:
        load_mission(gaol)
    text = fix_of(caught)
    assert "did you mean 'goal'?" in text and ROLE_MEANINGS in text
    vehical = {k: v for k, v in MISSION.items() if k != "vehicle"} | {"vehical": {}}
    with pytest.raises(MissionError, match="did you mean 'vehicle'"):
        load_mission(vehical)
    zzz = {**MISSION, "zzz": 1}  # nothing close: the old advice stands
    with pytest.raises(MissionError, match="remove this field"):
        load_mission(zzz)


def test_roles_are_explained_in_the_schema() -> None:
    from stl_preflight.mission import mission_schema

    assert ROLE_MEANINGS in json.dumps(mission_schema())
    assert "only" in ROLE_MEANINGS and "obstacle" in ROLE_MEANINGS


def test_a_truncated_mission_file_is_called_truncated(tmp_path: Path) -> None:
    whole = json.dumps(MISSION)
    path = tmp_path / "cut.json"
    path.write_text(whole[: len(whole) // 2])
    settings = Settings(data_dir=tmp_path / "data", missions_dirs=(tmp_path,))
    with pytest.raises(MissionError) as caught:
        load_mission(str(path), settings=settings)
    assert "truncated" in str(caught.value) and "trailing commas" not in str(caught.value)
    path.write_text(whole)  # the fix: the whole text
    assert load_mission(str(path), settings=settings).name == "w"
    typo = whole.replace('"horizon_steps": 20', '"horizon_steps": 20,,')
    path.write_text(typo)  # a mistyped (not cut) file is not called truncated
    with pytest.raises(MissionError) as caught:
        load_mission(str(path), settings=settings)
    assert "truncated" not in str(caught.value)


def test_a_spec_key_formula_is_renamed_to_stl_formula() -> None:
    with pytest.raises(SpecError) as caught:
        parse_spec({"formula": "F[0,5] (x >= 1)"})
    fix = caught.value.fix or ""
    assert "rename 'formula' to 'stl_formula'" in fix
    new_key = re.search(r"to '(\w+)'", fix)
    assert new_key is not None
    assert parse_spec({new_key.group(1): "F[0,5] (x >= 1)"}) is not None
    with pytest.raises(SpecError) as both:  # the real key is there too: drop the extra one
        parse_spec({"stl_formula": "F[0,5] (x >= 1)", "formula": "x"})
    assert "remove 'formula'" in (both.value.fix or "")


def test_a_truncated_spec_is_called_truncated_and_a_typo_is_not() -> None:
    whole = json.dumps({"stl_formula": "F[0,5] (x >= 1)", "atomic_predicates": {}})
    with pytest.raises(SpecError) as cut:
        parse_spec(whole[:-8])
    assert "truncated" in cut.value.message and "every {, [" in (cut.value.fix or "")
    with pytest.raises(SpecError) as typo:
        parse_spec(whole.replace(":", "=", 1))
    assert "truncated" not in typo.value.message


@pytest.mark.parametrize(
    ("text", "cut"),
    [('{"a": 1', True), ('{"a": "xy', True), ('{"a": [1, 2', True), ('{"a" 1}', False),
     ('{"a": 1,, "b": 2}', False)],
)  # fmt: skip
def test_json_truncated(text: str, cut: bool) -> None:
    with pytest.raises(json.JSONDecodeError) as caught:
        json.loads(text)
    assert json_truncated(caught.value) is cut


def test_did_you_mean() -> None:
    assert did_you_mean("gaol", ["obstacle", "goal", "area"]) == "goal"
    assert did_you_mean("GOAL", ["goal"]) == "goal"
    assert did_you_mean("xyz", ["goal", "area"]) is None
