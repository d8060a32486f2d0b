"""``main()``: parse, configure, dispatch; errors as one line on stderr and a distinct status.

    stl-preflight serve [--transport stdio|http] [--host H] [--port P] [--data-dir D]
                        [--missions-dir DIR] [--allow-real-vehicle] [--read-only] [--allow-remote]
    stl-preflight demo [--out DIR] [--keep]
    stl-preflight agent "COMMAND" --mission M [--model NAME] [--max-turns N] [--no-fly]
    stl-preflight decompose SPEC.json [--mission M] [--level L] [--json]
    stl-preflight check|plan SPEC.json --mission M [--level L] [--json]
    stl-preflight fly PLAN_ID [--backend sim|crazyflie|mavlink] [--uri U] [--yes]
    stl-preflight missions [--schema]
    stl-preflight --version

Exit statuses: ``cli/codes.py`` (also in ``--help``). In ``serve --transport stdio`` mode
stdout belongs to the MCP protocol: everything else is logged to stderr.

Quiet by default: ``--log-level`` sets the level of stl-preflight's own loggers; other
libraries' loggers (JAX's backend probe "Unable to initialize backend 'tpu'", solver
chatter) stay at WARNING unless the level is DEBUG.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from stl_preflight.cli.codes import EXIT_BROKEN_PIPE, EXIT_ERROR, EXIT_OK
from stl_preflight.cli.parser import build_parser
from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError

__all__ = ["configure_logging", "main", "one_line", "settings_from"]


def configure_logging(level: str) -> None:
    """stl-preflight's loggers at ``level`` on stderr; every other library at WARNING (DEBUG: all)."""
    logging.basicConfig(
        level=logging.DEBUG if level == "DEBUG" else logging.WARNING,
        stream=sys.stderr,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
        force=True,
    )
    logging.getLogger("stl_preflight").setLevel(level)


def settings_from(args: argparse.Namespace) -> Settings:
    """The ``Settings`` the flags ask for (data folder, real vehicles, sim pace, mission folders)."""
    settings = (
        Settings() if getattr(args, "data_dir", None) is None else Settings(data_dir=args.data_dir)
    )
    if getattr(args, "allow_real_vehicle", False):
        settings = settings.replace(allow_real_vehicle=True)
    if getattr(args, "no_apps", False):
        settings = settings.replace(map_view=False)
    if getattr(args, "sim_time_scale", None) is not None:
        settings = settings.replace(sim_time_scale=args.sim_time_scale)
    if getattr(args, "missions_dir", None):
        folders = tuple(Path(d).expanduser().resolve() for d in args.missions_dir)
        settings = settings.replace(missions_dirs=folders)
        # Readers that build their own Settings (the prompts' mission argument) see the same
        # folders through the environment variable that Settings reads.
        os.environ["STL_PREFLIGHT_MISSIONS_DIR"] = os.pathsep.join(str(f) for f in folders)
    return settings


def one_line(exc: BaseException) -> str:
    """An error as one line: the message and its fix, without the source/caret picture."""
    lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip() and not ln.startswith("  ")]
    return " — ".join(lines) or type(exc).__name__


def _missions(args: argparse.Namespace) -> int:
    if args.schema:
        from stl_preflight.mission.loader import mission_schema

        print(json.dumps(mission_schema(), indent=2))
        return EXIT_OK
    from stl_preflight.tools.missions import list_missions

    for m in list_missions().missions:
        regions = "; ".join(f"{role}: {', '.join(names)}" for role, names in m.regions.items())
        print(f"{m.name}: {m.description}")
        print(
            f"    {m.vehicle}, {m.horizon_steps} steps of {m.time_step_s:g} s; {regions}; "
            f"examples: {', '.join(m.examples) or 'none'}"
        )
    return EXIT_OK


def _serve(args: argparse.Namespace) -> int:
    from stl_preflight.server.transport import serve

    serve(
        settings_from(args),
        transport=args.transport,
        host=args.host,
        port=args.port,
        read_only=args.read_only,
        allow_remote=args.allow_remote,
    )
    return EXIT_OK


def _dispatch(args: argparse.Namespace) -> int:
    if args.command == "serve":
        return _serve(args)
    if args.command == "demo":
        from stl_preflight.clients.demo import run_demo

        return run_demo(args.out, keep=args.keep)
    if args.command == "agent":
        from stl_preflight.clients.agent import main as agent_main

        return agent_main(
            args.text,
            args.mission,
            model=args.model,
            max_turns=args.max_turns,
            fly=not args.no_fly,
            data_dir=args.data_dir,
        )
    if args.command == "missions":
        return _missions(args)
    if args.command == "view":
        from stl_preflight.apps.local import serve_view
        from stl_preflight.store import Store

        serve_view(
            Store(settings_from(args).db_path),
            args.ref,
            port=args.port,
            open_browser=not args.no_open,
        )
        return EXIT_OK
    if args.command == "fly":
        from stl_preflight.cli.fly import fly

        return fly(args, settings_from(args))
    from stl_preflight.cli.tools import run_tool

    return run_tool(args, settings_from(args))


def _stdout_gone() -> int:
    """The reader of stdout left (``| head``): no traceback, and none at exit either.

    Python flushes stdout once more at exit, which would raise again; pointing the
    descriptor at /dev/null (the recipe of the ``signal`` module's documentation) stops it.
    """
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    return EXIT_BROKEN_PIPE


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.schema and args.command is None:
        args.command = "missions"
    if args.command is None:
        parser.print_help(sys.stderr)
        return EXIT_ERROR
    configure_logging(getattr(args, "log_level", "WARNING"))
    try:
        code = _dispatch(args)
        sys.stdout.flush()  # a closed pipe shows here, inside the handler, not at exit
        return code
    except BrokenPipeError:
        return _stdout_gone()
    except PreflightError as exc:
        print(f"stl-preflight: error: {one_line(exc)}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
