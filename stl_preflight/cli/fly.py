"""``stl-preflight fly PLAN_ID``: the flight tool's gates, asked on a terminal.

The same path as ``execute_on_drone`` over MCP, in the same order (``tools/execute.py``):
the offline gates (a stored, verified plan; geofence; speeds; the continuous path
re-checked against the stored spec) run first and nothing moves if one refuses; then the
person is asked on the terminal, with the gates' summary. Only "y"/"yes" flies; an empty
answer, anything else, or no terminal input at all (end of file) refuses, with status 2.
``--yes`` answers for the person (scripts on the simulator).

Real vehicles: as on the server, a link that does not prove it is a simulator is refused
unless ``--allow-real-vehicle``; with it, every non-``sim`` backend needs the one-time
approval code (``vehicle/approval.py``), which the gate prints on stderr and writes to the
data folder; it is typed here (or passed with ``--approval``). ``--yes`` never answers it.

The command waits for the landing and then prints the post-flight check; Ctrl-C while
flying calls ``abort_flight`` (land now) before it exits.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from stl_preflight.cli.codes import EXIT_ERROR, EXIT_FAILED, EXIT_OK
from stl_preflight.clients.tables import flight_summary
from stl_preflight.config import Settings
from stl_preflight.errors import VehicleError
from stl_preflight.jsonsafe import rounded
from stl_preflight.store import Store

POLL_S = 0.5


def _ask(question: str) -> str:
    """One line from the person (stdin); empty at end of file."""
    print(question, end="", file=sys.stderr, flush=True)
    try:
        return input().strip()
    except EOFError:
        print(file=sys.stderr)
        return ""


def fly(args: argparse.Namespace, settings: Settings) -> int:
    """Gate, confirm, fly, wait, report; the exit status of ``cli/codes.py``."""
    from stl_preflight.tools.execute import (
        abort_flight,
        check_flight_gates,
        execute_on_drone,
        flight_status,
    )
    from stl_preflight.vehicle.models import FlightReport

    store = Store(settings.db_path)
    proposal = check_flight_gates(
        args.plan_id, args.backend, args.uri, settings=settings, store=store
    )
    print(proposal.summary, file=sys.stderr)
    for passed in proposal.checks_passed:
        print(f"  passed: {passed}", file=sys.stderr)
    if not args.yes:
        answer = _ask(f"Fly plan {args.plan_id} on {args.backend}? [y/N] ")
        if answer.lower() not in ("y", "yes"):
            print(
                "stl-preflight: not flown: the flight was not confirmed; nothing was sent to "
                "the vehicle (answer y, or pass --yes)",
                file=sys.stderr,
            )
            return EXIT_ERROR
    approval = args.approval

    def start(code: str | None) -> FlightReport:
        return execute_on_drone(
            args.plan_id, args.backend, args.uri, True, wait=False, approval=code,
            settings=settings, store=store, proposal=proposal,
        )  # fmt: skip

    try:
        report = start(approval)
    except VehicleError as exc:
        if exc.code != "approval_required":
            raise
        code = _ask("approval code (printed above, and in the data folder's approvals/): ")
        if not code:
            print("stl-preflight: not flown: no approval code was typed; nothing moved",
                  file=sys.stderr)  # fmt: skip
            return EXIT_ERROR
        report = start(code)
    flight_id = report.flight_id
    shown = ""
    try:
        while report.status == "in_progress":
            time.sleep(POLL_S)
            report = flight_status(flight_id, settings=settings, store=store)
            line = f"  flying {flight_id}: {report.progress:4.0%}"
            if line != shown and sys.stderr.isatty():  # a progress line for a person only
                print(f"\r{line}", end="", file=sys.stderr, flush=True)
                shown = line
        if shown:
            print(file=sys.stderr)
    except KeyboardInterrupt:
        print(f"\nstl-preflight: Ctrl-C: aborting flight {flight_id} (landing)", file=sys.stderr)
        report = abort_flight(flight_id, settings=settings, store=store)
        print(flight_summary(report.model_dump(mode="json")))
        return EXIT_FAILED
    if args.json:
        print(json.dumps(rounded(report.model_dump(mode="json")), indent=2, ensure_ascii=False))
    else:
        print(flight_summary(report.model_dump(mode="json")))
    return EXIT_OK if report.status == "completed" and report.satisfied else EXIT_FAILED
