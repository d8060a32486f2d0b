"""The MCP layer: ``app.build_server`` (tools, resources, prompts on ``MCPServer``),
``cli.main`` (the ``stl-preflight`` command) and ``demo`` (the end-to-end run)."""
