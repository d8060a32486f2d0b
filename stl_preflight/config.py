"""Settings shared by the tools: where data lives and the computation budgets.

A frozen dataclass with named presets, like hj_reachability's ``SolverSettings``. The
server builds one from its CLI flags (``--data-dir``, ``--allow-real-vehicle``) and the
environment (``STL_PREFLIGHT_DATA_DIR``); tests build their own.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass
from pathlib import Path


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
    # joint check (check_feasibility plans the conjunction when every piece is feasible)
    joint_check: bool = True
    joint_time_limit_s: float = 20.0
    # planning
    plan_time_limit_s: float = 30.0
    min_robustness_margin: float = 0.05
    solver_threads: int = (
        0  # 0: the solver's default (HiGHS races two 1-thread feasibility solves); 1: one thread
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
    server_workers: int = 2
    server_light_workers: int = 4
    confirm_timeout_s: float = 300.0
    approval_ttl_s: float = 600.0
    max_message_bytes: int = 4_000_000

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
