"""The mission format (ARCHITECTURE.md, "Mission") as pydantic models.

A mission is the world the STL talks about: a rectangular workspace in metres, named
regions (boxes, convex polygons or predicate texts) with roles, hazards with time
windows, the vehicle model with its speed and acceleration bounds, the start state, and the discrete clock
(``time_step_s`` seconds per STL step, ``horizon_steps`` steps by default).

Every number must be finite (``NaN``/``Infinity`` are refused by pydantic's
``allow_inf_nan=False``), and the physical ones must lie in ranges a drone mission can
have: coordinates within ±1000 km (:data:`MAX_COORD_M`), a time step of 1 ms to an hour,
at most a million steps, speeds and accelerations of at most 1000 m/s and m/s², polygons of
at most 256 vertices. Outside
them the downstream maths stops meaning anything (an infinite workspace has no grid, an
infinite speed divides by zero, a 10¹² s step makes the planner's big-M constants
meaningless to a floating-point solver), so the mission is refused here, with a fix,
instead of failing later without one.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Mapping
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from stl_preflight.errors import MissionError

VehicleModel = Literal[
    "single_integrator", "double_integrator", "single_integrator_3d", "double_integrator_3d"
]
Role = Literal["obstacle", "goal", "area", "start", "zone"]
#: what a role does: only obstacle changes what is checked; the others name what a region
#: is for (map colours, summaries, the translation prompt), and the spec decides the rest
ROLE_MEANINGS = (
    "obstacle: a map hazard, avoided by every check and plan while active, whatever the "
    "spec says; goal, area, start, zone: labels only (a goal is a place to reach, an area "
    "or zone a place to stay in or pass through, start the take-off pad) that colour the "
    "map and tell the reader what the region is for; the spec alone says what to do with "
    "them, e.g. F[0,20] g1 to reach a goal, G[0,20] r1 to stay in an area"
)

_CLOCK = re.compile(r"^([01]?\d|2[0-3]):([0-5]\d)$")

#: the largest coordinate (m) of a workspace, region or start: 1000 km
MAX_COORD_M = 1e6
#: the shortest and longest time step (s) and the most steps of a mission
MIN_TIME_STEP_S = 1e-3
MAX_TIME_STEP_S = 3600.0
MAX_HORIZON_STEPS = 1_000_000
#: the largest speed (m/s) and acceleration (m/s²) bound
MAX_RATE = 1000.0
#: the most vertices of a polygon region (each is a half-plane in every check and plan)
MAX_POLYGON_VERTICES = 256


def _coords_ok(values: tuple[float, ...], what: str) -> None:
    """Coordinates within ±``MAX_COORD_M`` (they are finite already)."""
    worst = max((abs(v) for v in values), default=0.0)
    if worst > MAX_COORD_M:
        raise ValueError(
            f"{what} has a coordinate of magnitude {worst:g} m; coordinates must lie within "
            f"±{MAX_COORD_M:g} m (fix: give the map in metres around a local origin)"
        )


def _clock_minutes(text: str) -> int:
    m = _CLOCK.match(text.strip())
    if not m:
        raise ValueError(f"clock time {text!r} is not HH:MM (24-hour), e.g. '08:30'")
    return int(m.group(1)) * 60 + int(m.group(2))


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class Workspace(_Model):
    """Axis-aligned bounds in metres: ``x: [xmin, xmax]`` etc.; ``z`` for 3-D vehicles."""

    x: tuple[float, float]
    y: tuple[float, float]
    z: tuple[float, float] | None = None

    @model_validator(mode="after")
    def _ordered(self) -> Workspace:
        for axis in ("x", "y", "z"):
            bounds = getattr(self, axis)
            if bounds is not None and not bounds[0] < bounds[1]:
                raise ValueError(
                    f"workspace.{axis} must be [min, max] with min < max, got {list(bounds)}"
                )
            if bounds is not None:
                _coords_ok(bounds, f"workspace.{axis}")
        return self


BoundShape = Literal["norm", "per_axis"]


class Vehicle(_Model):
    """Vehicle model and its speed and acceleration bounds.

    ``single_integrator``: state (x, y), input (vx, vy), speed bounded by ``max_speed``.
    ``double_integrator``: state (x, y, vx, vy), input (ax, ay), acceleration bounded by
    ``max_accel`` and speed by ``max_speed``. ``_3d`` variants add z (and vz).

    ``speed_limit`` / ``accel_limit`` say what a bound limits. ``norm`` (the default):
    the Euclidean norm of the *horizontal* vector, ``sqrt(vx² + vy²) <= max_speed``, which
    is what drones enforce (PX4's ``MPC_XY_VEL_MAX``, the Crazyflie commander) and what a
    person means by "1 m/s"; the vertical component of a 3-D vehicle is bounded on its own
    by the same number. ``per_axis``: each component on its own, ``|vx|, |vy| <= max_speed``
    (a box, so a diagonal flight may go ``sqrt(2)`` times faster).

    ``disturbance`` bounds the wind (the horizontal norm of an input added to the vehicle's
    own: m/s on the velocity of a single integrator, m/s² on the acceleration of a double
    one) and ``tracking_error_m`` how far the flown path may stray from a plan; both 0 by
    default (calm air, perfect tracking: every answer as without them). See
    :mod:`stl_preflight.mission.wind`.
    """

    model: VehicleModel = "double_integrator"
    max_speed: float = Field(
        1.0, gt=0, le=MAX_RATE, description="speed bound, m/s (see speed_limit)"
    )
    max_accel: float | None = Field(
        None,
        gt=0,
        le=MAX_RATE,
        description="acceleration bound, m/s^2 (double integrators; default 0.5; see accel_limit)",
    )
    speed_limit: BoundShape = Field(
        "norm",
        description="norm (default): max_speed bounds the horizontal speed sqrt(vx^2+vy^2); "
        "per_axis: it bounds |vx| and |vy| separately",
    )
    accel_limit: BoundShape = Field(
        "norm",
        description="norm (default): max_accel bounds sqrt(ax^2+ay^2); per_axis: |ax| and |ay| separately",
    )
    altitude_limits_m: tuple[float, float] | None = Field(
        None, description="geofence altitude band for flight [min, max] m"
    )
    flight_altitude_m: float = Field(
        1.0, gt=0, le=MAX_COORD_M, description="flight altitude of a 2-D mission, m"
    )
    disturbance: float = Field(
        0.0,
        ge=0,
        le=MAX_RATE,
        description="bound on the wind / unmodelled input, a horizontal norm: m/s added to the "
        "velocity for single integrators, m/s^2 added to the acceleration for double "
        "integrators (default 0: calm air). Verdicts then mean 'a controller wins against every "
        "disturbance up to this bound'",
    )
    tracking_error_m: float = Field(
        0.0,
        ge=0,
        le=MAX_COORD_M,
        description="how far the vehicle may stray from a plan, m (default 0); plans keep this "
        "much (plus what the disturbance can push) from every region boundary",
    )

    @property
    def accel(self) -> float:
        return self.max_accel if self.max_accel is not None else 0.5

    @property
    def is_3d(self) -> bool:
        return self.model.endswith("_3d")

    @property
    def is_double(self) -> bool:
        return self.model.startswith("double")

    @property
    def state_vars(self) -> tuple[str, ...]:
        pos = ("x", "y", "z") if self.is_3d else ("x", "y")
        if self.is_double:
            return pos + tuple("v" + p for p in pos)
        return pos


class Start(_Model):
    """Start state; unspecified velocities are 0."""

    x: float
    y: float
    z: float | None = None
    vx: float = Field(0.0, ge=-MAX_RATE, le=MAX_RATE)
    vy: float = Field(0.0, ge=-MAX_RATE, le=MAX_RATE)
    vz: float = Field(0.0, ge=-MAX_RATE, le=MAX_RATE)

    @model_validator(mode="after")
    def _in_range(self) -> Start:
        _coords_ok((self.x, self.y, 0.0 if self.z is None else self.z), "start")
        return self

    def as_dict(self, state_vars: tuple[str, ...]) -> dict[str, float]:
        out: dict[str, float] = {}
        for name in state_vars:
            value = getattr(self, name)
            out[name] = 0.0 if value is None else float(value)
        return out


class Region(_Model):
    """A named region of the map. Exactly one of ``box``, ``polygon``, ``predicate``.

    ``box``: [xmin, xmax, ymin, ymax] (or 6 numbers with zmin, zmax).
    ``polygon``: convex, vertices [[x, y], ...] in either orientation.
    ``predicate``: an STL state-predicate text over the state variables, e.g. ``"x > 0"``.
    ``active``: windows [[a, b], ...] in steps from mission start during which an
    obstacle blocks (absent: always; ``[]``: never). ``active_clock``: the same as clock
    times ``[["08:00", "09:00"]]``, resolved with the mission's ``clock_start``.
    """

    name: str = Field(pattern=r"^[A-Za-z_][A-Za-z0-9_]*$", max_length=100)
    role: Role = Field("area", description=ROLE_MEANINGS)
    box: tuple[float, ...] | None = None
    polygon: tuple[tuple[float, float], ...] | None = Field(
        None, max_length=MAX_POLYGON_VERTICES, description="convex polygon [[x, y], ...]"
    )
    predicate: str | None = None
    active: tuple[tuple[float, float], ...] | None = None
    active_clock: tuple[tuple[str, str], ...] | None = None
    description: str = ""

    @field_validator("name")
    @classmethod
    def _not_a_keyword(cls, value: str) -> str:
        from stl_preflight.stl.lexer import is_keyword

        if is_keyword(value):
            raise ValueError(
                f"region name {value!r} is an STL operator word and cannot be referred to in a "
                f"formula; rename it (e.g. {value + '_region'!r})"
            )
        return value

    @model_validator(mode="after")
    def _one_shape(self) -> Region:
        given = [k for k in ("box", "polygon", "predicate") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                f"region {self.name!r} needs exactly one of box, polygon, predicate (got {given or 'none'})"
            )
        if self.box is not None:
            if len(self.box) not in (4, 6):
                shown = list(self.box) if len(self.box) <= 8 else f"{len(self.box)} numbers"
                raise ValueError(
                    f"region {self.name!r}: box is [xmin, xmax, ymin, ymax], got {shown}"
                )
            _coords_ok(self.box, f"region {self.name!r}: box")
            for i in range(0, len(self.box), 2):
                if self.box[i] > self.box[i + 1]:
                    raise ValueError(
                        f"region {self.name!r}: box is [xmin, xmax, ymin, ymax] with min <= max, got {list(self.box)}"
                    )
        if self.polygon is not None and len(self.polygon) < 3:
            raise ValueError(f"region {self.name!r}: a polygon needs at least 3 vertices")
        if self.polygon is not None:
            _coords_ok(tuple(v for p in self.polygon for v in p), f"region {self.name!r}: polygon")
        if self.active is not None and self.active_clock is not None:
            raise ValueError(f"region {self.name!r}: give active (steps) or active_clock, not both")
        for window in self.active or ():
            if window[0] > window[1]:
                raise ValueError(
                    f"region {self.name!r}: active window {list(window)} must be [start, end]"
                )
        for clock_window in self.active_clock or ():
            for text in clock_window:
                _clock_minutes(text)
        return self


class Example(_Model):
    """A natural-language command with an STL translation and the verdict it should get."""

    name: str
    command: str
    spec: dict[str, Any]
    expected: Literal["feasible", "infeasible", "pieces_feasible"] | None = None
    note: str = ""


class Mission(_Model):
    """A mission: the map, the vehicle, the start and the clock."""

    name: str = Field(max_length=200)
    description: str = ""
    workspace: Workspace
    time_step_s: float = Field(
        1.0,
        ge=MIN_TIME_STEP_S,
        le=MAX_TIME_STEP_S,
        description="seconds per STL step (1 ms to an hour)",
    )
    horizon_steps: int = Field(
        ..., ge=1, le=MAX_HORIZON_STEPS, description="steps of the flight (at most a million)"
    )
    clock_start: str | None = None
    vehicle: Vehicle = Field(default_factory=lambda: Vehicle.model_validate({}))
    start: Start
    regions: tuple[Region, ...] = ()
    examples: tuple[Example, ...] = ()

    @field_validator("clock_start")
    @classmethod
    def _clock(cls, value: str | None) -> str | None:
        if value is not None:
            _clock_minutes(value)
        return value

    @model_validator(mode="after")
    def _consistent(self) -> Mission:
        counts = Counter(r.name for r in self.regions)  # linear: 100,000 regions stay cheap
        dupes = sorted(n for n, k in counts.items() if k > 1)
        if dupes:
            raise ValueError(f"region names must be unique; repeated: {dupes}")
        if any(r.active_clock is not None for r in self.regions) and self.clock_start is None:
            raise ValueError("a region uses active_clock, so the mission needs clock_start (HH:MM)")
        if self.vehicle.is_3d and self.workspace.z is None:
            raise ValueError(f"vehicle model {self.vehicle.model} needs workspace.z")
        return self

    @property
    def state_vars(self) -> tuple[str, ...]:
        return self.vehicle.state_vars

    def region(self, name: str) -> Region | None:
        for r in self.regions:
            if r.name == name:
                return r
        return None

    def active_windows(self, region: Region) -> tuple[tuple[int, int], ...] | None:
        """A region's active windows as inclusive integer step ranges; None = always.

        Clock windows are converted with ``clock_start`` and ``time_step_s`` (a window
        that wraps midnight is split); only steps inside [0, horizon] matter.
        """
        if region.active_clock is not None:
            if (
                self.clock_start is None
            ):  # the model validator rejects this; kept for type narrowing
                raise ValueError(
                    f"region {region.name!r} uses active_clock but the mission has no clock_start"
                )
            t0 = _clock_minutes(self.clock_start) * 60.0
            out: list[tuple[int, int]] = []
            for a, b in region.active_clock:
                sa, sb = _clock_minutes(a) * 60.0, _clock_minutes(b) * 60.0
                if sb < sa:
                    sb += 24 * 3600.0
                for day in (-1, 0, 1):
                    lo = (sa + day * 24 * 3600.0 - t0) / self.time_step_s
                    hi = (sb + day * 24 * 3600.0 - t0) / self.time_step_s
                    out.append((int(-(-lo // 1)), int(hi // 1)))
            return tuple(w for w in out if w[1] >= 0 and w[0] <= w[1])
        if region.active is None:
            return None
        return tuple((int(-(-a // 1)), int(b // 1)) for a, b in region.active)

    def clock_at(self, step: float) -> str | None:
        """The clock time ``HH:MM`` at ``step`` (None without ``clock_start``)."""
        if self.clock_start is None:
            return None
        minutes = (_clock_minutes(self.clock_start) + step * self.time_step_s / 60.0) % (24 * 60)
        return f"{int(minutes // 60):02d}:{int(minutes % 60):02d}"

    def is_active(self, region: Region, step: int) -> bool:
        windows = self.active_windows(region)
        if windows is None:
            return True
        return any(a <= step <= b for a, b in windows)

    def active_throughout(self, region: Region, a: int, b: int) -> bool:
        """True if ``region`` is active at every step ``a..b`` (inclusive).

        Decided on the windows (sorted, swept once), not step by step, so the cost does
        not grow with the window: ``b - a`` may be a million steps.
        """
        windows = self.active_windows(region)
        if windows is None:
            return True
        covered = a  # every step below this one is covered
        for lo, hi in sorted(windows):
            if lo > covered:
                break
            covered = max(covered, hi + 1)
            if covered > b:
                return True
        return covered > b

    def obstacles(self) -> tuple[Region, ...]:
        return tuple(r for r in self.regions if r.role == "obstacle")

    def start_with(self, override: Mapping[str, float] | None = None) -> dict[str, float]:
        """The start state (every state variable; unspecified velocities 0) with the
        variables in ``override`` replaced; a ``MissionError`` if the result leaves the
        workspace or exceeds ``max_speed`` (per axis, and as a horizontal norm under
        ``speed_limit: norm``)."""
        names = self.state_vars
        x0 = self.start.as_dict(names)
        for key, value in (override or {}).items():
            if key not in names:
                raise MissionError(
                    f"start variable {key!r} is not a state of this vehicle",
                    fix=f"use the state variables {', '.join(names)}",
                    code="bad_start",
                )
            x0[key] = float(value)
        ws = self.workspace
        for axis in ("x", "y", "z"):
            bounds = getattr(ws, axis)
            if axis in x0 and bounds is not None and not bounds[0] <= x0[axis] <= bounds[1]:
                raise MissionError(
                    f"the start {axis}={x0[axis]:g} is outside the workspace {axis} in [{bounds[0]:g}, {bounds[1]:g}]",
                    fix=f"give a start with {bounds[0]:g} <= {axis} <= {bounds[1]:g}",
                    code="start_outside_workspace",
                )
        vmax = self.vehicle.max_speed
        for v in ("vx", "vy", "vz"):
            if v in x0 and abs(x0[v]) > vmax + 1e-9:
                raise MissionError(
                    f"the start velocity {v}={x0[v]:g} exceeds the vehicle's max_speed {vmax:g}",
                    fix=f"give |{v}| <= {vmax:g}",
                    code="bad_start",
                )
        speed = math.hypot(x0.get("vx", 0.0), x0.get("vy", 0.0))
        if self.vehicle.speed_limit == "norm" and speed > vmax + 1e-9:
            raise MissionError(
                f"the start's horizontal speed sqrt(vx^2 + vy^2) = {speed:g} exceeds the vehicle's "
                f"max_speed {vmax:g} (speed_limit: norm)",
                fix=f"give a start velocity with sqrt(vx^2 + vy^2) <= {vmax:g}",
                code="bad_start",
            )
        return x0
