"""One way for a client to start and reach an stl-preflight server over stdio.

The demo, the agent loop and the end-to-end tests all spawn ``stl-preflight serve`` as a
child process and talk MCP to it over its stdin/stdout (what Claude Desktop does). The
command line they run is built here, once: ``python -m stl_preflight`` by default (the
interpreter that runs the client, so a virtual environment need not be on ``PATH``), or an
explicit command such as the installed console script.
"""

from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import AsyncIterator, Mapping, Sequence
from contextlib import asynccontextmanager
from pathlib import Path

from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client


def server_parameters(
    data_dir: Path | str,
    extra_args: Sequence[str] = (),
    *,
    command: Sequence[str] | None = None,
    log_level: str = "WARNING",
    env: Mapping[str, str] | None = None,
) -> StdioServerParameters:
    """``<command> serve --data-dir D --log-level L <extra_args>`` as stdio parameters.

    ``command`` defaults to ``[sys.executable, "-m", "stl_preflight"]``; ``env`` to a copy
    of this process's environment.
    """
    argv = list(command) if command else [sys.executable, "-m", "stl_preflight"]
    return StdioServerParameters(
        command=argv[0],
        args=[*argv[1:], "serve", "--data-dir", str(data_dir), "--log-level", log_level,
              *extra_args],
        env=dict(os.environ if env is None else env),
    )  # fmt: skip


@asynccontextmanager
async def server_session(
    data_dir: Path | None = None, *, extra_args: Sequence[str] = (), errlog: Path | None = None
) -> AsyncIterator[ClientSession]:
    """An initialised ``ClientSession`` to a fresh server (temporary data folder by default).

    The server's stderr goes to ``errlog`` (default: a file in a temporary folder).
    """
    with tempfile.TemporaryDirectory(prefix="stl-preflight-") as tmp:
        folder = data_dir or Path(tmp)
        log_path = errlog or Path(tmp) / "server.log"
        with open(log_path, "w", encoding="utf-8") as log:
            async with (
                stdio_client(server_parameters(folder, extra_args), errlog=log) as (read, write),
                ClientSession(read, write) as session,
            ):
                await session.initialize()
                yield session
