"""The ``stl-preflight`` command (also ``python -m stl_preflight``).

    stl-preflight serve [--transport stdio|http] [--host 127.0.0.1] [--port 8000]
                        [--data-dir D] [--missions-dir DIR] [--allow-real-vehicle] [--read-only]
                        [--allow-remote]   (HTTP off loopback; needs STL_PREFLIGHT_HTTP_TOKEN)
    stl-preflight demo [--out DIR]
    stl-preflight agent "COMMAND" --mission M [--model NAME] [--max-turns N] [--no-fly]
    stl-preflight decompose|check|plan SPEC.json --mission M [--level L] [--json]
    stl-preflight missions [--schema]
    stl-preflight --version

Errors are one line on stderr and exit status 2. In ``serve --transport stdio`` mode
stdout belongs to the MCP protocol: everything else is logged to stderr.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from pydantic import BaseModel

from stl_preflight import __version__
from stl_preflight.config import Settings, default_data_dir
from stl_preflight.errors import PreflightError

EXIT_ERROR = 2


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="stl-preflight",
        description="Check LLM-written STL drone missions before they are planned and flown (an MCP server).",
    )
    p.add_argument("--version", action="version", version=f"stl-preflight {__version__}")
    p.add_argument("--schema", action="store_true", help="print the mission JSON schema and exit")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    def data_dir(q: argparse.ArgumentParser) -> None:
        q.add_argument(
            "--data-dir",
            type=Path,
            default=None,
            help=f"where plans, reports, flights and pictures are kept (default: {default_data_dir()}; "
            "env STL_PREFLIGHT_DATA_DIR)",
        )

    def missions_dir(q: argparse.ArgumentParser) -> None:
        q.add_argument(
            "--missions-dir",
            type=Path,
            action="append",
            default=None,
            metavar="DIR",
            help="a folder mission files may be read from (repeatable; default: the working "
            "directory, none if it is /; env STL_PREFLIGHT_MISSIONS_DIR); bundled missions always",
        )

    serve = sub.add_parser(
        "serve", help="run the MCP server (stdio for Claude Desktop, or streamable HTTP)"
    )
    serve.add_argument("--transport", choices=("stdio", "http"), default="stdio")
    serve.add_argument("--host", default="127.0.0.1", help="HTTP bind address (default 127.0.0.1)")
    serve.add_argument("--port", type=int, default=8000, help="HTTP port (default 8000)")
    data_dir(serve)
    missions_dir(serve)
    serve.add_argument(
        "--allow-real-vehicle",
        action="store_true",
        help="allow execute_on_drone to fly non-simulated vehicles (off by default)",
    )
    serve.add_argument(
        "--sim-time-scale",
        type=float,
        default=None,
        help="built-in simulator: simulated seconds per wall-clock second (default 10; <= 0: as fast as possible)",
    )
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
    serve.add_argument("--log-level", default="INFO", choices=("DEBUG", "INFO", "WARNING", "ERROR"))

    demo = sub.add_parser("demo", help="run the end-to-end demo through a real MCP client session")
    demo.add_argument(
        "--out", type=Path, default=Path("demo-output"), help="folder for the pictures"
    )

    agent = sub.add_parser(
        "agent",
        help="an LLM (Anthropic API) runs the loop on a command: translate, check, plan, fly on sim",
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
    data_dir(agent)

    for name, what in (
        ("decompose", "decompose a spec into subformulas with IDs"),
        ("check", "check a spec's feasibility (reachability)"),
        ("plan", "plan a verified trajectory for a spec"),
    ):
        q = sub.add_parser(name, help=what)
        q.add_argument(
            "spec",
            type=Path,
            help="spec JSON file ({stl_formula, atomic_predicates, time_unit}); - for stdin",
        )
        q.add_argument(
            "--mission", "-m", required=True, help="bundled mission name or mission file"
        )
        q.add_argument("--level", type=int, default=1, choices=(0, 1, 2))
        q.add_argument("--json", action="store_true", help="print the result as JSON")
        data_dir(q)
        missions_dir(q)

    missions = sub.add_parser("missions", help="list the bundled missions")
    missions.add_argument(
        "--schema", action="store_true", help="print the mission JSON schema instead"
    )
    return p


def _settings(args: argparse.Namespace) -> Settings:
    settings = (
        Settings() if getattr(args, "data_dir", None) is None else Settings(data_dir=args.data_dir)
    )
    if getattr(args, "allow_real_vehicle", False):
        settings = settings.replace(allow_real_vehicle=True)
    if getattr(args, "sim_time_scale", None) is not None:
        settings = settings.replace(sim_time_scale=args.sim_time_scale)
    if getattr(args, "missions_dir", None):
        folders = tuple(Path(d).expanduser().resolve() for d in args.missions_dir)
        settings = settings.replace(missions_dirs=folders)
        # Readers that build their own Settings (the prompts' mission argument) see the same
        # folders through the environment variable that Settings reads.
        os.environ["STL_PREFLIGHT_MISSIONS_DIR"] = os.pathsep.join(str(f) for f in folders)
    return settings


def _read_spec(path: Path) -> str:
    if str(path) == "-":
        return sys.stdin.read()
    try:
        return path.read_text(encoding="utf-8")
    except OSError as exc:
        raise PreflightError(
            f"cannot read spec file {str(path)!r}: {exc.strerror or exc}",
            fix="give the path of a JSON file with stl_formula and atomic_predicates",
            code="spec_file",
        ) from exc


def one_line(exc: BaseException) -> str:
    """An error as one line: the message and its fix, without the source/caret picture."""
    lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip() and not ln.startswith("  ")]
    return " — ".join(lines) or type(exc).__name__


def _print_result(result: BaseModel, as_json: bool) -> None:
    if as_json:
        print(result.model_dump_json(indent=2))
        return
    from stl_preflight.server.tables import render_result

    print(render_result(result))


def _run_tool(args: argparse.Namespace) -> BaseModel:
    spec = _read_spec(args.spec)
    settings = _settings(args)
    if args.command == "decompose":
        from stl_preflight.tools.decompose import decompose_stl

        return decompose_stl(spec, args.level, args.mission, settings=settings)
    from stl_preflight.tools.common import open_store

    store = open_store(settings)
    if args.command == "check":
        from stl_preflight.tools.feasibility import check_feasibility

        result: BaseModel = check_feasibility(
            spec, args.mission, args.level, settings=settings, store=store
        )
        return result
    from stl_preflight.tools.planning import plan_mission

    result = plan_mission(spec, args.mission, args.level, settings=settings, store=store)
    return result


def _missions(args: argparse.Namespace) -> None:
    if args.schema:
        from stl_preflight.mission.loader import mission_schema

        print(json.dumps(mission_schema(), indent=2))
        return
    from stl_preflight.tools.missions import list_missions

    for m in list_missions().missions:
        regions = "; ".join(f"{role}: {', '.join(names)}" for role, names in m.regions.items())
        print(f"{m.name}: {m.description}")
        print(
            f"    {m.vehicle}, {m.horizon_steps} steps of {m.time_step_s:g} s; {regions}; "
            f"examples: {', '.join(m.examples) or 'none'}"
        )


def _serve(args: argparse.Namespace) -> None:
    logging.basicConfig(
        level=args.log_level,
        stream=sys.stderr,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
    from stl_preflight.server.transport import serve

    serve(
        _settings(args),
        transport=args.transport,
        host=args.host,
        port=args.port,
        read_only=args.read_only,
        allow_remote=args.allow_remote,
    )


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.schema and args.command is None:
            args.command = "missions"
        if args.command is None:
            _parser().print_help(sys.stderr)
            return EXIT_ERROR
        if args.command == "serve":
            _serve(args)
        elif args.command == "demo":
            from stl_preflight.server.demo import run_demo

            return run_demo(args.out)
        elif args.command == "agent":
            from stl_preflight.agent.loop import main as agent_main

            return agent_main(
                args.text,
                args.mission,
                model=args.model,
                max_turns=args.max_turns,
                fly=not args.no_fly,
                data_dir=args.data_dir,
            )
        elif args.command == "missions":
            _missions(args)
        else:
            _print_result(_run_tool(args), args.json)
    except PreflightError as exc:
        print(f"stl-preflight: error: {one_line(exc)}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
