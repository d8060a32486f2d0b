"""From a grid value to an honest verdict: feasible / infeasible / marginal.

The grid value ``V`` at the start differs from the true value function ``V*`` by the
scheme's error. With ``Δ`` the largest position spacing (for the 4-D grid, velocity
spacing is converted to metres by the braking time, ``Δ_eff = max(Δx, Δv · v_max /
a_max)``) and ``L`` the Lipschitz constant of the target and constraint surfaces (1 for
the normalised box/half-plane predicates of a map):

1. *The error is one-sided and grows with the distance the front travels.* Monotone
   first-order schemes (``low``: Lax-Friedrichs + forward Euler) converge like ``O(√Δ)``
   over a fixed horizon (Crandall & Lions 1984; Souganidis 1985) and their numerical
   viscosity makes the front *lag*, so ``V - V*`` is positive (pessimistic) and
   accumulates as the front moves: measured against exact answers (box targets at
   0°/22.5°/45°, distances 1.5-20 m, horizons up to the crossing time; the norm-ball
   single integrator), the largest error sat at the decision boundary and stayed below
   ``0.3·√(Δ·(D + 1 m))`` with ``D = v·T`` the distance the vehicle can travel in the
   piece's horizon ``T``: 0.07-0.12 / 0.09-0.14 / 0.14-0.19 / 0.19-0.23 / 0.30-0.32 m at
   D = 1.5 / 3 / 6 / 10 / 20 m and Δ = 0.1 m; 0.15-0.22 / 0.22-0.30 / 0.33-0.38 /
   0.45-0.49 / 0.64-0.67 m at Δ = 0.25 m (rerun: ``bench/verdicts.py --grid-errors
   [--spacing 0.25]``; results in ``bench/results/verdicts-grid-errors-*.json``). The
   per-axis box dynamics err more on diagonals (issue 10's measurement: 0.57 m at 10 m,
   0.85 m at 20 m, Δ = 0.1, i.e. ``0.59·√(Δ·(D + 1))``). A distance-free tolerance (the
   former ``1.1·√Δ``) was therefore exceeded on long diagonal reaches: a conclusive
   "infeasible" that a plan disproved.
2. Negative errors (optimistic) stayed below 0.04 m in every measurement: the lag does
   not make the start look reachable.

So, with ``C = 0.8`` (a third above the worst measured constant, the box dynamics'),

* ``tol_hi = C · L · √(Δ_eff · (D + 1 m))``: ``V > tol_hi`` → infeasible,
* ``tol_lo = max(0.25 · 1.1 · L · √Δ_eff, L·Δ_eff·√n / 4)`` (interpolation of an
  L-Lipschitz function on cells of size Δ errs by at most ``L·Δ·√n/2``; the lower side
  also covers that): ``V < -tol_lo`` → feasible,
* otherwise marginal (numerically undecided: refine the grid, never a guess).

Where a piece admits an exact answer (``reach.exact``) the grid is not used at all.
``margin`` is ``-V`` (metres of slack); the report gives the upper tolerance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

Verdict = Literal["feasible", "infeasible", "marginal"]

C_HI = 0.8  # see the module doc (worst measured constant 0.59, box dynamics)
_C_LO = 1.1 * 0.25


@dataclass(frozen=True)
class Tolerance:
    hi: float  # above: infeasible
    lo: float  # below -lo: feasible

    def verdict(self, value: float) -> Verdict:
        if not math.isfinite(value):
            return "marginal"
        if value > self.hi:
            return "infeasible"
        if value < -self.lo:
            return "feasible"
        return "marginal"


def tolerance(
    spacing_m: float, travel_m: float, lipschitz: float = 1.0, ndim: int = 2
) -> Tolerance:
    """The marginal band for a grid of effective spacing ``spacing_m`` on a piece whose
    vehicle can travel ``travel_m`` metres within its horizon (see module doc)."""
    lip = max(1.0, lipschitz)
    hi = C_HI * lip * math.sqrt(spacing_m * (max(0.0, travel_m) + 1.0))
    lo = max(_C_LO * lip * math.sqrt(spacing_m), 0.5 * lip * spacing_m * math.sqrt(ndim) / 2)
    return Tolerance(hi=hi, lo=lo)


EXACT = Tolerance(hi=1e-9, lo=1e-9)  # for values computed without a grid (state formulas)
