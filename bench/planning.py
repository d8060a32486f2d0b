"""Planning benchmark: our MILP encoding vs stlpy's, HiGHS vs Gurobi, original vs levels.

Run:  .venv/bin/python bench/planning.py [--time-limit 60] [--repeat 1] [--only|--case NAME ...]
          [--no-stlpy] [--no-levels] [--levels-objective OBJ] [--stlpy-levels] [--out PATH]
          [--no-conversation | --conversation-only]

Cases: stlpy's six benchmark scenarios rewritten as our missions
(``bench/_support/scenarios.py``) and the bundled missions ``corridor`` and
``half-plane`` (their ``correct`` examples). Columns, one run, same machine:

* ``ours``: our encoding (``plan/``), HiGHS, two phases, objective ``max_robustness``
  with the margin 0.05 — build + solve seconds;
* ``stlpy+HiGHS``: stlpy's standard encoding (``GurobiMICPSolver``: a binary per
  predicate and step, M = 1000) of the same problem (our exact ZOH matrices, the same
  bounds, margin and objective ``max ρ``), built with gurobipy, written to MPS with
  ``model.write`` (writing needs no licence) and solved by HiGHS — solve seconds only;
  Where our planner's answer is not a plan (``*``: stepping-stones, whose stones are
  disjoint, so no continuous path stays on them while stlpy plans the samples only), a
  footnote gives our encoding of stlpy's samples-only problem (``build_problem(relaxed=
  True)``, max robustness, HiGHS) and its ratio: the like-for-like encoding comparison;
* ``stlpy+Gurobi``: the same gurobipy model optimised, where the pip licence admits it
  (<= 2000 variables and constraints), else ``n/a``;
* ``levels``: our planner (objective ``min_effort``, the tool's default, or
  ``--levels-objective``) on the original formula as one piece vs the level 0/1/2
  decompositions (the paper's table);
* ``stlpy levels`` (``--stlpy-levels``): the same comparison on stlpy's encoding (max
  robustness, HiGHS), where the decomposition's effect that the paper reports comes from
  (stlpy builds ``l U[a,b] r`` as a disjunction over switching times ``t'`` of "``l`` on
  ``[a, t')`` and ``r`` at ``t'``", so the left side is encoded once per pair of steps:
  O(T²) binaries; level 1 replaces it by ``G[0,b] l`` and ``F[a,b] r``). Our ``until``
  is O(T) (:mod:`stl_preflight.plan.encode`), so the rewrite has little to remove.

* ``conversation`` (first table): per bundled mission and each of its examples expected
  ``feasible``, the tool ``plan_mission`` with its default settings, warm (the process has
  planned once before; the store is fresh): ``alone`` — no stored plan, the solver finds
  a first plan and improves it for ``Settings.plan_improve_s``; ``after check`` — the store
  holds the witness that ``check_feasibility``'s joint check stores (its
  ``joint_feasibility``, run first and not timed), so the tool starts from it. Wall and
  CPU seconds (the CPU figure is what a busy shared machine does not inflate), the
  solver's status and gap; target: <= 5 s wall on an idle 2-core machine.

Needs the dev extra (stlpy) and ``gurobipy`` (for the stlpy columns; without it those
columns are skipped). Writes ``bench/results/planning.json`` and prints a table with the
ratios. Timings on a shared machine are noisy: use ``--repeat`` and read the minimum.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from stl_preflight.mission.loader import load_mission  # noqa: E402
from stl_preflight.mission.model import Mission  # noqa: E402
from stl_preflight.mission.resolve import parse_for_mission  # noqa: E402
from stl_preflight.plan.planner import plan_pieces, planning_steps  # noqa: E402
from stl_preflight.plan.problem import PlanProblem, build_problem  # noqa: E402
from stl_preflight.plan.solve import solve_model  # noqa: E402
from stl_preflight.stl.decompose import decompose  # noqa: E402

sys.path.insert(0, str(ROOT / "bench"))  # bench/_support, also when imported from elsewhere
from _support import scenarios  # noqa: E402

MARGIN = 0.05


def cases() -> list[tuple[str, Mission, dict[str, Any]]]:
    out = [(sc.name, sc.mission, sc.spec) for sc in scenarios.all_scenarios()]
    for name in ("corridor", "half-plane"):
        m = load_mission(name)
        out.append((name, m, next(e.spec for e in m.examples if e.name == "correct")))
    return out


TARGET_S = 5.0  # issue 13: a verified plan within this, warm, default settings


def conversation(repeat: int) -> list[dict[str, Any]]:
    """``plan_mission`` as a conversation calls it (see the module docstring)."""
    from stl_preflight.config import Settings
    from stl_preflight.plan.joint import joint_feasibility
    from stl_preflight.store import Store
    from stl_preflight.tools.planning import plan_mission

    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as tmp:
        settings = Settings(data_dir=Path(tmp) / "warm")
        warm = load_mission("half-plane")  # imports, HiGHS and the parser warmed once
        plan_mission(warm.examples[0].spec, warm, settings=settings, pictures=False)
        for name in ("corridor", "half-plane", "school-bus"):
            m = load_mission(name)
            for ex in (e for e in m.examples if e.expected == "feasible"):
                print(f"… conversation {name}/{ex.name}", file=sys.stderr, flush=True)
                row: dict[str, Any] = {"mission": name, "example": ex.name}
                for key in ("alone", "after_check"):
                    runs = []
                    for i in range(repeat):
                        data = Path(tmp) / f"{name}-{ex.name}-{key}-{i}"
                        s = Settings(data_dir=data)
                        store = Store(s.db_path)
                        if key == "after_check":
                            parsed = parse_for_mission(ex.spec, m)
                            dec = decompose(parsed, 1)
                            joint_feasibility(
                                parsed,
                                m,
                                dec,
                                settings=s,
                                store=store,
                                time_limit_s=s.joint_time_limit_s,
                            )
                        c0, t0 = time.process_time(), time.perf_counter()
                        r = plan_mission(ex.spec, name, settings=s, store=store, pictures=False)
                        runs.append(
                            {
                                "wall_s": time.perf_counter() - t0,
                                "cpu_s": time.process_time() - c0,
                                "status": r.status,
                                "solver_status": r.solver.status,
                                "gap": r.solver.gap,
                                "objective": r.solver.objective,
                                "from_stored": any(
                                    "started from the stored plan" in n for n in r.notes
                                ),
                                "message": r.message,
                            }
                        )
                    row[key] = min(runs, key=lambda x: x["wall_s"])
                rows.append(row)
    return rows


def conversation_table(rows: list[dict[str, Any]]) -> str:
    head = (
        f"{'mission':11s} {'example':10s} | {'alone s':>7s} {'cpu':>5s} {'status':>9s} {'gap':>5s} "
        f"| {'after check s':>13s} {'cpu':>5s} {'status':>9s} {'gap':>5s} {'start':>6s} | {'<= 5 s':>6s}"
    )
    lines = [head, "-" * len(head)]
    for r in rows:
        a, b = r["alone"], r["after_check"]

        def gap(x: dict[str, Any]) -> str:
            return "n/a" if x["gap"] is None else f"{100 * x['gap']:.0f}%"

        ok = all(x["status"] == "planned" and x["wall_s"] <= TARGET_S for x in (a, b))
        lines.append(
            f"{r['mission']:11s} {r['example']:10s} | {a['wall_s']:7.2f} {a['cpu_s']:5.2f} "
            f"{a['solver_status']:>9s} {gap(a):>5s} | {b['wall_s']:13.2f} {b['cpu_s']:5.2f} "
            f"{b['solver_status']:>9s} {gap(b):>5s} {'stored' if b['from_stored'] else 'search':>6s} "
            f"| {'yes' if ok else 'NO':>6s}"
        )
    return "\n".join(lines)


def best(times: list[float]) -> float:
    return min(times) if times else math.nan


def ours(
    m: Mission, spec: dict[str, Any], objective: str, level: int | None, limit: float, repeat: int
) -> dict[str, Any]:
    parsed = parse_for_mission(spec, m)
    if level is None:
        pieces = [("original", parsed.formula)]
    else:
        pieces = [(s.id, s.formula) for s in decompose(parsed, level).subformulas]
    times, last = [], None
    for _ in range(repeat):
        att = plan_pieces(
            pieces,
            m,
            check=parsed.formula,
            time_unit=parsed.time_unit,
            objective=objective,
            margin=MARGIN,
            solver="highs",
            time_limit_s=limit,
            mip_gap=1e-4,
            threads=0,
        )
        times.append(att.total_s)
        last = att
    assert last is not None
    o = last.report.outcome
    return {
        "time_s": best(times),
        "status": o.status,
        "objective": o.objective,
        "verified": last.verified,
        "robustness": last.robustness,
        "binaries": last.problem.model.num_binaries,
        "variables": last.problem.model.num_cols,
        "constraints": last.problem.model.num_rows,
    }


def samples_problem(m: Mission, spec: dict[str, Any]) -> PlanProblem:
    """Our model of stlpy's samples-only problem of ``spec`` (max robustness, margin 0.05)."""
    parsed = parse_for_mission(spec, m)
    return build_problem(
        [("s", parsed.formula)],
        m,
        time_unit=parsed.time_unit,
        objective="max_robustness",
        margin=MARGIN,
        steps=planning_steps(m),
        relaxed=True,
    )


