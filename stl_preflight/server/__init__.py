"""The MCP layer, one idea per module:

* ``app``        ``build_server``: the planning tools by the SDK's decorator, resources,
  prompts;
* ``flight_tools`` ``execute_on_drone``, ``flight_status``, ``abort_flight``;
* ``core``       ``Core.run`` (a core function on a worker pool) and ``tool_errors``;
* ``confirm``    the person's confirmation dialog, in both protocol eras;
* ``arguments``  argument and input errors in what/fix form, short excerpts of input;
* ``workers``    bounded worker pools for the synchronous core, with cancellation;
* ``transport``  stdio with a message cap, HTTP on loopback or behind a bearer token;
* ``results``, ``resources``, ``prompt_handlers``: result content, the ``plan://``-style
  resources, the prompts.

The ``stl-preflight`` command is ``stl_preflight.cli``; the demo and the agent loop, which
are MCP clients of this server, are ``stl_preflight.clients``.
"""
