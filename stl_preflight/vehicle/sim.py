"""The built-in simulator: deterministic, seeded, faster than real time.

It flies the plan's timed reference ``(p_ref(t), v_ref(t))`` (``FlightPlan.reference``)
with the mission's vehicle dynamics, integrated with a fixed step ``dt = 0.01 s``
(semi-implicit Euler) on each horizontal axis:

* double integrator: ``a = sat_A(a_ref + kp (p_ref − p) + kd (v_ref − v)) + d(t)``,
  ``v ← sat_V(v + a dt)``, ``p ← p + v dt`` with ``|a| ≤ max_accel`` (``A``), ``|v| ≤ max_speed``
  (``V``), ``kp = 4 s⁻²``, ``kd = 4 s⁻¹`` (``mission.wind``'s gains). The bounds have the mission's shape
  (``vehicle.speed_limit`` / ``accel_limit``): ``norm`` scales the horizontal vector onto
  the disc, ``per_axis`` clips each component; a wind ``w`` may add ``|w|`` to the speed. Wind ``w`` pushes with ``d = w / τ + n``, ``τ = 1 s``
  (the drag a wind of ``w`` exerts on a vehicle at rest), so a wind stronger than the
  acceleration budget wins.
* single integrator: ``v = sat_V(v_ref + kp (p_ref − p)) + w + n``, ``p ← p + v dt`` with
  ``kp = 2 s⁻¹``.

**Gusts** (``gust_mps`` > 0): a wind added to ``wind_mps`` that changes every
``gust_period_s`` seconds of flight to a vector drawn uniformly from the disc of radius
``gust_mps`` (``numpy.random.default_rng((seed, 1))``): piecewise constant, always within
the bound. For a double integrator a gust of ``g`` m/s pushes with ``g / τ`` m/s², so
``gust_mps = D·τ`` (τ = 1 s) flies the mission's ``vehicle.disturbance`` ``D`` in m/s².
The loop gains are :mod:`stl_preflight.mission.wind`'s, whose error bounds size the plan
margins.

``n`` is zero-mean Gaussian noise (``noise_std``) from ``numpy.random.default_rng(seed)``:
the same plan, disturbance and seed give the same flown trajectory (the reference is
followed in simulated time, whatever the wall clock does). Altitude follows its target at
``≤ 0.5 m/s``. Telemetry comes at 20 Hz simulated time, paced at ``time_scale`` simulated
seconds per wall second (``Settings.sim_time_scale``; 0 or less: unpaced).

**Who moves the clock.** ``lockstep=True`` (what a flight gets, ``flights.make_backend``):
no thread; the simulated world advances only in :meth:`advance`, called by the flight
worker through its :class:`~stl_preflight.vehicle.clock.VehicleClock` after it has read
and judged every sample so far (and by :meth:`takeoff` itself). A late worker then
delays the flight in wall time and changes nothing in it: commands (hold, land) act at
the same simulated instant on any host load, and the same seed flies the same samples.
``lockstep=False`` (direct use): a physics thread steps on its own, paced the same way.

``link_loss_at_s``/``link_loss_s`` (mission time) silence the telemetry for a while, to
exercise the freshness watchdog.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from stl_preflight.errors import VehicleError
from stl_preflight.mission.wind import DI_POLE, SI_GAIN
from stl_preflight.vehicle.base import (
    FlightPlan,
    Geofence,
    LinkInfo,
    Preflight,
    TelemetrySample,
    Vec3,
)
from stl_preflight.vehicle.clock import LOCKSTEP_S, FlightClock, HostClock, VehicleClock

DT_S = 0.01
TELEMETRY_PERIOD_S = 0.05
CLIMB_MPS = 0.5
WIND_TAU_S = 1.0
KP_SI = SI_GAIN  # the tracking gains of mission.wind (its error bounds size the plan margins)
KP_DI = DI_POLE**2
KD_DI = 2.0 * DI_POLE


@dataclass(frozen=True)
class Disturbance:
    """Optional disturbance for the simulator (all in the mission frame)."""

    wind_mps: tuple[float, float] = (0.0, 0.0)
    gust_mps: float = 0.0
    gust_period_s: float = 1.0
    noise_std: float = 0.0
    seed: int = 0
    link_loss_at_s: float | None = None
    link_loss_s: float = 0.0

    @classmethod
    def from_mapping(cls, d: Mapping[str, Any] | None) -> Disturbance:
        if not d:
            return cls()
        unknown = sorted(set(d) - set(cls.__dataclass_fields__))
        if unknown:
            raise VehicleError(
                f"unknown disturbance field(s) {unknown}",
                fix=f"use only {sorted(cls.__dataclass_fields__)}, e.g. {{'wind_mps': [0.5, 0], 'noise_std': 0.02, 'seed': 1}}",
                code="bad_disturbance",
            )
        wind = tuple(float(v) for v in d.get("wind_mps", (0.0, 0.0)))
        if len(wind) != 2 or not all(math.isfinite(v) for v in wind):
            raise VehicleError(
                f"disturbance wind_mps must be [wx, wy] in m/s, got {d.get('wind_mps')!r}",
                code="bad_disturbance",
            )
        noise = float(d.get("noise_std", 0.0))
        if noise < 0:
            raise VehicleError(
                f"disturbance noise_std must be >= 0, got {noise}", code="bad_disturbance"
            )
        gust = float(d.get("gust_mps", 0.0))
        period = float(d.get("gust_period_s", 1.0))
        if not (math.isfinite(gust) and gust >= 0 and math.isfinite(period) and period > 0):
            raise VehicleError(
                f"disturbance gust_mps must be >= 0 and gust_period_s > 0, got {gust!r}, {period!r}",
                fix="e.g. {'gust_mps': 0.2, 'gust_period_s': 1.0, 'seed': 3}",
                code="bad_disturbance",
            )
        at = d.get("link_loss_at_s")
        return cls(
            wind_mps=(wind[0], wind[1]),
            gust_mps=gust,
            gust_period_s=period,
            noise_std=noise,
            seed=int(d.get("seed", 0)),
            link_loss_at_s=None if at is None else float(at),
            link_loss_s=float(d.get("link_loss_s", 0.0)),
        )


class SimBackend:
    """The built-in simulated vehicle (implements ``VehicleBackend``)."""

    name = "sim"

    def __init__(
        self,
        *,
        time_scale: float = 10.0,
        disturbance: Disturbance | None = None,
        start: Vec3 | None = None,
        lockstep: bool = False,
    ) -> None:
        # <= 0 or inf: unpaced ("as fast as possible", Settings.sim_time_scale)
        self.time_scale = float(time_scale) if time_scale > 0 else math.inf
        self.lockstep = lockstep
        self._pace0: tuple[float, float] | None = None  # (wall, simulated) time pacing counts from
        self.disturbance = disturbance or Disturbance()
        self._rng = np.random.default_rng(self.disturbance.seed)
        self._gust_rng = np.random.default_rng((self.disturbance.seed, 1))
        self._gust = (0.0, 0.0)
        self._gust_until = -math.inf
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._start = start
        self.t = 0.0  # simulated time
        self.p = [0.0, 0.0, 0.0]
        self.v = [0.0, 0.0, 0.0]
        self.armed = False
        self.phase = "ground"  # ground | takeoff | path | hold | land
        self._plan: FlightPlan | None = None
        self._path_t0 = 0.0
        self._target: list[float] = [0.0, 0.0, 0.0]
        self._samples: list[TelemetrySample] = []
        self._next_sample_t = 0.0
        self.moved = False  # anything commanded that moves the vehicle

    # ------------------------------------------------------------------ lifecycle
    def connect(self, timeout_s: float) -> LinkInfo:
        if self._thread is None and not self.lockstep:
            self._thread = threading.Thread(target=self._run, name="sim-physics", daemon=True)
            self._thread.start()
        return LinkInfo(
            simulated=True, evidence="built-in simulator (stl_preflight.vehicle.sim)", name="sim"
        )

    def preflight(
        self, plan: FlightPlan, *, min_battery_fraction: float, start_tolerance_m: float
    ) -> Preflight:
        with self._lock:
            if self._start is None and self.phase == "ground" and not self.moved:
                # the simulated vehicle is placed on the ground at the plan's start
                self.p = [plan.start[0], plan.start[1], 0.0]
                self._target = list(self.p)
            pos = tuple(self.p)
        problems = []
        dist = math.hypot(pos[0] - plan.start[0], pos[1] - plan.start[1])
        if dist > start_tolerance_m:
            problems.append(f"vehicle is {dist:.2f} m from the plan's start {plan.start[:2]}")
        return Preflight(
            ok=not problems,
            battery_fraction=1.0,
            estimator_ok=True,
            armable=True,
            problems=tuple(problems),
        )

    def upload_geofence(self, fence: Geofence) -> str:
        return "geofence enforced by the flight watchdog (the simulator has no onboard fence)"

    def arm(self) -> None:
        with self._lock:
            self.armed = True

    def takeoff(self, altitude_m: float, timeout_s: float) -> None:
        with self._lock:
            if not self.armed:
                raise VehicleError(
                    "takeoff refused: the simulated vehicle is not armed", code="not_armed"
                )
            self.moved = True
            self._target = [self.p[0], self.p[1], altitude_m]
            self.phase = "takeoff"
        # timeout_s is on the flight's clock: simulated seconds in lockstep, else wall seconds
        now = self.vehicle_time if self.lockstep else time.monotonic
        deadline = now() + timeout_s
        while now() < deadline and not self._stop.is_set():
            with self._lock:
                if abs(self.p[2] - altitude_m) < 0.02:
                    self.phase = "hold"
                    return
            if self.lockstep:
                self.advance(LOCKSTEP_S)
            else:
                time.sleep(0.005)
        raise VehicleError(
            f"takeoff did not reach {altitude_m} m within {timeout_s:.1f} s", code="takeoff_timeout"
        )

    def start_path(self, plan: FlightPlan) -> float:
        with self._lock:
            self._plan = plan
            self._path_t0 = self.t
            self.phase = "path"
            return self.t

    def path_done(self) -> bool:
        with self._lock:
            return (
                self._plan is not None
                and self.phase == "path"
                and self.t - self._path_t0 >= self._plan.duration_s
            )

    def hold(self) -> None:
        with self._lock:
            if self.phase in ("path", "takeoff", "hold"):
                self._target = list(self.p)
                self.phase = "hold"

    def land(self) -> None:
        with self._lock:
            if self.phase != "ground":
                self._target = [self.p[0], self.p[1], 0.0]
                self.phase = "land"

    def emergency_stop(self) -> None:
        with self._lock:
            self.armed = False
            self.phase = "ground"
            self.p[2] = 0.0
            self.v = [0.0, 0.0, 0.0]

    def landed(self) -> bool:
        with self._lock:
            return self.phase == "ground"

    def poll(self) -> list[TelemetrySample]:
        with self._lock:
            out, self._samples = self._samples, []
        return out

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)

    @property
    def position(self) -> Vec3:
        with self._lock:
            return (self.p[0], self.p[1], self.p[2])

    # ------------------------------------------------------------------ physics
    def flight_clock(self) -> FlightClock:
        """The clock the flight worker watches this vehicle on (module docstring)."""
        return VehicleClock(self) if self.lockstep else HostClock(self.time_scale)

    def vehicle_time(self) -> float:
        with self._lock:
            return self.t

    def advance(self, seconds: float) -> None:
        """Lockstep: fly ``seconds`` of simulated time (whole steps) in the caller's thread,
        then wait until the pace (``time_scale``) allows it. Behind the pace (after the
        caller was late) it does not wait: the flight keeps its wall-clock length."""
        if not self.lockstep:
            raise VehicleError(
                "advance() is for a simulator in lockstep; this one steps on its own thread",
                fix="create it with SimBackend(lockstep=True), or let its thread fly",
                code="sim_not_lockstep",
            )
        for _ in range(max(1, round(seconds / DT_S))):
            with self._lock:
                self._step()
        time.sleep(self._lag())

    def _lag(self) -> float:
        """Wall seconds the simulated time is ahead of its pace (0 when behind or unpaced)."""
        if self._pace0 is None:
            self._pace0 = (time.monotonic(), self.t)
        wall0, sim0 = self._pace0
        return max((self.t - sim0) / self.time_scale - (time.monotonic() - wall0), 0.0)

    def _run(self) -> None:
        while not self._stop.is_set():
            with self._lock:
                for _ in range(5):
                    self._step()
            # unpaced (no lag, ever): sleep(0) still hands the GIL to the flight worker
            time.sleep(self._lag())

    def _step(self) -> None:
        v = self._plan.mission.vehicle if self._plan is not None else None
        if self.phase == "path" and self._plan is not None and v is not None:
            tm = self.t - self._path_t0
            (pr, vr) = self._plan.reference(tm)
            (_, vr2) = self._plan.reference(tm + DT_S)
            ar = ((vr2[0] - vr[0]) / DT_S, (vr2[1] - vr[1]) / DT_S, (vr2[2] - vr[2]) / DT_S)
            self._horizontal(
                pr, vr, ar, v.is_double, v.max_speed, v.accel, (v.speed_limit, v.accel_limit)
            )
            self._vertical(pr[2])
        elif self.phase in ("takeoff", "hold", "land"):
            tgt = self._target
            speed = v.max_speed if v is not None else 1.0
            accel = v.accel if v is not None else 0.5
            double = v.is_double if v is not None else True
            shapes = (v.speed_limit, v.accel_limit) if v is not None else ("norm", "norm")
            self._horizontal(
                (tgt[0], tgt[1], tgt[2]),
                (0.0, 0.0, 0.0),
                (0.0, 0.0, 0.0),
                double,
                speed,
                accel,
                shapes,
            )
            self._vertical(tgt[2])
            if self.phase == "land" and self.p[2] <= 0.01:
                self.p[2] = 0.0
                self.v = [0.0, 0.0, 0.0]
                self.phase = "ground"
                self.armed = False
        self.t += DT_S
        if self.t + 1e-9 >= self._next_sample_t:
            self._next_sample_t += TELEMETRY_PERIOD_S
            if not self._link_lost():
                self._samples.append(
                    TelemetrySample(
                        host_time_s=time.monotonic(),
                        vehicle_time_s=self.t,
                        x=self.p[0],
                        y=self.p[1],
                        z=self.p[2],
                        vx=self.v[0],
                        vy=self.v[1],
                        vz=self.v[2],
                        battery_v=4.0,
                        battery_fraction=1.0,
                        armed=self.armed,
                        mode=self.phase,
                    )
                )

    def _link_lost(self) -> bool:
        d = self.disturbance
        if (
            d.link_loss_at_s is None
            or self._plan is None
            or (self.phase == "ground" and not self.moved)
        ):
            return False
        tm = self.t - self._path_t0
        return d.link_loss_at_s <= tm < d.link_loss_at_s + d.link_loss_s

    def _horizontal(
        self,
        pr: Vec3,
        vr: Vec3,
        ar: Vec3,
        double: bool,
        vmax: float,
        amax: float,
        shapes: tuple[str, str] = ("norm", "norm"),
    ) -> None:
        d = self.disturbance
        airborne = self.p[2] > 0.05 or self.phase == "takeoff"
        gust = self._gust_now()
        wind = [d.wind_mps[i] + gust[i] if airborne else 0.0 for i in (0, 1)]
        noise = [
            float(self._rng.normal(0.0, d.noise_std)) if d.noise_std > 0 and airborne else 0.0
            for _ in (0, 1)
        ]
        speed_shape, accel_shape = shapes
        if double:
            u = [ar[i] + KP_DI * (pr[i] - self.p[i]) + KD_DI * (vr[i] - self.v[i]) for i in (0, 1)]
            u = _saturate(u, amax, accel_shape)
            v = [self.v[i] + (u[i] + wind[i] / WIND_TAU_S + noise[i]) * DT_S for i in (0, 1)]
            # the bound holds for the vehicle's own motion; a wind of |w| may add to it
            if speed_shape == "norm":
                v = _saturate(v, vmax + math.hypot(wind[0], wind[1]), "norm")
            else:
                v = [min(max(v[i], -vmax - abs(wind[i])), vmax + abs(wind[i])) for i in (0, 1)]
            self.v[0], self.v[1] = v
        else:
            u = _saturate([vr[i] + KP_SI * (pr[i] - self.p[i]) for i in (0, 1)], vmax, speed_shape)
            self.v[0], self.v[1] = (u[i] + wind[i] + noise[i] for i in (0, 1))
        for i in (0, 1):
            self.p[i] += self.v[i] * DT_S

    def _gust_now(self) -> tuple[float, float]:
        """The current gust: redrawn in the disc of radius ``gust_mps`` every period."""
        d = self.disturbance
        if d.gust_mps <= 0:
            return (0.0, 0.0)
        if self.t >= self._gust_until:
            r = d.gust_mps * math.sqrt(float(self._gust_rng.uniform()))
            a = float(self._gust_rng.uniform(0.0, 2.0 * math.pi))
            self._gust = (r * math.cos(a), r * math.sin(a))
            self._gust_until = self.t + d.gust_period_s
        return self._gust

    def _vertical(self, z_ref: float) -> None:
        vz = min(max(2.0 * (z_ref - self.p[2]), -CLIMB_MPS), CLIMB_MPS)
        self.v[2] = vz
        self.p[2] = max(0.0, self.p[2] + vz * DT_S)


def _saturate(u: list[float], limit: float, shape: str) -> list[float]:
    """``u`` within the bound: scaled onto the disc of radius ``limit`` (norm) or clipped per axis."""
    if shape == "norm":
        size = math.hypot(u[0], u[1])
        return u if size <= limit else [c * limit / size for c in u]
    return [min(max(c, -limit), limit) for c in u]