def ours_samples(m: Mission, spec: dict[str, Any], limit: float, repeat: int) -> dict[str, Any]:
    """Our encoding of stlpy's own problem: requirements at the samples only
    (``build_problem(relaxed=True)``), max robustness, HiGHS, two phases (no guide, no
    verify: the samples-only plan need not hold on the continuous path). Where the planner's
    answer differs from stlpy's (stepping-stones: its stones are disjoint, so no
    continuous path stays on them) this is the like-for-like encoding comparison."""
    times, rep = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        prob = samples_problem(m, spec)
        rep = solve_model(
            prob.model,
            solver="highs",
            time_limit_s=limit,
            mip_gap=1e-4,
            threads=0,
            maximize_col=prob.r_col,
        )
        times.append(time.perf_counter() - t0)
    assert rep is not None
    return {"time_s": best(times), "status": rep.outcome.status, "objective": rep.outcome.objective}


def _stlpy_model(m: Mission, spec: dict[str, Any], level: int | None) -> tuple[Any, float]:
    """stlpy's encoding of the original formula (``level=None``) or of a decomposition."""
    from _support.stlpy_bridge import stlpy_micp

    from stl_preflight.stl.ast import And

    parsed = parse_for_mission(spec, m)
    formula = parsed.formula
    if level is not None:
        formula = And(tuple(s.formula for s in decompose(parsed, level).subformulas))
    steps = planning_steps(m)
    prob = build_problem(
        [("s", parsed.formula)], m, objective="max_robustness", margin=MARGIN, steps=steps
    )
    x0 = prob.states(prob.model.col_lo)[0]
    t0 = time.perf_counter()
    solver = stlpy_micp(
        formula,
        prob,
        x0,
        time_unit=parsed.time_unit,
        time_step_s=m.time_step_s,
        horizon_steps=m.horizon_steps,
    )
    return solver.model, time.perf_counter() - t0


