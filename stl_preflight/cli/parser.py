"""The argument parser of ``stl-preflight``: every subcommand and option, with its help."""

from __future__ import annotations

import argparse
from pathlib import Path

from stl_preflight import __version__
from stl_preflight.cli.codes import EPILOG
from stl_preflight.config import default_data_dir

LEVEL_HELP = (
    "decomposition level: 0 exact rules only (G(a&b) -> G a & G b), 1 also splits "
    "until (a U b -> G a & F b, conservative), 2 also splits eventually-of-a-conjunction "
    "(F(a&b) -> G a & F b, conservative); default 1"
)
LOG_HELP = (
    "messages of stl-preflight on stderr at this level and above (default: %(default)s); "
    "DEBUG also shows the solvers' and JAX's own logs (HiGHS banner, backend probes)"
)
LOG_LEVELS = ("DEBUG", "INFO", "WARNING", "ERROR")


class _Formatter(argparse.RawDescriptionHelpFormatter):
    """Keeps the epilog's layout (the exit-status table) and wraps option help."""


def _switch(text: str) -> bool:
    """``true``/``false`` (any case) as given by a client's on/off setting, else refused."""
    value = text.strip().lower()
    if value not in ("true", "false"):
        raise argparse.ArgumentTypeError(f"expected true or false, got {text!r}")
    return value == "true"


def _data_dir(q: argparse.ArgumentParser) -> None:
    q.add_argument(
        "--data-dir",
        type=Path,
        default=None,
        help=f"where plans, reports, flights and pictures are kept (default: {default_data_dir()}; "
        "env STL_PREFLIGHT_DATA_DIR)",
    )


def _missions_dir(q: argparse.ArgumentParser) -> None:
    q.add_argument(
        "--missions-dir",
        type=Path,
        action="append",
        default=None,
        metavar="DIR",
        help="a folder mission files may be read from (repeatable; default: the working "
        "directory, none if it is /; env STL_PREFLIGHT_MISSIONS_DIR); bundled missions always",
    )


def _log_level(q: argparse.ArgumentParser, default: str = "WARNING") -> None:
    q.add_argument("--log-level", default=default, choices=LOG_LEVELS, help=LOG_HELP)


def _sim_time_scale(q: argparse.ArgumentParser) -> None:
    q.add_argument(
        "--sim-time-scale",
        type=float,
        default=None,
        help="built-in simulator: simulated seconds per wall-clock second (default 10; "
        "<= 0: as fast as possible)",
    )


