"""Tight big-M constants, one per predicate row, from the variable bounds.

A predicate row ``a·x + c_r·r <= b`` made conditional on a literal ``z`` is

    a·x + c_r·r + M·z <= b + M        (z = 1: the row; z = 0: slack)

which is valid for every ``x`` in its box iff ``M >= max_box(a·x) + c_r·r_hi − b``. The
box is the variables' own bounds: the workspace for positions, ``±max_speed`` for
velocities, the start state at step 0 (a point). Taking ``M`` equal to that maximum is
the tightest valid choice (Raman et al. use one large constant for all rows; a loose
``M`` weakens the LP relaxation and slows branch and bound). Two consequences:

* ``M <= 0``: the row holds everywhere in the box; it is dropped.
* ``min_box(a·x) + c_r·r_lo > b``: the row can never hold; its literal is fixed to 0
  (or, for a required row, the row is kept and makes the MILP infeasible).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]


def row_range(cols: IntArray, vals: Array, col_lo: Array, col_hi: Array) -> tuple[Array, Array]:
    """``(min, max)`` of ``Σ_j vals[i, j]·x[cols[i, j]]`` over the box, for each row ``i``.

    ``cols`` and ``vals`` have shape ``(rows, k)``.
    """
    if cols.size == 0:
        zeros = np.zeros(cols.shape[0])
        return zeros, zeros.copy()
    lo = col_lo[cols]
    hi = col_hi[cols]
    a_lo = vals * lo
    a_hi = vals * hi
    with np.errstate(invalid="ignore"):
        mins = np.where(vals >= 0, a_lo, a_hi)
        maxs = np.where(vals >= 0, a_hi, a_lo)
    mins = np.where(vals == 0, 0.0, mins)
    maxs = np.where(vals == 0, 0.0, maxs)
    return mins.sum(axis=1), maxs.sum(axis=1)


def big_m(row_max: Array, b: Array, r_coef: float, r_hi: float) -> Array:
    """The tightest valid ``M`` for each row (may be <= 0: the row is redundant)."""
    return row_max + r_coef * r_hi - b
