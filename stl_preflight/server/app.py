"""The MCP server: tools, resources and prompts wired onto ``MCPServer``. No logic here.

Every tool is defined once, with the SDK's ``@server.tool`` decorator: its annotated
parameters are the input schema (booleans strict: ``"yes"`` or ``1`` is refused), its return
annotation ``Annotated[CallToolResult, Model]`` the output schema. A handler runs the
synchronous core function from ``stl_preflight.tools`` on a bounded worker pool
(``server/workers.py``: heavy calls queue, light ones and ``tools/list`` keep answering, a
cancelled call stops at its next progress report), importing the core inside the job so
JAX and the MILP stack load on first use, off the event loop. ``PreflightError`` becomes a
``ToolError`` with the message and the fix; argument errors are rewritten in the same
what/fix form (``server/arguments.py``); recursion, memory and overflow failures of hostile
input get a message too. Anything else is a bug and reaches the client only as "Error
executing tool …".

``execute_on_drone`` asks the person through the client's dialog whenever the client can
show one, whatever ``confirm`` says (``server/confirm.py``), and a link that may be a real
vehicle also needs a one-time approval (``vehicle/approval.py``). ``read_only=True``
(``serve --read-only``) registers no flight tool at all.
"""

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Annotated, Any, Literal, TypeVar

from mcp.server.elicitation import ElicitationResult
from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ToolError, UnexpectedToolError
from mcp.server.mcpserver.resolve import Elicit, Resolve
from mcp_types import CallToolResult, InputRequiredResult, ToolAnnotations
from pydantic import Field, ValidationError

from stl_preflight import __version__
from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError
from stl_preflight.reach.report import FeasibilityReport
from stl_preflight.server import confirm as confirmation
from stl_preflight.server.arguments import argument_error, bounded, excerpt, input_error
from stl_preflight.server.prompt_handlers import register_prompts
from stl_preflight.server.resources import register_resources
from stl_preflight.server.results import report_lead, tool_result, trim_plan, trim_report
from stl_preflight.server.workers import CallCancelled, WorkerPool, progress_bridge
from stl_preflight.store import Store
from stl_preflight.tools.common import Level, MissionRef, SpecInput
from stl_preflight.tools.decompose import DecomposeResult
from stl_preflight.tools.missions import MissionDescription, MissionList
from stl_preflight.tools.planning import PlanResult
from stl_preflight.vehicle import approval as approvals
from stl_preflight.vehicle.flights import mark_interrupted
from stl_preflight.vehicle.models import FlightProposal, FlightReport

T = TypeVar("T")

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


def read_only(title: str) -> ToolAnnotations:
    """Annotations of a tool that changes nothing the client can see (caches aside)."""
    return ToolAnnotations(
        title=title, read_only_hint=True, idempotent_hint=True, open_world_hint=False
    )


StrictFlag = Annotated[bool, Field(strict=True)]

# --------------------------------------------------------------------------- helpers


# What hostile input (deep nesting, huge numbers) does to a recursive, numeric core, named
# for what it is, with a fix: (message, fix, code).
_RESOURCE_FAILURES: dict[type[Exception], tuple[str, str, str]] = {
    RecursionError: (
        "the input is nested too deeply for this server",
        "write the formula or mission with less nesting (split it into atomic_predicates, "
        "flatten repeated operators)",
        "too_deep",
    ),
    MemoryError: (
        "the input needs more memory than this server has",
        "make the spec or mission smaller (fewer regions, a shorter horizon, fewer repeated "
        "sub-formulas)",
        "too_large",
    ),
    OverflowError: (
        "a number in the input is too large to compute with",
        "use numbers of ordinary size (metres, seconds, steps)",
        "overflow",
    ),
}


@contextmanager
def tool_errors() -> Iterator[None]:
    """Anticipated failures → ``ToolError`` with the actionable text; nothing else is caught."""
    try:
        yield
    except PreflightError as exc:
        raise ToolError(bounded(exc)) from exc
    except ValidationError as exc:
        raise ToolError(str(input_error(exc))) from exc
    except (RecursionError, MemoryError, OverflowError) as exc:
        message, fix, code = next(v for k, v in _RESOURCE_FAILURES.items() if isinstance(exc, k))
        raise ToolError(str(PreflightError(message, fix=fix, code=code))) from exc


class Core:
    """Runs core functions on the server's bounded worker pools (see ``workers.py``).

    ``heavy``: decompose, check, plan; ``light``: describe, list, status, abort and the
    flight gates; ``flight``: execute_on_drone waiting for a landing. ``abort_flight``
    therefore never waits behind a computation or another flight.
    """

    def __init__(self, settings: Settings) -> None:
        self.pools = {
            "heavy": WorkerPool("stl-preflight-heavy", settings.server_workers),
            "light": WorkerPool("stl-preflight-light", settings.server_light_workers),
            # a flight waits (mostly asleep) for its landing: not in the way of the others
            "flight": WorkerPool("stl-preflight-flight", settings.server_light_workers),
        }

    async def run(
        self,
        fn: Callable[..., T],
        /,
        *args: Any,
        pool: Literal["heavy", "light", "flight"] = "heavy",
        ctx: Context | None = None,
        **kwargs: Any,
    ) -> T:
        """``fn(*args, **kwargs)`` on a pool thread, ``progress=`` forwarded to ``ctx``'s client."""
        cancelled = threading.Event()
        if ctx is not None:
            kwargs["progress"] = progress_bridge(ctx.report_progress, cancelled)

        with tool_errors():
            try:
                return await self.pools[pool].run(lambda _: fn(*args, **kwargs), cancelled)
            except CallCancelled as exc:  # a progress report after the client left
                raise ToolError("the call was cancelled") from exc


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


