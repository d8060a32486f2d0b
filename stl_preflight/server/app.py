"""The MCP server: tools, resources and prompts wired onto ``MCPServer``. No logic here.

Every tool is defined once, with the SDK's ``@server.tool`` decorator: its annotated
parameters are the input schema (booleans strict: ``"yes"`` or ``1`` is refused), its return
annotation ``Annotated[CallToolResult, Model]`` the output schema. A handler runs the
synchronous core function from ``stl_preflight.tools`` through ``core.Core`` on a bounded
worker pool (``server/workers.py``: heavy calls queue, light ones and ``tools/list`` keep
answering, a cancelled call stops at its next progress report), importing the core inside
the job so JAX and the MILP stack load on first use, off the event loop. ``PreflightError``
becomes a ``ToolError`` with the message and the fix (``core.tool_errors``); argument errors
are rewritten in the same what/fix form (``server/arguments.py``). Anything else is a bug
and reaches the client only as "Error executing tool …".

This module holds the planning tools (decompose, list/describe missions, check, plan) and
``build_server``; the flight tools are ``flight_tools.py`` (``read_only=True``, ``serve
--read-only``, registers none of them). A client of the Tasks extension gets
``plan_mission`` and ``execute_on_drone`` as tasks (``server/tasks.py``).
"""

import threading
from typing import Annotated, Any, Literal

from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ToolError, UnexpectedToolError
from mcp.shared.exceptions import MCPError
from mcp_types import (
    INVALID_PARAMS,
    CallToolResult,
    GetPromptResult,
    InputRequiredResult,
    ToolAnnotations,
)
from pydantic import Field, ValidationError

from stl_preflight import __version__
from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError
from stl_preflight.reach.report import FeasibilityReport
from stl_preflight.server import confirm as confirmation
from stl_preflight.server import map_view, tasks
from stl_preflight.server.arguments import argument_error, excerpt
from stl_preflight.server.completions import register_completions
from stl_preflight.server.core import Core, StrictFlag, read_only
from stl_preflight.server.flight_tools import register_flight_tools
from stl_preflight.server.icons import icons
from stl_preflight.server.prompt_handlers import register_prompts
from stl_preflight.server.resources import register_resources
from stl_preflight.server.results import report_lead, tool_result, trim_plan, trim_report
from stl_preflight.server.workers import Report
from stl_preflight.store import Store
from stl_preflight.tools.common import Level, MissionRef, SpecInput
from stl_preflight.tools.decompose import DecomposeResult
from stl_preflight.tools.missions import MissionDescription, MissionList
from stl_preflight.tools.planning import PlanResult
from stl_preflight.vehicle.flights import mark_interrupted

INSTRUCTIONS = """\
stl-preflight checks a drone mission written in Signal Temporal Logic (STL) before it is
planned or flown. The loop, one tool call per step:
1. Translate the person's command into a spec {"stl_formula", "atomic_predicates",
   "time_unit"} for a mission (the translate_command prompt gives the map and the format;
   describe_mission shows the map).
2. decompose_stl(spec, mission): on an error, fix the spec as the message says and retry.
   The pieces get IDs s1, s2, ... (the same spec and level always give the same IDs).
3. check_feasibility(spec, mission): if infeasible, tell the person which pieces (IDs)
   cannot be done, why in terms of the map, and what change to the command would help
   (the explain_infeasibility prompt, with the report_id, writes that feedback; repair_spec
   proposes a corrected spec). Check the edited spec again.
4. feasible or pieces_feasible: plan_mission(spec, mission) returns a verified plan_id.
5. execute_on_drone(plan_id, backend="sim") only after the person agreed; report the
   post-flight check (flight_status / abort_flight follow or stop a flight).
Results are small by default (detail=true for everything); stored reports, plans and
flights are resources: report://{report_id}, plan://{plan_id}, flight://{flight_id}.
"""


READ_ONLY_INSTRUCTIONS = INSTRUCTIONS.split("5. execute_on_drone")[0] + (
    "This server is read-only: it checks and plans, and flies nothing (no flight tools).\n"
)


