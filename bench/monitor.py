"""Benchmark: the continuous-path monitor vs the sampled one, and vs brute-force density.

For each case, a plan (the school-bus spec of issue 10 planned with each objective by
the planner of this branch) is judged three ways:

* **sampled** — ``stl.robustness`` at the mission steps (the old verifier);
* **continuous** — ``mission.pathcheck.check_path`` (exact for linear predicates);
* **dense** — the sampled monitor on the ZOH curve evaluated at ``--dense`` points per
  step (a brute-force baseline: it approaches the continuous value from above, with an
  error of at most ``max speed × step / (2 · dense)`` for unit-normal predicates).

The table shows each verdict and time (median of ``--repeat`` runs); a last row times the
post-flight size (30 minutes of telemetry at 20 Hz, 36,001 samples). The continuous value
must be ``<=`` the dense one and within its grid error; the run exits 1 otherwise.

    .venv/bin/python bench/monitor.py [--dense 2000] [--repeat 5]

writes bench/results/monitor.json.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission
from stl_preflight.mission.pathcheck import check_path, map_constraints
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.plan.planner import plan_path, plan_pieces
from stl_preflight.stl.ast import Always, And, Formula, Interval
from stl_preflight.stl.robustness import robustness_at

SPEC = {
    "stl_formula": "G[0,60](!o1 & !o2 & !o3 & !school) & F[0,60](g1) & F[0,60](g2) & F[60,60](start)",
    "atomic_predicates": {},
}


def _timed(fn: Any, repeat: int) -> tuple[Any, float]:
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return out, statistics.median(times)


OBJECTIVES = ("min_effort", "max_robustness", "earliest")


def case(m: Mission, formula: Formula, objective: str, dense: int, repeat: int) -> dict[str, Any]:
    """One plan judged sampled, continuous and dense (module docstring)."""
    attempt = plan_pieces(
        [("s", formula)],
        m,
        check=formula,
        objective=objective,
        time_limit_s=20,
        margin=0.05,
        mip_gap=1e-4,
        threads=0,
    )
    if attempt.x is None:
        return {"case": objective, "status": attempt.status}
    prob, x = attempt.problem, attempt.x
    traj = plan_path(prob, x, m)
    constraints = map_constraints(m, traj.last_step)
    whole: Formula = And((formula, *(f for _, f in constraints)))
    steps = prob.signals(x)
    sampled, t_s = _timed(
        lambda: robustness_at(whole, steps, horizon_steps=m.horizon_steps), repeat
    )
    cont, t_c = _timed(lambda: check_path(formula, "step", m, traj), repeat)
    t_dense = np.arange(traj.last_step * dense + 1) * (m.time_step_s / dense)
    sig = traj.at(t_dense)

    def brute() -> float:
        """The sampled monitor on a clock ``dense`` times finer (windows scaled alike)."""
        worst = float("inf")
        for _, f in constraints:
            if not isinstance(f, Always) or f.interval.hi is None:
                raise TypeError(f"map constraint {f!r} is not a closed G window")
            fine = Always(Interval(f.interval.lo * dense, f.interval.hi * dense), f.arg)
            worst = min(worst, robustness_at(fine, sig, horizon_steps=t_dense.shape[0] - 1))
        return worst

    value, t_d = _timed(brute, 1)
    v = traj.step_signals()
    speed = float(np.max(np.hypot(v["vx"], v["vy"])))
    grid_err = speed * (m.time_step_s / dense) / 2 + 1e-9
    ok = cont.map_robustness <= value + 1e-9 and value - cont.map_robustness <= grid_err
    return {
        "case": objective,
        "status": attempt.status,
        "verified": attempt.verified,
        "sampled_rho": round(sampled, 4),
        "continuous_spec_rho": round(cont.robustness, 4),
        "continuous_map_rho": round(cont.map_robustness, 4),
        "worst_map": cont.worst_map,
        "dense_map_rho": round(value, 4),
        "dense_grid_error": round(grid_err, 5),
        "sampled_s": round(t_s, 5),
        "continuous_s": round(t_c, 5),
        "dense_s": round(t_d, 4),
        "agree": ok,
    }


def telemetry_case(m: Mission, formula: Formula, repeat: int) -> dict[str, Any]:
    """The post-flight size: 30 minutes of telemetry at 20 Hz (a seeded random walk)."""
    from stl_preflight.stl.continuous import Trajectory

    n = 36001
    t = np.arange(n) * 0.05
    rng = np.random.default_rng(0)
    x = np.clip(5 + np.cumsum(rng.normal(0, 0.01, n)), 0, 10)
    y = np.clip(5 + np.cumsum(rng.normal(0, 0.01, n)), 0, 10)
    values = {"x": x, "y": y, "vx": np.gradient(x, t), "vy": np.gradient(y, t)}
    traj = Trajectory.piecewise_linear(t, values, step_s=m.time_step_s)
    cont, t_c = _timed(lambda: check_path(formula, "step", m, traj), repeat)
    return {
        "case": "telemetry 30 min @ 20 Hz",
        "continuous_spec_rho": round(cont.robustness, 4),
        "continuous_map_rho": round(cont.map_robustness, 4),
        "continuous_s": round(t_c, 4),
    }


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--dense", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    m = load_mission("school-bus")
    spec = parse_for_mission(SPEC, m)
    rows = [case(m, spec.formula, objective, args.dense, args.repeat) for objective in OBJECTIVES]
    bad = any(r.get("agree") is False for r in rows)
    rows.append(telemetry_case(m, spec.formula, max(1, args.repeat // 2)))
    head = list(rows[0])
    print(" | ".join(head))
    for r in rows:
        print(" | ".join(str(r.get(k, "")) for k in head))
    out = Path(__file__).parent / "results" / "monitor.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps({"dense": args.dense, "rows": rows}, indent=2))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
