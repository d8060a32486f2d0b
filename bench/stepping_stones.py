"""Why stlpy's stepping-stones stays ~4-5x like for like: where HiGHS spends the time.

Run:  .venv/bin/python bench/stepping_stones.py [--time-limit 60] [--repeat 1] [--out PATH]
          [--family SEED ... [--family-stones 15] [--family-horizon 25]]

Issue 13 asks for planning >= 10x faster than stlpy's encoding on HiGHS on every stlpy
benchmark. On stepping-stones our planner answers ``infeasible`` (its stones do not
touch, so no continuous path stays on them; ``bench/planning.py``), so the comparison
that is left is like for like: our encoding of stlpy's own samples-only problem
(``build_problem(relaxed=True)``) against stlpy's (``bench/_support/stlpy_bridge``),
both ``max ρ`` with the margin 0.05, each as **one** HiGHS solve with the same options
(``mip_rel_gap`` 1e-4), so what differs is only the encoding. Rows:

* ``ours`` / ``stlpy``: HiGHS defaults; seconds, branch-and-bound nodes, LP iterations,
  and the time at which the solver held the optimum (primal) versus proved it;
* ``… pscost 2``: the same two models with ``mip_pscost_minreliable = 2`` (less strong
  branching): a solver setting moves both sides, so it is no encoding gain;
* ``ours, route stones only``: our model with the disjunction cut down to the stones of
  the shortest stone route from the start to the goal stone in the step graph at the
  optimum (stones ``i``, ``j`` adjacent when a sample may move from one to the other in
  one step with robustness ``ρ*``: Chebyshev gap ``+ 2ρ* <= 1``, the per-axis speed
  limit times the step). No sound pruning of the stones can leave fewer; the time it
  takes bounds from below what any such pruning could reach;
* ``ours, ceiling ρ* + 1e-3``: our model with the robustness variable's upper bound set
  just above the optimum (an oracle bound; the encoder's own ceiling is 0.5, a stone's
  half-width): what a perfect a-priori robustness bound (e.g. from reachability) buys.

``--family``: the same comparison (ours with defaults and with pscost 2, stlpy with
defaults) on other instances of the scenario (``bench/_support/scenarios.py``'s
``stepping_stones(t, stones, seed)``; 15 stones over 25 steps is stlpy's own size), so a
figure is not one instance's. About 8 minutes with ``--family 1 2 3 6`` on 2 cores.

Writes ``bench/results/stepping-stones.json`` and prints the table.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from collections import deque
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from _support import scenarios  # noqa: E402

from stl_preflight.mission.model import Mission  # noqa: E402
from stl_preflight.plan.model import MilpModel  # noqa: E402

GAP = 1e-4  # mip_rel_gap, as bench/planning.py
PSCOST = {"mip_pscost_minreliable": 2}


def _formula(stones: list[int], goal: int, horizon: int) -> str:
    on_any = " | ".join(f"s{i}" for i in stones)
    return f"G[0,{horizon}]({on_any}) & F[0,{horizon}](s{goal})"


def _our_model(m: Mission, formula: str) -> tuple[MilpModel, int]:
    """Our samples-only model of ``formula`` as "minimise −r"."""
    from planning import samples_problem

    prob = samples_problem(m, {"stl_formula": formula, "time_unit": "step"})
    cost = np.zeros(prob.model.num_cols)
    cost[prob.r_col] = -1.0
    return prob.model.with_cost(cost), prob.r_col


def _run(make: Any, options: dict[str, Any], limit: float, repeat: int) -> dict[str, Any]:
    """One HiGHS solve (best of ``repeat``) of the ``Highs`` that ``make(limit)`` loads."""
    from stl_preflight.plan.solve_highs import _run_released

    best: dict[str, Any] | None = None
    for _ in range(repeat):
        h = make(limit)
        for k, v in options.items():
            h.setOptionValue(k, v)
        found: list[float] = []
        t0 = time.perf_counter()
        h.cbMipImprovingSolution.subscribe(
            lambda e, found=found, t0=t0: found.append(time.perf_counter() - t0)
        )
        _run_released(h)
        wall = time.perf_counter() - t0
        info = h.getInfo()
        row = {
            "time_s": wall,
            "status": h.getModelStatus().name,
            "robustness": -info.objective_function_value
            if info.primal_solution_status == 2
            else None,
            "nodes": int(info.mip_node_count),
            "lp_iterations": int(info.simplex_iteration_count),
            "last_improvement_s": found[-1] if found else None,
        }
        if best is None or wall < best["time_s"]:
            best = row
    assert best is not None
    return best


def _ours(model: MilpModel) -> Any:
    """``make`` for :func:`_run`: our model, passed as the planner passes it."""
    from stl_preflight.plan.solve_highs import _prepared

    return lambda limit: _prepared(
        model, time_limit_s=limit, mip_gap=GAP, threads=0, start=None, first_solution=False
    )


def _mps(path: str) -> Any:
    """``make`` for :func:`_run`: stlpy's model from its MPS file, the same options."""
    from planning import mps_highs

    return lambda limit: mps_highs(path, limit)


