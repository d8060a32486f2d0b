"""Plans are safe on the continuous path the vehicle flies, and end at the horizon (planner side).

Every check here evaluates the zero-order-hold path of the returned waypoints densely
(200 points per step, in the test itself: ``p + v t`` or ``p + v t + a t²/2``) and
tests it against the map's boxes directly — independently of the planner's encoding and
of the project's monitor.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.joint import joint_feasibility
from stl_preflight.stl.decompose import decompose
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission

PER_STEP = 200
TOL = 1e-6

SCHOOL_BUS_G1_G2 = {
    "STL_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) "
    "& F[60,60](start)",
    "atomic_predicates": {},
}


def dense_path(wps: list[dict[str, Any]]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(t, x, y)`` along the ZOH path of the waypoints, ``PER_STEP`` points per step."""
    ts, xs, ys = [], [], []
    for w0, w1 in itertools.pairwise(wps):
        t = np.linspace(0.0, w1["t_s"] - w0["t_s"], PER_STEP + 1)
        ax = w0.get("ax") or 0.0
        ay = w0.get("ay") or 0.0
        xs.append(w0["x"] + w0["vx"] * t + 0.5 * ax * t**2)
        ys.append(w0["y"] + w0["vy"] * t + 0.5 * ay * t**2)
        ts.append(w0["t_s"] + t)
    return np.concatenate(ts), np.concatenate(xs), np.concatenate(ys)


def inside(x: np.ndarray, y: np.ndarray, box: tuple[float, float, float, float]) -> np.ndarray:
    """Strictly inside the box (its boundary is allowed for an avoided region)."""
    x0, x1, y0, y1 = box
    return (x > x0 + TOL) & (x < x1 - TOL) & (y > y0 + TOL) & (y < y1 - TOL)


def map_violations(m: Mission, wps: list[dict[str, Any]]) -> dict[str, float]:
    """Per map constraint, how far the dense path breaks it (empty: never)."""
    t, x, y = dense_path(wps)
    bad: dict[str, float] = {}
    (wx0, wx1), (wy0, wy1) = m.workspace.x, m.workspace.y
    out = float(max(wx0 - x.min(), x.max() - wx1, wy0 - y.min(), y.max() - wy1))
    if out > TOL:
        bad["workspace"] = out
    for region in m.obstacles():
        assert region.box is not None
        windows = m.active_windows(region)
        active = np.ones(t.shape, dtype=bool) if windows is None else np.zeros(t.shape, bool)
        for a, b in windows or ():
            active |= (t >= a * m.time_step_s - TOL) & (t <= b * m.time_step_s + TOL)
        hit = active & inside(x, y, tuple(region.box))  # type: ignore[arg-type]
        if hit.any():
            bad[region.name] = float(t[hit][0])
    return bad


def waypoints(result: Any) -> list[dict[str, Any]]:
    return [w.model_dump() for w in result.waypoints]


@pytest.mark.parametrize("objective", ["min_effort", "max_robustness", "earliest"])
def test_school_bus_plans_stay_on_the_map_between_samples(
    objective: str, settings: Settings, store: Store
) -> None:
    m = load_mission("school-bus")
    result = plan_mission(
        SCHOOL_BUS_G1_G2,
        "school-bus",
        objective=objective,
        settings=settings,
        store=store,
        time_limit_s=10,
        pictures=False,
    )
    assert result.status == "planned"
    assert len(result.waypoints) == m.horizon_steps + 1
    assert map_violations(m, waypoints(result)) == {}


def test_school_bus_joint_witness_stays_on_the_map(settings: Settings, store: Store) -> None:
    m = load_mission("school-bus")
    dec = decompose(parse_for_mission(SCHOOL_BUS_G1_G2, m), 1)
    res = joint_feasibility(
        SCHOOL_BUS_G1_G2, m, dec, settings=settings, store=store, time_limit_s=30
    )
    assert res.status == "feasible" and res.plan_id
    wps = store.get("plan", res.plan_id)["waypoints"]
    assert len(wps) == m.horizon_steps + 1
    assert map_violations(m, wps) == {}


