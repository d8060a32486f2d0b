"""The person's confirmation of a flight: a dialog on every client that can show one.

Rule: where the client declares form elicitation, the server always asks the person,
whatever ``confirm`` says; ``confirm=true`` is only the fallback for clients that cannot
ask (the model must then have asked the person in the chat). A flight moves only on an
explicit "yes" in the dialog; a decline, a cancel, "no", a timeout, an answer of the wrong
shape or a dialog that failed refuse the flight, and the message says which.

Both protocol eras, through the SDK's resolver dependency (``Resolve``) on the tool's
``answer`` parameter:

* 2026-07-28 sessions: the resolver returns ``Elicit(summary, ConfirmFlight)``; the SDK
  answers the call with an ``InputRequiredResult``, the client shows the form and retries
  with the answer (multi-round-trip requests; the answer is bound to the exact question by
  the SDK's digest, so an answer to another plan's dialog does not count);
* handshake-era sessions: the resolver pushes ``ctx.elicit()`` itself, under
  ``Settings.confirm_timeout_s``, so that a timeout and a wrong-shaped answer get their own
  message.

The gates that do not need the person (plan verified, geofence, speeds) run first, so
nobody is asked to confirm a flight that would be refused anyway.
"""

from __future__ import annotations

import logging
from typing import Any, Literal

import anyio
from mcp.server.elicitation import (
    AcceptedElicitation,
    CancelledElicitation,
    DeclinedElicitation,
)
from mcp.server.mcpserver import Context
from mcp.shared.exceptions import MCPError
from mcp_types.version import is_version_at_least
from pydantic import BaseModel, Field, ValidationError

from stl_preflight.errors import VehicleError

log = logging.getLogger("stl_preflight.server")

MODERN_VERSION = "2026-07-28"  # the first revision with multi-round-trip elicitation

Outcome = Literal["yes", "no", "decline", "cancel", "timeout", "wrong_shape", "failed", "no_dialog"]


class ConfirmFlight(BaseModel):
    """The form shown to the person before a flight."""

    fly: bool = Field(description="Fly this plan now?")


class Decision(BaseModel):
    """What came of asking the person (``no_dialog``: this client cannot show a dialog)."""

    outcome: Outcome
    detail: str = ""


def can_ask(ctx: Context) -> bool:
    """Whether the client declared form elicitation (a bare ``elicitation: {}`` counts as form)."""
    caps = ctx.client_capabilities
    elicitation = caps.elicitation if caps is not None else None
    return elicitation is not None and (elicitation.form is not None or elicitation.url is None)


def is_modern(ctx: Context) -> bool:
    """Whether this request belongs to a 2026-07-28 (or later) session."""
    version = ctx.protocol_version
    return version is not None and is_version_at_least(version, MODERN_VERSION)


def question(summary: str) -> str:
    return summary + "\n\nFly this plan now?"


async def push(ctx: Context, message: str, timeout_s: float) -> Decision:
    """Ask over a handshake-era session's back channel (server-to-client request)."""
    try:
        with anyio.fail_after(timeout_s):
            answer = await ctx.elicit(message, ConfirmFlight)
    except TimeoutError:
        return Decision(outcome="timeout", detail=f"no answer within {timeout_s:g} s")
    except ValidationError:
        return Decision(outcome="wrong_shape", detail="the client's answer was malformed")
    except ValueError as exc:  # accepted without content, or content off the schema
        return Decision(outcome="wrong_shape", detail=str(exc)[:200])
    except MCPError as exc:
        log.info("confirmation dialog failed: %s", exc)
        return Decision(outcome="failed", detail=str(exc)[:200])
    return decision_of(answer)


def decision_of(answer: Any) -> Decision:
    """The decision an elicitation outcome (or a resolver's own ``Decision``) stands for."""
    if isinstance(answer, DeclinedElicitation):
        return Decision(outcome="decline")
    if isinstance(answer, CancelledElicitation):
        return Decision(outcome="cancel")
    if isinstance(answer, AcceptedElicitation):
        data = answer.data
        if isinstance(data, Decision):
            return data
        if isinstance(data, ConfirmFlight):
            return Decision(outcome="yes" if data.fly is True else "no")
    return Decision(outcome="wrong_shape", detail=f"unexpected answer {type(answer).__name__}")


_WHY: dict[str, str] = {
    "no": "answered no in the confirmation dialog",
    "decline": "declined the confirmation dialog",
    "cancel": "dismissed the confirmation dialog (cancel)",
    "timeout": "did not answer the confirmation dialog in time",
    "wrong_shape": "sent an answer the confirmation dialog does not accept (expected fly: true "
    "or false)",
    "failed": "could not be asked: the confirmation dialog failed in the client",
}


def refusal(decision: Decision, plan_id: str) -> VehicleError:
    """The refusal for any outcome other than yes."""
    why = _WHY.get(decision.outcome, decision.outcome)
    detail = f" ({decision.detail})" if decision.detail else ""
    return VehicleError(
        f"the person did not confirm the flight of plan {plan_id}: they {why}{detail}; the "
        "flight was not started and nothing moved",
        fix="ask the person in the chat whether and why they want this flight; call "
        "execute_on_drone again only when they agree (the dialog is shown again)",
        code=f"not_confirmed_{decision.outcome}",
    )


def wrong_shape(plan_id: str | None) -> VehicleError:
    """The refusal when a 2026-07-28 client's answer fails the form's schema (SDK-validated)."""
    return refusal(
        Decision(outcome="wrong_shape", detail="the content does not match the form"),
        plan_id or "?",
    )
