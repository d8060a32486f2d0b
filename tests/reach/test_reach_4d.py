"""The double integrator: 2-D abstraction vs the 4-D grid on a small field.

Field 6 x 6 m, start at rest at (1, 3), goal [4,5.5]x[2.25,3.75] (3 m away, 0.75 m deep), |v_i| <= 1 m/s
(per-axis bounds unless a test says otherwise: on a 0.3 m / 9-point 4-D grid the norm ball's
value is more pessimistic, which the verdict's tolerance absorbs as marginal).
"""

from __future__ import annotations

import pytest

from stl_preflight.config import Settings
from stl_preflight.mission.model import Mission, Region, Start, Vehicle, Workspace
from stl_preflight.reach import moves
from stl_preflight.tools.feasibility import check_feasibility

pytestmark = pytest.mark.slow


def small(accel: float, limit: str = "per_axis") -> Mission:
    return Mission(
        name="small-di",
        workspace=Workspace(x=(0, 6), y=(0, 6)),
        time_step_s=1.0,
        horizon_steps=10,
        vehicle=Vehicle(
            model="double_integrator",
            max_speed=1.0,
            max_accel=accel,
            speed_limit=limit,  # type: ignore[arg-type]
            accel_limit=limit,  # type: ignore[arg-type]
        ),
        start=Start(x=1.0, y=3.0),
        regions=(Region(name="goal", box=(4, 5.5, 2.25, 3.75), role="goal"),),
    )


@pytest.fixture
def di_settings(settings: Settings) -> Settings:
    return settings.replace(reach_spacing_4d_m=0.3, reach_velocity_points=9, reach_confirm_4d=True)


def _piece(formula: str, mission: Mission, settings: Settings):  # type: ignore[no-untyped-def]
    report = check_feasibility(
        {"stl_formula": formula}, mission, level=0, settings=settings, pictures="none"
    )
    (piece,) = report.subformulas
    return piece


def test_abstraction_and_4d_agree_when_the_vehicle_is_agile(di_settings: Settings) -> None:
    mission = small(accel=2.0)
    abstract = _piece("F[0,7] goal", mission, di_settings.replace(reach_confirm_4d=False))
    confirmed = _piece("F[0,7] goal", mission, di_settings)
    assert (abstract.verdict, abstract.method, abstract.necessary_only) == (
        "feasible",
        "2d-abstraction",  # per-axis speed: no exact shortest path, the 2-D grid
        True,
    )
    assert (confirmed.verdict, confirmed.method, confirmed.necessary_only) == (
        "feasible",
        "4d-grid",
        False,
    )
    # too soon for both: the abstraction's infeasibility is sound, the 4-D grid agrees
    too_soon = _piece("F[0,1] goal", mission, di_settings)
    assert (too_soon.verdict, too_soon.method) == ("infeasible", "2d-abstraction")
    # with norm bounds the abstraction's exact shortest path (3 m at 1 m/s) decides it
    norm = small(accel=2.0, limit="norm")
    assert _piece("F[0,2] goal", norm, di_settings).method == "shortest-path-abstraction"
    assert _piece("F[0,2] goal", norm, di_settings).verdict == "infeasible"


def test_abstraction_is_only_necessary_for_a_sluggish_vehicle(di_settings: Settings) -> None:
    # a = 0.25 m/s^2: in 4 s from rest the vehicle covers 2 m (< 3 m); the single integrator 4 m
    mission = small(accel=0.25)
    abstract = _piece("F[0,4] goal", mission, di_settings.replace(reach_confirm_4d=False))
    assert abstract.verdict == "feasible" and abstract.necessary_only
    confirmed = _piece("F[0,4] goal", mission, di_settings)
    # the 4-D grid never calls it feasible; its value (1.26 m against the true 1 m) is within
    # the sound tolerance of this coarse grid (braking-time spacing 1 m, 4 m of travel):
    # infeasible needs a finer velocity grid, so marginal is the honest answer here
    assert confirmed.method == "4d-grid" and confirmed.verdict in ("infeasible", "marginal")
    assert confirmed.value_at_start is not None and confirmed.value_at_start > 0.5


def test_velocity_pieces_go_to_the_4d_grid(
    di_settings: Settings, monkeypatch: pytest.MonkeyPatch
) -> None:
    mission = small(accel=1.0)
    slow_arrival = "F[0,8](goal & vx <= 0.3 & vx >= -0.3 & vy <= 0.3 & vy >= -0.3)"
    # by default one straight rest-to-rest flight proves it (reach.moves) before the grid
    piece = _piece(slow_arrival, mission, di_settings.replace(reach_confirm_4d=False))
    assert (piece.verdict, piece.method) == ("feasible", "move-witness")
    # without that witness the 4-D grid decides, and agrees
    monkeypatch.setattr(moves, "witness", lambda *args: None)
    piece = _piece(slow_arrival, mission, di_settings.replace(reach_confirm_4d=False))
    assert (piece.verdict, piece.method) == ("feasible", "4d-grid")
