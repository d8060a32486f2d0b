"""The clock a flight is watched on: the host's for a link, the vehicle's for the built-in sim.

The flight worker (``flights._run``) judges telemetry freshness, holds, landing deadlines
and its own pace on a ``FlightClock``:

* ``HostClock`` (Crazyflie, MAVLink: a vehicle over a real or simulated link). The vehicle
  flies on its own clock whatever this host does, so staleness is what the host sees:
  ``now`` is ``time.monotonic()``, a sample counts from when it *arrived*
  (``host_time_s``), and the worker polls every ``POLL_S`` wall seconds. A vehicle-time
  span ``s`` takes ``s / time_scale`` wall seconds, plus the link's slack.
* ``VehicleClock`` (the built-in simulator, in lockstep). The simulated vehicle lives
  in this process: it advances only when the worker asks (``advance``), one
  ``LOCKSTEP_S`` of simulated time per poll, after the worker has read and judged every
  sample so far. ``now`` is the simulated time, a sample counts from its
  ``vehicle_time_s``, spans are simulated seconds. A stalled worker (host load, a slow
  disk under a telemetry write) stalls the simulated world with it, so nothing it does
  decides when a hold or a landing happens in flight: the outcome depends on the plan,
  the disturbance and its seed only. (Stale telemetry on the sim is the injected link
  loss, ``Disturbance.link_loss_s``, and it is seen in simulated time.) The simulator
  still paces itself against the wall clock (``Settings.sim_time_scale``; 0: unpaced).
"""

from __future__ import annotations

import time
from typing import Literal, Protocol

from stl_preflight.vehicle.base import TelemetrySample

POLL_S = 0.02
"""Wall seconds between the worker's looks at a link (``HostClock.wait``)."""
LOCKSTEP_S = 0.05
"""Simulated seconds the built-in sim advances per look (``VehicleClock.wait``): one
telemetry period, so every sample is judged before the next one is flown."""


class FlightClock(Protocol):
    kind: Literal["host", "vehicle"]

    def now(self) -> float:
        """The current time on this clock (seconds)."""
        ...

    def stamp(self, sample: TelemetrySample) -> float:
        """When ``sample`` counts from, on this clock."""
        ...

    def wait(self) -> None:
        """Let one poll period pass."""
        ...

    def span(self, vehicle_s: float, slack_s: float) -> float:
        """How long, on this clock, ``vehicle_s`` seconds of vehicle motion may take, plus
        ``slack_s`` (a deadline's allowance for a slow link or a slow start)."""
        ...


class HostClock:
    """The host's monotonic clock (a vehicle over a link; see the module docstring)."""

    kind: Literal["host", "vehicle"] = "host"

    def __init__(self, time_scale: float) -> None:
        self.time_scale = time_scale

    def now(self) -> float:
        return time.monotonic()

    def stamp(self, sample: TelemetrySample) -> float:
        return sample.host_time_s

    def wait(self) -> None:
        time.sleep(POLL_S)

    def span(self, vehicle_s: float, slack_s: float) -> float:
        return slack_s + vehicle_s / self.time_scale


class Stepped(Protocol):
    """A simulated vehicle that moves only when told to (``SimBackend`` in lockstep)."""

    def vehicle_time(self) -> float: ...

    def advance(self, seconds: float) -> None: ...


class VehicleClock:
    """The simulated vehicle's own time, advanced by the worker (module docstring)."""

    kind: Literal["host", "vehicle"] = "vehicle"

    def __init__(self, vehicle: Stepped) -> None:
        self.vehicle = vehicle

    def now(self) -> float:
        return self.vehicle.vehicle_time()

    def stamp(self, sample: TelemetrySample) -> float:
        return sample.vehicle_time_s

    def wait(self) -> None:
        self.vehicle.advance(LOCKSTEP_S)

    def span(self, vehicle_s: float, slack_s: float) -> float:
        return vehicle_s + slack_s