class PreflightServer(MCPServer):
    """``MCPServer`` whose tool-call failures all read as what went wrong and how to fix it."""

    async def call_tool(
        self, name: str, arguments: dict[str, Any], context: Context | None = None
    ) -> CallToolResult | InputRequiredResult:
        try:
            return await super().call_tool(name, arguments, context)
        except UnexpectedToolError:
            raise
        except ToolError as exc:
            cause = exc.__cause__
            tool = self._tool_manager.get_tool(name)
            if tool is None:
                raise ToolError(
                    str(
                        PreflightError(
                            f"there is no tool {excerpt(name)} on this server",
                            fix="call one of: "
                            + ", ".join(t.name for t in self._tool_manager.list_tools()),
                            code="unknown_tool",
                        )
                    )
                ) from exc
            if isinstance(cause, ValidationError):
                raise ToolError(str(argument_error(name, cause, tool.parameters))) from cause
            if isinstance(cause, ToolError) and str(cause).startswith("Resolver "):
                # The SDK refused a 2026-07-28 client's answer to the confirmation form.
                plan_id = arguments.get("plan_id") if isinstance(arguments, dict) else None
                raise ToolError(
                    str(confirmation.wrong_shape(plan_id if isinstance(plan_id, str) else None))
                ) from cause
            raise

    async def get_prompt(
        self,
        name: str,
        arguments: dict[str, Any] | None = None,
        context: Context | None = None,
    ) -> GetPromptResult | InputRequiredResult:
        """An unknown prompt is the client's mistake (invalid params, with the names), not
        the SDK's ``ValueError`` that a 2026-07-28 session reports as an internal error."""
        if self._prompt_manager.get_prompt(name) is None:
            known = ", ".join(p.name for p in self._prompt_manager.list_prompts())
            raise MCPError(
                code=INVALID_PARAMS,
                message=str(
                    PreflightError(
                        f"there is no prompt {excerpt(name)} on this server",
                        fix=f"get one of: {known}",
                        code="unknown_prompt",
                    )
                ),
            )
        return await super().get_prompt(name, arguments, context)


# --------------------------------------------------------------------------- tools