def _route(m: Mission, rho: float, goal: int) -> list[int]:
    """Stones (1-based) of the fewest-hop route from a stone holding the start to the
    goal stone, stones adjacent when their Chebyshev gap + 2ρ <= the one-step per-axis
    displacement bound ``max_speed · time_step_s``."""
    boxes = [r.box for r in m.regions]
    reach = m.vehicle.max_speed * m.time_step_s

    def gap(a: Any, b: Any) -> float:
        return max(0.0, b[0] - a[1], a[0] - b[1], b[2] - a[3], a[2] - b[3])

    sx, sy = m.start.x, m.start.y
    first = [
        i
        for i, b in enumerate(boxes)
        if b[0] + rho <= sx <= b[1] - rho and b[2] + rho <= sy <= b[3] - rho
    ]
    prev: dict[int, int | None] = {i: None for i in first}
    todo = deque(first)
    while todo:
        i = todo.popleft()
        for j in range(len(boxes)):
            if j not in prev and gap(boxes[i], boxes[j]) + 2 * rho <= reach + 1e-9:
                prev[j] = i
                todo.append(j)
    if goal - 1 not in prev:
        raise SystemExit(f"no stone route to s{goal} at robustness {rho}")
    out, k = [], goal - 1
    while k is not None:
        out.append(k + 1)
        k = prev[k]
    return out[::-1]


