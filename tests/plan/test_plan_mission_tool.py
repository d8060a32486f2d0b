"""plan_mission on the bundled missions: verified plans, stored records, honest statuses."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.stl.robustness import robustness_at
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission


def example(mission: str, name: str) -> dict:
    m = load_mission(mission)
    return next(e.spec for e in m.examples if e.name == name)


def signals(result) -> dict[str, np.ndarray]:
    every = round(load_mission(result.mission).time_step_s / result.time_step_s)
    wps = result.waypoints[::every]
    return {k: np.array([getattr(w, k) for w in wps]) for k in ("x", "y", "vx", "vy")}


@pytest.mark.slow
@pytest.mark.parametrize("mission", ["corridor", "half-plane"])
def test_bundled_plans_satisfy_original_spec(
    mission: str, settings: Settings, store: Store
) -> None:
    spec = example(mission, "correct")
    result = plan_mission(spec, mission, level=1, settings=settings, store=store, time_limit_s=60)
    assert result.status == "planned" and result.plan_id
    m = load_mission(mission)
    parsed = parse_for_mission(spec, m)
    sig = signals(result)
    ours = robustness_at(
        parsed.formula,
        sig,
        time_unit=parsed.time_unit,
        time_step_s=m.time_step_s,
        horizon_steps=m.horizon_steps,
    )
    assert ours >= settings.min_robustness_margin - 1e-6
    assert result.robustness == pytest.approx(ours)
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))  # bench/_support
    stlpy_bridge = pytest.importorskip("_support.stlpy_bridge")
    pytest.importorskip("stlpy")
    theirs = stlpy_bridge.stlpy_robustness(
        parsed.formula,
        sig,
        time_unit=parsed.time_unit,
        time_step_s=m.time_step_s,
        horizon_steps=m.horizon_steps,
    )
    assert theirs >= 0.0  # stlpy's until is weaker than ours, so theirs >= ours
    record = store.get("plan", result.plan_id)
    # the fields plan_record wrote as a dict before PlanRecord (issue 17): the same, no more
    assert set(record) == {
        "spec", "key", "mission", "level", "objective", "verified", "robustness",
        "map_robustness", "min_margin", "time_step_s", "mission_time_step_s", "substeps",
        "horizon_steps", "waypoints", "solver",
    }  # fmt: skip
    assert record["verified"] is True and record["spec"] == spec
    assert record["mission"]["name"] == mission and record["level"] == 1
    assert len(record["waypoints"]) == len(result.waypoints) and {
        "t_s",
        "x",
        "y",
        "vx",
        "vy",
    } <= set(record["waypoints"][0])
    assert record["solver"]["solver"] == "highs" and record["time_step_s"] == result.time_step_s
    assert result.pictures and Path(result.pictures[0]).is_file()


def test_school_bus_is_infeasible_without_a_plan(settings: Settings, store: Store) -> None:
    result = plan_mission(
        example("school-bus", "correct"),
        "school-bus",
        settings=settings,
        store=store,
        time_limit_s=60,
    )
    # no plan is safe on the continuous path; with 30 s between samples the sample-only
    # relaxation can hop over the school zone, so the planner does not claim a proof
    # (check_feasibility's reachability does: the g3 piece)
    assert result.status == "no_plan"
    assert result.plan_id is None and not result.waypoints
    assert "not proven infeasible" in result.message and store.list_ids("plan") == []


def test_infeasible_deadline_gets_no_plan(settings: Settings, store: Store) -> None:
    result = plan_mission(
        example("half-plane", "too-soon"),
        "half-plane",
        settings=settings,
        store=store,
        time_limit_s=30,
    )
    assert result.status == "infeasible" and result.plan_id is None


@pytest.mark.slow
def test_objectives_on_half_plane(settings: Settings, store: Store) -> None:
    spec = example("half-plane", "correct")
    robust = plan_mission(
        spec,
        "half-plane",
        objective="max_robustness",
        settings=settings,
        store=store,
        time_limit_s=60,
        pictures=False,
        optimal=True,  # the objective's optimum, not the fast default's first plan improved for 2 s
    )
    assert robust.status == "planned" and robust.robustness is not None
    assert robust.robustness > settings.min_robustness_margin + 0.1
    early = plan_mission(
        spec,
        "half-plane",
        objective="earliest",
        settings=settings,
        store=store,
        time_limit_s=60,
        pictures=False,
        optimal=True,
    )
    assert early.status == "planned" and early.completion_step is not None
    assert 10 <= early.completion_step < 30  # ~13 m of route at <= 1 m/s


@pytest.mark.slow
def test_compare_original_draws_both(settings: Settings, store: Store) -> None:
    result = plan_mission(
        example("corridor", "correct"),
        "corridor",
        settings=settings,
        store=store,
        compare_original=True,
        time_limit_s=60,
    )
    assert result.status == "planned" and result.comparison is not None
    assert result.comparison.original_status in ("optimal", "feasible")
    assert len(result.pictures) == 2 and all(Path(p).is_file() for p in result.pictures)


def test_gurobi_size_limited_falls_back_with_a_note(settings: Settings, store: Store) -> None:
    solve_gurobi = pytest.importorskip("stl_preflight.plan.solve_gurobi")
    if solve_gurobi.licence_status() != "size_limited":
        pytest.skip("needs gurobipy with the size-limited (pip) licence")
    result = plan_mission(
        example("school-bus", "without-g3"),
        "school-bus",
        solver="gurobi",
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.solver.solver == "highs"
    assert any("size-limited" in n for n in result.solver.notes + result.notes)


def test_progress_reports_incumbents(settings: Settings, store: Store) -> None:
    seen: list[str] = []
    result = plan_mission(
        example("half-plane", "correct"),
        "half-plane",
        settings=settings,
        store=store,
        time_limit_s=30,
        pictures=False,
        progress=lambda p, t, msg: seen.append(msg),
    )
    assert result.status == "planned"
    assert any("feasible plan found" in s for s in seen)
