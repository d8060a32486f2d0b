"""The continuous path between planning samples, and why linear rows on samples bound it.

Between samples ``k`` and ``k + 1`` (``t ∈ [0, Δ]``, ``Δ`` the planning step) the vehicle
flies the zero-order-hold path:

* single integrator (input = velocity ``u_k``): ``p(t) = p_k + u_k t`` — a straight
  segment from ``p_k`` to ``p_{k+1}``;
* double integrator (input = acceleration ``a_k``): ``p(t) = p_k + v_k t + a_k t²/2``,
  ``v(t) = v_k + a_k t``.

**Bernstein form.** With ``s = t/Δ ∈ [0, 1]`` the double integrator's position is the
quadratic Bézier curve ``p = (1−s)² P0 + 2s(1−s) P1 + s² P2`` with control points

    P0 = p_k,   P1 = p_k + v_k Δ/2,   P2 = p_{k+1}

(expand: ``P0 + 2s(P1 − P0) + s²(P0 − 2P1 + P2) = p_k + s v_k Δ + s² a_k Δ²/2`` since
``p_{k+1} − p_k − v_k Δ = a_k Δ²/2``). Because ``p_{k+1} = p_k + (v_k + v_{k+1}) Δ/2``,
also ``P1 = p_{k+1} − v_{k+1} Δ/2``: the middle control point is a linear function of
the state at either end. The velocity is linear in ``s`` (control points ``v_k``,
``v_{k+1}``), so ``f(t) = a_p·p(t) + a_v·v(t)`` is a quadratic with Bernstein
coefficients ``c0 = f(x_k)``, ``c2 = f(x_{k+1})`` and
``c1 = a_p·P1 + a_v·(v_k + v_{k+1})/2``.

**Claim.** If ``c_i <= b − r`` for ``i = 0, 1, 2`` then ``a_p·p(t) + a_v·v(t) <= b − r``
for every ``t ∈ [0, Δ]``. *Proof:* the Bernstein basis polynomials are nonnegative and
sum to 1, so ``f(t)`` is a convex combination of ``c0, c1, c2`` and at most their
maximum. Hence ``min_t (b − f(t)) >= min_i (b − c_i)``: a robustness margin ``r`` on
every control point is a margin on the whole segment. ∎

So a predicate held on a segment becomes linear rows on the samples (:meth:`.nnf.
NNFBuilder.held`): ``f(x_k) + r <= b``, ``f(x_{k+1}) + r <= b`` and, with a position
part, ``a_p·(p_{k+1} − v_{k+1}Δ/2) + a_v·v_{k+1} + r <= b`` (= ``c1`` when ``a_v = 0``;
with a velocity part too, also ``a_p·(p_k + v_kΔ/2) + a_v·v_k + r <= b``, whose mean with
the previous row is ``c1``: conservative). For the single integrator the two ends are the
control points. A convex set (a conjunction of predicates) holds on the segment when all
of its rows do; a disjunction (outside an obstacle: one of its faces) holds when *one*
disjunct holds at all control points of the segment — one literal per segment and
disjunct, shared by the control points. This is exact for a single half-plane, and
conservative only by the gap between the curve and its control polygon (at most
``|a_k| Δ²/8`` from the curve), which shrinks with the step.

The workspace box is the same argument with ``r = 0``: :func:`workspace_rows` keeps
``P1`` inside it (the samples already are, by the column bounds). Speeds and
accelerations need no such rows: ``v(t)`` is linear, so a convex velocity set that holds
at ``v_k`` and ``v_{k+1}`` holds in between, and ``a_k``/``u_k`` is constant per step.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from stl_preflight.plan.dynamics import LinearModel
from stl_preflight.plan.model import ModelBuilder

IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class Segment:
    """How a planning segment's path depends on the states at its two ends.

    ``velocity`` maps each position index to its velocity index (double integrator; empty
    for the single integrator, whose segments are straight); ``dt_s`` is the planning step.
    """

    dt_s: float
    velocity: dict[int, int] = field(default_factory=dict)


def segment_of(dyn: LinearModel) -> Segment:
    """The :class:`Segment` of a discretised integrator model."""
    names = dyn.state_names
    vel = {i: names.index("v" + p) for i, p in enumerate(names) if "v" + p in names}
    return Segment(dt_s=dyn.dt_s, velocity=vel)


def workspace_rows(mb: ModelBuilder, dyn: LinearModel, x: IntArray, first: int = 0) -> int:
    """Rows ``lo <= p_k + v_k Δ/2 <= hi`` (the middle control point, every position axis).

    For segments ``k = first .. N−1``; none for straight segments. Returns the row count.
    """
    seg = segment_of(dyn)
    n_seg = x.shape[0] - 1 - first
    if not seg.velocity or n_seg <= 0:
        return 0
    pos = np.array(sorted(seg.velocity), dtype=np.int64)
    vel = np.array([seg.velocity[int(i)] for i in pos], dtype=np.int64)
    xs = x[first:-1]
    k = n_seg * pos.size
    row = np.tile(np.arange(k), 2)
    col = np.concatenate([xs[:, pos].ravel(), xs[:, vel].ravel()])
    val = np.concatenate([np.ones(k), np.full(k, 0.5 * dyn.dt_s)])
    mb.add_rows(
        k, row, col, val, np.tile(dyn.state_lo[pos], n_seg), np.tile(dyn.state_hi[pos], n_seg)
    )
    return int(k)
