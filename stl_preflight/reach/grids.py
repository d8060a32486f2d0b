"""State grids sized from the mission workspace.

Position axes cover the workspace plus a margin of ``MARGIN_CELLS`` cells on each side,
with the spacing chosen so that the workspace bounds fall on grid points (box edges on
round coordinates then do too). Targets live inside the workspace and the workspace is
a constraint of every tube, so nothing the verdict depends on touches the grid boundary
(where hj_reachability extrapolates). Velocity axes (double integrator) cover
``[-v_max - margin, v_max + margin]`` for the same reason: ``|v_i| <= v_max`` is a state
constraint inside the grid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import hj_reachability as hj
import jax.numpy as jnp
import numpy as np

MARGIN_CELLS = 3


@dataclass(frozen=True)
class GridSpec:
    """An axis-aligned uniform grid: ``names[i]`` spans ``[lo[i], hi[i]]`` with ``shape[i]`` points."""

    names: tuple[str, ...]
    lo: tuple[float, ...]
    hi: tuple[float, ...]
    shape: tuple[int, ...]

    @property
    def ndim(self) -> int:
        return len(self.shape)

    @property
    def points(self) -> int:
        return int(np.prod(self.shape))

    @property
    def spacings(self) -> tuple[float, ...]:
        return tuple(
            (h - lo) / (n - 1) for lo, h, n in zip(self.lo, self.hi, self.shape, strict=True)
        )

    def coordinate_vectors(self) -> tuple[np.ndarray, ...]:
        return tuple(
            np.linspace(lo, h, n) for lo, h, n in zip(self.lo, self.hi, self.shape, strict=True)
        )

    def mesh(self) -> dict[str, np.ndarray]:
        """The state variables as arrays over the grid (``indexing="ij"``)."""
        arrays = np.meshgrid(*self.coordinate_vectors(), indexing="ij")
        return dict(zip(self.names, arrays, strict=True))

    def hj_grid(self) -> hj.Grid:
        return _hj_grid(self)

    def contains(self, point: dict[str, float]) -> bool:
        return all(
            lo <= point[n] <= h for n, lo, h in zip(self.names, self.lo, self.hi, strict=True)
        )

    def key(self) -> str:
        parts = [
            f"{n}:{lo:.6g}:{h:.6g}:{s}"
            for n, lo, h, s in zip(self.names, self.lo, self.hi, self.shape, strict=True)
        ]
        return "|".join(parts)


@lru_cache(maxsize=16)
def _hj_grid(spec: GridSpec) -> hj.Grid:
    return hj.Grid.from_lattice_parameters_and_boundary_conditions(
        hj.sets.Box(jnp.array(spec.lo), jnp.array(spec.hi)), spec.shape
    )


def _axis(
    lo: float, hi: float, spacing: float, margin_cells: int = MARGIN_CELLS
) -> tuple[float, float, int]:
    """An axis over ``[lo, hi]`` with at most ``spacing`` between points, extended by a margin."""
    cells = max(2, math.ceil((hi - lo) / spacing - 1e-9))
    step = (hi - lo) / cells
    return lo - margin_cells * step, hi + margin_cells * step, cells + 2 * margin_cells + 1


def position_grid(
    bounds: dict[str, tuple[float, float]], names: tuple[str, ...], spacing_m: float
) -> GridSpec:
    """A grid over the workspace axes ``names`` (``x``, ``y`` [, ``z``])."""
    axes = [_axis(*bounds[n], spacing_m) for n in names]
    return GridSpec(
        names, tuple(a[0] for a in axes), tuple(a[1] for a in axes), tuple(a[2] for a in axes)
    )


def double_integrator_grid(
    bounds: dict[str, tuple[float, float]], spacing_m: float, max_speed: float, velocity_points: int
) -> GridSpec:
    """A 4-D grid (x, y, vx, vy): positions as ``position_grid``, velocities over
    ``[-v_max, v_max]`` with ``velocity_points`` points inside plus a 2-cell margin."""
    pos = [_axis(*bounds[n], spacing_m) for n in ("x", "y")]
    inner = max(2, velocity_points - 1)
    vel = _axis(-max_speed, max_speed, 2 * max_speed / inner, margin_cells=2)
    axes = [*pos, vel, vel]
    return GridSpec(
        ("x", "y", "vx", "vy"),
        tuple(a[0] for a in axes),
        tuple(a[1] for a in axes),
        tuple(a[2] for a in axes),
    )
