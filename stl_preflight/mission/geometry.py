"""Regions as STL state formulas, their bounds, and set sizes on a grid.

* ``box [xmin, xmax, ymin, ymax]`` → ``x >= xmin ∧ x <= xmax ∧ y >= ymin ∧ y <= ymax``
  (6 numbers add ``z >= zmin ∧ z <= zmax``).
* convex ``polygon`` → one half-plane per edge. With the vertices counter-clockwise, the
  edge ``p → q`` (direction ``d = q − p``) keeps the interior on its left:
  ``n·(x, y) <= n·p`` with the outward unit normal ``n = (d_y, −d_x)/|d|``, so the
  predicate's robustness is the signed distance to the edge's line in metres.
  Axis-parallel edges print as ``x <= c`` / ``y >= c``. Non-convex polygons are refused.
* ``predicate`` text → :func:`stl_preflight.stl.parser.parse_state_predicate`.

Sets are estimated on a regular grid of cell centres over the workspace (200 × 200 in
2-D, 60³ in 3-D; velocities 0): a point belongs to a state formula's set when its
robustness is ``>= 0`` (closed sets). Temporal operators are read for a *stationary*
vehicle (``G φ``, ``F φ`` → ``φ``; ``φ U ψ`` → ``φ ∧ ψ``), which is what a set size means
for decomposition's level-2 choice.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache, partial

import numpy as np
from numpy.typing import NDArray

from stl_preflight.errors import MissionError
from stl_preflight.mission.model import Mission, Region, Workspace
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Expr,
    Formula,
    Not,
    Num,
    Or,
    Predicate,
    Ref,
    Until,
    Var,
    conj,
    expr_vars,
    linear_form,
    walk,
)

Bounds = tuple[float, float, float, float]
"""``(xmin, xmax, ymin, ymax)`` in metres."""

GRID_2D = 200
GRID_3D = 60

POSITION_VARS = frozenset({"x", "y", "z"})
"""The position state variables: a formula over these only is shown truly by a grid with
velocities 0."""

__all__ = [
    "POSITION_VARS",
    "Bounds",
    "Grid",
    "box_area",
    "box_bounds",
    "expanded",
    "formula_box",
    "grid_for",
    "grid_over",
    "grown",
    "margin",
    "mask",
    "position_only",
    "region_bounds",
    "region_formula",
    "region_formulas",
    "set_size",
    "set_size_fn",
    "stationary",
    "xy_box",
]

# --------------------------------------------------------------------------- region → formula


def _bound(var: str, op: str, value: float) -> Predicate:
    return Predicate(Var(var), op, Num(float(value)))  # type: ignore[arg-type]


def _box_formula(region: Region, state_vars: Sequence[str]) -> Formula:
    box = region.box or ()
    axes = ("x", "y", "z")[: len(box) // 2]
    if "z" in axes and "z" not in state_vars:
        raise MissionError(
            f"region {region.name!r} has a 3-D box {list(box)} but the vehicle's state is "
            f"({', '.join(state_vars)})",
            fix="give the box as [xmin, xmax, ymin, ymax], or use a 3-D vehicle model",
            code="mission_invalid",
        )
    parts: list[Formula] = []
    for i, axis in enumerate(axes):
        parts.append(_bound(axis, ">=", box[2 * i]))
        parts.append(_bound(axis, "<=", box[2 * i + 1]))
    return And(tuple(parts))


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_vertices(region: Region) -> list[tuple[float, float]]:
    """The polygon's vertices counter-clockwise, duplicates and collinear points removed.

    Raises ``MissionError`` for a degenerate (zero-area) or non-convex polygon.
    """
    pts = [(float(x), float(y)) for x, y in region.polygon or ()]
    scale = max((abs(c) for p in pts for c in p), default=1.0) or 1.0
    eps = 1e-12 * scale * scale
    dedup = [p for i, p in enumerate(pts) if p != pts[i - 1]] if len(pts) > 1 else pts
    area2 = sum(
        p[0] * q[1] - q[0] * p[1] for p, q in zip(dedup, dedup[1:] + dedup[:1], strict=True)
    )
    collinear = (
        all(abs(_cross(dedup[0], dedup[1], r)) <= eps for r in dedup[2:])
        if len(dedup) > 2
        else True
    )
    if collinear:
        raise MissionError(
            f"region {region.name!r}: polygon {[list(p) for p in pts]} has zero area",
            fix="give at least three vertices that are not on one line",
            code="mission_invalid",
        )
    if abs(area2) <= eps:
        raise MissionError(
            f"region {region.name!r}: polygon {[list(p) for p in pts]} crosses itself",
            fix="list the vertices in order around the boundary; split a non-convex shape "
            "into convex polygons",
            code="mission_invalid",
        )
    if area2 < 0:
        dedup.reverse()
    # drop collinear vertices
    changed = True
    while changed and len(dedup) > 3:
        changed = False
        for i in range(len(dedup)):
            if abs(_cross(dedup[i - 1], dedup[i], dedup[(i + 1) % len(dedup)])) <= eps:
                del dedup[i]
                changed = True
                break
    n = len(dedup)
    turns = [_cross(dedup[i - 1], dedup[i], dedup[(i + 1) % n]) for i in range(n)]
    # counter-clockwise: every turn is a left turn, and the boundary winds exactly once
    winding = sum(
        math.atan2(
            _cross(dedup[i - 1], dedup[i], dedup[(i + 1) % n]),
            (dedup[i][0] - dedup[i - 1][0]) * (dedup[(i + 1) % n][0] - dedup[i][0])
            + (dedup[i][1] - dedup[i - 1][1]) * (dedup[(i + 1) % n][1] - dedup[i][1]),
        )
        for i in range(n)
    )
    if any(t < -eps for t in turns) or abs(winding - 2 * math.pi) > 1e-6:
        raise MissionError(
            f"region {region.name!r}: polygon {[list(p) for p in pts]} is not convex",
            fix="split it into convex polygons (one region each) and combine them in the "
            "spec with |, or use boxes",
            code="mission_invalid",
        )
    return dedup


def _clean(value: float) -> float:
    rounded = round(value, 12)
    return 0.0 if rounded == 0 else rounded


def _half_plane(p: tuple[float, float], q: tuple[float, float]) -> Predicate:
    dx, dy = q[0] - p[0], q[1] - p[1]
    if dx == 0.0:
        return _bound("x", "<=" if dy > 0 else ">=", p[0])
    if dy == 0.0:
        return _bound("y", ">=" if dx > 0 else "<=", p[1])
    length = math.hypot(dx, dy)
    a, b = _clean(dy / length), _clean(-dx / length)
    c = _clean(a * p[0] + b * p[1])
    lhs: Expr = BinOp("+", BinOp("*", Num(a), Var("x")), BinOp("*", Num(b), Var("y")))
    return Predicate(lhs, "<=", Num(c))


def _polygon_formula(region: Region) -> Formula:
    verts = convex_vertices(region)
    return And(tuple(_half_plane(verts[i], verts[(i + 1) % len(verts)]) for i in range(len(verts))))


def region_formula(region: Region, state_vars: Sequence[str] = ("x", "y", "vx", "vy")) -> Formula:
    """The state formula of ``region`` (the body a ``Ref(region.name, ·)`` stands for)."""
    if region.box is not None:
        return _box_formula(region, state_vars)
    if region.polygon is not None:
        return _polygon_formula(region)
    if region.predicate is None:  # the model validator guarantees one shape; kept for typing
        raise MissionError(
            f"region {region.name!r} has no shape", fix="give box, polygon or predicate"
        )
    from stl_preflight.errors import SpecError, excerpt
    from stl_preflight.stl.parser import parse_state_predicate

    try:
        return parse_state_predicate(region.predicate, tuple(state_vars))
    except SpecError as exc:
        raise MissionError(
            f"region {region.name!r}: predicate {excerpt(region.predicate)} does not parse: {exc.message}",
            fix=exc.fix or "write a comparison over the state variables, e.g. 'x > 0'",
            code="mission_invalid",
        ) from exc


def region_formulas(mission: Mission) -> dict[str, Formula]:
    """``{region name: state formula}`` for every region of the mission."""
    return {r.name: region_formula(r, mission.state_vars) for r in mission.regions}


# --------------------------------------------------------------------------- boxes


def formula_box(f: Formula) -> dict[str, tuple[float, float]] | None:
    """Exact per-variable bounds if ``f`` is a conjunction of single-variable linear
    comparisons (``x >= 1 ∧ 2*y <= 6 ∧ x == 3`` …), else None.

    ``{"x": (lo, hi), ...}`` with ``±inf`` for a missing side; ``lo > hi`` means the
    conjunction is empty. Strict and non-strict comparisons give the same bounds.
    """
    out: dict[str, tuple[float, float]] = {}
    stack: list[Formula] = [f]
    while stack:
        g = stack.pop()
        if isinstance(g, Ref):
            stack.append(g.body)
        elif isinstance(g, And):
            stack.extend(g.args)
        elif isinstance(g, BoolConst):
            if not g.value:
                return {"x": (math.inf, -math.inf)}
        elif isinstance(g, Predicate):
            form = linear_form(BinOp("-", g.lhs, g.rhs))
            if form is None or len(form[0]) != 1:
                return None
            ((var, coef),) = form[0].items()
            value = -form[1] / coef  # lhs - rhs = coef*var + k  ⇒ var op' -k/coef
            op: str = g.op
            if coef < 0 and op != "==":
                op = {"<=": ">=", "<": ">", ">=": "<=", ">": "<"}[op]
            lo, hi = out.get(var, (-math.inf, math.inf))
            if op in ("<=", "<"):
                hi = min(hi, value)
            elif op in (">=", ">"):
                lo = max(lo, value)
            else:
                lo, hi = max(lo, value), min(hi, value)
            out[var] = (lo, hi)
        else:
            return None
    return out


def box_bounds(box: Mapping[str, tuple[float, float]]) -> Bounds:
    """The x-y part of a :func:`formula_box` result (``±inf`` where unbounded)."""
    x = box.get("x", (-math.inf, math.inf))
    y = box.get("y", (-math.inf, math.inf))
    return (x[0], x[1], y[0], y[1])


# --------------------------------------------------------------------------- grids


@dataclass(frozen=True, eq=False)
class Grid:
    """Cell centres over a workspace: ``axes[name]`` 1-D centres, ``cell`` the cell measure
    (m² in 2-D, m³ in 3-D); ``signals`` the flattened state (velocities 0) for evaluation."""

    names: tuple[str, ...]
    axes: tuple[NDArray[np.float64], ...]
    cell: float
    state_vars: tuple[str, ...]

    @property
    def shape(self) -> tuple[int, ...]:
        """Array shape of a mask: ``(ny, nx)`` in 2-D, ``(nz, ny, nx)`` in 3-D."""
        return tuple(len(a) for a in reversed(self.axes))

    @cached_property
    def signals(self) -> dict[str, NDArray[np.float64]]:
        mesh = np.meshgrid(*reversed(self.axes), indexing="ij")  # (.., y, x)
        named = dict(zip(reversed(self.names), mesh, strict=True))
        size = int(np.prod(self.shape))
        out = {}
        for var in self.state_vars:
            out[var] = named[var].ravel() if var in named else np.zeros(size)
        return out


@lru_cache(maxsize=32)
def grid_over(ws: Workspace, state_vars: tuple[str, ...], resolution: int | None = None) -> Grid:
    """The evaluation grid of a workspace (cached; ``resolution`` cells per axis)."""
    names = ("x", "y", "z") if ws.z is not None and "z" in state_vars else ("x", "y")
    n = resolution or (GRID_3D if len(names) == 3 else GRID_2D)
    axes: list[NDArray[np.float64]] = []
    cell = 1.0
    for name in names:
        lo, hi = getattr(ws, name)
        step = (hi - lo) / n
        axes.append(lo + step * (np.arange(n) + 0.5))
        cell *= step
    return Grid(names, tuple(axes), cell, state_vars)


def grid_for(mission: Mission, resolution: int | None = None) -> Grid:
    """The evaluation grid of a mission's workspace (``resolution`` cells per axis)."""
    return grid_over(mission.workspace, tuple(mission.state_vars), resolution)


