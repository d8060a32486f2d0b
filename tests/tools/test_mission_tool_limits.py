"""describe_mission / decompose_stl on hostile missions: refused with a fix, nothing leaked."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import BudgetError, MissionError
from stl_preflight.mission.loader import dump_mission, load_mission
from stl_preflight.tools.common import picture_path
from stl_preflight.tools.decompose import decompose_stl
from stl_preflight.tools.missions import describe_mission


def _school_bus() -> dict[str, Any]:
    return json.loads(json.dumps(dump_mission(load_mission("school-bus"))))


@pytest.mark.skipif(not os.access("/etc/passwd", os.R_OK), reason="needs a readable /etc/passwd")
@pytest.mark.parametrize("tool", ["describe_mission", "decompose_stl"])
def test_etc_passwd_as_mission_is_refused_without_a_line_of_it(
    settings: Settings, tool: str
) -> None:
    lines = [ln for ln in Path("/etc/passwd").read_text().splitlines() if len(ln) >= 8]
    fields = {f for ln in lines for f in ln.split(":") if len(f) >= 6 and "/" not in f}
    with pytest.raises(MissionError) as err:
        if tool == "describe_mission":
            describe_mission("/etc/passwd", settings=settings, picture=False)
        else:
            decompose_stl("G !o1", 1, "/etc/passwd", settings=settings)
    text = str(err.value)
    assert "not an allowed mission file" in text and err.value.fix
    assert not [ln for ln in lines if ln in text]
    assert not [f for f in fields if f in text.replace("/etc/passwd", "")]


def test_a_mission_in_the_missions_folder_is_described(tmp_path: Path, settings: Settings) -> None:
    folder = tmp_path / "missions"
    folder.mkdir()
    (folder / "bus.json").write_text(json.dumps(_school_bus()))
    mine = settings.replace(missions_dirs=(folder,))
    assert describe_mission("bus.json", settings=mine, picture=False).name == "school-bus"
    assert decompose_stl("G !o1", 1, "bus.json", settings=mine).mission == "school-bus"
    with pytest.raises(MissionError, match="not an allowed"):
        describe_mission(str(folder / "bus.json"), settings=settings, picture=False)


def test_long_and_odd_mission_names_still_get_a_picture(settings: Settings) -> None:
    for name in ("m" * 200, "é/../" * 40, "a b"):
        data = {**_school_bus(), "name": name}
        out = describe_mission(data, settings=settings)
        (png,) = out.pictures
        path = Path(png)
        assert path.is_file() and path.parent == settings.pictures_dir
        assert len(path.name.encode()) <= 255 and path.name.endswith(".png")
    # distinct names never share a picture file
    assert picture_path(settings, "x" * 300) != picture_path(settings, "x" * 299 + "y")
    assert picture_path(settings, "a b") != picture_path(settings, "a-b")
    assert picture_path(settings, "mission-school-bus").name == "mission-school-bus.png"


def test_summary_states_the_norm_speed_bound(settings: Settings) -> None:
    text = describe_mission("school-bus", settings=settings, picture=False).summary
    assert "horizontal |velocity| (the norm) <= 1 m/s" in text
    per_axis = _school_bus()
    per_axis["vehicle"]["speed_limit"] = "per_axis"
    text = describe_mission(per_axis, settings=settings, picture=False).summary
    assert "|velocity| <= 1 m/s per axis" in text


def test_describe_refuses_100000_regions(settings: Settings) -> None:
    data = {
        **_school_bus(),
        "regions": [{"name": f"r{i}", "box": [0, 1, 0, 1]} for i in range(100_000)],
    }
    with pytest.raises(BudgetError) as err:
        describe_mission(data, settings=settings)
    assert err.value.setting == "max_regions" and err.value.estimate == 100_000


def test_million_step_horizon_lints_without_a_per_step_loop(settings: Settings) -> None:
    """The goal-inside-obstacle lint decides "active for the whole window" on the windows.

    g1 is covered by an obstacle active over [0, 600000] only; over a horizon of a million
    steps ``F g1`` can be met after step 600000, so there is no finding; ``F[0,500000] g1``
    can never be met (the obstacle covers the goal for the whole window).
    """
    data = _school_bus()
    data.pop("clock_start", None)
    data["horizon_steps"] = 1_000_000
    data["regions"] = [
        {"name": "g1", "box": [1, 2, 8, 9], "role": "goal"},
        {"name": "wall", "box": [0, 3, 7, 10], "role": "obstacle", "active": [[0, 600_000]]},
    ]

    def codes(formula: str) -> set[str]:
        return {d.code for d in decompose_stl(formula, 1, data, settings=settings).diagnostics}

    assert "goal-inside-obstacle" in codes("F[0,500000] g1")
    assert "goal-inside-obstacle" not in codes("F g1")
    data["horizon_steps"] = 10**9
    with pytest.raises(MissionError, match="horizon_steps") as err:
        decompose_stl("F g1", 1, data, settings=settings)
    assert "at most 1000000" in str(err.value)


@pytest.mark.skipif(not os.access("/etc/passwd", os.R_OK), reason="needs a readable /etc/passwd")
def test_prompts_read_missions_through_the_same_allow_list() -> None:
    """The mission argument of the prompts goes through load_mission: refused, not leaked."""
    from stl_preflight.prompts.feedback import explain_infeasibility_prompt
    from stl_preflight.prompts.translate import translate_command_prompt

    lines = [ln for ln in Path("/etc/passwd").read_text().splitlines() if len(ln) >= 8]
    with pytest.raises(MissionError, match="not an allowed mission file") as err:
        translate_command_prompt("fly to g1", "/etc/passwd")
    assert not [ln for ln in lines if ln in str(err.value)]
    report = {
        "verdict": "infeasible",
        "mission": "school-bus",
        "subformulas": [],
        "infeasible_ids": [],
        "original": "F[0,10] g1",
    }
    text = explain_infeasibility_prompt(report, mission="/etc/passwd")
    assert not [ln for ln in lines if ln in text]
