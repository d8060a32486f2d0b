"""The conversation's order: check_feasibility stores a witness, plan_mission starts from it."""

from __future__ import annotations

import numpy as np
import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.stl.robustness import robustness_at
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility
from stl_preflight.tools.planning import plan_mission


@pytest.mark.slow
def test_plan_mission_starts_from_check_feasibilitys_witness(
    settings: Settings, store: Store
) -> None:
    mission = load_mission("half-plane")
    spec = next(e.spec for e in mission.examples if e.name == "correct")
    report = check_feasibility(spec, mission, settings=settings, store=store, pictures="none")
    assert report.verdict == "feasible" and report.witness_plan_id
    result = plan_mission(spec, "half-plane", settings=settings, store=store, pictures=False)
    assert result.status == "planned" and result.plan_id
    assert f"started from the stored plan {report.witness_plan_id} of this spec" in result.notes
    wps = store.get("plan", result.plan_id)["waypoints"]
    parsed = parse_for_mission(spec, mission)
    rho = robustness_at(
        parsed.formula,
        {k: np.array([w[k] for w in wps]) for k in ("x", "y", "vx", "vy")},
        time_unit=parsed.time_unit,
        time_step_s=mission.time_step_s,
        horizon_steps=mission.horizon_steps,
    )
    assert rho >= settings.min_robustness_margin - 1e-6
