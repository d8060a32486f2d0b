"""Flights in wind: the bundled windy missions' plans flown in random gusts on the simulator.

Oracles: the spec itself (post-flight check at telemetry rate on the original spec), and
the tracking loop's L1 error bound ``push_m`` (``mission.wind``) for the flown deviation,
itself checked against a numerical integration of the loop's impulse response
(``tests/mission/test_mission_wind.py``). Above the bound the report names what broke.
A handful of seeds here; ``bench/wind.py`` flies >= 50 per mission.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from stl_preflight.config import Settings
from stl_preflight.mission import load_mission
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.mission.wind import push_m
from stl_preflight.stl.decompose import decompose
from stl_preflight.store import Store
from stl_preflight.tools.execute import execute_on_drone
from stl_preflight.tools.planning import plan_mission
from stl_preflight.vehicle.sim import Disturbance, SimBackend

WINDY = ["corridor-windy", "half-plane-windy"]


@pytest.fixture(scope="module")
def world(tmp_path_factory: pytest.TempPathFactory) -> tuple[Settings, Store, dict[str, str]]:
    settings = Settings.for_tests(Path(tmp_path_factory.mktemp("wind"))).replace(
        sim_time_scale=40.0, hold_before_land_s=0.3
    )
    store = Store(settings.db_path)
    plans: dict[str, str] = {}
    for name in WINDY:
        ex = next(e for e in load_mission(name).examples if e.name == "correct")
        res = plan_mission(ex.spec, name, time_limit_s=10.0, settings=settings, store=store)
        assert res.status == "planned" and res.plan_id is not None, res.message
        plans[name] = res.plan_id
    return settings, store, plans


@pytest.mark.parametrize("name", WINDY)
def test_plans_keep_the_wind_margin(
    name: str, world: tuple[Settings, Store, dict[str, str]]
) -> None:
    _, store, plans = world
    rec = store.get("plan", plans[name])
    veh = load_mission(name).vehicle
    # stored with the real vehicle (the loop spends the reserve on the wind) ...
    assert rec["mission"]["vehicle"]["max_accel"] == veh.max_accel
    # ... and planned with margin base + tracking error + push
    assert rec["min_margin"] == pytest.approx(0.05 + veh.tracking_error_m + push_m(veh))
    assert rec["robustness"] >= rec["min_margin"] - 1e-6


@pytest.mark.parametrize("seed", [0, 1])
@pytest.mark.parametrize("name", WINDY)
def test_flights_in_gusts_within_the_bound_satisfy_the_spec(
    name: str, seed: int, world: tuple[Settings, Store, dict[str, str]]
) -> None:
    settings, store, plans = world
    veh = load_mission(name).vehicle
    gusts = {"gust_mps": veh.disturbance, "seed": seed}  # WIND_TAU_S = 1 s: m/s == m/s^2
    r = execute_on_drone(
        plans[name], "sim", confirm=True, settings=settings, store=store, disturbance=gusts
    )
    assert r.status == "completed", r.message
    assert r.satisfied and r.complete and r.violated_ids == [], r.message
    err = r.telemetry.max_horizontal_error_m
    assert err is not None and 0.0 < err <= push_m(veh) + 1e-3
    assert r.telemetry.suggested_tracking_error_m == 0.0  # the wind bound covers it
    assert "covers it" in r.telemetry.calibration


@pytest.mark.parametrize("name", WINDY)
def test_wind_above_the_bound_names_the_violated_ids(
    name: str, world: tuple[Settings, Store, dict[str, str]]
) -> None:
    settings, store, plans = world
    m = load_mission(name)
    ex = next(e for e in m.examples if e.name == "correct")
    ids = {s.id for s in decompose(parse_for_mission(ex.spec, m), 1).subformulas}
    r = execute_on_drone(
        plans[name], "sim", confirm=True, settings=settings, store=store,
        disturbance={"wind_mps": [0.0, 1.5 * m.vehicle.max_accel]},
    )  # fmt: skip
    # 1.5x the vehicle's own acceleration bound (7.5x the declared disturbance): no
    # controller can hold the path, on any machine load (4x the bound, 0.8 m/s^2, could be
    # held well enough on a busy machine, whose slower sim loop flew it differently)
    assert r.satisfied is False and r.violated_ids
    assert {v for v in r.violated_ids if not v.startswith("map:")} <= ids
    assert "violated: " + ", ".join(r.violated_ids) in r.message
    # the calibration asks for more than was declared
    assert r.telemetry.suggested_tracking_error_m is not None
    assert r.telemetry.suggested_tracking_error_m > m.vehicle.tracking_error_m
    assert "too small" in r.telemetry.calibration


def test_gusts_stay_within_their_bound_and_repeat_with_the_seed() -> None:
    def draws(seed: int) -> list[tuple[float, float]]:
        sim = SimBackend(disturbance=Disturbance(gust_mps=0.3, gust_period_s=0.5, seed=seed))
        out = []
        for k in range(200):
            sim.t = k * 0.25
            out.append(sim._gust_now())
        return out

    a = draws(7)
    assert max(abs(complex(*g)) for g in a) <= 0.3 + 1e-12
    assert len(set(a)) > 50  # it changes
    assert a == draws(7) and a != draws(8)
