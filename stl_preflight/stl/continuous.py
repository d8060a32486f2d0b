"""Robustness along the continuous path the vehicle flies, not only at its samples.

**The trajectory.** A :class:`Trajectory` is piecewise polynomial in time: breakpoints
``T_0 = 0 < T_1 < … < T_M`` (seconds) and, for every state variable ``s`` and segment
``j``, ``s(T_j + τ) = c0 + c1·τ + c2·τ²`` for ``τ ∈ [0, T_{j+1} − T_j]``. Two shapes:

* :meth:`Trajectory.zoh`: a plan under the zero-order hold. Double integrator:
  ``p(τ) = p_j + v_j τ + a_j τ²/2``, ``v(τ) = v_j + a_j τ`` with ``a_j = (v_{j+1} − v_j)/h_j``;
  single integrator: ``p(τ) = p_j + u_j τ`` with ``u_j = (p_{j+1} − p_j)/h_j`` and the
  velocity signal piecewise constant.
* :meth:`Trajectory.piecewise_linear`: raw timed telemetry, joined by straight lines.

The formula's clock is the mission step ``Δ`` (``step_s``): step ``k`` is time ``kΔ``; the
signal has steps ``0..K`` with ``K = floor(T_M / Δ)``.

**The semantics** (ARCHITECTURE.md, Semantics). The formula is evaluated at steps as in
:mod:`stl_preflight.stl.robustness`, except that every state formula that must hold
over an interval — the body of ``G`` and the left side of ``U``, at any depth — also
takes its minimum over the continuous time between the steps of its window. ``F`` and
the right side of ``U`` are met at a step. This module supplies the ``between`` hook of
that evaluator: ``m[k] = min_{t ∈ [kΔ, (k+1)Δ]} rho(φ, t)`` for a state formula ``φ``.
The past-time operators take it the same way (``H`` like ``G``, the left side of ``S``
like that of ``U``, ``O`` and the right side of ``S`` at steps): the left side of ``S``
must hold on ``(t', t]``, and on a continuous path the infimum over that half-open
interval is the minimum over its closure, so ``m`` is exact there too.

**Exact for linear predicates.** Each predicate ``a·s ≤ b`` has margin ``b − a·s(t)``, a
polynomial of degree ≤ 2 on each segment; ``rho(φ, t)`` is a min/max combination of such
polynomials (negations pushed to the leaves, equality ``−|d|`` as ``min(d, −d)``), hence
continuous and piecewise polynomial. Its minimum over a segment is attained at an end,
at a stationary point of one polynomial inside the segment (a smooth local minimum), or
where two of them cross (a kink). We evaluate ``φ`` at all those candidate times and take
the smallest value: the exact minimum (up to floating point). A top-level conjunction is
split first (``min_t min_i φ_i = min_i min_t φ_i``), so only leaves that share a conjunct
are paired.

**Nonlinear predicates** (``vx^2 + vy^2 <= 1``) are bounded, not solved: each segment is
cut into :data:`DENSE_PIECES` pieces; on each piece every variable's exact range (ends
and stationary point of its quadratic) is pushed through the expression with interval
arithmetic, which gives a *lower bound* of ``rho(φ)`` over the piece. The monitor
returns that lower bound, so a non-negative value is a proof; ``error_bound`` is the
largest gap to the sampled value at the piece ends (the true minimum lies between them),
reported so that a caller can say how pessimistic a negative value may be.

Windows follow the horizon rule: :func:`path_robustness` judges the spec on
``[0, horizon_steps·Δ]`` only (the flight ends there), so a window is intersected with
it; an empty ``F``/``U`` window gives ``−inf``, an empty ``G`` window ``+inf``.

One module past 500 lines on purpose: the piece-wise polynomial path, the compiled formula
tree, the interval bounds and the root finding are one algorithm (the bound of a leaf on a
piece is exact only because the same polynomial pieces are bounded and searched), and
its soundness argument above reads against all of it at once.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from stl_preflight.errors import PreflightError, SpecError
from stl_preflight.stl.ast import (
    And,
    BinOp,
    BoolConst,
    Expr,
    Formula,
    Neg,
    Not,
    Num,
    Or,
    Predicate,
    TimeUnit,
    Var,
    expr_vars,
    linear_form,
    unref,
)
from stl_preflight.stl.evaluate import predicate_margin
from stl_preflight.stl.robustness import evaluate_robustness

Array = NDArray[np.float64]

DENSE_PIECES = 32
"""Pieces per segment for the interval bound of nonlinear predicates."""

_CHUNK = 2_000_000  # candidate values evaluated at once (memory bound)

__all__ = ["DENSE_PIECES", "PathRobustness", "Trajectory", "path_robustness"]


# --------------------------------------------------------------------------- trajectory


def _bad(message: str, fix: str) -> PreflightError:
    return PreflightError(message, fix=fix, code="bad_trajectory")


def _check_times(t: Array, step_s: float) -> Array:
    """Refuse what is not a path: no samples, non-finite times, times that do not increase."""
    if t.ndim != 1 or t.shape[0] < 1:
        raise _bad("a trajectory needs at least one sample", "pass one time per sample")
    if not np.all(np.isfinite(t)) or not math.isfinite(step_s) or step_s <= 0:
        raise _bad(
            f"the trajectory's times must be finite and its step positive (step {step_s})",
            "pass finite sample times in seconds and a positive time step",
        )
    if abs(float(t[0])) > 1e-9:
        raise _bad(
            f"the trajectory must start at time 0, not {float(t[0])}",
            "shift the sample times so that the path starts at 0",
        )
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0))
        raise _bad(
            f"sample times must strictly increase; sample {k + 1} (t={float(t[k + 1])}) "
            f"does not come after sample {k} (t={float(t[k])})",
            "give each sample a later time than the one before it",
        )
    return t


@dataclass(frozen=True)
class Trajectory:
    """A piecewise-polynomial signal (see the module docstring).

    ``times``: ``(M+1,)`` breakpoints in seconds from 0, strictly increasing.
    ``knots[s]``: ``(M+1,)`` the value of ``s`` *at* each breakpoint (the right limit; for
    a single integrator's velocity, the command of the segment that starts there).
    ``coeffs[s]``: ``(M, 3)`` the polynomial of each segment in local time.
    ``step_s``: the formula's step ``Δ`` in seconds.
    """

    times: Array
    knots: Mapping[str, Array]
    coeffs: Mapping[str, Array]
    step_s: float

    def __post_init__(self) -> None:
        _check_times(self.times, self.step_s)
        for name, arr in (*self.knots.items(), *self.coeffs.items()):
            if not np.all(np.isfinite(arr)):
                raise _bad(
                    f"signal {name!r} has a non-finite value (NaN or infinity)",
                    "pass finite numbers for every state variable",
                )

    # ---- constructors
    @classmethod
    def zoh(
        cls,
        times: Sequence[float] | NDArray[Any],
        values: Mapping[str, Sequence[float] | NDArray[Any]],
        *,
        double: bool,
        step_s: float,
    ) -> Trajectory:
        """A zero-order-hold plan from its samples (see the module docstring).

        ``values`` holds positions ``x, y[, z]`` and, for a double integrator, the
        velocities ``vx, vy[, vz]`` at every sample; for a single integrator an optional
        ``vx, vy[, vz]`` is the commanded velocity of the segment that starts at each sample.
        """
        t = _check_times(np.asarray(times, dtype=np.float64), step_s)
        v = {k: np.asarray(a, dtype=np.float64) for k, a in values.items()}
        h = np.diff(t)
        coeffs: dict[str, Array] = {}
        for name, arr in v.items():
            if arr.shape != t.shape:
                raise _bad(
                    f"signal {name!r} has {arr.shape[0] if arr.ndim else 0} samples, "
                    f"the times {t.shape[0]}",
                    "pass one value per sample time for every state variable",
                )
        for name, arr in v.items():
            c = np.zeros((h.shape[0], 3))
            c[:, 0] = arr[:-1]
            vel = "v" + name
            if name.startswith("v"):
                if double:
                    c[:, 1] = np.diff(arr) / h
            elif double and vel in v:
                c[:, 1] = v[vel][:-1]
                c[:, 2] = np.diff(v[vel]) / h / 2.0
            else:
                c[:, 1] = np.diff(arr) / h
            coeffs[name] = c
        return cls(t, v, coeffs, float(step_s))

    @classmethod
    def piecewise_linear(
        cls,
        times: Sequence[float] | NDArray[Any],
        values: Mapping[str, Sequence[float] | NDArray[Any]],
        *,
        step_s: float,
    ) -> Trajectory:
        """Samples joined by straight lines (telemetry as flown)."""
        t = _check_times(np.asarray(times, dtype=np.float64), step_s)
        v = {k: np.asarray(a, dtype=np.float64) for k, a in values.items()}
        h = np.diff(t)
        coeffs = {}
        for name, arr in v.items():
            c = np.zeros((h.shape[0], 3))
            c[:, 0] = arr[:-1]
            c[:, 1] = np.diff(arr) / h if h.size else 0.0
            coeffs[name] = c
        return cls(t, v, coeffs, float(step_s))

    # ---- reading
    @property
    def end_s(self) -> float:
        return float(self.times[-1])

    @property
    def last_step(self) -> int:
        """``K``: the last step ``kΔ`` inside the trajectory."""
        return math.floor(self.end_s / self.step_s + 1e-9)

    def at(self, t: NDArray[Any] | Sequence[float]) -> dict[str, Array]:
        """Every signal at times ``t`` (breakpoints take their knot value; clamped to the ends)."""
        tq = np.clip(np.asarray(t, dtype=np.float64), 0.0, self.end_s)
        tol = 1e-9 * max(1.0, self.end_s)
        j = np.searchsorted(self.times, tq + tol, side="right") - 1
        on_knot = np.abs(self.times[np.clip(j, 0, None)] - tq) <= tol
        seg = np.clip(j, 0, max(self.times.shape[0] - 2, 0))
        tau = tq - self.times[seg]
        out = {}
        for name, knot in self.knots.items():
            if self.times.shape[0] < 2:
                out[name] = np.full(tq.shape, knot[0])
                continue
            c = self.coeffs[name][seg]
            poly = c[..., 0] + tau * (c[..., 1] + tau * c[..., 2])
            out[name] = np.where(on_knot, knot[np.clip(j, 0, None)], poly)
        return out

    def dense(self, per_segment: int = 24) -> tuple[Array, dict[str, Array]]:
        """``(t, signals)`` at ``per_segment`` evenly spaced times in every segment and the end
        (to draw the curve rather than its chords)."""
        h = np.diff(self.times)
        frac = np.arange(per_segment) / per_segment
        t = np.append((self.times[:-1, None] + h[:, None] * frac[None, :]).ravel(), self.end_s)
        return t, self.at(t)

    def step_signals(self) -> dict[str, Array]:
        """The signals at steps ``0..K`` (what ``F`` and the step semantics read)."""
        return self.at(np.arange(self.last_step + 1) * self.step_s)

    def truncated(self, end_s: float) -> Trajectory:
        """The trajectory up to ``end_s`` (the horizon): later samples do not exist."""
        if end_s >= self.end_s - 1e-9 * max(1.0, self.end_s):
            return self
        keep = int(np.searchsorted(self.times, end_s - 1e-9 * max(1.0, end_s), side="right"))
        times = np.append(self.times[:keep], end_s)
        ends = self.at([end_s])
        knots = {n: np.append(k[:keep], ends[n]) for n, k in self.knots.items()}
        coeffs = {n: c[:keep] for n, c in self.coeffs.items()}
        return Trajectory(times, knots, coeffs, self.step_s)

    def held_to_next_step(self) -> Trajectory:
        """The path extended, holding its last value, to the next whole step.

        The map is judged on whole steps; a flight that ends between two steps (telemetry)
        would otherwise lose its last stretch.
        """
        k = math.ceil(self.end_s / self.step_s - 1e-9)
        end = k * self.step_s
        if end <= self.end_s + 1e-9 * max(1.0, end):
            return self
        times = np.append(self.times, end)
        last = self.at([self.end_s])
        knots = {n: np.append(v, last[n]) for n, v in self.knots.items()}
        coeffs = {
            n: np.vstack([c, [[float(last[n][0]), 0.0, 0.0]]]) for n, c in self.coeffs.items()
        }
        return Trajectory(times, knots, coeffs, self.step_s)

    def pieces(self) -> tuple[NDArray[np.int_], Array, dict[str, Array]]:
        """Segments cut at every step time up to ``KΔ``: ``(step index, length, coeffs)``.

        A segment ``[s, e]`` of a polynomial ``c`` starting at ``T_j`` is re-expanded about
        ``τ0 = s − T_j``: ``c0' = c(τ0)``, ``c1' = c1 + 2 c2 τ0``, ``c2' = c2``.
        """
        k_end = self.last_step
        end = k_end * self.step_s
        if k_end == 0 or self.times.shape[0] < 2:
            empty = np.zeros(0)
            return empty.astype(int), empty, {n: np.zeros((0, 3)) for n in self.coeffs}
        tol = 1e-9 * max(1.0, end)
        steps = np.arange(k_end + 1) * self.step_s
        inner = self.times[(self.times > tol) & (self.times < end - tol)]
        # drop step times that coincide with a breakpoint
        at = np.clip(np.searchsorted(self.times, steps), 1, self.times.shape[0] - 1)
        gap = np.minimum(np.abs(self.times[at] - steps), np.abs(self.times[at - 1] - steps))
        near = gap <= tol
        cuts = np.unique(np.concatenate([steps[~near], inner, [0.0, end]]))
        start, length = cuts[:-1], np.diff(cuts)
        seg = np.clip(np.searchsorted(self.times, start + tol, side="right") - 1, 0, None)
        seg = np.minimum(seg, self.times.shape[0] - 2)
        tau0 = start - self.times[seg]
        coeffs = {}
        for name, c in self.coeffs.items():
            cs = c[seg]
            out = np.empty_like(cs)
            out[:, 0] = cs[:, 0] + tau0 * (cs[:, 1] + tau0 * cs[:, 2])
            out[:, 1] = cs[:, 1] + 2.0 * cs[:, 2] * tau0
            out[:, 2] = cs[:, 2]
            coeffs[name] = out
        step = np.floor((start + tol) / self.step_s).astype(int)
        return np.minimum(step, k_end - 1), length, coeffs


# --------------------------------------------------------------------------- leaves


@dataclass(frozen=True)
class _Leaf:
    """One signed polynomial margin ``sign·(lin·s + const)`` (linear) or a nonlinear predicate."""

    predicate: Predicate | None
    sign: float
    lin: tuple[tuple[str, float], ...] = ()
    const: float = 0.0


def _linear_margin(p: Predicate) -> list[tuple[tuple[tuple[str, float], ...], float]] | None:
    """The margin(s) of ``p`` as affine forms: one for ``<=``/``>=``, two (``±d``) for ``==``."""
    lf = linear_form(BinOp("-", p.lhs, p.rhs))
    if lf is None:
        return None
    coeffs, const = lf
    d = tuple(sorted(coeffs.items()))
    neg = tuple((k, -v) for k, v in d)
    if p.op in ("<=", "<"):
        return [(neg, -const)]  # rhs - lhs
    if p.op in (">=", ">"):
        return [(d, const)]
    return [(d, const), (neg, -const)]  # -|d| = min(d, -d)


# A state formula in negation normal form over leaf indices.
_Node = tuple  # ("leaf", i) | ("min", [nodes]) | ("max", [nodes]) | ("const", value)


def _compile(f: Formula, negate: bool, leaves: list[_Leaf]) -> _Node:
    f = unref(f)
    if isinstance(f, BoolConst):
        return ("const", math.inf if f.value != negate else -math.inf)
    if isinstance(f, Not):
        return _compile(f.arg, not negate, leaves)
    if isinstance(f, And | Or):
        kind = "min" if isinstance(f, And) != negate else "max"
        return (kind, [_compile(c, negate, leaves) for c in f.args])
    if isinstance(f, Predicate):
        sign = -1.0 if negate else 1.0
        forms = _linear_margin(f)
        if forms is None:
            leaves.append(_Leaf(f, sign))
            return ("leaf", len(leaves) - 1)
        idx = []
        for lin, const in forms:
            leaves.append(_Leaf(None, sign, lin, const))
            idx.append(("leaf", len(leaves) - 1))
        if len(idx) == 1:
            return idx[0]
        return ("max" if negate else "min", idx)  # -(min(d,-d)) = max(-d, d)
    raise TypeError(f"not a state formula node: {f!r}")


def _combine(node: _Node, vals: list[Array]) -> Array:
    kind = node[0]
    if kind == "leaf":
        return cast("Array", vals[node[1]])
    if kind == "const":
        return np.asarray(node[1], dtype=np.float64)
    parts = [_combine(c, vals) for c in node[1]]
    return cast("Array", np.minimum.reduce(parts) if kind == "min" else np.maximum.reduce(parts))


def _conjuncts(node: _Node) -> list[_Node]:
    if node[0] == "min":
        return [c for child in node[1] for c in _conjuncts(child)]
    return [node]


def _leaf_ids(node: _Node) -> list[int]:
    if node[0] == "leaf":
        return [node[1]]
    if node[0] == "const":
        return []
    return [i for c in node[1] for i in _leaf_ids(c)]


# --------------------------------------------------------------------------- interval bounds


def _iv_expr(e: Expr, rng: Mapping[str, tuple[Array, Array]]) -> tuple[Array, Array]:
    """Interval enclosure ``[lo, hi]`` of ``e`` over the variable ranges ``rng``."""
    if isinstance(e, Num):
        v = np.asarray(float(e.value))
        return v, v
    if isinstance(e, Var):
        return rng[e.name]
    if isinstance(e, Neg):
        lo, hi = _iv_expr(e.arg, rng)
        return -hi, -lo
    alo, ahi = _iv_expr(e.left, rng)
    if e.op == "^" and isinstance(e.right, Num):
        n = float(e.right.value)
        ends = (np.power(alo, n), np.power(ahi, n))
        lo, hi = np.minimum(*ends), np.maximum(*ends)
        if n == int(n) and int(n) % 2 == 0 and n > 0:
            lo = np.where((alo <= 0) & (ahi >= 0), 0.0, lo)
        elif n != int(n) or n < 0:  # monotone only on one side of 0
            bad = alo <= 0 if n < 0 else alo < 0
            lo, hi = np.where(bad, -np.inf, lo), np.where(bad, np.inf, hi)
        return lo, hi
    blo, bhi = _iv_expr(e.right, rng)
    if e.op == "+":
        return alo + blo, ahi + bhi
    if e.op == "-":
        return alo - bhi, ahi - blo
    if e.op == "*":
        prods = np.stack(np.broadcast_arrays(alo * blo, alo * bhi, ahi * blo, ahi * bhi))
        prods = np.where(np.isnan(prods), -np.inf, prods)
        return prods.min(axis=0), np.where(np.isnan(prods), np.inf, prods).max(axis=0)
    if e.op == "/":
        safe = (blo > 0) | (bhi < 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.stack(np.broadcast_arrays(alo / blo, alo / bhi, ahi / blo, ahi / bhi))
        return np.where(safe, q.min(axis=0), -np.inf), np.where(safe, q.max(axis=0), np.inf)
    return np.broadcast_to(-np.inf, alo.shape), np.broadcast_to(np.inf, alo.shape)  # x^expr


def _iv_predicate(p: Predicate, rng: Mapping[str, tuple[Array, Array]]) -> tuple[Array, Array]:
    llo, lhi = _iv_expr(p.lhs, rng)
    rlo, rhi = _iv_expr(p.rhs, rng)
    if p.op in ("<=", "<"):
        return rlo - lhi, rhi - llo
    if p.op in (">=", ">"):
        return llo - rhi, lhi - rlo
    dlo, dhi = llo - rhi, lhi - rlo
    mag_hi = np.maximum(np.abs(dlo), np.abs(dhi))
    mag_lo = np.where((dlo <= 0) & (dhi >= 0), 0.0, np.minimum(np.abs(dlo), np.abs(dhi)))
    return -mag_hi, -mag_lo


# --------------------------------------------------------------------------- the monitor


def _poly_eval(c: Array, tau: Array) -> Array:
    return c[:, None, 0] + tau * (c[:, None, 1] + tau * c[:, None, 2])


def _roots_in(c: Array, h: Array) -> list[Array]:
    """Real roots of ``c0 + c1 τ + c2 τ²`` per row, as two ``(S,)`` arrays (NaN: none in (0, h))."""
    c0, c1, c2 = c[:, 0], c[:, 1], c[:, 2]
    scale = np.maximum.reduce(
        [np.abs(c0), np.abs(c1) * h, np.abs(c2) * h * h, np.full_like(h, 1e-300)]
    )
    quad = np.abs(c2) * h * h > 1e-12 * scale
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = c1 * c1 - 4.0 * c0 * c2
        sq = np.sqrt(np.where(disc >= 0, disc, np.nan))
        # numerically stable pair: q = -(c1 + sign(c1) sq)/2, roots q/c2 and c0/q
        q = -0.5 * (c1 + np.where(c1 >= 0, 1.0, -1.0) * sq)
        r1 = np.where(quad, q / c2, -c0 / c1)
        r2 = np.where(quad, c0 / q, np.nan)
    out = []
    for r in (r1, r2):
        out.append(np.where((r > 0) & (r < h), r, np.nan))
    return out


@dataclass
class _Between:
    """The ``between`` hook over one trajectory; collects the nonlinear error bound."""

    step_index: NDArray[np.int_]
    length: Array
    coeffs: Mapping[str, Array]
    n_steps: int  # K: intervals [k, k+1] for k < K
    error_bound: float = 0.0
    exact: bool = True
    memo: dict[int, tuple[Formula, Array]] = field(default_factory=dict)

    def __call__(self, f: Formula) -> Array:
        hit = self.memo.get(id(f))
        if hit is not None and hit[0] is f:
            return hit[1]
        leaves: list[_Leaf] = []
        root = _compile(f, False, leaves)
        seg_min = np.full(self.length.shape[0], np.inf)
        for conj in _conjuncts(root):
            ids = _leaf_ids(conj)
            if any(leaves[i].predicate is not None for i in ids):
                np.minimum(seg_min, self._dense(conj, leaves, ids), out=seg_min)
            else:
                np.minimum(seg_min, self._exact(conj, leaves, ids), out=seg_min)
        out = np.full(self.n_steps, np.inf)
        np.minimum.at(out, self.step_index, seg_min)
        self.memo[id(f)] = (f, out)
        return out

    def _missing(self, name: str) -> PreflightError:
        present = ", ".join(sorted(self.coeffs)) or "none"
        return SpecError(
            f"the formula reads the variable {name!r}, which the trajectory does not have "
            f"(signals present: {present})",
            expected="a state variable of the trajectory",
            fix=f"write the predicate over the trajectory's variables ({present})",
            code="unknown_variable",
        )

    def _leaf_poly(self, leaf: _Leaf) -> Array:
        s = self.length.shape[0]
        c = np.zeros((s, 3))
        c[:, 0] = leaf.const
        for name, a in leaf.lin:
            if name not in self.coeffs:
                raise self._missing(name)
            c += a * self.coeffs[name]
        return leaf.sign * c

    def _exact(self, node: _Node, leaves: list[_Leaf], ids: list[int]) -> Array:
        """Min over each segment from the candidate times (ends, stationary points, crossings)."""
        h = self.length
        polys = [self._leaf_poly(leaves[i]) for i in ids]
        cands: list[Array] = [np.zeros_like(h), h]
        for c in polys:
            with np.errstate(divide="ignore", invalid="ignore"):
                st = -c[:, 1] / (2.0 * c[:, 2])
            cands.append(np.where((st > 0) & (st < h), st, np.nan))
        for i in range(len(polys)):
            for j in range(i + 1, len(polys)):
                cands.extend(_roots_in(polys[i] - polys[j], h))
        tau = np.stack(cands, axis=1)  # (S, C)
        tau = np.where(np.isnan(tau), 0.0, tau)  # a missing candidate repeats τ = 0
        out = np.full(h.shape[0], np.inf)
        rows = max(1, _CHUNK // max(1, tau.shape[1] * max(1, len(polys))))
        pos = {leaf_id: k for k, leaf_id in enumerate(ids)}
        for lo in range(0, h.shape[0], rows):
            sl = slice(lo, lo + rows)
            vals = [np.zeros(0)] * len(leaves)
            for leaf_id in ids:
                vals[leaf_id] = _poly_eval(polys[pos[leaf_id]][sl], tau[sl])
            out[sl] = np.min(np.broadcast_to(_combine(node, vals), tau[sl].shape), axis=1)
        return out

    def _dense(self, node: _Node, leaves: list[_Leaf], ids: list[int]) -> Array:
        """Lower bound by interval arithmetic on sub-pieces; records the gap to the samples."""
        self.exact = False
        h = self.length
        grid = np.linspace(0.0, 1.0, DENSE_PIECES + 1)[None, :] * h[:, None]  # (S, P+1)
        a, b = grid[:, :-1], grid[:, 1:]
        rng: dict[str, tuple[Array, Array]] = {}
        pts: dict[str, Array] = {}
        for name, c in self.coeffs.items():
            va, vb = _poly_eval(c, a), _poly_eval(c, b)
            with np.errstate(divide="ignore", invalid="ignore"):
                st = -c[:, 1] / (2.0 * c[:, 2])
            st = st[:, None]
            inside = (st > a) & (st < b)
            vs = np.where(inside, _poly_eval(c, np.where(inside, st, a)), va)
            rng[name] = (np.minimum.reduce([va, vb, vs]), np.maximum.reduce([va, vb, vs]))
            pts[name] = _poly_eval(c, grid)
        lo_vals: list[Array] = [np.zeros(0)] * len(leaves)  # filled for this conjunct's leaves
        pt_vals: list[Array] = [np.zeros(0)] * len(leaves)
        for i in ids:
            leaf = leaves[i]
            if leaf.predicate is not None:
                p = leaf.predicate
                for name in expr_vars(p.lhs) | expr_vars(p.rhs):
                    if name not in rng:
                        raise self._missing(name)
                mlo, mhi = _iv_predicate(p, rng)
                lo = mlo if leaf.sign > 0 else -mhi
                with np.errstate(all="ignore"):
                    pv = leaf.sign * np.asarray(predicate_margin(p, pts, self._missing))
            else:
                c = self._leaf_poly(leaf)
                pv = _poly_eval(c, grid)
                with np.errstate(divide="ignore", invalid="ignore"):
                    st = (-c[:, 1] / (2.0 * c[:, 2]))[:, None]
                inside = (st > a) & (st < b)
                ends = (_poly_eval(c, a), _poly_eval(c, b))
                mid = np.where(inside, _poly_eval(c, np.where(inside, st, a)), ends[0])
                lo = np.minimum.reduce([ends[0], ends[1], mid])
            lo_vals[i] = np.broadcast_to(lo, a.shape)
            pt_vals[i] = np.broadcast_to(pv, grid.shape)
        lower = np.min(np.broadcast_to(_combine(node, lo_vals), a.shape), axis=1)
        sampled = np.min(np.broadcast_to(_combine(node, pt_vals), grid.shape), axis=1)
        gap = sampled - lower
        finite = np.isfinite(gap)
        if np.any(finite):
            self.error_bound = max(self.error_bound, float(np.max(gap[finite])))
        if not np.all(finite | np.isinf(sampled)):
            self.error_bound = math.inf
        return cast("Array", lower)


@dataclass(frozen=True)
class PathRobustness:
    """The monitor's answer: ``rho(f, kΔ)`` at every step ``k = 0..K`` along the path.

    ``values[0]`` is the verdict. ``exact``: every continuous minimum came from the
    candidate times (linear predicates). Otherwise the values are lower bounds and the
    true robustness lies in ``[value, value + error_bound]``.
    """

    values: Array
    exact: bool
    error_bound: float

    @property
    def value(self) -> float:
        return float(self.values[0])


def path_robustness(
    f: Formula,
    traj: Trajectory,
    *,
    time_unit: TimeUnit = "step",
    horizon_steps: int | None = None,
) -> PathRobustness:
    """Continuous-path robustness of ``f`` along ``traj`` (module docstring).

    ``horizon_steps``: the end of the flight. The trajectory is cut there (nothing after
    the horizon exists for the formula) and an interval left open means it. ``None``:
    the trajectory's own last step.
    """
    horizon = traj.last_step if horizon_steps is None else int(horizon_steps)
    cut = traj.truncated(horizon * traj.step_s)
    index, length, coeffs = cut.pieces()
    hook = _Between(index, length, coeffs, cut.last_step)
    values = evaluate_robustness(
        f,
        cut.step_signals(),
        time_unit=time_unit,
        time_step_s=traj.step_s,
        horizon_steps=horizon,
        between=hook,
    )
    return PathRobustness(np.array(values, copy=True), hook.exact, hook.error_bound)
