"""Sound conclusive verdicts: the exact shortest-path method, the distance-aware grid
tolerance, and the horizon as the end of the flight (issue 10, reachability side).

Expected answers are computed here from geometry (straight-line and corner-path lengths
with ``math.hypot``), not read from the product's outputs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from reach_helpers import diagonal, open_field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission, Region
from stl_preflight.reach.paths import shortest
from stl_preflight.reach.polygons import polygon
from stl_preflight.tools.feasibility import check_feasibility


def piece(formula: str, mission: Mission, settings: Settings, level: int = 0):  # type: ignore[no-untyped-def]
    report = check_feasibility(
        {"stl_formula": formula}, mission, level=level, settings=settings, pictures="none"
    )
    return report, report.subformulas[0]


def test_diagonal_norm_is_conclusively_infeasible_with_the_true_deadline(
    settings: Settings,
) -> None:
    # with the norm bound the corner (11, 11) is hypot(10, 10) = 14.14 m away: 14.0 s at 1.01 m/s
    report, p = piece("F[0,10] goal", diagonal("norm"), settings)
    assert report.verdict == "infeasible" and p.conclusive and p.method == "shortest-path"
    distance = math.hypot(10.0, 10.0)
    assert p.value_at_start == pytest.approx(distance - 1.01 * 10, abs=1e-3)
    (d,) = [r for r in p.reasons if r.kind == "deadline"]
    earliest = math.ceil(distance / 1.01)  # 15: 14 s cover only 14.14 m
    assert d.earliest_step == earliest and d.feasible_by_step == earliest and not d.lower_bound
    assert report.subformulas[0].reasons[-1].earliest_step == 15


@pytest.mark.parametrize("exact", [True, False])
def test_diagonal_per_axis_is_never_conclusively_infeasible(
    settings: Settings, exact: bool
) -> None:
    # per axis the vehicle flies 10 m in x and 10 m in y at once: 10 s suffice (boundary
    # case: 9.9 s at 1.01 m/s). The grid (the only method for per-axis bounds) must not
    # call it infeasible; before the distance-aware tolerance it did, with margin -0.47.
    s = settings.replace(reach_exact=exact, reach_spacing_m=0.1)
    report, p = piece("F[0,10] goal", diagonal("per_axis"), s)
    assert p.verdict in ("feasible", "marginal")
    assert report.verdict != "infeasible" and report.infeasible_ids == []


def test_diagonal_norm_on_the_grid_alone_is_infeasible_too(grid_settings: Settings) -> None:
    # the true value is max(11 - x, 11 - y) at the best point of the disc: 2.86 m, far
    # above the grid tolerance, so the grid's infeasible verdict stands without the method
    _, p = piece("F[0,10] goal", diagonal("norm"), grid_settings)
    assert (p.verdict, p.method) == ("infeasible", "2d-grid")
    assert p.value_at_start is not None and p.tolerance is not None
    true = 11.0 - (1.0 + 10.1 / math.sqrt(2))
    assert p.value_at_start - true <= p.tolerance  # the error stays inside the band


def test_shortest_path_around_a_wall_matches_the_corner_path() -> None:
    # wall [4,6]x[-1,8] in a 10 x 10 field, start (1, 1), target [8,9]x[1,2]: over the top
    # corners (4, 8) and (6, 8), then down to the target's nearest point (8, 2)
    box = (0.0, 10.0, 0.0, 10.0)
    dom = polygon([], box)
    wall = polygon([(-1, 0, -4), (1, 0, 6), (0, -1, 1), (0, 1, 8)], (-1.0, 11.0, -1.0, 11.0))
    target = polygon([(-1, 0, -8), (1, 0, 9), (0, -1, -1), (0, 1, 2)], box)
    assert dom is not None and wall is not None and target is not None
    got = shortest(np.array([1.0, 1.0]), dom, [wall], [target])
    expect = math.hypot(3, 7) + 2 + math.hypot(2, 6)
    assert got == pytest.approx(expect, rel=1e-9)
    # without the wall: straight to (8, 1)
    assert shortest(np.array([1.0, 1.0]), dom, [], [target]) == pytest.approx(7.0)


def test_exact_verdicts_bracket_the_corner_path(settings: Settings) -> None:
    wall = Region(name="wall", box=(4, 6, 0, 8), role="obstacle")
    goal = Region(name="goal", box=(8, 9, 1, 2), role="goal")
    m = open_field(regions=(wall,), start=(1.0, 1.0), horizon=40).model_copy(
        update={"regions": (goal, wall)}
    )
    length = math.hypot(3, 7) + 2 + math.hypot(2, 6)  # 15.94 m at 1 m/s
    k = math.ceil(length)
    _, late = piece(f"F[0,{k}] goal", m, settings)
    _, early = piece(f"F[0,{k - 1}] goal", m, settings)
    assert (late.verdict, late.method) == ("feasible", "shortest-path")
    assert (early.verdict, early.method) == ("infeasible", "shortest-path") and early.conclusive
    assert [r.regions for r in early.reasons if r.kind == "blocked_by"] == [["wall"]]
    (d,) = [r for r in early.reasons if r.kind == "deadline"]
    assert d.earliest_step == k and not d.lower_bound


def test_until_with_obstacle_left_side_follows_the_lane(settings: Settings) -> None:
    # (!o) U goal: o = [3,8]x[2,10] must be avoided until the goal (x >= 8, y in [4, 6]):
    # down to (3, 2), across to (8, 2), up to (8, 4)
    spec = {
        "stl_formula": "(!o) U[0,20] tgt",
        "atomic_predicates": {"o": "x > 3 & x < 8 & y > 2", "tgt": "x >= 8 & y >= 4 & y <= 6"},
    }
    report = check_feasibility(spec, open_field(), level=0, settings=settings, pictures="none")
    p = report.subformulas[0]
    assert (p.verdict, p.method) == ("feasible", "shortest-path")
    length = math.hypot(1, 3) + 5 + 2
    assert p.value_at_start == pytest.approx(length - 20, abs=2e-2)


def test_nested_school_bus_spec_runs_past_the_horizon(settings: Settings) -> None:
    # "g1, then g2, then g3" written as nested F[0,60]: g3 lies behind the school zone, which
    # is closed until step 60, so within the flight (60 steps) g3 cannot be reached after g2
    spec = {"stl_formula": "F[0,60](g1 & F[0,60](g2 & F[0,60] g3))"}
    report, p = piece(spec["stl_formula"], "school-bus", settings)  # type: ignore[arg-type]
    assert report.verdict == "infeasible" and p.verdict == "infeasible" and p.conclusive
    (late,) = [r for r in p.reasons if r.kind == "past_horizon"]
    assert late.horizon_step == 60 and late.steps_past_horizon == 120
    assert "F[0,60] g3" in late.message and "120 steps past" in late.message
    assert "60" in p.sentence


def test_window_wholly_past_the_horizon(settings: Settings) -> None:
    report, p = piece("F[70,80] g1", "school-bus", settings)  # type: ignore[arg-type]
    assert report.verdict == "infeasible"
    assert (p.verdict, p.method, p.conclusive) == ("infeasible", "horizon", True)
    (late,) = [r for r in p.reasons if r.kind == "past_horizon"]
    assert late.steps_past_horizon == 20 and "10 steps after" in late.message
    # G over a window past the flight holds vacuously
    _, g = piece("G[70,80] o1", "school-bus", settings)  # type: ignore[arg-type]
    assert g.verdict == "feasible"


def test_window_cut_at_the_horizon(settings: Settings) -> None:
    # the goal is 4 m away; F[0,30] with a 3-step flight is F[0,3]: infeasible
    m = open_field(horizon=3)
    report, p = piece("F[0,30] goal", m, settings)
    assert report.verdict == "infeasible" and p.conclusive
    assert any(r.kind == "past_horizon" for r in p.reasons)
    assert piece("F[0,30] goal", open_field(horizon=4), settings)[1].verdict != "infeasible"


def test_proven_feasible_pieces_are_conclusive_necessary_ones_are_not(settings: Settings) -> None:
    _, witness = piece("G[0,20] (x <= 5)", open_field(), settings)
    assert (witness.verdict, witness.method, witness.conclusive) == ("feasible", "witness", True)
    _, reach = piece("F[0,8] goal", open_field(), settings)
    assert (reach.verdict, reach.method, reach.conclusive) == ("feasible", "shortest-path", True)
    di = open_field(model="double_integrator", accel=0.5)
    _, abstract = piece("F[0,8] goal", di, settings)
    assert abstract.verdict == "feasible" and abstract.necessary_only and not abstract.conclusive


def test_norm_control_set_is_the_horizontal_disc() -> None:
    from stl_preflight.reach.dynamics import HorizontalBall

    # the optimal control along a direction: the disc's point (3, 4)/5, vz at its bound
    u = np.asarray(HorizontalBall(np.float32(2.0), 3).extreme_point(np.array([3.0, 4.0, -1.0])))
    assert u == pytest.approx([1.2, 1.6, -2.0])
    u2 = np.asarray(HorizontalBall(np.float32(1.0), 2).extreme_point(np.array([1.0, 1.0])))
    assert u2 == pytest.approx([math.sqrt(0.5), math.sqrt(0.5)], rel=1e-6)


def test_start_faster_than_the_norm_bound_is_refused(settings: Settings) -> None:
    from stl_preflight.errors import MissionError

    di = open_field(model="double_integrator", accel=0.5)
    with pytest.raises(MissionError) as err:
        check_feasibility({"stl_formula": "F[0,8] goal"}, di, start={"vx": 0.8, "vy": 0.8},
                          settings=settings, pictures="none")  # fmt: skip
    assert "sqrt(vx^2 + vy^2)" in str(err.value) and err.value.fix is not None
