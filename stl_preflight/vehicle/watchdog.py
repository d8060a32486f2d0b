"""In-flight watchdog: telemetry freshness and the geofence, on the flight's clock.

It never trusts the link library to notice a dead link (cflib 0.1.34 can deadlock when
a UDP peer's port closes during a send): the runner feeds it each sample with the time
it counts from and ticks it with the current time, both on the flight's clock
(``vehicle.clock``: the host's monotonic clock and the sample's arrival for a vehicle
over a link; simulated time for the built-in sim, which moves only when the runner has
judged what came before), and it escalates

    fresh ──(age > timeout_s)──▶ HOLD ──(still stale hold_s later)──▶ LAND

Once it has fired the flight is over: telemetry that comes back does not resume a timed
plan (its timing is gone), the vehicle lands. A sample outside the geofence expanded by
``margin_m`` lands at once. Pure logic (no threads), so it is tested without a vehicle.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from stl_preflight.vehicle.base import Geofence, TelemetrySample

Action = Literal["hold", "land"]


@dataclass
class Watchdog:
    timeout_s: float
    hold_s: float
    fence: Geofence | None = None
    margin_m: float = 0.3
    state: Literal["ok", "hold", "land"] = "ok"
    events: list[str] = field(default_factory=list)
    _last_s: float | None = None
    _hold_since: float | None = None

    def arm(self, now_s: float) -> None:
        """Start watching (the first sample is due within ``timeout_s`` of now)."""
        self._last_s = now_s

    def sample(self, s: TelemetrySample, at_s: float) -> Action | None:
        """A sample that counts from ``at_s`` (the flight clock's ``stamp``)."""
        self._last_s = at_s if self._last_s is None else max(self._last_s, at_s)
        if (
            self.fence is not None
            and self.state != "land"
            and not self.fence.contains((s.x, s.y, s.z), self.margin_m)
        ):
            self.state = "land"
            self.events.append(
                f"geofence breach at ({s.x:.2f}, {s.y:.2f}, {s.z:.2f}) m (margin {self.margin_m:g} m) → land"
            )
            return "land"
        return None

    def tick(self, now_s: float) -> Action | None:
        if self._last_s is None:
            return None
        age = now_s - self._last_s
        if self.state == "ok" and age > self.timeout_s:
            self.state = "hold"
            self._hold_since = now_s
            self.events.append(f"telemetry stale {age:.1f} s (limit {self.timeout_s:g} s) → hold")
            return "hold"
        if (
            self.state == "hold"
            and self._hold_since is not None
            and now_s - self._hold_since >= self.hold_s
        ):
            self.state = "land"
            self.events.append(
                f"telemetry stale {age:.1f} s after holding {self.hold_s:g} s → land"
            )
            return "land"
        return None

    @property
    def fired(self) -> bool:
        return self.state != "ok"
