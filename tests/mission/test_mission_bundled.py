"""The bundled missions: the school-bus facts exactly, and corridor / half-plane layouts
that are feasible (a hand-made witness route) or infeasible for the stated reason."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from stl_preflight.mission import bundled_missions, load_mission, parse_for_mission, set_size
from stl_preflight.mission.geometry import region_formula
from stl_preflight.mission.model import Mission
from stl_preflight.stl.ast import Always, And, Interval, Not, Ref, Spec, Until, conj
from stl_preflight.stl.robustness import robustness_at


def boxes(m: Mission) -> dict[str, tuple[float, ...]]:
    return {r.name: tuple(r.box) for r in m.regions if r.box is not None}


# --------------------------------------------------------------------------- school-bus


def test_school_bus_facts_exactly() -> None:
    m = load_mission("school-bus")
    assert m.workspace.x == (0, 10) and m.workspace.y == (0, 10)
    assert (m.start.x, m.start.y, m.start.vx, m.start.vy) == (9.5, 0.5, 0.0, 0.0)
    assert m.time_step_s == 30 and m.horizon_steps == 60 and m.clock_start == "08:30"
    assert m.horizon_steps * m.time_step_s == 30 * 60  # must finish within 30 minutes
    assert m.vehicle.model == "double_integrator"
    assert m.vehicle.max_speed == 1.0 and m.vehicle.max_accel == 0.5
    assert boxes(m) == {
        "start": (9, 10, 0, 1),
        "o1": (1, 4, 3, 5),
        "o2": (4, 7, 6, 10),
        "o3": (7, 9, 2, 4),
        "g1": (1, 2, 9, 10),
        "g2": (3, 4, 1, 2),
        "g3": (8, 9, 7, 8),
        "construction": (4, 5, 0, 6),
        "school": (7, 10, 6, 7),
    }
    roles = {r.name: r.role for r in m.regions}
    assert roles["start"] == "start"
    assert {n for n, r in roles.items() if r == "obstacle"} == {
        "o1",
        "o2",
        "o3",
        "construction",
        "school",
    }
    assert {n for n, r in roles.items() if r == "goal"} == {"g1", "g2", "g3"}
    # the start state is the centre of the start box
    s = m.region("start")
    assert s is not None and s.box is not None
    assert ((s.box[0] + s.box[1]) / 2, (s.box[2] + s.box[3]) / 2) == (m.start.x, m.start.y)


def test_school_zone_closed_for_the_whole_mission_construction_never() -> None:
    m = load_mission("school-bus")
    school, construction = m.region("school"), m.region("construction")
    assert school is not None and construction is not None
    assert school.active_clock == (("08:00", "09:00"),)
    assert all(m.is_active(school, k) for k in range(0, 61))  # 08:30 .. 09:00
    assert not m.is_active(school, 61)  # 09:00:30
    assert m.clock_at(0) == "08:30" and m.clock_at(60) == "09:00"
    assert construction.active == ()
    assert not any(m.is_active(construction, k) for k in range(0, 61))
    assert m.active_windows(m.region("o1")) is None  # type: ignore[arg-type]


def test_g3_is_sealed_by_o2_and_the_school_zone() -> None:
    m = load_mission("school-bus")
    b = boxes(m)
    o2, school, g3 = b["o2"], b["school"], b["g3"]
    # pocket [7,10] x [7,10]: o2 on the left up to the top edge, school below across to the right edge
    assert o2[1] == school[0] == 7 and o2[3] == m.workspace.y[1]
    assert school[1] == m.workspace.x[1] and o2[2] <= school[2] and school[3] <= g3[2]
    assert g3[0] >= o2[1] and g3[1] <= m.workspace.x[1]


# --------------------------------------------------------------------------- witnesses


def route(points: list[tuple[float, float]], step_m: float, steps: int) -> dict[str, np.ndarray]:
    """Samples along a polyline, ``step_m`` apart, then hovering at the end (steps+1 samples)."""
    out = [points[0]]
    carry = 0.0
    for (x0, y0), (x1, y1) in itertools.pairwise(points):
        seg = math.hypot(x1 - x0, y1 - y0)
        d = step_m - carry
        while d <= seg:
            out.append((x0 + (x1 - x0) * d / seg, y0 + (y1 - y0) * d / seg))
            d += step_m
        carry = seg - (d - step_m)
    out.append(points[-1])
    assert len(out) <= steps + 1, f"route needs {len(out)} samples, horizon allows {steps + 1}"
    out += [points[-1]] * (steps + 1 - len(out))
    xs, ys = np.array(out).T
    return {"x": xs, "y": ys, "vx": np.gradient(xs), "vy": np.gradient(ys)}


def map_obstacles(m: Mission) -> list[Always]:
    out = []
    for r in m.obstacles():
        windows = m.active_windows(r)
        body = Not(Ref(r.name, region_formula(r, m.state_vars)))
        if windows is None:
            out.append(Always(Interval(0, m.horizon_steps), body))
        for a, b in windows or ():
            lo, hi = max(a, 0), min(b, m.horizon_steps)
            if lo <= hi:
                out.append(Always(Interval(lo, hi), body))
    return out


def level1(f):
    """!t U g → G !t & F g (the conservative rewrite), applied at the top level."""
    from stl_preflight.stl.ast import Eventually

    if isinstance(f, And):
        return And(tuple(level1(g) for g in f.args))
    if isinstance(f, Until):
        return And((Always(Interval(0, f.interval.hi), f.left), Eventually(f.interval, f.right)))
    return f


def witness_margin(m: Mission, spec: Spec, signals: dict[str, np.ndarray]) -> float:
    f = conj([level1(spec.formula), *map_obstacles(m)])
    return robustness_at(
        f,
        signals,
        time_unit=spec.time_unit,
        time_step_s=m.time_step_s,
        horizon_steps=m.horizon_steps,
    )


CORRIDOR_ROUTE = [
    (1.5, 2.5),
    (3.2, 1.5),
    (4.8, 1.5),
    (6.0, 2.5),
    (10.0, 4.5),
    (10.0, 6.2),
    (9.5, 8.0),
]
HALF_PLANE_ROUTE = [(3.0, -5.0), (3.5, -1.0), (6.0, -0.7), (3.5, 0.3), (3.8, 3.0), (3.5, 5.0)]
SCHOOL_BUS_ROUTE = [
    (9.5, 0.5),
    (3.5, 1.5),
    (0.5, 2.5),
    (1.5, 9.5),
    (2.5, 5.5),
    (6.5, 5.5),
    (6.5, 1.5),
    (9.5, 0.5),
]


def path_length(points: list[tuple[float, float]]) -> float:
    return sum(math.dist(p, q) for p, q in itertools.pairwise(points))


@pytest.mark.parametrize(
    ("mission", "example", "points", "speed_fraction"),
    [
        ("corridor", "correct", CORRIDOR_ROUTE, 0.5),
        ("corridor", "llm-style", CORRIDOR_ROUTE, 0.5),
        ("half-plane", "correct", HALF_PLANE_ROUTE, 0.5),
        ("half-plane", "llm-style", HALF_PLANE_ROUTE, 0.5),
        ("school-bus", "without-g3", SCHOOL_BUS_ROUTE, 0.02),
    ],
)
def test_feasible_examples_have_a_witness_even_after_level1(
    mission: str, example: str, points: list[tuple[float, float]], speed_fraction: float
) -> None:
    """A route at half the speed limit (per step: well under max_accel too) satisfies the
    example's spec with the untils split as level 1 does and with the map's obstacles."""
    m = load_mission(mission)
    ex = next(e for e in m.examples if e.name == example)
    assert ex.expected == "feasible"
    step_m = speed_fraction * m.vehicle.max_speed * m.time_step_s
    assert step_m <= m.vehicle.accel * m.time_step_s**2  # reachable speed change per step
    signals = route(points, step_m, m.horizon_steps)
    assert path_length(points) <= 0.8 * m.vehicle.max_speed * m.horizon_steps * m.time_step_s
    rho = witness_margin(m, parse_for_mission(ex.spec, m), signals)
    assert rho > 0.1, f"{mission}/{example}: witness robustness {rho:.3f}"


def test_corridor_layout() -> None:
    m = load_mission("corridor")
    f = {r.name: region_formula(r, m.state_vars) for r in m.regions}
    assert set_size(And((f["g2"], f["r1"])), m) == 0.0  # g2 does not intersect r1
    assert set_size(And((f["g2"], f["r2"])), m) == pytest.approx(
        set_size(f["g2"], m)
    )  # g2 inside r2
    assert set_size(And((f["g1"], f["r1"])), m) == pytest.approx(set_size(f["g1"], m))
    assert m.time_step_s == 1.0 and m.horizon_steps == 30
    for name in ("O1", "O2", "O3"):
        assert m.region(name).role == "obstacle"  # type: ignore[union-attr]


def test_half_plane_layout() -> None:
    m = load_mission("half-plane")
    left, right = m.region("Left"), m.region("Right")
    assert left is not None and left.predicate == "x > 0"
    assert right is not None and right.predicate == "x < 0"
    assert m.start.x > 0
    f = {r.name: region_formula(r, m.state_vars) for r in m.regions}
    area = (m.workspace.x[1] - m.workspace.x[0]) * (m.workspace.y[1] - m.workspace.y[0])
    assert set_size(f["Left"], m) == pytest.approx(area / 2)
    assert set_size(And((f["g3"], f["Left"])), m) == 0.0  # the infeasible example's reason
    rd1 = m.region("rd1").box  # type: ignore[union-attr]
    rd2 = m.region("rd2").box  # type: ignore[union-attr]
    assert rd1 is not None and rd2 is not None
    assert rd1[3] - rd1[2] > rd1[1] - rd1[0]  # vertical
    assert rd2[1] - rd2[0] > rd2[3] - rd2[2]  # horizontal


def test_half_plane_too_soon_is_out_of_reach() -> None:
    m = load_mission("half-plane")
    g1 = m.region("g1").box  # type: ignore[union-attr]
    assert g1 is not None
    v, a, t = m.vehicle.max_speed, m.vehicle.accel, 5.0
    reach = v * t - v * v / (2 * a)  # from rest: accelerate to v, then cruise
    assert g1[2] - m.start.y > reach + 1.0


def test_goals_and_targets_well_inside_the_workspace() -> None:
    for m in bundled_missions():
        if m.name == "school-bus":
            continue  # the paper's facts: g1 touches the top edge
        ws = m.workspace
        for r in m.regions:
            if r.role in ("goal", "zone") and r.box is not None:
                x0, x1, y0, y1 = r.box
                assert min(x0 - ws.x[0], ws.x[1] - x1, y0 - ws.y[0], ws.y[1] - y1) >= 0.5, r.name


def test_every_example_parses_and_has_a_verdict_and_note() -> None:
    for m in bundled_missions():
        assert len(m.examples) >= 3
        assert {"correct", "llm-style"} <= {e.name for e in m.examples}
        assert any(e.expected == "infeasible" for e in m.examples)
        assert any(e.expected == "feasible" for e in m.examples)
        for e in m.examples:
            spec = parse_for_mission(e.spec, m)
            assert e.command and e.note and e.expected
            assert spec.formula is not None
