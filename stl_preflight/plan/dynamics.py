"""Exact zero-order-hold discretisation of the mission's linear vehicle model.

A continuous model ``ẋ = A x + B u`` with ``u`` held constant over a step of ``dt_s``
seconds is exactly ``x[k+1] = Ad x[k] + Bd u[k]`` with

    [[Ad, Bd], [0, I]] = expm([[A, B], [0, 0]] · dt_s)

(Van Loan's block trick). For the integrator models the block matrix is nilpotent, so the
Taylor series terminates and this is exact in floating point: the single integrator gives
``Ad = I, Bd = dt·I``; the double integrator ``Ad = [[I, dt·I], [0, I]]``,
``Bd = [[dt²/2·I], [dt·I]]``. :func:`expm` (scaling and squaring over a Taylor series)
covers any other linear model without scipy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from stl_preflight.errors import VehicleError
from stl_preflight.mission.model import Vehicle

Array = NDArray[np.float64]


def expm(m: Array, *, terms: int = 30) -> Array:
    """Matrix exponential by scaling and squaring of a truncated Taylor series.

    ``exp(M) = (exp(M / 2^s))^(2^s)`` with ``s`` chosen so that ``‖M / 2^s‖₁ ≤ 1/2``;
    the series of the scaled matrix converges to machine precision well within
    ``terms`` terms (and stops early once a term vanishes, e.g. for nilpotent ``M``).
    """
    m = np.asarray(m, dtype=np.float64)
    if m.ndim != 2 or m.shape[0] != m.shape[1]:
        raise ValueError(f"expm needs a square matrix, got shape {m.shape}")
    norm = float(np.abs(m).sum(axis=0).max()) if m.size else 0.0
    s = max(0, int(np.ceil(np.log2(norm / 0.5)))) if norm > 0.5 else 0
    scaled = m / (2.0**s)
    out = np.eye(m.shape[0])
    term = np.eye(m.shape[0])
    for k in range(1, terms + 1):
        term = term @ scaled / k
        out = out + term
        if not term.any():
            break
    for _ in range(s):
        out = out @ out
    return out


def zoh(a: Array, b: Array, dt_s: float) -> tuple[Array, Array]:
    """``(Ad, Bd)`` of ``ẋ = A x + B u`` under a zero-order hold of ``dt_s`` seconds."""
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n] = a
    block[:n, n:] = b
    e = expm(block * dt_s)
    return e[:n, :n].copy(), e[:n, n:].copy()


@dataclass(frozen=True)
class LinearModel:
    """A discretised vehicle: ``x[k+1] = ad @ x[k] + bd @ u[k]`` every ``dt_s`` seconds.

    ``state_names`` are the STL state variables (``x, y[, z][, vx, vy[, vz]]``);
    ``input_names`` are ``vx, vy`` (single integrator: the input *is* the velocity) or
    ``ax, ay`` (double integrator). ``state_lo/hi`` and ``input_lo/hi`` are the per-axis
    bounds (workspace, speed, acceleration).
    """

    dt_s: float
    ad: Array
    bd: Array
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    state_lo: Array
    state_hi: Array
    input_lo: Array
    input_hi: Array

    @property
    def n(self) -> int:
        return len(self.state_names)

    @property
    def m(self) -> int:
        return len(self.input_names)


def discretise(
    vehicle: Vehicle, workspace: dict[str, tuple[float, float]], dt_s: float
) -> LinearModel:
    """The exact ZOH model of ``vehicle`` at a step of ``dt_s`` seconds with its bounds.

    ``workspace`` maps each position axis (``x``, ``y``[, ``z``]) to ``(min, max)``.
    """
    if not dt_s > 0:
        raise VehicleError(
            f"planning step must be positive, got {dt_s} s",
            fix="use a positive time_step_s (or planning substeps >= 1)",
        )
    pos = ("x", "y", "z") if vehicle.is_3d else ("x", "y")
    d = len(pos)
    eye = np.eye(d)
    zero = np.zeros((d, d))
    for axis in pos:
        if axis not in workspace:
            raise VehicleError(
                f"the workspace has no bounds for axis {axis!r}",
                fix=f"give workspace.{axis}: [min, max] for a {vehicle.model} vehicle",
            )
    pos_lo = np.array([workspace[a][0] for a in pos], dtype=float)
    pos_hi = np.array([workspace[a][1] for a in pos], dtype=float)
    vmax = float(vehicle.max_speed)
    if vehicle.is_double:
        a = np.block([[zero, eye], [zero, zero]])
        b = np.vstack([zero, eye])
        states = pos + tuple("v" + p for p in pos)
        inputs = tuple("a" + p for p in pos)
        amax = float(vehicle.accel)
        s_lo = np.concatenate([pos_lo, -vmax * np.ones(d)])
        s_hi = np.concatenate([pos_hi, vmax * np.ones(d)])
        u_lo, u_hi = -amax * np.ones(d), amax * np.ones(d)
    else:
        a = zero.copy()
        b = eye.copy()
        states = pos
        inputs = tuple("v" + p for p in pos)
        s_lo, s_hi = pos_lo, pos_hi
        u_lo, u_hi = -vmax * np.ones(d), vmax * np.ones(d)
    ad, bd = zoh(a, b, dt_s)
    return LinearModel(
        dt_s=float(dt_s),
        ad=ad,
        bd=bd,
        state_names=states,
        input_names=inputs,
        state_lo=s_lo,
        state_hi=s_hi,
        input_lo=u_lo,
        input_hi=u_hi,
    )


def reachable_box(dyn: LinearModel, start: Array, steps: int) -> tuple[Array, Array]:
    """Per-step boxes ``lo[k] <= x[k] <= hi[k]`` (``k = 0..steps``) every plan from ``start`` obeys.

    Interval propagation of ``x[k+1] = ad x[k] + bd u[k]`` over the input box, intersected
    with the state bounds. For the ZOH double integrator the position step is exactly the
    trapezoid ``p[k+1] − p[k] = dt (v[k] + v[k+1]) / 2`` (constant acceleration), so with
    ``|v| <= v_max`` the position also stays within ``start ± v_max·k·dt`` — much tighter
    early on than the workspace. These are implied bounds (no plan is cut off); they
    shrink every big-M and let the encoder fix the literals of predicates that the bounds
    decide. Where the start lies outside the bounds (the intersection would be empty),
    the plain state bounds are returned from that step on.
    """
    lo = np.tile(dyn.state_lo, (steps + 1, 1)).astype(float)
    hi = np.tile(dyn.state_hi, (steps + 1, 1)).astype(float)
    start = np.asarray(start, dtype=float)
    lo[0] = hi[0] = start
    abs_a, abs_b = np.abs(dyn.ad), np.abs(dyn.bd)
    u_mid = 0.5 * (dyn.input_lo + dyn.input_hi)
    u_rad = 0.5 * (dyn.input_hi - dyn.input_lo)
    names = dyn.state_names
    pairs = [(i, names.index("v" + p)) for i, p in enumerate(names) if "v" + p in names]
    trapezoid = all(
        abs(dyn.ad[i, v] - dyn.dt_s) <= 1e-12 and abs(dyn.ad[i, i] - 1.0) <= 1e-12 for i, v in pairs
    )
    for k in range(steps):
        mid = 0.5 * (lo[k] + hi[k])
        rad = 0.5 * (hi[k] - lo[k])
        c = dyn.ad @ mid + dyn.bd @ u_mid
        r = abs_a @ rad + abs_b @ u_rad
        nlo = np.maximum(c - r, dyn.state_lo)
        nhi = np.minimum(c + r, dyn.state_hi)
        if trapezoid:
            for i, v in pairs:  # velocities of step k+1 are final in nlo/nhi already
                half = 0.5 * dyn.dt_s
                nlo[i] = max(nlo[i], lo[k, i] + half * (lo[k, v] + nlo[v]))
                nhi[i] = min(nhi[i], hi[k, i] + half * (hi[k, v] + nhi[v]))
        if np.any(nlo > nhi):
            break  # unreachable bounds (start outside them): keep the plain bounds
        lo[k + 1], hi[k + 1] = nlo, nhi
    return lo, hi
