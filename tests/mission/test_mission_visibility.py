"""The visibility-graph Dijkstra shared by the exact reach verdicts and the planner's guide."""

from __future__ import annotations

import math

import numpy as np

from stl_preflight.mission.visibility import shortest_tree


def test_a_blocked_diagonal_goes_round_the_corner() -> None:
    # unit square, start (0, 0); the diagonal to (1, 1) is blocked: 1 + 1 via (1, 0) or (0, 1)
    nodes = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    blocked = {(0, 3), (3, 0)}
    asked: list[tuple[int, int]] = []

    def free(u: int, w: int) -> bool:
        asked.append((u, w))
        return (u, w) not in blocked

    dist, prev = shortest_tree(nodes, free)
    assert dist.tolist() == [0.0, 1.0, 1.0, 2.0]
    assert prev[0] == -1 and prev[1] == 0 and prev[2] == 0 and prev[3] in (1, 2)
    assert (3, 3) not in asked and len(asked) < 16  # only edges that would shorten a distance


def test_an_unreachable_node_has_no_distance_and_no_predecessor() -> None:
    nodes = np.array([[0.0, 0.0], [3.0, 4.0], [6.0, 8.0]])
    dist, prev = shortest_tree(nodes, lambda u, w: {u, w} != {0, 2} and {u, w} != {1, 2})
    assert dist[1] == 5.0 and math.isinf(dist[2]) and prev[2] == -1


def test_no_nodes() -> None:
    dist, prev = shortest_tree(np.zeros((0, 2)), lambda u, w: True)
    assert len(dist) == len(prev) == 0
