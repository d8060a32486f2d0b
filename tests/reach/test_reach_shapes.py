"""Each shape against an analytic answer on a small single-integrator grid.

Field 10 x 10 m, speed 1 m/s per axis, start (2, 5); the goal box [6,7]x[4,6] is 4 m
away in the L-infinity metric of the box-bounded single integrator, so
``F[0,T] goal`` is feasible iff ``4 <= T`` (marginal close to equality).
"""

from __future__ import annotations

import pytest
from reach_helpers import open_field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Region
from stl_preflight.tools.feasibility import check_feasibility


def verdict_of(formula: str, settings: Settings, **kw: object) -> tuple[str, str]:
    report = check_feasibility({"stl_formula": formula}, kw.pop("mission", open_field()), level=0,
                               settings=settings, pictures="none", **kw)  # type: ignore[arg-type]  # fmt: skip
    (piece,) = report.subformulas
    return piece.verdict, piece.method


@pytest.mark.parametrize(
    ("deadline", "expected"), [(2, "infeasible"), (8, "feasible"), (4, "marginal")]
)
def test_reach_box_at_distance(
    settings: Settings, grid_settings: Settings, deadline: int, expected: str
) -> None:
    assert verdict_of(f"F[0,{deadline}] goal", grid_settings) == (expected, "2d-grid")
    # the exact shortest path (4 m, straight) agrees; at equality it is marginal (then the grid)
    method = "2d-grid" if expected == "marginal" else "shortest-path"
    assert verdict_of(f"F[0,{deadline}] goal", settings) == (expected, method)


def test_reach_window_start_is_honoured(settings: Settings) -> None:
    # F[10,12] goal: plenty of time; the vehicle waits in the goal (single integrator)
    assert verdict_of("F[10,12] goal", settings)[0] == "feasible"
    # a goal far away, window late enough
    assert verdict_of("F[9,10] (x >= 9.5 & y >= 9.5)", settings)[0] == "feasible"


def test_invariance(settings: Settings) -> None:
    # staying in a box that contains the start: witness, no grid
    assert verdict_of("G[0,20] (x <= 5)", settings) == ("feasible", "witness")
    # start already outside: infeasible at step 0
    assert verdict_of("G[0,20] (x >= 5)", settings) == ("infeasible", "state")
    # G[a,b] later: must get into x >= 5 by step 6 (3 m away): feasible; by step 1: not
    assert verdict_of("G[6,20] (x >= 5)", settings)[0] == "feasible"
    assert verdict_of("G[1,20] (x >= 5.5)", settings)[0] == "infeasible"


def test_until_reach_avoid(settings: Settings) -> None:
    # stay in the lane y in [4, 6] until the goal: a straight run of 4 m
    assert verdict_of("(y >= 4 & y <= 6) U[0,8] goal", settings)[0] == "feasible"
    # the lane is too narrow in time
    assert verdict_of("(y >= 4 & y <= 6) U[0,2] goal", settings)[0] == "infeasible"
    # a lane that does not lead to the goal: y in [8, 10] and the goal lies at y <= 6
    assert verdict_of("(y >= 3) U[0,8] (x >= 9 & y <= 1)", settings)[0] == "infeasible"


def test_nested_reach_and_stay(settings: Settings) -> None:
    # reach the goal and stay in it for 5 steps: 4 m away, window [0, 8]
    assert verdict_of("F[0,8] G[0,5] goal", settings)[0] == "feasible"
    # ... within 2 steps: impossible
    assert verdict_of("F[0,2] G[0,5] goal", settings)[0] == "infeasible"


def test_boolean_of_tubes(settings: Settings) -> None:
    # either goal: one is 4 m away (feasible), the other far
    assert verdict_of("F[0,6] goal | F[0,6] (x >= 9.5 & y >= 9.5)", settings)[0] == "feasible"
    assert verdict_of("F[0,2] goal | F[0,2] (x >= 9.5 & y >= 9.5)", settings)[0] == "infeasible"


