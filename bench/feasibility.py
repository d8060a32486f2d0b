"""Benchmark: check_feasibility vs the naive per-piece hj_reachability method.

**Naive** = the paper's SFF done plainly: every piece (G pieces too) solved on its own
with hj_reachability on the *vehicle's own model* — for a planar double integrator the
4-D ``(x, y, vx, vy)`` grid with the same settings ours uses when it goes 4-D
(``Settings.reach_spacing_4d_m``, ``reach_velocity_points``, ``reach_accuracy``) — with
``hj.step`` (the function ``hj.solve`` scans) and a fresh ``value_postprocessor`` closure
per piece (so XLA recompiles per piece), every second of the horizon integrated (one
output per STL step), no witnesses, no abstraction, no sharing, no early stop, no cache.
A piece without a temporal operator is decided by its robustness at the start (no tube).

**Ours** = ``check_feasibility`` as shipped: witnesses, the 2-D speed-limited abstraction
first and the 4-D grid only for pieces that read velocities, shared solves, early stop,
compiled kernels and results cached, and (when every piece is feasible) the joint planner
check, which naive does not do: its share of ours' warm time is the ``joint`` column.

    .venv/bin/python bench/feasibility.py [--quick] [--naive-budget-s S] [--cases a,b]
    .venv/bin/python bench/feasibility.py --wind [--quick] [--cases a,b]
    .venv/bin/python bench/feasibility.py --only warm [--quick] [--cases a,b] [--repeat N]

``--only warm``: ours' warm time only (no cold runs, no naive, no edit, nothing written):
each case compiled once, then checked ``--repeat`` times (default 5) with the result
cache cleared before each; prints the median, min and max of the call and of its joint
check, and the verdict. For quick before/after comparisons of ours (two checkouts, same
minute: ``PYTHONPATH`` picks the code).

``--wind``: the cost of the disturbance instead — ours' warm time on each case as it is
(calm) and with ``vehicle.disturbance`` set (``WIND``: the bound per case), side by side,
written to bench/results/feasibility-wind.json (``--quick``: feasibility-wind-quick.json).
In wind the start-at-rest witness proves nothing, so pieces it decided go to the grid; the
single-integrator and 4-D grids play the disturbance game; the joint check plans with the
wind reserve (``stl_preflight.plan.wind``).

prints a table and writes bench/results/feasibility.json (``--quick``:
feasibility-quick.json). Cold = a fresh process (via
subprocess) with a fresh data folder: no compiled kernels, no results (the time is the
call, after imports); warm = compiled, result cache cleared (for naive the same as a
second run: its closures are new by design); edit = warm, cache on, one piece changed.

**Budget.** The naive 4-D solves take minutes to hours on two CPU cores (school-bus:
1800 s of mission time on the 4-D grid, per piece). Each naive run stops once it has
used ``--naive-budget-s`` seconds (0 = no limit) at the end of an STL step; the time
of what it did not do is *extrapolated* from what it did: no early stop means a fixed
cost per simulated second on a fixed grid (steady-state seconds per simulated second,
measured, times the remaining simulated seconds; plus the measured per-piece compile
overhead for pieces never started). The table then shows the measured time as a lower
bound (``>``) and the extrapolation (``est``); ratios likewise. Verdicts are compared on
the pieces naive finished.

**Verdicts.** Identical verdicts are required where both sides are decisive and claim
the same thing. Reported, not failed: one side ``marginal`` (the 4-D grid's effective
spacing ``max(Δx, Δv·v_max/a_max)`` is coarser, so its marginal band is wider than the
2-D grid's), and ours ``feasible`` on the abstraction (necessary only) where the 4-D grid
says ``infeasible`` (the abstraction cannot brake). A contradiction (one side proves
infeasible, the other proves feasible) exits with status 1 after the table.
"""

from __future__ import annotations

import argparse
import contextlib
import itertools
import json
import resource
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import hj_reachability as hj
import jax
import jax.numpy as jnp
import numpy as np

