"""The HJ solve: hj_reachability's scheme, run in chunks with piecewise-constant data.

A tube is described by a :class:`Problem`: the value at the latest time (``terminal``)
and a sequence of *stretches* (solver-time intervals, latest first) inside which the
target and the constraint are fixed arrays. In each sub-step the solver does what
``hj.solve`` with a reach-avoid ``value_postprocessor`` does::

    V <- max(min(V + dt * H(x, grad V), T_k(x)), C_k(x))

(``hj.time_integration``'s TVD-RK step with ``value_postprocessor`` replaced by the
line above, ``H = min_u grad V · f(x, u)``.) ``T_k = +BIG`` means "no target now",
``C_k = -BIG`` "no constraint now". At a stretch boundary the new stretch's
post-processing is applied once more, so windows are closed on both ends.

Why not ``hj.solve`` directly: its ``value_postprocessor`` is a *static* field of
``SolverSettings`` (a new closure per problem means a new XLA compilation); here the
target/constraint arrays are traced arguments, so one compiled kernel serves every
problem on the same grid, dynamics and accuracy (``jax.jit`` caches it by those), and
with :func:`enable_compilation_cache` the compiled kernel also survives a restart.

**Early stop.** Inside a stretch the problem is time-invariant (the dynamics are), so
``V`` evolves by a fixed semigroup ``S_c`` per chunk of length ``c``; if ``S_c V = V``
then ``V`` stays put for the rest of the stretch. We run chunks of a few dozen CFL
sub-steps and skip to the stretch's end once ``max|S_c V - V| <= stop_tol``; the value
so skipped can differ from the full solve by at most ``stop_tol · remaining / c`` if it
were still drifting at that rate, and ``stop_tol`` is set far below the marginal
tolerance (``verdicts.py``) so that bound never matters.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import hj_reachability as hj
import jax
import jax.numpy as jnp
import numpy as np

from stl_preflight.errors import BudgetError
from stl_preflight.progress import ProgressFn
from stl_preflight.reach.dynamics import ReachDynamics, cfl_time_step_s
from stl_preflight.reach.grids import GridSpec
from stl_preflight.reach.surfaces import BIG

_ACCURACIES = ("low", "medium", "high", "very_high")


@functools.lru_cache(maxsize=8)
def solver_settings(accuracy: str) -> hj.SolverSettings:
    if accuracy not in _ACCURACIES:
        raise ValueError(f"reach_accuracy must be one of {_ACCURACIES}, got {accuracy!r}")
    return hj.SolverSettings.with_accuracy(accuracy)


@functools.partial(jax.jit, static_argnames=("dynamics", "accuracy"))
def _advance(
    dynamics: ReachDynamics,
    accuracy: str,
    grid: hj.Grid,
    duration: Any,
    values: Any,
    target: Any,
    constraint: Any,
) -> tuple[Any, Any]:
    """Integrate ``duration`` seconds backward; returns (values, max |change|)."""
    settings = solver_settings(accuracy)

    def body(carry: tuple[Any, Any]) -> tuple[Any, Any]:
        t, v = carry
        t1, v1 = settings.time_integrator(settings, dynamics, grid, t, v, jnp.zeros_like(t))
        return t1, jnp.maximum(jnp.minimum(v1, target), constraint)

    _, out = jax.lax.while_loop(lambda c: jnp.abs(c[0]) > 0, body, (duration, values))
    return out, jnp.max(jnp.abs(out - values))


_CACHE_ON: list[str] = []


def enable_compilation_cache(path: Path) -> None:
    """Persist compiled XLA kernels under ``path`` (jax's compilation cache), once per process."""
    if _CACHE_ON:
        return
    path.mkdir(parents=True, exist_ok=True)
    jax.config.update("jax_compilation_cache_dir", str(path))
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)
    jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)
    _CACHE_ON.append(str(path))


@dataclass(frozen=True)
class WallClock:
    """The wall-clock budget of one call's reachability solves (``Settings.reach_time_limit_s``)."""

    limit_s: float
    started: float = field(default_factory=time.monotonic)

    def check(self, what: str) -> None:
        spent = time.monotonic() - self.started
        if spent > self.limit_s:
            raise BudgetError(
                f"the reachability solves of this check ran {spent:.1f} s (stopped in {what or 'a solve'}); "
                f"that is over the budget Settings.reach_time_limit_s={self.limit_s:g}",
                fix=(
                    "raise Settings.reach_time_limit_s, coarsen the grid (Settings.reach_spacing_m, "
                    "reach_spacing_4d_m, reach_velocity_points), or check fewer or shorter pieces"
                ),
                code="time_budget",
            )


@dataclass(frozen=True)
class Stretch:
    """Solver times ``[t_lo, t_hi]`` (seconds) with fixed target and constraint (None = none)."""

    t_hi: float
    t_lo: float
    target: np.ndarray | None = None
    constraint: np.ndarray | None = None
    label: str = ""


