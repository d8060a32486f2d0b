"""stlpy's benchmark scenarios rewritten as our missions and specs (tests and bench).

The numbers are those of ``stlpy.benchmarks`` and its examples (regions, seeds, start
states, ``|u| <= 0.5``, ``|v| <= 1`` per axis, workspace = its state bounds); the dynamics are our
exact ZOH double integrator at 1 s steps (stlpy's own ``DoubleIntegrator`` is the Euler
version; the oracle tests hand stlpy our matrices so both plan the same system). The
random scenarios regenerate stlpy's regions from its seeds with the same legacy
``RandomState`` stream. Obstacles are ``role: area`` by default: the spec already avoids
them, so the MILP is exactly stlpy's problem (with ``obstacle_role="obstacle"`` the map
adds its own between-sample avoidance).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from stl_preflight.mission.model import Mission

Box = tuple[float, float, float, float]


@dataclass(frozen=True)
class Scenario:
    """A benchmark case: our mission and spec, plus what stlpy needs to rebuild it."""

    name: str
    mission: Mission
    spec: dict[str, Any]
    horizon: int
    stlpy_args: dict[str, Any]


def _mission(
    name: str,
    regions: list[tuple[str, Box, str]],
    start: tuple[float, float],
    horizon: int,
    workspace: tuple[tuple[float, float], tuple[float, float]] = ((0.0, 10.0), (0.0, 10.0)),
) -> Mission:
    return Mission.model_validate(
        {
            "name": name,
            "description": f"stlpy benchmark scenario {name}",
            "workspace": {"x": list(workspace[0]), "y": list(workspace[1])},
            "time_step_s": 1.0,
            "horizon_steps": horizon,
            "vehicle": {  # stlpy bounds each axis (a box), not the norm
                "model": "double_integrator",
                "max_speed": 1.0,
                "max_accel": 0.5,
                "speed_limit": "per_axis",
                "accel_limit": "per_axis",
            },
            "start": {"x": start[0], "y": start[1]},
            "regions": [{"name": n, "box": list(b), "role": role} for n, b, role in regions],
        }
    )


def _spec(formula: str) -> dict[str, Any]:
    return {"stl_formula": formula, "atomic_predicates": {}, "time_unit": "step"}


def reach_avoid(t: int = 20, obstacle_role: str = "area") -> Scenario:
    goal, obs = (7.0, 8.0, 8.0, 9.0), (3.0, 5.0, 4.0, 6.0)
    m = _mission(
        "reach-avoid", [("goal", goal, "goal"), ("obs", obs, obstacle_role)], (1.0, 2.0), t
    )
    return Scenario(
        "reach-avoid",
        m,
        _spec(f"G[0,{t}](!obs) & F[0,{t}](goal)"),
        t,
        {"goal_bounds": goal, "obstacle_bounds": obs, "T": t},
    )


def either_or(t: int = 20, dwell: int = 5, obstacle_role: str = "area") -> Scenario:
    goal, t1, t2, obs = (
        (7.0, 8.0, 8.0, 9.0),
        (1.0, 2.0, 6.0, 7.0),
        (7.0, 8.0, 4.5, 5.5),
        (3.0, 5.0, 4.0, 6.0),
    )
    regions = [
        ("goal", goal, "goal"),
        ("t1", t1, "goal"),
        ("t2", t2, "goal"),
        ("obs", obs, obstacle_role),
    ]
    m = _mission("either-or", regions, (2.0, 2.0), t)
    f = f"F[0,{t - dwell}](G[0,{dwell}](t1) | G[0,{dwell}](t2)) & G[0,{t}](!obs) & F[0,{t}](goal)"
    return Scenario(
        "either-or",
        m,
        _spec(f),
        t,
        {
            "goal": goal,
            "target_one": t1,
            "target_two": t2,
            "obstacle": obs,
            "T": t,
            "T_dwell": dwell,
        },
    )


def narrow_passage(t: int = 25, obstacle_role: str = "area") -> Scenario:
    obstacles = [
        (2.0, 5.0, 4.0, 6.0),
        (5.5, 9.0, 3.8, 5.7),
        (4.6, 8.0, 0.5, 3.5),
        (2.2, 4.4, 6.4, 11.0),
    ]
    goals = [(7.0, 8.0, 8.0, 9.0), (9.5, 10.5, 1.5, 2.5)]
    regions = [(f"o{i + 1}", b, obstacle_role) for i, b in enumerate(obstacles)]
    regions += [(f"g{i + 1}", b, "goal") for i, b in enumerate(goals)]
    m = _mission("narrow-passage", regions, (3.0, 3.6), t, workspace=((0.0, 12.0), (0.0, 12.0)))
    f = f"F[0,{t}](g1 | g2) & G[0,{t}](!o1 & !o2 & !o3 & !o4)"
    return Scenario("narrow-passage", m, _spec(f), t, {"T": t})


def multitarget(
    t: int = 15,
    num_obstacles: int = 1,
    groups: int = 3,
    per_group: int = 2,
    seed: int = 0,
    obstacle_role: str = "area",
) -> Scenario:
    rng = np.random.RandomState(seed)  # the legacy stream np.random.seed(seed) gives stlpy
    obstacles = []
    for _ in range(num_obstacles):
        x, y = rng.uniform(0, 9), rng.uniform(0, 9)
        obstacles.append((x, x + 2, y, y + 2))
    targets = []
    for _ in range(groups):
        grp = []
        for _ in range(per_group):
            x, y = rng.uniform(0, 9), rng.uniform(0, 9)
            grp.append((x, x + 1, y, y + 1))
        targets.append(grp)
    regions = [(f"o{i + 1}", b, obstacle_role) for i, b in enumerate(obstacles)]
    for gi, grp in enumerate(targets):
        regions += [(f"t{gi + 1}_{j + 1}", b, "goal") for j, b in enumerate(grp)]
    m = _mission("multitarget", regions, (5.0, 2.0), t)
    avoid = " & ".join(f"!o{i + 1}" for i in range(num_obstacles))
    reach = " & ".join(
        f"F[0,{t}](" + " | ".join(f"t{gi + 1}_{j + 1}" for j in range(per_group)) + ")"
        for gi in range(groups)
    )
    args = {
        "num_obstacles": num_obstacles,
        "num_groups": groups,
        "targets_per_group": per_group,
        "T": t,
        "seed": seed,
    }
    return Scenario("multitarget", m, _spec(f"G[0,{t}]({avoid}) & {reach}"), t, args)


def door_puzzle(t: int = 35, pairs: int = 2, obstacle_role: str = "area") -> Scenario:
    goal = (14.1, 14.9, 4.1, 5.9)
    obstacles = [
        (8, 15.01, -0.01, 4),
        (8, 15.01, 6, 10.01),
        (3.5, 5, -0.01, 2.5),
        (-0.01, 2.5, 4, 6),
        (3.5, 5, 7.5, 10.01),
    ]
    doors = [
        (12.8, 14, 3.99, 6.01),
        (11.5, 12.7, 3.99, 6.01),
        (10.2, 11.4, 3.99, 6.01),
        (8.9, 10.1, 3.99, 6.01),
    ]
    keys = [(1, 2, 1, 2), (1, 2, 8, 9), (6, 7, 8, 9), (6, 7, 1, 2)]
    regions: list[tuple[str, Box, str]] = [("goal", goal, "goal")]
    regions += [(f"o{i + 1}", tuple(map(float, b)), obstacle_role) for i, b in enumerate(obstacles)]  # type: ignore[misc]
    regions += [(f"d{i + 1}", tuple(map(float, doors[i])), "zone") for i in range(pairs)]  # type: ignore[misc]
    regions += [(f"k{i + 1}", tuple(map(float, keys[i])), "goal") for i in range(pairs)]  # type: ignore[misc]
    m = _mission("door-puzzle", regions, (6.0, 1.0), t, workspace=((-0.5, 15.5), (-0.5, 10.5)))
    avoid = " & ".join(f"!o{i + 1}" for i in range(len(obstacles)))
    keys_f = " & ".join(f"(!d{i + 1} U[0,{t}] k{i + 1})" for i in range(pairs))
    f = f"G[0,{t}]({avoid}) & {keys_f} & F[0,{t}](goal)"
    return Scenario("door-puzzle", m, _spec(f), t, {"T": t, "N": pairs})


def stepping_stones(t: int = 15, stones: int = 10, seed: int = 1) -> Scenario:
    rng = np.random.RandomState(seed)
    boxes = []
    for _ in range(stones):
        x, y = rng.uniform(0, 9), rng.uniform(0, 9)
        boxes.append((x, x + 1, y, y + 1))
    regions = [(f"s{i + 1}", b, "area") for i, b in enumerate(boxes)]
    # stlpy starts at (2.0, 1.3) with seed 1 and 15 stones; start on the first stone instead
    # when the chosen stones do not cover that point (the spec holds from step 0).
    sx, sy = (boxes[0][0] + boxes[0][1]) / 2, (boxes[0][2] + boxes[0][3]) / 2
    m = _mission("stepping-stones", regions, (sx, sy), t)
    on_any = " | ".join(f"s{i + 1}" for i in range(stones))
    f = f"G[0,{t}]({on_any}) & F[0,{t}](s{stones})"
    return Scenario(
        "stepping-stones",
        m,
        _spec(f),
        t,
        {"num_stones": stones, "T": t, "seed": seed, "start": (sx, sy)},
    )


def all_scenarios() -> list[Scenario]:
    """The six scenarios at the sizes the tests and the benchmark use."""
    return [
        reach_avoid(),
        either_or(),
        narrow_passage(),
        multitarget(),
        door_puzzle(),
        stepping_stones(),
    ]
