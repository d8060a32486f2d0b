"""Time-windowed obstacles: a wall that is active only early in the mission."""

from __future__ import annotations

from reach_helpers import open_field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Region
from stl_preflight.tools.feasibility import check_feasibility

EARLY_WALL = Region(name="wall", box=(3, 5, 0, 10), role="obstacle", active=((0, 10),))


def _report(formula: str, settings: Settings):  # type: ignore[no-untyped-def]
    return check_feasibility({"stl_formula": formula}, open_field(regions=(EARLY_WALL,)), level=0,
                             settings=settings, pictures="none")  # fmt: skip


def test_wall_active_early_blocks_an_early_deadline(settings: Settings) -> None:
    report = _report("F[0,9] goal", settings)
    assert report.verdict == "infeasible"
    piece = report.subformulas[0]
    kinds = {r.kind: r for r in piece.reasons}
    assert kinds["blocked_by"].regions == ["wall"]
    # the wall opens after step 10; from the wall's edge the goal is 3 m further: the true
    # earliest deadline is 13. earliest_step is a proven lower bound (every earlier deadline
    # is shown infeasible), feasible_by_step a deadline shown feasible: they bracket 13
    d = kinds["deadline"]
    assert d.earliest_step is not None and d.feasible_by_step is not None
    assert 11 <= d.earliest_step <= 13 <= d.feasible_by_step <= 15
    assert d.lower_bound == (d.earliest_step != d.feasible_by_step)


def test_wall_inactive_later_lets_a_late_deadline_through(settings: Settings) -> None:
    assert _report("F[0,20] goal", settings).verdict == "pieces_feasible"


def test_window_that_misses_the_wall(settings: Settings) -> None:
    # an invariant that only starts once the wall is gone is decided by a witness
    report = _report("G[12,20] !wall", settings)
    assert report.subformulas[0].method == "witness"
    assert report.verdict == "pieces_feasible"
