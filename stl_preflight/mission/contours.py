"""Level sets of a function sampled on an x-y grid, as polygons and polylines (data, not pixels).

The same marching-squares computation matplotlib draws the PNGs with (``contourpy``, which
``ax.contour``/``ax.contourf`` call), returned as coordinates so that a view can draw them
as vector paths: the map view (``stl_preflight.apps``) outlines a tube's zero sublevel set
and shades predicate regions with them.

``z`` is indexed ``[ix, iy]`` (``np.meshgrid(xs, ys, indexing="ij")``, the reach grids'
convention). Coordinates are rounded to ``DECIMALS`` places (a millimetre on maps in
metres): the JSON stays small and no precision that the grid has is lost.
"""

from __future__ import annotations

from itertools import pairwise
from typing import cast

import contourpy
import numpy as np
from numpy.typing import ArrayLike

DECIMALS = 3

Ring = list[tuple[float, float]]


def _points(arr: np.ndarray) -> Ring:
    return [(round(float(x), DECIMALS), round(float(y), DECIMALS)) for x, y in arr]


def _generator(xs: ArrayLike, ys: ArrayLike, z: ArrayLike) -> contourpy.ContourGenerator:
    zz = np.asarray(z, dtype=np.float64)
    x, y = np.asarray(xs, dtype=np.float64), np.asarray(ys, dtype=np.float64)
    if zz.shape != (x.size, y.size):
        raise ValueError(f"z has shape {zz.shape}, the grid ({x.size}, {y.size})")
    return contourpy.contour_generator(x, y, zz.T, fill_type="OuterOffset", line_type="Separate")


def filled(xs: ArrayLike, ys: ArrayLike, z: ArrayLike, lower: float, upper: float) -> list[Ring]:
    """The rings (outer boundaries and holes, closed) of ``{lower < z <= upper}``.

    Filled as one path with the even-odd rule they are the set: the polygons of a filled
    contour do not overlap, and each hole lies inside its outer ring.
    """
    # FillType.OuterOffset: per polygon its points and the offsets of its rings
    points, offsets = cast(
        tuple[list[np.ndarray], list[np.ndarray]], _generator(xs, ys, z).filled(lower, upper)
    )
    rings: list[Ring] = []
    for pts, offs in zip(points, offsets, strict=True):
        for a, b in pairwise(offs):
            if b - a >= 3:
                rings.append(_points(pts[a:b]))
    return rings


def lines(xs: ArrayLike, ys: ArrayLike, z: ArrayLike, level: float = 0.0) -> list[Ring]:
    """The polylines of ``{z = level}`` (closed ones repeat their first point)."""
    found = cast(list[np.ndarray], _generator(xs, ys, z).lines(level))  # LineType.Separate
    return [_points(line) for line in found if len(line) >= 2]