def test_obstacle_wall_blocks_and_is_named(settings: Settings) -> None:
    wall = Region(name="wall", box=(3, 5, 0, 10), role="obstacle")  # 2 m thick
    mission = open_field(regions=(wall,))
    report = check_feasibility(
        {"stl_formula": "F[0,20] goal"}, mission, level=0, settings=settings, pictures="none"
    )
    assert report.verdict == "infeasible"
    piece = report.subformulas[0]
    assert piece.conclusive
    blocked = [r for r in piece.reasons if r.kind == "blocked_by"]
    assert blocked and blocked[0].regions == ["wall"]
    assert "wall" in piece.sentence


def test_deadline_reason(settings: Settings) -> None:
    report = check_feasibility(
        {"stl_formula": "F[0,2] goal"}, open_field(), level=0, settings=settings, pictures="none"
    )
    (piece,) = report.subformulas
    (deadline,) = [r for r in piece.reasons if r.kind == "deadline"]
    assert deadline.earliest_step is not None and 3 <= deadline.earliest_step <= 5


def test_until_deadline_reason(settings: Settings) -> None:
    # stay in the lane y in [4, 6] until the goal: 4 m away, so a deadline of 2 is too soon
    report = check_feasibility({"stl_formula": "(y >= 4 & y <= 6) U[0,2] goal"}, open_field(),
                               level=0, settings=settings, pictures="none")  # fmt: skip
    (piece,) = report.subformulas
    assert piece.verdict == "infeasible"
    (deadline,) = [r for r in piece.reasons if r.kind == "deadline"]
    assert deadline.earliest_step is not None and 3 <= deadline.earliest_step <= 5
    assert "while keeping" in deadline.message and "while keeping" in piece.sentence


def test_until_deadline_follows_the_lane(settings: Settings) -> None:
    # a U-shaped lane (x <= 3, y <= 2, x >= 8): the target x >= 8 is 6 s away in a straight
    # line (F), but along the lane 3 s down to (3, 2), 5 s across, 2 s up: 10 s (U); the
    # suggested deadline is the first one the check accepts (a step past marginal)
    lane = "(y <= 2 | x >= 8 | x <= 3)"
    goal = "(x >= 8 & y >= 4 & y <= 6)"
    f = check_feasibility({"stl_formula": f"F[0,2] {goal}"}, open_field(), level=0,
                          settings=settings, pictures="none").subformulas[0]  # fmt: skip
    u = check_feasibility({"stl_formula": f"{lane} U[0,2] {goal}"}, open_field(), level=0,
                          settings=settings, pictures="none").subformulas[0]  # fmt: skip
    (fd,) = [r for r in f.reasons if r.kind == "deadline"]
    (ud,) = [r for r in u.reasons if r.kind == "deadline"]
    assert fd.earliest_step is not None and 6 <= fd.earliest_step <= 7
    assert ud.earliest_step is not None and 10 <= ud.earliest_step <= 12


def test_until_whose_lane_misses_the_target_is_never_feasible(settings: Settings) -> None:
    report = check_feasibility({"stl_formula": "(y >= 3) U[0,8] (x >= 9 & y <= 1)"}, open_field(),
                               level=0, settings=settings, pictures="none")  # fmt: skip
    (deadline,) = [r for r in report.subformulas[0].reasons if r.kind == "deadline"]
    assert deadline.earliest_step is None and deadline.never_within_steps is not None


def test_until_from_outside_the_lane_says_the_start_violates_it(settings: Settings) -> None:
    report = check_feasibility({"stl_formula": "(y >= 6) U[0,20] goal"}, open_field(), level=0,
                               settings=settings, pictures="none")  # fmt: skip
    piece = report.subformulas[0]
    assert piece.verdict == "infeasible"
    assert [r.kind for r in piece.reasons] == ["start_violates"]