# --------------------------------------------------------------------------- tools


def _register_tools(server: MCPServer, core: Core, settings: Settings, store: Store) -> None:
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
        from stl_preflight.tools.decompose import decompose_stl as decompose

        return await core.run(decompose, spec, level, mission)

    @server.tool(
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
    ) -> Annotated[CallToolResult, PlanResult]:
        from stl_preflight.tools.planning import plan_mission as plan

        result = await core.run(
            plan,
            spec,
            mission,
            level,
            objective,
            time_limit_s,
            solver,
            ctx=ctx,
            settings=settings,
            store=store,
            compare_original=compare_original,
        )
        return tool_result(result, lead=result.message, trim=trim_plan, detail=detail)


def _register_flight_tools(server: MCPServer, core: Core, settings: Settings, store: Store) -> None:
    async def ask_person(
        ctx: Context, plan_id: str, backend: str, uri: str | None
    ) -> Elicit[confirmation.ConfirmFlight] | confirmation.Decision:
        """The confirmation resolver: gates first, then the dialog in the session's era."""
        from stl_preflight.tools.execute import check_flight_gates

        proposal: FlightProposal = await core.run(
            check_flight_gates, plan_id, backend, uri, pool="light", settings=settings, store=store
        )
        if not confirmation.can_ask(ctx):
            return confirmation.Decision(outcome="no_dialog")
        message = confirmation.question(proposal.summary)
        if confirmation.is_modern(ctx):
            return Elicit(message, confirmation.ConfirmFlight)
        return await confirmation.push(ctx, message, settings.confirm_timeout_s)

    @server.tool(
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
            "confirmed (a dialog where the client supports it, always; else confirm=true), a link that "
            "may be a real vehicle needs the server's --allow-real-vehicle and the person's one-time "
            "approval (the dialog, or a code the server shows the person), preflight passes. Returns a "
            "flight_id (flight://{flight_id}); after landing, the flown trajectory is checked against "
            "the spec (robustness, violated_ids = the subformula IDs the flight violated)."
        ),
    )
    async def execute_on_drone(
        ctx: Context,
        answer: Annotated[ElicitationResult[confirmation.ConfirmFlight], Resolve(ask_person)],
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
            StrictFlag,
            Field(
                description="true only after the person agreed to this flight; used only by clients "
                "that cannot show a confirmation dialog (the others always show it)"
            ),
        ] = False,
        wait: Annotated[
            StrictFlag,
            Field(
                description="true (default): wait for the landing with progress, up to the server's "
                "limit, and return the post-flight check; false: return the flight_id at once"
            ),
        ] = True,
        approval: Annotated[
            str | None,
            Field(
                description="the one-time approval code the PERSON typed, for a link that may be a "
                "real vehicle on a client without a confirmation dialog (the server shows the code "
                "only to the person; never invent one)",
                max_length=64,
            ),
        ] = None,
    ) -> Annotated[CallToolResult, FlightReport]:
        from stl_preflight.tools.execute import execute_on_drone as execute

        decision = confirmation.decision_of(answer)
        if decision.outcome == "no_dialog":
            confirmed, code = confirm, approval
        elif decision.outcome == "yes":
            # The dialog's yes is the person's approval: minted here, never shown to the model.
            confirmed = True
            code = (
                approvals.issue(settings, plan_id, backend, uri, announce=False)
                if approvals.needed(backend, settings)
                else None
            )
        else:
            raise ToolError(str(confirmation.refusal(decision, plan_id)))
        result = await core.run(
            execute,
            plan_id,
            backend,
            uri,
            confirmed,
            pool="flight",
            ctx=ctx,
            wait=wait,
            approval=code,
            settings=settings,
            store=store,
        )
        return tool_result(result, lead=result.message)

    @server.tool(
        annotations=ToolAnnotations(
            title="Flight status", read_only_hint=True, idempotent_hint=True, open_world_hint=False
        ),
        description=(
            "Follow a flight started by execute_on_drone (flight_id): its status (in_progress, completed, "
            "aborted, failed) and, once landed, the post-flight check."
        ),
    )
    async def flight_status(
        flight_id: Annotated[str, Field(description="a flight_id returned by execute_on_drone")],
    ) -> Annotated[CallToolResult, FlightReport]:
        from stl_preflight.tools.execute import flight_status as status

        report = await core.run(status, flight_id, pool="light", settings=settings, store=store)
        return tool_result(report, lead=report.message)

    @server.tool(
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
    async def abort_flight(
        flight_id: Annotated[str, Field(description="a flight_id returned by execute_on_drone")],
    ) -> Annotated[CallToolResult, FlightReport]:
        from stl_preflight.tools.execute import abort_flight as abort

        report = await core.run(abort, flight_id, pool="light", settings=settings, store=store)
        return tool_result(report, lead=report.message)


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
        log_level="INFO",
    )
    core = Core(settings)
    _register_tools(server, core, settings, store)
    if not read_only:
        _register_flight_tools(server, core, settings, store)
    register_resources(server, store)
    register_prompts(server, store)
    return server
