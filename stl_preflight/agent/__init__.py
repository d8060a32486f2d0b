"""A scripted agent loop: an LLM (Anthropic Messages API) driving the stl-preflight tools.

``stl_preflight.agent.loop.run_agent`` is a hand-written tool-use loop over an MCP
``ClientSession``: the server's tools become the model's tools, every ``tool_use`` is a
``session.call_tool``, every result goes back as a ``tool_result`` (``is_error`` included),
until the model answers without a tool call or the turn limit is reached. The CLI is
``stl-preflight agent "COMMAND" --mission M``. This room sits beside ``server/`` at the top
and talks to the server only through the MCP protocol.
"""
