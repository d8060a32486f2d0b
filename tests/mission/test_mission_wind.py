"""mission.wind: the tracking loop's error bounds against a numerical integration, and the
planning bounds they give.

Oracle: the impulse responses of the loops (``e^{-kt}``; ``t e^{-λt}`` and its derivative,
and the feedback ``λ² h + 2λ h'``) integrated numerically on a fine grid, and a worst-case
simulation: a bang-bang disturbance ``d(t) = D·sign(h(T - t))`` attains the L1 bound.
"""

from __future__ import annotations

import numpy as np
import pytest

from stl_preflight.errors import MissionError
from stl_preflight.mission import load_mission
from stl_preflight.mission.model import Vehicle
from stl_preflight.mission.wind import (
    DI_FEEDBACK_GAIN,
    DI_POLE,
    DI_VELOCITY_GAIN,
    SI_GAIN,
    plan_margin,
    planning_mission,
    planning_vehicle,
    push_m,
)

T = np.linspace(0.0, 30.0, 300_001)


def l1(f: np.ndarray) -> float:
    return float(np.trapezoid(np.abs(f), T))


def test_loop_gains_are_the_l1_norms_of_the_impulse_responses() -> None:
    lam = DI_POLE
    h = T * np.exp(-lam * T)
    dh = np.exp(-lam * T) * (1.0 - lam * T)
    assert l1(np.exp(-SI_GAIN * T)) == pytest.approx(1.0 / SI_GAIN, rel=1e-4)
    assert l1(h) == pytest.approx(1.0 / lam**2, rel=1e-4)
    assert l1(dh) == pytest.approx(DI_VELOCITY_GAIN / lam, rel=1e-4)
    assert l1(lam**2 * h + 2 * lam * dh) == pytest.approx(DI_FEEDBACK_GAIN, rel=1e-4)


def test_worst_disturbance_attains_the_push_bound() -> None:
    """Euler-simulate ë = -λ²e - 2λė + d with d = D (h >= 0: the worst case is constant)."""
    d, dt = 0.3, 1e-3
    e = v = 0.0
    worst = 0.0
    for _ in range(20_000):
        a = -(DI_POLE**2) * e - 2 * DI_POLE * v + d
        v += a * dt
        e += v * dt
        worst = max(worst, abs(e))
    veh = Vehicle(model="double_integrator", max_accel=1.0, disturbance=d)
    assert worst <= push_m(veh) + 1e-6
    assert worst == pytest.approx(push_m(veh), rel=1e-3)


def test_planning_bounds_and_margin() -> None:
    si = Vehicle(model="single_integrator", max_speed=1.0, disturbance=0.2, tracking_error_m=0.1)
    assert planning_vehicle(si).max_speed == pytest.approx(0.8)
    assert push_m(si) == pytest.approx(0.1) and plan_margin(si, 0.05) == pytest.approx(0.25)
    di = Vehicle(model="double_integrator", max_speed=1.0, max_accel=1.0, disturbance=0.2)
    p = planning_vehicle(di)
    assert p.max_accel == pytest.approx(1.0 - DI_FEEDBACK_GAIN * 0.2)
    assert p.max_speed == pytest.approx(1.0 - DI_VELOCITY_GAIN * 0.2 / DI_POLE)
    with pytest.raises(MissionError, match="no authority is left") as info:
        planning_vehicle(di.model_copy(update={"disturbance": 0.8}))
    assert info.value.fix and "lower vehicle.disturbance" in info.value.fix


def test_calm_missions_plan_unchanged_and_windy_ones_shrink() -> None:
    calm = load_mission("corridor")
    assert planning_mission(calm) is calm and plan_margin(calm.vehicle, 0.05) == 0.05
    windy = load_mission("corridor-windy")
    pm = planning_mission(windy)
    shrink = windy.vehicle.tracking_error_m + push_m(windy.vehicle)
    assert pm.workspace.x == pytest.approx((0 + shrink, 12 - shrink))
    assert pm.regions == windy.regions and pm.start == windy.start


def test_windy_variants_match_their_calm_missions() -> None:
    for name in ("corridor", "half-plane"):
        calm, windy = load_mission(name), load_mission(f"{name}-windy")
        assert windy.vehicle.disturbance > 0 and windy.vehicle.tracking_error_m > 0
        assert windy.regions == calm.regions and windy.examples == calm.examples
        assert (
            windy.vehicle.model_copy(update={"disturbance": 0.0, "tracking_error_m": 0.0})
            == calm.vehicle
        )


def test_negative_bounds_are_refused() -> None:
    with pytest.raises(ValueError, match="disturbance"):
        Vehicle(disturbance=-0.1)
    with pytest.raises(ValueError, match="tracking_error_m"):
        Vehicle(tracking_error_m=-1)
