"""What a solver backend returns (one solve) and what the two-phase driver returns."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class SolveOutcome:
    """One solve. ``status``: ``optimal`` | ``feasible`` (a point, optimality not proven) |
    ``infeasible`` (proven) | ``timeout`` (no point found in time) | ``error``."""

    status: str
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
