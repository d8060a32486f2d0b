"""The transports, closed by default: stdio with a message cap, HTTP on loopback only.

**HTTP.** A server that can fly vehicles has no business listening on a network without
authentication, so :func:`http_policy` refuses a ``--host`` that is not a loopback address
unless ``--allow-remote`` is given, and then only with a bearer token in the environment
(``STL_PREFLIGHT_HTTP_TOKEN``, at least ``MIN_TOKEN_CHARS`` characters). Every HTTP request
must then carry ``Authorization: Bearer <token>`` (compared in constant time); anything else
is answered 401 before the MCP layer sees it. DNS-rebinding protection stays on: the SDK's
loopback defaults on loopback, the given host otherwise. Request bodies are capped at
``Settings.max_message_bytes`` (the SDK answers 413).

**stdio.** The SDK reads whole lines, of any length, into memory. :class:`CappedLines`
reads at most ``Settings.max_message_bytes`` + 1 bytes of a line; a longer line is skipped
to its end without being kept, and replaced by a request for the method
``message-too-large``, so the client still gets an error answer for its request id (when the
id is in the line's first bytes) instead of waiting for ever.
"""

from __future__ import annotations

import hmac
import ipaddress
import json
import logging
import os
import re
import sys
from collections.abc import Awaitable, Callable, MutableMapping
from dataclasses import dataclass
from typing import Any, BinaryIO

import anyio
import anyio.to_thread

from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError

log = logging.getLogger("stl_preflight.server")

TOKEN_ENV = "STL_PREFLIGHT_HTTP_TOKEN"
MIN_TOKEN_CHARS = 16
TOO_LARGE_METHOD = "message-too-large"

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]


def is_loopback(host: str) -> bool:
    """Whether ``host`` is a loopback address (``localhost`` included, names otherwise not)."""
    if host.strip().lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class HttpPolicy:
    """How the HTTP transport runs: the bearer token (None: no authentication, loopback only)."""

    host: str
    port: int
    token: str | None


def http_policy(host: str, port: int, *, allow_remote: bool, env: dict[str, str]) -> HttpPolicy:
    """Check the bind address against the rules in the module docstring; raise the reason."""
    if not allow_remote:
        if not is_loopback(host):
            raise PreflightError(
                f"refusing to serve HTTP on {host!r}: it is not a loopback address, and this "
                "server can fly vehicles",
                fix="bind --host 127.0.0.1 (the default), or pass --allow-remote with a bearer "
                f"token in the environment variable {TOKEN_ENV}",
                code="remote_refused",
            )
        return HttpPolicy(host=host, port=port, token=None)
    token = env.get(TOKEN_ENV, "")
    if len(token.strip()) < MIN_TOKEN_CHARS:
        raise PreflightError(
            f"--allow-remote needs a bearer token of at least {MIN_TOKEN_CHARS} characters in "
            f"{TOKEN_ENV} ({'it is not set' if not token else 'it is too short'}); not starting",
            fix=f'export {TOKEN_ENV}="$(python -c "import secrets; print(secrets.token_urlsafe(32))")" '
            "and give the same token to the client as 'Authorization: Bearer <token>'",
            code="token_missing",
        )
    return HttpPolicy(host=host, port=port, token=token.strip())


def bearer_guard(app: ASGIApp, token: str) -> ASGIApp:
    """``app`` behind ``Authorization: Bearer <token>`` (HTTP requests only; lifespan passes)."""
    expected = f"Bearer {token}".encode()

    async def guarded(scope: Scope, receive: Receive, send: Send) -> None:
        if scope.get("type") != "http":
            await app(scope, receive, send)
            return
        given = b""
        for name, value in scope.get("headers") or ():
            if name.lower() == b"authorization":
                given = bytes(value)
                break
        if hmac.compare_digest(given, expected):
            await app(scope, receive, send)
            return
        body = json.dumps(
            {
                "error": "unauthorized",
                "error_description": "this stl-preflight server needs "
                "'Authorization: Bearer <token>' (the token in its STL_PREFLIGHT_HTTP_TOKEN)",
            }
        ).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 401,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"www-authenticate", b'Bearer realm="stl-preflight"'),
                    (b"content-length", str(len(body)).encode()),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

    return guarded


