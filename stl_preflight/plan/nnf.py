"""STL → negation normal form over planning steps, hash-consed: the encoder's input.

Every :class:`Node` is interned (one object per distinct subformula), so identical
subformulas share one ``uid`` and the encoder shares their binaries. Node kinds:

* ``lin``: ``Σ coef·state <= b`` (robustness ``b − Σ coef·state``). ``robust`` rows get
  the margin / robustness variable; rows of an equality or of a polyhedral approximation
  (whose margin is already built in) do not.
* ``true`` / ``false``; ``and`` / ``or`` (flattened, deduplicated, constants folded).
* ``G``/``F`` over fine-step offsets ``lo, lo+step, …, hi`` (``step`` = planning substeps
  per mission step, so the STL is sampled at mission steps).
* ``U`` (``left U right``: right at some ``t'``, left at every mission step of
  ``[t, t']``, as in :mod:`stl_preflight.stl.robustness`) and its dual ``R``
  (from ``¬U``: at every ``t'`` of the window, ``right(t')`` or ``left`` at some step of
  ``[t, t']``; the children of ``R`` are already negated).

* past time, over look-back offsets (the node at ``t`` reads ``t − lo, t − lo − step,
  …, t − hi``; offsets before step 0 drop out, :mod:`stl_preflight.stl.robustness`): ``O``
  (once, like ``F``), ``H`` (historically, like ``G``), ``S`` (``left S right``: right
  at some ``t' = t − j·step`` of the window, left at the mission steps of ``(t', t]``)
  and its dual ``T`` (trigger, from ``¬S``: at every ``t'`` of the window, ``right(t')``
  or ``left`` at some step of ``(t', t]``; children already negated). ``¬O = H¬``,
  ``¬H = O¬``. The state part of an ``H`` body and of an ``S``'s left side holds on the
  continuous path like that of ``G`` and ``U``.

Time windows are intersected with the flight ``[0, horizon_steps]`` (an empty ``F``/``U``
is ``false``, an empty ``G``/``R`` ``true``). The state part of a ``G`` body and of a
``U``'s left side must hold on the continuous path: :meth:`NNFBuilder.held` rewrites it
as "held on a planning segment" through the segment's Bernstein control points (the
proof is in :mod:`.path`), and ``G[a,b]`` then spans the segments ``a·s .. b·s − 1``.
Temporal subformulas (and an ``or`` that mixes them with state formulas) are read at
mission samples, as are ``F`` and the right side of ``U``. Negations (``F ¬φ`` from
``¬G φ``, ``R`` from ``¬U``) are met at a sample, which implies them on the path.

The outer (relaxed) model, ``continuous`` off, must contain every plan the path
semantics accepts: a state left side of ``U``/``S`` is judged on the path, so its
negation in ``R``/``T`` may be met only between samples, where that model cannot look;
there ``R``/``T`` drop it (``R`` holds, ``T`` keeps ``right`` at ``t`` when the window
starts at 0) rather than require it at a sample.

Negation is pushed to the predicates: ``¬(a·x <= b)`` is ``−a·x <= −b`` (robustness
``a·x − b``, exactly the negated robustness), ``¬(p == q)`` is ``p < q ∨ p > q``.
Nonlinear predicates get an *inner* polyhedral approximation (see :mod:`.nonlinear`).

One module past 500 lines on purpose: ``NNFBuilder`` is one hash-consing builder whose
simplifications (constant folding, flattening, window clipping, the continuous-path
rewrite of held state parts) must all see the same interning table to share nodes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from stl_preflight.errors import SpecError
from stl_preflight.plan.nonlinear import Approximation, approximate
from stl_preflight.plan.path import Segment
from stl_preflight.stl.ast import (
    Always,
    And,
    BinOp,
    BoolConst,
    Eventually,
    Formula,
    Historically,
    Not,
    Once,
    Or,
    Predicate,
    Ref,
    Since,
    TimeUnit,
    Until,
    linear_form,
    past_steps,
)

FutureKind = Literal["G", "F", "U", "R"]
PastKind = Literal["O", "H", "S", "T"]
NodeKind = Literal["lin", "true", "false", "and", "or", FutureKind, PastKind]
"""The node kinds of the module docstring (``R``/``T``: the duals of ``U``/``S``)."""


@dataclass(frozen=True, eq=False)
class Node:
    """An interned NNF node (compare by identity; ``uid`` indexes the encoder's memo)."""

    kind: NodeKind
    uid: int
    args: tuple[Node, ...] = ()
    lo: int = 0
    hi: int = 0
    step: int = 1
    coeffs: tuple[tuple[int, float], ...] = ()  # (state index, coefficient)
    b: float = 0.0
    robust: bool = True
    state: bool = True  # no temporal operator below (derived at interning)


_STATE_KINDS = frozenset({"lin", "and", "or", "true", "false"})


def is_state(node: Node) -> bool:
    """``node`` has no temporal operator (a condition on the state at one time)."""
    return node.state


@dataclass
class NNFBuilder:
    """Converts AST formulas to interned NNF nodes for one planning problem.

    ``state_names``: the model's state variables (predicate variables must be among them);
    ``substeps``: planning steps per mission step; ``margin``: the robustness margin that
    nonlinear approximations build in.
    """

    state_names: Sequence[str]
    time_unit: TimeUnit
    time_step_s: float
    horizon_steps: int
    substeps: int = 1
    margin: float = 0.0
    segment: Segment | None = None
    continuous: bool = True  # False: every requirement at samples only (a relaxation)
    approximations: list[Approximation] = field(default_factory=list)
    past_horizon: list[str] = field(default_factory=list)  # windows that cannot be met
    has_equality: bool = False
    _table: dict[tuple[object, ...], Node] = field(default_factory=dict)
    _memo: dict[tuple[int, bool], Node] = field(default_factory=dict)
    _keep: list[Formula] = field(default_factory=list)  # keeps memoised ids alive
    _held: dict[int, Node] = field(default_factory=dict)

    # ------------------------------------------------------------------ interning
    def _node(self, kind: NodeKind, **fields: object) -> Node:
        args = fields.get("args", ())
        key = (
            kind,
            tuple(a.uid for a in args),  # type: ignore[attr-defined]
            fields.get("lo", 0),
            fields.get("hi", 0),
            fields.get("step", 1),
            fields.get("coeffs", ()),
            fields.get("b", 0.0),
            fields.get("robust", True),
        )
        hit = self._table.get(key)
        if hit is None:
            fields["state"] = kind in _STATE_KINDS and all(a.state for a in args)  # type: ignore[attr-defined]
            hit = Node(kind=kind, uid=len(self._table), **fields)  # type: ignore[arg-type]
            self._table[key] = hit
        return hit

    def true(self) -> Node:
        return self._node("true")

    def false(self) -> Node:
        return self._node("false")

    def lin(self, coeffs: dict[int, float], b: float, robust: bool = True) -> Node:
        items = tuple(sorted((i, float(c)) for i, c in coeffs.items() if c != 0.0))
        return self._node("lin", coeffs=items, b=float(b), robust=robust)

    def conj(self, args: Sequence[Node]) -> Node:
        flat: list[Node] = []
        seen: set[int] = set()
        for a in args:
            for c in a.args if a.kind == "and" else (a,):
                if c.kind == "false":
                    return self.false()
                if c.kind == "true" or c.uid in seen:
                    continue
                seen.add(c.uid)
                flat.append(c)
        if not flat:
            return self.true()
        if len(flat) == 1:
            return flat[0]
        return self._node("and", args=tuple(flat))

    def disj(self, args: Sequence[Node]) -> Node:
        flat: list[Node] = []
        seen: set[int] = set()
        for a in args:
            for c in a.args if a.kind == "or" else (a,):
                if c.kind == "true":
                    return self.true()
                if c.kind == "false" or c.uid in seen:
                    continue
                seen.add(c.uid)
                flat.append(c)
        if not flat:
            return self.false()
        if len(flat) == 1:
            return flat[0]
        return self._node("or", args=tuple(flat))

    def temporal(self, kind: FutureKind, lo: int, hi: int, *args: Node) -> Node:
        """``kind[lo, hi]`` over mission steps, clipped to the flight ``[0, horizon_steps]``.

        The window is intersected with ``[0, H]`` (no offset past the horizon can be met):
        an empty ``G``/``R`` holds, an empty ``F``/``U`` fails. The state part of a ``G``
        body and of a ``U``'s left side must hold on the continuous path (:meth:`held`).
        """
        s = self.substeps
        if lo > self.horizon_steps and kind in ("F", "U"):
            self.past_horizon.append(
                f"{kind}[{lo},{hi}] starts {lo - self.horizon_steps} steps after the flight ends "
                f"(horizon_steps={self.horizon_steps}): it can never be met"
            )
        hi = min(hi, self.horizon_steps)
        if lo > hi:  # empty window: G → true, F/U → false, R → true
            return self.true() if kind in ("G", "R") else self.false()
        if kind in ("G", "F"):
            (arg,) = args
            if arg.kind in ("true", "false"):
                return arg
            if kind == "G":
                return self._always(lo, hi, arg)
            if lo == hi and lo == 0:
                return arg
            return self._node(kind, args=(arg,), lo=lo * s, hi=hi * s, step=s)
        left, right = args
        if kind == "R" and not self.continuous and is_state(left):
            # as for T (:meth:`past`): the negated state left side of ¬U may be met only
            # between samples; the outer model must not require it at a sample
            return self.true()
        if kind == "U" and left.kind == "true":
            return self.temporal("F", lo, hi, right)
        if kind == "R" and left.kind == "false":
            return self.temporal("G", lo, hi, right)
        if kind == "U" and self.continuous:
            state, _ = self._split(left)
            if state is not None:  # left over every planning segment of a mission step
                span = self._over(0, s - 1, self.held(state))
                return self._node("U", args=(left, right, span), lo=lo * s, hi=hi * s, step=s)
        return self._node(kind, args=(left, right), lo=lo * s, hi=hi * s, step=s)

    def past(self, kind: PastKind, lo: int, hi: int | None, *args: Node) -> Node:
        """Past-time ``kind[lo, hi]`` (``O``, ``H``, ``S``, ``T``) over look-back mission steps.

        ``hi`` None (an omitted interval) and any ``hi`` past the horizon read back to step
        0: no node is evaluated after the horizon, so ``hi = horizon_steps`` already reaches
        the start. A window that starts after the horizon is empty at every step: ``O``/``S``
        fail, ``H``/``T`` hold. Offsets before step 0 are dropped by the encoder.
        """
        s = self.substeps
        hi = self.horizon_steps if hi is None else min(hi, self.horizon_steps)
        if lo > hi:
            return self.true() if kind in ("H", "T") else self.false()
        if kind in ("O", "H"):
            (arg,) = args
            if arg.kind in ("true", "false") or lo == hi == 0:
                return arg
            if kind == "O":
                return self._node("O", args=(arg,), lo=lo * s, hi=hi * s, step=s)
            return self._historically(lo, hi, arg)
        left, right = args
        if kind == "T" and not self.continuous and is_state(left):
            # A state left side is judged on the path (the monitor's gaps), so its negation
            # may be met between samples, where the outer (relaxed) model cannot see it:
            # drop it (T with left ``true``) so that the relaxation stays implied by every
            # accepted plan. What remains is the window's t' = t: ``right`` at t if lo = 0.
            return right if lo == 0 else self.true()
        if kind == "S" and left.kind == "true":
            return self.past("O", lo, hi, right)
        if kind == "T" and left.kind == "false":
            return self.past("H", lo, hi, right)
        if kind == "S" and self.continuous:
            state, _ = self._split(left)
            if state is not None:  # left over the planning segments of each mission step
                span = self._over(0, s - 1, self.held(state))
                return self._node("S", args=(left, right, span), lo=lo * s, hi=hi * s, step=s)
        return self._node(kind, args=(left, right), lo=lo * s, hi=hi * s, step=s)

    def _historically(self, lo: int, hi: int, arg: Node) -> Node:
        """``H[lo, hi] arg`` (mission steps): the state part on the continuous path.

        The continuous window ``[t − hi·Δ, t − lo·Δ]`` is the planning segments that start
        at ``t − k`` for ``k = lo·s + 1 .. hi·s`` (each with both of its end samples); a
        one-sample window is the sample. The temporal part is read at mission steps.
        """
        s = self.substeps
        if not self.continuous:
            return self._node("H", args=(arg,), lo=lo * s, hi=hi * s, step=s)
        state, temporal = self._split(arg)
        parts: list[Node] = []
        if state is not None:
            if lo == hi:
                parts.append(self._node("H", args=(state,), lo=lo * s, hi=lo * s, step=1))
            else:
                held = self.held(state)
                parts.append(self._node("H", args=(held,), lo=lo * s + 1, hi=hi * s, step=1))
        if temporal is not None:
            parts.append(self._node("H", args=(temporal,), lo=lo * s, hi=hi * s, step=s))
        return self.conj(parts)

    # ------------------------------------------------------------------ continuous path
    def _over(self, lo: int, hi: int, arg: Node) -> Node:
        """``G`` over planning-step offsets ``lo..hi`` (step 1) without simplification loops."""
        if arg.kind in ("true", "false") or lo == hi == 0:
            return arg
        return self._node("G", args=(arg,), lo=lo, hi=hi, step=1)

    def _split(self, node: Node) -> tuple[Node | None, Node | None]:
        """``(state part, temporal part)`` of ``node`` (a conjunction is split by child)."""
        if is_state(node):
            return node, None
        if node.kind == "and":
            st = [c for c in node.args if is_state(c)]
            tp = [c for c in node.args if not is_state(c)]
            return (self.conj(st) if st else None), self.conj(tp)
        return None, node

    def _always(self, lo: int, hi: int, arg: Node) -> Node:
        """``G[lo, hi] arg`` (mission steps): the state part on the continuous path.

        The continuous interval ``[lo·Δ, hi·Δ]`` is the planning segments
        ``lo·s .. hi·s − 1`` (each with both of its end samples); a one-sample window is
        the sample. The temporal part is sampled at mission steps as before. Without
        ``continuous`` all of it is read at the mission steps only (implied by the path).
        """
        s = self.substeps
        if not self.continuous:
            if lo == hi == 0:
                return arg
            return self._node("G", args=(arg,), lo=lo * s, hi=hi * s, step=s)
        state, temporal = self._split(arg)
        parts: list[Node] = []
        if state is not None:
            if lo == hi:
                parts.append(self._over(lo * s, lo * s, state))
            else:
                parts.append(self._over(lo * s, hi * s - 1, self.held(state)))
        if temporal is not None:
            if lo == hi and lo == 0:
                parts.append(temporal)
            else:
                parts.append(self._node("G", args=(temporal,), lo=lo * s, hi=hi * s, step=s))
        return self.conj(parts)

    def held(self, node: Node) -> Node:
        """ "``node`` holds on the whole segment from planning step ``t`` to ``t + 1``".

        ``node`` is a state formula (``lin``/``and``/``or``). Each predicate is replaced
        by the predicates of its segment's Bernstein control points (:class:`Segment`);
        ``and``/``or`` are kept, so a disjunct (an obstacle face) is chosen once per
        segment and then holds at all of its control points. At the last planning step
        (no segment after it) the offsets past the horizon drop out and the sample is left.
        Without ``continuous``: ``node`` itself (at the segment's first sample).
        """
        if not self.continuous:
            return node
        hit = self._held.get(node.uid)
        if hit is not None:
            return hit
        k = node.kind
        if k == "lin":
            out = self._held_lin(node)
        elif k == "and":
            out = self.conj([self.held(c) for c in node.args])
        elif k == "or":
            out = self.disj([self.held(c) for c in node.args])
        else:
            out = node
        self._held[node.uid] = out
        return out

    def _held_lin(self, p: Node) -> Node:
        ends = self._node("G", args=(p,), lo=0, hi=1, step=1)  # P0 = x[t], P2 = x[t+1]
        seg = self.segment
        if seg is None or not seg.velocity:
            return ends  # straight segments: the ends are the control points
        a = dict(p.coeffs)
        vel = seg.velocity
        pos = {i: c for i, c in a.items() if i in vel}
        if not pos:
            return ends  # velocities are linear in time: the ends suffice
        h = 0.5 * seg.dt_s
        mixed = any(i not in vel for i in a)
        # middle control point written at t+1: a_p·(p − v·Δt/2) + a_v·v, v at t+1
        back = dict(a)
        for i, c in pos.items():
            back[vel[i]] = back.get(vel[i], 0.0) - c * h
        parts = [ends, self._node("G", args=(self.lin(back, p.b, p.robust),), lo=1, hi=1, step=1)]
        if mixed:  # and at t: a_p·(p + v·Δt/2) + a_v·v; the middle one is their mean
            fwd = dict(a)
            for i, c in pos.items():
                fwd[vel[i]] = fwd.get(vel[i], 0.0) + c * h
            parts.append(self.lin(fwd, p.b, p.robust))
        return self.conj(parts)

    # ------------------------------------------------------------------ conversion
    def convert(self, f: Formula, negate: bool = False) -> Node:
        key = (id(f), negate)
        hit = self._memo.get(key)
        if hit is not None:
            return hit
        out = self._convert(f, negate)
        self._memo[key] = out
        self._keep.append(f)
        return out

    def _steps(self, f: Always | Eventually | Until) -> tuple[int, int]:
        return f.interval.to_steps(self.time_unit, self.time_step_s, self.horizon_steps)

    def _convert(self, f: Formula, neg: bool) -> Node:
        if isinstance(f, BoolConst):
            return self.true() if f.value != neg else self.false()
        if isinstance(f, Ref):
            return self.convert(f.body, neg)
        if isinstance(f, Not):
            return self.convert(f.arg, not neg)
        if isinstance(f, Predicate):
            return self._predicate(f, neg)
        if isinstance(f, And):
            parts = [self.convert(a, neg) for a in f.args]
            return self.disj(parts) if neg else self.conj(parts)
        if isinstance(f, Or):
            parts = [self.convert(a, neg) for a in f.args]
            return self.conj(parts) if neg else self.disj(parts)
        if isinstance(f, Always):
            lo, hi = self._steps(f)
            return self.temporal("F" if neg else "G", lo, hi, self.convert(f.arg, neg))
        if isinstance(f, Eventually):
            lo, hi = self._steps(f)
            return self.temporal("G" if neg else "F", lo, hi, self.convert(f.arg, neg))
        if isinstance(f, Until):
            lo, hi = self._steps(f)
            left = self.convert(f.left, neg)
            right = self.convert(f.right, neg)
            # ¬(l U r) = for all t' in W: ¬r(t') or ¬l somewhere in [t, t']
            return self.temporal("R" if neg else "U", lo, hi, left, right)
        if isinstance(f, (Once, Historically)):
            lo, phi = past_steps(f.interval, self.time_unit, self.time_step_s, self.horizon_steps)
            kind: PastKind = "O" if isinstance(f, Once) != neg else "H"  # ¬O = H¬, ¬H = O¬
            return self.past(kind, lo, phi, self.convert(f.arg, neg))
        if isinstance(f, Since):
            lo, phi = past_steps(f.interval, self.time_unit, self.time_step_s, self.horizon_steps)
            left = self.convert(f.left, neg)
            right = self.convert(f.right, neg)
            # ¬(l S r) = for all t' in W: ¬r(t') or ¬l somewhere in (t', t]
            return self.past("T" if neg else "S", lo, phi, left, right)
        raise TypeError(f"not an STL formula node: {f!r}")

    def _predicate(self, p: Predicate, neg: bool) -> Node:
        g = BinOp("-", p.lhs, p.rhs)  # lhs − rhs
        form = linear_form(g)
        if form is None:
            return self._nonlinear(p, neg)
        coeffs_by_name, const = form
        coeffs = self._index(coeffs_by_name, p)
        if p.op == "==":
            self.has_equality = True
            minus = {i: -c for i, c in coeffs.items()}
            if neg:  # |lhs − rhs| > 0: lhs − rhs > 0 or lhs − rhs < 0 (robust: |g|)
                return self.disj([self.lin(minus, const), self.lin(coeffs, -const)])
            # lhs − rhs <= 0 and >= 0, no margin (robustness −|g| is never positive)
            return self.conj(
                [self.lin(coeffs, -const, robust=False), self.lin(minus, const, robust=False)]
            )
        le_form = p.op in ("<=", "<")
        if le_form != neg:  # lhs − rhs <= 0  ⇔  Σc·x <= −const
            return self.lin(coeffs, -const)
        return self.lin({i: -c for i, c in coeffs.items()}, const)

    def _index(self, coeffs_by_name: dict[str, float], p: Predicate) -> dict[int, float]:
        out: dict[int, float] = {}
        for name, c in coeffs_by_name.items():
            if name not in self.state_names:
                raise SpecError(
                    f"the predicate reads {name!r}, which is not a state variable of the planned vehicle",
                    expected=f"one of {', '.join(self.state_names)}",
                    fix=f"write the predicate over {', '.join(self.state_names)}",
                    where="atomic_predicates",
                    code="unknown_variable",
                )
            out[self.state_names.index(name)] = c
        return out

    def _nonlinear(self, p: Predicate, neg: bool) -> Node:
        approx = approximate(p, neg, list(self.state_names), self.margin)
        self.approximations.append(approx)
        halfplanes = [self.lin(dict(c), b, robust=False) for c, b in approx.halfplanes]
        if approx.kind == "empty":
            return self.false()
        if approx.kind == "all":
            return self.true()
        return self.conj(halfplanes) if approx.kind == "inside" else self.disj(halfplanes)


def robustness_bound(
    node: Node,
    lo: Sequence[float] | np.ndarray,
    hi: Sequence[float] | np.ndarray,
    memo: dict[int, float] | None = None,
) -> float:
    """An upper bound on the robustness of ``node`` for any state in the box ``[lo, hi]``.

    ``lin``: ``b − min_box(a·x)`` (``+inf`` for rows without margin); ``and``/``G``: min
    of the children; ``or``/``F``/``O``: max; ``U``: ``min(left, right)``; ``R``:
    ``max(left, right)``; ``S``: ``right``; ``H``/``T``: ``+inf`` (vacuous before their
    window reaches step 0); in an ``and``, two rows with opposite normals (``a·x <= b1``,
    ``−a·x <= b2``: a slab, e.g. a box's sides) give ``r <= (b1 + b2) / 2``. A plan's robustness variable can never exceed the bound of the
    conjunction it must satisfy, so this caps ``r`` (and tightens every big-M).
    """
    memo = {} if memo is None else memo
    hit = memo.get(node.uid)
    if hit is not None:
        return hit
    k = node.kind
    if k == "lin":
        if not node.robust:
            out = float("inf")
        else:
            mn = sum(c * (lo[i] if c >= 0 else hi[i]) for i, c in node.coeffs)
            out = node.b - mn
    elif k == "true":
        out = float("inf")
    elif k == "false":
        out = float("-inf")
    else:
        vals = [robustness_bound(a, lo, hi, memo) for a in node.args]
        if k in ("H", "T"):  # past: may be vacuous (window before step 0), then true
            out = float("inf")
        elif k == "S":  # right at some t'; left is not needed when t' = t
            out = vals[1]
        else:
            out = min(vals) if k in ("and", "G", "U") else max(vals)  # or, F, R, O: max
        if k == "and":
            out = min(out, _opposite_pairs(node))
    memo[node.uid] = out
    return out


def _opposite_pairs(node: Node) -> float:
    rows = [(dict(c.coeffs), c.b) for c in node.args if c.kind == "lin" and c.robust and c.coeffs]
    out = float("inf")
    for i in range(len(rows)):
        ai, bi = rows[i]
        for j in range(i + 1, len(rows)):
            aj, bj = rows[j]
            if ai.keys() == aj.keys() and all(abs(ai[k] + aj[k]) <= 1e-12 for k in ai):
                out = min(out, 0.5 * (bi + bj))
    return out
