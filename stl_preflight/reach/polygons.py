"""State formulas over (x, y) as unions of convex polygons (for the exact path check).

A linear predicate ``a·(x, y) <= c`` (any of ``<=, <, >=, >``, negations flipped) is a
closed half-plane; a conjunction of half-planes is a convex polygon once clipped to a
bounding box; a formula in negation normal form whose atoms are linear predicates is a
union of such polygons (its disjunctive normal form). Strict and non-strict comparisons
give the same closed set: the boundary (robustness 0) is decided by the callers, which
work with a relaxed set (boundary allowed) and a robust one (shrunk by a margin).

Anything else (nonlinear predicates, velocities, ``==``, a disjunctive normal form of more
than ``MAX_PARTS`` parts) gives None: the caller falls back to the grid.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from stl_preflight.stl.ast import And, BoolConst, Formula, Not, Or, Predicate, Ref, linear_form

MAX_PARTS = 64

HalfPlane = tuple[float, float, float]  # (nx, ny, c): nx·x + ny·y <= c, |(nx, ny)| = 1


def half_plane(p: Predicate, negate: bool = False) -> HalfPlane | bool | None:
    """``p`` as a unit-normal half-plane; True/False for a constant comparison; None if not linear."""
    if p.op == "==":
        return None
    lhs, rhs = linear_form(p.lhs), linear_form(p.rhs)
    if lhs is None or rhs is None:
        return None
    coeffs = dict(lhs[0])
    for k, v in rhs[0].items():
        coeffs[k] = coeffs.get(k, 0.0) - v
    const = rhs[1] - lhs[1]  # lhs - rhs <= 0  <=>  coeffs·x <= const
    if set(coeffs) - {"x", "y"}:
        return None
    sign = 1.0 if p.op in ("<=", "<") else -1.0
    if negate:
        sign = -sign
    nx, ny, c = sign * coeffs.get("x", 0.0), sign * coeffs.get("y", 0.0), sign * const
    norm = float(np.hypot(nx, ny))
    if norm == 0.0:
        return c >= 0.0
    return nx / norm, ny / norm, c / norm


def convex_parts(f: Formula, negate: bool = False) -> list[list[HalfPlane]] | None:
    """``f`` (or ``¬f``) as a union of conjunctions of half-planes (DNF); None if unsupported."""
    if isinstance(f, Ref):
        return convex_parts(f.body, negate)
    if isinstance(f, Not):
        return convex_parts(f.arg, not negate)
    if isinstance(f, BoolConst):
        return [[]] if f.value != negate else []
    if isinstance(f, Predicate):
        h = half_plane(f, negate)
        if h is None:
            return None
        if isinstance(h, bool):
            return [[]] if h else []
        return [[h]]
    if isinstance(f, (And, Or)):
        parts = [convex_parts(a, negate) for a in f.args]
        if any(p is None for p in parts):
            return None
        conj = isinstance(f, And) != negate
        if not conj:
            out = [c for p in parts for c in p]  # type: ignore[union-attr]
        else:
            out = [[h for c in combo for h in c] for combo in itertools.product(*parts)]  # type: ignore[arg-type]
        return out if len(out) <= MAX_PARTS else None
    return None


@dataclass(frozen=True)
class Convex:
    """A closed convex polygon: half-planes and the vertices (counter-clockwise)."""

    planes: tuple[HalfPlane, ...]
    vertices: np.ndarray  # (m, 2)

    def offset(self, delta: float, box: tuple[float, float, float, float]) -> Convex | None:
        """Each half-plane moved outwards by ``delta`` (inwards if negative), clipped to ``box``.

        Outwards this contains the Minkowski sum with the disc of radius ``delta``.
        """
        return polygon([(a, b, c + delta) for a, b, c in self.planes], box)

    def contains(self, p: np.ndarray, eps: float = 1e-9) -> bool:
        return all(a * p[0] + b * p[1] <= c + eps for a, b, c in self.planes)

    def nearest(self, p: np.ndarray) -> np.ndarray:
        """The closest point of the polygon to ``p`` (Euclidean)."""
        if self.contains(p, 0.0):
            return p.copy()
        v = self.vertices
        best, best_d = v[0], float("inf")
        for i in range(len(v)):
            a, b = v[i], v[(i + 1) % len(v)]
            q = _project(p, a, b)
            d = float(np.hypot(*(q - p)))
            if d < best_d:
                best, best_d = q, d
        return np.asarray(best, dtype=float)


def _project(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    den = float(ab @ ab)
    t = 0.0 if den == 0.0 else float(np.clip((p - a) @ ab / den, 0.0, 1.0))
    return np.asarray(a + t * ab, dtype=float)


def polygon(planes: list[HalfPlane], box: tuple[float, float, float, float]) -> Convex | None:
    """The polygon ``{half-planes} ∩ box`` (Sutherland-Hodgman); None if empty or degenerate."""
    x0, x1, y0, y1 = box
    pts = [np.array(p, dtype=float) for p in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))]
    for a, b, c in planes:
        out: list[np.ndarray] = []
        for i in range(len(pts)):
            p, q = pts[i], pts[(i + 1) % len(pts)]
            fp, fq = a * p[0] + b * p[1] - c, a * q[0] + b * q[1] - c
            if fp <= 0:
                out.append(p)
            if (fp < 0 < fq) or (fq < 0 < fp):
                out.append(p + (q - p) * (fp / (fp - fq)))
        pts = out
        if len(pts) < 3:
            return None
    v = np.array(pts)
    area2 = float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))
    if area2 <= 1e-12:
        return None
    all_planes = [*planes, (-1.0, 0.0, -x0), (1.0, 0.0, x1), (0.0, -1.0, -y0), (0.0, 1.0, y1)]
    return Convex(tuple(all_planes), v)


def degenerate(planes: list[HalfPlane], box: tuple[float, float, float, float]) -> bool:
    """True when ``planes ∩ box`` has no area but is not empty (a segment or a point):
    ``polygon`` gives None for it, and a caller must not read that as "empty"."""
    if polygon(planes, box) is not None:
        return False
    grown = (box[0] - 1e-6, box[1] + 1e-6, box[2] - 1e-6, box[3] + 1e-6)
    return polygon([(a, b, c + 1e-6) for a, b, c in planes], grown) is not None