def _family_row(seed: int, stones: int, horizon: int, limit: float, repeat: int) -> dict[str, Any]:
    """Ours (defaults, pscost 2) and stlpy on one stepping-stones instance."""
    from planning import _stlpy_model

    sc = scenarios.stepping_stones(t=horizon, stones=stones, seed=seed)
    model, _ = _our_model(sc.mission, sc.spec["stl_formula"])  # the formula stlpy gets
    print(f"… family seed {seed}", file=sys.stderr, flush=True)
    row: dict[str, Any] = {"seed": seed, "stones": stones, "steps": horizon}
    row["ours"] = _run(_ours(model), {}, limit, repeat)
    row["ours pscost 2"] = _run(_ours(model), PSCOST, limit, repeat)
    with tempfile.TemporaryDirectory() as tmp:
        mps = os.path.join(tmp, "stlpy.mps")
        gm, _ = _stlpy_model(sc.mission, sc.spec, None)
        gm.write(mps)
        row["stlpy"] = _run(_mps(mps), {}, limit, repeat)
    return row


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "bench" / "results" / "stepping-stones.json"))
    ap.add_argument(
        "--family",
        type=int,
        nargs="*",
        default=[],
        metavar="SEED",
        help="also compare ours (defaults and pscost 2) with stlpy on the stepping-stones "
        "instances of these seeds at --family-stones stones and --family-horizon steps",
    )
    ap.add_argument("--family-stones", type=int, default=15, help="default 15 (stlpy's own)")
    ap.add_argument("--family-horizon", type=int, default=25)
    args = ap.parse_args(argv)
    try:
        import gurobipy  # noqa: F401
        from _support.stlpy_bridge import stlpy_micp  # noqa: F401
    except ImportError as exc:
        print(f"needs the dev extra (stlpy) and gurobipy: {exc}", file=sys.stderr)
        return 2
    from planning import MARGIN, _stlpy_model

    sc = scenarios.stepping_stones()
    m, horizon = sc.mission, sc.horizon
    stones = len(m.regions)
    ours, r_col = _our_model(m, sc.spec["stl_formula"])  # the formula stlpy gets
    rows: dict[str, dict[str, Any]] = {}
    print("… ours", file=sys.stderr, flush=True)
    rows["ours"] = _run(_ours(ours), {}, args.time_limit, args.repeat)
    rho = rows["ours"]["robustness"]
    with tempfile.TemporaryDirectory() as tmp:
        mps = os.path.join(tmp, "stlpy.mps")
        gm, _ = _stlpy_model(m, sc.spec, None)
        gm.write(mps)
        for key, opts in (("stlpy", {}), ("stlpy pscost 2", PSCOST)):
            print(f"… {key}", file=sys.stderr, flush=True)
            rows[key] = _run(_mps(mps), opts, args.time_limit, args.repeat)
    print("… ours pscost 2", file=sys.stderr, flush=True)
    rows["ours pscost 2"] = _run(_ours(ours), PSCOST, args.time_limit, args.repeat)
    route = _route(m, rho, stones)
    cut, _ = _our_model(m, _formula(route, stones, horizon))
    print(f"… ours, route stones only {route}", file=sys.stderr, flush=True)
    rows["ours, route stones only"] = _run(_ours(cut), {}, args.time_limit, args.repeat)
    hi = ours.col_hi.copy()
    hi[r_col] = rho + 1e-3
    capped = ours.with_col_bounds(np.array([r_col]), ours.col_lo[[r_col]], hi[[r_col]])
    print("… ours, ceiling", file=sys.stderr, flush=True)
    rows["ours, ceiling ρ* + 1e-3"] = _run(_ours(capped), {}, args.time_limit, args.repeat)

    base = rows["stlpy"]["time_s"]
    head = (
        f"{'model (one HiGHS solve, max ρ)':32s} {'s':>6s} {'stlpy/this':>10s} {'nodes':>6s} "
        f"{'LP iters':>8s} {'optimum held at s':>17s} {'ρ':>7s}"
    )
    lines = [head, "-" * len(head)]
    for key, r in rows.items():
        held = r["last_improvement_s"]
        lines.append(
            f"{key:32s} {r['time_s']:6.2f} {base / r['time_s']:9.1f}x {r['nodes']:6d} "
            f"{r['lp_iterations']:8d} {'n/a' if held is None else f'{held:.2f}':>17s} "
            f"{r['robustness']:7.4f}"
        )
    lines.append(
        f"route: stones {route} (the fewest-hop stone route at ρ* = {rho:.4f}); "
        f"stlpy/this uses the default-options stlpy time; pscost 2: mip_pscost_minreliable = 2"
    )
    family = [
        _family_row(seed, args.family_stones, args.family_horizon, args.time_limit, args.repeat)
        for seed in args.family
    ]
    if family:
        sub = (
            f"{'seed':>4s} {'stones':>6s} {'steps':>5s} | {'ours s':>7s} {'nodes':>6s} "
            f"{'pscost 2 s':>10s} {'nodes':>6s} | {'stlpy s':>7s} {'nodes':>6s} {'status':>11s} "
            f"| {'stlpy/ours':>10s}"
        )
        lines += ["", sub, "-" * len(sub)]
        for f in family:
            o, p, st = f["ours"], f["ours pscost 2"], f["stlpy"]
            lines.append(
                f"{f['seed']:4d} {f['stones']:6d} {f['steps']:5d} | {o['time_s']:7.2f} "
                f"{o['nodes']:6d} {p['time_s']:10.2f} {p['nodes']:6d} | {st['time_s']:7.2f} "
                f"{st['nodes']:6d} {st['status']:>11s} | {st['time_s'] / o['time_s']:9.1f}x"
                + (" (stlpy at the limit)" if st["status"] == "kTimeLimit" else "")
            )
    table = "\n".join(lines)
    print(table)
    doc = {
        "meta": {
            "python": platform.python_version(),
            "cpus": os.cpu_count(),
            "time_limit_s": args.time_limit,
            "repeat": args.repeat,
            "margin": MARGIN,
            "load_average": os.getloadavg(),
        },
        "rows": rows,
        "route": route,
        "family": family,
        "table": table,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(doc, indent=1))
    print(f"wrote {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
