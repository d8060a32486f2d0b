"""stl-preflight: check LLM-written STL drone missions before they are planned and flown.

The core library (``stl``, ``mission``, ``reach``, ``plan``, ``vehicle``) never imports
``mcp``; ``server`` is a thin MCP layer over ``tools``.
"""

__version__ = "0.1.0"
