"""Helpers for the vehicle tests: a small mission and verified plans built by hand.

The plan is a dynamically exact zero-order-hold double-integrator trajectory (per-axis
accelerations held for one step) from the start, at rest, to the goal ``g``; it satisfies
``F[0,8] g & G[0,8] !o`` with margin, so the tests do not depend on the planner.
"""

from __future__ import annotations

from typing import Any

DT = 0.5
SPEC = {"stl_formula": "F[0,8] g & G[0,8] !o", "atomic_predicates": {}}
MISSION: dict[str, Any] = {
    "name": "tiny",
    "workspace": {"x": [0, 4], "y": [0, 4]},
    "time_step_s": DT,
    "horizon_steps": 8,
    "vehicle": {
        "model": "double_integrator",
        "max_speed": 1.0,
        "max_accel": 1.0,
        "speed_limit": "per_axis",  # the hand-made plan flies the diagonal at 1 m/s per axis
        "accel_limit": "per_axis",
        "flight_altitude_m": 0.5,
    },
    "start": {"x": 0.5, "y": 0.5},
    "regions": [
        {"name": "g", "box": [2.5, 3.5, 2.5, 3.5], "role": "goal"},
        {"name": "o", "box": [2.5, 4.0, 0.0, 1.0], "role": "obstacle"},
    ],
}
ACCEL = [1, 1, 0, 0, 0, -1, -1, 0]  # per step, both axes: 0.5 → 3.0 m in 3.5 s


def waypoints(
    accel: list[float] = ACCEL, start: tuple[float, float] = (0.5, 0.5)
) -> list[dict[str, float]]:
    x, v = 0.0, 0.0
    out = [{"t_s": 0.0, "x": start[0], "y": start[1], "vx": 0.0, "vy": 0.0}]
    for k, a in enumerate(accel):
        x, v = x + v * DT + 0.5 * a * DT * DT, v + a * DT
        out.append({"t_s": (k + 1) * DT, "x": start[0] + x, "y": start[1] + x, "vx": v, "vy": v})
    return out


def plan_record(
    *,
    verified: bool = True,
    mission: dict[str, Any] | None = None,
    wps: list[dict[str, float]] | None = None,
) -> dict[str, Any]:
    return {
        "spec": SPEC,
        "mission": mission or MISSION,
        "level": 1,
        "verified": verified,
        "robustness": 0.5 if verified else -0.2,
        "time_step_s": DT,
        "waypoints": wps or waypoints(),
        "solver": {"name": "hand-made"},
    }
