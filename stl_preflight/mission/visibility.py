"""Shortest paths over a visibility graph: Dijkstra from one node, with the tree.

Shortest paths among polygonal obstacles in the plane are polygonal chains that bend only
at obstacle vertices (Lozano-Pérez & Wesley 1979). Given the nodes (the start first, then
the obstacle vertices of the free space) and a test of whether the straight segment
between two nodes is free, Dijkstra over the complete graph of Euclidean edge lengths,
restricted to the free edges, gives every node's distance from the start along the free
space and its predecessor on one shortest chain. Callers close the chain with a last leg
to the target themselves (to a convex set's nearest point: ``reach/paths.py`` for exact
reach verdicts over convex polygons, ``plan/visibility.py`` for the planner's guide over
boxes), since what a target is differs between them.

``free(u, w)`` is asked only for an edge that would shorten ``w``'s distance, so a costly
segment test runs on a fraction of the ``n²`` pairs.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]


def shortest_tree(nodes: Array, free: Callable[[int, int], bool]) -> tuple[Array, IntArray]:
    """``(dist, prev)`` from ``nodes[0]``: ``dist[w]`` the length of the shortest chain of
    free segments to ``nodes[w]`` (``inf``: none), ``prev[w]`` its last node before ``w``
    (``-1`` for the start and for unreached nodes)."""
    n = len(nodes)
    dist = np.full(n, math.inf)
    prev = np.full(n, -1, dtype=np.int64)
    if n == 0:
        return dist, prev
    length = np.hypot(*(nodes[None, :, :] - nodes[:, None, :]).transpose(2, 0, 1))
    dist[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        du, u = heapq.heappop(heap)
        if du > dist[u]:
            continue
        for w in range(n):
            nd = du + length[u, w]
            if w != u and nd < dist[w] and free(u, w):
                dist[w], prev[w] = nd, u
                heapq.heappush(heap, (float(nd), w))
    return dist, prev
