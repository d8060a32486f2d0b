"""Planning with past-time operators (O, H, S and the negated S): MILP encoding checks.

Oracles: rtamt's discrete-time monitor on the plan's samples (an independent
implementation; the path robustness can only be lower than the samples'), the planner's
own robustness variable against the continuous monitor (they must agree at the
max-robustness optimum for a single integrator, whose straight segments make the path
constraints exact for linear predicates), and geometry (how far the vehicle can move in
a window).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission
from stl_preflight.plan.planner import plan_pieces
from stl_preflight.plan.problem import build_problem
from stl_preflight.plan.solve import solve_model
from stl_preflight.stl import parse_formula
from stl_preflight.stl.continuous import Trajectory, path_robustness
from stl_preflight.stl.robustness import robustness

#: the planner's solver numbers come from Settings only (issue 17 item 7: no defaults)
SOLVER = {"mip_gap": Settings().plan_mip_gap, "threads": Settings().solver_threads}

PREDS = {
    "g": "x >= 4 & x <= 5 & y >= 4 & y <= 5",
    "h": "x >= 7 & x <= 8 & y >= 1 & y <= 2",
    "home": "x <= 1.5 & y <= 1.5",
}
# the same formulas in rtamt's spelling (predicates inlined)
RT = {
    "g": "(x>=4 and x<=5 and y>=4 and y<=5)",
    "h": "(x>=7 and x<=8 and y>=1 and y<=2)",
    "home": "(x<=1.5 and y<=1.5)",
}
SPECS = [
    ("F[0,10] h & G[0,10](h -> O g)", "eventually[0,10] H and always[0,10](H implies once G)"),
    (
        "F[0,10] h & G[0,10](h -> O[2,4] g)",
        "eventually[0,10] H and always[0,10](H implies once[2,4] G)",
    ),
    ("F[5,10](h & H[0,2] (y <= 2.5))", "eventually[5,10](H and historically[0,2](y<=2.5))"),
    (
        "F[0,10] h & G[0,10](h -> !O (x >= 4 & y >= 4))",
        "eventually[0,10] H and always[0,10](H implies not(once(x>=4 and y>=4)))",
    ),
    (
        "F[0,10](x >= 6) & G[0,10] !((x >= 2) S[1,10] home)",
        "eventually[0,10](x>=6) and always[0,10] not((x>=2) since[1,10] HOME)",
    ),
    (
        "F[0,10]((y >= 3) S[1,3] g)",
        "eventually[0,10]((y>=3) since[1,3] G)",
    ),
]


def mission(model: str = "single_integrator", horizon: int = 10) -> Mission:
    return Mission.model_validate(
        {
            "name": "unit",
            "workspace": {"x": [0, 10], "y": [0, 10]},
            "time_step_s": 1.0,
            "horizon_steps": horizon,
            "vehicle": {"model": model, "max_speed": 1.0, "max_accel": 1.0},
            "start": {"x": 1.0, "y": 1.0},
        }
    )


def _rt_text(text: str) -> str:
    return text.replace("HOME", RT["home"]).replace("G", RT["g"]).replace("H", RT["h"])


def rtamt_at_zero(text: str, xs: np.ndarray, ys: np.ndarray) -> float:
    rtamt = pytest.importorskip("rtamt")
    spec = rtamt.StlDiscreteTimeSpecification()
    for v in ("x", "y", "out"):
        spec.declare_var(v, "float")
    spec.spec = "out = " + _rt_text(text)
    spec.parse()
    rows = spec.evaluate({"time": list(range(len(xs))), "x": list(xs), "y": list(ys)})
    return float(rows[0][1])


@pytest.mark.parametrize("model", ["single_integrator", "double_integrator"])
@pytest.mark.parametrize(("text", "rt_text"), SPECS)
def test_plans_verify_and_agree_with_rtamt(model: str, text: str, rt_text: str) -> None:
    f = parse_formula(text, predicates=PREDS)
    att = plan_pieces(
        [("s1", f)], mission(model), check=f, objective="min_effort", margin=0.05,
        solver="highs", time_limit_s=60, **SOLVER,
    )  # fmt: skip
    assert att.verified and att.x is not None, att.status
    assert att.robustness is not None and att.robustness >= 0.05 - 1e-6
    states = att.problem.states(att.x)[:: att.problem.substeps]
    sampled = rtamt_at_zero(rt_text, states[:, 0], states[:, 1])
    ours = robustness(f, {"x": states[:, 0], "y": states[:, 1]}, horizon_steps=10)[0]
    assert ours == pytest.approx(sampled, abs=1e-9)
    assert att.robustness <= sampled + 1e-9  # the path is judged between samples too


@pytest.mark.parametrize(("text", "rt_text"), SPECS)
def test_planner_robustness_equals_monitor_robustness(text: str, rt_text: str) -> None:
    """At the max-robustness optimum the MILP's r is the plan's robustness (single integrator)."""
    f = parse_formula(text, predicates=PREDS)
    att = plan_pieces(
        [("s1", f)], mission(), check=f, objective="max_robustness", margin=0.05,
        solver="highs", time_limit_s=60, **SOLVER,
    )  # fmt: skip
    assert att.verified and att.x is not None and att.robustness is not None
    assert float(att.x[att.problem.r_col]) == pytest.approx(att.robustness, abs=2e-3)


@pytest.mark.parametrize(("text", "rt_text"), [SPECS[2], SPECS[4], SPECS[5]])
def test_substeps_keep_the_past_windows_on_mission_steps(text: str, rt_text: str) -> None:
    """Two planning steps per mission step: windows still count mission steps (rtamt agrees)."""
    f = parse_formula(text, predicates=PREDS)
    att = plan_pieces(
        [("s1", f)], mission("double_integrator"), check=f, objective="max_robustness",
        margin=0.05, solver="highs", time_limit_s=60, **SOLVER, substeps=2,
    )  # fmt: skip
    assert att.verified and att.x is not None and att.robustness is not None
    states = att.problem.states(att.x)[:: att.problem.substeps]
    assert att.robustness <= rtamt_at_zero(rt_text, states[:, 0], states[:, 1]) + 1e-9
    assert float(att.x[att.problem.r_col]) == pytest.approx(att.robustness, abs=2e-3)


def _relaxed_status(text: str) -> str:
    """``feasible`` / ``infeasible`` of the outer model (samples only, margin 0)."""
    f = parse_formula(text, predicates=PREDS)
    prob = build_problem([("s1", f)], mission(), objective="min_effort", margin=0.0, relaxed=True)
    status = solve_model(prob.model, solver="highs", time_limit_s=30, **SOLVER).outcome.status
    return "feasible" if status == "optimal" else status


def test_once_window_is_a_distance_bound() -> None:
    """g, then h within k steps, needs dist(g, h) = |(5, 4) − (7, 2)| = 2√2 ≈ 2.83 m of travel.

    At 1 m/s (≤ √2 m per step even in the outer model's circumscribed speed polygon) one
    step cannot; four steps can (and g is 4.3 m from the start: 5 steps, 10 in all).
    """
    assert _relaxed_status("F[0,10](h & O[0,1] g)") == "infeasible"  # 2.83 m in 1 step
    assert _relaxed_status("F[0,10](h & O[0,4] g)") == "feasible"
    assert _relaxed_status("F[0,10](h & O[3,4] g)") == "feasible"


def test_empty_past_windows_at_the_start() -> None:
    """At step 0, O[3,5] reads nothing (false) and H[3,5] holds vacuously."""
    m = mission()
    once = parse_formula("O[3,5](x >= 5)", predicates=PREDS)
    prob = build_problem([("s1", once)], m, objective="min_effort", margin=0.0)
    assert (
        solve_model(prob.model, solver="highs", time_limit_s=30, **SOLVER).outcome.status
        == "infeasible"
    )
    hist = parse_formula("H[3,5](x >= 5) & F[0,10](x >= 3)", predicates=PREDS)
    att = plan_pieces(
        [("s1", hist)], m, check=hist, objective="min_effort", margin=0.05, solver="highs",
        time_limit_s=30, **SOLVER,
    )  # fmt: skip
    assert att.verified and att.robustness is not None and not math.isinf(att.robustness)


def test_since_on_the_path_needs_the_sides_to_meet() -> None:
    """(x >= 5.5) S[1,3] g: right after t' the path is still near g (x <= 5), so the left
    side cannot hold on (t', t] — the sampled (outer) model finds samples, the path planner not."""
    text = "F[0,10]((x >= 5.5) S[1,3] g)"
    assert _relaxed_status(text) == "feasible"
    f = parse_formula(text, predicates=PREDS)
    att = plan_pieces(
        [("s1", f)], mission(), check=f, objective="min_effort", margin=0.05, solver="highs",
        time_limit_s=30, **SOLVER,
    )  # fmt: skip
    assert not att.verified


def test_outer_model_keeps_a_negated_until_met_between_samples() -> None:
    """The same for ``¬(φ U ψ)`` (the encoder's R): x 1 → 1.95 crosses x = 1.5 on [0, 1].

    Before the fix the outer model required the failure of φ at a sample, and
    plan_mission called this spec "proven infeasible" although this path satisfies it.
    """
    text = "F[1,1](x >= 1.9) & !((x <= 1.2 | x >= 1.8) U[1,1] (x >= 1.85))"
    f = parse_formula(text)
    path = Trajectory.zoh([0.0, 1.0], {"x": [1.0, 1.95], "y": [1.0, 1.0]}, double=False, step_s=1.0)
    assert path_robustness(f, path, horizon_steps=1).values[0] == pytest.approx(0.05)
    assert _relaxed_status(text) == "feasible"


def test_outer_model_keeps_a_negated_since_met_between_samples() -> None:
    """The outer (relaxed) model must contain every plan the path semantics accepts.

    From x = 1 (home) to x = 1.95 in one step, the straight path crosses x = 1.5, where
    the left side ``x <= 1.2 | x >= 1.8`` fails (margin 0.3): the negated since holds on
    the path although the left side holds at both samples. A relaxation that looked for
    the failure at samples only would call this spec infeasible.
    """
    text = "F[1,1](x >= 1.9) & F[1,1] !((x <= 1.2 | x >= 1.8) S[1,1] home)"
    f = parse_formula(text, predicates=PREDS)
    path = Trajectory.zoh([0.0, 1.0], {"x": [1.0, 1.95], "y": [1.0, 1.0]}, double=False, step_s=1.0)
    assert path_robustness(f, path, horizon_steps=1).values[0] == pytest.approx(0.05)
    assert _relaxed_status(text) == "feasible"