from stl_preflight.config import Settings
from stl_preflight.mission.geometry import set_size
from stl_preflight.mission.loader import load_mission
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace
from stl_preflight.mission.resolve import parse_for_mission
from stl_preflight.reach import cache as reach_cache
from stl_preflight.reach.abstraction import Model, double_integrator_model, position_model
from stl_preflight.reach.cache import ResultCache
from stl_preflight.reach.check import piece_tolerance
from stl_preflight.reach.run import obstacles as reach_obstacles
from stl_preflight.reach.solver import Problem, interpolate, solver_settings
from stl_preflight.reach.surfaces import BIG, rho
from stl_preflight.reach.tubes import ReachContext, SolveRecord, horizon_steps, nnf, value_at_zero
from stl_preflight.reach.verdicts import EXACT
from stl_preflight.stl.ast import is_temporal_free
from stl_preflight.stl.decompose import decompose
from stl_preflight.store import Store
from stl_preflight.tools.feasibility import check_feasibility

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


def mission_of(name: str, disturbance: float = 0.0) -> Any:
    m = four_d_mission() if name == "di-4d" else name
    if disturbance == 0.0:
        return m
    mission = load_mission(m) if isinstance(m, str) else m
    windy = mission.vehicle.model_copy(update={"disturbance": disturbance})
    return mission.model_copy(update={"vehicle": windy})


#: the disturbance bound (m/s^2: every case is a double integrator) of each case in --wind
WIND = {"school-bus": 0.1, "corridor": 0.2, "half-plane": 0.2, "4d": 0.2}


def make_settings(data: Path, quick: bool) -> Settings:
    """Default: the shipped Settings (what a user gets). Quick: CI-sized grids."""
    s = Settings(data_dir=data)
    if quick:
        s = s.replace(reach_spacing_m=0.2, reach_spacing_4d_m=0.5, reach_velocity_points=7)
    return s


# --------------------------------------------------------------------------- ours


LAST: dict[str, Any] = {}  # the last report's overall verdict and timings


def ours(
    case: str, settings: Settings, store: Store | None, edited: bool = False, wind: float = 0.0
) -> dict[str, dict[str, Any]]:
    mission, spec, edit = cases()[case]
    report = check_feasibility(
        edit if edited else spec,
        mission_of(mission, wind),
        settings=settings,
        store=store,
        pictures="none",
    )
    LAST.update(verdict=report.verdict, timings=dict(report.timings))
    return {
        p.text: {"verdict": p.verdict, "method": p.method, "necessary_only": p.necessary_only}
        for p in report.subformulas
    }


# --------------------------------------------------------------------------- naive


class OutOfTime(Exception):
    """The naive run used up its budget (raised at the end of an STL step)."""

    def __init__(self, remaining_sim_s: float) -> None:
        super().__init__(f"{remaining_sim_s:.1f} simulated seconds left")
        self.remaining_sim_s = remaining_sim_s


@dataclass
class StepLog:
    sim_s: float
    wall_s: float
    first: bool  # the piece's first hj.step (includes its XLA compilation)


@dataclass
class NaiveContext(ReachContext):
    """Runs every tube with ``hj.step`` per STL step (a fresh postprocessor closure per tube)."""

    deadline: float | None = None
    log: list[StepLog] = field(default_factory=list)

    def run(self, problem: Problem, label: str) -> np.ndarray:
        shape = self.grid.shape
        tgts = jnp.stack([
            jnp.asarray(s.target if s.target is not None else np.full(shape, BIG), jnp.float32)
            for s in problem.stretches
        ])  # fmt: skip
        cons = jnp.stack([
            jnp.asarray(s.constraint if s.constraint is not None else np.full(shape, -BIG), jnp.float32)
            for s in problem.stretches
        ])  # fmt: skip
        los = jnp.asarray([s.t_lo for s in problem.stretches], jnp.float32)
        last = len(problem.stretches) - 1

        def post(t: Any, v: Any) -> Any:  # a new closure per tube: hj recompiles
            k = jnp.clip(jnp.sum(t < los), 0, last)  # stretches are latest first
            return jnp.maximum(jnp.minimum(v, tgts[k]), cons[k])

        base = solver_settings(self.accuracy)
        settings = hj.SolverSettings(
            upwind_scheme=base.upwind_scheme,
            time_integrator=base.time_integrator,
            value_postprocessor=post,
        )
        t_end = problem.stretches[0].t_hi
        values = post(jnp.float32(t_end), jnp.asarray(problem.terminal, jnp.float32))
        self.solves.append(SolveRecord(label, False, None))
        if t_end <= 0:
            return np.asarray(values)
        steps = max(1, round(t_end / self.dt))
        times = np.linspace(t_end, 0.0, steps + 1)
        grid = self.grid.hj_grid()
        for i, (t_hi, t_lo) in enumerate(itertools.pairwise(times)):
            t0 = time.perf_counter()
            values = hj.solver.step(
                settings, self.dynamics, grid, jnp.float32(t_hi), values, jnp.float32(t_lo),
                progress_bar=False,
            )  # fmt: skip
            values.block_until_ready()
            self.log.append(StepLog(float(t_hi - t_lo), time.perf_counter() - t0, i == 0))
            if self.deadline is not None and time.perf_counter() > self.deadline and t_lo > 0:
                raise OutOfTime(float(t_lo))
        return np.asarray(values)


