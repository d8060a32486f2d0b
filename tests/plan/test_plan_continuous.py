"""verify() judges the continuous path: plans that cut corners between samples are refused.

The school-bus spec of issue 10, planned with ``max_robustness``: today's sampled planner
returns a plan whose zero-order-hold curve leaves the map and crosses o1/o2 between
samples. The monitor's verdict is compared with an independent dense evaluation of the
curve (positions computed here from the states and inputs, 2,000 points per step).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.geometry import region_formula
from stl_preflight.mission.loader import load_mission
from stl_preflight.plan.pictures import Track, render_plan_png
from stl_preflight.plan.planner import plan_pieces
from stl_preflight.stl.robustness import robustness
from stl_preflight.store import Store
from stl_preflight.tools.planning import plan_mission

SPEC = {
    "stl_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[60,60](start)",
    "atomic_predicates": {},
}


def dense_map_margin(mission_name: str, states: np.ndarray, inputs: np.ndarray, h: float) -> float:
    """min over the ZOH curve of the workspace and (always-active) obstacle margins."""
    m = load_mission(mission_name)
    tau = np.linspace(0.0, h, 2001)[None, :]
    p, v, a = states[:-1, :2], states[:-1, 2:4], inputs
    xs = p[:, None, 0] + v[:, None, 0] * tau + a[:, None, 0] * tau**2 / 2
    ys = p[:, None, 1] + v[:, None, 1] * tau + a[:, None, 1] * tau**2 / 2
    xs, ys = xs.ravel(), ys.ravel()
    ws = m.workspace
    worst = float(np.min([xs - ws.x[0], ws.x[1] - xs, ys - ws.y[0], ws.y[1] - ys]))
    sig = {"x": xs, "y": ys, "vx": xs * 0, "vy": ys * 0}
    for region in m.obstacles():
        if m.active_windows(region) is None:
            inside = robustness(region_formula(region, m.state_vars), sig, horizon_steps=1)
            worst = min(worst, float(-inside.max()))
    return worst


@pytest.mark.slow
def test_school_bus_max_robustness_plan_is_judged_on_its_curve(
    settings: Settings, tmp_path: Path
) -> None:
    from stl_preflight.mission.resolve import parse_for_mission

    m = load_mission("school-bus")
    spec = parse_for_mission(SPEC, m)
    attempt = plan_pieces(
        [("s", spec.formula)],
        m,
        check=spec.formula,
        objective="max_robustness",
        time_limit_s=20,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    assert attempt.x is not None
    states = attempt.problem.states(attempt.x)
    inputs = attempt.problem.inputs(attempt.x)
    dense = dense_map_margin("school-bus", states, inputs, attempt.problem.dynamics.dt_s)
    assert attempt.map_robustness is not None
    # the exact minimum is at most the dense one, and within the dense grid's error of it
    # (|d margin/dt| <= max speed 1 m/s, grid step 30 s / 2000)
    assert attempt.map_robustness <= dense + 1e-9
    assert dense - attempt.map_robustness <= 1.0 * 30 / 2000 / 2 + 1e-9
    assert attempt.verified == (dense >= -1e-6 and attempt.robustness >= -1e-6)
    # the picture draws that curve, not the chords between the samples
    track = Track.of_plan("plan", attempt.problem, attempt.x, m)
    assert track.curve is not None
    curve_margin = min(
        float(np.min(track.curve[0] - m.workspace.x[0])),
        float(np.min(m.workspace.x[1] - track.curve[0])),
        float(np.min(track.curve[1] - m.workspace.y[0])),
        float(np.min(m.workspace.y[1] - track.curve[1])),
    )
    chord_margin = min(
        float(np.min(track.x - m.workspace.x[0])),
        float(np.min(m.workspace.x[1] - track.x)),
        float(np.min(track.y - m.workspace.y[0])),
        float(np.min(m.workspace.y[1] - track.y)),
    )
    assert chord_margin >= -1e-6  # the samples stay on the map ...
    if attempt.map_robustness < -0.1:  # ... the drawn curve shows where the path does not
        assert curve_margin < -0.1
    png = render_plan_png(m, [track], tmp_path / "plan.png", "school-bus")
    assert png.is_file() and png.stat().st_size > 1000


@pytest.mark.slow
def test_plan_that_leaves_the_map_between_samples_is_not_stored(
    settings: Settings, store: Store
) -> None:
    result = plan_mission(
        SPEC,
        "school-bus",
        objective="max_robustness",
        settings=settings,
        store=store,
        time_limit_s=20,
    )
    if result.plan_id is None:  # today's sampled planner: refused, nothing flies
        assert result.status != "planned"
        assert result.map_robustness is not None and result.map_robustness < 0
        assert store.list_ids("plan") == []
    else:  # a planner that enforces the continuous path: the stored plan is safe on its curve
        wps = result.waypoints
        states = np.array([[w.x, w.y, w.vx, w.vy] for w in wps])
        inputs = np.array([[w.ax or 0.0, w.ay or 0.0] for w in wps[:-1]])
        assert dense_map_margin("school-bus", states, inputs, result.time_step_s) >= -1e-6
