"""The joint witness in wind: plan with the reserve and the margins, prove only in calm air.

``mission.wind`` sizes what a plan must leave for the wind and the tracking error (the
reduced speed/acceleration bounds, the robustness margin, the shrunk workspace). A joint
plan on that :func:`~stl_preflight.mission.wind.planning_mission`, verified on the
original spec, is a witness that the spec can be flown in any wind within the bound by
the tracking loop of ``mission.wind``; it is stored with the *original* mission (the
vehicle flies with its real bounds, the reserve is what its loop spends on the wind).

A failure to find that plan proves nothing about the wind game: the planning model is
stricter than the game. So the calm joint check runs next, on the original mission:

* calm infeasible (and conclusive) — infeasible in any wind too (wind only removes
  trajectories): returned as it is, with a note;
* calm feasible — ``unknown``: the spec can be flown in calm air but no plan with the
  wind reserve was found, so the verdict stays short of ``feasible``.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import Any

from stl_preflight.config import Settings
from stl_preflight.contracts.joint import JointResult
from stl_preflight.contracts.plan_record import PlanRecord
from stl_preflight.errors import MissionError
from stl_preflight.mission.model import Mission
from stl_preflight.mission.wind import is_calm, plan_margin, planning_mission, push_m, reserve
from stl_preflight.plan.joint import joint_feasibility
from stl_preflight.stl.ast import Spec
from stl_preflight.stl.decompose import Decomposition
from stl_preflight.store import Store


def reserve_note(mission: Mission, base_margin: float) -> str:
    """The planning bounds and margin in words (for plan notes and messages)."""
    veh = mission.vehicle
    dv, da = reserve(veh)
    unit = "m/s^2" if veh.is_double else "m/s"
    parts = [f"speed <= {veh.max_speed - dv:.3g} m/s"]
    if veh.is_double:
        parts.append(f"acceleration <= {veh.accel - da:.3g} m/s^2")
    return (
        f"planned for a disturbance of up to {veh.disturbance:g} {unit} and a tracking error of "
        f"{veh.tracking_error_m:g} m: {', '.join(parts)}, margin {plan_margin(veh, base_margin):.3g} "
        f"(of which {push_m(veh):.3g} m the wind's push) from every boundary"
    )


def joint_in_wind(
    spec: Spec | Mapping[str, Any] | str,
    mission: Mission,
    decomposition: Decomposition,
    *,
    settings: Settings,
    store: Store | None = None,
    time_limit_s: float = 30.0,
) -> JointResult:
    """``plan.joint.joint_feasibility`` for a mission with wind (see the module docstring)."""
    if is_calm(mission.vehicle):
        return joint_feasibility(
            spec, mission, decomposition, settings=settings, store=store, time_limit_s=time_limit_s
        )
    t0 = time.perf_counter()
    store = store if store is not None else Store(settings.db_path)
    base = float(settings.min_robustness_margin)
    note = reserve_note(mission, base)
    windy: JointResult | None = None
    try:
        plan_m = planning_mission(mission)
    except MissionError as e:
        note = str(e)
    else:
        margin = plan_margin(mission.vehicle, base)
        windy = joint_feasibility(
            spec, plan_m, decomposition, settings=settings.replace(min_robustness_margin=margin),
            store=store, time_limit_s=time_limit_s,
        )  # fmt: skip
    if windy is not None and windy.status == "feasible" and windy.plan_id is not None:
        record = PlanRecord.model_validate(store.get("plan", windy.plan_id))
        solver = {**record.solver, "notes": [*record.solver.get("notes", []), note]}
        record = record.model_copy(  # fly with the real bounds
            update={"mission": mission.model_dump(mode="json"), "solver": solver}
        )
        store.put("plan", record.model_dump(), record_id=windy.plan_id)
        return windy.model_copy(
            update={"message": f"{windy.message}; {note}", "notes": [*windy.notes, note]}
        )
    left = max(time_limit_s - (time.perf_counter() - t0), 0.5)
    calm = joint_feasibility(
        spec, mission, decomposition, settings=settings, store=store, time_limit_s=left
    )
    why = "" if windy is None else f" ({windy.message})"
    if calm.status == "feasible":
        return JointResult(
            status="unknown",
            plan_id=None,
            minimal=False,
            message=(
                f"a joint plan exists in calm air ({calm.plan_id}), but none was found with the wind "
                f"reserve{why}: not shown feasible in the wind; {note}"
            ),
            time_s=round(time.perf_counter() - t0, 4),
            solves=calm.solves + (0 if windy is None else windy.solves),
            notes=[*calm.notes, note],
        )
    if calm.status == "infeasible":
        return calm.model_copy(
            update={"message": f"{calm.message} (in calm air already, so in any wind)"}
        )
    return calm.model_copy(update={"message": f"{calm.message}; with the wind reserve{why}"})
