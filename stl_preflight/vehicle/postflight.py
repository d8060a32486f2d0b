"""After landing: was the *flown* trajectory a model of the spec?

1. **The path as flown**: the telemetry from the start of the path (vehicle time ``t0``,
   ``start_path``) to its planned end, at telemetry rate, joined by straight lines
   (``Trajectory.piecewise_linear``); the value at mission time 0 is interpolated between
   the samples around ``t0``. Nothing is resampled to steps and nothing is invented past
   the last sample: an aborted flight gives a shorter path.
2. **Robustness** of the ORIGINAL spec (the spec parsed against the mission as at
   planning time) with the continuous-path monitor (``mission.pathcheck.check_path``,
   the one the planner and the gates use): ``G`` bodies and ``U`` left sides hold along
   the whole flown path, ``F`` at the steps ``k·time_step_s``; windows end at the
   horizon. ``complete`` says whether the path covers every step the spec reads
   (``min(formula_horizon, horizon_steps)``); a shorter one is not a verdict.
3. **Violations**: the spec decomposed at the plan's level (same IDs as ``decompose_stl``
   gave); each subformula with ``rho < 0`` is reported with *when*: for ``G[a,b]φ`` the
   start of the first step interval in the window where ``φ`` fails along the path, for
   ``F[a,b]φ`` / ``U`` the window end (the deadline that passed). The map constraints
   the flight broke are reported as ``map:<region>`` / ``map:workspace`` (the planner
   keeps to them whatever the spec says).
4. **Tracking error**: ``max ‖p_flown(t) − p_plan(t)‖`` over the telemetry samples of the
   path, against the plan's continuous reference (``FlightPlan.reference``), and the
   calibration (:func:`suggest_tracking_error`): the ``vehicle.tracking_error_m`` that
   makes the next plan's margin cover what this flight strayed.
5. **Picture**: planned (dashed, the continuous reference curve) vs flown over the map.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from stl_preflight.stl.ast import Always, Eventually, Formula, Interval, Ref, TimeUnit, Until
from stl_preflight.stl.continuous import Trajectory, path_robustness
from stl_preflight.vehicle.base import FlightPlan, TelemetrySample
from stl_preflight.vehicle.models import TelemetrySummary, Violation

_NAMES = ("x", "y", "z", "vx", "vy", "vz")
CURVE_POINTS_PER_SEGMENT = 24
"""Points per waypoint segment when the planned curve is drawn."""


@dataclass(frozen=True)
class PostflightResult:
    robustness: float | None
    complete: bool
    violations: tuple[Violation, ...]
    summary: TelemetrySummary
    signals: dict[str, np.ndarray] = field(repr=False)  # the flown path's samples, "t" included
    notes: tuple[str, ...] = ()

    @property
    def satisfied(self) -> bool | None:
        """The flight did what the plan promised: the whole spec's robustness on the flown
        path is ``>= 0`` (within ``ACCEPT_TOL``, the tolerance the planner and the gates
        accept a plan with), the trajectory covers the spec's horizon, and no map
        constraint (workspace, active obstacles) was broken. ``None``: no telemetry.

        A violated *piece* of a conservative decomposition alone does not make it False
        (the pieces are stronger than the spec); a map violation does: the map is part of
        every mission, whatever the spec says.
        """
        from stl_preflight.mission.pathcheck import ACCEPT_TOL

        if self.robustness is None:
            return None
        on_map = not any(v.id.startswith("map:") for v in self.violations)
        return bool(self.robustness >= -ACCEPT_TOL and self.complete and on_map)


def flown_path(
    plan: FlightPlan, samples: Sequence[TelemetrySample], t0: float
) -> Trajectory | None:
    """The telemetry of the path as a piecewise-linear :class:`Trajectory` (step 1).

    Samples are ordered by vehicle time (a repeated time keeps its last sample). None
    when no sample lies within half a step of the path's start, or none after it.
    """
    dt = plan.mission.time_step_s
    end = plan.duration_s
    by_time: dict[float, TelemetrySample] = {}
    for smp in samples:
        by_time[smp.vehicle_time_s - t0] = smp
    t_all = np.array(sorted(by_time))
    if t_all.size == 0 or t_all[-1] <= 0 or t_all[0] > dt * 0.5:
        return None
    rows = np.array([[getattr(by_time[t], n) for n in _NAMES] for t in t_all], dtype=float)

    def at(t: float) -> np.ndarray:  # np.interp holds the first value before the first sample
        return np.array([np.interp(t, t_all, rows[:, j]) for j in range(len(_NAMES))])

    inner = (t_all > 1e-9) & (t_all < end - 1e-9)
    times = np.concatenate([[0.0], t_all[inner]])
    table = np.vstack([at(0.0), rows[inner]])
    if t_all[-1] >= end - 1e-9:  # flown to the planned end: close the path there
        times, table = np.append(times, end), np.vstack([table, at(end)])
    if times.size < 2:
        return None
    values = {n: table[:, j] for j, n in enumerate(_NAMES)}
    return Trajectory.piecewise_linear(times, values, step_s=dt)


def first_failure(
    body: Formula,
    traj: Trajectory,
    a: int,
    b: int,
    *,
    time_unit: TimeUnit = "step",
    horizon: int | None = None,
) -> int | None:
    """The first step ``k`` in ``[a, b]`` where ``body`` fails at ``k`` or along ``[k, k+1]``.

    ``G[0,1] body`` at step ``k`` is the body's minimum over ``[k, k+1]`` along the path;
    at the window's last step only the sample counts (``G[0,0] body``). ``time_unit`` is
    the unit of the body's own intervals, ``horizon`` the end of the flight for them
    (default: the path's last step).
    """
    one = 1.0 if time_unit == "step" else traj.step_s  # one step in the spec's unit
    end = traj.last_step if horizon is None else horizon
    span = path_robustness(
        Always(Interval(0, one), body), traj, time_unit=time_unit, horizon_steps=end
    ).values
    at = path_robustness(
        Always(Interval(0, 0), body), traj, time_unit=time_unit, horizon_steps=end
    ).values
    for k in range(max(a, 0), min(b, span.shape[0] - 1) + 1):
        if at[k] < 0 or (k < b and span[k] < 0):
            return k
    return None


def _when(
    f: Formula, traj: Trajectory, unit: TimeUnit, dt_s: float, horizon: int
) -> tuple[float | None, list[float] | None, str]:
    g = f
    while isinstance(g, Ref):
        g = g.body
    if isinstance(g, Always | Eventually | Until):
        a, b = g.interval.to_steps(unit, dt_s, horizon)
        b = min(b, horizon)
        window = [a * dt_s, b * dt_s]
        if isinstance(g, Always):
            k = first_failure(g.arg, traj, a, b, time_unit=unit, horizon=horizon)
            return (None if k is None else k * dt_s), window, "first step where it failed"
        return b * dt_s, window, "not satisfied by the end of its window"
    return 0.0, None, "fails at the start"


def check_flight(
    plan: FlightPlan, samples: Sequence[TelemetrySample], t0: float
) -> PostflightResult:
    """Steps 1-4 of the module docstring."""
    from stl_preflight.mission.geometry import set_size
    from stl_preflight.mission.pathcheck import ACCEPT_TOL, check_path, map_constraints
    from stl_preflight.mission.resolve import parse_for_mission
    from stl_preflight.stl.decompose import decompose
    from stl_preflight.stl.robustness import formula_horizon

    m = plan.mission
    dt = m.time_step_s
    traj = flown_path(plan, samples, t0)
    summary = _summary(plan, samples, t0)
    if traj is None:
        empty = {n: np.zeros(0) for n in ("t", *_NAMES)}
        return PostflightResult(None, False, (), summary, empty, ("no telemetry during the path",))
    signals = {"t": traj.times, **{n: np.asarray(v) for n, v in traj.knots.items()}}
    spec = parse_for_mission(dict(plan.spec), m)
    result = check_path(spec.formula, spec.time_unit, m, traj)
    need = formula_horizon(
        spec.formula, time_unit=spec.time_unit, time_step_s=dt, horizon_steps=m.horizon_steps
    )
    complete = traj.last_step >= min(need, m.horizon_steps)
    violations: list[Violation] = []
    level = plan.level if plan.level in (0, 1, 2) else 1
    dec = decompose(spec, level, set_size=lambda f: set_size(f, m))
    for sub in dec.subformulas:
        r = path_robustness(
            sub.formula, traj, time_unit=spec.time_unit, horizon_steps=m.horizon_steps
        ).value
        if r < -ACCEPT_TOL:  # rounding (a path along a boundary) is not a violation
            t, window, note = _when(sub.formula, traj, spec.time_unit, dt, m.horizon_steps)
            violations.append(
                Violation(
                    id=sub.id,
                    text=sub.text,
                    robustness=float(r),
                    time_s=t,
                    window_s=window,
                    note=note,
                )
            )
    flown = traj.held_to_next_step()
    for name, f in map_constraints(m, flown.last_step):
        if result.map_values.get(name, 0.0) >= -ACCEPT_TOL or any(
            v.id == f"map:{name}" for v in violations
        ):
            continue
        value = path_robustness(f, flown, time_unit="step").value
        if value >= -ACCEPT_TOL or not isinstance(f, Always):
            continue
        a, b = f.interval.to_steps("step", dt, flown.last_step)
        k = first_failure(f.arg, flown, a, b)
        text = "inside the workspace" if name == "workspace" else f"!{name} (map obstacle)"
        note = (
            f"left the workspace by {-value:.3g} m"
            if name == "workspace"
            else f"entered the active obstacle, {-value:.3g} m deep"
        )
        violations.append(
            Violation(
                id=f"map:{name}",
                text=text,
                robustness=float(result.map_values[name]),
                time_s=None if k is None else k * dt,
                note=note,
            )
        )
    return PostflightResult(result.robustness, complete, tuple(violations), summary, signals)


def suggest_tracking_error(plan: FlightPlan, horizontal_error_m: float) -> tuple[float, str]:
    """The ``tracking_error_m`` this flight justifies, and why.

    A plan keeps ``min_robustness_margin + tracking_error_m + push_m`` from every boundary
    (``mission.wind``), where ``push_m`` is the bound on what the declared disturbance can
    push the vehicle. The flight strayed ``e`` (horizontally, over its samples); the next
    check is honest about it when ``tracking_error_m + push_m >= e``, so the suggestion is
    ``e - push_m`` rounded up to the centimetre (0 when the wind bound covers it). It is
    what one flight saw, not a bound: fly a few in the conditions to expect.
    """
    from stl_preflight.mission.wind import push_m

    veh = plan.mission.vehicle
    push = push_m(veh)
    need = max(0.0, horizontal_error_m - push)
    suggested = math.ceil(need * 100.0 - 1e-9) / 100.0
    declared = veh.tracking_error_m
    wind = f" (the declared disturbance accounts for up to {push:.3g} m of it)" if push > 0 else ""
    verdict = (
        "the declared value covers it"
        if declared >= suggested
        else "the declared value is too small: the next check should use the suggestion"
    )
    text = (
        f"the vehicle strayed up to {horizontal_error_m:.3g} m from the plan{wind}: "
        f"vehicle.tracking_error_m {suggested:g} m would cover it (declared {declared:g} m; {verdict})"
    )
    return suggested, text


def _summary(plan: FlightPlan, samples: Sequence[TelemetrySample], t0: float) -> TelemetrySummary:
    on_path = [smp for smp in samples if -1e-9 <= smp.vehicle_time_s - t0 <= plan.duration_s + 1e-9]
    err = None
    flat = None
    suggested = None
    calibration = ""
    if on_path:
        refs = [plan.reference(smp.vehicle_time_s - t0)[0] for smp in on_path]
        err = max(math.dist((s.x, s.y, s.z), r) for s, r in zip(on_path, refs, strict=True))
        flat = max(math.hypot(s.x - r[0], s.y - r[1]) for s, r in zip(on_path, refs, strict=True))
        seen = err if plan.mission.vehicle.is_3d else flat  # 2-D missions: the plane's error
        suggested, calibration = suggest_tracking_error(plan, seen)
    last = samples[-1] if samples else None
    bats = [s.battery_fraction for s in samples if s.battery_fraction is not None]
    return TelemetrySummary(
        samples=len(samples),
        duration_s=(samples[-1].vehicle_time_s - samples[0].vehicle_time_s) if samples else 0.0,
        max_tracking_error_m=err,
        final_position=None if last is None else [last.x, last.y, last.z],
        min_battery_fraction=min(bats) if bats else None,
        max_horizontal_error_m=flat,
        suggested_tracking_error_m=suggested,
        calibration=calibration,
    )


def planned_curve(plan: FlightPlan) -> tuple[np.ndarray, np.ndarray]:
    """The planned path as flown between waypoints (``FlightPlan.path``), not its chords."""
    _, sig = plan.path().dense(CURVE_POINTS_PER_SEGMENT)
    return sig["x"], sig["y"]


def draw_flight(
    plan: FlightPlan,
    samples: Sequence[TelemetrySample],
    t0: float,
    path: Path,
    highlight: Sequence[str] = (),
) -> Path:
    """PNG of the planned (dashed) and flown (solid) paths over the mission map."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 5))
    try:
        try:
            from stl_preflight.mission.draw import draw_map

            draw_map(ax, plan.mission, highlight=tuple(highlight))
        except ImportError:  # mission/draw.py not there: plain workspace box
            ws = plan.mission.workspace
            ax.set_xlim(*ws.x)
            ax.set_ylim(*ws.y)
        curve = planned_curve(plan)
        ax.plot(curve[0], curve[1], "--", color="tab:blue", label="planned")
        ax.plot(
            [w.x for w in plan.waypoints],
            [w.y for w in plan.waypoints],
            ".",
            color="tab:blue",
        )
        path_samples = [s for s in samples if s.vehicle_time_s >= t0 - 1e-9]
        if path_samples:
            ax.plot(
                [s.x for s in path_samples],
                [s.y for s in path_samples],
                "-",
                color="tab:red",
                label="flown",
            )
        ax.set_title(f"plan {plan.plan_id}: planned vs flown")
        ax.set_aspect("equal")
        ax.legend(loc="best", fontsize=8)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=90)
    finally:
        plt.close(fig)
    return path
