"""The map view as an MCP App (the ``io.modelcontextprotocol/ui`` extension). Wiring only.

* ``ui://stl-preflight/map``: ``apps/map.html`` served as ``text/html;profile=mcp-app``
  through the SDK's ``Apps`` extension; a host that supports Apps renders it in a
  sandboxed frame next to the result of a tool whose ``_meta.ui.resourceUri`` names it
  (``tool_meta``: ``describe_mission``, ``check_feasibility``, ``plan_mission``,
  ``execute_on_drone``). The flat ``ui/resourceUri`` key is stamped too, for hosts that
  read the extension's earlier drafts.
* ``map://{ref}``: the JSON the page draws (``apps.data.view_data``) for a report, plan or
  flight id or a bundled mission. The page reads it through the host bridge
  (``resources/read``), with the id it finds in the tool result's structured content.

Hosts without Apps ignore both and keep getting the PNG pictures in the tool results.
``Settings.map_view = False`` (``serve --no-apps``) registers neither.
"""

from __future__ import annotations

import json
from typing import Any

from mcp.server.apps import Apps
from mcp.server.extension import Extension
from mcp.server.mcpserver import MCPServer
from mcp.server.mcpserver.exceptions import ResourceError, ResourceNotFoundError

from stl_preflight.config import Settings
from stl_preflight.errors import NotFoundError, PreflightError
from stl_preflight.store import Store

MAP_URI = "ui://stl-preflight/map"


def tool_meta(settings: Settings) -> dict[str, Any] | None:
    """The ``_meta`` of a tool whose result the map view can show (None: view off)."""
    if not settings.map_view:
        return None
    return {"ui": {"resourceUri": MAP_URI}, "ui/resourceUri": MAP_URI}


def extensions(settings: Settings) -> list[Extension]:
    """The ``Apps`` extension carrying the view's ``ui://`` resource (none: view off)."""
    if not settings.map_view:
        return []
    from stl_preflight.apps.local import page_html

    apps = Apps()
    apps.add_html_resource(
        MAP_URI,
        page_html(),
        name="map view",
        title="stl-preflight map",
        description="Interactive map of a mission: regions with time windows, reachable sets, "
        "blocking regions, the planned path and the flown trajectory (reads map://{id}).",
        prefers_border=True,
    )
    return [apps]


def register_map_data(server: MCPServer, store: Store, settings: Settings) -> None:
    """``map://{ref}``: the view's JSON document (module docstring)."""
    if not settings.map_view:
        return

    def map_data(ref: str) -> str:
        from stl_preflight.apps.data import view_data

        try:
            return json.dumps(view_data(store, ref), separators=(",", ":"))
        except NotFoundError as exc:
            raise ResourceNotFoundError(str(exc)) from exc
        except PreflightError as exc:
            raise ResourceError(str(exc)) from exc

    server.resource(
        "map://{ref}",
        name="map",
        description="What the map view draws for a report_id, plan_id, flight_id or bundled "
        "mission: the map, reachable sets, plan curve, flown track (JSON).",
        mime_type="application/json",
    )(map_data)
