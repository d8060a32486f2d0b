"""Interval bounds with units: ``[500s:1500s]``, ``[0, 5 s]``, ``[0, 2 min]``, ``[0:100ms]``.

A spec's intervals are numbers in its ``time_unit`` (``step``, the default, or ``s``). A
bound written with a unit is converted into that unit:

* ``time_unit: s``: ``ms``, ``s``, ``min``, ``h`` become seconds exactly; ``steps`` needs
  the mission's ``time_step_s`` (``k steps = k·dt`` seconds).
* ``time_unit: step`` with the mission's ``time_step_s`` known: ``t`` seconds is
  ``t / dt`` steps, which must be a whole number (within 1e-9): a bound between two steps
  is an error that names both neighbours, never a silent rounding.
* no ``time_unit`` and no ``time_step_s`` (a spec checked without a mission): the units
  say the writer counts seconds, so the spec's unit becomes ``s`` — provided every
  nonzero bound carries a unit; a mix (``F[0,10] a & G[0,5 s] b``) is an error, since
  ``10`` could be steps or seconds.

``X`` / ``next`` is one time step: ``F[1,1]`` in steps, ``F[dt,dt]`` in seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from stl_preflight.stl.ast import TimeUnit
from stl_preflight.stl.printer import num_text

#: seconds per unit, as written after a bound (case-sensitive: ``M`` is not ``min``)
SECONDS: dict[str, float] = {
    "ms": 1e-3,
    "s": 1.0,
    "sec": 1.0,
    "secs": 1.0,
    "second": 1.0,
    "seconds": 1.0,
    "min": 60.0,
    "mins": 60.0,
    "minute": 60.0,
    "minutes": 60.0,
    "h": 3600.0,
    "hr": 3600.0,
    "hour": 3600.0,
    "hours": 3600.0,
}
STEPS = frozenset({"step", "steps"})
UNITS = frozenset(SECONDS) | STEPS


class WantsSeconds(Exception):
    """A bound has a unit, the spec gave no ``time_unit`` and there is no mission time
    step: the parser starts again with ``time_unit: s`` (:class:`Clock` ``inferred``)."""


@dataclass
class Clock:
    """How interval numbers are read: the spec's unit, whether the spec named it, the
    mission's step (``None``: unknown), and whether the unit was inferred from units."""

    time_unit: TimeUnit = "step"
    explicit: bool = False
    time_step_s: float | None = None
    inferred: bool = False

    def convert(self, value: float, unit: str) -> float | str:
        """``value unit`` in the spec's unit, or the reason it cannot be (a message)."""
        dt = self.time_step_s
        if unit in STEPS:
            if self.time_unit == "step":
                return value
            if dt is None:
                return "a bound in steps needs the mission's time step, and none is known here"
            return value * dt
        seconds = value * SECONDS[unit]
        if self.time_unit == "s":
            return seconds
        if dt is None:
            if not self.explicit:
                raise WantsSeconds
            return (
                f'a bound in {unit} needs the mission\'s time step: the spec says "time_unit": '
                '"step" and no mission time step is known here'
            )
        steps = seconds / dt
        whole = round(steps)
        if abs(steps - whole) > 1e-9 * max(1.0, abs(steps)):
            lo, hi = math.floor(steps), math.ceil(steps)
            return (
                f"{num_text(value)} {unit} is {num_text(steps)} time steps of {num_text(dt)} s, "
                f"not a whole number: the nearest bounds are {num_text(lo * dt)} s ({lo} steps) "
                f"and {num_text(hi * dt)} s ({hi} steps)"
            )
        return float(whole)

    def step(self) -> float | None:
        """One time step in the spec's unit (``X`` / ``next``), or None if unknown."""
        if self.time_unit == "step":
            return 1.0
        return self.time_step_s
