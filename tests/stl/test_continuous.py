"""The continuous-path monitor against closed forms and brute-force dense evaluation."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stl_preflight.errors import PreflightError
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    Eventually,
    Formula,
    Interval,
    Not,
    Num,
    Predicate,
    Until,
    Var,
)
from stl_preflight.stl.continuous import Trajectory, path_robustness
from stl_preflight.stl.robustness import robustness

X, Y = Var("x"), Var("y")


def box(x0: float, x1: float, y0: float, y1: float) -> Formula:
    return And(
        (
            Predicate(X, ">=", Num(x0)),
            Predicate(X, "<=", Num(x1)),
            Predicate(Y, ">=", Num(y0)),
            Predicate(Y, "<=", Num(y1)),
        )
    )


def G(f: Formula, lo: float = 0, hi: float | None = None) -> Formula:
    return Always(Interval(lo, hi), f)


def test_segment_cutting_a_corner_has_the_analytic_depth() -> None:
    # (3, 2.5) -> (5, 4.5) in one step: both samples outside [1,4]x[3,5], the chord y = x - 0.5
    # crosses the corner; depth min_s max(s - 4, 3.5 - s) = -0.25 at s = 3.75.
    traj = Trajectory.zoh([0, 1], {"x": [3, 5], "y": [2.5, 4.5]}, double=False, step_s=1.0)
    f = G(Not(box(1, 4, 3, 5)))
    sampled = robustness(f, traj.step_signals(), horizon_steps=1)[0]
    assert sampled == pytest.approx(0.5)  # the samples alone say "safe"
    result = path_robustness(f, traj, horizon_steps=1)
    assert result.exact and result.value == pytest.approx(-0.25, abs=1e-12)


def test_zoh_parabola_apex_leaving_the_workspace_gives_the_overshoot() -> None:
    # x(τ) = 9 + 3τ - 1.5τ² on [0, 2]: both samples at 9, apex 10.5 at τ = 1 → 0.5 m out of x <= 10
    traj = Trajectory.zoh(
        [0, 2],
        {"x": [9, 9], "vx": [3, -3], "y": [5, 5], "vy": [0, 0]},
        double=True,
        step_s=2.0,
    )
    ws = And((Predicate(X, ">=", Num(0)), Predicate(X, "<=", Num(10))))
    assert robustness(G(ws), traj.step_signals(), horizon_steps=1)[0] == pytest.approx(1.0)
    assert path_robustness(G(ws), traj, horizon_steps=1).value == pytest.approx(-0.5)


def test_polygon_crossing_matches_the_closed_form() -> None:
    # triangle (0,0), (4,0), (4,4): outside margin max(-y, x - 4, (y - x)/√2); along the
    # chord y = 2 from (-1, 2) to (6, 2) (both ends outside) the minimum is where
    # x - 4 = (2 - x)/√2, and -y = -2 is below it.
    r2 = math.sqrt(2.0)
    tri = And(
        (
            Predicate(Y, ">=", Num(0)),
            Predicate(X, "<=", Num(4)),
            Predicate(
                BinOp("-", BinOp("*", Num(1 / r2), Y), BinOp("*", Num(1 / r2), X)), "<=", Num(0)
            ),
        )
    )
    traj = Trajectory.zoh([0, 1], {"x": [-1, 6], "y": [2, 2]}, double=False, step_s=1.0)
    x_star = (4 + 2 / r2) / (1 + 1 / r2)
    assert robustness(G(Not(tri)), traj.step_signals(), horizon_steps=1)[0] > 0
    result = path_robustness(G(Not(tri)), traj, horizon_steps=1)
    assert result.value == pytest.approx(x_star - 4, abs=1e-12)


def test_negated_eventually_is_checked_between_samples() -> None:
    traj = Trajectory.zoh([0, 1], {"x": [3, 5], "y": [2.5, 4.5]}, double=False, step_s=1.0)
    f = Not(Eventually(Interval(0, None), box(1, 4, 3, 5)))
    assert path_robustness(f, traj, horizon_steps=1).value == pytest.approx(-0.25)


def test_until_left_side_holds_between_samples() -> None:
    # stay out of the box until reaching x >= 5 at step 1
    traj = Trajectory.zoh([0, 1], {"x": [3, 5], "y": [2.5, 4.5]}, double=False, step_s=1.0)
    f = Until(Interval(0, 1), Not(box(1, 4, 3, 5)), Predicate(X, ">=", Num(5)))
    assert robustness(f, traj.step_signals(), horizon_steps=1)[0] == pytest.approx(0.0)
    assert path_robustness(f, traj, horizon_steps=1).value == pytest.approx(-0.25)


def test_eventually_is_met_at_a_sample_and_windows_end_at_the_horizon() -> None:
    traj = Trajectory.zoh(
        np.arange(5.0), {"x": [0, 1, 2, 3, 4], "y": [0] * 5}, double=False, step_s=1.0
    )
    reach = Predicate(X, ">=", Num(3))
    assert path_robustness(Eventually(Interval(0, 4), reach), traj, horizon_steps=4).value == 1.0
    # with the horizon at step 2 the flight has ended before x reaches 3: the window is
    # [0, 2] after the intersection, and an F whose window lies past the end is -inf
    assert path_robustness(Eventually(Interval(0, 4), reach), traj, horizon_steps=2).value == -1.0
    assert (
        path_robustness(Eventually(Interval(3, 4), reach), traj, horizon_steps=2).value == -math.inf
    )
    assert path_robustness(G(Not(reach), 3, 4), traj, horizon_steps=2).value == math.inf


def test_telemetry_between_steps_is_read_at_its_own_rate() -> None:
    # telemetry every 0.3 s, steps of 1 s: the excursion into the box happens between
    # telemetry samples 3 and 4 (t = 0.9 .. 1.2), which straddle the step time 1.0.
    t = np.arange(0, 3.01, 0.3)
    x = np.where(np.isclose(t, 0.9), 2.0, 0.0) + np.where(np.isclose(t, 1.2), 2.0, 0.0)
    y = np.where(np.isclose(t, 0.9), 0.0, 0.0) + np.where(np.isclose(t, 1.2), 2.0, 0.0)
    traj = Trajectory.piecewise_linear(t, {"x": x, "y": y}, step_s=1.0)
    # the chord (2, 0) -> (2, 2) passes through the box [1.5, 3] x [0.5, 1.5]: depth 0.5
    result = path_robustness(G(Not(box(1.5, 3, 0.5, 1.5))), traj, horizon_steps=2)
    assert result.value == pytest.approx(-0.5)


def test_nonlinear_predicate_gets_a_certified_bound() -> None:
    # keep out of the unit disc: x² + y² >= 1, on the chord (-2, 0.5) -> (2, 0.5);
    # the true minimum is 0.5² - 1 = -0.75 at x = 0.
    disc = Predicate(BinOp("+", BinOp("^", X, Num(2)), BinOp("^", Y, Num(2))), ">=", Num(1))
    traj = Trajectory.zoh([0, 1], {"x": [-2, 2], "y": [0.5, 0.5]}, double=False, step_s=1.0)
    result = path_robustness(G(disc), traj, horizon_steps=1)
    assert not result.exact
    assert result.value <= -0.75 + 1e-12 <= result.value + result.error_bound + 1e-12
    assert result.error_bound < 0.6  # 32 pieces of 0.125 m


@st.composite
def zoh_case(draw: st.DrawFn) -> tuple[Trajectory, Formula, float]:
    n = draw(st.integers(1, 4))
    h = draw(st.floats(0.5, 3.0))
    pos = st.floats(-5, 5)
    vel = st.floats(-3, 3)
    px, py = [draw(pos)], [draw(pos)]
    vx = [draw(vel) for _ in range(n + 1)]
    vy = [draw(vel) for _ in range(n + 1)]
    for k in range(n):  # positions consistent with the ZOH
        px.append(px[-1] + (vx[k] + vx[k + 1]) * h / 2)
        py.append(py[-1] + (vy[k] + vy[k + 1]) * h / 2)
    x0, y0 = draw(pos), draw(pos)
    w, hh = draw(st.floats(0.2, 4)), draw(st.floats(0.2, 4))
    f = G(Not(box(x0, x0 + w, y0, y0 + hh)))
    traj = Trajectory.zoh(
        np.arange(n + 1) * h,
        {"x": px, "y": py, "vx": vx, "vy": vy},
        double=True,
        step_s=h,
    )
    speed = max(max(abs(v) for v in vx), max(abs(v) for v in vy))
    return traj, f, speed


@settings(max_examples=60, deadline=None)
@given(zoh_case())
def test_exact_minimum_equals_brute_force_within_the_grid_error(
    case: tuple[Trajectory, Formula, float],
) -> None:
    traj, f, speed = case
    exact = path_robustness(f, traj).value
    dense_n = 4001
    t = np.linspace(0, traj.end_s, dense_n)
    sig = traj.at(t)
    dense = robustness(f.arg, sig, horizon_steps=1).min()  # type: ignore[union-attr]
    # |d margin / dt| <= max speed (each leaf is ±x or ±y; velocity is linear, so its
    # extremes are at the samples); the dense grid misses the minimum by at most L·δ/2
    grid_error = speed * (traj.end_s / (dense_n - 1)) / 2
    assert exact <= dense + 1e-9
    assert dense - exact <= grid_error + 1e-9


def test_bad_trajectories_are_refused() -> None:
    with pytest.raises(PreflightError, match="strictly increase"):
        Trajectory.zoh([0, 1, 1], {"x": [0, 1, 2]}, double=False, step_s=1.0)
    with pytest.raises(PreflightError, match="non-finite"):
        Trajectory.zoh([0, 1], {"x": [0, float("nan")]}, double=False, step_s=1.0)


def test_g_nested_under_f_is_checked_along_its_own_window() -> None:
    # segment 0 cuts the box's corner (depth 0.25), segment 1 runs clear of it at 1 m
    traj = Trajectory.zoh(
        [0, 1, 2], {"x": [3, 5, 5], "y": [2.5, 4.5, 6.5]}, double=False, step_s=1.0
    )
    clear = G(Not(box(1, 4, 3, 5)), 0, 1)
    # F[0,1] G[0,1] !o: at t = 0 the G window [0, 1] holds the cut (-0.25); at t = 1 the
    # window [1, 2] is clear, its minimum 1.0 at (5, 4.5) .. (5, 6.5) (x - 4 = 1)
    assert path_robustness(clear, traj, horizon_steps=2).values[0] == pytest.approx(-0.25)
    nested = Eventually(Interval(0, 1), clear)
    assert path_robustness(nested, traj, horizon_steps=2).value == pytest.approx(1.0)
    only_first = Eventually(Interval(0, 0), clear)
    assert path_robustness(only_first, traj, horizon_steps=2).value == pytest.approx(-0.25)


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.tuples(st.floats(-4, 4), st.floats(-4, 4)), min_size=2, max_size=4),
    st.floats(0.3, 2.0),
)
def test_nonlinear_bound_contains_the_closed_form_minimum(
    points: list[tuple[float, float]], radius: float
) -> None:
    # keep out of the disc x² + y² <= r²: along straight segments the true minimum of
    # x² + y² - r² is the squared distance from the origin to the polyline, minus r²
    disc = Predicate(BinOp("+", BinOp("^", X, Num(2)), BinOp("^", Y, Num(2))), ">=", Num(radius**2))
    n = len(points)
    traj = Trajectory.zoh(
        np.arange(n, dtype=float),
        {"x": [p[0] for p in points], "y": [p[1] for p in points]},
        double=False,
        step_s=1.0,
    )
    best = math.inf
    for (ax, ay), (bx, by) in itertools.pairwise(points):
        dx, dy = bx - ax, by - ay
        length2 = dx * dx + dy * dy
        s = 0.0 if length2 == 0 else min(1.0, max(0.0, -(ax * dx + ay * dy) / length2))
        best = min(best, (ax + s * dx) ** 2 + (ay + s * dy) ** 2)
    truth = best - radius**2
    result = path_robustness(G(disc), traj, horizon_steps=n - 1)
    assert result.value <= truth + 1e-9 <= result.value + result.error_bound + 2e-9


@settings(max_examples=150, deadline=None)
@given(zoh_case(), st.integers(0, 4), st.integers(0, 2), st.integers(0, 4), st.floats(0.2, 2))
def test_until_equals_its_brute_force_definition(
    case: tuple[Trajectory, Formula, float], a: int, extra: int, at: int, half: float
) -> None:
    # φ1 U[a,b] φ2 at 0 = max over steps k in [a, b] of min(φ2 at k, min of φ1 over [0, kΔ]);
    # the goal φ2 is a box around the path's position at one step, so the left side decides
    traj, avoid, speed = case
    body = avoid.arg  # type: ignore[union-attr]
    k_last = traj.last_step
    centre = traj.step_signals()
    gx, gy = centre["x"][min(at, k_last)], centre["y"][min(at, k_last)]
    goal = box(gx - half, gx + half, gy - half, gy + half)
    b = a + extra
    f = Until(Interval(a, b), body, goal)
    got = path_robustness(f, traj, horizon_steps=k_last).value
    dense_n = 1000  # points per step
    t = np.linspace(0, k_last * traj.step_s, k_last * dense_n + 1)
    r1 = robustness(body, traj.at(t), horizon_steps=1)
    r2 = robustness(goal, traj.step_signals(), horizon_steps=1)
    prefix = np.minimum.accumulate(r1)
    best = -math.inf
    for k in range(a, min(b, k_last) + 1):
        best = max(best, min(r2[k], prefix[k * dense_n]))
    grid_error = speed * (traj.step_s / dense_n) / 2
    if math.isinf(best):
        assert got == best
    else:
        assert got <= best + 1e-9
        assert best - got <= grid_error + 1e-9
