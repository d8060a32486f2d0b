"""Small hand-built missions and settings for the reach tests (coarse grids: fast)."""

from __future__ import annotations

from pathlib import Path

import pytest

from stl_preflight.config import Settings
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


@pytest.fixture
def field() -> object:
    """``open_field`` as a fixture (tests take it as an argument; no test-package imports)."""
    return open_field


@pytest.fixture
def settings(tmp_path: Path) -> Settings:
    """Per-piece verdicts only: the joint planner check has its own tests (tests/tools)."""
    return Settings.for_tests(tmp_path).replace(reach_spacing_m=0.25, joint_check=False)


@pytest.fixture
def grid_settings(settings: Settings) -> Settings:
    """The grid alone (no exact shortest-path verdicts): for tests of the tubes themselves."""
    return settings.replace(reach_exact=False)


@pytest.fixture(autouse=True)
def _fresh_result_cache() -> None:
    """Each test starts without in-process value functions (the Store is per test anyway)."""
    from stl_preflight.reach.cache import clear_memory

    clear_memory()
