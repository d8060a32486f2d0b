"""The MILP container: ``min c·x  s.t.  row_lo <= A x <= row_hi,  col_lo <= x <= col_hi``.

``A`` is kept as COO triplets in numpy arrays (duplicates summed on conversion) and
converted to CSC/CSR without scipy. Columns flagged in ``integrality`` are integers (all
our integers are binaries: bounds [0, 1]). :class:`ModelBuilder` appends blocks of
columns and rows, each block a handful of numpy arrays, so building never creates one
Python object per constraint.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]

INF = float("inf")


@dataclass(frozen=True)
class MilpModel:
    """A finished MILP (arrays are not to be modified)."""

    col_lo: Array
    col_hi: Array
    cost: Array
    integrality: NDArray[np.int8]
    row_lo: Array
    row_hi: Array
    a_row: IntArray
    a_col: IntArray
    a_val: Array
    offset: float = 0.0
    sense: int = 1  # 1 minimise, -1 maximise

    @property
    def num_cols(self) -> int:
        return int(self.col_lo.shape[0])

    @property
    def num_rows(self) -> int:
        return int(self.row_lo.shape[0])

    @property
    def num_binaries(self) -> int:
        return int(np.count_nonzero(self.integrality))

    @property
    def nnz(self) -> int:
        return int(self.a_val.shape[0])

    def csc(self) -> tuple[IntArray, IntArray, Array]:
        """``(start, index, value)`` of ``A`` column-wise (rows sorted, duplicates summed)."""
        return _compress(self.a_col, self.a_row, self.a_val, self.num_cols)

    def csr(self) -> tuple[IntArray, IntArray, Array]:
        """``(start, index, value)`` of ``A`` row-wise."""
        return _compress(self.a_row, self.a_col, self.a_val, self.num_rows)

    def with_cost(self, cost: Array, offset: float = 0.0) -> MilpModel:
        return _replace(self, cost=np.asarray(cost, dtype=float), offset=offset)

    def with_col_bounds(self, cols: IntArray, lo: Array, hi: Array) -> MilpModel:
        col_lo = self.col_lo.copy()
        col_hi = self.col_hi.copy()
        col_lo[cols] = lo
        col_hi[cols] = hi
        return _replace(self, col_lo=col_lo, col_hi=col_hi)

    def with_rows(
        self, lo: Array, hi: Array, a_row: IntArray, a_col: IntArray, a_val: Array
    ) -> MilpModel:
        """This model with rows ``lo <= A' x <= hi`` appended (``a_row`` counts from 0 for
        the first new row): a restriction, so each of its points is one of this model's."""
        return _replace(
            self,
            row_lo=np.concatenate([self.row_lo, np.asarray(lo, dtype=float)]),
            row_hi=np.concatenate([self.row_hi, np.asarray(hi, dtype=float)]),
            a_row=np.concatenate([self.a_row, np.asarray(a_row, dtype=np.int64) + self.num_rows]),
            a_col=np.concatenate([self.a_col, np.asarray(a_col, dtype=np.int64)]),
            a_val=np.concatenate([self.a_val, np.asarray(a_val, dtype=float)]),
        )

    def residual(self, x: Array) -> float:
        """The largest bound or row violation of ``x`` (0 for a feasible point)."""
        ax = np.zeros(self.num_rows)
        np.add.at(ax, self.a_row, self.a_val * x[self.a_col])
        viol = [
            np.maximum(self.col_lo - x, 0.0),
            np.maximum(x - self.col_hi, 0.0),
            np.maximum(self.row_lo - ax, 0.0),
            np.maximum(ax - self.row_hi, 0.0),
        ]
        return float(max((float(v.max()) if v.size else 0.0) for v in viol))


def _cat_i(xs: list[IntArray]) -> IntArray:
    return np.concatenate(xs) if xs else np.zeros(0, dtype=np.int64)


def _cat_f(xs: list[Array]) -> Array:
    return np.concatenate(xs) if xs else np.zeros(0)


def _replace(m: MilpModel, **changes: object) -> MilpModel:
    import dataclasses

    return dataclasses.replace(m, **changes)  # type: ignore[arg-type]


def _compress(
    major: IntArray, minor: IntArray, val: Array, n_major: int
) -> tuple[IntArray, IntArray, Array]:
    order = np.lexsort((minor, major))
    major_s, minor_s, val_s = major[order], minor[order], val[order]
    if major_s.size:
        new = np.ones(major_s.shape[0], dtype=bool)
        new[1:] = (major_s[1:] != major_s[:-1]) | (minor_s[1:] != minor_s[:-1])
        group = np.cumsum(new) - 1
        summed = np.zeros(int(group[-1]) + 1)
        np.add.at(summed, group, val_s)
        major_s, minor_s = major_s[new], minor_s[new]
        keep = summed != 0.0
        major_s, minor_s, val_s = major_s[keep], minor_s[keep], summed[keep]
    counts = np.bincount(major_s, minlength=n_major)
    start = np.zeros(n_major + 1, dtype=np.int64)
    np.cumsum(counts, out=start[1:])
    return start, minor_s.astype(np.int64), val_s.astype(np.float64)