def stationary(f: Formula) -> Formula:
    """``f`` read for a vehicle that never moves: temporal operators dropped
    (``G φ``, ``F φ`` → ``φ``; ``φ U ψ`` → ``φ ∧ ψ``); names kept."""
    if isinstance(f, (BoolConst, Predicate)):
        return f
    if isinstance(f, Ref):
        return Ref(f.name, stationary(f.body))
    if isinstance(f, Not):
        return Not(stationary(f.arg))
    if isinstance(f, And):
        return And(tuple(stationary(g) for g in f.args))
    if isinstance(f, Or):
        return Or(tuple(stationary(g) for g in f.args))
    if isinstance(f, (Always, Eventually)):
        return stationary(f.arg)
    if isinstance(f, Until):
        return conj([stationary(f.left), stationary(f.right)])
    raise TypeError(f"not an STL formula node: {f!r}")


#: grid points evaluated at once by :func:`margin`
MARGIN_CHUNK = 4096


def margin(f: Formula, grid: Grid) -> NDArray[np.float64]:
    """Robustness of the stationary reading of ``f`` at every grid point (``grid.shape``).

    The stationary reading has no temporal operator, so each point's value depends on that
    point alone and the grid is evaluated in chunks of :data:`MARGIN_CHUNK` points: the
    monitor holds one array per comparison, so a whole 200 × 200 grid (60³ in 3-D) would
    cost 0.3 MB (1.7 MB) per comparison at once: gigabytes for a formula of a few thousand.
    """
    from stl_preflight.stl.robustness import robustness

    g = stationary(f)
    signals = grid.signals
    size = int(np.prod(grid.shape))
    parts = [
        robustness(g, {k: v[i : i + MARGIN_CHUNK] for k, v in signals.items()}, horizon_steps=1)
        for i in range(0, size, MARGIN_CHUNK)
    ]
    return np.concatenate(parts).reshape(grid.shape)


