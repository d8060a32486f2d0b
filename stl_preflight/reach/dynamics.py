"""Vehicle dynamics for Hamilton-Jacobi reachability (hj_reachability).

Every model is a ``hj.ControlAndDisturbanceAffineDynamics``. The control *minimises* the
value: our value functions are negative where the piece can be satisfied (``h = -rho``),
so the vehicle steers towards negative values (reach) and away from positive ones
(avoid).

**Disturbance** (``Vehicle.disturbance``, ``D``): an input added to the control,
``ẋ = u + d`` (single integrator, m/s) or ``v̇ = u + d`` (double integrator, m/s²), with
``d`` in the horizontal disc ``|(d_x, d_y)| <= D`` (and ``|d_z| <= D``), which *maximises*
the value: the Hamiltonian is ``min_u max_d ∇V·f(x, u, d)`` (hj_reachability's game, the
disturbance choosing after the control), so ``V(0, x0) < 0`` means that *a controller
wins against every admissible disturbance*, and ``> 0`` that no controller does. For the
norm-bounded single integrator the game is a single integrator of speed ``v - D``
(``H = -(v - D)|∇V|``): ``ground_speed``, the exact method's effective speed. ``D = 0`` is
the calm model, with the zero disturbance set of before (same numbers, same cache keys).

**Bound shapes** (``Vehicle.speed_limit`` / ``accel_limit``). ``per_axis``: the control
set is the box ``[-u, u]^n`` and the Hamiltonian ``min_u ∇V·u = -u·Σ_i |∂_i V|``.
``norm`` (the default, what drones enforce): the *horizontal* control is the disc
``|(u_x, u_y)| <= u`` and the vertical one, if any, ``|u_z| <= u`` on its own, so the
Hamiltonian is ``-u·(|(∂_x V, ∂_y V)| + |∂_z V|)``, attained by the closed-form optimal
control ``-u·(∂_x V, ∂_y V)/|(∂_x V, ∂_y V)|`` (``HorizontalBall.extreme_point``). The
Lax-Friedrichs dissipation uses ``max |u_i| = u`` per axis either way (the disc's
bounding box), which keeps the scheme monotone.

Instances compare equal (and hash) by their parameters, so ``jax.jit`` with the
dynamics as a static argument reuses one compiled solver for equal models.
"""

from __future__ import annotations

from typing import Any

import hj_reachability as hj
import jax.numpy as jnp
from flax import struct

BoundShape = str  # "norm" | "per_axis" (mission.model.Vehicle.speed_limit)


def _zero_disturbance() -> hj.sets.Box:
    return hj.sets.Box(jnp.zeros(1), jnp.zeros(1))


def disturbance_set(n: int, bound: float) -> hj.sets.BoundedSet:
    """The disturbance ball of radius ``bound`` in ``n`` dimensions (the zero set if 0)."""
    return HorizontalBall(jnp.float32(bound), n) if bound > 0 else _zero_disturbance()


def disturbance_jacobian(rows: int, first: int, n: int, bound: float) -> Any:
    """``G_d``: the disturbance enters rows ``first..first+n-1`` (a zero column when calm)."""
    if bound <= 0:
        return jnp.zeros((rows, 1))
    return jnp.zeros((rows, n)).at[first : first + n, :].set(jnp.eye(n))


@struct.dataclass
class HorizontalBall(hj.sets.BoundedSet):
    """``{u : |(u_0, u_1)| <= radius, |u_i| <= radius for i >= 2}``: a disc, or a cylinder in 3-D."""

    radius: Any
    n: int = struct.field(pytree_node=False, default=2)

    def extreme_point(self, direction: Any) -> Any:
        """The point maximising ``u · direction``: the disc part along the horizontal
        direction, the vertical part at the sign of its component."""
        horizontal = self.radius * hj.utils.unit_vector(direction[..., :2])
        if self.n == 2:
            return horizontal
        vertical = jnp.where(direction[..., 2:] < 0, -self.radius, self.radius)
        return jnp.concatenate([horizontal, vertical], axis=-1)

    @property
    def bounding_box(self) -> hj.sets.Box:
        bound = jnp.full(self.n, self.radius)
        return hj.sets.Box(-bound, bound)


def control_set(n: int, bound: float, shape: BoundShape) -> hj.sets.BoundedSet:
    """The box (``per_axis``) or the horizontal ball (``norm``) of radius ``bound``."""
    if shape == "per_axis":
        b = jnp.full(n, bound)
        return hj.sets.Box(-b, b)
    if shape == "norm":
        return HorizontalBall(jnp.float32(bound), n)
    raise ValueError(f"a bound shape is 'norm' or 'per_axis', not {shape!r}")


