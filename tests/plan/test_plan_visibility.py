"""plan/visibility.py: the exact shortest polyline among boxes (the guide's 2-D path).

Oracles, independent of the module's code: closed-form lengths (no obstacle; one wall
with the detour over its corners; a walled-off target), and on random layouts a brute
force: every obstacle corner plus a dense set of points on the target's boundary as
nodes, visibility by the separating-axis test (not Liang–Barsky clipping), all-pairs
shortest paths by Floyd–Warshall (not Dijkstra). The brute force is a valid path, so its
length bounds the optimum from above; ours must be a valid path no longer than it.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from stl_preflight.plan.visibility import Box, shortest_polyline

WS: Box = (0.0, 12.0, 0.0, 12.0)
EPS = 1e-9


def _length(line: list[tuple[float, float]]) -> float:
    return float(sum(math.dist(a, b) for a, b in itertools.pairwise(line)))


def _blocked(p: np.ndarray, q: np.ndarray, box: Box) -> bool:
    """Separating-axis test: the segment meets the open box unless the x or y extents are
    disjoint (touching counts as disjoint) or all four corners lie on one closed side of
    the segment's line."""
    if max(p[0], q[0]) <= box[0] + EPS or min(p[0], q[0]) >= box[1] - EPS:
        return False
    if max(p[1], q[1]) <= box[2] + EPS or min(p[1], q[1]) >= box[3] - EPS:
        return False
    d = q - p
    n = math.hypot(*d)
    if n < 1e-15:  # a point: blocked when strictly inside
        return True
    side = [(d[0] * (cy - p[1]) - d[1] * (cx - p[0])) / n for cx in box[:2] for cy in box[2:]]
    return not (min(side) >= -EPS or max(side) <= EPS)


def _brute(start: tuple[float, float], boxes: list[Box], target: Box, per_edge: int = 40) -> float:
    def inside(v: np.ndarray) -> bool:
        return any(b[0] + EPS < v[0] < b[1] - EPS and b[2] + EPS < v[1] < b[3] - EPS for b in boxes)

    nodes = [np.array(start)]
    for b in boxes:
        for c in ((b[0], b[2]), (b[0], b[3]), (b[1], b[2]), (b[1], b[3])):
            v = np.array(c)
            if WS[0] <= v[0] <= WS[1] and WS[2] <= v[1] <= WS[3] and not inside(v):
                nodes.append(v)
    n_graph = len(nodes)
    s = np.linspace(0.0, 1.0, per_edge + 1)
    x0, x1, y0, y1 = target
    for t in s:
        for v in (
            (x0 + t * (x1 - x0), y0),
            (x0 + t * (x1 - x0), y1),
            (x0, y0 + t * (y1 - y0)),
            (x1, y0 + t * (y1 - y0)),
        ):
            nodes.append(np.array(v))
    n = len(nodes)
    d = np.full((n, n), np.inf)
    for i in range(n):
        d[i, i] = 0.0
        for j in range(i + 1, n):
            if not any(_blocked(nodes[i], nodes[j], b) for b in boxes):
                d[i, j] = d[j, i] = math.dist(nodes[i], nodes[j])
    for k in range(n):
        d = np.minimum(d, d[:, k : k + 1] + d[k : k + 1, :])
    return float(d[0, n_graph:].min())


def _valid(line: list[tuple[float, float]], start, boxes: list[Box], target: Box) -> None:
    assert line[0] == pytest.approx(start)
    end = line[-1]
    assert target[0] - EPS <= end[0] <= target[1] + EPS
    assert target[2] - EPS <= end[1] <= target[3] + EPS
    for a, b in itertools.pairwise(line):
        for box in boxes:
            assert not _blocked(np.array(a), np.array(b), box), (a, b, box)


def test_no_obstacle_is_the_straight_line_to_the_nearest_point() -> None:
    line = shortest_polyline((0.0, 0.0), [], [(3.0, 4.0, 4.0, 5.0)], WS)
    assert line == [(0.0, 0.0), (3.0, 4.0)]
    assert _length(line) == pytest.approx(5.0)


def test_a_wall_is_passed_over_its_corners() -> None:
    wall: Box = (4.0, 6.0, 2.0, 8.0)
    target: Box = (10.0, 11.0, 4.5, 5.5)
    line = shortest_polyline((1.0, 5.0), [wall], [target], WS)
    assert line is not None
    # over (4, 8), (6, 8) or the mirror image under: same length by symmetry
    expected = math.hypot(3, 3) + 2 + math.hypot(4, 2.5)
    assert _length(line) == pytest.approx(expected)
    assert len(line) == 4 and line[1][0] == 4.0 and line[2][0] == 6.0
    _valid(line, (1.0, 5.0), [wall], target)


def test_a_path_along_a_face_is_free() -> None:
    box: Box = (2.0, 4.0, 0.0, 3.0)  # the straight line y=3 runs along its top face
    line = shortest_polyline((0.0, 3.0), [box], [(8.0, 9.0, 3.0, 4.0)], WS)
    assert line == [(0.0, 3.0), (8.0, 3.0)]


def test_no_path_gives_none() -> None:
    ring = [(4.0, 9.0, 4.0, 5.0), (4.0, 9.0, 8.0, 9.0), (4.0, 5.0, 4.0, 9.0), (8.0, 9.0, 4.0, 9.0)]
    assert shortest_polyline((1.0, 1.0), ring, [(6.0, 7.0, 6.0, 7.0)], WS) is None
    assert shortest_polyline((4.5, 6.0), ring, [(0.0, 1.0, 0.0, 1.0)], WS) is None  # inside
    assert shortest_polyline((1.0, 1.0), [], [], WS) is None


def test_start_in_the_target_is_a_single_point() -> None:
    assert shortest_polyline((1.5, 1.5), [], [(1.0, 2.0, 1.0, 2.0)], WS) == [(1.5, 1.5)]


def test_the_nearer_of_two_targets_is_chosen() -> None:
    line = shortest_polyline((5.0, 5.0), [], [(9.0, 10.0, 5.0, 6.0), (1.0, 2.0, 5.0, 6.0)], WS)
    assert line == [(5.0, 5.0), (2.0, 5.0)]  # 3 away, not 4


@pytest.mark.parametrize("seed", range(6))
def test_random_layouts_match_the_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    boxes: list[Box] = []
    while len(boxes) < 5:
        x, y = rng.uniform(1, 9, size=2)
        w, h = rng.uniform(0.5, 3.0, size=2)
        b = (float(x), float(x + w), float(y), float(y + h))
        if not (b[0] < 1.5 < b[1] and b[2] < 1.5 < b[3]):  # keep the start free
            boxes.append(b)
    target: Box = (10.0, 11.0, 10.0, 11.0)
    line = shortest_polyline((1.5, 1.5), boxes, [target], WS)
    brute = _brute((1.5, 1.5), boxes, target)
    if line is None:
        assert math.isinf(brute)
        return
    _valid(line, (1.5, 1.5), boxes, target)
    # a valid path (>= the optimum) no longer than the brute force's upper bound on it
    assert _length(line) <= brute + 1e-9
    assert _length(line) >= brute - 0.05  # the brute force's target points are 0.025 apart
