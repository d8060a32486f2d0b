"""PNG pictures of plans: the mission map with one or more planned trajectories.

A plan is drawn as the continuous curve the vehicle flies between its samples (the
zero-order-hold path), with markers at the mission steps: a chord between two samples
would hide exactly the corner cuts and overshoots the monitor checks for.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.model import Mission
from stl_preflight.plan.problem import PlanProblem

_COLOURS = ("#d62728", "#1f77b4", "#2ca02c", "#9467bd")


CURVE_POINTS_PER_SEGMENT = 24
"""Points per planning segment when the continuous path is drawn."""


@dataclass(frozen=True)
class Track:
    """A trajectory to draw: positions at every planning step, and the mission-step samples.

    ``curve``: the continuous path between the samples (the zero-order-hold curve the
    vehicle flies, :func:`stl_preflight.plan.planner.plan_path`); drawn instead of the
    chords when given (:meth:`of_plan` fills it).
    """

    label: str
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    every: int = 1  # samples per mission step (markers at mission steps)
    curve: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None

    @classmethod
    def of_plan(
        cls, label: str, problem: PlanProblem, x: NDArray[np.float64], mission: Mission
    ) -> Track:
        """The track of a solved plan, with its continuous curve."""
        from stl_preflight.plan.planner import plan_path

        s = problem.states(x)
        _, sig = plan_path(problem, x, mission).dense(CURVE_POINTS_PER_SEGMENT)
        return cls(label, s[:, 0], s[:, 1], problem.substeps, (sig["x"], sig["y"]))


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
        cx, cy = tr.curve if tr.curve is not None else (tr.x, tr.y)
        ax.plot(cx, cy, style, color=colour, linewidth=2.0, label=tr.label, zorder=10)
        ax.plot(tr.x[:: tr.every], tr.y[:: tr.every], "o", color=colour, markersize=3, zorder=11)
        ax.plot(tr.x[-1:], tr.y[-1:], "s", color=colour, markersize=7, zorder=12)
    if tracks:
        ax.legend(loc="upper right", fontsize=9, framealpha=0.85)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png")
    return path
