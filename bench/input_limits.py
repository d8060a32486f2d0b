"""Input-limits benchmark: how fast the core answers the hostile inputs of issue 18.

Run:  .venv/bin/python bench/input_limits.py [--out PATH]

Two tables, one run, same machine:

* ``doubling``: predicates ``p_i = "p_{i+1} & p_{i+1}"`` (n entries) under ``G[0,5] p0``.
  Side by side: the baseline, one walk over the *expanded* tree (what every pass did
  before the budgets: ``stl.ast.walk``, which visits 2^n copies), and ours,
  ``parse_spec`` with its DAG measure (which refuses above ``max_formula_nodes`` with the
  exact expanded size). The baseline is run only while it takes under ~10 s.
* ``cases``: each hostile input of issue 18 through the tool function, with what it
  answers (the error class and the setting it names) and the wall time.

Writes ``bench/results/input_limits.json``. Timings on a shared machine are noisy.
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from stl_preflight.config import Settings
from stl_preflight.errors import PreflightError
from stl_preflight.mission.loader import dump_mission, load_mission
from stl_preflight.stl.ast import walk
from stl_preflight.stl.parser import parse_spec
from stl_preflight.tools.decompose import decompose_stl
from stl_preflight.tools.missions import describe_mission


def _doubling(n: int) -> dict[str, Any]:
    preds = {f"p{i}": f"p{i + 1} & p{i + 1}" for i in range(n)}
    preds[f"p{n}"] = "x >= 1"
    return {"stl_formula": "G[0,5] p0", "atomic_predicates": preds}


def _timed(fn: Callable[[], object]) -> tuple[float, str]:
    t0 = time.perf_counter()
    try:
        fn()
        outcome = "ok"
    except PreflightError as exc:
        setting = getattr(exc, "setting", None)
        outcome = type(exc).__name__ + (f" ({setting})" if setting else f" ({exc.code})")
    return time.perf_counter() - t0, outcome


def doubling_table() -> list[dict[str, Any]]:
    rows: list[dict[str, Any]] = []
    baseline_ok = True
    big = Settings().limits.__class__(max_formula_nodes=10**15)
    for n in (10, 14, 18, 20, 22, 26, 40):
        row: dict[str, Any] = {"n": n, "expanded_nodes": 6 * 2**n - 1}
        row["ours_s"], row["ours"] = _timed(lambda n=n: parse_spec(_doubling(n)))
        if baseline_ok:
            spec = parse_spec(_doubling(n), limits=big)  # the DAG, parsed without the budget
            t0 = time.perf_counter()
            sum(1 for _ in walk(spec.formula))
            row["baseline_walk_s"] = time.perf_counter() - t0
            baseline_ok = row["baseline_walk_s"] < 2.5  # the next size is 4x or more
        rows.append(row)
    return rows


def cases_table(data_dir: Path) -> list[dict[str, Any]]:
    settings = Settings.for_tests(data_dir)
    bus = json.loads(json.dumps(dump_mission(load_mission("school-bus"))))
    deep_json = '{"name": "x", "regions": ' + "[" * 100_000 + "]" * 100_000 + "}"
    cases: dict[str, Callable[[], object]] = {
        "/etc/passwd as mission": lambda: describe_mission("/etc/passwd", settings=settings),
        "100,000 regions": lambda: describe_mission(
            {**bus, "regions": [{"name": f"r{i}", "box": [0, 1, 0, 1]} for i in range(100_000)]},
            settings=settings,
        ),
        "deep mission JSON (1e5)": lambda: describe_mission(deep_json, settings=settings),
        "max_speed Infinity": lambda: describe_mission(
            {**bus, "vehicle": {**bus["vehicle"], "max_speed": math.inf}}, settings=settings
        ),
        "time_step_s 1e12": lambda: describe_mission(
            {**bus, "time_step_s": 1e12}, settings=settings
        ),
        "horizon_steps 1e9": lambda: decompose_stl(
            "G !o1", 1, {**bus, "horizon_steps": 10**9}, settings=settings
        ),
        "!^999": lambda: decompose_stl("!" * 999 + "x >= 1", 1, settings=settings),
        "->^999": lambda: decompose_stl(" -> ".join(["x >= 1"] * 999), 1, settings=settings),
        "U^999": lambda: decompose_stl(" U[0,1] ".join(["x >= 1"] * 999), 1, settings=settings),
        "x^2^2^...^2 (12)": lambda: decompose_stl("x" + "^2" * 12 + " <= 1", 1, settings=settings),
        "10,000-way or": lambda: decompose_stl(
            " | ".join(f"x >= {i}" for i in range(10_000)), 1, settings=settings
        ),
        "10 MB unknown name": lambda: decompose_stl("G " + "a" * 10_000_000, 1, settings=settings),
        "doubling predicates (40)": lambda: decompose_stl(
            _doubling(40), 1, "school-bus", settings=settings
        ),
    }
    rows = []
    for name, fn in cases.items():
        seconds, outcome = _timed(fn)
        rows.append({"case": name, "seconds": seconds, "answer": outcome})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("bench/results/input_limits.json"))
    args = parser.parse_args()
    doubling = doubling_table()
    with tempfile.TemporaryDirectory() as tmp:
        cases = cases_table(Path(tmp))
    print(f"{'n':>3} {'expanded':>10} {'baseline walk s':>16} {'ours s':>8}  ours")
    for r in doubling:
        base = f"{r['baseline_walk_s']:.3f}" if "baseline_walk_s" in r else "(skipped)"
        print(
            f"{r['n']:>3} {r['expanded_nodes']:>10.3g} {base:>16} {r['ours_s']:>8.4f}  {r['ours']}"
        )
    print()
    width = max(len(r["case"]) for r in cases)
    for r in cases:
        print(f"{r['case']:<{width}}  {r['seconds']:>7.3f} s  {r['answer']}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps({"machine": platform.platform(), "doubling": doubling, "cases": cases}, indent=2)
        + "\n"
    )


if __name__ == "__main__":
    main()
