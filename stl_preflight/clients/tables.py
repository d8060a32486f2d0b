"""Plain-text renderings of tool results for a terminal (the CLI and the demo).

No colours and no wrapping; numbers are rounded to what the grid and the solver justify
(``num``); lint findings keep their whole text and fix.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

from pydantic import BaseModel


def table(headers: Sequence[str], rows: Sequence[Sequence[Any]], *, max_width: int = 70) -> str:
    """A left-aligned text table; cells longer than ``max_width`` are cut with an ellipsis."""

    def cell(value: Any) -> str:
        text = "" if value is None else (f"{value:g}" if isinstance(value, float) else str(value))
        text = " ".join(text.split())
        return text if len(text) <= max_width else text[: max_width - 1] + "…"

    body = [[cell(v) for v in row] for row in rows]
    widths = [len(h) for h in headers]
    for row in body:
        for i, text in enumerate(row):
            widths[i] = max(widths[i], len(text))
    line = "  ".join("-" * w for w in widths)
    out = ["  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)).rstrip(), line]
    out += [
        "  ".join(t.ljust(w) for t, w in zip(row, widths, strict=True)).rstrip() for row in body
    ]
    return "\n".join(out)


def decomposition_table(result: Mapping[str, Any]) -> str:
    """The pieces of a ``DecomposeResult`` (as a dict): ID, rule, exact, text."""
    rows = [
        (s["id"], s["rule"], "exact" if s["exact"] else "conservative", s["text"])
        for s in result.get("subformulas", ())
    ]
    return table(("ID", "rule", "exact?", "subformula"), rows, max_width=90)


def num(value: Any, places: int = 3) -> str:
    """A number as a person reads it: at most ``places`` decimals, no float noise.

    ``0.04999999999999982`` → ``0.05``; infinities as ``inf``/``-inf`` (robustness of a
    vacuous ``G`` or an unreachable ``F``); ``None`` → ``-``.
    """
    if value is None:
        return "-"
    if isinstance(value, str):
        return value  # the JSON tokens "Infinity", "-Infinity", "NaN"
    if isinstance(value, bool) or not isinstance(value, int | float):
        return str(value)
    if not math.isfinite(value):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    return f"{round(float(value), places):g}"


def lint_lines(diagnostics: Sequence[Mapping[str, Any]], *, skip_info: bool = False) -> list[str]:
    """Lint findings, one per line, each with its fix on the next line, never cut."""
    lines = []
    for d in diagnostics:
        if skip_info and d.get("severity") == "info":
            continue
        names = f" [{', '.join(d['names'])}]" if d.get("names") else ""
        lines.append(f"  {d.get('severity')} {d.get('code')}{names}: {d.get('message')}")
        if d.get("fix"):
            lines.append(f"      fix: {d['fix']}")
    return lines


def diagnostics_table(diagnostics: Sequence[Mapping[str, Any]]) -> str:
    """Lint findings (severity, code, message, fix) as lines; the fix is never cut."""
    return "\n".join(lint_lines(diagnostics))


def _decomposition(data: Mapping[str, Any]) -> str:
    parts = [
        f"original (level {data['level']}): {data['original']}",
        "",
        decomposition_table(data),
    ]
    if data.get("diagnostics"):
        parts += ["", "lint:", diagnostics_table(data["diagnostics"])]
    if data.get("notes"):
        parts += ["", *(f"note: {n}" for n in data["notes"])]
    return "\n".join(parts)


def _verdict_row(piece: Mapping[str, Any]) -> tuple[str, ...]:
    conclusive = "yes" if piece.get("conclusive") else "no"
    if piece.get("necessary_only"):
        conclusive = "no (necessary only)"
    return (
        str(piece.get("id")),
        str(piece.get("verdict")),
        conclusive,
        num(piece.get("margin"), 2),
        str(piece.get("sentence") or ""),
    )


def verdict_table(report: Mapping[str, Any]) -> str:
    """A feasibility report: the pieces' verdicts, parent re-checks, joint check, lint.

    Columns: ID, verdict, conclusive (an ``infeasible`` that speaks for the original spec,
    a ``feasible`` proven rather than necessary), margin (metres of slack at the start:
    negative means violated) and the reason sentence, uncut.
    """
    rows = [_verdict_row(p) for p in report.get("subformulas", ())]
    parts = [
        f"{report.get('mission')}, level {report.get('level')}: {report.get('original')}",
        "",
        table(("ID", "verdict", "conclusive", "margin", "reason"), rows, max_width=10_000),
    ]
    for parent in report.get("parent_checks") or ():
        parts.append(f"parent of {parent.get('id')}: {parent.get('sentence')}")
    joint = report.get("joint") or {}
    if joint.get("message"):
        parts.append(f"joint check: {joint['message']}")
    if report.get("lint"):
        parts += ["", "lint:", *lint_lines(report["lint"])]
    line = f"verdict: {report.get('verdict')}"
    for key, word in (
        ("infeasible_ids", "infeasible IDs"),
        ("marginal_ids", "marginal IDs"),
        ("inconclusive_ids", "inconclusive IDs"),
        ("conflict_ids", "conflicting IDs"),
    ):
        if report.get(key):
            line += f"; {word}: {', '.join(report[key])}"
    if report.get("witness_plan_id"):
        line += f"; witness plan {report['witness_plan_id']}"
    if report.get("report_id"):
        line += f"; report {report['report_id']}"
    parts += ["", line]
    if report.get("summary"):
        parts.append(str(report["summary"]))
    return "\n".join(parts)


def plan_summary(plan: Mapping[str, Any], *, waypoints: bool = False) -> str:
    """A plan result: ID, status, robustness, timing, solver; the waypoints on request."""
    solver = plan.get("solver") or {}
    gap = solver.get("gap")
    rows = [
        ("plan_id", plan.get("plan_id") or "- (nothing stored)"),
        ("status", plan.get("status")),
        ("robustness", f"{num(plan.get('robustness'))} (on the original spec; min margin "
                       f"{num(plan.get('min_margin'))})"),
        ("waypoints", f"{len(plan.get('waypoints') or ())} every {num(plan.get('time_step_s'))} s "
                      f"({plan.get('horizon_steps')} steps)"),
        ("completion step", num(plan.get("completion_step"))),
        ("objective", plan.get("objective")),
        ("solver", f"{solver.get('solver')} {solver.get('status')}, {num(solver.get('time_s'), 2)} s"
                   + ("" if gap is None else f", gap {num(100 * gap, 2)} %")
                   + f", {solver.get('binaries')} binaries / {solver.get('variables')} variables"),
    ]  # fmt: skip
    parts = [
        f"{plan.get('mission')}: {plan.get('message')}",
        "",
        table(("field", "value"), rows, max_width=10_000),
    ]
    for note in dict.fromkeys([*(plan.get("notes") or ()), *(solver.get("notes") or ())]):
        parts.append(f"note: {note}")
    if waypoints and plan.get("waypoints"):
        keys = [k for k in ("t_s", "x", "y", "z", "vx", "vy", "vz") if any(
            w.get(k) is not None for w in plan["waypoints"])]  # fmt: skip
        body = [[num(w.get(k)) for k in keys] for w in plan["waypoints"]]
        parts += ["", table(keys, body)]
    return "\n".join(parts)


def flight_summary(report: Mapping[str, Any]) -> str:
    """A flight report: status, the post-flight check of the flown trajectory, events."""
    tele = report.get("telemetry") or {}
    rows = [
        ("flight_id", report.get("flight_id")),
        ("status", report.get("status")),
        ("backend", f"{report.get('backend')} {report.get('uri') or ''}".strip()),
        ("telemetry", f"{tele.get('samples')} samples over {num(tele.get('duration_s'), 1)} s, max "
                      f"tracking error {num(tele.get('max_tracking_error_m'), 2)} m"),
        ("flown robustness", num(report.get("robustness"))),
        ("satisfied", report.get("satisfied")),
        ("violated_ids", ", ".join(report.get("violated_ids") or []) or "none"),
    ]  # fmt: skip
    return "\n".join(
        [str(report.get("message") or ""), "", table(("field", "value"), rows, max_width=10_000)]
    )


def render_result(result: BaseModel, *, waypoints: bool = False) -> str:
    """A readable rendering of a tool result: tables for known shapes, else indented JSON."""
    data = result.model_dump(mode="json")
    if "verdict" in data and "subformulas" in data:
        return verdict_table(data)
    if "subformulas" in data and "original" in data:
        return _decomposition(data)
    if "solver" in data and "waypoints" in data:
        return plan_summary(data, waypoints=waypoints)
    if "flight_id" in data and "telemetry" in data:
        return flight_summary(data)
    return json.dumps(data, indent=2, ensure_ascii=False)
