"""Reachability in wind: the control-disturbance game against closed forms.

Oracle: for the norm-bounded single integrator with a disc disturbance ``|d| <= D`` the
game is a single integrator of speed ``v - D`` (the controller cancels ``d``; the
disturbance, choosing after the control, opposes it), so from a start on the goal's axis at
distance ``L`` the value of ``F[0,T] goal`` is ``L - (v - D)·T`` (Hopf-Lax, while
``(v - D)·T < L``). The Hamiltonians are checked against ``p·f0 - u|p_u| + D|p_u|``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from reach_helpers import open_field

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission
from stl_preflight.reach import moves
from stl_preflight.reach.dynamics import DoubleIntegrator2D, SingleIntegrator
from stl_preflight.tools.feasibility import check_feasibility

L = 4.0  # start (2, 5) to the goal's face x = 6


def windy(d: float, horizon: int = 20, model: str = "single_integrator") -> Mission:
    m = open_field(horizon=horizon, model=model)
    return m.model_copy(update={"vehicle": m.vehicle.model_copy(update={"disturbance": d})})


def reach(t: int) -> dict[str, object]:
    return {"stl_formula": f"F[0,{t}] goal", "atomic_predicates": {}}


def test_calm_defaults_change_nothing() -> None:
    m = open_field()
    assert m.vehicle.disturbance == 0.0 and m.vehicle.tracking_error_m == 0.0
    # the calm model's repr is the cache key of every stored value function: unchanged
    assert repr(SingleIntegrator(2, 1.0)) == "SingleIntegrator(ndim=2, max_speed=1.0, limit=norm)"


@pytest.mark.parametrize("d", [0.0, 0.25, 0.5])
def test_exact_method_uses_the_ground_speed(settings: Settings, d: float) -> None:
    r = check_feasibility(reach(3), windy(d), level=0, settings=settings, pictures="none")
    (sub,) = r.subformulas
    assert sub.method == "shortest-path"
    assert sub.value_at_start == pytest.approx(L - (1.0 - d) * 3, abs=1e-6)
    assert sub.verdict == "infeasible" and r.disturbance == d
    # the earliest deadline at the ground speed: ceil(L / (v - D)) steps of 1 s
    (deadline,) = [x for x in sub.reasons if x.kind == "deadline"]
    assert deadline.earliest_step == math.ceil(L / (1.0 - d) - 1e-9)


@pytest.mark.parametrize("d", [0.0, 0.25, 0.5])
def test_hj_game_matches_the_closed_form(grid_settings: Settings, d: float) -> None:
    r = check_feasibility(reach(3), windy(d), level=0, settings=grid_settings, pictures="none")
    (sub,) = r.subformulas
    assert sub.method == "2d-grid" and sub.disturbance == d
    assert sub.value_at_start is not None
    assert sub.value_at_start == pytest.approx(L - (1.0 - d) * 3, abs=0.2)


@pytest.mark.parametrize("exact", [True, False])
def test_feasible_in_calm_air_infeasible_in_wind_says_why(settings: Settings, exact: bool) -> None:
    s = settings.replace(reach_exact=exact)
    spec = reach(6)  # 6 m of travel calm, 2.4 m at v - D = 0.4 m/s: the goal is 4 m away
    calm = check_feasibility(spec, windy(0.0), level=0, settings=s, pictures="none")
    assert calm.subformulas[0].verdict == "feasible"
    r = check_feasibility(spec, windy(0.6), level=0, settings=s, pictures="none")
    (sub,) = r.subformulas
    assert r.verdict == "infeasible" and r.infeasible_ids == [sub.id]
    (why,) = [x for x in sub.reasons if x.kind == "wind"]
    assert why.calm_verdict == "feasible"
    assert "no controller wins against every disturbance of up to 0.6 m/s" in why.message
    assert "feasible in calm air" in sub.sentence
    assert "disturbance of up to 0.6 m/s" in r.summary


def test_infeasible_in_calm_air_too_is_not_blamed_on_the_wind(settings: Settings) -> None:
    r = check_feasibility(reach(2), windy(0.25), level=0, settings=settings, pictures="none")
    (why,) = [x for x in r.subformulas[0].reasons if x.kind == "wind"]
    assert why.calm_verdict == "infeasible" and "not the cause" in why.message


def _grad(n: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=n).astype(np.float32)


@pytest.mark.parametrize("seed", range(4))
def test_hamiltonians_are_min_max_closed_forms(seed: int) -> None:
    p = _grad(2, seed)
    si = SingleIntegrator(2, 1.0, "norm", 0.3)
    h = float(si.hamiltonian(np.zeros(2), 0.0, 0.0, p))
    assert h == pytest.approx((-1.0 + 0.3) * np.hypot(*p), rel=1e-5)
    box = SingleIntegrator(2, 1.0, "per_axis", 0.3)
    h = float(box.hamiltonian(np.zeros(2), 0.0, 0.0, p))
    assert h == pytest.approx(-np.abs(p).sum() + 0.3 * np.hypot(*p), rel=1e-5)
    q = _grad(4, seed)
    x = np.array([0.0, 0.0, 0.4, -0.2], dtype=np.float32)
    di = DoubleIntegrator2D(0.5, 1.0, 1.2, "norm", 0.1)
    h = float(di.hamiltonian(x, 0.0, 0.0, q))
    want = q[0] * 0.4 - q[1] * 0.2 + (-0.5 + 0.1) * np.hypot(q[2], q[3])
    assert h == pytest.approx(want, rel=1e-5, abs=1e-6)
    # the dissipation bound covers control plus disturbance (a monotone scheme)
    assert di.max_rates((0.1,) * 4)[2] == pytest.approx(0.6)


@pytest.mark.slow
def test_4d_game_is_the_calm_model_with_the_net_authority(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The disc game's Hamiltonian is the calm one with ``a - D`` (tested above); on the 4-D
    grid the two values agree within the (wind-widened) marginal band, wind never helps, and
    the band is the net-authority model's. (The calm pieces would be proven by a move
    witness, ``reach.moves``, before the grid: it is switched off to compare grid values.)"""
    monkeypatch.setattr(moves, "witness", lambda *args: None)
    s = Settings.for_tests(tmp_path).replace(
        reach_spacing_4d_m=0.5, reach_velocity_points=7, joint_check=False
    )
    spec = {"stl_formula": "F[0,6](goal & vx <= 0.3 & vx >= -0.3 & vy <= 0.3 & vy >= -0.3)"}

    def piece(accel: float, d: float) -> tuple[float, float]:
        m = open_field(horizon=10, model="double_integrator", accel=accel)
        m = m.model_copy(update={"vehicle": m.vehicle.model_copy(update={"disturbance": d})})
        (sub,) = check_feasibility(spec, m, level=0, settings=s, pictures="none").subformulas
        assert sub.method == "4d-grid" and sub.disturbance == d
        assert sub.value_at_start is not None and sub.tolerance is not None
        return sub.value_at_start, sub.tolerance

    calm, _ = piece(1.0, 0.0)
    windy, band = piece(1.0, 0.4)
    net, net_band = piece(0.6, 0.0)
    assert windy >= calm - 1e-6
    assert abs(windy - net) <= band and band == pytest.approx(net_band)
