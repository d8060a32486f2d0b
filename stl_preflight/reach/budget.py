"""Budgets: refuse a grid or a horizon that is too big, with the estimate and the fix.

Estimates (CPU, one core, measured on this project's grids; a GPU is much faster):
``seconds ≈ points · substeps · ns_per_point_substep`` with ~150 ns (first order) or
~300 ns (ENO2/RK2) per point and sub-step, and sub-steps ``≈ t_conv / dt_CFL`` where
``t_conv`` is the time the value function needs to converge (the crossing time of the
workspace plus the time to brake, capped by the horizon). Memory ``≈ points · 4 B ·
(12 + 6·ndim)`` (values, target, constraint, states, left/right gradients, dissipation).
"""

from __future__ import annotations

from dataclasses import dataclass

from stl_preflight.errors import BudgetError

_NS = {"low": 150e-9, "medium": 300e-9, "high": 450e-9, "very_high": 600e-9}


@dataclass(frozen=True)
class Estimate:
    points: int
    substeps: int
    seconds: float
    memory_mb: float

    def text(self) -> str:
        return (
            f"{self.points:,} grid points, ~{self.substeps:,} sub-steps per solve, "
            f"est. {self.seconds:.1f} s and {self.memory_mb:.0f} MB per solve on one CPU core"
        )


def estimate(points: int, ndim: int, substeps: int, accuracy: str) -> Estimate:
    seconds = points * substeps * _NS.get(accuracy, 300e-9)
    memory = points * 4 * (12 + 6 * ndim) / 1e6
    return Estimate(points, substeps, seconds, memory)


def check_grid(est: Estimate, max_points: int, what: str, spacing_setting: str) -> None:
    if est.points > max_points:
        raise BudgetError(
            f"the {what} would have {est.text()}; that is over the budget "
            f"Settings.max_grid_points={max_points:,}",
            fix=(
                f"raise Settings.max_grid_points to at least {est.points:,}, or coarsen the grid "
                f"with Settings.{spacing_setting}"
            ),
            code="grid_budget",
        )


def check_horizon(steps: int, max_steps: int, text: str) -> None:
    if steps > max_steps:
        raise BudgetError(
            f"{text} reads {steps} steps ahead; that is over the budget "
            f"Settings.max_horizon_steps={max_steps}",
            fix=(
                f"shorten the time windows of {text} (or use a coarser time_step_s in the mission), "
                f"or raise Settings.max_horizon_steps to at least {steps}"
            ),
            code="horizon_budget",
        )


def check_time(est: Estimate, limit_s: float, what: str) -> None:
    """Refuse a model whose *single* solve is estimated over the wall-clock budget."""
    if est.seconds > limit_s:
        raise BudgetError(
            f"one solve on the {what} grid would take {est.text()}; that is over the budget "
            f"Settings.reach_time_limit_s={limit_s:g}",
            fix=(
                f"raise Settings.reach_time_limit_s to at least {est.seconds:.0f}, or coarsen the "
                "grid (Settings.reach_spacing_m, reach_spacing_4d_m, reach_velocity_points)"
            ),
            code="time_budget",
        )
