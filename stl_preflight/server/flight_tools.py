"""The flight tools: ``execute_on_drone`` (with the person's confirmation), ``flight_status``,
``abort_flight``.

``execute_on_drone`` asks the person through the client's dialog whenever the client can
show one, whatever ``confirm`` says (``confirm.py``): the resolver ``ask_person`` runs the
flight gates first, then the dialog in the session's protocol era; a "yes" in the dialog is
the person's approval of a link that may be a real vehicle (``vehicle/approval.py``), minted
here and never shown to the model. ``build_server`` (``app.py``) skips this whole group for
``serve --read-only``.
"""

import threading
from typing import Annotated

from mcp.server.elicitation import ElicitationResult
from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ToolError
from mcp.server.mcpserver.resolve import Elicit, Resolve
from mcp_types import CallToolResult, ToolAnnotations
from pydantic import Field

from stl_preflight.config import Settings
from stl_preflight.server import confirm as confirmation
from stl_preflight.server import map_view, tasks
from stl_preflight.server.core import Core, StrictFlag
from stl_preflight.server.icons import icons
from stl_preflight.server.results import tool_result
from stl_preflight.server.workers import Report
from stl_preflight.store import Store
from stl_preflight.vehicle import approval as approvals
from stl_preflight.vehicle.models import FlightProposal, FlightReport


def register_flight_tools(server: MCPServer, core: Core, settings: Settings, store: Store) -> None:
    """Register ``execute_on_drone``, ``flight_status`` and ``abort_flight`` (not at all
    under ``--read-only``)."""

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
        meta=map_view.tool_meta(settings),
        icons=icons(),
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
        from stl_preflight.tools.execute import abort_flight as abort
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
        offer = tasks.offered() if wait else None  # a Tasks client: the task wraps the flight
        result = await core.run(
            execute,
            plan_id,
            backend,
            uri,
            confirmed,
            pool="flight",
            ctx=None if offer else ctx,
            wait=wait and offer is None,  # every gate above and in execute ran: it is flying
            approval=code,
            settings=settings,
            store=store,
        )
        if offer is not None:
            offer.start(
                _follow(core, settings, store, result.flight_id),
                message=f"flight {result.flight_id} started: {result.message}",
                on_cancel=lambda: core.run(
                    abort, result.flight_id, pool="light", settings=settings, store=store
                ),
            )
        return tool_result(result, lead=result.message)

    @server.tool(
        icons=icons(),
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
        icons=icons(),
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


def _follow(core: Core, settings: Settings, store: Store, flight_id: str) -> tasks.Work:
    """A flight task's work: wait for the landing (up to the task's TTL), the plain result."""
    from stl_preflight.tools.execute import follow_flight

    async def landed(report: Report, cancelled: threading.Event) -> CallToolResult:
        # Not ``cancelled``: a cancelled flight task aborts the flight (its on_cancel) and
        # settles once the vehicle has landed, so this wait runs to the landing.
        result = await core.run(
            follow_flight,
            flight_id,
            tasks.TTL_S,
            pool="flight",
            report=report,
            settings=settings,
            store=store,
        )
        return tool_result(result, lead=result.message)

    return landed
