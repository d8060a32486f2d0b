"""The feedback prompts: ``explain_infeasibility(report)`` and ``repair_spec(spec, report)``.

Both turn a feasibility report (what ``check_feasibility`` returns, as the model, a dict,
or its JSON text) into a request to the LLM. ``explain_infeasibility`` asks for feedback
to the person — what cannot be done, why in terms of the map, what change to the command
would make it feasible; ``repair_spec`` asks for a corrected spec in the same format.

Every report field the prompts promise is rendered (``PROMISED_FIELDS``): the verdict and
summary, the infeasible, marginal and inconclusive IDs with each piece's text, sentence
and structured reasons (blocking regions with their shapes and active windows, earliest
feasible deadline in steps, seconds and clock time, empty or off-map targets, a violated
start), the re-checks of un-split parents, the joint check's conflicting IDs, the lint
diagnostics with their fixes, and the pieces that can be done. A report that lacks a
required field, or whose IDs do not match its pieces, is refused with a ``ReportError``
that names the field and the fix.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel

from stl_preflight.errors import MissionError, PreflightError
from stl_preflight.mission.model import Mission
from stl_preflight.prompts import render

__all__ = [
    "PROMISED_FIELDS",
    "REQUIRED_FIELDS",
    "ReportError",
    "explain_infeasibility_prompt",
    "feedback_fields",
    "repair_spec_prompt",
    "report_dict",
]

REQUIRED_FIELDS: tuple[str, ...] = (
    "verdict",
    "infeasible_ids",
    "mission",
    "original",
    "subformulas",
)
"""Report fields without which no feedback can be written."""

PROMISED_FIELDS: tuple[str, ...] = (
    "verdict",
    "summary",
    "mission",
    "original",
    "infeasible_ids",
    "marginal_ids",
    "inconclusive_ids",
    "subformulas[].id",
    "subformulas[].text",
    "subformulas[].verdict",
    "subformulas[].sentence",
    "subformulas[].reasons[].message",
    "subformulas[].reasons[].regions",
    "subformulas[].reasons[].earliest_step",
    "subformulas[].reasons[].never_within_steps",
    "parent_checks[].sentence",
    "joint.conflict_ids",
    "joint.message",
    "lint[].message",
    "lint[].fix",
    "report_id",
)
"""The report fields that appear in the rendered prompts (tested field by field)."""

PIECE_FIELDS: tuple[str, ...] = ("id", "text", "verdict")

_WINDOW_END = re.compile(r"window ends at step (\d+)")


class ReportError(PreflightError):
    """A feasibility report the feedback prompts cannot use."""


# --------------------------------------------------------------------------- input


def report_dict(report: BaseModel | Mapping[str, Any] | str) -> dict[str, Any]:
    """The report as a dict, checked for the fields the prompts need.

    ``report`` is a ``FeasibilityReport``, its dict, or its JSON text.
    """
    if isinstance(report, BaseModel):
        data: Any = report.model_dump(mode="json")
    elif isinstance(report, Mapping):
        data = dict(report)
    else:
        text = report.strip()
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ReportError(
                f"the report is not valid JSON ({exc.msg} at character {exc.pos})",
                fix="pass the check_feasibility result as JSON text, or its report_id (report://r-…)",
                code="bad_report",
            ) from exc
    if not isinstance(data, dict):
        raise ReportError(
            "the report must be a JSON object (the check_feasibility result)",
            fix="pass the check_feasibility result as JSON text, or its report_id",
            code="bad_report",
        )
    missing = [k for k in REQUIRED_FIELDS if k not in data]
    if missing:
        raise ReportError(
            f"the report lacks the field{'s' if len(missing) > 1 else ''} {', '.join(missing)}",
            fix="pass the whole check_feasibility result (structured content) or its report_id",
            code="bad_report",
        )
    if not isinstance(data["subformulas"], list):
        raise ReportError(
            "the report's subformulas must be a list of pieces",
            fix="pass the check_feasibility result unchanged",
            code="bad_report",
        )
    for i, piece in enumerate(data["subformulas"]):
        lacking = [k for k in PIECE_FIELDS if not isinstance(piece, Mapping) or k not in piece]
        if lacking:
            raise ReportError(
                f"subformulas[{i}] of the report lacks {', '.join(lacking)}",
                fix="pass the check_feasibility result unchanged (each piece has id, text, verdict)",
                code="bad_report",
            )
    known = {p["id"] for p in data["subformulas"]}
    for key in ("infeasible_ids", "marginal_ids", "inconclusive_ids"):
        unknown = [i for i in data.get(key) or () if i not in known]
        if unknown:
            raise ReportError(
                f"the report's {key} name {', '.join(unknown)}, which are not among its subformulas "
                f"({', '.join(sorted(known)) or 'none'})",
                fix="pass the check_feasibility result unchanged",
                code="bad_report",
            )
    return data


def _load(mission: str | Mapping[str, Any] | Mission | None, name: str) -> Mission | str:
    """The mission (explicit, else the report's name); its error text if it cannot be loaded."""
    from stl_preflight.mission.loader import load_mission

    try:
        return load_mission(mission if mission is not None else name)
    except MissionError as exc:
        return str(exc).splitlines()[0]


# --------------------------------------------------------------------------- text


def _num(v: float) -> str:
    return f"{v:g}"


def _clock(m: Mission, step: int) -> str | None:
    if m.clock_start is None:
        return None
    h, mm = m.clock_start.split(":")
    seconds = (int(h) * 60 + int(mm)) * 60 + step * m.time_step_s
    seconds = round(seconds) % (24 * 3600)
    hh, rest = divmod(seconds, 3600)
    mi, ss = divmod(rest, 60)
    return f"{hh:02d}:{mi:02d}" + (f":{ss:02d}" if ss else "")


def _when(m: Mission | str, step: int) -> str:
    """``step 61 (1830 s from the start, 09:00:30 on the mission clock)``."""
    if isinstance(m, str):
        return f"step {step}"
    parts = [f"{_num(step * m.time_step_s)} s from the start"]
    clock = _clock(m, step)
    if clock is not None:
        parts.append(f"{clock} on the mission clock")
    return f"step {step} ({', '.join(parts)})"


def _region_text(m: Mission | str, name: str) -> str:
    if isinstance(m, str):
        return name
    from stl_preflight.tools.missions import region_activity, region_shape

    region = next((r for r in m.regions if r.name == name), None)
    if region is None:
        return name
    text = f"{name} ({region.role}, {region_shape(region)}"
    if region.role == "obstacle":
        text += f", {region_activity(m, region)}"
    return text + ")"


def _reason_lines(reason: Mapping[str, Any], m: Mission | str) -> list[str]:
    kind = str(reason.get("kind", ""))
    message = str(reason.get("message", "")).strip()
    regions = [str(r) for r in reason.get("regions") or ()]
    if kind == "blocked_by":
        lines = ["Blocked by: " + "; ".join(_region_text(m, r) for r in regions)]
        if message:
            lines.append(f"({message})")
        return [" ".join(lines)]
    if kind == "deadline":
        earliest = reason.get("earliest_step")
        never = reason.get("never_within_steps")
        if earliest is not None:
            bound = " at least" if reason.get("lower_bound") else ""
            window = _WINDOW_END.search(message)
            asked = (
                f"; the spec's window ends at {_when(m, int(window.group(1)))}"
                if window
                else f" ({message})"
            )
            return [f"Earliest feasible deadline:{bound} {_when(m, int(earliest))}{asked}."]
        if never is not None:
            return [f"No deadline up to {_when(m, int(never))} makes it feasible. ({message})"]
        return [f"Deadline: {message}"]
    if kind == "necessary_only":
        return []
    label = {
        "empty_target": "Empty target",
        "target_outside_workspace": "Target outside the map",
        "start_violates": "The start violates it",
        "conservative_split": "Re-check of the un-split formula",
        "unsupported": "Not decided",
    }.get(kind, kind or "Reason")
    where = f" [{', '.join(_region_text(m, r) for r in regions)}]" if regions else ""
    return [f"{label}: {message}{where}"]


def _piece_block(piece: Mapping[str, Any], m: Mission | str, note: str = "") -> str:
    head = f"- {piece['id']}: `{piece['text']}` — {piece['verdict']}"
    if note:
        head += f" ({note})"
    lines = [head]
    if piece.get("sentence"):
        lines.append(f"  {str(piece['sentence']).strip()}")
    for reason in piece.get("reasons") or ():
        lines += [f"  {line}" for line in _reason_lines(reason, m)]
    return "\n".join(lines)


def _infeasible(data: Mapping[str, Any], m: Mission | str) -> str:
    pieces = {p["id"]: p for p in data["subformulas"]}
    ids = list(data["infeasible_ids"] or ())
    if not ids:
        joint = data.get("joint")
        if isinstance(joint, Mapping) and joint.get("conflict_ids"):
            return "(no piece alone; the pieces in the joint conflict below cannot hold together)"
        return "(no piece is proven infeasible)"
    blocks = [
        _piece_block(pieces[i], m, "proven: this alone makes the command infeasible") for i in ids
    ]
    return f"Infeasible IDs: {', '.join(ids)}\n\n" + "\n".join(blocks)


def _undecided(data: Mapping[str, Any], m: Mission | str) -> str:
    pieces = {p["id"]: p for p in data["subformulas"]}
    out: list[str] = []
    marginal = list(data.get("marginal_ids") or ())
    if marginal:
        out.append(f"Marginal IDs (numerically undecided on the grid): {', '.join(marginal)}")
        out += [_piece_block(pieces[i], m, "undecided") for i in marginal]
    inconclusive = list(data.get("inconclusive_ids") or ())
    if inconclusive:
        out.append(
            "Inconclusive IDs (infeasible only after a conservative rewrite; "
            f"see the re-check of the un-split formula): {', '.join(inconclusive)}"
        )
        out += [_piece_block(pieces[i], m, "not proven for the command") for i in inconclusive]
    for check in data.get("parent_checks") or ():
        out.append(
            f"- re-check for {check.get('id')}: `{check.get('parent_text')}` is "
            f"{check.get('verdict')}. {str(check.get('sentence', '')).strip()}"
        )
    joint = data.get("joint")
    if isinstance(joint, Mapping):
        conflict = [str(i) for i in joint.get("conflict_ids") or ()]
        text = f"Joint check (all pieces together): {joint.get('status', 'unknown')}"
        if conflict:
            text += (
                f"; these pieces are feasible one by one but not together: {', '.join(conflict)}"
            )
            if joint.get("minimal"):
                text += " (a minimal conflicting set)"
        if joint.get("message"):
            text += f". {str(joint['message']).strip()}"
        out.append(text)
        out += [_piece_block(pieces[i], m, "in the conflict") for i in conflict if i in pieces]
    return "\n".join(out) if out else "(nothing)"


def _feasible(data: Mapping[str, Any]) -> str:
    ok = [p for p in data["subformulas"] if p["verdict"] == "feasible"]
    if not ok:
        return "(no piece is feasible on its own)"
    return "\n".join(f"- {p['id']}: `{p['text']}`" for p in ok)


def _lint(data: Mapping[str, Any]) -> str:
    """Warnings and errors in full; info findings (e.g. a name shadowing a region) counted."""
    lines, info = [], []
    for d in data.get("lint") or ():
        if d.get("severity", "info") == "info":
            info.append(str(d.get("code", "")))
            continue
        text = f"- {d.get('severity')} {d.get('code', '')}: {str(d.get('message', '')).strip()}"
        if d.get("fix"):
            text += f" Fix: {str(d['fix']).strip()}"
        lines.append(text)
    if info:
        codes = ", ".join(dict.fromkeys(info))
        lines.append(
            f"- {len(info)} info finding{'s' if len(info) > 1 else ''} ({codes}): harmless"
        )
    return "\n".join(lines) if lines else "(no findings)"


def _map(m: Mission | str) -> str:
    if isinstance(m, str):
        return f"(the mission map is not available here: {m})"
    from stl_preflight.tools.missions import mission_summary

    return mission_summary(m)


def _ids_to_fix(data: Mapping[str, Any]) -> str:
    ids = list(data["infeasible_ids"] or ()) + list(data.get("marginal_ids") or ())
    ids += list(data.get("inconclusive_ids") or ())
    joint = data.get("joint")
    if isinstance(joint, Mapping):
        ids += [str(i) for i in joint.get("conflict_ids") or ()]
    unique = list(dict.fromkeys(ids))
    return ", ".join(unique) if unique else "none"


def _report_ref(data: Mapping[str, Any]) -> str:
    report_id = data.get("report_id")
    return f"report://{report_id}" if report_id else "report not stored"


def feedback_fields(
    report: BaseModel | Mapping[str, Any] | str,
    *,
    mission: str | Mapping[str, Any] | Mission | None = None,
    command: str = "",
) -> dict[str, str]:
    """The placeholder values shared by both feedback templates."""
    data = report_dict(report)
    m = _load(mission, str(data["mission"]))
    return {
        "command": " ".join(command.split()) or "(not given: infer it from the STL below)",
        "mission_name": m.name if isinstance(m, Mission) else str(data["mission"]),
        "report_ref": _report_ref(data),
        "original": str(data["original"]),
        "verdict": str(data["verdict"]),
        "summary": " ".join(str(data.get("summary") or "").split()),
        "infeasible": _infeasible(data, m),
        "undecided": _undecided(data, m),
        "feasible": _feasible(data),
        "lint": _lint(data),
        "map": _map(m),
        "ids_to_fix": _ids_to_fix(data),
        "horizon_steps": str(m.horizon_steps) if isinstance(m, Mission) else "(unknown)",
    }


def explain_infeasibility_prompt(
    report: BaseModel | Mapping[str, Any] | str,
    *,
    command: str = "",
    mission: str | Mapping[str, Any] | Mission | None = None,
) -> str:
    """The request for feedback to the person about an infeasible (or undecided) report."""
    fields = feedback_fields(report, mission=mission, command=command)
    del fields["ids_to_fix"], fields["horizon_steps"]
    return render("explain_infeasibility", **fields)


def _spec_dict(spec: Mapping[str, Any] | str) -> dict[str, Any]:
    from stl_preflight.stl.parser import spec_object

    data = spec_object(spec)
    if not any(k.lower() == "stl_formula" for k in data):
        raise ReportError(
            "the spec has no stl_formula",
            fix='pass the spec that was checked: {"stl_formula": "...", "atomic_predicates": {...}}',
            code="bad_spec",
        )
    return data


def repair_spec_prompt(
    spec: Mapping[str, Any] | str,
    report: BaseModel | Mapping[str, Any] | str,
    *,
    mission: str | Mapping[str, Any] | Mission | None = None,
) -> str:
    """The request for a corrected spec, in the same format, that fixes what the report names."""
    raw = _spec_dict(spec)
    fields = feedback_fields(report, mission=mission)
    del fields["command"]
    unit = next((str(v) for k, v in raw.items() if k.lower() == "time_unit"), "step")
    return render(
        "repair_spec",
        spec_json=json.dumps(raw, ensure_ascii=False),
        time_unit=unit,
        **fields,
    )
