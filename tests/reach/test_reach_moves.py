"""The move witness (reach.moves) against closed forms and dense simulation.

Oracles: the 1-D double integrator's minimum rest-to-rest time (``d/v + v/a`` when the
speed limit is reached, ``2·sqrt(d/a)`` otherwise), a lower bound on the arrival time
from rest (the distance covered in ``t`` seconds is at most ``v·t - v²/(2a)``), and the
flight itself sampled every millisecond (bounds, obstacles, the target at the steps).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.reach import moves, relax
from stl_preflight.reach.abstraction import double_integrator_model
from stl_preflight.reach.cache import ResultCache
from stl_preflight.reach.run import obstacles
from stl_preflight.reach.tubes import ReachContext, nnf
from stl_preflight.stl.printer import to_text
from stl_preflight.stl.robustness import robustness
from stl_preflight.tools.feasibility import check_feasibility

_NAMES = ("x", "y", "vx", "vy")
SLOW = "(goal & vx <= 0.3 & vx >= -0.3 & vy <= 0.3 & vy >= -0.3)"


def mission(*extra: Region, accel: float = 1.0, limit: str = "norm") -> Mission:
    return Mission(
        name="di-moves", workspace=Workspace(x=(0, 6), y=(0, 6)), time_step_s=1.0, horizon_steps=10,
        vehicle=Vehicle(model="double_integrator", max_speed=1.0, max_accel=accel,
                        speed_limit=limit, accel_limit=limit),  # type: ignore[arg-type]
        start=Start(x=1.0, y=3.0),
        regions=(Region(name="goal", box=(4, 5.5, 2.25, 3.75), role="goal"), *extra),
    )  # fmt: skip


def flight(formula: str, m: Mission, tmp_path) -> tuple[moves.Flight | None, ReachContext]:  # type: ignore[no-untyped-def]
    settings = Settings.for_tests(tmp_path).replace(reach_spacing_4d_m=0.5, reach_velocity_points=7)
    model = double_integrator_model(m, settings)
    sp = parse_for_mission({"stl_formula": formula}, m)
    ctx = ReachContext(
        m, model.grid, model.dynamics, model.method, obstacles(m, 2), sp.time_unit,
        model.accuracy, ResultCache(None, enabled=False), speed_limit=model.speed_limit,
    )  # fmt: skip
    return moves.witness(nnf(sp.formula), ctx, m.start_with(None)), ctx


def dense(traj, end_s: float) -> tuple[np.ndarray, dict[str, np.ndarray]]:  # type: ignore[no-untyped-def]
    t = np.arange(0.0, end_s + 1e-9, 1e-3)
    return t, traj.at(t)


@pytest.mark.parametrize(
    ("d", "a", "v"), [(3.0, 1.0, 1.0), (0.25, 1.0, 1.0), (1.0, 1.0, 1.0), (5.0, 0.5, 2.0)]
)
def test_profile_is_the_closed_form_minimum_time(d: float, a: float, v: float) -> None:
    t1, c, total = moves.profile(d, a, v)
    expected = d / v + v / a if d >= v * v / a else 2.0 * math.sqrt(d / a)
    assert total == pytest.approx(expected, rel=1e-12)
    assert total == pytest.approx(2 * t1 + c) and a * t1 <= v + 1e-12 and c >= 0
    # simulated independently: the path ends at d at rest, within the bounds
    traj = moves.move((0.0, 0.0), (d * 0.6, d * 0.8), a, v, 0.5, total + 1.0)
    t, s = dense(traj, total + 1.0)
    speed = np.hypot(s["vx"], s["vy"])
    assert speed.max() <= v + 1e-9
    acc = np.hypot(np.diff(s["vx"]), np.diff(s["vy"])) / 1e-3
    assert acc.max() <= a + 1e-6
    pos = np.hypot(np.diff(s["x"]), np.diff(s["y"])) / 1e-3
    assert np.allclose(pos, speed[:-1], atol=a * 1e-3 + 1e-9)  # x' = v (up to one step)
    done = t >= total - 1e-9
    assert np.allclose(s["x"][done], d * 0.6) and np.allclose(s["y"][done], d * 0.8)
    assert np.allclose(speed[done], 0.0, atol=1e-9)
    assert not np.allclose(s["x"][t < total - 1e-2], d * 0.6)  # not there before T


def test_slow_arrival_is_proven_by_a_flight_checked_independently(tmp_path) -> None:  # type: ignore[no-untyped-def]
    m = mission(Region(name="post", box=(2.5, 3.0, 0.0, 2.0), role="obstacle"))
    f, _ = flight(f"F[0,8]{SLOW}", m, tmp_path)
    assert f is not None
    # at rest in the goal by some step <= 8; the velocity box caps the robustness at 0.3
    assert 0 < f.robustness <= 0.3 + 1e-9
    t, s = dense(f.trajectory, 10.0)
    steps = np.rint(t[np.isclose(t % 1.0, 0.0, atol=1e-7)]).astype(int)
    at = {k: {n: s[n][np.argmin(abs(t - k))] for n in s} for k in steps if k <= 8}
    inside = [
        k for k, p in at.items()
        if 4 <= p["x"] <= 5.5 and 2.25 <= p["y"] <= 3.75 and max(abs(p["vx"]), abs(p["vy"])) <= 0.3
    ]  # fmt: skip
    assert inside
    in_post = (s["x"] >= 2.5) & (s["x"] <= 3.0) & (s["y"] <= 2.0)
    assert not in_post.any()
    assert np.hypot(s["vx"], s["vy"]).max() <= 1.0 + 1e-9


@pytest.mark.parametrize("limit", ["norm", "per_axis"])
def test_no_flight_when_the_window_is_too_short(tmp_path, limit: str) -> None:  # type: ignore[no-untyped-def]
    # the goal is 3 m away: from rest (a = 1, v <= 1 per axis or in norm) at most
    # v*t - v^2/(2a) = 2.5 m in 3 s, so F[0,3] is truly infeasible; nothing may prove it
    f, _ = flight(f"F[0,3]{SLOW}", mission(limit=limit), tmp_path)
    assert f is None
    # the best rest-to-rest flight to a point 0.15 m deep takes 3.15 + 1 = 4.15 s: step 5
    f5, _ = flight(f"F[0,5]{SLOW}", mission(limit=limit), tmp_path)
    assert f5 is not None and f5.robustness > 0


def test_obstacle_between_the_samples_is_seen(tmp_path) -> None:  # type: ignore[no-untyped-def]
    # a full-height wall with no gap: the goal is unreachable, whatever the samples show
    wall = Region(name="wall", box=(2.0, 2.1, 0.0, 6.0), role="obstacle")
    f, _ = flight(f"F[0,8]{SLOW}", mission(wall), tmp_path)
    assert f is None
    # a thin post on the straight line to (4.25, 3), which the steps jump over (x = 1.5 at
    # step 1, 2.5 at step 2): a check at the samples alone would accept that flight
    post = Region(name="post", box=(2.0, 2.1, 2.9, 3.1), role="obstacle")
    direct = moves.move((1.0, 3.0), (4.25, 3.0), 1.0, 1.0, 1.0, 10.0).at(np.arange(11.0))
    assert not ((direct["x"] >= 2.0) & (direct["x"] <= 2.1)).any()
    g, _ = flight(f"F[0,8]{SLOW}", mission(post), tmp_path)
    assert g is not None and g.target[1] != 3.0  # it flies past the post, not through it
    _, s = dense(g.trajectory, 10.0)
    hit = (s["x"] >= 2.0) & (s["x"] <= 2.1) & (s["y"] >= 2.9) & (s["y"] <= 3.1)
    assert not hit.any()


def test_wind_and_moving_starts_are_not_claimed(tmp_path) -> None:  # type: ignore[no-untyped-def]
    m = mission()
    windy = m.model_copy(update={"vehicle": m.vehicle.model_copy(update={"disturbance": 0.2})})
    assert flight(f"F[0,8]{SLOW}", windy, tmp_path)[0] is None
    _, ctx = flight(f"F[0,8]{SLOW}", m, tmp_path)
    assert not moves.applicable(ctx, {"x": 1.0, "y": 3.0, "vx": 0.5, "vy": 0.0})
    assert not moves.applicable(ctx, {"x": -0.5, "y": 3.0})  # off the map: the segment may leave it
    assert moves.applicable(ctx, {"x": 1.0, "y": 3.0})


@pytest.mark.slow
def test_check_feasibility_uses_the_move_witness(tmp_path) -> None:  # type: ignore[no-untyped-def]
    settings = Settings.for_tests(tmp_path).replace(
        reach_spacing_4d_m=0.5, reach_velocity_points=7, joint_check=False
    )
    m = mission(Region(name="post", box=(2.5, 3.0, 0.0, 2.0), role="obstacle"))
    report = check_feasibility(
        {"stl_formula": f"F[0,8]{SLOW}"}, m, level=0, settings=settings, pictures="none"
    )
    (piece,) = report.subformulas
    assert (piece.verdict, piece.method, piece.necessary_only) == (
        "feasible",
        "move-witness",
        False,
    )


def test_relaxation_is_weaker_and_reads_positions_only() -> None:
    m = mission()
    g = nnf(
        parse_for_mission({"stl_formula": f"F[0,8]{SLOW} & G[0,10](vx <= 0.9 | x >= 0)"}, m).formula
    )
    weaker = relax.relax(g)
    assert not relax.reads_velocity(weaker)
    assert to_text(weaker) == "F[0,8] goal"
    # monotone: on sampled signals, rho(g) <= rho(relax(g)) (true is the largest value)
    rng = np.random.default_rng(0)
    for _ in range(20):
        sig = {n: rng.uniform(0, 6, 11) if n in "xy" else rng.uniform(-1, 1, 11) for n in _NAMES}
        lhs, rhs = robustness(g, sig, horizon_steps=10), robustness(weaker, sig, horizon_steps=10)
        assert np.all(lhs <= rhs + 1e-12)


@pytest.mark.slow
def test_velocity_piece_too_soon_is_infeasible_without_the_4d_grid(tmp_path) -> None:  # type: ignore[no-untyped-def]
    # the goal is 3 m away; in 2 s from rest (a = 1, |v| <= 1) the vehicle covers at most
    # v*t - v^2/(2a) = 1.5 m: truly infeasible; the relaxation F[0,2] goal (3 m at 1 m/s
    # needs 3 s) proves it on the abstraction
    settings = Settings.for_tests(tmp_path).replace(
        reach_spacing_4d_m=0.5, reach_velocity_points=7, joint_check=False
    )
    report = check_feasibility(
        {"stl_formula": f"F[0,2]{SLOW}"}, mission(), level=0, settings=settings, pictures="none"
    )
    (piece,) = report.subformulas
    assert (piece.verdict, piece.method) == ("infeasible", "shortest-path-abstraction")
    # F[0,5] is feasible (a flight proves it): the relaxation must not say otherwise
    report = check_feasibility(
        {"stl_formula": f"F[0,5]{SLOW}"}, mission(), level=0, settings=settings, pictures="none"
    )
    (piece,) = report.subformulas
    assert (piece.verdict, piece.method) == ("feasible", "move-witness")
