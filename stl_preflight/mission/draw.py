"""Pictures of a mission map (matplotlib, Agg; no pyplot global state).

``draw_map(ax, mission)`` draws onto any Axes, so other pictures (a tube, a plan) can be
layered on top; ``render_mission_png(mission, path)`` writes a labelled PNG.

Styles by role: obstacles dark red, hatched (an obstacle that is inactive at ``step`` —
or never active, like ``active: []`` — is drawn faint and dashed and labelled
"(inactive)"; one with time windows is labelled with them when no step is given);
goals green; areas light blue; zones orange; the start box grey; the start state a black
star. Predicate regions (e.g. the half plane ``x > 0``) are shaded from a grid and
outlined by their zero level set. ``highlight`` names get a thick amber outline.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Polygon, Rectangle
from matplotlib.ticker import MultipleLocator

from stl_preflight.mission.geometry import grid_over, margin, region_bounds, region_formula
from stl_preflight.mission.model import Mission, Region

__all__ = ["draw_map", "new_map_figure", "render_mission_png", "step_label"]

_STYLE: dict[str, dict[str, Any]] = {
    "obstacle": {
        "facecolor": "#8b1a1a",
        "edgecolor": "#4a0d0d",
        "alpha": 0.8,
        "hatch": "//",
        "zorder": 5,
    },
    "goal": {
        "facecolor": "#2ca25f",
        "edgecolor": "#006d2c",
        "alpha": 0.7,
        "hatch": None,
        "zorder": 4,
    },
    "zone": {
        "facecolor": "#fdbf6f",
        "edgecolor": "#e66101",
        "alpha": 0.6,
        "hatch": "..",
        "zorder": 3,
    },
    "start": {
        "facecolor": "#bdbdbd",
        "edgecolor": "#525252",
        "alpha": 0.7,
        "hatch": None,
        "zorder": 3,
    },
    "area": {
        "facecolor": "#a6cee3",
        "edgecolor": "#1f78b4",
        "alpha": 0.35,
        "hatch": None,
        "zorder": 1,
    },
}
_PREDICATE_COLOURS = ("#e5e0f2", "#fde8d4", "#e0f0e0", "#f2e0ea")
_HIGHLIGHT = "#ffb000"


def step_label(mission: Mission, step: int) -> str:
    """``step 12 (t = 360 s, 08:36)`` — the clock part only when the mission has one."""
    seconds = step * mission.time_step_s
    text = f"step {step} (t = {seconds:g} s"
    clock = mission.clock_at(step)
    if clock is not None:
        text += f", {clock}"
    return text + ")"


def _activity(mission: Mission, region: Region, step: int | None) -> tuple[bool, str]:
    """(drawn as active?, label suffix) for an obstacle."""
    windows = mission.active_windows(region)
    if windows is None:
        return True, ""
    horizon = mission.horizon_steps
    relevant = [(max(a, 0), min(b, horizon)) for a, b in windows if b >= 0 and a <= horizon]
    if step is not None:
        return (True, "") if mission.is_active(region, step) else (False, " (inactive)")
    if not relevant:
        return False, " (inactive)"
    if region.active_clock is not None:
        spans = ", ".join(f"{a}-{b}" for a, b in region.active_clock)
    else:
        spans = "steps " + ", ".join(f"{a}-{b}" for a, b in relevant)
    return True, f"\n(active {spans})"


def _configure_axes(ax: Axes, mission: Mission) -> None:
    ws = mission.workspace
    ax.set_xlim(*ws.x)
    ax.set_ylim(*ws.y)
    ax.set_aspect("equal")
    span = max(ws.x[1] - ws.x[0], ws.y[1] - ws.y[0])
    if span <= 12:
        major, minor = 1.0, None
    elif span <= 30:
        major, minor = 2.0, 1.0
    elif span <= 120:
        major, minor = 10.0, 5.0
    else:
        major, minor = None, None
    for axis in (ax.xaxis, ax.yaxis):
        if major is not None:
            axis.set_major_locator(MultipleLocator(major))
        if minor is not None:
            axis.set_minor_locator(MultipleLocator(minor))
    ax.grid(True, which="major", color="#d9d9d9", linewidth=0.6, zorder=0)
    if minor is not None:
        ax.grid(True, which="minor", color="#efefef", linewidth=0.4, zorder=0)
    ax.set_axisbelow(True)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.add_patch(
        Rectangle(
            (ws.x[0], ws.y[0]),
            ws.x[1] - ws.x[0],
            ws.y[1] - ws.y[0],
            fill=False,
            edgecolor="black",
            linewidth=2.0,
            zorder=6,
        )
    )


@dataclass(frozen=True)
class _Spot:
    x: float
    y: float
    ha: str
    va: str
    rotation: float = 0.0


def _text_extent(mission: Mission, text: str, fontsize: float) -> tuple[float, float]:
    """Rough size (width, height) of a label in metres on the default 800 px picture."""
    ws = mission.workspace
    lines = text.split("\n")
    per_char = (ws.x[1] - ws.x[0]) / 640.0 * 0.62 * fontsize * 100 / 72
    per_line = (ws.y[1] - ws.y[0]) / 600.0 * 1.25 * fontsize * 100 / 72
    return max(len(line) for line in lines) * per_char, len(lines) * per_line


def _overlaps(
    box: tuple[float, float, float, float], others: list[tuple[float, float, float, float]]
) -> bool:
    return any(box[0] < o[1] and o[0] < box[1] and box[2] < o[3] and o[2] < box[3] for o in others)


def _label_at(mission: Mission, region: Region, text: str, fontsize: float) -> _Spot | None:
    """Where to write a region's name: the centre of small shapes (turned upright in tall,
    narrow ones); for areas, the first corner or edge spot clear of other shapes."""
    ws = mission.workspace
    bounds = region_bounds(region, ws, state_vars=mission.state_vars)
    if bounds is None:
        return None
    x0, x1, y0, y1 = bounds
    width, height = _text_extent(mission, text, fontsize)
    if region.role == "area":
        pad_x, pad_y = 0.012 * (ws.x[1] - ws.x[0]), 0.012 * (ws.y[1] - ws.y[0])
        others = [
            b
            for r in mission.regions
            if r.name != region.name and r.role != "area"
            for b in [region_bounds(r, ws, state_vars=mission.state_vars)]
            if b is not None
        ]
        xm = (x0 + x1) / 2
        candidates = [
            (x0 + pad_x, y1 - pad_y, "left", "top"),
            (xm, y1 - pad_y, "center", "top"),
            (x1 - pad_x, y1 - pad_y, "right", "top"),
            (x0 + pad_x, y0 + pad_y, "left", "bottom"),
            (xm, y0 + pad_y, "center", "bottom"),
            (x1 - pad_x, y0 + pad_y, "right", "bottom"),
        ]
        for x, y, ha, va in candidates:
            left = {"left": x, "center": x - width / 2, "right": x - width}[ha]
            bottom = y - height if va == "top" else y
            if not _overlaps((left, left + width, bottom, bottom + height), others):
                return _Spot(x, y, ha, va)
        return _Spot(*candidates[0])
    if region.polygon is not None:
        pts = np.asarray(region.polygon, dtype=float)
        return _Spot(float(pts[:, 0].mean()), float(pts[:, 1].mean()), "center", "center")
    if region.role == "start":
        pad = 0.01 * (ws.y[1] - ws.y[0])
        if y1 + pad + height <= ws.y[1]:
            return _Spot((x0 + x1) / 2, y1 + pad, "center", "bottom")
    upright = width > (x1 - x0) and height < (y1 - y0) and (y1 - y0) > 1.5 * (x1 - x0)
    return _Spot((x0 + x1) / 2, (y0 + y1) / 2, "center", "center", 90.0 if upright else 0.0)


def _draw_predicate(
    ax: Axes,
    mission: Mission,
    region: Region,
    colour: str,
    style: dict[str, Any],
    lw: float,
    edge: str,
) -> None:
    grid = grid_over(mission.workspace, tuple(mission.state_vars))
    values = margin(region_formula(region, mission.state_vars), grid)
    if values.ndim == 3:
        values = values.max(axis=0)
    xs, ys = grid.axes[0], grid.axes[1]
    inside = (values >= 0).astype(float)
    if inside.any():
        ax.contourf(
            xs,
            ys,
            inside,
            levels=[0.5, 1.5],
            colors=[colour],
            alpha=0.9,
            zorder=style["zorder"] - 0.2,
        )
    if values.min() < 0 < values.max():
        ax.contour(
            xs, ys, values, levels=[0.0], colors=[edge], linewidths=lw, zorder=style["zorder"] + 0.5
        )


def draw_map(
    ax: Axes,
    mission: Mission,
    *,
    step: int | None = None,
    highlight: Iterable[str] = (),
    labels: bool = True,
) -> Axes:
    """Draw the workspace, its regions by role, and the start onto ``ax``.

    ``step``: show obstacles as they are at that step (inactive ones faint and dashed).
    ``highlight``: region names to outline (e.g. the regions that block a piece).
    """
    marked = set(highlight)
    _configure_axes(ax, mission)
    predicate_index = 0
    order = {"area": 0, "zone": 1, "start": 2, "goal": 3, "obstacle": 4}
    for region in sorted(mission.regions, key=lambda r: order.get(r.role, 0)):
        style = dict(_STYLE.get(region.role, _STYLE["area"]))
        suffix = ""
        linestyle = "-"
        if region.role == "obstacle":
            active, suffix = _activity(mission, region, step)
            if not active:
                style.update(alpha=0.18, hatch="//", zorder=2)
                linestyle = "--"
        lw = 3.0 if region.name in marked else 1.2
        edge = _HIGHLIGHT if region.name in marked else style["edgecolor"]
        common = {
            "facecolor": style["facecolor"],
            "edgecolor": edge,
            "alpha": style["alpha"],
            "hatch": style["hatch"],
            "linewidth": lw,
            "linestyle": linestyle,
            "zorder": style["zorder"] + (0.5 if region.name in marked else 0),
        }
        if region.box is not None:
            x0, x1, y0, y1 = region.box[:4]
            ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, **common))
            if region.name in marked or linestyle == "--":  # an outline that alpha does not fade
                ax.add_patch(
                    Rectangle(
                        (x0, y0),
                        x1 - x0,
                        y1 - y0,
                        fill=False,
                        edgecolor=edge,
                        linewidth=lw,
                        linestyle=linestyle,
                        zorder=common["zorder"],
                    )
                )
        elif region.polygon is not None:
            ax.add_patch(Polygon(np.asarray(region.polygon, dtype=float), closed=True, **common))
        else:
            colour = _PREDICATE_COLOURS[predicate_index % len(_PREDICATE_COLOURS)]
            predicate_index += 1
            _draw_predicate(
                ax,
                mission,
                region,
                colour if region.role == "area" else style["facecolor"],
                style,
                lw,
                edge,
            )
        if labels:
            text = region.name + suffix
            if region.predicate is not None:
                text += f"\n({region.predicate})"
            fontsize = 10.0 if region.role == "area" else 9.0
            spot = _label_at(mission, region, text, fontsize)
            if spot is not None:
                ax.text(
                    spot.x,
                    spot.y,
                    text,
                    ha=spot.ha,
                    va=spot.va,
                    rotation=spot.rotation,
                    fontsize=fontsize,
                    fontweight="bold" if region.role in ("goal", "obstacle") else "normal",
                    fontstyle="italic" if region.role == "area" else "normal",
                    color="white" if region.role == "obstacle" and linestyle == "-" else "black",
                    zorder=8,
                    clip_on=True,
                )
    start = mission.start
    ax.plot(
        [start.x],
        [start.y],
        marker="*",
        markersize=14,
        color="black",
        markeredgecolor="white",
        zorder=9,
        linestyle="none",
    )
    in_start_box = any(
        r.role == "start"
        and r.box is not None
        and r.box[0] <= start.x <= r.box[1]
        and r.box[2] <= start.y <= r.box[3]
        for r in mission.regions
    )
    if labels and not in_start_box:
        ax.annotate(
            "start state",
            (start.x, start.y),
            xytext=(6, -12),
            textcoords="offset points",
            fontsize=8,
            zorder=9,
            clip_on=True,
        )
    return ax


def _legend(ax: Axes, mission: Mission) -> None:
    roles = [
        r
        for r in ("obstacle", "goal", "area", "zone", "start")
        if any(x.role == r for x in mission.regions)
    ]
    handles = [
        Patch(
            facecolor=_STYLE[r]["facecolor"],
            edgecolor=_STYLE[r]["edgecolor"],
            alpha=_STYLE[r]["alpha"],
            hatch=_STYLE[r]["hatch"],
            label=r,
        )
        for r in roles
    ]
    if any(r.role == "obstacle" and not _activity(mission, r, None)[0] for r in mission.regions):
        handles.append(
            Patch(
                facecolor=_STYLE["obstacle"]["facecolor"],
                alpha=0.18,
                hatch="//",
                linestyle="--",
                edgecolor="#4a0d0d",
                label="inactive obstacle",
            )
        )
    if handles:
        ax.legend(
            handles=handles,
            loc="upper center",
            bbox_to_anchor=(0.5, -0.09),
            ncol=min(len(handles), 6),
            fontsize=8,
            frameon=False,
        )


def new_map_figure(
    mission: Mission,
    *,
    title: str | None = None,
    step: int | None = None,
    highlight: Iterable[str] = (),
    size_px: tuple[int, int] = (800, 800),
    dpi: int = 100,
) -> tuple[Figure, Axes]:
    """A fresh Agg ``Figure`` with the map drawn (and a legend); callers may add layers."""
    fig = Figure(figsize=(size_px[0] / dpi, size_px[1] / dpi), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0.1, 0.16, 0.85, 0.76))
    draw_map(ax, mission, step=step, highlight=highlight)
    _legend(ax, mission)
    heading = title if title is not None else mission.name
    if step is not None:
        heading += f" — {step_label(mission, step)}"
    ax.set_title(heading, fontsize=12)
    return fig, ax


def render_mission_png(
    mission: Mission,
    path: str | Path,
    title: str | None = None,
    *,
    step: int | None = None,
    highlight: Iterable[str] = (),
    size_px: tuple[int, int] = (800, 800),
    dpi: int = 100,
) -> Path:
    """Write the labelled map of ``mission`` to ``path`` (PNG, ``size_px`` pixels)."""
    fig, _ = new_map_figure(
        mission, title=title, step=step, highlight=highlight, size_px=size_px, dpi=dpi
    )
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, format="png", dpi=dpi)
    return out
