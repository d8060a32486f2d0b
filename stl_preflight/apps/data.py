"""What the map view draws: one JSON document per stored record, built from the store.

``view_data(store, ref)``: ``ref`` is a report id (``r-…``), a plan id (``p-…``), a flight
id (``f-…``) or a bundled mission's name. Every document has the mission's map and, as far
as the record has them:

* ``report``: the verdict and per piece its verdict, sentence, the regions that block it
  (``blocked_by`` and ``start_violates`` reasons) and its tube at ``t = 0`` as polygons
  (``reach_set``, computed by ``check_feasibility`` with the PNGs' own contour code); a
  feasible report's witness plan comes along as ``plan``;
* ``plan``: the waypoints and the *continuous* zero-order-hold curve between them
  (``mission.pathcheck.plan_trajectory``, the path the monitor judged, sampled
  ``CURVE_POINTS`` per step), so a scrubber can place the vehicle at any time;
* ``flight``: the flown track (telemetry, mission time = vehicle time − ``t0``), the
  post-flight check and a verdict per subformula ID of the plan's decomposition:
  ``violated`` (in ``violated_ids``), ``satisfied`` (the flight is complete and did not
  violate it) or ``not_judged`` (a partial flight is no verdict). A plan's document carries
  its latest flight.

Geometry is in the mission frame (metres): boxes and polygons as vertex lists, predicate
regions as rings of their grid level set (``mission.contours``), active windows in steps
(clock windows resolved), ``null`` = always active.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from stl_preflight.errors import NotFoundError, PreflightError
from stl_preflight.mission import contours
from stl_preflight.mission.geometry import grid_over, margin, region_formula
from stl_preflight.mission.model import Mission, Region
from stl_preflight.store import Store

CURVE_POINTS = 12
"""Samples of the planned curve per planning segment (the view interpolates between them)."""

KINDS = {"r": "report", "p": "plan", "f": "flight"}


def record_kind(ref: str) -> str | None:
    """``report``/``plan``/``flight`` for an id with that prefix (``r-…``), else None."""
    head, sep, _ = ref.partition("-")
    return KINDS.get(head) if sep else None


def view_data(store: Store, ref: str) -> dict[str, Any]:
    """The map view's document for ``ref`` (module docstring); ``NotFoundError`` if unknown."""
    kind = record_kind(ref)
    if kind == "report":
        return _report_view(store, ref)
    if kind == "plan":
        return _plan_view(store, ref)
    if kind == "flight":
        return _flight_view(store, ref)
    from stl_preflight.mission.loader import bundled_names, load_mission

    if ref in bundled_names():
        return {"kind": "mission", "id": ref, "mission": mission_map(load_mission(ref))}
    raise NotFoundError(
        f"nothing to show for {ref[:60]!r}: not a report, plan or flight id, nor a bundled mission",
        fix="pass a report_id (r-…), plan_id (p-…) or flight_id (f-…) returned by this server, "
        f"or one of the bundled missions: {', '.join(bundled_names())}",
        code="not_found",
    )


# --------------------------------------------------------------------------- mission


def mission_map(m: Mission) -> dict[str, Any]:
    """The map: workspace, clock, start and every region's outline, role and active steps."""
    start = m.start.model_dump(mode="json")
    return {
        "name": m.name,
        "description": m.description,
        "workspace": {"x": list(m.workspace.x), "y": list(m.workspace.y)},
        "time_step_s": m.time_step_s,
        "horizon_steps": m.horizon_steps,
        "clock_start": m.clock_start,
        "start": {"x": start.get("x", 0.0), "y": start.get("y", 0.0)},
        "regions": [_region(m, r) for r in m.regions],
    }


def _region(m: Mission, r: Region) -> dict[str, Any]:
    windows = m.active_windows(r)
    return {
        "name": r.name,
        "role": r.role,
        "description": r.description,
        "rings": _rings(m, r),
        "active": None if windows is None else [list(w) for w in windows],
    }