# An L-shaped lane (bottom bar ∪ right bar) on a single integrator with 2 m steps: the
# chord between a sample in one bar and the next in the other cuts the inner corner.
L_LANE: dict[str, Any] = {
    "name": "l-lane",
    "workspace": {"x": [0, 10], "y": [0, 10]},
    "time_step_s": 2.0,
    "horizon_steps": 12,
    "vehicle": {"model": "single_integrator", "max_speed": 1.0},
    "start": {"x": 1.0, "y": 1.0},
    "regions": [
        {"name": "bottom", "box": [0, 10, 0, 2], "role": "area"},
        {"name": "right", "box": [8, 10, 0, 10], "role": "area"},
        {"name": "goal", "box": [8.5, 9.5, 8.5, 9.5], "role": "goal"},
    ],
}
BOTTOM = (0.0, 10.0, 0.0, 2.0)
RIGHT = (8.0, 10.0, 0.0, 10.0)
GOAL = (8.5, 9.5, 8.5, 9.5)


def in_box(x: np.ndarray, y: np.ndarray, box: tuple[float, float, float, float]) -> np.ndarray:
    x0, x1, y0, y1 = box
    return (x >= x0 - TOL) & (x <= x1 + TOL) & (y >= y0 - TOL) & (y <= y1 + TOL)