@dataclass(frozen=True)
class Problem:
    """``terminal``: the value at the first stretch's ``t_hi`` before post-processing."""

    terminal: np.ndarray
    stretches: tuple[Stretch, ...]


@dataclass
class SolveStats:
    seconds: float = 0.0
    chunks: int = 0
    substeps: int = 0
    simulated_s: float = 0.0
    skipped_s: float = 0.0
    early_stops: int = 0
    extra: dict[str, Any] = field(default_factory=dict)


def _pp(values: Any, target: Any, constraint: Any) -> Any:
    return jnp.maximum(jnp.minimum(values, target), constraint)


def solve(
    problem: Problem,
    grid: GridSpec,
    dynamics: ReachDynamics,
    *,
    accuracy: str = "low",
    early_stop: bool = True,
    stop_tol: float = 1e-5,
    on_boundary: Callable[[Stretch, np.ndarray], None] | None = None,
    progress: ProgressFn | None = None,
    label: str = "",
    budget: WallClock | None = None,
) -> tuple[np.ndarray, SolveStats]:
    """Solve ``problem`` backward through its stretches; the value at the last ``t_lo``.

    ``on_boundary(stretch, V)`` is called with the value at each stretch's ``t_lo``.
    ``early_stop=False`` integrates every second (the naive baseline does this).
    ``progress(done, total, message)`` (solver seconds) is called with ``done = 0`` at the
    start, after every chunk, and with ``done = total`` at the end. ``budget`` is checked
    before every chunk (a ``BudgetError`` once it is spent).
    """
    t0 = time.perf_counter()
    stats = SolveStats()
    hgrid = grid.hj_grid()
    dt = cfl_time_step_s(dynamics, grid.spacings)
    substeps = 32 if grid.points < 100_000 else 10
    chunk = max(dt * substeps, 1e-6)
    shape = grid.shape
    big = jnp.full(shape, BIG, dtype=jnp.float32)
    nbig = jnp.full(shape, -BIG, dtype=jnp.float32)
    total = sum(s.t_hi - s.t_lo for s in problem.stretches)
    done = 0.0
    values = jnp.asarray(problem.terminal, dtype=jnp.float32)
    prev_arrays: tuple[int, int] | None = None
    converged = False
    if progress is not None:
        progress(0.0, total, f"{label} start")
    for stretch in problem.stretches:
        target = big if stretch.target is None else jnp.asarray(stretch.target, dtype=jnp.float32)
        constraint = (
            nbig
            if stretch.constraint is None
            else jnp.asarray(stretch.constraint, dtype=jnp.float32)
        )
        values = _pp(values, target, constraint)
        ident = (id(stretch.target), id(stretch.constraint))
        if not (early_stop and converged and prev_arrays == ident):
            converged = False
        remaining = stretch.t_hi - stretch.t_lo
        while remaining > 1e-9 and not converged:
            if budget is not None:
                budget.check(label)
            step = min(chunk, remaining)
            values, change = _advance(
                dynamics, accuracy, hgrid, jnp.float32(step), values, target, constraint
            )
            stats.chunks += 1
            stats.substeps += int(np.ceil(step / dt))
            stats.simulated_s += step
            remaining -= step
            done += step
            if early_stop and float(change) <= stop_tol:
                converged = True
                stats.early_stops += 1
            if progress is not None:
                progress(done, total, f"{label} t={stretch.t_lo + remaining:.1f}s")
        if remaining > 1e-9:
            stats.skipped_s += remaining
            done += remaining
        prev_arrays = ident
        if on_boundary is not None:
            on_boundary(stretch, np.asarray(values))
    out = np.asarray(values)
    stats.seconds = time.perf_counter() - t0
    if progress is not None:
        progress(total, total, f"{label} done")
    return out, stats


def interpolate(grid: GridSpec, values: np.ndarray, point: Sequence[float]) -> float:
    """Multilinear interpolation of ``values`` at ``point``; nan outside the grid.

    The same formula as ``hj.Grid.interpolate`` (no periodic axes here), in numpy: the
    verdict needs one number, and a device round trip per lookup is pure dispatch cost.
    """
    arr = np.asarray(values)
    base: list[int] = []
    frac: list[float] = []
    for lo, hi, n, p in zip(grid.lo, grid.hi, grid.shape, point, strict=True):
        if not lo <= p <= hi:
            return float("nan")
        u = (p - lo) / ((hi - lo) / (n - 1))
        i = min(max(int(np.floor(u)), 0), n - 2)
        base.append(i)
        frac.append(u - i)
    cube = arr[tuple(slice(i, i + 2) for i in base)].astype(np.float64)
    for w in frac:  # contract the leading axis each time
        cube = (1.0 - w) * cube[0] + w * cube[1]
    return float(cube)
