"""The MCP server: tools, resources and prompts wired onto ``MCPServer``. No logic here.

Every tool handler validates its arguments (the SDK, from the annotated parameters),
runs the synchronous core function from ``stl_preflight.tools`` in a worker thread, and
turns ``PreflightError`` (and pydantic ``ValidationError``) into ``ToolError`` so the
model reads the message and the fix; any other exception is a bug and reaches the client
only as "Error executing tool …". Heavy modules (JAX for reachability, the MILP stack) are
imported inside the handlers, so the server starts fast. Results are pydantic models
(``structuredContent`` + ``outputSchema``); a result with ``pictures`` also carries each
PNG as image content.
"""

import logging
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from functools import partial
from importlib import import_module
from importlib.util import find_spec
from typing import Annotated, Any, Literal, TypeVar

import anyio
import anyio.from_thread
import anyio.to_thread
from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ToolError
from mcp.shared.exceptions import MCPError
from mcp_types import CallToolResult, ToolAnnotations
from pydantic import BaseModel, Field, ValidationError

from stl_preflight import __version__
from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError
from stl_preflight.server.prompt_handlers import register_prompts
from stl_preflight.server.resources import register_resources
from stl_preflight.server.results import report_lead, tool_result, trim_plan, trim_report
from stl_preflight.store import Store
from stl_preflight.tools.common import Level, MissionRef, SpecInput
from stl_preflight.tools.decompose import DecomposeResult
from stl_preflight.tools.missions import MissionDescription, MissionList
from stl_preflight.vehicle.flights import mark_interrupted

log = logging.getLogger("stl_preflight.server")

T = TypeVar("T")
ProgressFn = Callable[[float, float | None, str], None]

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


def read_only(title: str) -> ToolAnnotations:
    """Annotations of a tool that changes nothing the client can see (caches aside)."""
    return ToolAnnotations(
        title=title, read_only_hint=True, idempotent_hint=True, open_world_hint=False
    )


# --------------------------------------------------------------------------- helpers


@contextmanager
def tool_errors() -> Iterator[None]:
    """Anticipated failures → ``ToolError`` with the actionable text; nothing else is caught."""
    try:
        yield
    except PreflightError as exc:
        raise ToolError(str(exc)) from exc
    except ValidationError as exc:
        raise ToolError(f"invalid input: {exc}") from exc


def progress_bridge(ctx: Context) -> ProgressFn:
    """A ``ProgressFn`` for a worker thread that forwards to the client's progress token."""

    def report(progress: float, total: float | None, message: str) -> None:
        anyio.from_thread.run(ctx.report_progress, progress, total, message)

    return report


