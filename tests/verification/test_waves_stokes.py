"""Airy and Stokes-2 fields satisfy the equations of potential flow (numerical checks).

Independent of the formulas' derivation: derivatives are taken by central differences of
the public elevation / kinematics / pressure functions (step 1e-3 m or s, truncation error
about 1e-7 relative for these wavelengths), so a wrong sign or factor in any term shows.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.physics.waves import STANDARD_GRAVITY, WaveField, regular_components

G = STANDARD_GRAVITY
RHO = 1025.0
STEP = 1e-3


def field(a: float, depth: float, second_order: bool, period: float = 10.0) -> WaveField:
    components = regular_components(a, period, 0.3, 0.7, depth)
    return WaveField(components, 0.0, second_order=second_order, water_density=RHO)


def at(f: WaveField, t: float, point: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    velocity, acceleration = f.kinematics(t, 0.0, 1, point[None, :])
    return (
        velocity[0, 0],
        acceleration[0, 0],
        float(f.dynamic_pressure(t, 0.0, 1, point[None, :])[0, 0]),
    )


@pytest.mark.parametrize("depth", [25.0, 150.0, math.inf])
def test_airy_satisfies_laplace_irrotationality_and_linear_surface_conditions(depth: float) -> None:
    f = field(1.0, depth, False)
    omega = float(f.components.omega[0])
    scale = omega * 1.0  # velocity scale [m/s]
    for t in np.linspace(0.0, 10.0, 5):
        for z in (-1.5, -4.0, -12.0):  # below the trough (a = 1 m): always wet
            p0 = np.array([2.0, -1.0, z])
            e = np.eye(3) * STEP
            grad = np.array(
                [(at(f, t, p0 + e[i])[0] - at(f, t, p0 - e[i])[0]) / (2 * STEP) for i in range(3)]
            )  # grad[i, j] = d u_j / d x_i
            assert abs(np.trace(grad)) < 1e-6 * scale  # continuity (Laplace for the potential)
            np.testing.assert_allclose(grad - grad.T, 0.0, atol=1e-6 * scale)  # irrotational
            # Local acceleration is the time derivative of the velocity.
            dudt = (at(f, t + STEP, p0)[0] - at(f, t - STEP, p0)[0]) / (2 * STEP)
            np.testing.assert_allclose(at(f, t, p0)[1], dudt, atol=1e-6 * scale * omega)
            # Linear momentum: rho du/dt = -grad p_dyn.
            grad_p = np.array(
                [(at(f, t, p0 + e[i])[2] - at(f, t, p0 - e[i])[2]) / (2 * STEP) for i in range(3)]
            )
            np.testing.assert_allclose(RHO * at(f, t, p0)[1], -grad_p, atol=1e-5 * RHO * G)
        # Surface z = 0: kinematic w = d eta/dt, dynamic p_dyn = rho g eta.
        xy = np.array([2.0]), np.array([-1.0])
        eta = f.elevation(t - STEP, STEP, 3, *xy)[:, 0]
        surface = np.array([2.0, -1.0, -1e-12])
        velocity, _, pressure = at(f, t, surface)
        if eta[1] >= 0.0:  # the point is wet
            assert velocity[2] == pytest.approx((eta[2] - eta[0]) / (2 * STEP), abs=1e-7)
            assert pressure == pytest.approx(RHO * G * eta[1], abs=1e-9 * RHO * G)


def surface_residuals(f: WaveField, period: float) -> tuple[float, float]:
    """Max over a period of the exact kinematic and dynamic free-surface residuals at z = eta."""
    kinematic, dynamic = [], []
    x, y = np.array([3.0]), np.array([1.0])
    for t in np.linspace(0.0, period, 9):
        eta = float(f.elevation(t, 0.0, 1, x, y)[0, 0])
        eta_t = float(np.diff(f.elevation(t - STEP, 2 * STEP, 2, x, y)[:, 0])[0]) / (2 * STEP)
        eta_x = float((f.elevation(t, 0, 1, x + STEP, y) - f.elevation(t, 0, 1, x - STEP, y))[0, 0])
        eta_y = float((f.elevation(t, 0, 1, x, y + STEP) - f.elevation(t, 0, 1, x, y - STEP))[0, 0])
        velocity, _, pressure = at(f, t, np.array([3.0, 1.0, eta - 1e-12]))
        slope_term = velocity[0] * eta_x + velocity[1] * eta_y
        kinematic.append(eta_t + slope_term / (2 * STEP) - velocity[2])
        dynamic.append((pressure - RHO * G * eta) / (RHO * G))  # total pressure at the surface
    return float(np.max(np.abs(kinematic))), float(np.max(np.abs(dynamic)))


@pytest.mark.parametrize("depth", [30.0, 100.0, math.inf])
def test_stokes2_surface_conditions_hold_to_third_order(depth: float) -> None:
    # Exact free-surface conditions at z = eta: a Stokes-2 solution leaves O(a^3) residuals,
    # so halving a divides them by 8; a linear wave leaves O(a^2) (ratio 4): the control.
    stokes = [surface_residuals(field(a, depth, True), 10.0) for a in (0.2, 0.1)]
    airy = [surface_residuals(field(a, depth, False), 10.0) for a in (0.2, 0.1)]
    for i in range(2):
        assert stokes[0][i] / stokes[1][i] == pytest.approx(8.0, rel=0.03)
        assert airy[0][i] / airy[1][i] == pytest.approx(4.0, rel=0.03)
        assert stokes[0][i] < 0.1 * airy[0][i]
