"""Small hand-built missions for the reach tests (imported as ``reach_helpers``, not
``conftest``: several test folders have a conftest, and only one of them can be the
module named ``conftest``)."""

from __future__ import annotations

from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace


def open_field(*, regions: tuple[Region, ...] = (), start: tuple[float, float] = (2.0, 5.0), horizon: int = 20,
               model: str = "single_integrator", accel: float | None = None,
               limit: str = "norm") -> Mission:  # fmt: skip
    """A 10 x 10 m field, 1 s per step, speed 1 m/s (``limit``: the speed bound's shape)."""
    return Mission(
        name="field",
        workspace=Workspace(x=(0, 10), y=(0, 10)),
        time_step_s=1.0,
        horizon_steps=horizon,
        vehicle=Vehicle(model=model, max_speed=1.0, max_accel=accel, speed_limit=limit),  # type: ignore[arg-type]
        start=Start(x=start[0], y=start[1]),
        regions=(Region(name="goal", box=(6, 7, 4, 6), role="goal"), *regions),
    )


def diagonal(limit: str) -> Mission:
    """Issue 10's case: no obstacles, 1.01 m/s, 10 steps of 1 s, start (1, 1), goal [11,12]²."""
    return Mission(
        name="diagonal",
        workspace=Workspace(x=(0, 13), y=(0, 13)),
        time_step_s=1.0,
        horizon_steps=10,
        vehicle=Vehicle(model="single_integrator", max_speed=1.01, speed_limit=limit),  # type: ignore[arg-type]
        start=Start(x=1.0, y=1.0),
        regions=(Region(name="goal", box=(11, 12, 11, 12), role="goal"),),
    )
