"""The MCP prompts: ``translate_command``, ``explain_infeasibility``, ``repair_spec``.

Prompt arguments are strings (the MCP spec). A ``report`` argument is either the
``check_feasibility`` result as JSON text or the ID of a stored report (``r-…`` or
``report://r-…``), looked up in the server's store. A bad argument is an MCP error whose
message names the problem and the fix (a plain exception would reach the client only as
"Error rendering prompt").
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from mcp.server.mcpserver import MCPServer
from mcp.shared.exceptions import MCPError
from mcp_types import INVALID_PARAMS
from pydantic import Field

from stl_preflight.errors import NotFoundError, PreflightError
from stl_preflight.store import Store

_REPORT_ID = re.compile(r"^(?:report://)?(r-[A-Za-z0-9_-]+)$")

ReportArg = Annotated[
    str,
    Field(
        description="the check_feasibility result as JSON text, or its report_id (r-… or report://r-…)"
    ),
]
MissionArg = Annotated[
    str,
    Field(
        description="optional: the mission (bundled name, path, or JSON) if the report's mission "
        "name is not a bundled mission"
    ),
]


def _invalid(exc: PreflightError) -> MCPError:
    return MCPError(INVALID_PARAMS, str(exc))


def resolve_report(store: Store, report: str) -> dict[str, Any] | str:
    """A stored report for an ID, else the text itself (JSON, parsed by the renderer)."""
    match = _REPORT_ID.match(report.strip())
    if match is None:
        return report
    try:
        body: dict[str, Any] = store.get("report", match.group(1))
    except NotFoundError as exc:
        raise MCPError(
            INVALID_PARAMS,
            f"no stored report {match.group(1)!r}\nFix: pass a report_id returned by "
            "check_feasibility on this server, or the report itself as JSON text",
        ) from exc
    if not body.get("report_id"):
        body["report_id"] = match.group(1)
    return body


def _mission(text: str) -> str | dict[str, Any] | None:
    text = text.strip()
    if not text:
        return None
    if text.startswith("{"):
        import json

        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise MCPError(
                INVALID_PARAMS, f"the mission is not valid JSON ({exc.msg})\nFix: pass a name"
            ) from exc
        return data if isinstance(data, dict) else text
    return text


def register_prompts(server: MCPServer, store: Store) -> None:
    """Add the three prompts to ``server``."""

    def translate_command(
        command: Annotated[str, Field(description="the person's mission command")],
        mission: Annotated[
            str, Field(description="bundled mission name or mission file")
        ] = "school-bus",
    ) -> str:
        """Translate a natural-language mission command into STL for a mission's map.

        The prompt gives the map (regions with boxes and roles, workspace, vehicle, start,
        clock), the spec format and its conventions, and worked examples.
        """
        from stl_preflight.prompts.translate import translate_command_prompt

        try:
            return translate_command_prompt(command, mission)
        except PreflightError as exc:
            raise _invalid(exc) from exc

    def explain_infeasibility(
        report: ReportArg,
        command: Annotated[
            str, Field(description="optional: the person's command, in their words")
        ] = "",
        mission: MissionArg = "",
    ) -> str:
        """Feedback to the person about a check_feasibility report.

        Asks the LLM to say what cannot be done (by subformula ID), why in terms of the map
        (blocking regions and when they are active, earliest feasible deadlines, empty or
        off-map targets), and what change to the command would make it feasible.
        """
        from stl_preflight.prompts.feedback import explain_infeasibility_prompt

        try:
            return explain_infeasibility_prompt(
                resolve_report(store, report), command=command, mission=_mission(mission)
            )
        except PreflightError as exc:
            raise _invalid(exc) from exc

    def repair_spec(
        spec: Annotated[str, Field(description="the spec that was checked, as JSON text")],
        report: ReportArg,
        mission: MissionArg = "",
    ) -> str:
        """A corrected STL spec, in the same format, that fixes what the report found."""
        from stl_preflight.prompts.feedback import repair_spec_prompt

        try:
            return repair_spec_prompt(
                spec, resolve_report(store, report), mission=_mission(mission)
            )
        except PreflightError as exc:
            raise _invalid(exc) from exc

    server.prompt(name="translate_command", title="Translate a command into STL")(translate_command)
    server.prompt(name="explain_infeasibility", title="Explain why a mission is infeasible")(
        explain_infeasibility
    )
    server.prompt(name="repair_spec", title="Repair an infeasible STL spec")(repair_spec)
