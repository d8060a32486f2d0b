"""The shortest collision-free polyline among axis-aligned boxes (a guide for :mod:`.guide`).

Shortest paths among polygonal obstacles bend only at obstacle vertices (Lozano-Pérez &
Wesley 1979), so Dijkstra over the visibility graph of the start and the box corners,
closed by a last leg from a vertex to the nearest point of a target box, gives the exact
shortest path from the start to the targets in ``workspace \\ ∪ int(box)``. A segment is
blocked when it meets a box's open interior (Liang–Barsky clipping against the box
shrunk by :data:`TOUCH`: a segment along a face, or through a corner, is free). Corners
outside the workspace or inside another box are not vertices of the free space.

The graph search is :func:`stl_preflight.mission.visibility.shortest_tree`, shared with
``reach/paths.py`` (exact reach verdicts over convex polygons); what is box-specific here
is the segment test, the corners and the last leg to a target box.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.geometry import Bounds
from stl_preflight.mission.visibility import shortest_tree

Box = Bounds  # xmin, xmax, ymin, ymax
Array = NDArray[np.float64]

#: a segment must enter a box this deep to count as crossing it (rounding at faces)
TOUCH = 1e-9


def crosses(p: Array, q: Array, box: Box) -> bool:
    """Whether the segment ``p→q`` meets the open interior of ``box`` (Liang–Barsky)."""
    x0, x1, y0, y1 = box[0] + TOUCH, box[1] - TOUCH, box[2] + TOUCH, box[3] - TOUCH
    if x0 >= x1 or y0 >= y1:
        return False
    d = q - p
    t_in, t_out = 0.0, 1.0
    for delta, lo, hi, start in ((d[0], x0, x1, p[0]), (d[1], y0, y1, p[1])):
        if abs(delta) < 1e-15:
            if not lo < start < hi:
                return False
            continue
        a, b = (lo - start) / delta, (hi - start) / delta
        t_in, t_out = max(t_in, min(a, b)), min(t_out, max(a, b))
        if t_in >= t_out:
            return False
    return True


def _inside(p: Array, box: Box) -> bool:
    return bool(box[0] + TOUCH < p[0] < box[1] - TOUCH and box[2] + TOUCH < p[1] < box[3] - TOUCH)


def _free(p: Array, q: Array, boxes: Sequence[Box]) -> bool:
    return not any(crosses(p, q, b) for b in boxes)


def shortest_polyline(
    start: tuple[float, float],
    boxes: Sequence[Box],
    targets: Sequence[Box],
    workspace: Box,
) -> list[tuple[float, float]] | None:
    """The shortest polyline from ``start`` to ``∪ targets`` avoiding every box's interior
    inside ``workspace`` (see the module docstring), or ``None`` when there is none (the
    start inside a box, no target, every target cut off)."""
    s = np.array(start, dtype=float)
    if any(_inside(s, b) for b in boxes):
        return None
    nodes = [s]
    for b in boxes:
        for c in ((b[0], b[2]), (b[0], b[3]), (b[1], b[2]), (b[1], b[3])):
            v = np.array(c, dtype=float)
            in_ws = workspace[0] <= v[0] <= workspace[1] and workspace[2] <= v[1] <= workspace[3]
            if in_ws and not any(_inside(v, o) for o in boxes):
                nodes.append(v)
    dist, prev = shortest_tree(np.array(nodes), lambda u, w: _free(nodes[u], nodes[w], boxes))
    best, end, last = math.inf, None, -1
    for t in targets:
        for u, du in enumerate(dist):
            if not math.isfinite(du):
                continue
            near = np.clip(nodes[u], [t[0], t[2]], [t[1], t[3]])
            total = du + float(np.hypot(*(near - nodes[u])))
            if total < best and _free(nodes[u], near, boxes):
                best, end, last = total, near, u
    if end is None:
        return None
    chain = [end]
    while last != -1:
        chain.append(nodes[last])
        last = int(prev[last])
    out = [(float(p[0]), float(p[1])) for p in reversed(chain)]
    return [p for i, p in enumerate(out) if i == 0 or p != out[i - 1]]
