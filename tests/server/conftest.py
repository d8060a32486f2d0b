"""Fixtures for the end-to-end server tests: the console script and a real MCP client."""

from __future__ import annotations

from collections.abc import AsyncIterator, Callable
from contextlib import AbstractAsyncContextManager, asynccontextmanager
from pathlib import Path
from typing import Any

import pytest
from mcp import ClientSession
from mcp.client.stdio import stdio_client
from server_helpers import console_script, server_env

from stl_preflight.clients.server import server_parameters
from stl_preflight.config import Settings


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
        params = server_parameters(settings.data_dir, command=[script], env=server_env(settings))
        with open(tmp_path / "server-stderr.log", "w", encoding="utf-8") as errlog:
            async with (
                stdio_client(params, errlog=errlog) as (read, write),
                ClientSession(read, write, **session_kwargs) as session,
            ):
                await session.initialize()
                yield session

    return _connect
