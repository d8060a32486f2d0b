"""STL (as interned NNF, :mod:`.nnf`) → sparse MILP rows, vectorised over time.

The encoding is Raman et al. 2014's big-M encoding in its one-sided form (Kurtz & Lin
2022): since the formula is in negation normal form and must *hold*, every node only
needs "literal ⇒ node holds", never the converse. :meth:`Encoder.enc` encodes a node at a
batch of times ``ts`` under a batch of literals ``lits`` (``-1``: required outright):

* predicate ``a·x <= b`` (with margin / robustness variable ``r``): required → the plain
  row ``a·x + r <= b``, no binary; under literal ``z`` → ``a·x + r + M z <= b + M``
  with ``M`` tight per row (:mod:`.bigm`);
* ``and``: every child under the *same* literal (no new variable: conjunctions under a
  disjunction share their parent's binary);
* ``or``: one binary ``z_j`` per child, ``Σ_j z_j >= lit`` (``>= 1`` when required);
  a *required* ``or`` of at most four state sets, one of them a box or polygon (``r1 |
  r2``: "stay in one of the corridors"), is encoded by its convex hull instead
  (:mod:`.hull`: the same binaries, a tighter relaxation);
* ``G[a,b]``: the child at every window step under the same literal (no binary; a state
  body arrives as "held on each planning segment" of the window, :mod:`.path`);
* ``F[a,b]``: a binary per window step, ``Σ_t' z_t' >= lit``;
* ``l U[a,b] r``: a binary ``s_t'`` per candidate ``t'`` with ``s_t' <= L(r, t')`` and
  ``s_t' <= g_t'``, where the continuous chain ``g_t' <= g_{t'-1}``, ``g_t' <= L(l, t')``
  says "``l`` held at every step of ``[t, t']``" — and, for the state part of ``l``,
  ``g_t' <= L(span, t' − 1)`` with ``span`` = "held on the path of the mission step
  before ``t'``" (:meth:`.nnf.NNFBuilder.held`), so it holds on the continuous
  ``[t, t']``; ``Σ s_t' >= lit``;
* ``R`` (the dual of ``U``, from ``¬U``): for every ``t'``, ``L(r, t') + h_t' >= lit``
  with the prefix-or ``h_t' <= h_{t'-1} + L(l, t')``.
* past time (:mod:`.nnf`), the same clauses looking back from ``t``, with the offsets
  that reach before step 0 dropped: ``H`` like ``G`` and ``O`` like ``F`` over the times
  ``t − lo .. t − hi``; ``l S r``: ``s_j <= L(r, t − j·step)``, ``s_j <= g_j`` with the
  chain ``g_1 <= L(l, t)``, ``g_j <= g_{j−1}``, ``g_j <= L(l, t − (j−1)·step)`` ("``l``
  at the mission steps of ``(t − j·step, t]``"; for its state part ``g_j <= L(span,
  t − j·step)``: on the path), ``Σ s_j >= lit``; its dual ``T`` (from ``¬S``):
  ``L(r, t − j·step) + h_j >= lit`` with ``h_0 = 0`` and ``h_j <= h_{j−1} +
  L(l, t − (j−1)·step)``.

``L(node, t)`` is the hash-consed literal of ``node`` at ``t`` (one per distinct
(subformula, time), shared by every parent: ``G[0,T] F[0,5] p`` needs ``T + 6`` binaries,
not ``6(T + 1)``). A literal only has to be binary when a disjunction counts it; the
others are continuous in [0, 1] (they are forced to 1 exactly when a parent needs them).
Required nodes are encoded once per time (re-requests are skipped). Window offsets past
the last planning step are never materialised (the flight ends there).

Just past 500 lines on purpose: ``Encoder`` is one class that encodes every node kind of
:mod:`.nnf` through one literal memo (one literal per subformula and time, above).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from stl_preflight.plan.bigm import big_m, row_range
from stl_preflight.plan.hull import HullBlock, Term, emit, hull_children, term_best
from stl_preflight.plan.model import INF, ModelBuilder
from stl_preflight.plan.nnf import Node

IntArray = NDArray[np.int64]
Array = NDArray[np.float64]

_EMPTY = np.zeros(0, dtype=np.int64)
_COUNTED = frozenset({"or", "F", "U", "R", "O", "S", "T", "true", "false"})
_PAST = frozenset({"O", "H", "S", "T"})


@dataclass
class _PredBlock:
    node: Node
    ts: IntArray
    lits: IntArray


@dataclass
class Encoder:
    """Encodes NNF nodes into ``builder`` over states ``x_index[t, i]`` (t = 0..N)."""

    builder: ModelBuilder
    x_index: IntArray
    _lit: dict[int, IntArray] = field(default_factory=dict)
    _is_bin: dict[int, NDArray[np.bool_]] = field(default_factory=dict)
    _done: dict[int, NDArray[np.bool_]] = field(default_factory=dict)
    _preds: list[_PredBlock] = field(default_factory=list)
    witnesses: list[tuple[IntArray, IntArray]] = field(default_factory=list)
    infeasible: list[str] = field(default_factory=list)
    rows_dropped: int = 0
    hull: bool = True
    _hulls: list[HullBlock] = field(default_factory=list)

    @property
    def horizon(self) -> int:
        """Last planning step ``N``."""
        return int(self.x_index.shape[0]) - 1

    # ------------------------------------------------------------------ helpers
    def _arr(self, store: dict[int, Any], uid: int, fill: object, dtype: type) -> Any:
        arr = store.get(uid)
        if arr is None:
            arr = np.full(self.horizon + 1, fill, dtype=dtype)
            store[uid] = arr
        return arr

    def literal(self, node: Node, ts: IntArray, binary: bool) -> IntArray:
        """The literal variables ``L(node, t)`` for each ``t`` in ``ts`` (created on demand).

        ``binary``: the caller counts the literal in a disjunction. The literal of a node
        that is itself encoded as "a sum of binaries >= its literal" (``or``, ``F``,
        ``U``, ``R``, ``true``, ``false``) stays continuous even then: any positive value
        already forces one of those binaries to 1, i.e. the node to hold.
        """
        if node.kind in _COUNTED:
            binary = False
        arr = self._arr(self._lit, node.uid, -1, np.int64)
        isb = self._arr(self._is_bin, node.uid, False, np.bool_)
        ut = np.unique(ts)
        missing = ut[arr[ut] < 0]
        if missing.size:
            new = self.builder.add_cols(missing.size, 0.0, 1.0, binary=binary)
            arr[missing] = new
            isb[missing] = binary
            self.enc(node, missing, new)
        if binary:
            upgrade = ut[~isb[ut]]
            if upgrade.size:
                self.builder.make_binary(arr[upgrade])
                isb[upgrade] = True
        return cast("IntArray", arr[ts])

    def _rows(
        self,
        row: IntArray,
        col: IntArray,
        val: Array,
        count: int,
        lo: Array | float,
        hi: Array | float,
    ) -> None:
        self.builder.add_rows(count, row, col, val, lo, hi)

    def mark_done(self, node: Node, ts: IntArray) -> None:
        """Record that ``node`` is already enforced (implied) at ``ts``: skip re-requests."""
        self._arr(self._done, node.uid, False, np.bool_)[ts] = True

    # ------------------------------------------------------------------ encoding
    def enc(self, node: Node, ts: IntArray, lits: IntArray) -> None:
        """Post "``lits[i]`` ⇒ ``node`` holds at ``ts[i]``" (``lits[i] < 0``: it must hold)."""
        ts = np.asarray(ts, dtype=np.int64)
        lits = np.asarray(lits, dtype=np.int64)
        if ts.size == 0:
            return
        req = lits < 0
        t_req = _EMPTY
        if req.any():
            done = self._arr(self._done, node.uid, False, np.bool_)
            t_req = np.unique(ts[req])
            t_req = t_req[~done[t_req]]
            done[t_req] = True
        c_ts, c_l = ts[~req], lits[~req]
        if c_ts.size > 1:
            pairs = np.unique(np.stack([c_ts, c_l], axis=1), axis=0)
            c_ts, c_l = pairs[:, 0], pairs[:, 1]
        ts = np.concatenate([t_req, c_ts])
        lits = np.concatenate([np.full(t_req.size, -1, dtype=np.int64), c_l])
        if ts.size == 0:
            return
        kind = node.kind
        if kind == "true":
            return
        if kind == "false":
            if t_req.size:
                self.infeasible.append("a required part of the formula is 'false'")
                self._rows(_EMPTY, _EMPTY, np.zeros(0), 1, 1.0, INF)
            if c_l.size:
                self.builder.set_upper(c_l, 0.0)
            return
        if kind == "lin":
            self._preds.append(_PredBlock(node, ts, lits))
            return
        if kind == "and":
            for child in node.args:
                self.enc(child, ts, lits)
            return
        if kind == "or":
            children = hull_children(node) if self.hull and t_req.size else None
            if children is not None:
                self._hull_or(node, t_req, children)
                ts, lits = c_ts, c_l
                if ts.size == 0:
                    return
            cols = np.stack([self.literal(c, ts, binary=True) for c in node.args], axis=1)
            self._at_least(cols, np.ones(cols.shape, dtype=bool), lits)
            return
        if kind in _PAST:
            self._past(node, ts, lits)
            return
        last = min(node.hi, self.horizon - int(ts.min()))  # later offsets are never valid
        offs = np.arange(node.lo, last + 1, node.step, dtype=np.int64)
        times = ts[:, None] + offs[None, :]
        valid = times <= self.horizon
        if kind == "G":
            self.enc(node.args[0], times[valid], np.broadcast_to(lits[:, None], times.shape)[valid])
            return
        if kind == "F":
            child = node.args[0]
            safe = np.where(valid, times, 0)
            self.literal(child, times[valid], binary=True)
            cols = self._lit[child.uid][safe]
            self._at_least(cols, valid, lits)
            self.witnesses.append((cols[valid], times[valid]))
            return
        if kind == "U":
            self._until(node, ts, lits)
            return
        if kind == "R":
            self._release(node, ts, lits)
            return
        raise ValueError(f"unknown NNF node kind {kind!r}")

    def _hull_or(self, node: Node, ts: IntArray, children: list[list[Term]]) -> None:
        """The required ``or`` at ``ts`` by its convex hull (:mod:`.hull`; rows at finalize).

        The child binaries become the children's literals at ``ts`` where they have none
        yet (``z_j = 1`` puts the state in child ``j``'s set), so other parents share them.
        """
        k = len(children)
        z = self.builder.add_cols(ts.size * k, 0.0, 1.0, binary=True).reshape(ts.size, k)
        for j, child in enumerate(node.args):
            arr = self._arr(self._lit, child.uid, -1, np.int64)
            isb = self._arr(self._is_bin, child.uid, False, np.bool_)
            free = arr[ts] < 0
            arr[ts[free]] = z[free, j]
            isb[ts[free]] = True
        self._hulls.append(HullBlock(node, ts, z, children))

    def _at_least(self, cols: IntArray, mask: NDArray[np.bool_], lits: IntArray) -> None:
        """Rows ``Σ_j cols[i, j] (where mask) >= lit_i`` (``>= 1`` where required)."""
        b = cols.shape[0]
        r_idx, c_idx = np.nonzero(mask)
        row = r_idx.astype(np.int64)
        col = cols[r_idx, c_idx]
        val = np.ones(col.shape[0])
        cond = lits >= 0
        cr = np.nonzero(cond)[0].astype(np.int64)
        row = np.concatenate([row, cr])
        col = np.concatenate([col, lits[cond]])
        val = np.concatenate([val, -np.ones(cr.size)])
        lo = np.where(cond, 0.0, 1.0)
        self._rows(row, col, val, b, lo, INF)

    def _chain(self, node: Node, ts: IntArray) -> tuple[IntArray, NDArray[np.bool_], IntArray]:
        """Mission-step offsets ``j·step`` (j = 0..hi/step) at each start: times and mask."""
        j_count = min(node.hi, self.horizon - int(ts.min())) // node.step + 1
        offs = np.arange(j_count, dtype=np.int64) * node.step
        times = ts[:, None] + offs[None, :]
        return times, times <= self.horizon, offs

    def _until(self, node: Node, ts: IntArray, lits: IntArray) -> None:
        left, right = node.args[:2]
        span = node.args[2] if len(node.args) > 2 else None  # left over one mission step
        times, valid, offs = self._chain(node, ts)
        safe = np.where(valid, times, 0)
        # g[i, j]: left held on [t_i, t_i + j·step] (continuously for its state part)
        g = np.full(times.shape, -1, dtype=np.int64)
        g[valid] = self.builder.add_cols(int(valid.sum()), 0.0, 1.0)
        # g <= L(left, t) at the samples (at the first one only when left is a state
        # formula: its span literals cover every later sample)
        at = valid.copy()
        if span is not None and left.state:
            at[:, 1:] = False
        self.literal(left, times[at], binary=False)
        l_lit = self._lit[left.uid][safe]
        self._le(g[at], l_lit[at])
        if span is not None:  # g[i, j] <= L(span, t_i + (j − 1)·step), j >= 1
            seg = valid[:, 1:]
            prev = times[:, :-1][seg]
            self.literal(span, prev, binary=False)
            self._le(g[:, 1:][seg], self._lit[span.uid][prev])
        # g[i, j] <= g[i, j-1]
        chain = valid[:, 1:]
        self._le(g[:, 1:][chain], g[:, :-1][chain])
        # selectors for t' in the window
        window = valid & (offs[None, :] >= node.lo)
        s = np.full(times.shape, -1, dtype=np.int64)
        s[window] = self.builder.add_cols(int(window.sum()), 0.0, 1.0, binary=True)
        self.literal(right, times[window], binary=False)
        r_lit = self._lit[right.uid][safe]
        self._le(s[window], r_lit[window])  # s <= L(right, t')
        self._le(s[window], g[window])  # s <= g(t')
        self._at_least(np.where(window, s, 0), window, lits)
        self.witnesses.append((s[window], times[window]))

    def _le(self, a: IntArray, b: IntArray) -> None:
        """Rows ``a_i − b_i <= 0``."""
        k = a.size
        if k == 0:
            return
        row = np.concatenate([np.arange(k), np.arange(k)])
        col = np.concatenate([a, b])
        val = np.concatenate([np.ones(k), -np.ones(k)])
        self._rows(row, col, val, k, -INF, 0.0)

    def _release(self, node: Node, ts: IntArray, lits: IntArray) -> None:
        left, right = node.args  # already negated: r(t') or left somewhere in [t, t']
        times, valid, offs = self._chain(node, ts)
        safe = np.where(valid, times, 0)
        self.literal(left, times[valid], binary=True)
        l_lit = self._lit[left.uid][safe]
        h = np.full(times.shape, -1, dtype=np.int64)
        h[valid] = self.builder.add_cols(int(valid.sum()), 0.0, 1.0)
        # h[i, 0] <= L(left, t_i); h[i, j] <= h[i, j-1] + L(left, t_ij)
        vi, vj = np.nonzero(valid)
        k = vi.size
        first = vj == 0
        prev = np.where(first, -1, h[vi, np.maximum(vj - 1, 0)])
        row = np.concatenate([np.arange(k), np.arange(k), np.nonzero(~first)[0]])
        col = np.concatenate([h[vi, vj], l_lit[vi, vj], prev[~first]])
        val = np.concatenate([np.ones(k), -np.ones(k), -np.ones(int((~first).sum()))])
        self._rows(row, col, val, k, -INF, 0.0)
        window = valid & (offs[None, :] >= node.lo)
        self.literal(right, times[window], binary=True)
        r_lit = self._lit[right.uid][safe]
        wi, wj = np.nonzero(window)
        kw = wi.size
        cond = lits[wi] >= 0
        row = np.concatenate([np.arange(kw), np.arange(kw), np.nonzero(cond)[0]])
        col = np.concatenate([r_lit[wi, wj], h[wi, wj], lits[wi][cond]])
        val = np.concatenate([np.ones(kw), np.ones(kw), -np.ones(int(cond.sum()))])
        self._rows(row, col, val, kw, np.where(cond, 0.0, 1.0), INF)

    # ------------------------------------------------------------------ past time
    def _back(self, node: Node, ts: IntArray) -> tuple[IntArray, NDArray[np.bool_], IntArray]:
        """Look-back offsets ``j·step`` (j = 0..hi/step) at each time: ``t − j·step``, mask >= 0."""
        j_count = min(node.hi, int(ts.max())) // node.step + 1
        offs = np.arange(j_count, dtype=np.int64) * node.step
        times = ts[:, None] - offs[None, :]
        return times, times >= 0, offs

    def _past(self, node: Node, ts: IntArray, lits: IntArray) -> None:
        kind = node.kind
        times, valid, offs = self._back(node, ts)
        window = valid & (offs[None, :] >= node.lo)
        if kind == "H":
            child = node.args[0]
            self.enc(child, times[window], np.broadcast_to(lits[:, None], times.shape)[window])
            return
        if kind == "O":
            child = node.args[0]
            safe = np.where(window, times, 0)
            self.literal(child, times[window], binary=True)
            self._at_least(self._lit[child.uid][safe], window, lits)
            return
        if kind == "S":
            self._since(node, times, valid, window, lits)
            return
        self._trigger(node, times, valid, window, lits)

    def _since(
        self,
        node: Node,
        times: IntArray,
        valid: NDArray[np.bool_],
        window: NDArray[np.bool_],
        lits: IntArray,
    ) -> None:
        left, right = node.args[:2]
        span = node.args[2] if len(node.args) > 2 else None  # left over one mission step
        safe = np.where(valid, times, 0)
        # g[i, j] (j >= 1): left held on (t_i − j·step, t_i]; column 0 is unused (nothing)
        g = np.full(times.shape, -1, dtype=np.int64)
        chain = valid.copy()
        chain[:, 0] = False
        g[chain] = self.builder.add_cols(int(chain.sum()), 0.0, 1.0)
        # g[i, j] <= L(left, t_i − (j − 1)·step): the sample just after t' (all but the
        # first one covered by the spans when left is a state formula)
        at = chain.copy()
        if span is not None and left.state:
            at[:, 2:] = False
        prev = np.zeros(times.shape, dtype=np.int64)
        prev[:, 1:] = safe[:, :-1]
        self.literal(left, prev[at], binary=False)
        self._le(g[at], self._lit[left.uid][prev[at]])
        if span is not None:  # g[i, j] <= L(span, t_i − j·step): on the path of that step
            self.literal(span, times[chain], binary=False)
            self._le(g[chain], self._lit[span.uid][times[chain]])
        link = chain.copy()
        link[:, 1] = False  # g[i, j] <= g[i, j − 1] for j >= 2
        shifted = np.zeros(times.shape, dtype=np.int64)
        shifted[:, 1:] = g[:, :-1]
        self._le(g[link], shifted[link])
        s = np.full(times.shape, -1, dtype=np.int64)
        s[window] = self.builder.add_cols(int(window.sum()), 0.0, 1.0, binary=True)
        self.literal(right, times[window], binary=False)
        r_lit = self._lit[right.uid][safe]
        self._le(s[window], r_lit[window])  # s <= L(right, t')
        later = window & chain
        self._le(s[later], g[later])  # s <= g(t') for t' < t
        self._at_least(np.where(window, s, 0), window, lits)

    def _trigger(
        self,
        node: Node,
        times: IntArray,
        valid: NDArray[np.bool_],
        window: NDArray[np.bool_],
        lits: IntArray,
    ) -> None:
        left, right = node.args  # already negated: r(t') or left somewhere in (t', t]
        safe = np.where(valid, times, 0)
        chain = valid.copy()
        chain[:, 0] = False
        h = np.full(times.shape, -1, dtype=np.int64)
        h[chain] = self.builder.add_cols(int(chain.sum()), 0.0, 1.0)
        prev = np.zeros(times.shape, dtype=np.int64)
        prev[:, 1:] = safe[:, :-1]
        self.literal(left, prev[chain], binary=True)
        l_lit = self._lit[left.uid][prev]
        # h[i, 1] <= L(left, t_i); h[i, j] <= h[i, j − 1] + L(left, t_i − (j − 1)·step)
        vi, vj = np.nonzero(chain)
        k = vi.size
        first = vj == 1
        before = np.where(first, -1, h[vi, np.maximum(vj - 1, 0)])
        row = np.concatenate([np.arange(k), np.arange(k), np.nonzero(~first)[0]])
        col = np.concatenate([h[vi, vj], l_lit[vi, vj], before[~first]])
        val = np.concatenate([np.ones(k), -np.ones(k), -np.ones(int((~first).sum()))])
        self._rows(row, col, val, k, -INF, 0.0)
        # every t' of the window: L(right, t') + h(t') >= lit (h = 0 at t' = t)
        self.literal(right, times[window], binary=True)
        r_lit = self._lit[right.uid][safe]
        wi, wj = np.nonzero(window)
        kw = wi.size
        has_h = wj >= 1
        cond = lits[wi] >= 0
        row = np.concatenate([np.arange(kw), np.nonzero(has_h)[0], np.nonzero(cond)[0]])
        col = np.concatenate([r_lit[wi, wj], h[wi, wj][has_h], lits[wi][cond]])
        val = np.concatenate([np.ones(kw), np.ones(int(has_h.sum())), -np.ones(int(cond.sum()))])
        self._rows(row, col, val, kw, np.where(cond, 0.0, 1.0), INF)

    # ------------------------------------------------------------------ predicates
    def finalize(self, r_col: int, r_lo: float, r_cap: float) -> float:
        """Post every predicate row with its tight M; returns the robustness bound used.

        ``r`` (column ``r_col``) is the robustness variable (``r_lo = r_cap = margin``
        when it is fixed). Its upper bound is tightened to what any satisfying plan can
        reach: no more than ``b − min(a·x)`` of any required row, and no more than the
        largest such value of any row.
        """
        col_lo, col_hi = self.builder.col_bounds()
        prepared = []
        r_req = INF
        r_any = -INF
        for blk in self._preds:
            idx = np.array([i for i, _ in blk.node.coeffs], dtype=np.int64)
            a = np.array([c for _, c in blk.node.coeffs], dtype=float)
            cols = (
                self.x_index[blk.ts][:, idx]
                if idx.size
                else np.zeros((blk.ts.size, 0), dtype=np.int64)
            )
            vals = np.broadcast_to(a, cols.shape)
            mn, mx = row_range(cols, vals, col_lo, col_hi)
            if blk.node.robust:
                best = blk.node.b - mn
                req = blk.lits < 0
                if req.any():
                    r_req = min(r_req, float(best[req].min()))
                r_any = max(r_any, float(best.max()))
            prepared.append((blk, cols, vals, mn, mx))
        for hb in self._hulls:
            for terms in hb.children:
                r_any = max(r_any, term_best(terms, hb.ts, self.x_index, col_lo, col_hi))
        r_hi = min(r_cap, r_req, r_any) if r_any > -INF else r_lo
        r_hi = max(r_hi, r_lo)
        for blk, cols, vals, mn, mx in prepared:
            rc = 1.0 if blk.node.robust else 0.0
            b = blk.node.b
            req = blk.lits < 0
            m = big_m(mx, np.full(mx.shape, b), rc, r_hi)
            never = mn + rc * r_lo - b > 1e-9
            keep_req = req & (m > 1e-12)
            keep_cond = (~req) & (m > 1e-12) & ~never
            dead = (~req) & never
            if dead.any():
                self.builder.set_upper(blk.lits[dead], 0.0)
            if (req & never).any():
                self.infeasible.append(
                    f"a required predicate can never hold within the bounds (b={b:g})"
                )
            self.rows_dropped += int(req.sum() - keep_req.sum() + (~req).sum() - keep_cond.sum())
            keep = keep_req | keep_cond
            rows = int(keep.sum())
            if rows == 0:
                continue
            kc = cols[keep]
            kv = vals[keep]
            k = kc.shape[1]
            row = np.repeat(np.arange(rows), k)
            col = kc.ravel()
            val = kv.ravel().copy()
            hi = np.full(rows, b)
            if rc:
                row = np.concatenate([row, np.arange(rows)])
                col = np.concatenate([col, np.full(rows, r_col)])
                val = np.concatenate([val, np.ones(rows)])
            cond = ~req[keep]
            mk = m[keep]
            ci = np.nonzero(cond)[0]
            row = np.concatenate([row, ci])
            col = np.concatenate([col, blk.lits[keep][cond]])
            val = np.concatenate([val, mk[cond]])
            hi = hi + np.where(cond, mk, 0.0)
            self._rows(row, col, val, rows, -INF, hi)
        self._preds.clear()
        for hb in self._hulls:
            emit(self.builder, hb, self.x_index, col_lo, col_hi, r_col, r_lo, r_hi)
        self._hulls.clear()
        return r_hi
