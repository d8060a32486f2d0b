"""Benchmark: check_feasibility vs the naive per-piece hj_reachability method.

Naive = the paper's SFF done plainly: every piece (G pieces too) solved on its own with
``hj.solve`` on the same grid and model as ours, a fresh ``value_postprocessor`` closure
per piece (so XLA recompiles per piece), every second of the horizon integrated (one
output per STL step), no witnesses, no sharing, no early stop, no cache. Verdicts use
the same tolerance and must be identical (asserted).

    .venv/bin/python bench/feasibility.py [--quick]

prints a table and writes bench/results/feasibility.json. Cold = a fresh process with a
fresh data folder (no compiled kernels, no results); warm = compiled, result cache
cleared; edit = warm, cache on, one piece of the spec changed.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import hj_reachability as hj
import jax.numpy as jnp
import numpy as np

from stl_preflight.config import Settings
from stl_preflight.mission.geometry import set_size
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.reach import cache as reach_cache
from stl_preflight.reach.cache import ResultCache
from stl_preflight.reach.check import pick_model
from stl_preflight.reach.solver import Problem, interpolate, solver_settings
from stl_preflight.reach.surfaces import rho
from stl_preflight.reach.tubes import ReachContext, SolveRecord, nnf, value_at_zero
from stl_preflight.reach.verdicts import EXACT
from stl_preflight.stl.ast import is_temporal_free
from stl_preflight.stl.decompose import decompose
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import _Run, check_feasibility, start_state

ROOT = Path(__file__).resolve().parent


def four_d_mission() -> Mission:
    return Mission(
        name="di-4d", workspace=Workspace(x=(0, 6), y=(0, 6)), time_step_s=1.0, horizon_steps=10,
        vehicle=Vehicle(model="double_integrator", max_speed=1.0, max_accel=1.0), start=Start(x=1.0, y=3.0),
        regions=(Region(name="goal", box=(4, 5.5, 2.25, 3.75), role="goal"),
                 Region(name="post", box=(2.5, 3.0, 0.0, 2.0), role="obstacle")),
    )  # fmt: skip


def cases() -> dict[str, tuple[Any, dict[str, Any], dict[str, Any]]]:
    """name -> (mission, spec, edited spec)."""

    def norm(spec: dict[str, Any]) -> dict[str, Any]:
        low = {k.lower(): v for k, v in spec.items()}
        return {
            "stl_formula": low["stl_formula"],
            "atomic_predicates": low.get("atomic_predicates", {}),
        }

    sb = norm(load_mission("school-bus").examples[0].spec)
    co = norm(load_mission("corridor").examples[0].spec)
    hp = norm(load_mission("half-plane").examples[0].spec)
    slow = "F[0,8](goal & vx <= 0.3 & vx >= -0.3 & vy <= 0.3 & vy >= -0.3)"
    return {
        "school-bus": (
            "school-bus",
            dict(sb),
            {**sb, "stl_formula": sb["stl_formula"].replace("F[0,60](g2)", "F[0,50](g2)")},
        ),
        "corridor": (
            "corridor",
            dict(co),
            {**co, "stl_formula": co["stl_formula"].replace("U[0,30] g2", "U[0,25] g2")},
        ),
        "half-plane": (
            "half-plane",
            dict(hp),
            {**hp, "stl_formula": hp["stl_formula"].replace("F[0,30](g1)", "F[0,25](g1)")},
        ),
        "4d": (
            "di-4d",
            {"stl_formula": f"G[0,10] !post & {slow}"},
            {"stl_formula": f"G[0,9] !post & {slow}"},
        ),
    }


def mission_of(name: str) -> Any:
    return four_d_mission() if name == "di-4d" else name


def make_settings(data: Path, quick: bool) -> Settings:
    s = Settings(data_dir=data)
    if quick:
        s = s.replace(reach_spacing_m=0.2, reach_spacing_4d_m=0.4, reach_velocity_points=9)
    else:
        s = s.replace(reach_spacing_4d_m=0.3, reach_velocity_points=9)
    return s


# --------------------------------------------------------------------------- ours


def ours(
    case: str, settings: Settings, store: Store | None, edited: bool = False
) -> dict[str, str]:
    mission, spec, edit = cases()[case]
    report = check_feasibility(
        edit if edited else spec,
        mission_of(mission),
        settings=settings,
        store=store,
        pictures="none",
    )
    return {p.text: p.verdict for p in report.subformulas}


# --------------------------------------------------------------------------- naive


class NaiveContext(ReachContext):
    """Runs every tube with a plain ``hj.solve`` (fresh postprocessor closure, all steps)."""

    def run(self, problem: Problem, label: str) -> np.ndarray:
        bounds = [(s.t_hi, s.t_lo) for s in problem.stretches]
        targets = [
            jnp.asarray(
                s.target if s.target is not None else np.full(self.grid.shape, 1e4), jnp.float32
            )
            for s in problem.stretches
        ]
        constraints = [
            jnp.asarray(
                s.constraint if s.constraint is not None else np.full(self.grid.shape, -1e4),
                jnp.float32,
            )
            for s in problem.stretches
        ]
        los = jnp.asarray([b[1] for b in bounds], jnp.float32)

        def post(t: Any, v: Any) -> Any:  # a new closure per piece: hj recompiles
            k = jnp.sum(t < los)  # stretches are latest first; index of the one holding t
            k = jnp.clip(k, 0, len(los) - 1)
            tgt = jnp.stack(targets)[k]
            con = jnp.stack(constraints)[k]
            return jnp.maximum(jnp.minimum(v, tgt), con)

        base = solver_settings(self.accuracy)
        settings = hj.SolverSettings(
            upwind_scheme=base.upwind_scheme,
            time_integrator=base.time_integrator,
            value_postprocessor=post,
        )
        t_end = problem.stretches[0].t_hi
        steps = max(1, round(t_end / self.dt))
        times = np.linspace(t_end, 0.0, steps + 1)
        init = post(jnp.float32(t_end), jnp.asarray(problem.terminal, jnp.float32))
        if t_end <= 0:
            return np.asarray(init)
        values = hj.solve(
            settings, self.dynamics, self.grid.hj_grid(), times, init, progress_bar=False
        )
        self.solves.append(SolveRecord(label, False, None))
        return np.asarray(values[-1])


def naive(case: str, settings: Settings) -> dict[str, str]:
    mission_name, spec, _ = cases()[case]
    m = load_mission(mission_of(mission_name))
    sp = parse_for_mission(spec, m)
    x0 = start_state(m, None)
    dec = decompose(sp, 1, horizon_steps=m.horizon_steps, set_size=lambda f: set_size(f, m))
    run = _Run(m, sp, x0, settings, ResultCache(None, enabled=False), None)
    out = {}
    for sub in dec.subformulas:
        g = nnf(sub.formula)
        if is_temporal_free(g):
            out[sub.text] = EXACT.verdict(-float(rho(g, x0)))
            continue
        ours_ctx = run.context(pick_model(g, run.env))
        ctx = NaiveContext(m, ours_ctx.grid, ours_ctx.dynamics, ours_ctx.method, ours_ctx.obstacles, ours_ctx.time_unit,
                           ours_ctx.accuracy, ours_ctx.cache, early_stop=False, speed_limit=ours_ctx.speed_limit,
                           position_names=ours_ctx.position_names)  # fmt: skip
        from stl_preflight.reach.check import _tolerance

        values = value_at_zero(g, ctx)
        v0 = interpolate(ctx.grid, values, run.env.start_point(ctx))
        out[sub.text] = _tolerance(g, ctx).verdict(v0)
    return out


# --------------------------------------------------------------------------- driver


def one(case: str, impl: str, data: Path, quick: bool) -> dict[str, Any]:
    settings = make_settings(data, quick)
    t = time.perf_counter()
    verdicts = (
        ours(case, settings, Store(settings.db_path)) if impl == "ours" else naive(case, settings)
    )
    seconds = time.perf_counter() - t
    maxrss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {"seconds": seconds, "maxrss_mb": maxrss, "verdicts": verdicts}


def cold(case: str, impl: str, quick: bool) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as d:
        cmd = [sys.executable, str(Path(__file__)), "--one", case, "--impl", impl, "--data", d] + (
            ["--quick"] if quick else []
        )
        proc = subprocess.run(cmd, capture_output=True, text=True, check=True)
        result: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
        return result


def warm(case: str, impl: str, quick: bool, data: Path) -> tuple[float, dict[str, str]]:
    settings = make_settings(data, quick)
    if impl == "ours":
        ours(case, settings, None)  # compile
        reach_cache.clear_memory()
        store = Store(data / f"warm-{case}.sqlite3")
        t = time.perf_counter()
        verdicts = ours(case, settings, store)
    else:
        naive(case, settings)
        t = time.perf_counter()
        verdicts = naive(case, settings)
    return time.perf_counter() - t, verdicts


def edit(case: str, quick: bool, data: Path) -> float:
    settings = make_settings(data, quick)
    reach_cache.clear_memory()
    store = Store(data / f"edit-{case}.sqlite3")
    ours(case, settings, store)
    t = time.perf_counter()
    ours(case, settings, store, edited=True)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="coarser grids")
    ap.add_argument("--one")
    ap.add_argument("--impl", default="ours")
    ap.add_argument("--data")
    ap.add_argument("--cases", default="school-bus,corridor,half-plane,4d")
    args = ap.parse_args()
    if args.one:
        print(json.dumps(one(args.one, args.impl, Path(args.data), args.quick)))
        return
    rows = []
    with tempfile.TemporaryDirectory() as d:
        data = Path(d)
        for case in args.cases.split(","):
            c_ours, c_naive = cold(case, "ours", args.quick), cold(case, "naive", args.quick)
            w_ours, v_ours = warm(case, "ours", args.quick, data)
            w_naive, v_naive = warm(case, "naive", args.quick, data)
            if not (v_ours == v_naive == c_ours["verdicts"] == c_naive["verdicts"]):
                raise SystemExit(f"verdicts differ on {case}: ours {v_ours} naive {v_naive}")
            e = edit(case, args.quick, data)
            rows.append({
                "case": case, "pieces": len(v_ours), "cold_ours_s": c_ours["seconds"], "cold_naive_s": c_naive["seconds"],
                "warm_ours_s": w_ours, "warm_naive_s": w_naive, "speedup_cold": c_naive["seconds"] / c_ours["seconds"],
                "speedup_warm": w_naive / w_ours, "edit_recheck_s": e, "peak_mb_ours": c_ours["maxrss_mb"],
                "peak_mb_naive": c_naive["maxrss_mb"], "verdicts": v_ours,
            })  # fmt: skip
    head = f"{'case':<11}{'pieces':>7}{'cold ours':>11}{'cold naive':>12}{'x':>7}{'warm ours':>11}{'warm naive':>12}{'x':>7}{'edit':>8}{'MB ours':>9}{'MB naive':>10}"
    print(head)
    for r in rows:
        print(f"{r['case']:<11}{r['pieces']:>7}{r['cold_ours_s']:>10.2f}s{r['cold_naive_s']:>11.2f}s{r['speedup_cold']:>6.1f}x"
              f"{r['warm_ours_s']:>10.3f}s{r['warm_naive_s']:>11.2f}s{r['speedup_warm']:>6.0f}x{r['edit_recheck_s']:>7.3f}s"
              f"{r['peak_mb_ours']:>9.0f}{r['peak_mb_naive']:>10.0f}")  # fmt: skip
    out = ROOT / "results" / "feasibility.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"quick": args.quick, "rows": rows}, indent=2))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
