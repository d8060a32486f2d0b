"""Progress of one ``check_feasibility`` call: per piece, and per solve chunk inside it.

The tool reports ``progress(value, total, message)`` with ``total = pieces + 1`` (the last
unit covers the parent re-checks and the pictures). Piece ``i`` owns ``[i, i + 1)``.
Inside a piece, solves report per chunk (``solver.solve`` calls its ``ProgressFn`` with
``done = 0`` when a solve starts, after every chunk, and with ``done = total`` at the end).
A piece may need several solves (its tube, nested tubes, "what blocks it" re-solves, the
deadline), and how many is not known in advance, so each new solve gets half of what is
left of the piece's unit:

    value = i + lo + (1 - lo) · frac / 2,   lo <- lo + (1 - lo) · frac_last / 2 at a new solve

which increases with every chunk and never reaches ``i + 1``. MCP asks for a strictly
increasing progress value, so a report that would not increase is dropped, and reports
closer than ``min_interval_s`` are thinned (piece boundaries are always sent; a stage
that starts inside the unit already reached, e.g. the joint check after the re-checks,
gets the midpoint of what is left of it).
"""

from __future__ import annotations

import math
import time

from stl_preflight.reach.solver import ProgressFn

MIN_INTERVAL_S = 0.02  # at most ~50 progress notifications a second


class CheckProgress:
    """Turns per-piece and per-chunk events into one increasing progress stream."""

    def __init__(
        self, outer: ProgressFn | None, pieces: int, min_interval_s: float | None = None
    ) -> None:
        self.outer = outer
        self.total = float(pieces + 1)
        self.min_interval_s = MIN_INTERVAL_S if min_interval_s is None else min_interval_s
        self._piece = 0.0
        self._label = ""
        self._lo = 0.0
        self._frac = 0.0
        self._last_value = -1.0
        self._last_time = 0.0

    def piece(self, index: int, label: str, message: str) -> None:
        """Piece ``index`` starts (``label``: its id, prefixed to chunk messages)."""
        self._piece, self._label, self._lo, self._frac = float(index), label, 0.0, 0.0
        self._emit(float(index), message, force=True)

    def finish(self, message: str) -> None:
        self._emit(self.total, message, force=True)

    def chunk(self, done: float, total: float | None, message: str) -> None:
        """A ``ProgressFn`` for the solvers (see the module doc)."""
        frac = 0.0 if not total else min(1.0, max(0.0, done / total))
        if done <= 0.0:  # a new solve inside the current piece
            self._lo += (1.0 - self._lo) * self._frac / 2.0
            self._frac = 0.0
        self._frac = max(self._frac, frac)
        value = self._piece + self._lo + (1.0 - self._lo) * self._frac / 2.0
        text = f"{self._label}: {message}" if self._label else message
        self._emit(value, text)

    def _emit(self, value: float, message: str, force: bool = False) -> None:
        if self.outer is None:
            return
        if force and value <= self._last_value:  # a later stage inside the same unit
            value = (self._last_value + math.floor(self._last_value) + 1.0) / 2.0
        if value <= self._last_value:
            return
        now = time.perf_counter()
        if not force and now - self._last_time < self.min_interval_s:
            return
        self._last_value, self._last_time = value, now
        self.outer(value, self.total, message)