def mask(f: Formula, grid: Grid) -> NDArray[np.bool_]:
    """Grid points in the (closed) set of ``f``."""
    return margin(f, grid) >= 0.0


@lru_cache(maxsize=1024)
def _size(f: Formula, grid: Grid) -> float:
    return float(np.count_nonzero(mask(f, grid))) * grid.cell


def set_size(f: Formula, mission: Mission, *, resolution: int | None = None) -> float:
    """Area (m²; m³ for 3-D missions) of the part of the workspace where ``f`` holds for a
    vehicle at rest, estimated on the mission grid. ``decompose(..., set_size=lambda f:
    set_size(f, mission))`` uses it to keep the goal under ``F`` at level 2."""
    return _size(f, grid_for(mission, resolution))


def set_size_fn(mission: Mission) -> Callable[[Formula], float]:
    """``set_size`` bound to ``mission``: the ``set_size`` argument of ``decompose``."""
    return partial(set_size, mission=mission)


# --------------------------------------------------------------------------- bounds


def _clip(b: Bounds, ws: Workspace | None) -> Bounds | None:
    if ws is None:
        return b
    out = (max(b[0], ws.x[0]), min(b[1], ws.x[1]), max(b[2], ws.y[0]), min(b[3], ws.y[1]))
    if out[0] > out[1] or out[2] > out[3]:
        return None
    return out


