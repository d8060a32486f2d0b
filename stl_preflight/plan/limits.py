"""Norm speed and acceleration bounds as an inscribed regular polygon (linear rows).

``speed_limit: norm`` means ``sqrt(vx² + vy²) <= v_max`` (the horizontal speed; a 3-D
vehicle's ``vz`` keeps its own box). The disc is not polyhedral, so the planner uses the
regular :data:`SIDES`-gon *inscribed* in it: its facets have normals
``n_i = (cos θ_i, sin θ_i)``, ``θ_i = 2πi/SIDES``, at distance ``R = v_max cos(π/SIDES)``
from the origin, and its vertices lie on the circle of radius ``v_max``. Every point of
the polygon is in the disc (conservative: a plan never exceeds the bound), and in the
worst direction (a facet's normal) the planner can use only ``R`` (``0.981 v_max`` for 16
sides). Opposite facets share a row: ``−R <= n_i·v <= R`` for ``i < SIDES/2``.

Where the bound applies (the set is convex, so vertices of the path's velocity suffice):

* single integrator: the input ``u_k`` is the velocity of segment ``k``;
* double integrator: the velocity ``v_k`` at every sample (``v(t)`` is linear between
  samples, so it stays in the polygon), and the acceleration ``a_k`` of every step.

``per_axis`` keeps the per-axis box of the column bounds (a diagonal at ``√2 v_max``).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from stl_preflight.mission.model import Vehicle
from stl_preflight.plan.dynamics import LinearModel
from stl_preflight.plan.model import ModelBuilder

IntArray = NDArray[np.int64]

SIDES = 16


def polygon_rows(mb: ModelBuilder, xy: IntArray, bound: float, inscribed: bool = True) -> None:
    """``−R <= n_i·(c_x, c_y) <= R`` for each row ``(c_x, c_y)`` of the column pairs ``xy``.

    ``inscribed=False``: the circumscribed polygon (``R = bound``, it contains the disc),
    for a relaxation that proves infeasibility.
    """
    k = xy.shape[0]
    if k == 0:
        return
    half = SIDES // 2
    theta = 2.0 * math.pi * np.arange(half) / SIDES
    radius = bound * math.cos(math.pi / SIDES) if inscribed else bound
    n_rows = k * half
    row = np.tile(np.arange(n_rows), 2)
    col = np.concatenate([np.repeat(xy[:, 0], half), np.repeat(xy[:, 1], half)])
    val = np.concatenate([np.tile(np.cos(theta), k), np.tile(np.sin(theta), k)])
    mb.add_rows(n_rows, row, col, val, -radius, radius)


def note(what: str, bound: float, unit: str) -> str:
    """The result note that says how conservative the polygon is."""
    inner = bound * math.cos(math.pi / SIDES)
    return (
        f"{what} bounded by a {SIDES}-gon inscribed in the {bound:g} {unit} disc, "
        f"{inner:.3g} {unit} in the worst direction"
    )


def norm_rows(
    mb: ModelBuilder,
    vehicle: Vehicle,
    dyn: LinearModel,
    x: IntArray,
    u: IntArray,
    inscribed: bool = True,
) -> list[str]:
    """Post the polygon rows that ``vehicle``'s ``norm`` limits ask for; returns the notes.

    ``x[j]``, ``u[j]``: the state and input columns of step ``j``. The start's velocity
    (``x[0]``, fixed) is left alone: it is given, not planned. ``inscribed=False``: the
    circumscribed polygons of a relaxation (no notes: it plans nothing to fly).
    """
    notes: list[str] = []
    names, inputs = dyn.state_names, dyn.input_names
    if vehicle.speed_limit == "norm":
        if "vx" in names:
            xy = x[1:][:, [names.index("vx"), names.index("vy")]]
        else:
            xy = u[:, [inputs.index("vx"), inputs.index("vy")]]
        polygon_rows(mb, xy, float(vehicle.max_speed), inscribed)
        notes.append(note("speed", float(vehicle.max_speed), "m/s"))
    if vehicle.accel_limit == "norm" and "ax" in inputs:
        axy = u[:, [inputs.index("ax"), inputs.index("ay")]]
        polygon_rows(mb, axy, float(vehicle.accel), inscribed)
        notes.append(note("acceleration", float(vehicle.accel), "m/s²"))
    return notes if inscribed else []