@pytest.mark.parametrize(
    "formula",
    ["G[0,12](bottom | right) & F[0,12](goal)", "(bottom | right) U[0,12] goal"],
    ids=["always", "until"],
)
def test_interval_held_disjunction_holds_between_samples(
    formula: str, settings: Settings, store: Store
) -> None:
    result = plan_mission(
        {"STL_formula": formula},
        L_LANE,
        objective="earliest",
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.status == "planned"
    t, x, y = dense_path(waypoints(result))
    lane = in_box(x, y, BOTTOM) | in_box(x, y, RIGHT)
    if formula.startswith("G"):
        assert lane.all()
    else:  # the lane until the first sample in the goal
        samples = waypoints(result)
        first = next(
            k for k, w in enumerate(samples) if in_box(np.array(w["x"]), np.array(w["y"]), GOAL)
        )
        upto = t <= samples[first]["t_s"] + TOL
        assert lane[upto].all()


def test_nested_eventualities_past_the_horizon_are_not_planned(
    settings: Settings, store: Store
) -> None:
    # school-bus: 60 steps; "g1 then g2 then g3" used to be planned over 181 samples.
    # (No proof either: 30 s apart, the samples alone can hop into g3's pocket.)
    result = plan_mission(
        {"STL_formula": "F[0,60](g1 & F[0,60](g2 & F[0,60] g3))"},
        "school-bus",
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.status == "no_plan" and not result.waypoints
    assert result.horizon_steps == 60


CHAIN: dict[str, Any] = {
    "name": "chain",
    "workspace": {"x": [-1, 6], "y": [-1, 2]},
    "time_step_s": 1.0,
    "horizon_steps": 10,
    "vehicle": {"model": "single_integrator", "max_speed": 1.0},
    "start": {"x": 0.5, "y": 0.5},
    "regions": [
        {"name": "far", "box": [4.5, 5.5, 0, 1], "role": "goal"},
        {"name": "home", "box": [0, 1, 0, 1], "role": "goal"},
    ],
}


def test_a_sequence_must_fit_in_the_flight(settings: Settings, store: Store) -> None:
    # far is 4 m away: far then home is 8 m (fits in 10 s); far, home, far is 12 m (not)
    fits = plan_mission(
        {"STL_formula": "F[0,10](far & F[0,10] home)"},
        CHAIN,
        settings=settings,
        store=store,
        pictures=False,
    )
    assert fits.status == "planned" and len(fits.waypoints) == 11
    too_long = plan_mission(
        {"STL_formula": "F[0,10](far & F[0,10](home & F[0,10] far))"},
        CHAIN,
        settings=settings,
        store=store,
        pictures=False,
    )
    assert too_long.status == "infeasible" and not too_long.waypoints


WALL: dict[str, Any] = {
    "name": "wall",
    "workspace": {"x": [0, 10], "y": [0, 10]},
    "time_step_s": 2.0,
    "horizon_steps": 12,
    "vehicle": {"model": "single_integrator", "max_speed": 1.0},
    "start": {"x": 1.0, "y": 1.0},
    "regions": [
        {"name": "wall", "box": [4, 4.5, 0, 8], "role": "area"},
        {"name": "goal", "box": [8, 9, 1, 2], "role": "goal"},
    ],
}


@pytest.mark.parametrize("model", ["single_integrator", "double_integrator"])
def test_an_obstacle_written_only_in_the_stl_is_not_jumped(
    model: str, settings: Settings, store: Store
) -> None:
    mission = {**WALL, "vehicle": {"model": model, "max_speed": 1.0, "max_accel": 1.0}}
    result = plan_mission(
        {"STL_formula": "G[0,12](!wall) & F[0,12](goal)"},
        mission,
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.status == "planned"
    _, x, y = dense_path(waypoints(result))
    assert not inside(x, y, (4.0, 4.5, 0.0, 8.0)).any()


def test_a_predicate_on_position_and_velocity_holds_between_samples(
    settings: Settings, store: Store
) -> None:
    # approach x = 6 braking: x + 2·vx <= 6 all along the (quadratic) path
    mission = {
        **WALL,
        "regions": [],
        "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
    }
    result = plan_mission(
        {"STL_formula": "G[0,12](x + 2 * vx <= 6) & F[0,12](x >= 5.5)"},
        mission,
        objective="earliest",
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.status == "planned"
    wps = waypoints(result)
    worst = -np.inf
    for w0, w1 in itertools.pairwise(wps):
        t = np.linspace(0.0, w1["t_s"] - w0["t_s"], PER_STEP + 1)
        x = w0["x"] + w0["vx"] * t + 0.5 * w0["ax"] * t**2
        vx = w0["vx"] + w0["ax"] * t
        worst = max(worst, float((x + 2 * vx).max()))
    assert worst <= 6.0 + TOL


@pytest.mark.parametrize("substeps", [2])
def test_finer_planning_grid_is_safe_between_its_samples(
    substeps: int, settings: Settings, store: Store
) -> None:
    result = plan_mission(
        {"STL_formula": "G[0,12](!wall) & F[0,12](goal)"},
        {**WALL, "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0}},
        substeps=substeps,
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.status == "planned" and len(result.waypoints) == 12 * substeps + 1
    _, x, y = dense_path(waypoints(result))
    assert not inside(x, y, (4.0, 4.5, 0.0, 8.0)).any()


def test_a_window_after_the_flight_is_infeasible_and_named(
    settings: Settings, store: Store
) -> None:
    result = plan_mission(
        {"STL_formula": "F[12,20](home)"}, CHAIN, settings=settings, store=store, pictures=False
    )
    assert result.status == "infeasible" and not result.waypoints
    assert any("F[12,20] starts 2 steps after the flight ends" in n for n in result.notes)


def test_an_obstacle_active_from_a_fractional_step_is_avoided_from_then(
    settings: Settings, store: Store
) -> None:
    # the wall closes 0.5 s into the flight (step 0.25 of 2 s steps); flying straight
    # through it in the first step would cross it at 0.5-1.0 s, after it closed
    mission = {
        **WALL,
        "start": {"x": 3.5, "y": 1.0},
        "regions": [
            {"name": "wall", "box": [4, 4.5, 0, 8], "role": "obstacle", "active": [[0.25, 12]]},
            {"name": "goal", "box": [8, 9, 1, 2], "role": "goal"},
        ],
    }
    result = plan_mission(
        {"STL_formula": "F[0,12](goal)"},
        mission,
        settings=settings,
        store=store,
        time_limit_s=20,
        pictures=False,
    )
    assert result.status == "planned"
    t, x, y = dense_path(waypoints(result))
    closed = t >= 0.25 * 2.0
    assert not (closed & inside(x, y, (4.0, 4.5, 0.0, 8.0))).any()
