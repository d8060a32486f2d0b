"""Fixtures for the vehicle tests (helpers in vehicle_helpers.py)."""

from __future__ import annotations

from pathlib import Path

import pytest
from vehicle_helpers import plan_record

from stl_preflight.config import Settings
from stl_preflight.store import Store


@pytest.fixture
def settings(tmp_path: Path) -> Settings:
    return Settings.for_tests(tmp_path).replace(
        sim_time_scale=40.0, telemetry_timeout_s=0.5, hold_before_land_s=0.3, link_timeout_s=8.0
    )


@pytest.fixture
def store(settings: Settings) -> Store:
    return Store(settings.db_path)


@pytest.fixture
def plan_id(store: Store) -> str:
    return store.put("plan", plan_record())
