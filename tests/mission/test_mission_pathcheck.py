"""check_path: obstacles only while active (continuous windows), workspace over the whole path,
the spec only up to the horizon."""

from __future__ import annotations

import math
from typing import Any

import pytest

from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.pathcheck import check_path, map_constraints
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.stl.continuous import Trajectory


def mission(active: list[list[float]] | None = None, horizon: int = 4) -> Any:
    region: dict[str, Any] = {"name": "o", "box": [4, 6, 4, 6], "role": "obstacle"}
    if active is not None:
        region["active"] = active
    return load_mission(
        {
            "name": "pc",
            "workspace": {"x": [0, 10], "y": [0, 10]},
            "time_step_s": 1.0,
            "horizon_steps": horizon,
            "vehicle": {"model": "single_integrator", "max_speed": 5.0},
            "start": {"x": 3, "y": 4.5},
            "regions": [region, {"name": "g", "box": [8, 9, 8, 9], "role": "goal"}],
        }
    )


# step 0 -> 1 cuts o's corner (depth 0.25); then it flies on to the goal
PATH = Trajectory.zoh(
    [0, 1, 2, 3, 4],
    {"x": [3, 5.5, 7, 8.5, 8.5], "y": [4.5, 7, 8, 8.5, 8.5]},
    double=False,
    step_s=1.0,
)
SPEC = {"stl_formula": "F[0,4] g", "atomic_predicates": {}}


def verdict(m: Any, traj: Trajectory = PATH) -> Any:
    spec = parse_for_mission(SPEC, m)
    return check_path(spec.formula, spec.time_unit, m, traj)


def test_an_obstacle_counts_only_while_it_is_active() -> None:
    assert verdict(mission()).map_values["o"] == pytest.approx(-0.25)
    assert verdict(mission()).worst_map == "o"
    # active from step 1 on: the cut happens during [0, 1) s ... but t = 1 s is inside the
    # window and the path is already out of the box there (x = 5.5, y = 7)
    assert verdict(mission([[1, 4]])).map_values["o"] == pytest.approx(1.0)
    assert "o" not in verdict(mission([])).map_values
    assert verdict(mission([[0, 1]])).map_values["o"] == pytest.approx(-0.25)


def test_spec_is_judged_up_to_the_horizon_and_the_map_over_the_whole_path() -> None:
    m = mission([], horizon=2)
    result = verdict(m)
    # the goal is reached at step 3, after the flight's end at step 2
    assert result.robustness < 0
    spec = parse_for_mission({"stl_formula": "F[3,4] g", "atomic_predicates": {}}, m)
    assert check_path(spec.formula, "step", m, PATH).robustness == -math.inf
    # the map still covers all four steps the vehicle flies
    names = [n for n, _ in map_constraints(m, PATH.last_step)]
    assert names == ["workspace"]  # closest to the edge: x = y = 8.5, 1.5 m from 10
    assert result.map_values["workspace"] == pytest.approx(1.5)
    assert verdict(mission([], horizon=4)).robustness == pytest.approx(0.5)