def _register_tools(server: MCPServer, core: Core, settings: Settings, store: Store) -> None:
    @server.tool(
        icons=icons(),
        annotations=read_only("Decompose STL"),
        description=(
            "Call first, right after translating a command into STL (and after every edit of the spec). "
            "Parses the spec (the paper's JSON format) and rewrites it into a conjunction of simpler "
            "subformulas with IDs s1, s2, ...; the same spec and level always give the same IDs, and "
            "check_feasibility, plan_mission and the flight report use these IDs. A parse error comes "
            "back with the position and a fix: apply it and call again. Each piece says which rewrite "
            "rule made it and whether it is exact (its verdict speaks for the whole spec) or "
            "conservative (parent_text is the un-split formula). With a mission, region names resolve "
            "against the map and the spec is linted against it."
        ),
    )
    async def decompose_stl(
        spec: SpecInput,
        level: Level = 1,
        mission: Annotated[
            MissionRef | None,
            Field(
                description="optional mission (name, path or object) to resolve region names and lint"
            ),
        ] = None,
    ) -> DecomposeResult:
        from stl_preflight.tools.decompose import decompose_stl as decompose

        return await core.run(decompose, spec, level, mission)

    @server.tool(
        icons=icons(),
        annotations=read_only("List missions"),
        description=(
            "Call when the person has not named a mission, or to see which exist: the bundled missions "
            "(name, vehicle, clock, region names by role, example specs). describe_mission gives the "
            "full map of one."
        ),
    )
    async def list_missions() -> MissionList:
        from stl_preflight.tools.missions import list_missions as listing

        return await core.run(listing, pool="light")

    @server.tool(
        meta=map_view.tool_meta(settings),
        icons=icons(),
        annotations=read_only("Describe mission"),
        description=(
            "Call before translating a command for a mission: the mission object (workspace, vehicle, "
            "start, regions with boxes, roles and active windows, clock, examples) as structured "
            "content, a text summary and a PNG of the map. The region names (o1, g1, school, ...) may be "
            "used in a spec without defining them."
        ),
    )
    async def describe_mission(
        mission: MissionRef,
    ) -> Annotated[CallToolResult, MissionDescription]:
        from stl_preflight.tools.missions import describe_mission as describe

        result = await core.run(describe, mission, pool="light", settings=settings)
        return tool_result(result, lead=result.summary)

    @server.tool(
        meta=map_view.tool_meta(settings),
        icons=icons(),
        annotations=read_only("Check feasibility"),
        description=(
            "Call after decompose_stl succeeded and before plan_mission. Checks with Hamilton-Jacobi "
            "reachability whether the vehicle can satisfy each subformula (IDs as in decompose_stl) "
            "from its start. verdict: infeasible (infeasible_ids lists the pieces that cannot be done; "
            "each has a reason sentence, the blocking regions and the earliest feasible deadline), "
            "marginal (numerically undecided), pieces_feasible (every piece can be done on its own: "
            "plan next) or feasible (a verified plan witnesses the whole spec). On infeasible, explain "
            "it to the person by ID and reason in terms of the map (the explain_infeasibility prompt "
            "takes the report_id) and suggest a change; never plan an infeasible spec. The report is "
            "stored as report://{report_id}; detail=true returns grid values and timings too."
        ),
    )
    async def check_feasibility(
        ctx: Context,
        spec: SpecInput,
        mission: MissionRef,
        level: Level = 1,
        start: Annotated[
            dict[str, float] | None,
            Field(description='start state overriding the mission\'s, e.g. {"x": 9.5, "y": 0.5}'),
        ] = None,
        pictures: Annotated[
            Literal["infeasible", "all", "none"] | list[str],
            Field(
                description="which pieces get a picture of their reachable tube: infeasible (default), "
                "all, none, or a list of subformula IDs"
            ),
        ] = "infeasible",
        detail: Annotated[
            StrictFlag,
            Field(
                description="false (default): a compact report (verdicts, IDs, reasons, warnings); true: also grid values, tolerances, timings, info lint"
            ),
        ] = False,
    ) -> Annotated[CallToolResult, FeasibilityReport]:
        from stl_preflight.tools.feasibility import check_feasibility as check

        report = await core.run(
            check,
            spec,
            mission,
            level,
            start,
            ctx=ctx,
            settings=settings,
            store=store,
            pictures=pictures,
        )
        return tool_result(report, lead=report_lead(report), trim=trim_report, detail=detail)

    @server.tool(
        meta=map_view.tool_meta(settings),
        icons=icons(),
        annotations=ToolAnnotations(
            title="Plan mission",
            read_only_hint=False,
            destructive_hint=False,
            idempotent_hint=False,
            open_world_hint=False,
        ),
        description=(
            "Call when check_feasibility said feasible or pieces_feasible. Plans a trajectory that "
            "satisfies the spec (MILP, HiGHS by default) and re-checks it with the robustness monitor "
            "on the ORIGINAL spec; only a plan that passes gets a plan_id (stored as plan://{plan_id}; "
            "pass it to execute_on_drone). status infeasible, no_plan or timeout: no plan (run "
            "check_feasibility, or raise time_limit_s). The waypoints are left out unless detail=true."
        ),
    )
    async def plan_mission(
        ctx: Context,
        spec: SpecInput,
        mission: MissionRef,
        level: Level = 1,
        objective: Annotated[
            Literal["min_effort", "max_robustness", "earliest"],
            Field(
                description="min_effort (least control effort, default), max_robustness or earliest"
            ),
        ] = "min_effort",
        time_limit_s: Annotated[
            float, Field(gt=0, le=600, description="solver time limit, seconds")
        ] = 30.0,
        solver: Annotated[
            Literal["auto", "highs", "gurobi"],
            Field(description="auto (Gurobi with a full licence, else HiGHS), highs or gurobi"),
        ] = "auto",
        compare_original: Annotated[
            StrictFlag,
            Field(
                description="also plan the original (undecomposed) spec and draw both trajectories"
            ),
        ] = False,
        detail: Annotated[
            StrictFlag,
            Field(
                description="false (default): the waypoints are left out (plan://{plan_id} has them); true: include them"
            ),
        ] = False,
        optimal: Annotated[
            StrictFlag,
            Field(
                description="false (default): a good plan in seconds (the first plan, improved briefly); true: prove the optimum (up to time_limit_s)"
            ),
        ] = False,
    ) -> Annotated[CallToolResult, PlanResult]:
        from stl_preflight.tools.planning import plan_mission as plan

        async def planned(
            report: Report | None = None, cancelled: threading.Event | None = None
        ) -> CallToolResult:
            result = await core.run(
                plan,
                spec,
                mission,
                level,
                objective,
                time_limit_s,
                solver,
                ctx=ctx,
                report=report,
                cancelled=cancelled,
                settings=settings,
                store=store,
                compare_original=compare_original,
                optimal=optimal,
            )
            return tool_result(result, lead=result.message, trim=trim_plan, detail=detail)

        if (offer := tasks.offered()) is not None:  # a Tasks client: poll it (server/tasks.py)
            offer.start(planned, message="planning")
        return await planned()


# --------------------------------------------------------------------------- entry


def build_server(settings: Settings | None = None, *, read_only: bool = False) -> MCPServer:
    """The stl-preflight MCP server over ``settings``; ``read_only``: no flight tools at all."""
    settings = settings or Settings()
    store = Store(settings.db_path)
    mark_interrupted(store)  # flights an earlier process left in the air (vehicle/flights.py)
    server: MCPServer = PreflightServer(
        name="stl-preflight",
        title="STL preflight",
        description="Check LLM-written STL drone missions before they are planned and flown.",
        instructions=READ_ONLY_INSTRUCTIONS if read_only else INSTRUCTIONS,
        version=__version__,
        icons=icons(),
        log_level="INFO",
        # the MCP Apps map view (server/map_view.py); Tasks for plan and flight (server/tasks.py)
        extensions=[*map_view.extensions(settings), tasks.TasksExtension()],
    )
    core = Core(settings)
    _register_tools(server, core, settings, store)
    if not read_only:
        register_flight_tools(server, core, settings, store)
    register_resources(server, store)
    map_view.register_map_data(server, store, settings)
    register_prompts(server, store)
    register_completions(server)
    return server