def naive_model(mission: Mission, settings: Settings) -> Model:
    """The vehicle's own model: 4-D for the planar double integrator, else its position grid
    (exact for single integrators; a 3-D double integrator has no 6-D grid here)."""
    veh = mission.vehicle
    if veh.is_double and not veh.is_3d:
        return double_integrator_model(mission, settings)
    return position_model(mission, settings)


def naive(case: str, settings: Settings, budget_s: float) -> dict[str, Any]:
    """Every piece on its own on the vehicle's model; ``budget_s`` > 0 caps the run."""
    t_start = time.perf_counter()
    deadline = t_start + budget_s if budget_s > 0 else None
    mission_name, spec, _ = cases()[case]
    m = load_mission(mission_of(mission_name))
    sp = parse_for_mission(spec, m)
    x0 = m.start_with(None)
    dec = decompose(sp, 1, set_size=lambda f: set_size(f, m))
    model = naive_model(m, settings)
    npos = 3 if model.grid.names[:3] == ("x", "y", "z") else 2
    obstacles = reach_obstacles(m, npos)
    pieces: dict[str, dict[str, Any]] = {}
    logs: list[StepLog] = []
    pending: dict[str, float] = {}  # piece -> simulated seconds not done
    partial: dict[str, float] = {}  # piece -> wall seconds spent before the budget ran out
    stopped = False
    for sub in dec.subformulas:
        g = nnf(sub.formula)
        if is_temporal_free(g):
            pieces[sub.text] = {"verdict": EXACT.verdict(-float(rho(g, x0)))}
            continue
        ctx = NaiveContext(
            m, model.grid, model.dynamics, model.method, obstacles, sp.time_unit, model.accuracy,
            ResultCache(None, enabled=False), early_stop=False, speed_limit=model.speed_limit,
            speed_shape=m.vehicle.speed_limit, position_names=model.grid.names[:npos],
            deadline=deadline,
        )  # fmt: skip
        sim_total = horizon_steps(g, ctx) * ctx.dt
        if stopped:
            pending[sub.text] = sim_total
            pieces[sub.text] = {"verdict": "not run"}
            continue
        t0 = time.perf_counter()
        try:
            values = value_at_zero(g, ctx)
        except OutOfTime as exc:
            stopped = True
            logs += ctx.log
            partial[sub.text] = time.perf_counter() - t0
            pending[sub.text] = exc.remaining_sim_s
            pieces[sub.text] = {"verdict": "not finished"}
            continue
        logs += ctx.log
        v0 = interpolate(ctx.grid, values, [x0.get(n, 0.0) for n in ctx.grid.names])
        pieces[sub.text] = {
            "verdict": piece_tolerance(g, ctx).verdict(v0),
            "seconds": time.perf_counter() - t0,
        }
    seconds = time.perf_counter() - t_start
    est = seconds + _extrapolate(logs, pending, partial)
    return {
        "seconds": seconds,
        "est_seconds": est,
        "complete": not pending,
        "pieces": pieces,
        "model": model.method,
        "grid_shape": list(model.grid.shape),
    }


def _extrapolate(
    logs: list[StepLog], pending: dict[str, float], partial: dict[str, float]
) -> float:
    """Seconds the unfinished work would have taken (fixed cost per simulated second)."""
    if not pending:
        return 0.0
    steady = [s for s in logs if not s.first] or logs
    rate = sum(s.wall_s for s in steady) / max(1e-9, sum(s.sim_s for s in steady))
    firsts = [s.wall_s - rate * s.sim_s for s in logs if s.first]
    compile_s = max(0.0, float(np.mean(firsts))) if firsts else 0.0
    return sum(
        rate * sim + (0.0 if name in partial else compile_s) for name, sim in pending.items()
    )


