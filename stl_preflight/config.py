"""Settings shared by the tools: where data lives and the computation budgets.

A frozen dataclass with named presets, like hj_reachability's ``SolverSettings``. The
server builds one from its CLI flags (``--data-dir``, ``--missions-dir``,
``--allow-real-vehicle``) and the environment (``STL_PREFLIGHT_DATA_DIR``,
``STL_PREFLIGHT_MISSIONS_DIR``); tests build their own.

Input limits (:class:`InputLimits`) bound what a hostile or careless tool argument can
make the core do. Each is checked *before* the work it bounds, by an estimate that costs
far less than the work, and a refusal names the estimate and the setting (a
``BudgetError``), so a client learns both what to shrink and what a server operator
could raise.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass
from pathlib import Path


def default_missions_dirs() -> tuple[Path, ...]:
    """Folders mission files may be read from, besides the bundled missions.

    ``STL_PREFLIGHT_MISSIONS_DIR`` (one folder, or several joined by ``os.pathsep``) when it
    is set, else the working directory the server was started in — unless that is the
    file system's root (where Claude Desktop and other clients often start servers), which
    would open every ``.yaml``/``.json`` file on the machine: then none but the bundled
    missions, until the variable names a folder.
    """
    env = os.environ.get("STL_PREFLIGHT_MISSIONS_DIR")
    if env:
        return tuple(Path(p).expanduser() for p in env.split(os.pathsep) if p.strip())
    cwd = Path.cwd()
    return () if cwd == Path(cwd.anchor) else (cwd,)


@dataclass(frozen=True)
class InputLimits:
    """Limits on tool inputs, checked before the work they bound (see the module docstring).

    ``max_nesting_depth`` is the one depth limit of every recursive pass over a formula
    (parser, printer, decomposition, robustness, tubes, encoders) and over mission data.
    It is measured on the formula with predicate references resolved (a reference counts
    one level, its body the levels below it) and includes arithmetic (``x + 1`` is two
    levels below its comparison). The parser's deepest construct costs about 9 Python
    frames a level and the printer's ``&``/``|`` alternation 4, so 100 levels keep every
    pass well inside Python's default recursion limit of 1000 frames with room for the
    caller's own stack; real specs nest fewer than 20 levels.

    ``max_formula_nodes`` bounds the size of the formula *as the passes see it*: every
    predicate reference expanded (``p1 = "p2 & p2"`` counts ``p2``'s nodes twice). The
    parser shares one parsed body among all references (a DAG), so the count is computed on
    the DAG in time linear in its size, without expanding it. The largest real spec we
    know (bundled examples, stlpy's scenarios, the parser corpus) has 158 nodes; 5,000 (about
    1,600 comparisons) already takes the lint ~6 s. ``max_spec_chars`` bounds the
    text of the formula and all predicate entries together; ``max_exponent`` the constant
    exponents of ``^`` (``x^2^2^2`` is ``x^16``, ``x^2^2^2^2`` is ``x^65536``); ``max_regions`` and
    ``max_mission_bytes`` a mission's regions and file size.
    """

    max_nesting_depth: int = 100
    max_formula_nodes: int = 5_000
    max_spec_chars: int = 50_000
    max_exponent: float = 16.0
    max_regions: int = 200
    max_mission_bytes: int = 1 << 20


def default_data_dir() -> Path:
    env = os.environ.get("STL_PREFLIGHT_DATA_DIR")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "stl-preflight"


@dataclass(frozen=True)
class Settings:
    """Everything a tool call may need to know that is not in its arguments."""

    data_dir: Path = dataclasses.field(default_factory=default_data_dir)
    # mission files are read only from the bundled missions and these folders
    # (.yaml/.yml/.json, at most max_mission_bytes); see default_missions_dirs
    missions_dirs: tuple[Path, ...] = dataclasses.field(default_factory=default_missions_dirs)
    # input limits (InputLimits: refused beyond these, with the estimate and the setting name)
    max_nesting_depth: int = InputLimits.max_nesting_depth
    max_formula_nodes: int = InputLimits.max_formula_nodes
    max_spec_chars: int = InputLimits.max_spec_chars
    max_exponent: float = InputLimits.max_exponent
    max_regions: int = InputLimits.max_regions
    max_mission_bytes: int = InputLimits.max_mission_bytes
    # reachability budgets (refused beyond these, with the estimate and this setting's name)
    max_grid_points: int = 2_000_000
    max_horizon_steps: int = 2_000
    reach_accuracy: str = "low"
    # reachability grids (reach/): position spacing of 2-D/3-D grids and of 4-D grids (m),
    # points per velocity axis of 4-D grids, the scheme of 2-D/3-D grids (cheap, so
    # sharper), confirming 2-D-abstraction-feasible double-integrator pieces on the 4-D
    # grid, the value-function result cache, and the obstacles tried for "what blocks it"
    reach_spacing_m: float = 0.1
    reach_spacing_4d_m: float = 0.5
    reach_velocity_points: int = 9
    reach_accuracy_2d: str = "low"
    reach_confirm_4d: bool = False
    reach_cache: bool = True
    reach_max_blocking_candidates: int = 6
    # the exact shortest-path verdict where it applies (reach/exact.py; False: grid only),
    # and the wall-clock budget of one check_feasibility call's reachability solves (s)
    reach_exact: bool = True
    reach_time_limit_s: float = 60.0
    # joint check (check_feasibility plans the conjunction when every piece is feasible)
    joint_check: bool = True
    joint_time_limit_s: float = 20.0
    # planning: plan_mission's default time limit (s); how long it improves the first plan
    # (or the stored plan it starts from) before answering, unless optimal=True asks for a
    # proven optimum (s; a conversation waits for it)
    plan_time_limit_s: float = 30.0
    plan_improve_s: float = 2.0
    max_plan_variables: int = 100_000  # estimated MILP size refused beyond this (plan/budget.py)
    min_robustness_margin: float = 0.05
    solver_threads: int = (
        0  # 0: the solver's default (HiGHS races two 1-thread feasibility solves; the joint
        # check solves the plain one alone, plan/joint.py); 1: one thread
    )
    plan_mip_gap: float = 1e-3  # relative MIP gap at which the planner stops improving
    # execution
    allow_real_vehicle: bool = False
    telemetry_timeout_s: float = 1.0
    # execution (vehicle/): clocks, frames and safety margins
    sim_time_scale: float = 10.0  # built-in sim: vehicle seconds per wall second (<= 0: unpaced)
    vehicle_time_scale: float = 1.0  # a simulated link's clock rate; must be 1 for real vehicles
    flight_wait_max_s: float = 50.0  # wait=True returns an in_progress report after this (wall s)
    hold_before_land_s: float = 1.0  # stale telemetry: hold this long (wall s), then land
    min_battery_fraction: float = 0.3  # preflight refuses below this state of charge
    vehicle_origin_m: tuple[float, float, float] = (0.0, 0.0, 0.0)  # mission origin, vehicle ENU
    vehicle_yaw_deg: float = 0.0  # mission x axis, counter-clockwise from vehicle east/x
    start_tolerance_m: float = 0.3  # preflight: vehicle must stand this close to the plan start
    geofence_margin_m: float = 0.3  # in flight: land when this far outside the workspace
    link_timeout_s: float = 10.0  # connect/handshake timeout (wall s)
    # the MCP server's edge (server/): worker threads for heavy tool calls (decompose,
    # check, plan; few: pure-Python work holds the GIL, and every extra thread slows the
    # event loop that answers tools/list), for light ones (describe, list, status, abort)
    # and, as many, for flights waiting to land; how long a handshake-era confirmation
    # dialog may stay open, how long a one-time approval code for a real vehicle stays
    # valid, and the largest message a transport accepts
    map_view: bool = True  # the MCP Apps map view (server/map_view.py); serve --no-apps
    server_workers: int = 2
    server_light_workers: int = 4
    confirm_timeout_s: float = 300.0
    approval_ttl_s: float = 600.0
    max_message_bytes: int = 4_000_000

    @property
    def limits(self) -> InputLimits:
        """The input limits of these settings, for the core functions that take them."""
        return InputLimits(
            **{f.name: getattr(self, f.name) for f in dataclasses.fields(InputLimits)}
        )

    @property
    def db_path(self) -> Path:
        return self.data_dir / "stl-preflight.sqlite3"

    @property
    def pictures_dir(self) -> Path:
        return self.data_dir / "pictures"

    def replace(self, **changes: object) -> Settings:
        return dataclasses.replace(self, **changes)  # type: ignore[arg-type]

    @classmethod
    def for_tests(cls, data_dir: Path) -> Settings:
        """Small budgets and a private data folder."""
        return cls(data_dir=data_dir, max_grid_points=400_000, plan_time_limit_s=20.0)