def _serve(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    serve = sub.add_parser(
        "serve",
        help="run the MCP server (stdio for Claude Desktop, or streamable HTTP)",
        description="Run the MCP server. With stdio, stdout carries the MCP protocol and "
        "every log line goes to stderr.",
        formatter_class=_Formatter,
    )
    serve.add_argument(
        "--transport",
        choices=("stdio", "http"),
        default="stdio",
        help="stdio: the client starts this command and talks over stdin/stdout (Claude "
        "Desktop, Claude Code); http: streamable HTTP on --host:--port, path /mcp "
        "(default: %(default)s)",
    )
    serve.add_argument("--host", default="127.0.0.1", help="HTTP bind address (default 127.0.0.1)")
    serve.add_argument("--port", type=int, default=8000, help="HTTP port (default 8000)")
    _data_dir(serve)
    _missions_dir(serve)
    serve.add_argument(
        "--allow-real-vehicle",
        nargs="?",
        const=True,
        default=False,
        type=_switch,
        metavar="true|false",
        help="allow execute_on_drone to fly non-simulated vehicles (off by default); each "
        "such flight also needs the person's one-time approval code. "
        "--allow-real-vehicle=false is off too (what a client's on/off setting passes)",
    )
    _sim_time_scale(serve)
    serve.add_argument(
        "--read-only",
        action="store_true",
        help="check and plan only: no flight tools are listed (execute_on_drone, flight_status, "
        "abort_flight)",
    )
    serve.add_argument(
        "--allow-remote",
        action="store_true",
        help="allow --host to be a non-loopback address (HTTP); requires a bearer token in "
        "STL_PREFLIGHT_HTTP_TOKEN, which every request must send",
    )
    serve.add_argument(
        "--no-apps",
        action="store_true",
        help="no MCP Apps map view (no ui:// resource, no _meta.ui on the tools); hosts get "
        "the PNG pictures only, as hosts without Apps support always do",
    )
    _log_level(serve, default="INFO")


def _view(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    view = sub.add_parser(
        "view",
        help="show a report, plan or flight on the interactive map (a local page)",
        description="Serve the map view (the MCP App's page) on a loopback port for one "
        "record and open it in the browser; Ctrl-C stops it.",
        formatter_class=_Formatter,
    )
    view.add_argument(
        "ref",
        metavar="ID",
        help="a report_id (r-...), plan_id (p-...) or flight_id (f-...), or a bundled mission",
    )
    _data_dir(view)
    view.add_argument("--port", type=int, default=0, help="loopback port (default: a free one)")
    view.add_argument("--no-open", action="store_true", help="print the URL, open no browser")
    _log_level(view)


def _demo(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    demo = sub.add_parser(
        "demo",
        help="run the end-to-end demo through a real MCP client session",
        description="Start the server as a child process, connect an MCP client over stdio "
        "and play the loop on every bundled mission: an infeasible translation, its IDs "
        "and reasons, the feedback prompt, the edited command, a verified plan and a "
        "simulated flight. No network, no API key.",
        formatter_class=_Formatter,
    )
    demo.add_argument(
        "--out",
        type=Path,
        default=Path("demo-output"),
        help="folder for the pictures, rendered prompts and the server log (default: "
        "./%(default)s)",
    )
    demo.add_argument(
        "--keep",
        action="store_true",
        help="keep the server's data folder as OUT/data (default: a temporary folder, "
        "removed at the end), so the printed plan, report and flight IDs can be opened "
        "afterwards (fly PLAN_ID --data-dir OUT/data)",
    )


def _agent(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    agent = sub.add_parser(
        "agent",
        help="an LLM (Anthropic API) runs the loop on a command: translate, check, plan, fly on sim",
        description="Needs ANTHROPIC_API_KEY (and the 'agent' extra). The model flies only "
        "on the built-in simulator.",
        formatter_class=_Formatter,
    )
    agent.add_argument("text", metavar="COMMAND", help="the mission command, in natural language")
    agent.add_argument(
        "--mission", "-m", required=True, help="bundled mission name or mission file"
    )
    agent.add_argument(
        "--model", default=None, help="model name (default: env STL_PREFLIGHT_MODEL, else a Sonnet)"
    )
    agent.add_argument(
        "--max-turns", type=int, default=12, help="most model calls before it stops (default 12)"
    )
    agent.add_argument(
        "--no-fly", action="store_true", help="plan only: never call execute_on_drone"
    )
    _data_dir(agent)


def _tool(
    sub: argparse._SubParsersAction[argparse.ArgumentParser],
    name: str,
    what: str,
    description: str,
    *,
    mission_required: bool,
) -> argparse.ArgumentParser:
    q = sub.add_parser(
        name, help=what, description=description, epilog=EPILOG, formatter_class=_Formatter
    )
    q.add_argument(
        "spec",
        type=Path,
        help="spec JSON file ({stl_formula, atomic_predicates, time_unit}); - for stdin",
    )
    q.add_argument(
        "--mission",
        "-m",
        required=mission_required,
        help="bundled mission name or mission file"
        + ("" if mission_required else " (optional: resolves region names and lints the spec)"),
    )
    q.add_argument("--level", type=int, default=1, choices=(0, 1, 2), help=LEVEL_HELP)
    q.add_argument("--json", action="store_true", help="print the whole result as JSON")
    _data_dir(q)
    _missions_dir(q)
    _log_level(q)
    return q


def _fly(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    fly = sub.add_parser(
        "fly",
        help="fly a stored, verified plan (the simulator by default), after a confirmation",
        description="Fly PLAN_ID through the same gates as execute_on_drone (a verified "
        "plan, geofence, speeds, the continuous path re-checked), then ask on the terminal. "
        "Nothing moves unless the answer is yes (or --yes). Other backends than sim need "
        "--allow-real-vehicle and the one-time approval code the gate prints on stderr. "
        "After landing, the flown trajectory is checked against the spec.",
        epilog=EPILOG,
        formatter_class=_Formatter,
    )
    fly.add_argument("plan_id", metavar="PLAN_ID", help="a plan ID from plan or check (p-…)")
    fly.add_argument(
        "--backend",
        choices=("sim", "crazyflie", "mavlink"),
        default="sim",
        help="sim: the built-in simulator (default); crazyflie (cflib) or mavlink (PX4, "
        "ArduPilot) need --uri",
    )
    fly.add_argument(
        "--uri",
        default=None,
        help="vehicle link, e.g. radio://0/80/2M/E7E7E7E7E7, udpin:0.0.0.0:14540",
    )
    fly.add_argument(
        "--yes",
        "-y",
        action="store_true",
        help="answer the confirmation question with yes (the approval code of a real "
        "vehicle is still asked for)",
    )
    fly.add_argument(
        "--allow-real-vehicle",
        action="store_true",
        help="allow a link that does not prove it is a simulator (off by default)",
    )
    fly.add_argument(
        "--approval", default=None, metavar="CODE", help="the one-time approval code, if known"
    )
    fly.add_argument("--json", action="store_true", help="print the flight report as JSON")
    _sim_time_scale(fly)
    _data_dir(fly)
    _log_level(fly)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="stl-preflight",
        description="Check LLM-written STL drone missions before they are planned and flown "
        "(an MCP server, and this command line for scripts and people).",
        epilog=EPILOG,
        formatter_class=_Formatter,
    )
    p.add_argument("--version", action="version", version=f"stl-preflight {__version__}")
    p.add_argument("--schema", action="store_true", help="print the mission JSON schema and exit")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    _serve(sub)
    _view(sub)
    _demo(sub)
    _agent(sub)
    _tool(
        sub,
        "decompose",
        "decompose a spec into subformulas with IDs (no mission needed)",
        "Print the subformulas of SPEC with their stable IDs, the rule that made each and "
        "whether it is exact; with --mission, region names are resolved and the spec is linted.",
        mission_required=False,
    )
    _tool(
        sub,
        "check",
        "check a spec's feasibility (reachability): verdict, IDs, reasons, lint",
        "Print the verdict table (ID, verdict, conclusive?, margin, reason), the lint "
        "findings with their fixes and the overall verdict; the exit status is the verdict.",
        mission_required=True,
    )
    plan = _tool(
        sub,
        "plan",
        "plan a verified trajectory for a spec: a summary (waypoints with --waypoints)",
        "Plan a trajectory with the MILP, re-check it on the continuous path against the "
        "original spec and store it; print the plan ID, status, robustness, solver and timing.",
        mission_required=True,
    )
    plan.add_argument(
        "--objective",
        choices=("min_effort", "max_robustness", "earliest"),
        default="min_effort",
        help="least control effort (default), the largest robustness margin, or the "
        "earliest completion",
    )
    plan.add_argument(
        "--time-limit",
        type=float,
        default=30.0,
        metavar="S",
        help="solver time limit in seconds (default: %(default)s)",
    )
    plan.add_argument(
        "--waypoints", action="store_true", help="also print the timed waypoints as a table"
    )
    _fly(sub)
    missions = sub.add_parser("missions", help="list the bundled missions")
    missions.add_argument(
        "--schema", action="store_true", help="print the mission JSON schema instead"
    )
    return p
