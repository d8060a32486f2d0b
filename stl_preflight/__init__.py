"""stl-preflight: check LLM-written STL drone missions before they are planned and flown.

The core library (``stl``, ``mission``, ``reach``, ``plan``, ``vehicle``) never imports
``mcp``; ``server`` is a thin MCP layer over ``tools``. At the top: ``clients`` (the demo
and the agent loop, MCP clients of the server) and ``cli`` (the ``stl-preflight`` command).
Under everything: ``errors``, ``config``, ``jsonsafe``, ``progress``, ``contracts`` (the
result models sibling layers share: the joint check, stored plan records) and ``store``.
"""

__version__ = "0.1.0"