def _rings(m: Mission, r: Region) -> list[list[tuple[float, float]]]:
    if r.box is not None:
        x0, x1, y0, y1 = r.box[:4]
        return [[(x0, y0), (x1, y0), (x1, y1), (x0, y1)]]
    if r.polygon is not None:
        return [[(float(x), float(y)) for x, y in r.polygon]]
    grid = grid_over(m.workspace, tuple(m.state_vars))  # a predicate region: its level set
    values = margin(region_formula(r, m.state_vars), grid)
    if values.ndim == 3:  # (z, y, x): the region's footprint at any height
        values = values.max(axis=0)
    if not (values >= 0).any():
        return []
    # the grid's points are cell centres: pad with the edge values out to the workspace
    # boundary, so a half plane fills the map up to its edge (as the robustness does)
    inside = np.pad(np.asarray(values).T, 1, mode="edge")  # (x, y) for contours
    ws = m.workspace
    xs = np.concatenate([[ws.x[0]], grid.axes[0], [ws.x[1]]])
    ys = np.concatenate([[ws.y[0]], grid.axes[1], [ws.y[1]]])
    return contours.filled(xs, ys, inside, 0.0, float(inside.max()) + 1.0)


def _mission_of(body: dict[str, Any], name: str | None = None) -> Mission:
    if isinstance(body.get("mission_object"), dict):
        return Mission.model_validate(body["mission_object"])
    if isinstance(body.get("mission"), dict):
        return Mission.model_validate(body["mission"])
    from stl_preflight.mission.loader import bundled_names, load_mission

    if name is not None and name in bundled_names():  # a report of an older version
        return load_mission(name)
    raise PreflightError(
        "this record has no map to draw (it was stored by an older version)",
        fix="run check_feasibility or plan_mission again and open the new id",
        code="no_map",
    )


# --------------------------------------------------------------------------- records


def _report_view(store: Store, report_id: str) -> dict[str, Any]:
    body = store.get("report", report_id)
    m = _mission_of(body, body.get("mission") if isinstance(body.get("mission"), str) else None)
    pieces = []
    for p in body.get("subformulas") or ():
        blocking = sorted(
            {
                n
                for reason in p.get("reasons") or ()
                if reason.get("kind") in ("blocked_by", "start_violates")
                for n in reason.get("regions") or ()
            }
        )
        pieces.append(
            {
                "id": p["id"],
                "text": p.get("text", ""),
                "verdict": p.get("verdict"),
                "conclusive": p.get("conclusive"),
                "sentence": p.get("sentence", ""),
                "blocking": blocking,
                "reach_set": p.get("reach_set"),
            }
        )
    out: dict[str, Any] = {
        "kind": "report",
        "id": report_id,
        "mission": mission_map(m),
        "report": {
            "report_id": report_id,
            "verdict": body.get("verdict"),
            "infeasible_ids": body.get("infeasible_ids") or [],
            "marginal_ids": body.get("marginal_ids") or [],
            "inconclusive_ids": body.get("inconclusive_ids") or [],
            "summary": body.get("summary", ""),
            "original": body.get("original", ""),
            "start": body.get("start") or {},
            "pieces": pieces,
        },
        "plan": None,
        "flight": None,
    }
    witness = body.get("witness_plan_id")
    if isinstance(witness, str) and store.exists("plan", witness):
        out["plan"] = _plan(store.get("plan", witness), witness, m)
    return out


def _plan(body: dict[str, Any], plan_id: str, m: Mission) -> dict[str, Any]:
    from stl_preflight.mission.pathcheck import plan_trajectory

    wps = body.get("waypoints") or []
    names = [n for n in ("x", "y", "vx", "vy") if wps and n in wps[0]]
    curve: dict[str, list[float]] = {"t": [], "x": [], "y": []}
    if len(wps) >= 2:
        times = [float(w["t_s"]) for w in wps]
        traj = plan_trajectory(m, times, {n: [float(w[n]) for w in wps] for n in names})
        t, sig = traj.dense(CURVE_POINTS)
        t0 = times[0]
        curve = {
            "t": [round(float(v) + t0, 4) for v in t],
            "x": [round(float(v), 4) for v in sig["x"]],
            "y": [round(float(v), 4) for v in sig["y"]],
        }
    return {
        "plan_id": plan_id,
        "verified": body.get("verified"),
        "robustness": body.get("robustness"),
        "objective": body.get("objective"),
        "level": body.get("level"),
        "spec": (body.get("spec") or {}).get("stl_formula")
        or (body.get("spec") or {}).get("STL_formula"),
        "waypoints": [{"t": float(w["t_s"]), "x": float(w["x"]), "y": float(w["y"])} for w in wps],
        "curve": curve,
    }


