"""Small hand-built missions and settings for the reach tests (coarse grids: fast)."""

from __future__ import annotations

from pathlib import Path

import pytest
from reach_helpers import open_field

from stl_preflight.config import Settings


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
