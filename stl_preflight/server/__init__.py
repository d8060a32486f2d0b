"""The MCP layer, one idea per module:

* ``app``        ``build_server``: every tool by the SDK's decorator, resources, prompts;
* ``confirm``    the person's confirmation dialog, in both protocol eras;
* ``arguments``  argument and input errors in what/fix form, short excerpts of input;
* ``workers``    bounded worker pools for the synchronous core, with cancellation;
* ``transport``  stdio with a message cap, HTTP on loopback or behind a bearer token;
* ``results``, ``resources``, ``prompt_handlers``, ``tables``: result content, the
  ``plan://``-style resources, the prompts, the CLI's tables;
* ``cli``        the ``stl-preflight`` command; ``demo`` the end-to-end run.
"""
