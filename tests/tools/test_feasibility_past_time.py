"""check_feasibility on specs with past-time operators: decided by the joint (planner) check.

Reachability has no tube that looks backwards, so a piece with O/H/S is marked
undecided (method ``past-time``, reason ``past_time``) and the joint check decides the
spec: a plan accepted by the monitor on the original spec, or a proven conflict.
Oracles: the witness plan's samples replayed by hand (which samples are in g1 and g2),
and geometry (the corridor's g1 and g2 are 5.15 m apart).
"""

from __future__ import annotations

import math

import numpy as np

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility

G1 = (5.5, 6.5, 2.0, 3.0)  # corridor.yaml
G2 = (9.0, 10.0, 7.5, 8.5)


def _inside(box: tuple[float, float, float, float], x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return (x >= box[0]) & (x <= box[1]) & (y >= box[2]) & (y <= box[3])


def test_once_is_decided_by_the_joint_check_with_a_witness(
    settings: Settings, store: Store
) -> None:
    """G(g2 -> O[0,20] g1): every visit of g2 comes at most 20 steps after a visit of g1."""
    spec = {"stl_formula": "F[0,30] g2 & G(g2 -> O[0,20] g1)", "atomic_predicates": {}}
    report = check_feasibility(spec, "corridor", settings=settings, store=store, pictures="none")
    past = [s for s in report.subformulas if "O[0,20]" in s.text]
    assert len(past) == 1
    assert past[0].verdict == "marginal" and past[0].method == "past-time"
    assert not past[0].conclusive and [r.kind for r in past[0].reasons] == ["past_time"]
    assert report.verdict == "feasible" and report.witness_plan_id is not None
    # replay the witness: a sample in g2, and a sample in g1 at most 20 steps before each
    plan = store.get("plan", report.witness_plan_id)
    wps = plan["waypoints"]
    x = np.array([w["x"] for w in wps])
    y = np.array([w["y"] for w in wps])
    in1, in2 = _inside(G1, x, y), _inside(G2, x, y)
    assert in2.any()
    for t in np.nonzero(in2)[0]:
        assert in1[max(0, t - 20) : t + 1].any()


def test_once_too_short_is_proven_infeasible(settings: Settings, store: Store) -> None:
    """g2 with g1 within the last 3 steps: the boxes are 5.15 m apart, 3 steps at 1 m/s
    cover at most 3 m (4.24 m even along a diagonal of the per-axis bounds)."""
    nearest = math.dist((G1[1], G1[3]), (G2[0], G2[2]))
    assert nearest > 3 * math.sqrt(2)
    spec = {"stl_formula": "F[0,30](g2 & O[0,3] g1)", "atomic_predicates": {}}
    report = check_feasibility(spec, "corridor", settings=settings, store=store, pictures="none")
    assert report.verdict == "infeasible"
    assert report.joint is not None and report.joint.conclusive
    assert report.infeasible_ids == [report.subformulas[0].id]
    assert "past-time" in report.summary


def test_historically_piece_beside_reachability_pieces(settings: Settings, store: Store) -> None:
    """Only the past-time piece is left to the joint check; the others keep their verdicts."""
    mission = load_mission("corridor")
    spec = {
        "stl_formula": "F[0,30] g1 & F[0,30](g2 & H[0,5](x >= 8))",
        "atomic_predicates": {},
    }
    report = check_feasibility(spec, mission, settings=settings, store=store, pictures="none")
    methods = {s.text: s.method for s in report.subformulas}
    assert methods["F[0,30] g1"] != "past-time"
    assert [m for m in methods.values() if m == "past-time"] == ["past-time"]
    assert report.verdict == "feasible"