@dataclass
class ModelBuilder:
    """Accumulates column and row blocks; :meth:`build` concatenates them once."""

    _col_lo: list[Array] = field(default_factory=list)
    _col_hi: list[Array] = field(default_factory=list)
    _int: list[NDArray[np.int8]] = field(default_factory=list)
    _row_lo: list[Array] = field(default_factory=list)
    _row_hi: list[Array] = field(default_factory=list)
    _a_row: list[IntArray] = field(default_factory=list)
    _a_col: list[IntArray] = field(default_factory=list)
    _a_val: list[Array] = field(default_factory=list)
    num_cols: int = 0
    num_rows: int = 0
    # bound overrides applied at build (e.g. a literal that can never be true → ub 0)
    _fix_cols: list[IntArray] = field(default_factory=list)
    _fix_hi: list[Array] = field(default_factory=list)
    _binary_cols: list[IntArray] = field(default_factory=list)

    def add_cols(
        self, count: int, lo: float | Array, hi: float | Array, binary: bool = False
    ) -> IntArray:
        """Append ``count`` columns; returns their indices."""
        ids = np.arange(self.num_cols, self.num_cols + count, dtype=np.int64)
        self._col_lo.append(np.broadcast_to(np.asarray(lo, dtype=float), (count,)).copy())
        self._col_hi.append(np.broadcast_to(np.asarray(hi, dtype=float), (count,)).copy())
        self._int.append(np.full(count, 1 if binary else 0, dtype=np.int8))
        self.num_cols += count
        return ids

    def add_rows(
        self,
        count: int,
        local_row: IntArray,
        col: IntArray,
        val: Array,
        lo: float | Array,
        hi: float | Array,
    ) -> IntArray:
        """Append ``count`` rows given their entries with row indices ``0..count-1``."""
        first = self.num_rows
        self._a_row.append(np.asarray(local_row, dtype=np.int64) + first)
        self._a_col.append(np.asarray(col, dtype=np.int64))
        self._a_val.append(np.asarray(val, dtype=float))
        self._row_lo.append(np.broadcast_to(np.asarray(lo, dtype=float), (count,)).copy())
        self._row_hi.append(np.broadcast_to(np.asarray(hi, dtype=float), (count,)).copy())
        self.num_rows += count
        return np.arange(first, first + count, dtype=np.int64)

    def set_upper(self, cols: IntArray, hi: Array | float) -> None:
        """Lower the upper bound of existing columns at build time (min with the current)."""
        cols = np.asarray(cols, dtype=np.int64)
        self._fix_cols.append(cols)
        self._fix_hi.append(np.broadcast_to(np.asarray(hi, dtype=float), cols.shape).copy())

    def make_binary(self, cols: IntArray) -> None:
        self._binary_cols.append(np.asarray(cols, dtype=np.int64))

    def col_bounds(self) -> tuple[Array, Array]:
        """Current column bounds (concatenated; for big-M computation)."""
        lo = np.concatenate(self._col_lo) if self._col_lo else np.zeros(0)
        hi = np.concatenate(self._col_hi) if self._col_hi else np.zeros(0)
        return lo, hi

    def build(self, cost: Array | None = None, offset: float = 0.0) -> MilpModel:
        col_lo, col_hi = self.col_bounds()
        integrality = np.concatenate(self._int) if self._int else np.zeros(0, dtype=np.int8)
        for cols in self._binary_cols:
            integrality[cols] = 1
        for cols, hi in zip(self._fix_cols, self._fix_hi, strict=True):
            np.minimum.at(col_hi, cols, hi)
        a_val = _cat_f(self._a_val)
        a_row = _cat_i(self._a_row)
        a_col = _cat_i(self._a_col)
        nz = a_val != 0.0
        return MilpModel(
            col_lo=col_lo,
            col_hi=col_hi,
            cost=np.zeros(self.num_cols) if cost is None else np.asarray(cost, dtype=float),
            integrality=integrality,
            row_lo=_cat_f(self._row_lo),
            row_hi=_cat_f(self._row_hi),
            a_row=a_row[nz],
            a_col=a_col[nz],
            a_val=a_val[nz],
            offset=offset,
        )
