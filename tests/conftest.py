"""Shared fixtures: private settings (small budgets, a temporary data folder) and a store."""

from __future__ import annotations

from pathlib import Path

import pytest

from stl_preflight.config import Settings
from stl_preflight.store import Store


@pytest.fixture
def settings(tmp_path: Path) -> Settings:
    """Settings with small budgets and a data folder of the test's own."""
    return Settings.for_tests(tmp_path / "data")


@pytest.fixture
def store(settings: Settings) -> Store:
    """The SQLite store inside ``settings.data_dir``."""
    return Store(settings.db_path)


@pytest.fixture
def anyio_backend() -> str:
    """Async tests (``@pytest.mark.anyio``) run on asyncio."""
    return "asyncio"
