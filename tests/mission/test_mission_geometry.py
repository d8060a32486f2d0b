"""Regions as formulas, bounds, set sizes, and parsing a spec against a mission."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stl_preflight.errors import MissionError
from stl_preflight.mission import (
    load_mission,
    parse_for_mission,
    region_bounds,
    region_formula,
    set_size,
)
from stl_preflight.mission.geometry import formula_box, region_formulas, set_size_fn
from stl_preflight.mission.model import Mission, Region, Workspace
from stl_preflight.stl.ast import And, Eventually, Interval, Num, Predicate, Ref, Var
from stl_preflight.stl.decompose import decompose
from stl_preflight.stl.robustness import robustness

WS = Workspace(x=(0, 10), y=(0, 10))


def rho_at(f, x: float, y: float) -> float:
    sig = {"x": np.array([x]), "y": np.array([y]), "vx": np.zeros(1), "vy": np.zeros(1)}
    return float(robustness(f, sig, horizon_steps=1)[0])


def test_box_is_four_bounds() -> None:
    f = region_formula(Region(name="o1", box=(1, 4, 3, 5)))
    assert f == And(
        (
            Predicate(Var("x"), ">=", Num(1.0)),
            Predicate(Var("x"), "<=", Num(4.0)),
            Predicate(Var("y"), ">=", Num(3.0)),
            Predicate(Var("y"), "<=", Num(5.0)),
        )
    )


def test_3d_box_needs_a_3d_vehicle() -> None:
    r = Region(name="b", box=(0, 1, 0, 1, 0, 2))
    f = region_formula(r, ("x", "y", "z", "vx", "vy", "vz"))
    assert isinstance(f, And) and len(f.args) == 6
    with pytest.raises(MissionError, match="3-D box"):
        region_formula(r, ("x", "y", "vx", "vy"))


@pytest.mark.parametrize("vertices", [((0, 0), (4, 0), (4, 4)), ((4, 4), (4, 0), (0, 0))])
def test_convex_polygon_half_planes_either_orientation(vertices) -> None:
    f = region_formula(Region(name="tri", polygon=vertices))
    assert isinstance(f, And) and len(f.args) == 3
    assert all(isinstance(p, Predicate) for p in f.args)
    assert rho_at(f, 3, 1) == pytest.approx(
        min(1.0, 1.0, (3 - 1) / math.sqrt(2))
    )  # distance to nearest edge
    assert rho_at(f, 1, 3) < 0  # other side of the diagonal
    assert rho_at(f, 5, 1) == pytest.approx(-1.0)


def test_collinear_vertices_are_dropped() -> None:
    f = region_formula(Region(name="sq", polygon=((0, 0), (1, 0), (2, 0), (2, 2), (0, 2))))
    assert isinstance(f, And) and len(f.args) == 4
    assert formula_box(f) == {"y": (0.0, 2.0), "x": (0.0, 2.0)}


def test_non_convex_polygon_is_refused_with_fix() -> None:
    with pytest.raises(MissionError) as err:
        region_formula(Region(name="notch", polygon=((0, 0), (4, 0), (2, 1), (4, 4), (0, 4))))
    assert "not convex" in str(err.value) and "split it into convex polygons" in str(err.value)
    with pytest.raises(MissionError, match="crosses itself"):
        region_formula(Region(name="bow", polygon=((0, 0), (2, 2), (2, 0), (0, 2))))
    with pytest.raises(MissionError, match="zero area"):
        region_formula(Region(name="line", polygon=((0, 0), (1, 1), (2, 2))))


def test_predicate_region_parses_and_bad_text_is_a_mission_error() -> None:
    f = region_formula(Region(name="Left", predicate="x > 0"))
    assert f == Predicate(Var("x"), ">", Num(0.0))
    with pytest.raises(MissionError, match="Left"):
        region_formula(Region(name="Left", predicate="x >> 0"))


def test_region_bounds() -> None:
    assert region_bounds(Region(name="a", box=(-1, 4, 3, 12)), WS) == (0, 4, 3, 10)
    assert region_bounds(Region(name="a", box=(11, 12, 3, 4)), WS) is None
    assert region_bounds(Region(name="p", polygon=((1, 1), (3, 1), (2, 5))), WS) == (1, 3, 1, 5)
    assert region_bounds(Region(name="h", predicate="x > 4"), WS) == (4, 10, 0, 10)
    disk = region_bounds(Region(name="d", predicate="(x - 5)^2 + (y - 5)^2 <= 4"), WS)
    assert disk is not None
    assert all(abs(a - b) <= 0.06 for a, b in zip(disk, (3, 7, 3, 7), strict=True))
    with pytest.raises(MissionError, match="workspace"):
        region_bounds(Region(name="d", predicate="x^2 <= 4"))


def test_set_size_areas() -> None:
    m = load_mission("school-bus")
    f = region_formulas(m)
    assert set_size(f["o2"], m) == pytest.approx(12.0)
    assert set_size(f["school"], m) == pytest.approx(3.0)
    assert set_size(Eventually(Interval(0, 5), f["g1"]), m) == pytest.approx(
        1.0
    )  # stationary reading
    hp = load_mission("half-plane")
    assert set_size(region_formulas(hp)["Left"], hp) == pytest.approx(128.0)
    tri = region_formula(Region(name="tri", polygon=((0, 0), (4, 0), (4, 4))))
    assert set_size(tri, m) == pytest.approx(8.0, abs=0.2)


def test_parse_for_mission_resolves_region_names() -> None:
    m = load_mission("school-bus")
    spec = parse_for_mission({"stl_formula": "G[0,60] !o1 & F[0,60] g3"}, m)
    names = {g.name: g.body for g in _refs(spec.formula)}
    assert names["o1"] == region_formula(m.region("o1"))  # type: ignore[arg-type]
    assert set(names) == {"o1", "g3"}
    assert parse_for_mission(spec, m) is spec
    assert (
        parse_for_mission({"stl_formula": "F g1"}, "school-bus").formula
        == parse_for_mission({"stl_formula": "F g1"}, m).formula
    )


def test_level2_keeps_the_goal_under_F_with_set_size() -> None:
    m = load_mission("corridor")
    spec = parse_for_mission({"stl_formula": "F[0,30](r2 & g2)"}, m)
    d = decompose(spec, 2, set_size=set_size_fn(m))
    texts = [s.text for s in d.subformulas]
    assert texts == ["G[0,30] r2", "F[0,30] g2"]


def _refs(f):
    from stl_preflight.stl.ast import walk

    return [g for g in walk(f) if isinstance(g, Ref)]


def test_workspace_grid_for_3d_missions() -> None:
    m = Mission.model_validate(
        {
            "name": "cube",
            "workspace": {"x": [0, 2], "y": [0, 2], "z": [0, 2]},
            "horizon_steps": 5,
            "vehicle": {"model": "single_integrator_3d"},
            "start": {"x": 1, "y": 1, "z": 1},
            "regions": [{"name": "b", "box": [0, 1, 0, 1, 0, 1]}],
        }
    )
    assert set_size(region_formulas(m)["b"], m) == pytest.approx(1.0)


def test_grid_margin_in_chunks_equals_the_closed_form() -> None:
    """The chunked grid evaluation (many chunks on a 200 x 200 grid) gives, point by
    point, the robustness of a box computed directly: min of the four signed distances."""
    from stl_preflight.mission.geometry import MARGIN_CHUNK, grid_for, margin

    m = load_mission("school-bus")
    grid = grid_for(m)
    assert int(np.prod(grid.shape)) > 5 * MARGIN_CHUNK
    o1 = region_formulas(m)["o1"]  # box [1, 4, 3, 5]
    x, y = grid.signals["x"], grid.signals["y"]
    expected = np.minimum.reduce([x - 1, 4 - x, y - 3, 5 - y]).reshape(grid.shape)
    np.testing.assert_allclose(margin(o1, grid), expected)
