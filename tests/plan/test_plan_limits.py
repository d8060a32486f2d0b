"""Norm speed/acceleration bounds: checked on the waypoints, independently of the encoding."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission


def diagonal(horizon: int, vehicle: dict[str, Any]) -> dict[str, Any]:
    """A goal 7 m east and 7 m north of the start (9.9 m away): a diagonal flight."""
    return {
        "name": "diagonal",
        "workspace": {"x": [0, 10], "y": [0, 10]},
        "time_step_s": 1.0,
        "horizon_steps": horizon,
        "vehicle": vehicle,
        "start": {"x": 0.5, "y": 0.5},
        "regions": [{"name": "goal", "box": [7.4, 7.6, 7.4, 7.6], "role": "goal"}],
    }


SINGLE = {"model": "single_integrator", "max_speed": 1.0}
SPEC = {"STL_formula": "F[0,{h}](goal)"}


def plan(mission: dict[str, Any], settings: Settings, store: Store, **kw: Any) -> Any:
    spec = {"STL_formula": SPEC["STL_formula"].format(h=mission["horizon_steps"])}
    return plan_mission(
        spec, mission, settings=settings, store=store, time_limit_s=20, pictures=False, **kw
    )


def speeds(result: Any, vx: str = "vx", vy: str = "vy") -> np.ndarray:
    return np.array(
        [math.hypot(getattr(w, vx) or 0.0, getattr(w, vy) or 0.0) for w in result.waypoints]
    )


def test_per_axis_allows_the_diagonal_root_two(settings: Settings, store: Store) -> None:
    # 7 m per axis in 8 s: possible at 1 m/s per axis (the diagonal at 1.41 m/s)
    result = plan(diagonal(8, {**SINGLE, "speed_limit": "per_axis"}), settings, store)
    assert result.status == "planned"
    assert speeds(result).max() > 1.2


def test_norm_bound_refuses_what_only_per_axis_allows(settings: Settings, store: Store) -> None:
    # 9.9 m in 8 s needs 1.24 m/s: above the 1 m/s norm bound
    result = plan(diagonal(8, SINGLE), settings, store)
    assert result.status == "infeasible" and not result.waypoints


def test_norm_limited_plan_never_exceeds_the_speed(settings: Settings, store: Store) -> None:
    result = plan(diagonal(12, SINGLE), settings, store, objective="earliest")
    assert result.status == "planned"
    v = speeds(result)
    assert v.max() <= 1.0 + 1e-6
    assert v.max() > 0.95  # the earliest plan does fly near the bound
    assert any("16-gon inscribed in the 1 m/s disc, 0.981 m/s" in n for n in result.notes)


@pytest.mark.parametrize("limit", ["norm", "per_axis"])
def test_double_integrator_bounds_speed_and_acceleration(
    limit: str, settings: Settings, store: Store
) -> None:
    vehicle = {
        "model": "double_integrator",
        "max_speed": 1.0,
        "max_accel": 0.5,
        "speed_limit": limit,
        "accel_limit": limit,
    }
    result = plan(diagonal(16, vehicle), settings, store, objective="earliest")
    assert result.status == "planned"
    v, a = speeds(result), speeds(result, "ax", "ay")
    if limit == "norm":
        assert v.max() <= 1.0 + 1e-6 and a.max() <= 0.5 + 1e-6
    else:  # the box: each axis within its bound, the norm up to √2 times more
        assert max(abs(w.vx) for w in result.waypoints) <= 1.0 + 1e-6
        assert max(abs(w.ax or 0.0) for w in result.waypoints) <= 0.5 + 1e-6
        assert a.max() > 0.5 + 1e-3


def test_only_the_polygons_slack_is_no_plan_not_infeasible(
    settings: Settings, store: Store
) -> None:
    # 7.95 m due east in 8 s needs 0.994 m/s: within the 1 m/s disc, outside the inscribed
    # 16-gon (0.981 m/s along x). Not a proof of infeasibility, so not "infeasible".
    mission = {
        **diagonal(8, SINGLE),
        "regions": [{"name": "goal", "box": [8.4, 8.5, 0, 1], "role": "goal"}],
    }
    result = plan(mission, settings, store)
    assert result.status == "no_plan" and not result.waypoints
    assert "not proven infeasible" in result.message
