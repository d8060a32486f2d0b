"""Per-step upper bounds on robustness from per-step state boxes: caps the robustness variable.

With ``lo[t] <= x[t] <= hi[t]`` (the reachable boxes of :func:`.dynamics.reachable_box`,
a point at ``t = 0``), an upper bound ``ρ̄(φ, t)`` on what the MILP's robustness variable
``r`` can be while ``φ`` holds at ``t``, for every ``t = 0..N`` at once:

* ``lin`` ``a·x <= b``: ``b − min_{box t}(a·x)`` (``+inf`` without margin);
* ``and``: min (and the slab bound of :func:`.nnf.robustness_bound`); ``or``: max;
* ``G[a,b]``: min over the window steps ``<= N``; ``F[a,b]``: max over them (``−inf``
  when none: the encoder then has an empty disjunction);
* ``l U[a,b] r``: ``min(ρ̄(l, t), max_{t'} ρ̄(r, t'))`` (``l`` holds at ``t`` itself);
* ``R``: ``max(ρ̄(r, t+a), max_{t''∈[t, t+a]} ρ̄(l, t''))`` — the first window step's
  condition (``+inf`` when it lies beyond ``N``).

* past time (``O``, ``H``, ``S``, ``T``): the same, looking back (:func:`_past_bounds`).

Each bound follows the encoder (:mod:`.encode`) clause by clause, so ``r <= ρ̄(root, 0)``
for every feasible point of the MILP: an implied bound, never a cut. At ``t = 0`` the
start state is fixed, so e.g. a start 0.4 from an obstacle that must always be avoided
caps ``r`` at 0.4 (the workspace-wide bound cannot see that).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from stl_preflight.plan.nnf import Node, _opposite_pairs

Array = NDArray[np.float64]
INF = float("inf")


def _shift(v: Array, off: int, fill: float) -> Array:
    """``out[t] = v[t + off]`` (``fill`` beyond the end)."""
    out = np.full(v.shape, fill)
    if off < v.size:
        out[: v.size - off] = v[off:]
    return out


def _back(v: Array, off: int, fill: float) -> Array:
    """``out[t] = v[t − off]`` (``fill`` before step ``off``: the offset reaches before 0)."""
    out = np.full(v.shape, fill)
    if off < v.size:
        out[off:] = v[: v.size - off]
    return out


def _past_bounds(node: Node, lo: Array, hi: Array, memo: dict[int, Array]) -> Array:
    """``O``/``H``/``S``/``T`` (:mod:`.nnf`): the future cases with the offsets subtracted.

    ``H``: min over the window (``+inf`` where it is before step 0: vacuous); ``O``: max
    (``−inf`` there); ``S``: ``max_{t'} ρ̄(r, t')`` (the left side is not needed at
    ``t' = t``); ``T``: the first window step's condition, ``max(ρ̄(r, t − first),
    max_{j·step < first} ρ̄(l, t − j·step))`` (``+inf`` where ``t < first``).
    """
    steps = lo.shape[0]
    k = node.kind
    offs = range(node.lo, node.hi + 1, node.step)
    if k in ("O", "H"):
        child = robustness_bounds(node.args[0], lo, hi, memo)
        if k == "H":
            out = np.full(steps, INF)
            for o in offs:
                out = np.minimum(out, _back(child, o, INF))
            return out
        out = np.full(steps, -INF)
        for o in offs:
            out = np.maximum(out, _back(child, o, -INF))
        return out
    left = robustness_bounds(node.args[0], lo, hi, memo)
    right = robustness_bounds(node.args[1], lo, hi, memo)
    if k == "S":
        out = np.full(steps, -INF)
        for o in offs:
            out = np.maximum(out, _back(right, o, -INF))
        return out
    first = node.lo  # a multiple of step (offsets are mission steps × substeps)
    out = _back(right, first, INF)
    for j in range(first // node.step):
        out = np.maximum(out, _back(left, j * node.step, INF))
    return np.where(np.arange(steps) >= first, out, INF)


def robustness_bounds(node: Node, lo: Array, hi: Array, memo: dict[int, Array]) -> Array:
    """``ρ̄(node, t)`` for ``t = 0..N`` (``lo``, ``hi``: state boxes, shape ``(N+1, n)``)."""
    hit = memo.get(node.uid)
    if hit is not None:
        return hit
    steps = lo.shape[0]
    k = node.kind
    if k == "lin":
        if not node.robust:
            out = np.full(steps, INF)
        else:
            mn = np.zeros(steps)
            for i, c in node.coeffs:
                mn += c * (lo[:, i] if c >= 0 else hi[:, i])
            out = node.b - mn
    elif k == "true":
        out = np.full(steps, INF)
    elif k == "false":
        out = np.full(steps, -INF)
    elif k in ("and", "or"):
        vals = np.stack([robustness_bounds(a, lo, hi, memo) for a in node.args])
        out = vals.min(axis=0) if k == "and" else vals.max(axis=0)
        if k == "and":
            out = np.minimum(out, _opposite_pairs(node))
    elif k in ("G", "F"):
        child = robustness_bounds(node.args[0], lo, hi, memo)
        offs = range(node.lo, node.hi + 1, node.step)
        if k == "G":
            out = np.full(steps, INF)
            for o in offs:
                out = np.minimum(out, _shift(child, o, INF))
        else:
            out = np.full(steps, -INF)
            for o in offs:
                out = np.maximum(out, _shift(child, o, -INF))
    elif k == "U":
        left = robustness_bounds(node.args[0], lo, hi, memo)
        right = robustness_bounds(node.args[1], lo, hi, memo)
        best = np.full(steps, -INF)
        for j in range(node.hi // node.step + 1):
            o = j * node.step
            if o >= node.lo:
                best = np.maximum(best, _shift(right, o, -INF))
        out = np.minimum(left, best)
    elif k == "R":
        left = robustness_bounds(node.args[0], lo, hi, memo)
        right = robustness_bounds(node.args[1], lo, hi, memo)
        first = -(-node.lo // node.step) * node.step  # first chain offset >= lo
        out = np.full(steps, INF)
        if first <= node.hi:
            out = _shift(right, first, INF)
            for j in range(first // node.step + 1):
                out = np.maximum(out, _shift(left, j * node.step, INF))
    elif k in ("O", "H", "S", "T"):
        out = _past_bounds(node, lo, hi, memo)
    else:
        raise ValueError(f"unknown NNF node kind {k!r}")
    memo[node.uid] = out
    return out
