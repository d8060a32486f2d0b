"""Benchmark: the bundled windy missions' plans flown in random gusts, Monte Carlo.

Per windy mission: plan its ``correct`` example once (``plan_mission``: the wind reserve and
margins of ``stl_preflight.mission.wind``), then fly it ``--flights`` times on the simulator
(``execute_on_drone``, post-flight check at telemetry rate on the original spec):

* **within the bound**: gusts redrawn every second uniformly in the disc of radius
  ``vehicle.disturbance`` (m/s² for the double integrator: ``WIND_TAU_S = 1 s``), one seed
  per flight. Every flight must satisfy the spec, and its horizontal tracking
  error must stay within the loop's bound ``push_m``; otherwise the run exits with status 1.
  Every flight must also complete: the simulator flies in lockstep with the flight worker
  (``stl_preflight.vehicle.clock``), so a loaded machine cannot abort a flight through
  stale telemetry, and an abort here is a failure, not noise (no reruns).
* **above the bound**: gusts of ``--over`` times the bound (a handful of flights): reported
  (how many still satisfy the spec, which IDs broke), not failed. The default, 10×, is
  where the post-flight reports name violated IDs on every flight; at 4× the plans' margins
  still hold (2026-12-22: 5 of 5 satisfied on each mission, tracking errors 0.15-0.59 m).

    .venv/bin/python bench/wind.py [--flights 50] [--over 10] [--over-flights 5]

prints a table and writes bench/results/wind.json.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT.parent))

from stl_preflight.config import Settings  # noqa: E402
from stl_preflight.mission import load_mission  # noqa: E402
from stl_preflight.mission.wind import push_m  # noqa: E402
from stl_preflight.store import Store  # noqa: E402
from stl_preflight.tools.execute import execute_on_drone  # noqa: E402
from stl_preflight.tools.planning import plan_mission  # noqa: E402

MISSIONS = ("corridor-windy", "half-plane-windy")


def fly(plan_id: str, gusts: dict[str, Any], settings: Settings, store: Store) -> dict[str, Any]:
    """One flight on the simulator (unpaced, in lockstep) and what its report says."""
    r = execute_on_drone(
        plan_id, "sim", confirm=True, settings=settings, store=store, disturbance=gusts
    )
    return {
        "status": r.status,
        "message": r.message if r.status != "completed" else None,
        "satisfied": bool(r.satisfied),
        "robustness": r.robustness,
        "violated": list(r.violated_ids),
        "error_m": r.telemetry.max_horizontal_error_m,
        "suggested_tracking_error_m": r.telemetry.suggested_tracking_error_m,
    }


def run(name: str, flights: int, over: float, over_flights: int, data: Path) -> dict[str, Any]:
    settings = Settings.for_tests(data / name).replace(sim_time_scale=0.0, hold_before_land_s=0.3)
    store = Store(settings.db_path)
    m = load_mission(name)
    ex = next(e for e in m.examples if e.name == "correct")
    t = time.perf_counter()
    plan = plan_mission(ex.spec, name, time_limit_s=20.0, settings=settings, store=store)
    plan_s = time.perf_counter() - t
    if plan.plan_id is None:
        raise SystemExit(f"{name}: no plan ({plan.message})")
    d = m.vehicle.disturbance
    t = time.perf_counter()
    within = [
        fly(plan.plan_id, {"gust_mps": d, "seed": s}, settings, store) for s in range(flights)
    ]
    fly_s = time.perf_counter() - t
    above = [
        fly(plan.plan_id, {"gust_mps": over * d, "seed": 1000 + s}, settings, store)
        for s in range(over_flights)
    ]
    errs = [f["error_m"] for f in within if f["error_m"] is not None and f["status"] == "completed"]
    return {
        "mission": name,
        "disturbance": d,
        "tracking_error_m": m.vehicle.tracking_error_m,
        "push_bound_m": push_m(m.vehicle),
        "plan_margin": plan.min_margin,
        "plan_robustness": plan.robustness,
        "plan_s": round(plan_s, 2),
        "flights": flights,
        "satisfied": sum(f["satisfied"] for f in within),
        "completed": sum(f["status"] == "completed" for f in within),
        "min_flown_robustness": min(f["robustness"] for f in within if f["robustness"] is not None),
        "max_error_m": max(errs),
        "seconds_per_flight": round(fly_s / max(flights, 1), 3),
        "over_factor": over,
        "over_flights": over_flights,
        "over_satisfied": sum(f["satisfied"] for f in above),
        "over_violated": dict(Counter(v for f in above for v in f["violated"])),
        "within": within,
        "above": above,
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--flights", type=int, default=50)
    ap.add_argument("--over", type=float, default=10.0)
    ap.add_argument("--over-flights", type=int, default=5)
    ap.add_argument("--missions", default=",".join(MISSIONS))
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.missions.split(","):
            rows.append(run(name, args.flights, args.over, args.over_flights, Path(tmp)))
    print(f"{'mission':<18}{'D':>5}{'margin':>8}{'flights':>8}{'ok':>5}{'min rho':>9}"
          f"{'max err':>9}{'bound':>7}{'s/flight':>9}   above the bound (x{args.over:g})")  # fmt: skip
    bad = []
    for r in rows:
        print(f"{r['mission']:<18}{r['disturbance']:>5g}{r['plan_margin']:>8.3f}{r['flights']:>8}"
              f"{r['satisfied']:>5}{r['min_flown_robustness']:>9.3f}{r['max_error_m']:>9.4f}"
              f"{r['push_bound_m']:>7.3f}{r['seconds_per_flight']:>9.2f}   "
              f"{r['over_satisfied']}/{r['over_flights']} satisfied; violated {r['over_violated']}")  # fmt: skip
        if r["satisfied"] < r["flights"] or r["max_error_m"] > r["push_bound_m"] + 1e-3:
            bad.append(r["mission"])
    out = ROOT / "results" / "wind.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = f"bench/wind.py --flights {args.flights} --over {args.over:g} --over-flights {args.over_flights}"
    out.write_text(json.dumps({"command": cmd, "rows": rows}, indent=2))
    print(f"wrote {out}")
    if bad:
        raise SystemExit(
            f"flights within the bound broke the spec, did not complete or passed the error bound: {bad}"
        )


if __name__ == "__main__":
    main()