# --------------------------------------------------------------------------- comparing


def compare(
    ours_v: dict[str, dict[str, Any]], naive_v: dict[str, dict[str, Any]]
) -> dict[str, str]:
    """Per piece: agree | marginal | abstraction | not run | CONTRADICTION."""
    out = {}
    for text, o in ours_v.items():
        n = naive_v.get(text, {}).get("verdict", "not run")
        ov = o["verdict"]
        if n in ("not run", "not finished"):
            out[text] = "not run"
        elif n == ov:
            out[text] = "agree"
        elif "marginal" in (n, ov):
            out[text] = "marginal"
        elif ov == "feasible" and o["necessary_only"] and n == "infeasible":
            out[text] = "abstraction"
        else:
            out[text] = "CONTRADICTION"
    return out


# --------------------------------------------------------------------------- driver


def _reset_peak_rss() -> None:
    """A forked child inherits its parent's RSS high-water mark; reset it (Linux)."""
    with contextlib.suppress(OSError):
        Path("/proc/self/clear_refs").write_text("5")


def _peak_rss_mb() -> float:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def one(case: str, impl: str, data: Path, quick: bool, budget_s: float) -> dict[str, Any]:
    _reset_peak_rss()
    settings = make_settings(data, quick)
    t = time.perf_counter()
    if impl == "ours":
        result: dict[str, Any] = {"pieces": ours(case, settings, Store(settings.db_path))}
        result["seconds"] = result["est_seconds"] = time.perf_counter() - t
        result["complete"] = True
    else:
        result = naive(case, settings, budget_s)
    result["maxrss_mb"] = _peak_rss_mb()
    return result


def cold(case: str, impl: str, quick: bool, budget_s: float) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as d:
        cmd = [sys.executable, str(Path(__file__)), "--one", case, "--impl", impl, "--data", d,
               "--naive-budget-s", str(budget_s)] + (["--quick"] if quick else [])  # fmt: skip
        proc = subprocess.run(cmd, capture_output=True, text=True, check=True)
        result: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
        return result


def warm_ours(
    case: str, quick: bool, data: Path, wind: float = 0.0
) -> tuple[float, dict[str, dict[str, Any]]]:
    settings = make_settings(data, quick)
    ours(case, settings, None, wind=wind)  # compile
    reach_cache.clear_memory()
    store = Store(data / f"warm-{case}-{wind:g}.sqlite3")
    t = time.perf_counter()
    verdicts = ours(case, settings, store, wind=wind)
    return time.perf_counter() - t, verdicts


def warm_only(case_names: list[str], quick: bool, repeat: int) -> None:
    """``--only warm``: ours' warm call and joint check, ``repeat`` times per case."""
    if repeat < 1:
        raise SystemExit(f"--repeat must be at least 1 (got {repeat})")
    head = ("case", "warm median", "min", "max", "joint median", "min", "max")
    print("{:<11} {:>11} {:>6} {:>6} {:>12} {:>6} {:>6}  verdict".format(*head))
    with tempfile.TemporaryDirectory() as d:
        data = Path(d)
        for case in case_names:
            settings = make_settings(data, quick)
            ours(case, settings, None)  # compile
            calls, joints, verdicts = [], [], set()
            for i in range(repeat):
                reach_cache.clear_memory()
                store = Store(data / f"warm-{case}-{i}.sqlite3")
                t = time.perf_counter()
                ours(case, settings, store)
                calls.append(time.perf_counter() - t)
                joints.append(float(LAST["timings"].get("joint_s", 0.0)))
                verdicts.add(LAST["verdict"])
            c, j = np.array(calls), np.array(joints)
            print(f"{case:<11} {np.median(c):>10.3f}s {c.min():>5.2f}s {c.max():>5.2f}s "
                  f"{np.median(j):>11.3f}s {j.min():>5.2f}s {j.max():>5.2f}s  {', '.join(sorted(verdicts))}")  # fmt: skip


