"""From a grid value to an honest verdict: feasible / infeasible / marginal.

The grid value ``V`` at the start differs from the true value function ``V*`` by the
scheme's error. Two effects, with spacing ``Δ`` (the largest position spacing; for the
4-D grid, velocity spacing is converted to metres by the braking time,
``Δ_eff = max(Δx, Δv · v_max / a_max)``) and ``L`` the Lipschitz constant of the target and
constraint surfaces (1 for the normalised box/half-plane predicates of a map):

1. *Monotone first-order schemes* (``reach_accuracy="low"``: Lax-Friedrichs + forward
   Euler) converge like ``O(√Δ)`` (Crandall & Lions 1984; Souganidis 1985) and their
   numerical viscosity makes the front *lag*: ``V - V*`` is almost one-sided, positive
   (pessimistic) by up to ``c·L·√(Δ·ℓ)`` with ``ℓ = 1 m``. On the analytic
   single-integrator reach tests (``tests/reach/test_reach_shapes.py``; box targets, random
   starts, horizons 1-4 s) the largest positive error was 0.72 / 0.31 / 0.22 / 0.12 m at
   Δ = 0.5 / 0.2 / 0.1 / 0.05 m, below ``1.1·√Δ`` = 0.78 / 0.49 / 0.35 / 0.25; the
   largest negative error was below ``0.03``.
2. *ENO2/WENO + TVD-RK2/3* (``medium``/``high``) are not monotone and have no general
   rate, but measured 0.36 / 0.22 / 0.14 m at Δ = 0.5 / 0.2 / 0.1 (below ``0.7·√Δ``) and
   negative errors below 0.04.

So, with ``tol_hi = c_acc · L · √(Δ_eff · 1 m)`` (c = 1.1 low, 0.7 otherwise) and
``tol_lo = max(0.25 · tol_hi, 0.5·L·Δ_eff)`` (interpolation of an L-Lipschitz function on
cells of size Δ errs by at most ``L·Δ·√n/2``; the lower side also covers that):

* ``V > tol_hi``  → infeasible (the true value is positive),
* ``V < -tol_lo`` → feasible,
* otherwise       → marginal (numerically undecided: refine the grid, never a guess).

``margin`` is ``-V`` (metres of slack); the report gives both tolerances.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

Verdict = Literal["feasible", "infeasible", "marginal"]

_C_HI = {"low": 1.1, "medium": 0.7, "high": 0.7, "very_high": 0.7}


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


def tolerance(spacing_m: float, accuracy: str, lipschitz: float = 1.0, ndim: int = 2) -> Tolerance:
    """The marginal band for a grid of effective spacing ``spacing_m`` (see module doc)."""
    lip = max(1.0, lipschitz)
    hi = _C_HI.get(accuracy, 1.1) * lip * math.sqrt(spacing_m)
    lo = max(0.25 * hi, 0.5 * lip * spacing_m * math.sqrt(ndim) / 2)
    return Tolerance(hi=hi, lo=lo)


EXACT = Tolerance(hi=1e-9, lo=1e-9)  # for values computed without a grid (state formulas)
