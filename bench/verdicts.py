"""Benchmark: are check_feasibility's verdicts right? Random missions against a geometric oracle.

Random planar single-integrator missions (``speed_limit: norm``): a 10 x 10 m workspace,
0-4 box obstacles, a start outside them, a box goal clear of them, and a reach piece
``F[a,b] goal`` (``--until``: ``(!o1 & ... ) U[a,b] goal`` with the obstacles also written
in the spec). Each is checked by ``check_feasibility`` (level 0, per piece, no joint check)
and by an **independent oracle** written here:

* the true answer is ``L <= v·b·Δt`` for ``L`` the length of the shortest path from the
  start to the goal avoiding the obstacles' interiors (the vehicle may wait; obstacles are
  static);
* ``L`` is bracketed by a corner-graph search that shares no code with the product: nodes
  are the start and the box corners inside the workspace, edges are segments tested
  against each open box with the slab method on the box's own coordinates, distances by
  ``scipy.sparse.csgraph.dijkstra``. Then ``L_low = min_u d(u) + dist(u, goal)`` (the
  last leg of any path starts at its last bend ``u``: a lower bound even if that leg were
  blocked) and ``L_up = min_u d(u) + |u - q|`` over goal boundary samples ``q`` (every
  ``--sample-m``) and the goal's corners with a free segment ``u → q`` (a real path);
* the oracle says infeasible when ``L_low > v·T``, feasible when ``L_up < v·T``, and
  nothing when the bracket straddles ``v·T`` (such cases are left out and counted).

Reported: wrong conclusive verdicts (product infeasible where the oracle says feasible, or
product feasible where it says infeasible — must be 0), the decided rate (not marginal)
of the cases whose distance ratio ``L / (v·T)`` is more than 10 % from 1 (target >= 95 %),
and the marginal rate of those within 10 %. ``--grid`` runs the grid alone
(``Settings.reach_exact=False``) as a second arm: the grid's own soundness and its price.

``--grid-errors`` instead measures the grid's value error against closed forms (no
obstacles, box targets at 0°/22.5°/45°, distances 1.5-20 m, at the decision boundary):
the measurement behind ``reach/verdicts.py``'s tolerance.

    .venv/bin/python bench/verdicts.py [--cases N] [--seed S] [--grid] [--until]
    .venv/bin/python bench/verdicts.py --grid-errors [--spacing 0.1]

writes bench/results/verdicts.json (``--grid-errors``: verdicts-grid-errors-SPACING.json).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT.parent))

from stl_preflight.config import Settings  # noqa: E402
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace  # noqa: E402
from stl_preflight.tools.feasibility import check_feasibility  # noqa: E402

W = 10.0
Box = tuple[float, float, float, float]  # x0, x1, y0, y1


# --------------------------------------------------------------------------- the oracle


def _seg_hits_open_box(p: np.ndarray, q: np.ndarray, b: Box, eps: float = 1e-9) -> bool:
    """Does the segment p→q pass through the open box b (slab method)?"""
    t0, t1 = 0.0, 1.0
    d = q - p
    for axis, (lo, hi) in enumerate(((b[0], b[1]), (b[2], b[3]))):
        if abs(d[axis]) < 1e-15:
            if not (lo + eps < p[axis] < hi - eps):
                return False
            continue
        a = (lo + eps - p[axis]) / d[axis]
        c = (hi - eps - p[axis]) / d[axis]
        t0, t1 = max(t0, min(a, c)), min(t1, max(a, c))
        if t0 >= t1:
            return False
    return t0 < t1


def _free(p: np.ndarray, q: np.ndarray, boxes: list[Box]) -> bool:
    return not any(_seg_hits_open_box(p, q, b) for b in boxes)


def _inside_open(p: np.ndarray, b: Box) -> bool:
    return b[0] < p[0] < b[1] and b[2] < p[1] < b[3]


def _box_dist(p: np.ndarray, b: Box) -> float:
    dx = max(b[0] - p[0], 0.0, p[0] - b[1])
    dy = max(b[2] - p[1], 0.0, p[1] - b[3])
    return math.hypot(dx, dy)


def oracle_bracket(
    start: np.ndarray, goal: Box, boxes: list[Box], sample_m: float
) -> tuple[float, float]:
    """``(L_low, L_up)`` around the shortest path length (module doc)."""
    if _box_dist(start, goal) == 0.0:
        return 0.0, 0.0
    nodes = [start]
    for b in boxes:
        for c in ((b[0], b[2]), (b[1], b[2]), (b[1], b[3]), (b[0], b[3])):
            v = np.array(c, dtype=float)
            if 0 <= v[0] <= W and 0 <= v[1] <= W and not any(_inside_open(v, o) for o in boxes):
                nodes.append(v)
    n = len(nodes)
    rows, cols, vals = [], [], []
    for i in range(n):
        for j in range(i + 1, n):
            if _free(nodes[i], nodes[j], boxes):
                d = float(np.hypot(*(nodes[i] - nodes[j])))
                rows += [i, j]
                cols += [j, i]
                vals += [max(d, 1e-12), max(d, 1e-12)]
    graph = csr_matrix((vals, (rows, cols)), shape=(n, n))
    dist = dijkstra(graph, directed=False, indices=0)
    low = min(dist[i] + _box_dist(nodes[i], goal) for i in range(n) if np.isfinite(dist[i]))
    samples = []
    for x0, y0, x1, y1 in ((goal[0], goal[2], goal[1], goal[2]), (goal[1], goal[2], goal[1], goal[3]),
                           (goal[1], goal[3], goal[0], goal[3]), (goal[0], goal[3], goal[0], goal[2])):  # fmt: skip
        k = max(1, math.ceil(math.hypot(x1 - x0, y1 - y0) / sample_m))
        samples += [
            np.array([x0 + (x1 - x0) * t, y0 + (y1 - y0) * t]) for t in np.linspace(0, 1, k + 1)
        ]
    up = math.inf
    for i in range(n):
        if not np.isfinite(dist[i]):
            continue
        # the exact nearest point first (the usual last leg), then the samples
        near = np.clip(nodes[i], [goal[0], goal[2]], [goal[1], goal[3]])
        for q in [near, *samples]:
            leg = float(np.hypot(*(q - nodes[i])))
            if dist[i] + leg < up and _free(nodes[i], q, boxes):
                up = dist[i] + leg
    return float(low), float(up)


# --------------------------------------------------------------------------- random cases


@dataclass
class Case:
    start: tuple[float, float]
    goal: Box
    boxes: list[Box]
    a: int
    b: int
    speed: float


def _overlap(p: Box, q: Box, pad: float = 0.0) -> bool:
    return p[0] - pad < q[1] and q[0] - pad < p[1] and p[2] - pad < q[3] and q[2] - pad < p[3]


def random_case(rng: np.random.Generator) -> Case:
    boxes: list[Box] = []
    for _ in range(int(rng.integers(0, 5))):
        w, h = rng.uniform(0.5, 4.0, size=2)
        x, y = rng.uniform(0, W - w), rng.uniform(0, W - h)
        boxes.append((float(x), float(x + w), float(y), float(y + h)))  # no exact touching
    while True:
        g = rng.uniform(0.4, 1.5)
        gx, gy = rng.uniform(0, W - g, size=2)
        goal = (round(gx, 2), round(gx + g, 2), round(gy, 2), round(gy + g, 2))
        if not any(_overlap(goal, b, 0.05) for b in boxes):
            break
    while True:
        s = rng.uniform(0.2, W - 0.2, size=2)
        if (
            not any(_overlap((s[0], s[0], s[1], s[1]), b, 0.1) for b in boxes)
            and _box_dist(s, goal) > 0.3
        ):
            break
    speed = float(rng.choice([0.5, 1.0]))
    b = int(rng.integers(2, 31))
    a = int(rng.integers(0, b // 2 + 1))
    return Case((round(float(s[0]), 2), round(float(s[1]), 2)), goal, boxes, a, b, speed)


def mission_of(c: Case) -> Mission:
    regions = [Region(name="goal", box=c.goal, role="goal")]
    regions += [Region(name=f"o{i + 1}", box=b, role="obstacle") for i, b in enumerate(c.boxes)]
    return Mission(
        name="random", workspace=Workspace(x=(0, W), y=(0, W)), time_step_s=1.0,
        horizon_steps=max(c.b, 1), vehicle=Vehicle(model="single_integrator", max_speed=c.speed),
        start=Start(x=c.start[0], y=c.start[1]), regions=tuple(regions),
    )  # fmt: skip


def formula_of(c: Case, until: bool) -> str:
    if until and c.boxes:
        avoid = " & ".join(f"!o{i + 1}" for i in range(len(c.boxes)))
        return f"({avoid}) U[{c.a},{c.b}] goal"
    return f"F[{c.a},{c.b}] goal"


# --------------------------------------------------------------------------- runs


def run(args: argparse.Namespace) -> dict[str, Any]:
    rng = np.random.default_rng(args.seed)
    settings = Settings.for_tests(Path(tempfile.mkdtemp(prefix="verdicts-"))).replace(
        joint_check=False, reach_spacing_m=args.spacing, reach_exact=not args.grid,
        max_grid_points=2_000_000,
    )  # fmt: skip
    rows = []
    t_all = time.perf_counter()
    for i in range(args.cases):
        c = random_case(rng)
        low, up = oracle_bracket(np.array(c.start), c.goal, c.boxes, args.sample_m)
        reach = c.speed * c.b
        oracle = "infeasible" if low > reach else "feasible" if up < reach else "undecided"
        t0 = time.perf_counter()
        report = check_feasibility({"stl_formula": formula_of(c, args.until)}, mission_of(c),
                                   level=0, settings=settings, pictures="none")  # fmt: skip
        p = report.subformulas[0]
        ratio = (0.5 * (low + up)) / reach if math.isfinite(up) else math.inf
        wrong = (p.verdict == "infeasible" and oracle == "feasible") or (
            p.verdict == "feasible" and oracle == "infeasible"
        )
        rows.append({
            "i": i, "formula": formula_of(c, args.until), "start": c.start, "goal": c.goal,
            "boxes": c.boxes, "speed": c.speed, "L_low": low, "L_up": up if math.isfinite(up) else None,
            "reach_m": reach, "ratio": ratio if math.isfinite(ratio) else None, "oracle": oracle,
            "verdict": p.verdict, "conclusive": p.conclusive, "method": p.method, "wrong": wrong,
            "seconds": round(time.perf_counter() - t0, 4),
        })  # fmt: skip
        if wrong:
            print(f"WRONG case {i}: {rows[-1]}", flush=True)
    judged = [r for r in rows if r["oracle"] != "undecided"]
    far = [r for r in judged if r["ratio"] is None or abs(r["ratio"] - 1.0) > 0.1]
    near = [r for r in judged if r["ratio"] is not None and abs(r["ratio"] - 1.0) <= 0.1]
    decided_far = sum(r["verdict"] != "marginal" for r in far)
    marginal_near = sum(r["verdict"] == "marginal" for r in near)
    methods: dict[str, int] = {}
    for r in rows:
        methods[r["method"]] = methods.get(r["method"], 0) + 1
    summary = {
        "cases": len(rows),
        "oracle_undecided": len(rows) - len(judged),
        "wrong_conclusive": sum(r["wrong"] for r in rows),
        "far_cases": len(far),
        "decided_far_rate": decided_far / len(far) if far else None,
        "near_cases": len(near),
        "marginal_near_rate": marginal_near / len(near) if near else None,
        "methods": methods,
        "seconds": round(time.perf_counter() - t_all, 2),
    }
    # the file keeps the cases that matter (near the boundary, undecided by the oracle, or
    # wrong); the summary counts all of them
    kept = [r for r in rows if r["wrong"] or r["oracle"] == "undecided" or r in near]
    return {
        "summary": summary,
        "rows_kept": "near the boundary, oracle-undecided or wrong",
        "rows": kept,
    }


def grid_errors(args: argparse.Namespace) -> dict[str, Any]:
    """The grid value against the closed form at the decision boundary (no obstacles)."""

    def true_v(x0: np.ndarray, box: Box, r: float) -> float:
        # smallest s with dist2(x0, box grown by s) <= r; h = max(lo - x, x - hi, ...) = L-inf
        lo, hi = -5.0, 100.0
        for _ in range(80):
            s = 0.5 * (lo + hi)
            grown = (box[0] - s, box[1] + s, box[2] - s, box[3] + s)
            ok = grown[0] <= grown[1] and _box_dist(x0, grown) <= r
            lo, hi = (lo, s) if ok else (s, hi)
        return hi

    settings = Settings.for_tests(Path(tempfile.mkdtemp(prefix="verdicts-"))).replace(
        joint_check=False,
        reach_exact=False,
        reach_spacing_m=args.spacing,
        max_grid_points=4_000_000,
    )
    rows = []
    for width, dists in ((8.0, (1.5, 3.0, 6.0)), (24.0, (10.0, 20.0))):
        for ang in (0.0, 22.5, 45.0):
            for d in dists:
                x0 = np.array([1.0, 1.0])
                c = x0 + d * np.array([math.cos(math.radians(ang)), math.sin(math.radians(ang))])
                box = (round(c[0], 3), round(c[0] + 1, 3), round(c[1], 3), round(c[1] + 1, 3))
                for frac in (0.8, 0.95, 1.0):
                    t = round(d * frac, 1)
                    m = Mission(name="errors", workspace=Workspace(x=(0, width), y=(0, width)),
                                time_step_s=0.1, horizon_steps=400,
                                vehicle=Vehicle(model="single_integrator", max_speed=1.0),
                                start=Start(x=1.0, y=1.0), regions=(Region(name="goal", box=box, role="goal"),))  # fmt: skip
                    rep = check_feasibility({"stl_formula": f"F[0,{t}] goal", "time_unit": "s"}, m,
                                            level=0, settings=settings, pictures="none")  # fmt: skip
                    p = rep.subformulas[0]
                    tv = true_v(x0, box, t)
                    assert p.value_at_start is not None and p.tolerance is not None
                    err = p.value_at_start - tv
                    rows.append({"angle": ang, "distance": d, "T": t, "grid": p.value_at_start,
                                 "true": tv, "error": err, "tolerance": p.tolerance,
                                 "const": err / math.sqrt(args.spacing * (t + 1.0))})  # fmt: skip
                    print(f"angle {ang:4.1f} D {d:4.1f} T {t:5.2f}: grid {p.value_at_start:+.3f} "
                          f"true {tv:+.3f} error {err:+.3f} tol {p.tolerance:.3f} "
                          f"const {rows[-1]['const']:+.3f}", flush=True)  # fmt: skip
    worst = max(r["const"] for r in rows)
    return {"summary": {"spacing_m": args.spacing, "worst_const": worst,
                        "min_error": min(r["error"] for r in rows),
                        "tolerance_exceeded": sum(r["error"] > r["tolerance"] for r in rows)},
            "rows": rows}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--seed", type=int, default=10)
    ap.add_argument("--spacing", type=float, default=0.1, help="Settings.reach_spacing_m")
    ap.add_argument("--sample-m", type=float, default=0.02, help="oracle: goal boundary samples")
    ap.add_argument("--grid", action="store_true", help="the grid alone (reach_exact=False)")
    ap.add_argument("--until", action="store_true", help="(!o1 & ...) U[a,b] goal pieces")
    ap.add_argument("--grid-errors", action="store_true")
    args = ap.parse_args()
    if args.grid_errors:
        out = grid_errors(args)
        name = f"verdicts-grid-errors-{args.spacing:g}.json"
    else:
        out = run(args)
        name = (
            "verdicts" + ("-grid" if args.grid else "") + ("-until" if args.until else "") + ".json"
        )
    out["command"] = "bench/verdicts.py " + " ".join(sys.argv[1:])
    (ROOT / "results").mkdir(exist_ok=True)
    (ROOT / "results" / name).write_text(json.dumps(out, indent=1) + "\n")
    print(json.dumps(out["summary"], indent=1))
    if not args.grid_errors and out["summary"]["wrong_conclusive"]:
        sys.exit(1)


if __name__ == "__main__":
    main()
