"""PNG pictures of plans: the mission map with one or more planned trajectories."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.model import Mission

_COLOURS = ("#d62728", "#1f77b4", "#2ca02c", "#9467bd")


@dataclass(frozen=True)
class Track:
    """A trajectory to draw: positions at every planning step, and the mission-step samples."""

    label: str
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    every: int = 1  # samples per mission step (markers at mission steps)


def render_plan_png(mission: Mission, tracks: Sequence[Track], path: Path, title: str) -> Path:
    """Draw ``tracks`` over the map of ``mission`` and write the PNG to ``path``."""
    from stl_preflight.mission.draw import new_map_figure

    fig, ax = new_map_figure(mission, title=title)
    map_legend = ax.get_legend()
    if map_legend is not None:  # keep the map's role legend when adding the tracks'
        ax.add_artist(map_legend)
    for i, tr in enumerate(tracks):
        colour = _COLOURS[i % len(_COLOURS)]
        style = "-" if i == 0 else "--"
        ax.plot(tr.x, tr.y, style, color=colour, linewidth=2.0, label=tr.label, zorder=10)
        ax.plot(tr.x[:: tr.every], tr.y[:: tr.every], "o", color=colour, markersize=3, zorder=11)
        ax.plot(tr.x[-1:], tr.y[-1:], "s", color=colour, markersize=7, zorder=12)
    if tracks:
        ax.legend(loc="upper right", fontsize=9, framealpha=0.85)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png")
    return path
