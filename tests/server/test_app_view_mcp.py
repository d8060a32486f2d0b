"""The map view as an MCP App, through real MCP clients (the console script over stdio, and
the SDK's in-memory ``Client``): the ``ui://`` resource and its MIME type, the tools'
``_meta.ui.resourceUri``, the ``map://`` data, and ``serve --no-apps``.

The expected values come from the MCP Apps spec (``text/html;profile=mcp-app``, the
``_meta.ui.resourceUri`` key on the tool) and from the package's own page file.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import mcp_types as types
import pytest
from mcp import ClientSession
from mcp.client.stdio import StdioServerParameters, stdio_client

from stl_preflight.apps.local import page_html
from stl_preflight.config import Settings
from stl_preflight.server.map_view import MAP_URI

pytestmark = [pytest.mark.anyio]

APP_MIME = "text/html;profile=mcp-app"
LINKED = {"describe_mission", "check_feasibility", "plan_mission", "execute_on_drone"}


async def _stdio(settings: Settings, tmp_path: Path, *extra: str) -> dict[str, Any]:
    from server_helpers import console_script, server_env

    params = StdioServerParameters(
        command=console_script(),
        args=["serve", "--data-dir", str(settings.data_dir), "--log-level", "WARNING", *extra],
        env=server_env(settings),
    )
    with open(tmp_path / "server-stderr.log", "w", encoding="utf-8") as errlog:
        async with (
            stdio_client(params, errlog=errlog) as (read, write),
            ClientSession(read, write) as session,
        ):
            await session.initialize()
            tools = (await session.list_tools()).tools
            resources = (await session.list_resources()).resources
            templates = (await session.list_resource_templates()).resource_templates
            page = None
            if any(str(r.uri) == MAP_URI for r in resources):
                page = await session.read_resource(MAP_URI)
    return {"tools": tools, "resources": resources, "templates": templates, "page": page}


@pytest.mark.e2e
async def test_the_view_resource_and_tool_links_reach_a_real_client(
    settings: Settings, tmp_path: Path
) -> None:
    got = await _stdio(settings, tmp_path)
    meta = {t.name: (t.meta or {}) for t in got["tools"]}
    for name in LINKED:
        assert meta[name]["ui"]["resourceUri"] == MAP_URI, (name, meta[name])
    assert not any("ui" in meta[n] for n in set(meta) - LINKED)
    listed = {str(r.uri): r for r in got["resources"]}
    assert listed[MAP_URI].mime_type == APP_MIME
    content = got["page"].contents[0]
    assert isinstance(content, types.TextResourceContents)
    assert content.mime_type == APP_MIME and content.text == page_html()
    assert "map://{ref}" in {t.uri_template for t in got["templates"]}


@pytest.mark.e2e
async def test_no_apps_serves_neither_the_view_nor_the_links(
    settings: Settings, tmp_path: Path
) -> None:
    got = await _stdio(settings, tmp_path, "--no-apps")
    assert all("ui" not in (t.meta or {}) for t in got["tools"])
    assert MAP_URI not in {str(r.uri) for r in got["resources"]}
    assert "map://{ref}" not in {t.uri_template for t in got["templates"]}
    assert got["page"] is None
    assert {t.name for t in got["tools"]} >= LINKED  # the tools themselves are all there


async def test_map_data_is_what_the_view_draws_and_unknown_ids_say_the_fix(
    settings: Settings,
) -> None:
    from mcp import Client
    from mcp.shared.exceptions import MCPError

    from stl_preflight.apps.data import view_data
    from stl_preflight.server.app import build_server
    from stl_preflight.store import Store

    async with Client(build_server(settings), mode="2026-07-28") as client:
        described = await client.call_tool("describe_mission", {"mission": "school-bus"})
        name = (described.structured_content or {})["name"]  # what the page reads the id from
        data = await client.read_resource(f"map://{name}")
        with pytest.raises(MCPError) as missing:
            await client.read_resource("map://r-0123456789")
    assert not described.is_error
    body = json.loads(data.contents[0].text)  # type: ignore[union-attr]
    assert body == json.loads(json.dumps(view_data(Store(settings.db_path), "school-bus")))
    boxes = {r["name"]: r["rings"][0] for r in body["mission"]["regions"]}
    assert boxes["o2"] == [[4, 6], [7, 6], [7, 10], [4, 10]]  # school-bus.yaml: o2 = [4, 7, 6, 10]
    assert "r-0123456789" in str(missing.value) and "Fix" in str(missing.value)