def _plan_view(store: Store, plan_id: str) -> dict[str, Any]:
    body = store.get("plan", plan_id)
    m = _mission_of(body)
    flights = store.ids_where("flight", "plan_id", plan_id)
    return {
        "kind": "plan",
        "id": plan_id,
        "mission": mission_map(m),
        "report": None,
        "plan": _plan(body, plan_id, m),
        "flight": _flight(store, flights[-1], body, m) if flights else None,
    }


def _flight_view(store: Store, flight_id: str) -> dict[str, Any]:
    record = store.get("flight", flight_id)
    plan_id = str(record.get("plan_id"))
    body = store.get("plan", plan_id)
    m = _mission_of(body)
    return {
        "kind": "flight",
        "id": flight_id,
        "mission": mission_map(m),
        "report": None,
        "plan": _plan(body, plan_id, m),
        "flight": _flight(store, flight_id, body, m, record),
    }


def _flight(
    store: Store,
    flight_id: str,
    plan: dict[str, Any],
    m: Mission,
    record: dict[str, Any] | None = None,
) -> dict[str, Any]:
    record = record if record is not None else store.get("flight", flight_id)
    report = record.get("report") or {}
    t0 = record.get("t0_vehicle_s")
    track: dict[str, list[float]] = {"t": [], "x": [], "y": []}
    if isinstance(t0, int | float):
        for s in store.telemetry(flight_id):
            t = float(s["vehicle_time_s"]) - float(t0)
            if t >= -1e-9:
                track["t"].append(round(t, 4))
                track["x"].append(round(float(s["x"]), 4))
                track["y"].append(round(float(s["y"]), 4))
    return {
        "flight_id": flight_id,
        "status": report.get("status", record.get("status")),
        "backend": record.get("backend"),
        "message": report.get("message", ""),
        "robustness": report.get("robustness"),
        "satisfied": report.get("satisfied"),
        "complete": bool(report.get("complete")),
        "violations": report.get("violations") or [],
        "verdicts": _verdicts(plan, m, report),
        "track": track,
    }


def _verdicts(plan: dict[str, Any], m: Mission, report: dict[str, Any]) -> list[dict[str, Any]]:
    """Per subformula ID of the plan's decomposition: satisfied / violated / not_judged."""
    from stl_preflight.mission.geometry import set_size
    from stl_preflight.mission.resolve import parse_for_mission
    from stl_preflight.stl.decompose import decompose

    violated = {v.get("id"): v for v in report.get("violations") or ()}
    complete = bool(report.get("complete"))
    raw_level = plan.get("level")
    level = int(raw_level) if raw_level in (0, 1, 2) else 1
    try:
        spec = parse_for_mission(dict(plan.get("spec") or {}), m)
    except PreflightError:  # a spec the current parser refuses: the violations alone
        subs: list[tuple[str, str]] = []
    else:
        dec = decompose(spec, level, set_size=lambda f: set_size(f, m))
        subs = [(s.id, s.text) for s in dec.subformulas]
    out = []
    for sid, text in subs:
        v = violated.get(sid)
        verdict = "violated" if v else ("satisfied" if complete else "not_judged")
        out.append({"id": sid, "text": text, "verdict": verdict, "note": (v or {}).get("note", "")})
    known = {sid for sid, _ in subs}
    for vid, v in violated.items():  # map:… constraints and anything else the check named
        if vid not in known:
            out.append(
                {
                    "id": vid,
                    "text": v.get("text", ""),
                    "verdict": "violated",
                    "note": v.get("note", ""),
                }
            )
    return out
