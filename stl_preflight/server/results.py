"""Tool results as MCP content: small by default, details on request, links to what is stored.

A result is the model's JSON as ``structuredContent`` plus the same JSON as text (for
clients that read only ``content``), each PNG of ``pictures`` as image content, and a
``resource_link`` per stored record it names (``report://``, ``plan://``, ``flight://``),
so a client can fetch the whole record later without calling the tool again.

"Small by default": the server wrapper, not the core, trims the bulky parts of a result
unless the tool was called with ``detail=true``. Only fields with a default are removed,
so the trimmed result still validates against the tool's ``outputSchema``:

* feasibility report: grid and cache statistics, per-piece tolerances, timings, picture
  paths and reach sets (the map view's polygons), the mission object, and lint findings
  of severity ``info`` (counted in the lead text);
* plan: the waypoints (their count is noted; ``plan://{plan_id}`` has them all).

Pictures are for the person, not the model: each image carries ``audience: ["user"]`` (a
client may show it without putting it in the model's context), and a picture larger than
``PICTURE_CAP_BYTES`` (or past ``PICTURES_CAP_BYTES`` in all) is not inlined; the text says
which and where it is on the server's disk.

Floats are rounded to ``jsonsafe.RESULT_DECIMALS`` places (solver noise such as
``0.04999999999999982`` is not information).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

from mcp.server.mcpserver import Image
from mcp_types import Annotations, CallToolResult, ContentBlock, ResourceLink, TextContent
from pydantic import BaseModel

from stl_preflight.jsonsafe import rounded

log = logging.getLogger("stl_preflight.server")

Trim = Callable[[dict[str, Any]], list[str]]

PICTURE_CAP_BYTES = 1_000_000  # one PNG, before base64 (our maps are 50-150 kB)
PICTURES_CAP_BYTES = 3_000_000  # all PNGs of one result
FOR_THE_PERSON = Annotations(audience=["user"])

# record kind → (result field holding its ID, URI scheme, what the record holds)
LINKS: tuple[tuple[str, str, str], ...] = (
    ("report_id", "report", "the full feasibility report (JSON)"),
    ("plan_id", "plan", "the stored plan: spec, mission, all waypoints, solver stats (JSON)"),
    ("flight_id", "flight", "the flight and its post-flight check (JSON)"),
)

_PIECE_EXTRAS = ("tolerance", "value_at_start", "cache_hit", "seconds", "picture", "reach_set")
_REASON_DEFAULTS: dict[str, Any] = {
    "regions": [],
    "earliest_step": None,
    "never_within_steps": None,
    "lower_bound": False,
    "parent_verdict": None,
}


def trim_report(data: dict[str, Any]) -> list[str]:
    """Trim a feasibility report in place; what was left out, in words."""
    omitted = []
    for key in ("grid", "cache_hits", "solves", "mission_object"):
        if data.pop(key, None) is not None:
            omitted.append(key)
    timings = data.get("timings") or {}
    if timings:
        data["timings"] = {k: v for k, v in timings.items() if k == "total_s"}
        omitted.append("timings per stage")
    lint = data.get("lint") or []
    info = [d for d in lint if d.get("severity") == "info"]
    if info:
        data["lint"] = [d for d in lint if d.get("severity") != "info"]
        omitted.append(f"{len(info)} info lint finding{'s' if len(info) > 1 else ''}")
    for piece in data.get("subformulas") or ():
        for key in _PIECE_EXTRAS:
            piece.pop(key, None)
        if piece.get("necessary_only") is False:
            del piece["necessary_only"]
        for reason in piece.get("reasons") or ():
            for key, default in _REASON_DEFAULTS.items():
                if key in reason and reason[key] == default:
                    del reason[key]
    if data.get("subformulas"):
        omitted.append("per-piece grid values, tolerances, timings")
    return omitted


def trim_plan(data: dict[str, Any]) -> list[str]:
    """Trim a plan result in place: the waypoints go (plan://{plan_id} keeps them)."""
    waypoints = data.get("waypoints") or []
    if not waypoints:
        return []
    data["waypoints"] = []
    first, last = waypoints[0], waypoints[-1]
    note = (
        f"{len(waypoints)} waypoints omitted (from ({first['x']:.2f}, {first['y']:.2f}) at "
        f"t={first['t_s']:g} s to ({last['x']:.2f}, {last['y']:.2f}) at t={last['t_s']:g} s); "
        "read plan://{id} or call with detail=true"
    ).replace("{id}", str(data.get("plan_id")))
    data.setdefault("notes", []).append(note)
    return [f"{len(waypoints)} waypoints"]


def resource_links(data: dict[str, Any]) -> list[ContentBlock]:
    """A ``resource_link`` for every stored record the result names."""
    links: list[ContentBlock] = []
    for field, scheme, what in LINKS:
        value = data.get(field)
        if isinstance(value, str) and value:
            links.append(
                ResourceLink(
                    type="resource_link",
                    name=f"{scheme} {value}",
                    uri=f"{scheme}://{value}",
                    description=what,
                    mime_type="application/json",
                )
            )
    return links


def pictures(paths: Any) -> tuple[list[ContentBlock], list[str]]:
    """The PNGs at ``paths`` as images for the person, within the caps; and those left out."""
    images: list[ContentBlock] = []
    skipped: list[str] = []
    total = 0
    for picture in paths:
        path = Path(picture)
        if not path.is_file():
            log.warning("picture %s listed in a result does not exist", path)
            continue
        size = path.stat().st_size
        if size > PICTURE_CAP_BYTES or total + size > PICTURES_CAP_BYTES:
            skipped.append(f"{path} ({size} bytes)")
            continue
        total += size
        image = Image(path=path).to_image_content()
        images.append(image.model_copy(update={"annotations": FOR_THE_PERSON}))
    return images, skipped


def tool_result(
    model: BaseModel,
    *,
    lead: str | None = None,
    trim: Trim | None = None,
    detail: bool = True,
) -> CallToolResult:
    """The model as structured content + JSON text, its pictures as images, links to records.

    With ``trim`` and ``detail=False`` the bulky fields are left out (the lead says which
    and how to get them).
    """
    data = rounded(model.model_dump(mode="json", by_alias=True))
    omitted = trim(data) if trim is not None and not detail else []
    content: list[ContentBlock] = []
    texts = [lead] if lead else []
    if omitted:
        texts.append("Left out (call again with detail=true): " + "; ".join(omitted) + ".")
    if texts:
        content.append(TextContent(type="text", text="\n".join(texts)))
    content.append(TextContent(type="text", text=json.dumps(data, ensure_ascii=False)))
    images, skipped = pictures(getattr(model, "pictures", None) or ())
    if skipped:
        content.append(
            TextContent(
                type="text",
                text="Pictures too large to include (on the server's disk): " + "; ".join(skipped),
            )
        )
    content += images
    content += resource_links(data)
    return CallToolResult(content=content, structured_content=data)


def report_lead(data: BaseModel) -> str:
    """One line for a feasibility report: verdict, the IDs that matter, where the record is."""
    r: dict[str, Any] = data.model_dump(mode="json")
    line = f"verdict: {r.get('verdict')}"
    for key in ("infeasible_ids", "marginal_ids", "inconclusive_ids"):
        if r.get(key):
            line += f"; {key}: {', '.join(r[key])}"
    joint = r.get("joint") or {}
    if joint.get("conflict_ids"):
        line += f"; conflicting together: {', '.join(joint['conflict_ids'])}"
    if r.get("report_id"):
        line += f" (report://{r['report_id']})"
    if r.get("verdict") in ("infeasible", "marginal"):
        line += "; explain it with the explain_infeasibility prompt (report = the report_id)"
    return line
