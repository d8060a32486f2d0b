"""The small tools and the prompt templates, called directly; the server's start-up cost."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import MissionError, PreflightError, SpecError
from stl_preflight.prompts import load_template, template_fields, template_names
from stl_preflight.prompts.translate import translate_command_prompt
from stl_preflight.stl.parser import spec_object
from stl_preflight.tools.common import check_level
from stl_preflight.tools.decompose import decompose_stl
from stl_preflight.tools.missions import describe_mission, list_missions


def test_tools_describe_mission_saves_the_map_and_summarises_the_clock(settings: Settings) -> None:
    result = describe_mission("school-bus", settings=settings)
    [picture] = result.pictures
    assert Path(picture).parent == settings.pictures_dir
    assert Path(picture).read_bytes().startswith(b"\x89PNG")
    assert "horizon 60 steps (1800 s = 30 min)" in result.summary
    assert "construction: box [4, 5, 0, 6], never during this mission (inactive)" in result.summary
    assert result.mission["regions"][1] == {
        "name": "o1",
        "role": "obstacle",
        "box": [1.0, 4.0, 3.0, 5.0],
        "description": "",
    }


def test_tools_list_missions_gives_roles_and_examples() -> None:
    missions = {m.name: m for m in list_missions().missions}
    assert set(missions) == {
        "corridor",
        "corridor-windy",
        "half-plane",
        "half-plane-windy",
        "school-bus",
    }
    bus = missions["school-bus"]
    assert bus.regions["goal"] == ["g1", "g2", "g3"] and "school" in bus.regions["obstacle"]
    assert "correct" in bus.examples and bus.state_vars == ["x", "y", "vx", "vy"]


def test_tools_decompose_is_deterministic_and_lints_against_the_map() -> None:
    spec = {
        "stl_formula": "F[0,60](g1) & G[0,60](!o1)",
        "atomic_predicates": {"g1": "x >= 1 & x <= 2 & y >= 5 & y <= 6"},
    }
    first = decompose_stl(spec, 1, "school-bus")
    again = decompose_stl(dict(spec), 1, "school-bus")
    assert first == again
    assert [s.id for s in first.subformulas] == ["s1", "s2"]
    # g1 is redefined with a box that disagrees with the map's g1: lint says so
    assert any("g1" in d.names for d in first.diagnostics)


def test_tools_reject_bad_levels_and_bad_json_with_a_fix() -> None:
    with pytest.raises(PreflightError, match="level"):
        check_level(5)
    with pytest.raises(SpecError) as caught:
        spec_object('{"stl_formula": "F g1",}')
    assert caught.value.position is not None and "Fix:" in str(caught.value)
    assert spec_object("F[0,5] g1") == {"stl_formula": "F[0,5] g1"}
    with pytest.raises(MissionError, match="school-bus"):
        decompose_stl({"stl_formula": "F g1"}, 1, "moon-base")


def test_prompts_translate_template_fields_are_all_filled() -> None:
    assert "translate_command" in template_names()
    fields = template_fields("translate_command")
    assert {
        "command",
        "map",
        "region_formulas",
        "state_vars",
        "horizon_steps",
        "mission_name",
    } <= fields
    text = translate_command_prompt("Reach g1 by step 20.", "corridor")
    assert "$" not in text.replace("$$", "")
    assert "Reach g1 by step 20." in text and "Mission corridor" in text
    with pytest.raises(KeyError, match="translate_command"):
        load_template("no-such-template")


def test_server_starts_without_importing_the_heavy_solvers(tmp_path: Path) -> None:
    code = (
        "import sys\n"
        "from pathlib import Path\n"
        "from stl_preflight.config import Settings\n"
        "from stl_preflight.server.app import build_server\n"
        f"build_server(Settings(data_dir=Path({str(tmp_path)!r})))\n"
        "heavy = sorted(m for m in ('jax', 'hj_reachability', 'highspy', 'matplotlib') if m in sys.modules)\n"
        "print(','.join(heavy))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=False
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == ""
