"""After landing: was the *flown* trajectory a model of the spec?

1. **Resample** the telemetry on the spec's clock: the path began at vehicle time ``t0``
   (``start_path``); step ``k`` is vehicle time ``t0 + k·time_step_s``; each state variable
   is linearly interpolated between the two samples around it (``numpy.interp``). Steps
   after the last sample are not invented: an aborted flight gives a shorter signal.
2. **Robustness** of the ORIGINAL spec at step 0 (``stl.robustness``; the spec parsed
   against the mission as at planning time). ``complete`` says whether the signal holds
   the ``formula_horizon + 1`` samples that make it a verdict (windows past the end of a
   short signal are clipped, see ``stl/robustness.py``).
3. **Violations**: the spec decomposed at the plan's level (same IDs as ``decompose_stl``
   gave); each subformula with ``rho(t=0) < 0`` is reported with *when*: for ``G[a,b]φ`` the
   first step in the window where ``φ`` fails, for ``F[a,b]φ`` / ``U`` the window end
   (the deadline that passed). Active map obstacles the flight entered are reported as
   ``map:<region>`` (the planner avoids them whatever the spec says).
4. **Tracking error**: ``max_k ‖p_flown(k) − p_plan(k)‖`` over the resampled steps.
5. **Picture**: planned (dashed) vs flown over the map.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from stl_preflight.stl.ast import Always, Eventually, Formula, Ref, Until
from stl_preflight.vehicle.base import FlightPlan, TelemetrySample
from stl_preflight.vehicle.models import TelemetrySummary, Violation


@dataclass(frozen=True)
class PostflightResult:
    robustness: float | None
    complete: bool
    violations: tuple[Violation, ...]
    summary: TelemetrySummary
    signals: dict[str, np.ndarray] = field(repr=False)
    notes: tuple[str, ...] = ()


def resample(
    samples: Sequence[TelemetrySample], t0: float, dt: float, n_steps: int, names: Sequence[str]
) -> dict[str, np.ndarray]:
    """Signals at steps ``0..K`` (``K ≤ n_steps``) of the spec clock, from vehicle time ``t0``."""
    ss = sorted(samples, key=lambda s: s.vehicle_time_s)
    if not ss:
        return {n: np.zeros(0) for n in names}
    t = np.array([s.vehicle_time_s - t0 for s in ss])
    last = t[-1]
    k_max = min(n_steps, math.floor(last / dt + 1e-6))
    if t[0] > dt * 0.5 or k_max < 0:
        return {n: np.zeros(0) for n in names}
    grid = np.arange(k_max + 1) * dt
    return {
        n: np.interp(grid, t, np.array([getattr(s, n) for s in ss], dtype=float)) for n in names
    }


def _first_violation_step(
    f: Formula, signals: dict[str, np.ndarray], kw: dict[str, object], a: int, b: int
) -> int | None:
    from stl_preflight.stl.robustness import robustness

    rho = robustness(f, signals, **kw)  # type: ignore[arg-type]
    for k in range(a, min(b, rho.shape[0] - 1) + 1):
        if rho[k] < 0:
            return k
    return None


def _when(
    f: Formula,
    signals: dict[str, np.ndarray],
    kw: dict[str, object],
    unit: str,
    dt_s: float,
    horizon: int,
) -> tuple[float | None, list[float] | None, str]:
    g = f
    while isinstance(g, Ref):
        g = g.body
    if isinstance(g, Always | Eventually | Until):
        a, b = g.interval.to_steps(unit, dt_s, horizon)  # type: ignore[arg-type]
        window = [a * dt_s, b * dt_s]
        if isinstance(g, Always):
            k = _first_violation_step(g.arg, signals, kw, a, b)
            return (None if k is None else k * dt_s), window, "first step where it failed"
        return b * dt_s, window, "not satisfied by the end of its window"
    return 0.0, None, "fails at the start"


def check_flight(
    plan: FlightPlan, samples: Sequence[TelemetrySample], t0: float
) -> PostflightResult:
    """Steps 1-4 of the module docstring."""
    from stl_preflight.mission.resolve import parse_for_mission
    from stl_preflight.stl.decompose import decompose
    from stl_preflight.stl.robustness import formula_horizon, robustness_at

    m = plan.mission
    dt = m.time_step_s
    n_steps = round(plan.duration_s / dt)
    names = ["x", "y", "z", "vx", "vy", "vz"]
    sig_all = resample(samples, t0, dt, n_steps, names)
    n = sig_all["x"].shape[0]
    summary = _summary(plan, samples, sig_all, n)
    if n == 0:
        return PostflightResult(
            None, False, (), summary, sig_all, ("no telemetry during the path",)
        )
    signals = {v: sig_all[v] for v in m.state_vars}
    spec = parse_for_mission(dict(plan.spec), m)
    kw: dict[str, object] = {
        "time_unit": spec.time_unit,
        "time_step_s": dt,
        "horizon_steps": m.horizon_steps,
    }
    rho = robustness_at(spec.formula, signals, 0, **kw)  # type: ignore[arg-type]
    need = formula_horizon(
        spec.formula, time_unit=spec.time_unit, time_step_s=dt, horizon_steps=m.horizon_steps
    )
    complete = n >= need + 1
    violations: list[Violation] = []
    from stl_preflight.mission.geometry import set_size

    level = plan.level if plan.level in (0, 1, 2) else 1
    dec = decompose(spec, level, horizon_steps=m.horizon_steps, set_size=lambda f: set_size(f, m))
    for sub in dec.subformulas:
        r = robustness_at(sub.formula, signals, 0, **kw)  # type: ignore[arg-type]
        if r < 0:
            t, window, note = _when(sub.formula, signals, kw, spec.time_unit, dt, m.horizon_steps)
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
    violations.extend(_map_incursions(plan, signals, kw))
    return PostflightResult(float(rho), complete, tuple(violations), summary, sig_all)


def _map_incursions(
    plan: FlightPlan, signals: dict[str, np.ndarray], kw: dict[str, object]
) -> list[Violation]:
    from stl_preflight.mission.geometry import region_formula
    from stl_preflight.stl.robustness import robustness

    m = plan.mission
    out = []
    for region in m.obstacles():
        f = region_formula(region, m.state_vars)
        rho = robustness(f, signals, **kw)  # type: ignore[arg-type]
        inside = [k for k in range(rho.shape[0]) if rho[k] > 0 and m.is_active(region, k)]
        if inside:
            out.append(
                Violation(
                    id=f"map:{region.name}",
                    text=f"!{region.name} (map obstacle)",
                    robustness=-float(max(rho[inside])),
                    time_s=inside[0] * m.time_step_s,
                    note=f"inside the active obstacle at {len(inside)} step(s)",
                )
            )
    return out


def _summary(
    plan: FlightPlan, samples: Sequence[TelemetrySample], sig: dict[str, np.ndarray], n: int
) -> TelemetrySummary:
    err = None
    if n:
        wps = plan.waypoints
        err = max(
            math.dist((sig["x"][k], sig["y"][k], sig["z"][k]), wps[min(k, len(wps) - 1)].pos)
            for k in range(n)
        )
    last = samples[-1] if samples else None
    bats = [s.battery_fraction for s in samples if s.battery_fraction is not None]
    return TelemetrySummary(
        samples=len(samples),
        duration_s=(samples[-1].vehicle_time_s - samples[0].vehicle_time_s) if samples else 0.0,
        max_tracking_error_m=err,
        final_position=None if last is None else [last.x, last.y, last.z],
        min_battery_fraction=min(bats) if bats else None,
    )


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
        ax.plot(
            [w.x for w in plan.waypoints],
            [w.y for w in plan.waypoints],
            "--",
            color="tab:blue",
            marker=".",
            label="planned",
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
