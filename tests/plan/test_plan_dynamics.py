"""Exact ZOH discretisation and the MILP container."""

from __future__ import annotations

import numpy as np

from stl_preflight.mission.model import Vehicle
from stl_preflight.plan.dynamics import discretise, expm
from stl_preflight.plan.model import ModelBuilder


def test_double_integrator_is_exact_zoh() -> None:
    dt = 0.7
    lin = discretise(
        Vehicle(model="double_integrator", max_speed=2.0, max_accel=0.5),
        {"x": (0, 10), "y": (0, 5)},
        dt,
    )
    eye = np.eye(2)
    assert np.allclose(lin.ad, np.block([[eye, dt * eye], [0 * eye, eye]]))
    assert np.allclose(lin.bd, np.vstack([dt**2 / 2 * eye, dt * eye]))
    assert lin.state_names == ("x", "y", "vx", "vy") and lin.input_names == ("ax", "ay")
    assert np.allclose(lin.input_hi, 0.5) and np.allclose(lin.state_hi, [10, 5, 2, 2])


def test_single_integrator_input_is_velocity() -> None:
    lin = discretise(
        Vehicle(model="single_integrator", max_speed=1.5), {"x": (0, 1), "y": (0, 1)}, 2.0
    )
    assert np.allclose(lin.ad, np.eye(2)) and np.allclose(lin.bd, 2.0 * np.eye(2))
    assert np.allclose(lin.input_hi, 1.5)


def test_expm_matches_rotation() -> None:
    theta = 2.5
    m = np.array([[0.0, -theta], [theta, 0.0]])
    expected = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])
    assert np.allclose(expm(m), expected, atol=1e-12)


def test_csc_sums_duplicates() -> None:
    mb = ModelBuilder()
    mb.add_cols(3, 0.0, 1.0)
    mb.add_rows(
        2, np.array([0, 0, 1, 1]), np.array([2, 2, 0, 1]), np.array([1.0, 2.0, 4.0, -1.0]), 0.0, 1.0
    )
    model = mb.build()
    start, index, value = model.csc()
    dense = np.zeros((2, 3))
    for c in range(3):
        for k in range(start[c], start[c + 1]):
            dense[index[k], c] += value[k]
    assert np.allclose(dense, [[0, 0, 3], [4, -1, 0]])
