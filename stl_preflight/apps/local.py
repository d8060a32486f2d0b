"""``stl-preflight view ID``: the map view as a plain local page, for command-line users.

A loopback HTTP server (``127.0.0.1``, a free port unless one is given) answers three paths
and nothing else:

* ``/`` (and ``/index.html``): ``map.html``, the same page an MCP Apps host shows;
* ``/data/{ref}``: ``view_data(store, ref)`` as JSON (the document ``map://{ref}`` holds);
  an unknown ``ref`` is a 404 whose JSON ``error`` says what was found and the fix;
* anything else: 404.

Requests whose ``Host`` header is not this loopback address are refused (403), so a web
page that rebinds its own name to 127.0.0.1 cannot read the records.
"""

from __future__ import annotations

import json
import threading
import webbrowser
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib.resources import files
from typing import Any
from urllib.parse import quote, unquote, urlsplit

from stl_preflight.apps.data import view_data
from stl_preflight.errors import PreflightError
from stl_preflight.store import Store

LOOPBACK = "127.0.0.1"


def page_html() -> str:
    """The view's HTML (package data), the same text the ``ui://`` resource serves."""
    return files("stl_preflight.apps").joinpath("map.html").read_text(encoding="utf-8")


class ViewServer(ThreadingHTTPServer):
    """The loopback server; ``url(ref)`` is the page that shows ``ref``."""

    daemon_threads = True

    def __init__(self, store: Store, port: int = 0) -> None:
        self.store = store
        self.page = page_html().encode("utf-8")
        super().__init__((LOOPBACK, port), _Handler)

    @property
    def port(self) -> int:
        return int(self.server_address[1])

    def url(self, ref: str) -> str:
        return f"http://{LOOPBACK}:{self.port}/?id={quote(ref)}"


class _Handler(BaseHTTPRequestHandler):
    server: ViewServer

    def log_message(self, format: str, *args: Any) -> None:  # quiet: the CLI prints the URL
        return

    def _send(self, code: int, body: bytes, content_type: str) -> None:
        self.send_response(code)
        self.send_header("Content-Type", content_type)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        # the page may talk to this server only: no other origin, no inline frames
        self.send_header(
            "Content-Security-Policy",
            "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
            "connect-src 'self'; img-src data:; frame-ancestors 'none'",
        )
        self.end_headers()
        self.wfile.write(body)

    def _json(self, code: int, body: dict[str, Any]) -> None:
        self._send(code, json.dumps(body).encode("utf-8"), "application/json")

    def do_GET(self) -> None:  # the http.server API names it
        host = (self.headers.get("Host") or "").strip().lower()
        if host not in (f"{LOOPBACK}:{self.server.port}", f"localhost:{self.server.port}"):
            self._json(403, {"error": f"refused: Host {host[:80]!r} is not this loopback server"})
            return
        path = urlsplit(self.path).path
        if path in ("/", "/index.html"):
            self._send(200, self.server.page, "text/html; charset=utf-8")
        elif path.startswith("/data/"):
            ref = unquote(path[len("/data/") :])
            try:
                body = view_data(self.server.store, ref)
            except PreflightError as exc:
                self._json(404, {"error": str(exc)})
                return
            self._json(200, body)
        else:
            self._json(404, {"error": f"no such path {path[:80]!r}; the view is at /?id=ID"})


def start(store: Store, port: int = 0) -> tuple[ViewServer, threading.Thread]:
    """A running :class:`ViewServer` on a daemon thread (``server.shutdown()`` stops it)."""
    server = ViewServer(store, port)
    thread = threading.Thread(target=server.serve_forever, name="stl-preflight-view", daemon=True)
    thread.start()
    return server, thread


def serve_view(store: Store, ref: str, *, port: int = 0, open_browser: bool = True) -> None:
    """Check that ``ref`` has something to show, serve it, open the browser, block until ^C."""
    view_data(store, ref)  # an unknown id fails here, with its fix, before any server starts
    server = ViewServer(store, port)
    url = server.url(ref)
    print(f"map view of {ref}: {url}  (Ctrl-C stops it)", flush=True)
    if open_browser:
        webbrowser.open(url)
    try:
        server.serve_forever()
    finally:
        server.server_close()
