"""Pictures of tubes: the set of starts from which a piece can be satisfied, over the map.

The zero sublevel set ``{x : h(0, x) < 0}`` of the piece's value function at ``t = 0``
is filled (for the 4-D grid: the x-y slice at the start velocity, by multilinear
interpolation in the velocity axes), its boundary drawn, with the start, the target's
outline and the blocking regions highlighted (``mission.draw.draw_map``). PNG, Agg.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from stl_preflight.mission.model import Mission
from stl_preflight.reach.grids import GridSpec


def xy_slice(grid: GridSpec, values: np.ndarray, start: dict[str, float]) -> np.ndarray:
    """The x-y plane of ``values``: itself for 2-D grids, interpolated at the start's other coordinates."""
    out = values
    for axis in range(grid.ndim - 1, 1, -1):
        coords = grid.coordinate_vectors()[axis]
        v = float(np.clip(start.get(grid.names[axis], 0.0), coords[0], coords[-1]))
        i = min(int(np.searchsorted(coords, v, side="right")) - 1, len(coords) - 2)
        w = (v - coords[i]) / (coords[i + 1] - coords[i])
        out = (1 - w) * np.take(out, i, axis=axis) + w * np.take(out, i + 1, axis=axis)
    return np.asarray(out)


def render_tube(
    path: Path,
    mission: Mission,
    grid: GridSpec,
    values: np.ndarray,
    start: dict[str, float],
    *,
    title: str,
    target: np.ndarray | None = None,
    highlight: Sequence[str] = (),
) -> Path:
    from stl_preflight.mission.draw import new_map_figure

    fig, ax = new_map_figure(mission, title=title, step=0, highlight=highlight)
    xs, ys = grid.coordinate_vectors()[:2]
    plane = xy_slice(grid, values, start)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    if (plane < 0).any():
        ax.contourf(X, Y, plane, levels=[-1e9, 0.0], colors=["#2b8cbe"], alpha=0.25, zorder=5)
        ax.contour(X, Y, plane, levels=[0.0], colors=["#08589e"], linewidths=1.5, zorder=6)
    if target is not None:
        tplane = xy_slice(grid, target, start)
        if (tplane < 0).any():
            ax.contour(
                X,
                Y,
                tplane,
                levels=[0.0],
                colors=["#31a354"],
                linewidths=2.0,
                linestyles="--",
                zorder=7,
            )
    ax.plot(
        [start["x"]],
        [start["y"]],
        marker="*",
        markersize=16,
        color="#d7301f",
        zorder=8,
        label="start",
    )
    ax.text(
        0.0, 1.008,
        "blue: starts from which this piece can be satisfied (t = 0); green dashed: target"
        + (f"; outlined: blocking {', '.join(highlight)}" if highlight else ""),
        transform=ax.transAxes, fontsize=8,
    )  # fmt: skip
    ax.set_title(ax.get_title(), fontsize=12, pad=16)  # room for the caption under the title
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    return path