def region_bounds(
    region: Region,
    workspace: Workspace | None = None,
    *,
    state_vars: Sequence[str] = ("x", "y", "vx", "vy"),
) -> Bounds | None:
    """``(xmin, xmax, ymin, ymax)`` of the region, clipped to ``workspace``; None if the
    region misses the workspace. Boxes and polygons are exact; a predicate region is
    estimated on the workspace grid (cell edges of the satisfying cells; needs
    ``workspace``)."""
    if region.box is not None:
        return _clip((region.box[0], region.box[1], region.box[2], region.box[3]), workspace)
    if region.polygon is not None:
        px = [float(p[0]) for p in region.polygon]
        py = [float(p[1]) for p in region.polygon]
        return _clip((min(px), max(px), min(py), max(py)), workspace)
    formula = region_formula(region, state_vars)
    box = formula_box(formula)
    if box is not None:
        b = box_bounds(box)
        if b[0] > b[1] or b[2] > b[3]:
            return None
        return _clip(b, workspace)
    if workspace is None:
        raise MissionError(
            f"region {region.name!r} is a predicate ({region.predicate!r}); its bounds need the workspace",
            fix="pass the mission's workspace",
        )
    grid = grid_over(workspace, tuple(state_vars), None)
    inside = np.asarray(mask(formula, grid))
    if inside.ndim == 3:
        inside = np.asarray(inside.any(axis=0))
    if not inside.any():
        return None
    xs, ys = grid.axes[0], grid.axes[1]
    hx = (xs[1] - xs[0]) / 2 if len(xs) > 1 else 0.0
    hy = (ys[1] - ys[0]) / 2 if len(ys) > 1 else 0.0
    cols = np.flatnonzero(inside.any(axis=0))
    rows = np.flatnonzero(inside.any(axis=1))
    return (
        float(xs[cols[0]] - hx),
        float(xs[cols[-1]] + hx),
        float(ys[rows[0]] - hy),
        float(ys[rows[-1]] + hy),
    )


