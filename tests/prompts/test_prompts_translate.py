"""``translate_command`` fits the mission: its examples parse for it, its mission reference loads.

Oracle: the project's own parser and loader, applied to what the prompt tells the LLM to
write and to pass (the prompt is right when following it works).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from stl_preflight.config import InputLimits, Settings
from stl_preflight.mission import load_mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.prompts.translate import translate_command_prompt
from stl_preflight.tools.decompose import decompose_stl

SINGLE = {
    "name": "warehouse",
    "description": "a single-integrator mission given as a file",
    "workspace": {"x": [0, 10], "y": [0, 10]},
    "time_step_s": 1,
    "horizon_steps": 40,
    "vehicle": {"model": "single_integrator", "max_speed": 1.0},
    "start": {"x": 1, "y": 1},
    "regions": [{"name": "shelf", "box": [8, 9, 8, 9], "role": "goal"}],
}


def own_specs(text: str) -> list[dict[str, object]]:
    """The worked example specs that define their own predicates (no map names needed)."""
    specs = []
    examples = text[text.index("## Examples") :]
    for block in re.findall(r"\n    (\{\"stl_formula\".*?\}\})", examples, flags=re.S):
        spec = json.loads(block)
        if spec.get("atomic_predicates"):
            specs.append(spec)
    return specs


def variable_examples(text: str) -> list[str]:
    line = text[text.index("- State variables:") : text.index("- Time:")]
    return re.findall(r"`([^`]+)`", line.split("e.g.", 1)[1])


@pytest.mark.parametrize("model", ["single_integrator", "double_integrator"])
def test_every_example_predicate_uses_the_missions_own_state_variables(
    model: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    vehicle = {"model": model, "max_speed": 1.0} | (
        {"max_accel": 1.0} if model == "double_integrator" else {}
    )
    (tmp_path / "warehouse.yaml").write_text(yaml.safe_dump({**SINGLE, "vehicle": vehicle}))
    monkeypatch.chdir(tmp_path)
    text = translate_command_prompt("Go to the shelf.", "warehouse.yaml")
    mission = load_mission("warehouse.yaml")
    examples = variable_examples(text)
    specs = own_specs(text)
    assert examples and specs
    for predicate in examples:
        data = {"stl_formula": "F[0,5] p", "atomic_predicates": {"p": predicate}}
        parse_for_mission(data, mission, limits=InputLimits())  # raises on an unknown variable
    for spec in specs:
        parse_for_mission(spec, mission, limits=InputLimits())
    uses_velocity = any("vx" in p for p in examples) or any("vx" in json.dumps(s) for s in specs)
    assert uses_velocity == (model == "double_integrator")


def test_a_file_mission_is_referred_to_the_way_the_tools_accept_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    folder = tmp_path / "maps"
    folder.mkdir()
    (folder / "store-room.yaml").write_text(yaml.safe_dump(SINGLE))  # name: warehouse inside
    monkeypatch.chdir(tmp_path)
    text = translate_command_prompt("Go to the shelf.", "maps/store-room.yaml")
    found = re.search(r'`"mission": ("[^"]*")`', text)
    assert found is not None, text[-400:]
    reference = json.loads(found.group(1))
    assert reference == "maps/store-room.yaml"  # not "warehouse", which names no mission
    settings = Settings(data_dir=tmp_path / "data", missions_dirs=(tmp_path,))
    spec = {"stl_formula": "F[0,30] shelf", "atomic_predicates": {}}
    result = decompose_stl(spec, 1, reference, settings=settings)  # the instruction works
    assert result.mission == "warehouse"
    bundled = translate_command_prompt("Go.", "corridor")
    assert '`"mission": "corridor"`' in bundled
    inline = translate_command_prompt("Go.", SINGLE)
    assert "same mission object (inline)" in inline
