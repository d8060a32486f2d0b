"""The map view: one HTML page that draws a mission, its reachable sets, a plan and a flight.

* ``data.py``: the JSON the page draws, built from the store (``view_data``);
* ``map.html``: the page (plain JavaScript and SVG, no network beyond its host); inside an
  MCP Apps host it reads ``map://{id}`` through the host bridge, as a local page it reads
  ``data/{id}`` from the server that served it;
* ``local.py``: ``stl-preflight view ID``, the page on a loopback HTTP server.

The MCP wiring (the ``ui://`` resource, the tools' ``_meta.ui``) is in ``server/map_view.py``.
"""
