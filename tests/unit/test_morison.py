"""Morison force on a fixed or moving cylinder segment, against hand-computed values."""

from __future__ import annotations

import math

import numba
import numpy as np
import pytest

from tensim.physics.morison import morison_force

RHO = 1025.0
ZERO = np.zeros((1, 3))
VERTICAL = np.array([[0.0, 0.0, 1.0]])


def test_steady_current_drag_on_a_fixed_vertical_cylinder() -> None:
    # D = 0.5334 m, L = 25 m, Cd = 1.2, U = 1.5 m/s: F = 0.5 * 1025 * 1.2 * 0.5334 * 25 *
    # 1.5^2 = 18452.31 N along the current; inertia zero in steady flow.
    flow = np.array([[1.5, 0.0, 0.0]])
    force = morison_force(flow, ZERO, ZERO, ZERO, VERTICAL, 0.5334, 25.0, 1.2, 1.0, 0.0, RHO)
    np.testing.assert_allclose(force, [[18452.31, 0.0, 0.0]], rtol=1e-6)


def test_sinusoidal_flow_drag_and_inertia() -> None:
    # u = U sin(w t), a = U w cos(w t); U = 2 m/s, T = 10 s, D = 1 m, L = 1 m, Cd = 1,
    # Ca = 1: at t = 0 only inertia: rho (1 + Ca) pi/4 D^2 U w
    # = 1025 pi^2 / 5 = 2023.269 N; at t = T/4 only drag: 0.5 * 1025 * 1 * 1 * 4 = 2050 N.
    u_amp, omega = 2.0, 2 * math.pi / 10.0
    t = np.array([0.0, 2.5])
    velocity = np.column_stack([u_amp * np.sin(omega * t), np.zeros(2), np.zeros(2)])
    acceleration = np.column_stack([u_amp * omega * np.cos(omega * t), np.zeros(2), np.zeros(2)])
    tangent = np.repeat(VERTICAL, 2, axis=0)
    zeros = np.zeros((2, 3))
    force = morison_force(
        velocity, acceleration, zeros, zeros, tangent, 1.0, 1.0, 1.0, 1.0, 0.0, RHO
    )
    assert force[0, 0] == pytest.approx(1025 * math.pi**2 / 5, rel=1e-12)
    assert force[1, 0] == pytest.approx(2050.0, rel=1e-12)
    assert np.all(force[:, 1:] == 0.0)


def test_relative_velocity_normal_components_and_axial_drag() -> None:
    # Member along x moving at (0, 0.5, 0) in a flow (2, 1, 0): normal relative velocity
    # (0, 0.5, 0) -> drag 0.5 rho Cd D L 0.25 along y; axial relative velocity 2 m/s ->
    # skin friction 0.5 rho cd_axial pi D L 4 along x. Member acceleration (0, 0, 3) ->
    # added-mass reaction -rho Ca pi/4 D^2 L 3 along z; the axial fluid acceleration is ignored.
    tangent = np.array([[2.0, 0.0, 0.0]])  # normalised inside
    fluid_v, fluid_a = np.array([[2.0, 1.0, 0.0]]), np.array([[5.0, 0.0, 0.0]])
    member_v, member_a = np.array([[0.0, 0.5, 0.0]]), np.array([[0.0, 0.0, 3.0]])
    d, length, cd, ca, cd_axial = 0.8, 3.0, 1.1, 0.9, 0.02
    force = morison_force(
        fluid_v, fluid_a, member_v, member_a, tangent, d, length, cd, ca, cd_axial, RHO
    )
    expected = [
        0.5 * RHO * cd_axial * math.pi * d * length * 4.0,
        0.5 * RHO * cd * d * length * 0.25,
        -RHO * ca * math.pi / 4 * d**2 * length * 3.0,
    ]
    np.testing.assert_allclose(force[0], expected, rtol=1e-12)


def test_numba_compiled_gives_the_same_numbers() -> None:
    rng = np.random.default_rng(3)
    m = 50
    arrays = [rng.normal(size=(m, 3)) for _ in range(5)]
    per_segment = [rng.uniform(0.3, 1.0, m), rng.uniform(1, 5, m), rng.uniform(0.6, 1.5, m)]
    compiled = numba.njit(cache=False)(morison_force)
    for coefficients in ((0.5, 2.0, 1.2, 1.0, 0.01), (*per_segment, 1.0, 0.01)):
        expected = morison_force(*arrays, *coefficients, RHO)
        np.testing.assert_allclose(compiled(*arrays, *coefficients, RHO), expected, rtol=1e-14)
