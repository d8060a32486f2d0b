"""Pictures of tubes: the set of starts from which a piece can be satisfied, over the map.

The zero sublevel set ``{x : h(0, x) < 0}`` of the piece's value function at ``t = 0``
is filled (for the 4-D grid: the x-y slice at the start velocity, by multilinear
interpolation in the velocity axes), its boundary drawn, with the start, the target's
outline and the blocking regions highlighted (``mission.draw.draw_map``). PNG, Agg.
``reach_set`` gives the same sets as coordinates (``mission.contours``) for the map view.

``draw_pieces`` is the report's picture loop: the pieces a call asks for, each from the
tube its check computed, or (a check decided without a tube: witness, exact method) from
a grid check made for the picture. A piece with no tube to draw (``¬(p U q)`` has no tube
the solver supports) is logged and skipped: pictures never change a verdict.
"""

from __future__ import annotations

import hashlib
import logging
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np

from stl_preflight.mission import contours
from stl_preflight.mission.model import Mission
from stl_preflight.reach.check import Outcome, grid_check, pick_model
from stl_preflight.reach.explain import nnf_target
from stl_preflight.reach.grids import GridSpec
from stl_preflight.reach.report import ReachSet, SubformulaResult
from stl_preflight.reach.tubes import Unsupported, nnf
from stl_preflight.stl.decompose import Decomposition

if TYPE_CHECKING:
    from stl_preflight.reach.run import FeasibilityRun

Pictures = Literal["infeasible", "all", "none"] | Sequence[str]
"""Which pieces get a picture: the infeasible ones, all, none, or these IDs."""

_log = logging.getLogger(__name__)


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


def reach_set(
    grid: GridSpec,
    values: np.ndarray,
    start: dict[str, float],
    *,
    method: str,
    target: np.ndarray | None = None,
) -> ReachSet:
    """The picture's sets as polygons: ``{h(0, x) < 0}`` on the x-y slice, its edge, the target's."""
    xs, ys = grid.coordinate_vectors()[:2]
    plane = xy_slice(grid, values, start)
    out = ReachSet(method=method)
    if (plane < 0).any():
        out.inside = contours.filled(xs, ys, plane, float(plane.min()) - 1.0, 0.0)
        out.boundary = contours.lines(xs, ys, plane, 0.0)
    if target is not None:
        tplane = xy_slice(grid, target, start)
        if (tplane < 0).any():
            out.target = contours.lines(xs, ys, tplane, 0.0)
    return out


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


def _slug(text: str) -> str:
    return hashlib.sha1(text.encode()).hexdigest()[:10]


def draw_pieces(
    run: FeasibilityRun,
    dec: Decomposition,
    results: Sequence[SubformulaResult],
    outcomes: Mapping[str, Outcome],
    which: Pictures,
    path_for: Callable[[str], Path],
) -> tuple[list[SubformulaResult], list[str]]:
    """Draw the pieces ``which`` asks for (module docstring): the results with their
    ``picture`` set (new objects; ``results`` is not changed) and the paths drawn.
    ``path_for(stem)`` gives the file of a picture."""
    if which == "none":
        return list(results), []
    drawn: list[SubformulaResult] = []
    paths: list[str] = []
    for sub, r in zip(dec.subformulas, results, strict=True):
        wanted = (
            which == "all"
            or (which == "infeasible" and r.verdict == "infeasible")
            or (not isinstance(which, str) and sub.id in which)
        )
        out = outcomes[sub.id]
        if not wanted:
            if out.values is not None and out.ctx is not None:  # the map view's data
                r = r.model_copy(
                    update={
                        "reach_set": reach_set(
                            out.ctx.grid, out.values, run.x0, method=out.ctx.method
                        )
                    }
                )
            drawn.append(r)
            continue
        if out.values is None or out.ctx is None:
            try:
                g = nnf(sub.formula)
                out = grid_check(g, run.env, run.context(pick_model(g, run.env)))
            except (ValueError, TypeError, Unsupported) as exc:
                _log.info("no picture of %s (%s): %s", sub.id, sub.text, exc)
                wanted = False
        if not wanted or out.values is None or out.ctx is None:
            drawn.append(r)
            continue
        blocked = [n for reason in r.reasons if reason.kind == "blocked_by" for n in reason.regions]
        tgt = nnf_target(sub.formula)
        target = None if tgt is None else out.ctx.surface(tgt.target)
        name = f"{run.mission.name}-{_slug(sub.text)}-{out.ctx.method}"
        path = render_tube(
            path_for(name), run.mission, out.ctx.grid, out.values, run.x0,
            title=f"{sub.id}: {sub.text} — {r.verdict}", target=target, highlight=blocked,
        )  # fmt: skip
        shape = reach_set(out.ctx.grid, out.values, run.x0, method=out.ctx.method, target=target)
        drawn.append(r.model_copy(update={"picture": str(path), "reach_set": shape}))
        paths.append(str(path))
    return drawn, paths