class SingleIntegrator(hj.ControlAndDisturbanceAffineDynamics):
    """``dx_i/dt = u_i`` with ``|(u_x, u_y)| <= max_speed`` (``norm``) or ``|u_i| <= max_speed``
    (``per_axis``), i = 1..n, n = 2 or 3.

    State ``(x, y[, z])`` in metres, control the velocity in m/s. The reachable
    displacement in time ``T`` is the disc of radius ``vT`` (norm) or the box
    ``[-vT, vT]^n`` (per axis).
    Also the *speed-limited abstraction* of the double integrator (see
    ``stl_preflight.reach.abstraction``).
    """

    def __init__(
        self, ndim: int, max_speed: float, limit: BoundShape = "norm", disturbance: float = 0.0
    ) -> None:
        self.n = int(ndim)
        self.max_speed = float(max_speed)
        self.limit = limit
        self.disturbance = float(disturbance)
        super().__init__(
            "min",
            "max",
            control_set(self.n, self.max_speed, limit),
            disturbance_set(self.n, self.disturbance),
        )

    @property
    def ground_speed(self) -> float:
        """The speed a controller can make good against every disturbance: ``v - D`` (norm)."""
        return self.max_speed - self.disturbance

    def open_loop_dynamics(self, state: Any, time: Any) -> Any:
        return jnp.zeros(self.n)

    def control_jacobian(self, state: Any, time: Any) -> Any:
        return jnp.eye(self.n)

    def disturbance_jacobian(self, state: Any, time: Any) -> Any:
        return disturbance_jacobian(self.n, 0, self.n, self.disturbance)

    def max_rates(self, spacings: tuple[float, ...]) -> tuple[float, ...]:
        """``max |dx_i/dt|`` per axis (for the CFL time step)."""
        return (self.max_speed + self.disturbance,) * self.n

    def _key(self) -> tuple[Any, ...]:
        return ("si", self.n, self.max_speed, self.limit, self.disturbance)

    def __hash__(self) -> int:
        return hash(self._key())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, SingleIntegrator) and self._key() == other._key()

    def __repr__(self) -> str:
        wind = f", disturbance={self.disturbance}" if self.disturbance else ""
        return (
            f"SingleIntegrator(ndim={self.n}, max_speed={self.max_speed}, limit={self.limit}{wind})"
        )


class DoubleIntegrator2D(hj.ControlAndDisturbanceAffineDynamics):
    """``dx/dt = vx, dy/dt = vy, dvx/dt = ax, dvy/dt = ay``, ``|(ax, ay)| <= max_accel``
    (``accel_limit: norm``) or ``|a_i| <= max_accel`` (``per_axis``).

    State ``(x, y, vx, vy)``. The speed bound is not part of the vector field: it is a
    *state constraint* of every tube (``tubes.py`` adds ``|(vx, vy)| - max_speed``, or
    ``max_i |v_i| - max_speed`` per axis, to the constraint), and the velocity axes of the grid
    extend a margin beyond it so the constraint never touches the grid boundary.
    ``v_bound`` is the largest |v| on the grid (for the CFL estimate).
    """

    def __init__(
        self,
        max_accel: float,
        max_speed: float,
        v_bound: float,
        limit: BoundShape = "norm",
        disturbance: float = 0.0,
    ) -> None:
        self.max_accel = float(max_accel)
        self.max_speed = float(max_speed)
        self.v_bound = float(v_bound)
        self.limit = limit
        self.disturbance = float(disturbance)
        super().__init__(
            "min",
            "max",
            control_set(2, self.max_accel, limit),
            disturbance_set(2, self.disturbance),
        )

    def open_loop_dynamics(self, state: Any, time: Any) -> Any:
        return jnp.array([state[2], state[3], 0.0, 0.0])

    def control_jacobian(self, state: Any, time: Any) -> Any:
        return jnp.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])

    def disturbance_jacobian(self, state: Any, time: Any) -> Any:
        return disturbance_jacobian(4, 2, 2, self.disturbance)

    def max_rates(self, spacings: tuple[float, ...]) -> tuple[float, ...]:
        a = self.max_accel + self.disturbance
        return (self.v_bound, self.v_bound, a, a)

    def _key(self) -> tuple[Any, ...]:
        return ("di2", self.max_accel, self.max_speed, self.v_bound, self.limit, self.disturbance)

    def __hash__(self) -> int:
        return hash(self._key())

    def __eq__(self, other: object) -> bool:
        return isinstance(other, DoubleIntegrator2D) and self._key() == other._key()

    def __repr__(self) -> str:
        return (
            f"DoubleIntegrator2D(max_accel={self.max_accel}, max_speed={self.max_speed}, "
            f"limit={self.limit}"
            + (f", disturbance={self.disturbance})" if self.disturbance else ")")
        )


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
