"""Convex-hull (Balas) encoding of a required disjunction of convex state sets.

An ``or`` that must hold at step ``t`` and whose children are each a conjunction of
linear predicates over the state (a box ``x ∈ B_j``, a polygon) is a union of polytopes
``P_j`` in the space of the state and the robustness variable ``r``. Big-M
(:mod:`.bigm`) relaxes each child's rows separately; the extended formulation of Balas
(1979) describes the convex hull of the union exactly: one copy ``w_j`` of the involved
states (and ``r_j`` of ``r``) per child and

    x = Σ_j w_j,   r = Σ_j r_j,   Σ_j z_j = 1,   z_j binary,
    lo·z_j <= w_j <= hi·z_j,   r_lo·z_j <= r_j <= r_hi·z_j,
    A_j w_j + r_j <= b_j z_j          (rows without margin: A_j w_j <= b_j z_j)

where ``[lo, hi]`` are the states' per-step bounds (:func:`.dynamics.reachable_box`) and
``[r_lo, r_hi]`` the robustness variable's (when ``r`` is fixed to the margin ``m``,
``r_j`` is not needed: ``A_j w_j <= (b_j − m) z_j``). With ``z_j = 1`` every other copy
is zero, so ``x = w_j ∈ P_j``: ``z_j`` is a valid literal "child ``j`` holds at ``t``" and
the encoder shares it with other parents.

When it is used (:func:`hull_children`) was measured with ``bench/planning.py`` (HiGHS,
max robustness): "stay in corridor r1 or r2" / "on road rd1 or rd2" by the hull made the
corridor probe 2.3× and the half-plane one 3× faster; the hull of an obstacle's four
faces (single half-planes, where a tight big-M is already close to the hull), of faces
held over a segment (``G[0,1]``) or of the ten stones of stlpy's stepping stones made
the solves 2.7–7.4× *slower* (many more columns, no better bound). So: at most
:data:`MAX_CHILDREN` children, each a state set at one step, one of them with two or
more rows. The code keeps the general form (children over several step offsets).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from stl_preflight.plan.bigm import row_range
from stl_preflight.plan.model import INF, ModelBuilder
from stl_preflight.plan.nnf import Node

IntArray = NDArray[np.int64]
Array = NDArray[np.float64]

MAX_OFFSETS = 2  # steps a child may span (2: a state set held on the segment t → t+1)
MAX_CHILDREN = 4  # children of a disjunction encoded by its hull

Term = tuple[int, Node]  # (step offset, lin node)


def flat_terms(node: Node) -> list[Term] | None:
    """The child as ``(offset, predicate)`` terms, or ``None`` if it is not a flat set."""
    k = node.kind
    if k == "lin":
        return [(0, node)]
    if k == "and":
        out: list[Term] = []
        for a in node.args:
            sub = flat_terms(a)
            if sub is None:
                return None
            out.extend(sub)
        return out
    if k == "G":
        sub = flat_terms(node.args[0])
        if sub is None:
            return None
        return [(o + off, p) for off in range(node.lo, node.hi + 1, node.step) for o, p in sub]
    return None


def hull_children(node: Node) -> list[list[Term]] | None:
    """Terms of every child of the ``or`` ``node`` if the hull encoding applies, else ``None``.

    It applies when every child is flat, spans at most :data:`MAX_OFFSETS` steps, and at
    least one child is a conjunction of two or more predicates at one step (for a
    disjunction of single half-planes, also when each is held on a segment, the tight
    big-M is already close to the hull).
    """
    if len(node.args) > MAX_CHILDREN:
        return None
    out = []
    for c in node.args:
        terms = flat_terms(c)
        if terms is None or not terms:
            return None
        if len({o for o, _ in terms}) > MAX_OFFSETS:
            return None
        out.append(terms)
    if all(sum(1 for o, _ in t if o == 0) < 2 for t in out):
        return None  # single half-planes (held on a segment or not): big-M is as good
    return out


@dataclass
class HullBlock:
    """A required ``or`` at times ``ts``; ``z[i, j]``: the binary of child ``j`` at ``ts[i]``."""

    node: Node
    ts: IntArray
    z: IntArray
    children: list[list[Term]]


def term_best(
    terms: list[Term], ts: IntArray, x_index: IntArray, col_lo: Array, col_hi: Array
) -> float:
    """Largest ``b − min(a·x)`` over the robust terms at the in-horizon times (``-inf``: none)."""
    best = -INF
    n = x_index.shape[0] - 1
    for o, p in terms:
        if not p.robust:
            continue
        t = ts[ts + o <= n] + o
        if t.size == 0:
            continue
        idx = np.array([i for i, _ in p.coeffs], dtype=np.int64)
        cols = x_index[t][:, idx]
        vals = np.broadcast_to(np.array([c for _, c in p.coeffs], dtype=float), cols.shape)
        mn, _ = row_range(cols, vals, col_lo, col_hi)
        best = max(best, float((p.b - mn).max()))
    return best


def emit(
    mb: ModelBuilder,
    blk: HullBlock,
    x_index: IntArray,
    col_lo: Array,
    col_hi: Array,
    r_col: int,
    r_lo: float,
    r_hi: float,
) -> None:
    """Post the rows of one block (see the module docstring)."""
    n = x_index.shape[0] - 1
    ts = blk.ts
    nt = ts.size
    k = len(blk.children)
    r_var = r_hi > r_lo + 1e-12 and any(p.robust for terms in blk.children for _, p in terms)
    keys = sorted({(o, i) for terms in blk.children for o, p in terms for i, _ in p.coeffs})
    kidx = {key: v for v, key in enumerate(keys)}
    nv = len(keys)
    # x[t, v] (-1 beyond the horizon)
    xcol = np.full((nt, nv), -1, dtype=np.int64)
    for v, (o, i) in enumerate(keys):
        ok = ts + o <= n
        xcol[ok, v] = x_index[ts[ok] + o, i]
    valid = xcol >= 0
    safe = np.where(valid, xcol, 0)
    lo = np.where(valid, col_lo[safe], 0.0)
    hi = np.where(valid, col_hi[safe], 0.0)
    vi = np.nonzero(valid)[0]
    nvalid = vi.size
    w = np.full((k, nt, nv), -1, dtype=np.int64)
    for j in range(k):
        w[j][valid] = mb.add_cols(nvalid, np.minimum(lo[valid], 0.0), np.maximum(hi[valid], 0.0))
    rj = mb.add_cols(k * nt, 0.0, max(r_hi, 0.0)).reshape(k, nt) if r_var else None
    ar = np.arange(nt)
    # Σ_j z_j = 1
    mb.add_rows(nt, np.repeat(ar, k), blk.z.ravel(), np.ones(nt * k), 1.0, 1.0)
    # x − Σ_j w_j = 0
    row = np.concatenate([np.arange(nvalid)] * (k + 1))
    col = np.concatenate([xcol[valid]] + [w[j][valid] for j in range(k)])
    val = np.concatenate([np.ones(nvalid)] + [-np.ones(nvalid)] * k)
    mb.add_rows(nvalid, row, col, val, 0.0, 0.0)
    if rj is not None:  # r − Σ_j r_j = 0
        mb.add_rows(
            nt,
            np.concatenate([ar] * (k + 1)),
            np.concatenate([np.full(nt, r_col)] + [rj[j] for j in range(k)]),
            np.concatenate([np.ones(nt)] + [-np.ones(nt)] * k),
            0.0,
            0.0,
        )
    for j, terms in enumerate(blk.children):
        zj = blk.z[:, j]
        zv = zj[vi]
        rows2 = np.concatenate([np.arange(nvalid)] * 2)
        cols_w = w[j][valid]
        # w − lo·z >= 0 and w − hi·z <= 0
        mb.add_rows(
            nvalid,
            rows2,
            np.concatenate([cols_w, zv]),
            np.concatenate([np.ones(nvalid), -lo[valid]]),
            0.0,
            INF,
        )
        mb.add_rows(
            nvalid,
            rows2,
            np.concatenate([cols_w, zv]),
            np.concatenate([np.ones(nvalid), -hi[valid]]),
            -INF,
            0.0,
        )
        if rj is not None:
            r2 = np.concatenate([ar, ar])
            c2 = np.concatenate([rj[j], zj])
            mb.add_rows(nt, r2, c2, np.concatenate([np.ones(nt), -np.full(nt, r_lo)]), 0.0, INF)
            mb.add_rows(nt, r2, c2, np.concatenate([np.ones(nt), -np.full(nt, r_hi)]), -INF, 0.0)
        for o, p in terms:
            ok = np.nonzero(ts + o <= n)[0]
            m = ok.size
            if m == 0:
                continue
            rows_l: list[IntArray] = []
            cols_l: list[IntArray] = []
            vals_l: list[Array] = []
            for i, c in p.coeffs:
                rows_l.append(np.arange(m))
                cols_l.append(w[j][ok, kidx[(o, i)]])
                vals_l.append(np.full(m, c))
            b = p.b
            if p.robust:
                if rj is not None:
                    rows_l.append(np.arange(m))
                    cols_l.append(rj[j][ok])
                    vals_l.append(np.ones(m))
                else:
                    b = b - r_lo
            rows_l.append(np.arange(m))
            cols_l.append(zj[ok])
            vals_l.append(np.full(m, -b))
            mb.add_rows(
                m, np.concatenate(rows_l), np.concatenate(cols_l), np.concatenate(vals_l), -INF, 0.0
            )
