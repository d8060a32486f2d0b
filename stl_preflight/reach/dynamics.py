"""Vehicle dynamics for Hamilton-Jacobi reachability (hj_reachability).

Every model is a ``hj.ControlAndDisturbanceAffineDynamics`` with no disturbance. The
control *minimises* the value: our value functions are negative where the piece can be
satisfied (``h = -rho``), so the vehicle steers towards negative values (reach) and away
from positive ones (avoid).

Instances compare equal (and hash) by their parameters, so ``jax.jit`` with the
dynamics as a static argument reuses one compiled solver for equal models.
"""

from __future__ import annotations

from typing import Any

import hj_reachability as hj
import jax.numpy as jnp


def _zero_disturbance() -> hj.sets.Box:
    return hj.sets.Box(jnp.zeros(1), jnp.zeros(1))


class SingleIntegrator(hj.ControlAndDisturbanceAffineDynamics):
    """``dx_i/dt = u_i``, ``|u_i| <= max_speed`` per axis (i = 1..n, n = 2 or 3).

    State ``(x, y[, z])`` in metres, control the velocity in m/s. The control set is a
    box, so the reachable displacement in time ``T`` is the box ``[-vT, vT]^n``.
    Also the *speed-limited abstraction* of the double integrator (see
    ``stl_preflight.reach.abstraction``).
    """

    def __init__(self, ndim: int, max_speed: float) -> None:
        self.n = int(ndim)
        self.max_speed = float(max_speed)
        bound = jnp.full(self.n, self.max_speed)
        super().__init__("min", "max", hj.sets.Box(-bound, bound), _zero_disturbance())

    def open_loop_dynamics(self, state: Any, time: Any) -> Any:
        return jnp.zeros(self.n)

    def control_jacobian(self, state: Any, time: Any) -> Any:
        return jnp.eye(self.n)

    def disturbance_jacobian(self, state: Any, time: Any) -> Any:
        return jnp.zeros((self.n, 1))

    def max_rates(self, spacings: tuple[float, ...]) -> tuple[float, ...]:
        """``max |dx_i/dt|`` per axis (for the CFL time step)."""
        return (self.max_speed,) * self.n

    def _key(self) -> tuple[Any, ...]:
        return ("si", self.n, self.max_speed)

    def __hash__(self) -> int:
        return hash(self._key())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, SingleIntegrator) and self._key() == other._key()

    def __repr__(self) -> str:
        return f"SingleIntegrator(ndim={self.n}, max_speed={self.max_speed})"


class DoubleIntegrator2D(hj.ControlAndDisturbanceAffineDynamics):
    """``dx/dt = vx, dy/dt = vy, dvx/dt = ax, dvy/dt = ay``, ``|a_i| <= max_accel``.

    State ``(x, y, vx, vy)``. The speed bound ``|v_i| <= max_speed`` is not part of
    the vector field: it is a *state constraint* of every tube (``tubes.py`` adds
    ``max_i |v_i| - max_speed`` to the constraint), and the velocity axes of the grid
    extend a margin beyond it so the constraint never touches the grid boundary.
    ``v_bound`` is the largest |v| on the grid (for the CFL estimate).
    """

    def __init__(self, max_accel: float, max_speed: float, v_bound: float) -> None:
        self.max_accel = float(max_accel)
        self.max_speed = float(max_speed)
        self.v_bound = float(v_bound)
        bound = jnp.full(2, self.max_accel)
        super().__init__("min", "max", hj.sets.Box(-bound, bound), _zero_disturbance())

    def open_loop_dynamics(self, state: Any, time: Any) -> Any:
        return jnp.array([state[2], state[3], 0.0, 0.0])

    def control_jacobian(self, state: Any, time: Any) -> Any:
        return jnp.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])

    def disturbance_jacobian(self, state: Any, time: Any) -> Any:
        return jnp.zeros((4, 1))

    def max_rates(self, spacings: tuple[float, ...]) -> tuple[float, ...]:
        return (self.v_bound, self.v_bound, self.max_accel, self.max_accel)

    def _key(self) -> tuple[Any, ...]:
        return ("di2", self.max_accel, self.max_speed, self.v_bound)

    def __hash__(self) -> int:
        return hash(self._key())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, DoubleIntegrator2D) and self._key() == other._key()

    def __repr__(self) -> str:
        return f"DoubleIntegrator2D(max_accel={self.max_accel}, max_speed={self.max_speed})"


ReachDynamics = SingleIntegrator | DoubleIntegrator2D


def cfl_time_step_s(
    dynamics: ReachDynamics, spacings: tuple[float, ...], cfl: float = 0.75
) -> float:
    """The Lax-Friedrichs CFL bound ``cfl / sum_i(alpha_i / dx_i)`` in seconds.

    hj_reachability computes the same bound from the dissipation coefficients at run
    time; we use it to size solve chunks and to estimate run time for budgets.
    """
    rates = dynamics.max_rates(spacings)
    total = sum(r / s for r, s in zip(rates, spacings, strict=True))
    return cfl / total if total > 0 else float("inf")
