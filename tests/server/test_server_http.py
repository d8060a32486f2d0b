"""Streamable HTTP: the server on a free loopback port, the SDK's HTTP client against it."""

from __future__ import annotations

import socket
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from mcp import ClientSession
from mcp.client.streamable_http import streamable_http_client

from stl_preflight.config import Settings

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(180)]


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def wait_for_port(port: int, process: subprocess.Popen[bytes], timeout_s: float = 60.0) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise AssertionError(
                f"the server exited with status {process.returncode} before listening"
            )
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.5):
                return
        except OSError:
            time.sleep(0.2)
    raise AssertionError(f"the server did not listen on port {port} within {timeout_s} s")


@pytest.fixture
def http_server(script: str, settings: Settings, tmp_path: Path) -> Iterator[str]:
    port = free_port()
    with open(tmp_path / "http-server.log", "wb") as log:
        process = subprocess.Popen(
            [
                script,
                "serve",
                "--transport",
                "http",
                "--port",
                str(port),
                "--data-dir",
                str(settings.data_dir),
            ],
            stdout=log,
            stderr=subprocess.STDOUT,
        )
        try:
            wait_for_port(port, process)
            yield f"http://127.0.0.1:{port}/mcp"
        finally:
            process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait(timeout=10)


@pytest.mark.anyio
async def test_server_over_streamable_http_lists_tools_and_decomposes(http_server: str) -> None:
    async with (
        streamable_http_client(http_server) as (read, write),
        ClientSession(read, write) as session,
    ):
        await session.initialize()
        names = {t.name for t in (await session.list_tools()).tools}
        result = await session.call_tool(
            "decompose_stl",
            {
                "spec": {"stl_formula": "G[0,10](!o1 & !o2)", "atomic_predicates": {}},
                "mission": "school-bus",
            },
        )
    assert {"decompose_stl", "check_feasibility", "execute_on_drone"} <= names
    assert not result.is_error
    assert [s["text"] for s in (result.structured_content or {})["subformulas"]] == [
        "G[0,10] !o1",
        "G[0,10] !o2",
    ]