def http_app(server: Any, policy: HttpPolicy, settings: Settings) -> ASGIApp:
    """The streamable-HTTP ASGI app of ``server`` under ``policy``."""
    from mcp.server.transport_security import TransportSecuritySettings

    security = None
    if not is_loopback(policy.host):
        security = TransportSecuritySettings(
            enable_dns_rebinding_protection=True,
            allowed_hosts=[policy.host, f"{policy.host}:*", "127.0.0.1:*", "localhost:*"],
            allowed_origins=[f"http://{policy.host}:*", f"https://{policy.host}:*"],
        )
    app: ASGIApp = server.streamable_http_app(
        host=policy.host,
        transport_security=security,
        max_request_body_size=settings.max_message_bytes,
    )
    return app if policy.token is None else bearer_guard(app, policy.token)


_ID = re.compile(rb'"id"\s*:\s*("(?:[^"\\]|\\.){0,128}"|-?\d{1,18})')


class CappedLines:
    """The lines of a binary stream as text, each at most ``limit`` bytes (see the docstring)."""

    def __init__(self, raw: BinaryIO, limit: int) -> None:
        self._raw = raw
        self._limit = limit

    def __aiter__(self) -> CappedLines:
        return self

    async def __anext__(self) -> str:
        line = bytearray()
        while True:  # a pipe may hand a line over in pieces
            chunk = await anyio.to_thread.run_sync(self._raw.readline, self._limit + 1 - len(line))
            line += chunk
            if not chunk or chunk.endswith(b"\n") or len(line) > self._limit:
                break
        if not line:
            raise StopAsyncIteration
        if line.endswith(b"\n") or len(line) <= self._limit:
            return line.decode("utf-8", errors="replace")
        head, size = bytes(line[:4096]), len(line)
        del line
        while True:  # skip the rest of the line without keeping it
            chunk = await anyio.to_thread.run_sync(self._raw.readline, 1 << 20)
            size += len(chunk)
            if not chunk or chunk.endswith(b"\n"):
                break
        log.warning(
            "refused a %d-byte message on stdio (limit %d bytes, Settings.max_message_bytes)",
            size,
            self._limit,
        )
        found = _ID.search(head)
        if found is None:
            return "{}\n"  # not JSON-RPC: the SDK logs it, nobody waits for an answer
        request_id = json.loads(found.group(1))
        return (
            json.dumps(
                {
                    "jsonrpc": "2.0",
                    "id": request_id,
                    "method": TOO_LARGE_METHOD,
                    "params": {"bytes": size, "limit": self._limit},
                }
            )
            + "\n"
        )


def serve(
    settings: Settings,
    transport: str = "stdio",
    host: str = "127.0.0.1",
    port: int = 8000,
    *,
    read_only: bool = False,
    allow_remote: bool = False,
) -> None:
    """Run the server until the client disconnects (stdio) or the process is stopped (http)."""
    from stl_preflight.server.app import build_server

    if transport == "http":
        policy = http_policy(host, port, allow_remote=allow_remote, env=dict(os.environ))
        import uvicorn

        app = http_app(build_server(settings, read_only=read_only), policy, settings)
        uvicorn.run(app, host=policy.host, port=policy.port, log_level="warning")
        return
    if transport != "stdio":
        raise PreflightError(
            f"unknown transport {transport!r}", fix="use --transport stdio or --transport http"
        )
    server = build_server(settings, read_only=read_only)

    async def run() -> None:
        from mcp.server.stdio import stdio_server

        stdin = CappedLines(sys.stdin.buffer, settings.max_message_bytes)
        async with stdio_server(stdin=stdin) as (read, write):  # type: ignore[arg-type]
            lowlevel = server._lowlevel_server  # what MCPServer.run_stdio_async runs, too
            await lowlevel.run(read, write, lowlevel.create_initialization_options())

    anyio.run(run)
