"""Planner budgets: oversized models refused before allocation, building inside the time limit."""

from __future__ import annotations

import dataclasses
import time
import tracemalloc
from typing import Any

import pytest

from stl_preflight.config import Settings
from stl_preflight.errors import BudgetError
from stl_preflight.mission.model import Mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.budget import BuildClock, BuildTimeout, estimate
from stl_preflight.plan.nnf import NNFBuilder
from stl_preflight.plan.path import Segment
from stl_preflight.plan.problem import build_problem
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission


def mission(horizon: int) -> Mission:
    return Mission.model_validate(
        {
            "name": "long",
            "workspace": {"x": [0, 10], "y": [0, 10]},
            "time_step_s": 1.0,
            "horizon_steps": horizon,
            "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
            "start": {"x": 1.0, "y": 1.0},
            "regions": [
                {"name": "o", "box": [4, 6, 4, 6], "role": "obstacle"},
                {"name": "g", "box": [8, 9, 8, 9], "role": "goal"},
            ],
        }
    )


def pieces(m: Mission, text: str) -> list[tuple[str, Any]]:
    return [("s", parse_for_mission({"STL_formula": text}, m).formula)]


def test_a_million_step_always_is_refused_before_allocating() -> None:
    m = mission(1_000_000)
    tracemalloc.start()
    t0 = time.perf_counter()
    with pytest.raises(BudgetError) as err:
        build_problem(pieces(m, "G[0,1000000](!o) & F[0,1000000](g)"), m, max_variables=1_000_000)
    took = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert took < 5.0 and peak < 50e6  # the model would take gigabytes
    message = str(err.value)
    assert "Settings.max_plan_variables" in message and "1,000,000" in message


@pytest.mark.parametrize(
    "text",
    [
        "G[0,40](!o) & F[0,40](g)",
        "F[0,40](G[0,5](g))",
        "(!o) U[0,40] g",
        "G[0,40](F[0,10](g))",
    ],
)
def test_the_estimate_is_the_size_of_the_built_model(text: str) -> None:
    m = mission(40)
    built = build_problem(pieces(m, text), m).model
    nnf = NNFBuilder(
        state_names=("x", "y", "vx", "vy"),
        time_unit="step",
        time_step_s=1.0,
        horizon_steps=40,
        segment=Segment(1.0, {0: 2, 1: 3}),
    )
    node = nnf.convert(pieces(m, text)[0][1])
    from stl_preflight.mission.geometry import region_formula
    from stl_preflight.stl.ast import Not

    avoid = nnf.held(nnf.convert(Not(region_formula(m.regions[0], m.state_vars))))
    size = estimate([(node, 1), (avoid, 40)], 40, 4, 2)
    assert built.num_cols <= size.variables <= 3 * built.num_cols
    assert built.num_rows <= size.constraints <= 3 * built.num_rows


def test_plan_mission_refuses_with_the_setting(settings: Settings, store: Store) -> None:
    small = dataclasses.replace(settings, max_plan_variables=500)
    with pytest.raises(BudgetError) as err:
        plan_mission(
            {"STL_formula": "G[0,40](!o) & F[0,40](g)"}, mission(40), settings=small, store=store
        )
    assert "Settings.max_plan_variables" in str(err.value) and "500" in str(err.value)


def test_building_stops_at_the_deadline() -> None:
    m = mission(200)
    with pytest.raises(BuildTimeout) as err:
        build_problem(pieces(m, "G[0,200](!o)"), m, clock=BuildClock.within(0.0))
    assert "time_limit_s=0 s" in str(err.value)


def test_building_counts_against_the_time_limit(settings: Settings, store: Store) -> None:
    # 5000 steps: the bounds alone take longer than 10 ms to compute
    result = plan_mission(
        {"STL_formula": "G[0,5000](!o) & F[0,5000](g)"},
        mission(5000),
        settings=settings,
        store=store,
        time_limit_s=0.01,
        pictures=False,
    )
    assert result.status == "timeout" and not result.waypoints
    assert "time_limit_s=0.01" in result.message and result.plan_id is None


def test_a_ten_thousand_step_plan_is_refused_by_default(settings: Settings, store: Store) -> None:
    # ~140,000 variables: over the default budget, so refused at once instead of a
    # solve that overruns time_limit_s
    t0 = time.perf_counter()
    with pytest.raises(BudgetError) as err:
        plan_mission(
            {"STL_formula": "G[0,10000](!o) & F[0,10000](g)"},
            mission(10000),
            settings=settings,
            store=store,
            time_limit_s=20,
        )
    assert time.perf_counter() - t0 < 5.0
    assert f"{settings.max_plan_variables:,} variables (Settings.max_plan_variables)" in str(
        err.value
    )
