"""HTTP closed by default: loopback only, a remote bind only with a bearer token.

The server runs as a subprocess; the refusals are read from its exit status and stderr,
the authentication from a real HTTP client on loopback (``--allow-remote`` on 127.0.0.1
turns the token check on without leaving the machine).
"""

from __future__ import annotations

import os
import secrets
import subprocess
from collections.abc import Iterator
from pathlib import Path

import httpx2
import pytest
from mcp import ClientSession
from mcp.client.streamable_http import streamable_http_client
from test_server_http import free_port, wait_for_port

from stl_preflight.config import Settings

pytestmark = [pytest.mark.e2e, pytest.mark.timeout(180)]

TOKEN = secrets.token_urlsafe(24)


def env_with(token: str | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "STL_PREFLIGHT_HTTP_TOKEN"}
    if token is not None:
        env["STL_PREFLIGHT_HTTP_TOKEN"] = token
    return env


def serve(script: str, settings: Settings, *args: str) -> list[str]:
    return [script, "serve", "--transport", "http", "--data-dir", str(settings.data_dir), *args]


@pytest.mark.parametrize("host", ["0.0.0.0", "192.168.1.20", "example.org"])
def test_a_non_loopback_host_is_refused_without_allow_remote(
    script: str, settings: Settings, host: str
) -> None:
    done = subprocess.run(
        serve(script, settings, "--host", host, "--port", str(free_port())),
        capture_output=True,
        text=True,
        timeout=60,
        env=env_with(TOKEN),  # a token alone does not open the door
        check=False,
    )
    assert done.returncode == 2
    assert "not a loopback address" in done.stderr and "--allow-remote" in done.stderr


@pytest.mark.parametrize("token", [None, "short"])
def test_allow_remote_without_a_good_token_refuses_to_start(
    script: str, settings: Settings, token: str | None
) -> None:
    done = subprocess.run(
        serve(script, settings, "--host", "0.0.0.0", "--allow-remote"),
        capture_output=True,
        text=True,
        timeout=60,
        env=env_with(token),
        check=False,
    )
    assert done.returncode == 2
    assert "STL_PREFLIGHT_HTTP_TOKEN" in done.stderr and "not starting" in done.stderr


@pytest.fixture
def guarded_server(script: str, settings: Settings, tmp_path: Path) -> Iterator[str]:
    port = free_port()
    with open(tmp_path / "http-server.log", "wb") as log:
        process = subprocess.Popen(
            serve(script, settings, "--host", "127.0.0.1", "--port", str(port), "--allow-remote"),
            stdout=log,
            stderr=subprocess.STDOUT,
            env=env_with(TOKEN),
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


INIT = {
    "jsonrpc": "2.0",
    "id": 1,
    "method": "initialize",
    "params": {
        "protocolVersion": "2025-06-18",
        "capabilities": {},
        "clientInfo": {"name": "t", "version": "0"},
    },
}
HEADERS = {"Accept": "application/json, text/event-stream", "Content-Type": "application/json"}


def test_every_request_needs_the_bearer_token(guarded_server: str) -> None:
    with httpx2.Client(timeout=30) as http:
        none = http.post(guarded_server, json=INIT, headers=HEADERS)
        wrong = http.post(
            guarded_server, json=INIT, headers={**HEADERS, "Authorization": "Bearer " + "x" * 32}
        )
        right = http.post(
            guarded_server, json=INIT, headers={**HEADERS, "Authorization": f"Bearer {TOKEN}"}
        )
        rebinding = http.post(
            guarded_server,
            json=INIT,
            headers={**HEADERS, "Authorization": f"Bearer {TOKEN}", "Host": "evil.example"},
        )
    assert none.status_code == 401 and "Bearer" in none.headers["www-authenticate"]
    assert wrong.status_code == 401
    assert right.status_code == 200, right.text
    assert rebinding.status_code in (403, 421), rebinding.status_code  # DNS rebinding refused


@pytest.mark.anyio
async def test_the_sdk_client_with_the_token_lists_and_calls_tools(guarded_server: str) -> None:
    async with (
        httpx2.AsyncClient(headers={"Authorization": f"Bearer {TOKEN}"}, timeout=60) as http,
        streamable_http_client(guarded_server, http_client=http) as (read, write),
        ClientSession(read, write) as session,
    ):
        await session.initialize()
        names = {t.name for t in (await session.list_tools()).tools}
        result = await session.call_tool(
            "decompose_stl", {"spec": {"stl_formula": "F[0,5] x >= 1", "atomic_predicates": {}}}
        )
    assert "execute_on_drone" in names
    assert not result.is_error and (result.structured_content or {})["subformulas"]


def test_a_request_body_over_the_cap_is_refused(guarded_server: str) -> None:
    big = {**INIT, "params": {**INIT["params"], "padding": "x" * 5_000_000}}  # type: ignore[dict-item]
    with httpx2.Client(timeout=60) as http:
        refused = http.post(
            guarded_server, json=big, headers={**HEADERS, "Authorization": f"Bearer {TOKEN}"}
        )
        after = http.post(
            guarded_server, json=INIT, headers={**HEADERS, "Authorization": f"Bearer {TOKEN}"}
        )
    assert refused.status_code == 413 and "x" * 100 not in refused.text
    assert after.status_code == 200
