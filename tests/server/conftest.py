"""Fixtures for the end-to-end server tests: the console script and a real MCP client."""

from __future__ import annotations

import os
import shutil
import sys
from collections.abc import AsyncIterator, Callable
from contextlib import AbstractAsyncContextManager, asynccontextmanager
from pathlib import Path
from typing import Any

import pytest
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client

from stl_preflight.config import Settings


def console_script() -> str:
    """The installed ``stl-preflight`` console script (next to the interpreter, else on PATH)."""
    here = Path(sys.executable).parent / "stl-preflight"
    if here.is_file():
        return str(here)
    found = shutil.which("stl-preflight")
    if found is None:
        pytest.fail("the stl-preflight console script is not installed (run `make dev`)")
    return found


def server_env(settings: Settings) -> dict[str, str]:
    env = dict(os.environ)
    env["STL_PREFLIGHT_DATA_DIR"] = str(settings.data_dir)
    return env


@pytest.fixture
def script() -> str:
    return console_script()


@pytest.fixture
def connect(
    settings: Settings, script: str, tmp_path: Path
) -> Callable[..., AbstractAsyncContextManager[ClientSession]]:
    """``async with connect() as session``: a real ClientSession over stdio to the console script."""

    @asynccontextmanager
    async def _connect(**session_kwargs: Any) -> AsyncIterator[ClientSession]:
        params = StdioServerParameters(
            command=script,
            args=["serve", "--data-dir", str(settings.data_dir), "--log-level", "WARNING"],
            env=server_env(settings),
        )
        with open(tmp_path / "server-stderr.log", "w", encoding="utf-8") as errlog:
            async with (
                stdio_client(params, errlog=errlog) as (read, write),
                ClientSession(read, write, **session_kwargs) as session,
            ):
                await session.initialize()
                yield session

    return _connect
