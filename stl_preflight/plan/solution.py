"""What a solver backend is and returns: the ``Solver`` protocol and one solve's outcome.

The HiGHS (:func:`.solve_highs.solve_highs`) and Gurobi (:func:`.solve_gurobi.
solve_gurobi`) backends are both a :class:`Solver` (the typed form of stlpy's
``STLSolver`` base class): one MILP solve of a :class:`.model.MilpModel` within a time
limit and a relative MIP gap, on ``threads`` threads (0: the solver's default), from an
optional start point, with a callback on every improving incumbent; the two-phase driver
(:func:`.solve.solve_model`) calls them through it. Their numbers (time limit, gap,
threads) have no defaults here or in the backends: they come from
:class:`stl_preflight.config.Settings`, the one place solver defaults live.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal, Protocol

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from stl_preflight.plan.model import MilpModel

IncumbentFn = Callable[[float, float, str], None]  # (objective, elapsed_s, message)

SolveStatus = Literal["optimal", "feasible", "infeasible", "timeout", "error"]
"""See :class:`SolveOutcome`."""


@dataclass(frozen=True)
class SolveOutcome:
    """One solve. ``status``: ``optimal`` | ``feasible`` (a point, optimality not proven) |
    ``infeasible`` (proven) | ``timeout`` (no point found in time) | ``error``."""

    status: SolveStatus
    x: NDArray[np.float64] | None
    objective: float | None
    bound: float | None
    gap: float | None
    nodes: int
    time_s: float
    solver: str
    raw_status: str = ""
    timed_out: bool = False
    notes: tuple[str, ...] = field(default_factory=tuple)


class Solver(Protocol):
    """One MILP solve (see the module docstring); never raises for infeasible or timeout.

    ``start``: a point handed to the solver as its first incumbent (a MIP start);
    ``first_solution``: stop at the first feasible point.
    """

    def __call__(
        self,
        model: MilpModel,
        *,
        time_limit_s: float,
        mip_gap: float,
        threads: int,
        start: NDArray[np.float64] | None = None,
        on_incumbent: IncumbentFn | None = None,
        first_solution: bool = False,
    ) -> SolveOutcome: ...