# --------------------------------------------------------------------------- small box helpers


def box_area(b: Bounds) -> float:
    """Area of ``(xmin, xmax, ymin, ymax)``; 0 for an empty box."""
    return max(0.0, b[1] - b[0]) * max(0.0, b[3] - b[2])


def xy_box(f: Formula) -> Bounds | None:
    """Finite x-y box of ``f`` if it is a conjunction of bounds on x and y only."""
    box = formula_box(f)
    if box is None or not set(box) <= {"x", "y"}:
        return None
    b = box_bounds(box)
    return b if all(math.isfinite(v) for v in b) else None


def position_only(f: Formula) -> bool:
    """Every comparison in ``f`` reads only x, y, z: the grid (velocities 0) shows its true
    set."""
    preds = [g for g in walk(f) if isinstance(g, Predicate)]
    return bool(preds) and all(
        (expr_vars(p.lhs) | expr_vars(p.rhs)) <= POSITION_VARS for p in preds
    )


def grown(b: Bounds, by: float) -> Bounds:
    """``b`` with every side moved outwards by ``by`` metres (inwards when ``by < 0``)."""
    return (b[0] - by, b[1] + by, b[2] - by, b[3] + by)


def expanded(ws: Workspace, factor: float) -> Workspace:
    """``ws`` scaled by ``factor`` about its centre (every axis)."""

    def grow(lo: float, hi: float) -> tuple[float, float]:
        mid, half = (lo + hi) / 2, (hi - lo) / 2 * factor
        return (mid - half, mid + half)

    return Workspace(x=grow(*ws.x), y=grow(*ws.y), z=None if ws.z is None else grow(*ws.z))
