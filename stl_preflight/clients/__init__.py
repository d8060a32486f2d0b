"""MCP clients of the server, and the terminal rendering they share with the CLI:

* ``server``  ``server_parameters`` / ``server_session``: start ``stl-preflight serve`` as a
  child process and open a ``ClientSession`` to it over stdio (one way, used by all);
* ``demo``    ``stl-preflight demo``: the SFF loop end to end on every bundled mission;
* ``agent``   ``stl-preflight agent``: an LLM (Anthropic Messages API) driving the tools;
* ``tables``  plain-text tables of tool results (verdicts, plans, decompositions, lint).

These sit at the top beside ``server/`` and talk to it only through the MCP protocol
(``tables`` reads result dictionaries and imports nothing of the core).
"""
