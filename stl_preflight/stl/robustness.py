"""Quantitative (robustness) semantics of STL over a sampled trajectory.

The standard space-robustness of Donzé & Maler (the paper's eqs. 4-7), on integer steps
``0..N-1`` of a signal, returned at *every* step ``t``:

* ``lhs <= rhs`` (or ``<``): ``rho = rhs - lhs``; ``lhs >= rhs`` (or ``>``):
  ``rho = lhs - rhs`` (strict and non-strict comparisons have the same robustness);
  ``lhs == rhs``: ``rho = -|lhs - rhs|``. Expressions may be nonlinear (``vx^2 + vy^2``);
  they are evaluated elementwise with numpy.
* ``true`` → ``+inf``, ``false`` → ``-inf``; ``Ref`` → its body.
* ``!φ`` → ``-rho(φ)``; ``φ1 ∧ … ∧ φn`` → ``min``; ``φ1 ∨ … ∨ φn`` → ``max``.
* ``G[a,b] φ``: ``rho(t) = min_{t' ∈ [t+a, t+b]} rho(φ, t')``.
* ``F[a,b] φ``: ``rho(t) = max_{t' ∈ [t+a, t+b]} rho(φ, t')``.
* ``φ1 U[a,b] φ2``:
  ``rho(t) = max_{t' ∈ [t+a, t+b]} min(rho(φ2, t'), min_{t'' ∈ [t, t']} rho(φ1, t''))``.
* Past time (Donzé & Maler's past operators; rtamt's discrete-time semantics), over the
  window ``P = [t-b, t-a] ∩ [0, t]`` of what has happened (an omitted interval is
  ``[0, ∞)``: back to the start, see :func:`~stl_preflight.stl.ast.past_steps`):
  ``O[a,b] φ``: ``max_{t' ∈ P} rho(φ, t')``; ``H[a,b] φ``: ``min_{t' ∈ P} rho(φ, t')``;
  ``φ1 S[a,b] φ2``: ``max_{t' ∈ P} min(rho(φ2, t'), min_{t'' ∈ (t', t]} rho(φ1, t''))``
  (``φ1`` from just after ``t'``; at ``t' = t`` that minimum is empty, ``+inf``).
  An empty ``P`` (``t < a``) gives ``O``/``S → -inf`` and ``H → +inf``.

Intervals are inclusive step ranges from :meth:`Interval.to_steps` (``hi=None`` is the
mission horizon ``horizon_steps``).

**Clipping.** A window that runs past the last sample is clipped at ``N-1``; a window that
is empty after clipping gives ``G → +inf`` and ``F``/``U → -inf`` (the identities of min
and max). The value at ``t`` is therefore the standard robustness only when the signal
holds at least ``t + formula_horizon(f) + 1`` samples; plans and flights are made that
long, so at ``t = 0`` nothing is clipped. Values at late steps are "as far as the signal
goes" and should not be read as verdicts.

**Between samples.** :func:`robustness` is the sampled semantics. The continuous-path
monitor (:mod:`stl_preflight.stl.continuous`) runs this same evaluator with a
``between`` hook: for a state formula ``φ`` it returns ``m[k] = min`` of ``rho(φ)`` over
the continuous time between steps ``k`` and ``k+1``; ``G[a,b]φ`` and the left side of
``U`` then also take the minimum of ``m`` over the step intervals inside their window,
so they hold along the path, not only at its samples. ``F`` and the right side of ``U``
stay at samples. With the hook, negations are pushed through ``! & | F`` first
(``!F φ = G !φ``, ``!(a & b) = !a | !b``) so that a ``G`` written as ``!F`` is checked
between samples too; ``!(φ U ψ)`` keeps its ``U`` with the left side at samples, which
is conservative under the negation (a larger ``min`` becomes a smaller ``-min``).
The past operators follow the same rules: ``H`` like ``G`` (its body also over the step
intervals ``[t-b, t-a-1]`` of its window), ``O`` like ``F`` (at samples), the left side
of ``S`` over the step intervals of ``(t', t]`` (for a continuous path the infimum over
the half-open interval equals the minimum over its closure), its right side at samples;
``!O = H!``, ``!H = O!``, ``!(φ S ψ)`` keeps its ``S`` (conservative, like ``U``).

Complexity: sliding min/max windows use the van Herk / Gil-Werman filter (O(N) per
operator, vectorised); ``U[a,b]`` is a recursion over the ``b - a + 1`` window offsets,
each step vectorised over all ``t`` (O(N·(b-a+1))). Past windows reuse the same
filters on the time-reversed signal; ``S[a,b]`` is a recursion over the ``b + 1``
look-back offsets (O(N·min(b+1, N))).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import cast

import numpy as np
from numpy.typing import NDArray

from stl_preflight.errors import PreflightError, SpecError
from stl_preflight.stl.ast import (
    Always,
    And,
    BoolConst,
    Eventually,
    Formula,
    Historically,
    Interval,
    Not,
    Once,
    Or,
    Predicate,
    Ref,
    Since,
    TimeUnit,
    Until,
    is_temporal_free,
    past_steps,
    unref,
)
from stl_preflight.stl.evaluate import predicate_margin

Array = NDArray[np.float64]

__all__ = [
    "formula_horizon",
    "past_max",
    "past_min",
    "robustness",
    "robustness_at",
    "window_max",
    "window_min",
]


# --------------------------------------------------------------------------- windows


def _sliding_min_full(x: Array, width: int) -> Array:
    """``out[i] = min(x[i : i + width])`` for ``i = 0 .. len(x) - width`` (van Herk/Gil-Werman).

    The array is cut into blocks of ``width``; within each block a prefix minimum ``g``
    and a suffix minimum ``h`` are taken, and any window ``[i, i+width-1]`` spans at most
    two blocks, so its minimum is ``min(h[i], g[i+width-1])``.
    """
    n = x.shape[0]
    if width <= 1:
        return x.copy()
    blocks = -(-n // width)
    padded = np.full(blocks * width, np.inf)
    padded[:n] = x
    rows = padded.reshape(blocks, width)
    g = np.minimum.accumulate(rows, axis=1).reshape(-1)
    h = np.minimum.accumulate(rows[:, ::-1], axis=1)[:, ::-1].reshape(-1)
    count = n - width + 1
    return np.minimum(h[:count], g[width - 1 : width - 1 + count])


def window_min(x: Array, a: int, b: int) -> Array:
    """``out[t] = min_{t' ∈ [t+a, t+b] ∩ [0, N-1]} x[t']``; ``+inf`` where that is empty."""
    n = x.shape[0]
    if a > b or a >= n:
        return np.full(n, np.inf)
    b = min(b, n - 1)  # [t+a, t+b] ∩ [0, N-1] is the same for every b >= N-1
    width = b - a + 1
    # ext[j] = x[a + j] for a + j < n, +inf beyond; windows start at j = t.
    ext = np.full(n + width - 1, np.inf)
    ext[: n - a] = x[a:]
    return _sliding_min_full(ext, width)


def window_max(x: Array, a: int, b: int) -> Array:
    """``out[t] = max_{t' ∈ [t+a, t+b] ∩ [0, N-1]} x[t']``; ``-inf`` where that is empty."""
    return -window_min(-x, a, b)


def past_min(x: Array, a: int, b: int | None) -> Array:
    """``out[t] = min_{t' ∈ [t-b, t-a] ∩ [0, N-1]} x[t']`` (``b`` None: ``[0, t-a]``); ``+inf`` where empty.

    The future window on the reversed signal: ``t ↦ N-1-t`` turns ``[t-b, t-a]`` into
    ``[u+a, u+b]`` with ``u = N-1-t``, and the clip at 0 into the clip at ``N-1``.
    """
    n = x.shape[0]
    hi = n - 1 if b is None else b
    return window_min(x[::-1], a, hi)[::-1].copy()


def past_max(x: Array, a: int, b: int | None) -> Array:
    """``out[t] = max_{t' ∈ [t-b, t-a] ∩ [0, N-1]} x[t']``; ``-inf`` where that is empty."""
    return -past_min(-x, a, b)


# --------------------------------------------------------------------------- expressions


def _unknown_signal(signals: Mapping[str, Array]) -> Callable[[str], SpecError]:
    def missing(name: str) -> SpecError:
        present = ", ".join(sorted(signals)) or "none"
        return SpecError(
            f"the formula reads the variable {name!r}, which the trajectory does "
            f"not have (signals present: {present})",
            expected="a state variable of the trajectory",
            fix=f"write the predicate over the trajectory's variables ({present}) "
            f"or record {name!r} in the trajectory",
            code="unknown_variable",
        )

    return missing


def _predicate(p: Predicate, signals: Mapping[str, Array], n: int) -> Array:
    out = predicate_margin(p, signals, _unknown_signal(signals))
    return np.asarray(np.broadcast_to(out, (n,)), dtype=np.float64)


# --------------------------------------------------------------------------- formulas


Between = Callable[[Formula], Array]
"""``between(φ)[k]``: min of ``rho(φ)`` over continuous time in ``[k, k+1]`` (``n - 1`` values)."""


class _Evaluator:
    """One evaluation of one formula over one trajectory (memoised per node object)."""

    def __init__(
        self,
        signals: Mapping[str, Array],
        n: int,
        time_unit: TimeUnit,
        time_step_s: float,
        horizon_steps: int,
        between: Between | None = None,
    ) -> None:
        self.signals = signals
        self.n = n
        self.time_unit: TimeUnit = time_unit
        self.time_step_s = time_step_s
        self.horizon_steps = horizon_steps
        self.between = between
        # keyed by id(): structural hashing of deep frozen trees is O(size) per lookup;
        # the node is stored alongside so its id cannot be reused while we run.
        self.memo: dict[int, tuple[Formula, Array]] = {}
        self.neg_memo: dict[int, tuple[Formula, Array]] = {}
        self.between_memo: dict[int, tuple[Formula, Array]] = {}

    def steps(self, interval: Interval) -> tuple[int, int]:
        return interval.to_steps(self.time_unit, self.time_step_s, self.horizon_steps)

    def rho(self, f: Formula) -> Array:
        hit = self.memo.get(id(f))
        if hit is not None and hit[0] is f:
            return hit[1]
        out = self._rho(f)
        self.memo[id(f)] = (f, out)
        return out

    def _rho(self, f: Formula) -> Array:
        n = self.n
        if isinstance(f, BoolConst):
            return np.full(n, np.inf if f.value else -np.inf)
        if isinstance(f, Predicate):
            return _predicate(f, self.signals, n)
        if isinstance(f, Ref):
            return self.rho(f.body)
        if isinstance(f, Not):
            if self.between is not None:
                return self.rho_not(f.arg)
            return -self.rho(f.arg)
        if isinstance(f, And):
            return cast("Array", np.minimum.reduce([self.rho(g) for g in f.args]))
        if isinstance(f, Or):
            return cast("Array", np.maximum.reduce([self.rho(g) for g in f.args]))
        if isinstance(f, Always):
            a, b = self.steps(f.interval)
            out = window_min(self.rho(f.arg), a, b)
            gaps = self.gaps(f.arg)
            if gaps is not None:  # the step intervals [t+a, t+b-1] lie inside the window
                np.minimum(out, window_min(gaps, a, b - 1), out=out)
            return out
        if isinstance(f, Eventually):
            a, b = self.steps(f.interval)
            return window_max(self.rho(f.arg), a, b)
        if isinstance(f, Until):
            a, b = self.steps(f.interval)
            return self._until(self.rho(f.left), self.rho(f.right), a, b, self.gaps(f.left))
        if isinstance(f, Once):
            a, hi = self.past(f.interval)
            return past_max(self.rho(f.arg), a, hi)
        if isinstance(f, Historically):
            a, hi = self.past(f.interval)
            out = past_min(self.rho(f.arg), a, hi)
            gaps = self.gaps(f.arg)
            if gaps is not None:  # the step intervals [t-b, t-a-1]: gaps[t-j], j = a+1..b
                np.minimum(out, past_min(gaps, a + 1, hi), out=out)
            return out
        if isinstance(f, Since):
            a, hi = self.past(f.interval)
            return self._since(self.rho(f.left), self.rho(f.right), a, hi, self.gaps(f.left))
        raise TypeError(f"not an STL formula node: {f!r}")

    def past(self, interval: Interval) -> tuple[int, int | None]:
        return past_steps(interval, self.time_unit, self.time_step_s, self.horizon_steps)

    def rho_not(self, g: Formula) -> Array:
        """``rho(!g)`` with the negation pushed inwards (continuous mode; see the module docstring)."""
        hit = self.neg_memo.get(id(g))
        if hit is not None and hit[0] is g:
            return hit[1]
        inner = unref(g)
        out: Array
        if isinstance(inner, Not):
            out = self.rho(inner.arg)
        elif isinstance(inner, And):
            out = np.maximum.reduce([self.rho_not(c) for c in inner.args])
        elif isinstance(inner, Or):
            out = np.minimum.reduce([self.rho_not(c) for c in inner.args])
        elif isinstance(inner, Eventually):
            out = self.rho(Always(inner.interval, Not(inner.arg)))
        elif isinstance(inner, Always):
            out = self.rho(Eventually(inner.interval, Not(inner.arg)))
        elif isinstance(inner, Once):
            out = self.rho(Historically(inner.interval, Not(inner.arg)))
        elif isinstance(inner, Historically):
            out = self.rho(Once(inner.interval, Not(inner.arg)))
        else:  # predicates, constants, U and S (left side at samples: conservative)
            out = -self.rho(inner)
        self.neg_memo[id(g)] = (g, out)
        return out

    def gaps(self, body: Formula) -> Array | None:
        """``between(body)`` padded to ``n`` with ``+inf`` (None: sampled mode or a temporal body)."""
        if self.between is None or not is_temporal_free(body):
            return None
        hit = self.between_memo.get(id(body))
        if hit is not None and hit[0] is body:
            return hit[1]
        out = np.full(self.n, np.inf)
        out[: self.n - 1] = self.between(body)
        self.between_memo[id(body)] = (body, out)
        return out

    def _since(self, r1: Array, r2: Array, a: int, b: int | None, gaps: Array | None) -> Array:
        """``max_{j=a..b, j<=t} min(r2[t-j], m_j[t])`` with ``m_j[t] = min r1[t-j+1 .. t]``.

        ``m_0 = +inf`` (nothing after ``t' = t``) and ``m_{j+1} = min(m_j, r1[t-j])``;
        ``gaps`` (continuous mode): ``m_j`` also takes the step intervals ``t-j .. t-1``,
        i.e. ``m_{j+1} = min(m_j, r1[t-j], gaps[t-j-1])``. Offsets ``j > t`` reach before
        the start and are never candidates (``best`` stays ``-inf`` there).
        """
        n = self.n
        last = n - 1 if b is None else min(b, n - 1)
        best = np.full(n, -np.inf)
        if a > last:
            return best
        running = np.full(n, np.inf)  # m_j[t], for t >= j
        for j in range(last + 1):
            if j >= a:
                np.maximum(best[j:], np.minimum(running[j:], r2[: n - j]), out=best[j:])
            np.minimum(running[j:], r1[: n - j], out=running[j:])
            if gaps is not None and j + 1 < n:
                np.minimum(running[j + 1 :], gaps[: n - j - 1], out=running[j + 1 :])
        return best

    def _until(self, r1: Array, r2: Array, a: int, b: int, gaps: Array | None = None) -> Array:
        """``max_{k=a..b} min(r2[t+k], m_k[t])`` with ``m_k[t] = min r1[t..t+k]``.

        ``m_a`` is a sliding window minimum; ``m_{k+1} = min(m_k, r1[t+k+1])``. Past the
        signal end ``r2`` is ``-inf`` (clipping), so such ``t'`` never win the max.
        ``gaps`` (continuous mode): ``m_k`` also takes the minimum over the step
        intervals ``[t, t+k]``, i.e. ``m_{k+1} = min(m_k, gaps[t+k], r1[t+k+1])``.
        """
        n = self.n
        if a > b or a >= n:
            return np.full(n, -np.inf)
        b = min(b, n - 1)  # offsets past the signal end only ever see the -inf padding
        r1_ext = np.full(n + b + 1, np.inf)
        r1_ext[:n] = r1
        r2_ext = np.full(n + b + 1, -np.inf)
        r2_ext[:n] = r2
        running = window_min(r1, 0, a)  # min r1[t .. t+a] (clipped: +inf padding)
        gap_ext = np.full(n + b + 1, np.inf)
        if gaps is not None:
            gap_ext[:n] = gaps
            np.minimum(running, window_min(gaps, 0, a - 1), out=running)
        best = np.minimum(running, r2_ext[a : a + n])
        for k in range(a + 1, b + 1):
            running = np.minimum(running, r1_ext[k : k + n])
            if gaps is not None:
                np.minimum(running, gap_ext[k - 1 : k - 1 + n], out=running)
            np.maximum(best, np.minimum(running, r2_ext[k : k + n]), out=best)
        return cast("Array", best)


def _signals(signals: Mapping[str, object]) -> tuple[dict[str, Array], int]:
    if not signals:
        raise PreflightError(
            "the trajectory has no signals",
            fix="pass a mapping of state variable → 1-D array of samples, e.g. {'x': xs, 'y': ys}",
            code="empty_signals",
        )
    arrays: dict[str, Array] = {}
    lengths: dict[str, int] = {}
    for name, values in signals.items():
        arr = np.asarray(values, dtype=np.float64)
        if arr.ndim != 1:
            raise PreflightError(
                f"signal {name!r} has shape {arr.shape}; every signal must be a 1-D array of samples",
                fix="pass one 1-D array per state variable (steps 0..N-1)",
                code="bad_signal",
            )
        arrays[name] = arr
        lengths[name] = arr.shape[0]
    if len(set(lengths.values())) != 1:
        raise PreflightError(
            f"signals have different lengths: {lengths}",
            fix="sample every state variable at the same steps 0..N-1",
            code="bad_signal",
        )
    n = next(iter(lengths.values()))
    if n == 0:
        raise PreflightError(
            "the trajectory has zero samples",
            fix="pass at least one sample per state variable",
            code="bad_signal",
        )
    return arrays, n


def robustness(
    f: Formula,
    signals: Mapping[str, object],
    *,
    time_unit: TimeUnit = "step",
    time_step_s: float = 1.0,
    horizon_steps: int,
) -> Array:
    """Robustness ``rho(f, t)`` at every step ``t = 0..N-1`` of the trajectory.

    ``signals`` maps each state variable to a 1-D array of its samples at steps
    ``0..N-1`` (all of equal length ``N``). ``time_unit``/``time_step_s`` convert the
    formula's intervals to steps; ``horizon_steps`` is what an open-ended interval
    (``hi=None``) means. Windows are clipped at the signal end (see the module docstring).
    A variable the trajectory lacks raises :class:`SpecError` naming it and the signals
    present. Division by zero follows IEEE (``±inf``/``nan``) without warnings.
    """
    return evaluate_robustness(
        f, signals, time_unit=time_unit, time_step_s=time_step_s, horizon_steps=horizon_steps
    )


def evaluate_robustness(
    f: Formula,
    signals: Mapping[str, object],
    *,
    time_unit: TimeUnit,
    time_step_s: float,
    horizon_steps: int,
    between: Between | None = None,
) -> Array:
    """:func:`robustness`, optionally with the continuous-path ``between`` hook."""
    arrays, n = _signals(signals)
    evaluator = _Evaluator(arrays, n, time_unit, time_step_s, horizon_steps, between)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        out = evaluator.rho(f)
    return np.array(out, dtype=np.float64, copy=True)


def robustness_at(
    f: Formula,
    signals: Mapping[str, object],
    t: int = 0,
    *,
    time_unit: TimeUnit = "step",
    time_step_s: float = 1.0,
    horizon_steps: int,
) -> float:
    """``rho(f, t)`` as a float (``t = 0``: the spec's verdict on the whole trajectory)."""
    rho = robustness(
        f, signals, time_unit=time_unit, time_step_s=time_step_s, horizon_steps=horizon_steps
    )
    if not 0 <= t < rho.shape[0]:
        raise PreflightError(
            f"step {t} is outside the trajectory (steps 0..{rho.shape[0] - 1})",
            fix=f"ask for a step between 0 and {rho.shape[0] - 1}",
            code="bad_step",
        )
    return float(rho[t])


def formula_horizon(
    f: Formula, *, time_unit: TimeUnit = "step", time_step_s: float = 1.0, horizon_steps: int
) -> int:
    """Steps of signal needed beyond ``t`` to evaluate ``f`` at ``t`` without clipping.

    ``hrz(state formula) = 0``; ``hrz(G[a,b]φ) = hrz(F[a,b]φ) = b + hrz(φ)``;
    ``hrz(φ1 U[a,b] φ2) = b + max(hrz(φ1), hrz(φ2))``; boolean operators take the max.
    Past operators look back only: ``hrz(O φ) = hrz(H φ) = hrz(φ)``,
    ``hrz(φ1 S φ2) = max(hrz(φ1), hrz(φ2))``.
    A trajectory of ``formula_horizon(f) + 1`` samples evaluates ``f`` at ``t = 0`` exactly.
    """

    def hrz(g: Formula) -> int:
        if isinstance(g, (BoolConst, Predicate)):
            return 0
        if isinstance(g, Ref):
            return hrz(g.body)
        if isinstance(g, Not):
            return hrz(g.arg)
        if isinstance(g, (And, Or)):
            return max(hrz(c) for c in g.args)
        if isinstance(g, (Always, Eventually)):
            _, b = g.interval.to_steps(time_unit, time_step_s, horizon_steps)
            return max(b, 0) + hrz(g.arg)
        if isinstance(g, Until):
            _, b = g.interval.to_steps(time_unit, time_step_s, horizon_steps)
            return max(b, 0) + max(hrz(g.left), hrz(g.right))
        if isinstance(g, (Once, Historically)):
            return hrz(g.arg)
        if isinstance(g, Since):
            return max(hrz(g.left), hrz(g.right))
        raise TypeError(f"not an STL formula node: {g!r}")

    return hrz(f)
