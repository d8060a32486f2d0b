"""``bench/stepping_stones.py``'s stone route, against closed-form gaps.

The route (stones adjacent when a sample can step from one to the other with robustness
``ρ``: Chebyshev gap ``+ 2ρ <= max_speed · time_step_s``) decides which stones the
benchmark's oracle row keeps, so it is checked here on stones whose gaps are set by hand.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
from _support.scenarios import _mission
from stepping_stones import _formula, _route


def _row(gaps: list[float]):
    """Unit stones along x, ``gaps[k]`` between stone ``k+1`` and ``k+2``; start in s1."""
    regions, x = [], 0.5
    for k in range(len(gaps) + 1):
        regions.append((f"s{k + 1}", (x, x + 1.0, 4.0, 5.0), "area"))
        if k < len(gaps):
            x += 1.0 + gaps[k]
    return _mission("row", regions, (1.0, 4.5), 15)


def test_route_steps_over_gaps_up_to_one_step_less_twice_the_robustness() -> None:
    m = _row([0.3, 0.5])  # max_speed 1 m/s, 1 s steps: one step covers 1 m per axis
    assert _route(m, 0.2, 3) == [1, 2, 3]  # 0.5 + 2·0.2 = 0.9 <= 1
    assert _route(m, 0.25, 3) == [1, 2, 3]  # 0.5 + 0.5 = 1.0: just within
    with pytest.raises(SystemExit, match="no stone route to s3"):
        _route(m, 0.3, 3)  # 0.5 + 0.6 = 1.1 > 1


def test_route_takes_the_fewest_hops_and_a_start_deep_enough_in_its_stone() -> None:
    # s1 → s2 → s4 and s1 → s4 both step over 0.1 m gaps (Chebyshev); s3 is 1.2 m from s1
    regions = [
        ("s1", (0.5, 1.5, 4.0, 5.0), "area"),
        ("s2", (1.6, 2.6, 4.0, 5.0), "area"),
        ("s3", (2.7, 3.7, 4.0, 5.0), "area"),
        ("s4", (1.6, 2.6, 5.1, 6.1), "area"),
    ]
    m = _mission("fork", regions, (1.0, 4.5), 15)
    assert _route(m, 0.1, 4) == [1, 4]
    assert _route(m, 0.1, 3) == [1, 2, 3]
    # the start (1.0, 4.5) is 0.5 from s1's sides: deeper than that it is in no stone
    with pytest.raises(SystemExit, match="no stone route to s4"):
        _route(m, 0.51, 4)


def test_formula_names_every_kept_stone_and_the_goal() -> None:
    assert _formula([1, 5, 4, 10], 10, 15) == "G[0,15](s1 | s5 | s4 | s10) & F[0,15](s10)"
