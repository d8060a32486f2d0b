"""Progress: per piece and per solve chunk, strictly increasing (MCP's rule)."""

from __future__ import annotations

import itertools

import pytest
from reach_helpers import open_field

from stl_preflight.config import Settings
from stl_preflight.reach import progress as reach_progress
from stl_preflight.reach.progress import CheckProgress
from stl_preflight.tools.feasibility import check_feasibility


def test_one_long_solve_reports_increasing_progress_per_chunk(
    grid_settings: Settings, monkeypatch: pytest.MonkeyPatch
) -> None:
    settings = grid_settings  # a grid solve reports chunks
    monkeypatch.setattr(reach_progress, "MIN_INTERVAL_S", 0.0)  # every chunk, no thinning
    seen: list[tuple[float, float | None, str]] = []
    report = check_feasibility(
        {"stl_formula": "F[0,20] goal"}, open_field(), level=0, pictures="none",
        settings=settings.replace(reach_spacing_m=0.1), progress=lambda p, t, m: seen.append((p, t, m)),
    )  # fmt: skip
    assert report.verdict == "pieces_feasible"
    values = [p for p, _, _ in seen]
    assert all(b > a for a, b in itertools.pairwise(values)), values
    # the single piece owns [0, 1): the tube's chunks move inside it, with the solver clock
    inside = [(p, m) for p, _, m in seen if 0.0 < p < 1.0]
    assert len(inside) >= 5
    assert all(m.startswith("s1: ") for _, m in inside)
    assert any(" t=" in m for _, m in inside)
    assert seen[-1][0] == seen[-1][1] == 2.0 and "verdict" in seen[-1][2]


def test_several_solves_of_one_piece_stay_inside_its_unit() -> None:
    seen: list[float] = []
    tracker = CheckProgress(lambda p, t, m: seen.append(p), pieces=2, min_interval_s=0.0)
    tracker.piece(0, "s1", "checking s1")
    for _ in range(4):  # the tube, two "what blocks it" re-solves, the deadline
        for done in (0.0, 1.0, 2.0, 3.0):
            tracker.chunk(done, 3.0, "chunk")
    tracker.piece(1, "s2", "checking s2")
    tracker.chunk(0.0, 5.0, "start")
    tracker.chunk(5.0, 5.0, "done")
    tracker.piece(2, "re-check", "re-checks")
    tracker.piece(2, "joint", "joint check")  # a second stage in the last unit still moves
    tracker.finish("verdict")
    assert all(b > a for a, b in itertools.pairwise(seen))
    first = [p for p in seen if 0.0 < p < 1.0]
    assert len(first) >= 8 and max(first) < 1.0
    assert seen[-1] == 3.0 and 2.0 < seen[-2] < 3.0
