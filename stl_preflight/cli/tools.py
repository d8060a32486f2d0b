"""``decompose``, ``check``, ``plan``: the tools run in-process, printed for a person.

The exit status is the answer (``cli/codes.py``): ``check`` exits with its verdict,
``plan`` with whether a verified plan was stored, so a script can branch on it without
reading the output. ``--json`` prints the whole result instead of the tables.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from pydantic import BaseModel

from stl_preflight.cli.codes import EXIT_OK, PLAN_EXIT, VERDICT_EXIT
from stl_preflight.clients.tables import render_result
from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError, SpecError
from stl_preflight.jsonsafe import rounded


def read_spec(path: Path) -> str:
    """The spec file's text (``-``: standard input)."""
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


def _result(args: argparse.Namespace, settings: Settings) -> tuple[BaseModel, int]:
    spec = read_spec(args.spec)
    if args.command == "decompose":
        from stl_preflight.tools.decompose import decompose_stl

        try:
            return decompose_stl(spec, args.level, args.mission, settings=settings), EXIT_OK
        except SpecError as exc:
            if args.mission is None and exc.code == "unknown_name":
                exc.fix = (exc.fix or "") + "; or pass --mission M so map region names resolve"
            raise
    from stl_preflight.store import Store

    store = Store(settings.db_path)
    if args.command == "check":
        from stl_preflight.tools.feasibility import check_feasibility

        report = check_feasibility(spec, args.mission, args.level, settings=settings, store=store)
        return report, VERDICT_EXIT[report.verdict]
    from stl_preflight.tools.planning import plan_mission

    plan = plan_mission(
        spec,
        args.mission,
        args.level,
        args.objective,
        args.time_limit,
        settings=settings,
        store=store,
    )
    return plan, PLAN_EXIT[plan.status]


def run_tool(args: argparse.Namespace, settings: Settings) -> int:
    """Run ``args.command`` on ``args.spec``, print the result, return its exit status."""
    result, code = _result(args, settings)
    if args.json:
        print(json.dumps(rounded(result.model_dump(mode="json")), indent=2, ensure_ascii=False))
    else:
        print(render_result(result, waypoints=getattr(args, "waypoints", False)))
        plan_id = getattr(result, "plan_id", None) or getattr(result, "witness_plan_id", None)
        if plan_id:
            where = "" if args.data_dir is None else f" --data-dir {args.data_dir}"
            print(f"fly it on the simulator: stl-preflight fly {plan_id}{where}")
    return code
