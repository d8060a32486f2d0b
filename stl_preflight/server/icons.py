"""The server's icon, for clients that show one next to the server and its tools.

Two PNGs ship in the package: ``icon.png`` (512x512, the Claude Desktop extension's icon)
and ``icon-64.png`` (64x64, 32 colours, under 1 kB). The MCP ``icons`` field takes a URI;
a ``data:`` URI keeps the server self-contained (no web host to reach), so only the small
one is sent, once per listed server and tool.
"""

from __future__ import annotations

import base64
from functools import cache
from importlib import resources

from mcp_types import Icon


@cache
def icons() -> list[Icon]:
    """``[Icon]`` for ``MCPServer(icons=...)`` and ``@server.tool(icons=...)``."""
    png = resources.files(__package__).joinpath("icon-64.png").read_bytes()
    uri = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
    return [Icon(src=uri, mime_type="image/png", sizes=["64x64"])]