async def run_sync(fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> T:
    """``fn(*args, **kwargs)`` in a worker thread, with core errors turned into ``ToolError``."""
    with tool_errors():
        return await anyio.to_thread.run_sync(partial(fn, *args, **kwargs))


def _available(module: str) -> bool:
    """Whether ``module`` is part of this build (found without importing it)."""
    try:
        return find_spec(module) is not None
    except ModuleNotFoundError:
        return False


def _model(module: str, name: str) -> type[BaseModel] | None:
    """The result model ``module.name`` (a light module: no solver imports), or None if absent."""
    if not _available(module):
        log.warning("%s is not available in this build", module)
        return None
    model = getattr(import_module(module), name)
    if not (isinstance(model, type) and issubclass(model, BaseModel)):
        raise TypeError(f"{module}.{name} is not a pydantic model")
    return model


def _core(module: str, name: str, tool: str) -> Callable[..., Any]:
    """The core function ``module.name``, imported on first use (in the worker thread)."""
    if not _available(module):
        raise _unavailable(tool)
    fn: Callable[..., Any] = getattr(import_module(module), name)
    return fn


async def run_core(module: str, name: str, tool: str, /, *args: Any, **kwargs: Any) -> Any:
    """Import ``module.name`` and call it in a worker thread (imports of JAX etc. included)."""

    def call() -> Any:
        return _core(module, name, tool)(*args, **kwargs)

    return await run_sync(call)


def _result_annotation(model: type[BaseModel] | None) -> Any:
    """``Annotated[CallToolResult, model]``: the outputSchema comes from the model."""
    return CallToolResult if model is None else Annotated[CallToolResult, model]


def _unavailable(tool: str) -> ToolError:
    return ToolError(
        f"{tool} is not available in this build of stl-preflight {__version__}; "
        "use decompose_stl, describe_mission and list_missions"
    )


class ConfirmFlight(BaseModel):
    """The confirmation asked of the person before a flight."""

    fly: bool = Field(description="Fly this plan now?")


def _can_elicit(ctx: Context) -> bool:
    caps = ctx.client_capabilities
    return caps is not None and caps.elicitation is not None


# --------------------------------------------------------------------------- tools


def _register_tools(server: MCPServer, settings: Settings, store: Store) -> None:
    @server.tool(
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
        from stl_preflight.tools.decompose import decompose_stl as core

        return await run_sync(core, spec, level, mission)

    @server.tool(
        annotations=read_only("List missions"),
        description=(
            "Call when the person has not named a mission, or to see which exist: the bundled missions "
            "(name, vehicle, clock, region names by role, example specs). describe_mission gives the "
            "full map of one."
        ),
    )
    async def list_missions() -> MissionList:
        from stl_preflight.tools.missions import list_missions as core

        return await run_sync(core)

    @server.tool(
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
        from stl_preflight.tools.missions import describe_mission as core

        result = await run_sync(core, mission, settings=settings)
        return tool_result(result, lead=result.summary)

    _register_pipeline_tools(server, settings, store)


def _register_pipeline_tools(server: MCPServer, settings: Settings, store: Store) -> None:
    # Result models come from light modules; the core functions (JAX, HiGHS, vehicle links)
    # are imported on the first call, in the worker thread, so the server starts fast.
    feasibility = "stl_preflight.tools.feasibility"
    planning = "stl_preflight.tools.planning"
    execute = "stl_preflight.tools.execute"
    report_model = _model("stl_preflight.reach.report", "FeasibilityReport")
    plan_model = _model(planning, "PlanResult")
    flight_model = _model("stl_preflight.vehicle.models", "FlightReport")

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
            bool,
            Field(
                description="false (default): a compact report (verdicts, IDs, reasons, warnings); true: also grid values, tolerances, timings, info lint"
            ),
        ] = False,
    ) -> Any:
        report = await run_core(
            feasibility,
            "check_feasibility",
            "check_feasibility",
            spec,
            mission,
            level,
            start,
            settings=settings,
            store=store,
            progress=progress_bridge(ctx),
            pictures=pictures,
        )
        return tool_result(report, lead=report_lead(report), trim=trim_report, detail=detail)

    check_feasibility.__annotations__["return"] = _result_annotation(report_model)
    server.add_tool(
        check_feasibility,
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
            bool,
            Field(
                description="also plan the original (undecomposed) spec and draw both trajectories"
            ),
        ] = False,
        detail: Annotated[
            bool,
            Field(
                description="false (default): the waypoints are left out (plan://{plan_id} has them); true: include them"
            ),
        ] = False,
    ) -> Any:
        result = await run_core(
            planning,
            "plan_mission",
            "plan_mission",
            spec,
            mission,
            level,
            objective,
            time_limit_s,
            solver,
            settings=settings,
            store=store,
            progress=progress_bridge(ctx),
            compare_original=compare_original,
        )
        return tool_result(result, lead=result.message, trim=trim_plan, detail=detail)

    plan_mission.__annotations__["return"] = _result_annotation(plan_model)
    server.add_tool(
        plan_mission,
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

    async def execute_on_drone(
        ctx: Context,
        plan_id: Annotated[str, Field(description="a plan_id returned by plan_mission")],
        backend: Annotated[
            str, Field(description="sim (default, built-in simulator), crazyflie or mavlink")
        ] = "sim",
        uri: Annotated[
            str | None,
            Field(
                description="vehicle link, e.g. radio://0/80/2M/E7E7E7E7E7 or udp:127.0.0.1:14550"
            ),
        ] = None,
        confirm: Annotated[
            bool,
            Field(
                description="true only after the person agreed to this flight (clients with a "
                "confirmation dialog ask the person themselves)"
            ),
        ] = False,
        wait: Annotated[
            bool,
            Field(
                description="true (default): wait for the landing with progress, up to the server's "
                "limit, and return the post-flight check; false: return the flight_id at once"
            ),
        ] = True,
    ) -> Any:
        if not confirm and _can_elicit(ctx):
            confirm = await _elicit_confirmation(ctx, plan_id, backend, uri, settings, store)
        result = await run_core(
            execute,
            "execute_on_drone",
            "execute_on_drone",
            plan_id,
            backend,
            uri,
            confirm,
            wait=wait,
            settings=settings,
            store=store,
            progress=progress_bridge(ctx),
        )
        return tool_result(result, lead=result.message)

    execute_on_drone.__annotations__["return"] = _result_annotation(flight_model)
    server.add_tool(
        execute_on_drone,
        annotations=ToolAnnotations(
            title="Execute on drone",
            read_only_hint=False,
            destructive_hint=True,
            idempotent_hint=False,
            open_world_hint=True,
        ),
        description=(
            "Call only after the person agreed to fly this plan_id (from plan_mission). Flies it on sim "
            "(default, the built-in simulator), a Crazyflie or a PX4/ArduPilot vehicle. Gates, in order: "
            "the plan exists and was verified, it stays in the geofence and speed limits, the person "
            "confirmed (a dialog where the client supports it, else confirm=true), real vehicles only if "
            "the server allows them, preflight passes. Returns a flight_id (flight://{flight_id}); after "
            "landing, the flown trajectory is checked against the spec (robustness, violated_ids = the "
            "subformula IDs the flight violated)."
        ),
    )

    async def flight_status(
        flight_id: Annotated[str, Field(description="a flight_id returned by execute_on_drone")],
    ) -> Any:
        report = await run_core(
            execute, "flight_status", "flight_status", flight_id, settings=settings, store=store
        )
        return tool_result(report, lead=report.message)

    flight_status.__annotations__["return"] = _result_annotation(flight_model)
    server.add_tool(
        flight_status,
        annotations=ToolAnnotations(
            title="Flight status", read_only_hint=True, idempotent_hint=True, open_world_hint=False
        ),
        description=(
            "Follow a flight started by execute_on_drone (flight_id): its status (in_progress, completed, "
            "aborted, failed) and, once landed, the post-flight check."
        ),
    )

    async def abort_flight(
        flight_id: Annotated[str, Field(description="a flight_id returned by execute_on_drone")],
    ) -> Any:
        report = await run_core(
            execute, "abort_flight", "abort_flight", flight_id, settings=settings, store=store
        )
        return tool_result(report, lead=report.message)

    abort_flight.__annotations__["return"] = _result_annotation(flight_model)
    server.add_tool(
        abort_flight,
        annotations=ToolAnnotations(
            title="Abort flight",
            read_only_hint=False,
            destructive_hint=False,
            idempotent_hint=True,
            open_world_hint=True,
        ),
        description=(
            "Call at once when the person asks to stop, or something looks wrong: the vehicle of "
            "flight_id holds and lands (or stops its motors if not airborne yet)."
        ),
    )


async def _elicit_confirmation(
    ctx: Context, plan_id: str, backend: str, uri: str | None, settings: Settings, store: Store
) -> bool:
    """Ask the person (MCP elicitation) to confirm the flight; True only on an explicit yes.

    The gates that do not need the person run first (``check_flight_gates``), so nobody is
    asked to confirm a flight that would be refused anyway. A client that fails the
    elicitation request leaves ``confirm`` false, and the execute gate refuses with its
    usual explanation.
    """
    gates = await run_core(
        "stl_preflight.tools.execute",
        "check_flight_gates",
        "execute_on_drone",
        plan_id,
        backend,
        uri,
        settings=settings,
        store=store,
    )
    summary = str(getattr(gates, "summary", f"Fly plan {plan_id} on backend {backend}?"))
    try:
        answer = await ctx.elicit(summary + "\n\nFly this plan now?", ConfirmFlight)
    except MCPError as exc:
        log.info("elicitation failed (%s); the flight needs confirm=true", exc)
        return False
    if answer.action == "accept" and answer.data.fly:
        return True
    raise ToolError(
        f"The person did not confirm the flight of plan {plan_id} ({answer.action}); nothing moved. "
        "Ask the person; call execute_on_drone again only when they agree."
    )


# --------------------------------------------------------------------------- entry


def build_server(settings: Settings | None = None) -> MCPServer:
    """The stl-preflight MCP server over ``settings`` (data folder, budgets, vehicle policy)."""
    settings = settings or Settings()
    store = Store(settings.db_path)
    mark_interrupted(store)  # flights an earlier process left in the air (vehicle/flights.py)
    server: MCPServer = MCPServer(
        name="stl-preflight",
        title="STL preflight",
        description="Check LLM-written STL drone missions before they are planned and flown.",
        instructions=INSTRUCTIONS,
        version=__version__,
        log_level="INFO",
    )
    _register_tools(server, settings, store)
    register_resources(server, store)
    register_prompts(server, store)
    return server


def serve(
    settings: Settings, transport: str = "stdio", host: str = "127.0.0.1", port: int = 8000
) -> None:
    """Run the server until the client disconnects (stdio) or the process is stopped (http)."""
    server = build_server(settings)
    if transport == "stdio":
        server.run("stdio")
    elif transport == "http":
        server.run("streamable-http", host=host, port=port)
    else:
        raise PreflightError(
            f"unknown transport {transport!r}", fix="use --transport stdio or --transport http"
        )