def wind_costs(case_names: list[str], quick: bool) -> None:
    """``--wind``: warm time calm vs with the case's disturbance bound (module docstring)."""
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for case in case_names:
            calm_s, calm_v = warm_ours(case, quick, Path(d))
            calm = dict(LAST)
            wind_s, wind_v = warm_ours(case, quick, Path(d), WIND[case])
            windy = dict(LAST)
            rows.append({
                "case": case, "disturbance": WIND[case], "warm_calm_s": calm_s, "warm_wind_s": wind_s,
                "ratio": wind_s / calm_s, "verdict_calm": calm["verdict"], "verdict_wind": windy["verdict"],
                "joint_calm_s": calm["timings"].get("joint_s", 0.0), "joint_wind_s": windy["timings"].get("joint_s", 0.0),
                "methods_calm": {k: v["method"] for k, v in calm_v.items()},
                "methods_wind": {k: v["method"] for k, v in wind_v.items()},
            })  # fmt: skip
    print(f"{'case':<11}{'D':>5} {'warm calm':>10} {'warm wind':>10} {'ratio':>6} {'joint calm':>11} "
          f"{'joint wind':>11}  verdict calm -> wind")  # fmt: skip
    for r in rows:
        print(f"{r['case']:<11}{r['disturbance']:>5g} {r['warm_calm_s']:>9.2f}s {r['warm_wind_s']:>9.2f}s "
              f"{r['ratio']:>5.1f}x {r['joint_calm_s']:>10.2f}s {r['joint_wind_s']:>10.2f}s  "
              f"{r['verdict_calm']} -> {r['verdict_wind']}")  # fmt: skip
    out = ROOT / "results" / ("feasibility-wind-quick.json" if quick else "feasibility-wind.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = "bench/feasibility.py --wind" + (" --quick" if quick else "")
    out.write_text(json.dumps({"command": cmd, "quick": quick, "rows": rows}, indent=2))
    print(f"wrote {out}")


def warm_naive(case: str, quick: bool, data: Path, budget_s: float) -> dict[str, Any]:
    # naive has no compiled-kernel cache: keep ours' persistent XLA cache out of its way
    jax.config.update("jax_enable_compilation_cache", False)
    try:
        return naive(case, make_settings(data, quick), budget_s)
    finally:
        jax.config.update("jax_enable_compilation_cache", True)


def edit(case: str, quick: bool, data: Path) -> float:
    settings = make_settings(data, quick)
    reach_cache.clear_memory()
    store = Store(data / f"edit-{case}.sqlite3")
    ours(case, settings, store)
    t = time.perf_counter()
    ours(case, settings, store, edited=True)
    return time.perf_counter() - t


def _secs(r: dict[str, Any]) -> str:
    if r["complete"]:
        return f"{r['seconds']:.2f}"
    return f">{r['seconds']:.0f} est {r['est_seconds']:.0f}"


def _ratio(naive_r: dict[str, Any], ours_s: float) -> str:
    if naive_r["complete"]:
        return f"{naive_r['seconds'] / ours_s:.0f}x"
    return f">{naive_r['seconds'] / ours_s:.0f}x est {naive_r['est_seconds'] / ours_s:.0f}x"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="CI-sized grids")
    ap.add_argument("--naive-budget-s", type=float, default=None,
                    help="stop each naive run after this many seconds and extrapolate "
                         "(0: no limit; default 60 with --quick, else 30)")  # fmt: skip
    ap.add_argument("--one")
    ap.add_argument("--impl", default="ours")
    ap.add_argument("--data")
    ap.add_argument("--cases", default="school-bus,corridor,half-plane,4d")
    ap.add_argument("--wind", action="store_true", help="warm time calm vs with a disturbance")
    ap.add_argument("--only", choices=["warm"], help="warm: ours' warm time only (docstring)")
    ap.add_argument("--repeat", type=int, default=5, help="--only warm: timed runs per case")
    args = ap.parse_args()
    if args.wind:
        wind_costs(args.cases.split(","), args.quick)
        return
    if args.only == "warm":
        warm_only(args.cases.split(","), args.quick, args.repeat)
        return
    budget = args.naive_budget_s
    if budget is None:
        budget = 60.0 if args.quick else 30.0
    if args.one:
        print(json.dumps(one(args.one, args.impl, Path(args.data), args.quick, budget)))
        return
    rows = []
    with tempfile.TemporaryDirectory() as d:
        data = Path(d)
        for case in args.cases.split(","):
            c_ours, c_naive = (
                cold(case, "ours", args.quick, budget),
                cold(case, "naive", args.quick, budget),
            )
            w_ours, v_ours = warm_ours(case, args.quick, data)
            w_report = dict(LAST)
            w_naive = warm_naive(case, args.quick, data, budget)
            if not (v_ours == c_ours["pieces"]):
                raise SystemExit(
                    f"ours is not deterministic on {case}: {v_ours} vs {c_ours['pieces']}"
                )
            agreement = compare(v_ours, w_naive["pieces"])
            agreement_cold = compare(v_ours, c_naive["pieces"])
            for text, a in agreement_cold.items():  # the cold run may have got further
                if agreement[text] == "not run":
                    agreement[text] = a
            e = edit(case, args.quick, data)
            rows.append({
                "case": case, "pieces": len(v_ours), "naive_model": w_naive["model"], "naive_grid": w_naive["grid_shape"],
                "cold_ours_s": c_ours["seconds"], "cold_naive_s": c_naive["seconds"],
                "cold_naive_est_s": c_naive["est_seconds"], "cold_naive_complete": c_naive["complete"],
                "warm_ours_s": w_ours, "warm_naive_s": w_naive["seconds"], "warm_naive_est_s": w_naive["est_seconds"],
                "warm_naive_complete": w_naive["complete"],
                "speedup_cold": c_naive["seconds"] / c_ours["seconds"], "speedup_cold_est": c_naive["est_seconds"] / c_ours["seconds"],
                "speedup_warm": w_naive["seconds"] / w_ours, "speedup_warm_est": w_naive["est_seconds"] / w_ours,
                "edit_recheck_s": e, "verdict_ours": w_report["verdict"],
                "warm_ours_joint_s": w_report["timings"].get("joint_s", 0.0), "warm_ours_timings": w_report["timings"], "peak_mb_ours": c_ours["maxrss_mb"], "peak_mb_naive": c_naive["maxrss_mb"],
                "ours": v_ours, "naive": {k: v["verdict"] for k, v in w_naive["pieces"].items()},
                "naive_cold": {k: v["verdict"] for k, v in c_naive["pieces"].items()}, "agreement": agreement,
                "_c_naive": c_naive, "_w_naive": w_naive,
            })  # fmt: skip
    head = (f"{'case':<11}{'pieces':>6} {'cold ours':>9} {'cold naive':>16} {'ratio':>13} {'warm ours':>9} "
            f"{'warm naive':>16} {'ratio':>15} {'joint':>6} {'edit':>6} {'MB ours':>7} {'MB naive':>8}  verdict; pieces")  # fmt: skip
    print(head)
    bad = []
    for r in rows:
        counts: dict[str, int] = {}
        for a in r["agreement"].values():
            counts[a] = counts.get(a, 0) + 1
        bad += [(r["case"], t) for t, a in r["agreement"].items() if a == "CONTRADICTION"]
        cn, wn = r.pop("_c_naive"), r.pop("_w_naive")
        print(f"{r['case']:<11}{r['pieces']:>6} {r['cold_ours_s']:>8.2f}s {_secs(cn):>15}s {_ratio(cn, r['cold_ours_s']):>13} "
              f"{r['warm_ours_s']:>8.3f}s {_secs(wn):>15}s {_ratio(wn, r['warm_ours_s']):>15} {r['warm_ours_joint_s']:>5.2f}s "
              f"{r['edit_recheck_s']:>5.2f}s {r['peak_mb_ours']:>7.0f} {r['peak_mb_naive']:>8.0f}  {r['verdict_ours']}; "
              + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))  # fmt: skip
    for r in rows:
        for text, a in r["agreement"].items():
            if a not in ("agree", "not run"):
                o = r["ours"][text]
                print(f"  {r['case']}: {text}: ours {o['verdict']} ({o['method']}), naive "
                      f"{r['naive'].get(text) if r['naive'].get(text) not in ('not run', 'not finished') else r['naive_cold'].get(text)}"
                      f" ({r['naive_model']}) -> {a}")  # fmt: skip
    out = ROOT / "results" / ("feasibility-quick.json" if args.quick else "feasibility.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = (
        "bench/feasibility.py"
        + (" --quick" if args.quick else "")
        + f" --naive-budget-s {budget:g}"
    )
    out.write_text(
        json.dumps(
            {"command": cmd, "quick": args.quick, "naive_budget_s": budget, "rows": rows}, indent=2
        )
    )
    print(f"wrote {out}")
    if bad:
        raise SystemExit(f"contradicting verdicts: {bad}")


if __name__ == "__main__":
    main()