def mps_highs(path: str, limit: float) -> Any:
    """A quiet ``highspy.Highs`` holding the MPS model at ``path``: time limit ``limit``,
    relative gap 1e-4 (as every solve of this benchmark); not yet run."""
    import highspy

    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("time_limit", float(limit))
    h.setOptionValue("mip_rel_gap", 1e-4)
    h.readModel(path)
    return h


def _highs_on(gm: Any, limit: float, repeat: int) -> dict[str, Any]:
    """Write the gurobipy model to MPS and solve it with HiGHS (best of ``repeat``)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "stlpy.mps")
        gm.write(path)
        times, status, obj = [], "", None
        for _ in range(repeat):
            h = mps_highs(path, limit)
            t = time.perf_counter()
            h.run()
            times.append(time.perf_counter() - t)
            status = h.getModelStatus().name
            info = h.getInfo()
            obj = info.objective_function_value if info.primal_solution_status == 2 else None
    return {"time_s": best(times), "status": status, "objective": obj}


def stlpy_columns(m: Mission, spec: dict[str, Any], limit: float, repeat: int) -> dict[str, Any]:
    try:
        import gurobipy as gp
        import highspy  # noqa: F401
        import stlpy  # noqa: F401
    except ImportError as exc:
        return {"skipped": f"needs stlpy and gurobipy ({exc})"}
    gm, build_s = _stlpy_model(m, spec, None)
    out: dict[str, Any] = {
        "build_s": build_s,
        "variables": gm.NumVars,
        "constraints": gm.NumConstrs,
        "binaries": gm.NumBinVars,
    }
    out["highs"] = _highs_on(gm, limit, repeat)
    gm.Params.TimeLimit = float(limit)
    try:
        times = []
        for _ in range(repeat):
            gm.reset()
            t = time.perf_counter()
            gm.optimize()
            times.append(time.perf_counter() - t)
        out["gurobi"] = {
            "time_s": best(times),
            "status": int(gm.Status),
            "objective": gm.ObjVal if gm.SolCount else None,
        }
    except gp.GurobiError as exc:
        out["gurobi"] = {"skipped": str(exc).split(";")[0]}
    return out


def stlpy_levels(m: Mission, spec: dict[str, Any], limit: float, repeat: int) -> dict[str, Any]:
    """stlpy's encoding (max robustness, HiGHS) of the original and of levels 0/1/2."""
    out: dict[str, Any] = {}
    for key, level in (("original", None), ("L0", 0), ("L1", 1), ("L2", 2)):
        gm, _ = _stlpy_model(m, spec, level)
        out[key] = dict(_highs_on(gm, limit, repeat), binaries=gm.NumBinVars)
    return out


