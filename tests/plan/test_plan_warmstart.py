"""plan_mission's speed path: a stored plan as the first plan, a bounded improvement, honest headlines.

Oracles: the robustness monitor on the waypoints at mission steps (``robustness_at``), the
L1 effort summed from the waypoints' inputs by hand, and the model's own row/bound residual.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.joint import joint_feasibility
from stl_preflight.plan.planner import plan_key, plan_pieces, waypoints
from stl_preflight.plan.problem import build_problem
from stl_preflight.plan.solve import solve_model
from stl_preflight.plan.warmstart import complete, stored_trajectory
from stl_preflight.stl.decompose import decompose
from stl_preflight.stl.robustness import robustness_at
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission

FIELD: dict[str, Any] = {
    "name": "field",
    "workspace": {"x": [0, 20], "y": [0, 20]},
    "time_step_s": 1.0,
    "horizon_steps": 12,
    "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
    "start": {"x": 10, "y": 10},
    "regions": [
        {"name": "east", "box": [16, 17, 9, 11], "role": "goal"},
        {"name": "pond", "box": [12, 14, 9.5, 12], "role": "obstacle"},
    ],
}
SPEC = {"stl_formula": "F[0,12](east) & G[0,12](!pond)"}
SPELLED = {"STL_formula": "eventually[0,12] east and always[0,12] not pond"}


def _effort(wps: list[dict[str, float]], dt: float) -> float:
    """The min_effort objective recomputed from the waypoints: Σ |a_i| dt."""
    return float(sum(abs(w["ax"]) + abs(w["ay"]) for w in wps[:-1]) * dt)


def _monitor(spec: dict[str, Any], wps: list[dict[str, float]]) -> float:
    m = load_mission(FIELD)
    parsed = parse_for_mission(spec, m)
    sig = {k: np.array([w[k] for w in wps]) for k in ("x", "y", "vx", "vy")}
    return robustness_at(
        parsed.formula,
        sig,
        time_unit=parsed.time_unit,
        time_step_s=m.time_step_s,
        horizon_steps=m.horizon_steps,
    )


def test_plan_key_ignores_spelling_and_names_what_matters() -> None:
    m = load_mission(FIELD)
    a = plan_key(parse_for_mission(SPEC, m), m, margin=0.05, substeps=1)
    assert a == plan_key(parse_for_mission(SPELLED, m), m, margin=0.05, substeps=1)
    described = load_mission({**FIELD, "description": "another text"})
    assert a == plan_key(parse_for_mission(SPEC, described), described, margin=0.05, substeps=1)
    moved = load_mission({**FIELD, "start": {"x": 9, "y": 10}})
    assert a != plan_key(parse_for_mission(SPEC, moved), moved, margin=0.05, substeps=1)
    assert a != plan_key(parse_for_mission(SPEC, m), m, margin=0.1, substeps=1)
    assert a != plan_key(parse_for_mission(SPEC, m), m, margin=0.05, substeps=2)


def test_complete_turns_a_trajectory_into_a_feasible_point_of_the_model() -> None:
    m = load_mission(FIELD)
    f = parse_for_mission(SPEC, m).formula
    prob = build_problem([("s", f)], m, objective="min_effort", margin=0.05)
    first = solve_model(prob.model, solver="highs", time_limit_s=30, mip_gap=1e-4, threads=0)
    assert first.outcome.x is not None
    traj = stored_trajectory(prob, waypoints(prob, first.outcome.x))
    assert traj is not None
    x = complete(prob, *traj, time_limit_s=10, threads=0)
    assert x is not None and prob.model.residual(x) <= 1e-6
    assert np.allclose(prob.states(x), prob.states(first.outcome.x), atol=1e-9)
    # a trajectory of another start does not fit this model (x[0] is fixed to the start)
    other = load_mission({**FIELD, "start": {"x": 8, "y": 8}})
    prob2 = build_problem([("s", f)], other, objective="min_effort", margin=0.05)
    assert complete(prob2, *traj, time_limit_s=10, threads=0) is None
    # wrong length: not this grid
    assert stored_trajectory(prob, waypoints(prob, first.outcome.x)[:-1]) is None


def test_solve_model_from_a_start_skips_phase_one_and_never_gets_worse() -> None:
    m = load_mission(FIELD)
    f = parse_for_mission(SPEC, m).formula
    prob = build_problem([("s", f)], m, objective="min_effort", margin=0.05)
    zero = prob.model.with_cost(np.zeros(prob.model.num_cols))
    feas = solve_model(zero, solver="highs", time_limit_s=30, mip_gap=1e-4, threads=0)
    x0 = feas.outcome.x
    assert x0 is not None
    start_obj = float(prob.model.cost @ x0 + prob.model.offset)
    rep = solve_model(
        prob.model, solver="highs", time_limit_s=30, mip_gap=1e-4, threads=0, start=x0, improve_s=5
    )
    assert rep.phases[0].raw_status == "stored plan" and rep.phases[0].time_s == 0.0
    assert rep.outcome.x is not None and prob.model.residual(rep.outcome.x) <= 1e-6
    assert rep.outcome.objective is not None and rep.outcome.objective <= start_obj + 1e-9
    # no improvement time at all: the start itself comes back, marked as cut short
    cut = solve_model(
        prob.model, solver="highs", time_limit_s=30, mip_gap=1e-4, threads=0, start=x0, improve_s=0
    )
    assert cut.outcome.status == "feasible" and cut.stopped == "improve_budget"
    assert np.array_equal(cut.outcome.x, x0)


def test_plan_pieces_ignores_stored_plans_that_do_not_fit() -> None:
    m = load_mission(FIELD)
    f = parse_for_mission(SPEC, m).formula
    prob = build_problem([("s", f)], m, objective="min_effort", margin=0.05)
    bogus = [[{"t_s": 0.0, "x": 1.0}], [dict(w, x=w["x"] + 3.0) for w in _straight(prob)]]
    att = plan_pieces(
        [("s", f)],
        m,
        check=f,
        margin=0.05,
        time_limit_s=30,
        mip_gap=1e-4,
        threads=0,
        start_from=bogus,
    )
    assert att.started_from is None and att.verified


def _straight(prob: Any) -> list[dict[str, float]]:
    """Waypoints of standing still at the start (a plan of nothing in particular)."""
    n = prob.steps
    return [
        {"t_s": float(j), "x": 10.0, "y": 10.0, "vx": 0.0, "vy": 0.0, "ax": 0.0, "ay": 0.0}
        for j in range(n + 1)
    ]


def test_plan_mission_starts_from_the_joint_witness(settings: Settings, store: Store) -> None:
    m = load_mission(FIELD)
    dec = decompose(parse_for_mission(SPEC, m), 1)
    joint = joint_feasibility(SPEC, m, dec, settings=settings, store=store, time_limit_s=30)
    assert joint.status == "feasible" and joint.plan_id
    witness = store.get("plan", joint.plan_id)
    # the same spec as another client spells it: the same plan key, so the witness is found
    result = plan_mission(SPELLED, FIELD, settings=settings, store=store, pictures=False)
    assert result.status == "planned" and result.plan_id
    assert f"started from the stored plan {joint.plan_id} of this spec" in result.notes
    record = store.get("plan", result.plan_id)
    assert record["key"] == witness["key"]
    assert _monitor(SPEC, record["waypoints"]) >= settings.min_robustness_margin - 1e-6
    # improving never makes the plan worse than the witness it started from
    dt = record["time_step_s"]
    assert _effort(record["waypoints"], dt) <= _effort(witness["waypoints"], dt) + 1e-6


def test_an_unverified_stored_plan_is_not_a_start(settings: Settings, store: Store) -> None:
    first = plan_mission(SPEC, FIELD, settings=settings, store=store, pictures=False)
    assert first.status == "planned" and first.plan_id
    record = store.get("plan", first.plan_id)
    store.put("plan", dict(record, verified=False), record_id=first.plan_id)
    again = plan_mission(SPEC, FIELD, settings=settings, store=store, pictures=False)
    assert again.status == "planned"
    assert not any("started from the stored plan" in n for n in again.notes)


def test_the_headline_says_when_a_budget_stopped_the_solver(
    settings: Settings, store: Store
) -> None:
    hurried = settings.replace(plan_improve_s=0.0)
    fast = plan_mission(SPEC, FIELD, settings=hurried, store=store, pictures=False)
    assert fast.status == "planned" and fast.solver.status == "feasible"
    assert "not proven optimal: its 0 s improvement budget stopped the solver" in fast.message
    assert "optimal=true" in fast.message
    goal_only = {"stl_formula": "F[0,12](east)"}
    proven = plan_mission(
        goal_only, FIELD, settings=hurried, store=store, pictures=False, optimal=True
    )
    assert proven.status == "planned" and proven.solver.status == "optimal"
    assert "not proven optimal" not in proven.message


@pytest.mark.parametrize("objective", ["max_robustness", "earliest"])
def test_other_objectives_start_from_a_stored_plan_too(
    objective: str, settings: Settings, store: Store
) -> None:
    first = plan_mission(SPEC, FIELD, settings=settings, store=store, pictures=False)
    assert first.status == "planned"
    again = plan_mission(
        SPEC, FIELD, objective=objective, settings=settings, store=store, pictures=False
    )
    assert again.status == "planned" and again.robustness is not None
    assert again.robustness >= settings.min_robustness_margin - 1e-6
    # the samples are points of the continuous path the tool checked, so they are no worse
    assert _monitor(SPEC, store.get("plan", again.plan_id)["waypoints"]) >= again.robustness - 1e-6
