"""State formulas as implicit surfaces on a grid: ``h = -rho`` (negative inside).

Robustness is positive where a state formula holds; level-set reachability wants the
opposite sign, so every surface here is ``h(x) = -rho(x)``, combined exactly as
robustness is: ``h(!p) = -h(p)``, ``h(p & q) = max(h(p), h(q))``,
``h(p | q) = min(h(p), h(q))`` (the paper's eqs. after (corresp)). ``true``/``false``
become ``-/+ BIG`` (a finite stand-in for infinity that keeps the PDE finite).

**Obstacle unions.** The mission's obstacles (and the outside of the workspace) form
one avoid set ``C``. ``max_i rho_i`` has the right zero sublevel set, but it is exactly
0 along an edge *shared* by two touching obstacles (the school zone touches o2 at x = 7,
o2 touches the map edge at y = 10): a path along such an edge would get value 0 and the
verdict "marginal", although it runs inside the closed set ``C``. For axis-aligned
boxes we therefore add the exact depth of each touching pair's union,
``d_{A∪B}(x) = dist(x, ∁A ∩ ∁B) = min_{f ∈ faces A, g ∈ faces B} dist(x, H_f ∩ H_g)``
(``H_f`` the open outer half-space of face ``f``; the intersection of two axis-aligned
half-spaces is a half-space, a strip, a quadrant or empty, each with a closed-form
distance), and use ``h_C = max(max_i rho_i, max_pairs d_pair)``. Both terms are lower
bounds of the true signed distance to ``∁C`` inside ``C`` and equal ``max_i rho_i``
outside, so the zero level set is unchanged and shared edges are interior. Obstacles
that do not touch keep their positive-width gap (negative values in it).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np

from stl_preflight.errors import SpecError
from stl_preflight.stl.ast import (
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Not,
    Or,
    Predicate,
    Ref,
    Until,
)
from stl_preflight.stl.evaluate import predicate_margin

BIG = 1.0e4
Values = Mapping[str, np.ndarray | float]


def _not_a_state(values: Values) -> Callable[[str], SpecError]:
    def missing(name: str) -> SpecError:
        return SpecError(
            f"variable {name!r} is not a state of this reachability model",
            expected=f"one of {sorted(values)}",
            fix=f"write the predicate over {', '.join(sorted(values))}",
            where="atomic_predicates",
        )

    return missing


def rho(f: Formula, values: Values) -> np.ndarray | float:
    """Robustness of a *state* formula at the given state values (arrays or floats)."""
    if isinstance(f, BoolConst):
        return BIG if f.value else -BIG
    if isinstance(f, Predicate):
        out = predicate_margin(f, values, _not_a_state(values))
        return cast(
            np.ndarray, np.clip(np.nan_to_num(out, nan=-BIG, posinf=BIG, neginf=-BIG), -BIG, BIG)
        )
    if isinstance(f, Ref):
        return rho(f.body, values)
    if isinstance(f, Not):
        return -rho(f.arg, values)
    if isinstance(f, And):
        return _reduce(np.minimum, [rho(a, values) for a in f.args])
    if isinstance(f, Or):
        return _reduce(np.maximum, [rho(a, values) for a in f.args])
    if isinstance(f, (Always, Eventually, Until)):
        raise ValueError("rho() takes state formulas only; temporal operators are tubes (tubes.py)")
    raise TypeError(f"not a formula: {f!r}")


def _reduce(op: np.ufunc, items: Sequence[np.ndarray | float]) -> np.ndarray | float:
    out = items[0]
    for item in items[1:]:
        out = op(out, item)
    return out


def surface(f: Formula, mesh: Values) -> np.ndarray:
    """``h = -rho(f)`` over the grid ``mesh`` (arrays of one shape), as float64."""
    shape = next(np.shape(v) for v in mesh.values())
    return np.broadcast_to(-np.asarray(rho(f, mesh), dtype=np.float64), shape).copy()


# --------------------------------------------------------------------------- obstacle unions


@dataclass(frozen=True)
class AvoidRegion:
    """One part of an avoid set: its formula (``rho > 0`` inside) and, for boxes, the box."""

    name: str
    formula: Formula | None
    box: tuple[float, ...] | None = None  # (lo0, hi0, lo1, hi1[, lo2, hi2]) over the first axes


def _box_rho(box: tuple[float, ...], axes: Sequence[np.ndarray]) -> np.ndarray:
    parts = []
    for k in range(len(box) // 2):
        parts.append(axes[k] - box[2 * k])
        parts.append(box[2 * k + 1] - axes[k])
    return _reduce(np.minimum, parts)  # type: ignore[return-value]


def boxes_touch(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    """Closed boxes intersect (touching counts)."""
    return all(a[2 * k] <= b[2 * k + 1] and b[2 * k] <= a[2 * k + 1] for k in range(len(a) // 2))


def box_union_depth(
    a: tuple[float, ...], b: tuple[float, ...], axes: Sequence[np.ndarray]
) -> np.ndarray:
    """``dist(x, ∁A ∩ ∁B)`` for closed axis-aligned boxes A, B (0 outside A ∪ B)."""
    faces = []
    for box in (a, b):
        fs = []
        for k in range(len(box) // 2):
            fs.append((k, box[2 * k], -1.0))  # H = {x_k < lo}
            fs.append((k, box[2 * k + 1], 1.0))  # H = {x_k > hi}
        faces.append(fs)
    best: np.ndarray | None = None
    for (ka, ca, sa), (kb, cb, sb) in itertools.product(*faces):
        da = np.maximum(0.0, sa * (ca - axes[ka]))
        db = np.maximum(0.0, sb * (cb - axes[kb]))
        if ka != kb:
            d = np.sqrt(da * da + db * db)
        elif sa != sb:
            lo, hi = (cb, ca) if sa < 0 else (ca, cb)  # strip {lo < x_k < hi}
            if not lo < hi:
                continue
            d = np.maximum(da, db)
        else:
            d = np.maximum(da, db)
        best = d if best is None else np.minimum(best, d)
    if best is None:
        return np.zeros(np.shape(axes[0]))
    return best


def outside_slabs(bounds: Sequence[tuple[float, float]], pad: float) -> list[AvoidRegion]:
    """The outside of the workspace box as 2·n slabs (boxes ``pad`` thick), for unions."""
    out = []
    n = len(bounds)
    for k, (lo, hi) in enumerate(bounds):
        for side, (s_lo, s_hi) in (("lo", (lo - pad, lo)), ("hi", (hi, hi + pad))):
            box: list[float] = []
            for j, (blo, bhi) in enumerate(bounds):
                box += [s_lo, s_hi] if j == k else [blo - pad, bhi + pad]
            out.append(AvoidRegion(f"outside_{'xyz'[k] if n <= 3 else k}_{side}", None, tuple(box)))
    return out


def avoid_surface(
    regions: Sequence[AvoidRegion], mesh: Values, position_names: Sequence[str]
) -> np.ndarray:
    """``h_C`` of the union of ``regions`` (positive inside), with touching boxes fused."""
    shape = next(np.shape(v) for v in mesh.values())
    if not regions:
        return np.full(shape, -BIG)
    axes = [np.broadcast_to(np.asarray(mesh[n], dtype=np.float64), shape) for n in position_names]
    parts: list[np.ndarray] = []
    for r in regions:
        if r.box is not None:
            parts.append(_box_rho(r.box, axes))
        elif r.formula is not None:
            parts.append(np.broadcast_to(np.asarray(rho(r.formula, mesh), dtype=np.float64), shape))
    out = np.asarray(_reduce(np.maximum, parts), dtype=np.float64)
    boxes = [r.box for r in regions if r.box is not None]
    for a, b in itertools.combinations(boxes, 2):
        if boxes_touch(a, b):
            depth = box_union_depth(a, b, axes)
            out = np.where(depth > 0.0, np.maximum(out, depth), out)
    return out


def lipschitz_estimate(h: np.ndarray, spacings: Sequence[float]) -> float:
    """``max_i max |dh/dx_i|`` (per-axis finite differences) over finite values.

    Per axis, because the grid errors of ``verdicts.py`` scale with the slope along the
    grid axes (a box's robustness has slope 1 along each axis, even at its corners).
    """
    best = 0.0
    for axis, dx in enumerate(spacings):
        if h.shape[axis] < 2:
            continue
        g = np.abs(np.diff(h, axis=axis)) / dx
        g = g[g < BIG / 10]
        if g.size:
            best = max(best, float(g.max()))
    return best