def fmt(v: float | None) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    return f"{v:.2f}" if v < 100 else f"{v:.0f}"


def ratio(a: float | None, b: float | None) -> str:
    if a is None or b is None or not b or math.isnan(a) or math.isnan(b):
        return "n/a"
    return f"{a / b:.1f}x"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--only", "--case", dest="only", nargs="*", default=None)
    ap.add_argument("--no-stlpy", action="store_true")
    ap.add_argument("--no-levels", action="store_true")
    ap.add_argument(
        "--levels-objective",
        default="min_effort",
        choices=("min_effort", "max_robustness", "earliest"),
        help="objective of the levels columns (default: the tool's default, min_effort)",
    )
    ap.add_argument(
        "--stlpy-levels",
        action="store_true",
        help="also solve stlpy's encoding of the original and of levels 0/1/2 (max robustness, HiGHS)",
    )
    ap.add_argument(
        "--out", default=None, help="results JSON (default bench/results/planning.json)"
    )
    ap.add_argument(
        "--no-conversation", action="store_true", help="skip the plan_mission conversation table"
    )
    ap.add_argument(
        "--conversation-only", action="store_true", help="only the plan_mission conversation table"
    )
    args = ap.parse_args(argv)
    talk: list[dict[str, Any]] = []
    if not args.no_conversation:
        talk = conversation(args.repeat)
        print(conversation_table(talk))
        print(
            "plan_mission, default settings, warm; wall and CPU seconds (best of --repeat); "
            "alone: no stored plan; after check: check_feasibility's joint witness stored first; "
            "start: the tool started from the stored plan or searched"
        )
        print(f"load average (1, 5, 15 min): {os.getloadavg()}", flush=True)
    rows: list[dict[str, Any]] = []
    for name, m, spec in cases():
        if args.conversation_only:
            break
        if args.only and name not in args.only:
            continue
        print(f"… {name}", file=sys.stderr, flush=True)
        row: dict[str, Any] = {
            "case": name,
            "ours": ours(m, spec, "max_robustness", None, args.time_limit, args.repeat),
        }
        if not args.no_stlpy:
            row["stlpy"] = stlpy_columns(m, spec, args.time_limit, args.repeat)
            if row["ours"]["status"] not in ("optimal", "feasible"):
                row["ours_samples"] = ours_samples(m, spec, args.time_limit, args.repeat)
        if not args.no_levels:
            obj = args.levels_objective
            row["levels"] = {"original": ours(m, spec, obj, None, args.time_limit, args.repeat)}
            for lv in (0, 1, 2):
                row["levels"][f"L{lv}"] = ours(m, spec, obj, lv, args.time_limit, args.repeat)
        if args.stlpy_levels:
            row["stlpy_levels"] = stlpy_levels(m, spec, args.time_limit, args.repeat)
        rows.append(row)

    head = f"{'case':16s} {'ours':>7s} {'stlpy+HiGHS':>12s} {'ratio':>7s} {'stlpy+Gurobi':>13s} {'ours/Gur':>8s} | {'orig':>6s} {'L0':>6s} {'L1':>6s} {'L2':>6s} {'orig/L1':>7s} {'orig/best':>9s}"
    lines = [head, "-" * len(head)]
    for r in rows:
        o = r["ours"]["time_s"]
        st = r.get("stlpy", {})
        sh = st.get("highs", {}).get("time_s") if "highs" in st else None
        sg = st.get("gurobi", {}).get("time_s") if "gurobi" in st else None
        lv = r.get("levels", {})
        lt = {k: v["time_s"] for k, v in lv.items()}
        bestl = min((lt[k] for k in ("L0", "L1", "L2") if k in lt), default=None)
        flag = "" if r["ours"]["status"] in ("optimal", "feasible") else "*"
        lines.append(
            f"{r['case']:16s} {fmt(o) + flag:>7s} {fmt(sh):>12s} {ratio(sh, o):>7s} {fmt(sg):>13s} {ratio(o, sg):>8s} | "
            f"{fmt(lt.get('original')):>6s} {fmt(lt.get('L0')):>6s} {fmt(lt.get('L1')):>6s} {fmt(lt.get('L2')):>6s} "
            f"{ratio(lt.get('original'), lt.get('L1')):>7s} {ratio(lt.get('original'), bestl):>9s}"
        )
    if any("stlpy_levels" in r for r in rows):
        sub = f"{'stlpy levels':16s} {'orig':>7s} {'L0':>7s} {'L1':>7s} {'L2':>7s} {'orig/L1':>8s} {'bin orig/L1':>12s}"
        lines += ["", sub, "-" * len(sub)]
        for r in rows:
            sl = r.get("stlpy_levels")
            if not sl:
                continue
            t = {k: v["time_s"] for k, v in sl.items()}
            lines.append(
                f"{r['case']:16s} {fmt(t['original']):>7s} {fmt(t['L0']):>7s} {fmt(t['L1']):>7s} "
                f"{fmt(t['L2']):>7s} {ratio(t['original'], t['L1']):>8s} "
                f"{sl['original']['binaries']:>5d}/{sl['L1']['binaries']:<6d}"
            )
    for r in rows:
        if "ours_samples" in r:
            sm, sh = r["ours_samples"], r["stlpy"].get("highs", {}).get("time_s")
            lines.append(
                f"* {r['case']}: ours is {r['ours']['status']} on the continuous path (stlpy plans "
                f"the samples only); our encoding of stlpy's samples-only problem: "
                f"{fmt(sm['time_s'])} s ({sm['status']}), ratio {ratio(sh, sm['time_s'])}"
            )
    table = "\n".join(lines)
    if args.conversation_only:
        table = ""
    print(table)
    print(
        "seconds; ratio = stlpy+HiGHS / ours (same objective max robustness, margin 0.05); "
        f"ours/Gur = ours / stlpy+Gurobi; levels: our planner, objective {args.levels_objective}, "
        "orig/L1 = original / level-1 time; stlpy levels: stlpy's encoding, max robustness, HiGHS"
    )
    default = "planning-conversation.json" if args.conversation_only else "planning.json"
    out = Path(args.out) if args.out else ROOT / "bench" / "results" / default
    out.parent.mkdir(parents=True, exist_ok=True)
    meta = {
        "python": platform.python_version(),
        "machine": platform.machine(),
        "cpus": os.cpu_count(),
        "time_limit_s": args.time_limit,
        "repeat": args.repeat,
        "margin": MARGIN,
        "levels_objective": args.levels_objective,
        "load_average": os.getloadavg(),
    }
    doc = {"meta": meta, "rows": rows, "table": table}
    if talk:
        doc["conversation"] = talk
        doc["conversation_table"] = conversation_table(talk)
    out.write_text(json.dumps(doc, indent=1, default=str))
    print(f"wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
