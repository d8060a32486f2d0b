"""Joint feasibility: witness plans and minimal conflicting sets."""

from __future__ import annotations

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.joint import joint_feasibility
from stl_preflight.stl.decompose import decompose
from stl_preflight.store import Store


def _run(mission: str | dict, spec: dict, settings: Settings, store: Store, level: int = 1):
    m = load_mission(mission)
    dec = decompose(parse_for_mission(spec, m), level)
    return dec, joint_feasibility(spec, m, dec, settings=settings, store=store, time_limit_s=60)


TWO_GOALS = {
    "name": "two-goals",
    "workspace": {"x": [0, 20], "y": [0, 20]},
    "time_step_s": 1.0,
    "horizon_steps": 12,
    "vehicle": {"model": "double_integrator", "max_speed": 1.0, "max_accel": 1.0},
    "start": {"x": 10, "y": 10},
    "regions": [
        {"name": "west", "box": [1, 2, 9, 11], "role": "goal"},
        {"name": "east", "box": [18, 19, 9, 11], "role": "goal"},
        {"name": "pond", "box": [9, 11, 14, 16], "role": "obstacle"},
    ],
}


def test_two_goals_too_far_apart_for_the_deadline(settings: Settings, store: Store) -> None:
    # each goal is 8 m away (reachable in ~9 s); both need > 16 m: not in 12 s
    spec = {"stl_formula": "G[0,12](y >= 5) & F[0,12](west) & F[0,12](east) & G[0,12](x >= 0.5)"}
    dec, res = _run(TWO_GOALS, spec, settings, store)  # type: ignore[arg-type]
    ids = {s.text: s.id for s in dec.subformulas}
    assert res.status == "infeasible" and res.minimal
    assert sorted(res.conflict_ids) == sorted([ids["F[0,12] west"], ids["F[0,12] east"]])
    assert res.plan_id is None
    assert "west" in res.message and "east" in res.message


def test_half_plane_g3_conflicts_with_left(settings: Settings, store: Store) -> None:
    m = load_mission("half-plane")
    spec = next(e.spec for e in m.examples if e.name == "g3-on-the-right")
    dec, res = _run("half-plane", spec, settings, store)
    texts = {dec.by_id(i).text for i in res.conflict_ids}
    assert res.status == "infeasible"
    assert texts == {"G[0,30] Left", "F[0,30] g3"}


def test_feasible_spec_gets_a_stored_witness(settings: Settings, store: Store) -> None:
    m = load_mission("half-plane")
    spec = next(e.spec for e in m.examples if e.name == "correct")
    _, res = _run("half-plane", spec, settings, store)
    assert res.status == "feasible" and res.plan_id
    assert store.get("plan", res.plan_id)["verified"] is True
    assert res.robustness is not None and res.robustness >= settings.min_robustness_margin - 1e-6


def test_a_plan_solved_before_on_this_thread_does_not_change_the_verdict(
    settings: Settings, store: Store
) -> None:
    # HiGHS fixes a thread's scheduler at its first solve: a plan improved here with
    # threads=0 (HiGHS' automatic count) used to make this thread's next joint check
    # (one thread) fail at once, "unknown (error)". The two-goals geometry decides it:
    # each goal is 8 m away, both need > 16 m, 12 s at 1 m/s.
    from stl_preflight.tools.planning import plan_mission

    m = load_mission("half-plane")
    plan_spec = next(e.spec for e in m.examples if e.name == "correct")
    before = plan_mission(
        plan_spec, "half-plane", time_limit_s=20.0, settings=settings, store=store
    )
    assert before.plan_id is not None
    spec = {"stl_formula": "G[0,12](y >= 5) & F[0,12](west) & F[0,12](east) & G[0,12](x >= 0.5)"}
    dec, res = _run(TWO_GOALS, spec, settings, store)  # type: ignore[arg-type]
    assert res.status == "infeasible" and res.minimal, res.message
    assert {dec.by_id(i).text for i in res.conflict_ids} == {"F[0,12] west", "F[0,12] east"}
