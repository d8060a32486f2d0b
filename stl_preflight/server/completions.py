"""Completions (``completion/complete``) for mission names.

Every ``mission`` argument of a prompt (translate_command, explain_infeasibility,
repair_spec) and the ``name`` of the ``mission://{name}`` template complete to the bundled
missions whose canonical name (lower case, ``_`` read as ``-``, as the loader reads it)
starts with what was typed. Mission files are not offered (a folder listing is not the
client's business), nor stored report or plan IDs (on a shared server they would show
other clients' records).
"""

from __future__ import annotations

from mcp.server.mcpserver import MCPServer
from mcp_types import Completion, CompletionArgument, PromptReference, ResourceTemplateReference

MISSION_TEMPLATE = "mission://{name}"
MAX_VALUES = 100  # the protocol's cap on one completion answer


def mission_names(typed: str) -> list[str]:
    """Bundled mission names starting with ``typed`` (read as the loader reads a name)."""
    from stl_preflight.mission.loader import bundled_names

    prefix = typed.strip().lower().replace("_", "-")
    return [n for n in bundled_names() if n.startswith(prefix)][:MAX_VALUES]


def completes_a_mission(
    ref: PromptReference | ResourceTemplateReference, argument: CompletionArgument
) -> bool:
    if isinstance(ref, ResourceTemplateReference):
        return ref.uri == MISSION_TEMPLATE and argument.name == "name"
    return argument.name == "mission"


def register_completions(server: MCPServer) -> None:
    """Answer ``completion/complete`` for mission arguments; nothing for the others."""

    @server.completion()
    async def complete(
        ref: PromptReference | ResourceTemplateReference,
        argument: CompletionArgument,
        context: object,
    ) -> Completion | None:
        if not completes_a_mission(ref, argument):
            return None
        values = mission_names(argument.value)
        return Completion(values=values, total=len(values), has_more=False)
