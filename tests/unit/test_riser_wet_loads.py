"""Consistent wave-zone loads of the lumped riser (docs/theory.md#hydrodynamic-loads).

References computed another way: the shape-function integrals by adaptive quadrature
(``scipy.integrate.quad``), and the exponential depth profile of linear wave kinematics
integrated in closed form.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tensim.physics.riser import wet_shares
from tensim.physics.riser_hydro import WAVE_ZONE_DEPTH, load_quadrature


def _shares_by_quadrature(z_a: float, z_b: float) -> tuple[float, float]:
    """int over the element of (1 - t, t) * [z(t) < 0] dt, by scipy's adaptive quadrature."""

    def wet(t: float) -> float:
        return 1.0 if z_a + t * (z_b - z_a) < 0.0 else 0.0

    crossing = [-z_a / (z_b - z_a)] if (z_a < 0.0) != (z_b < 0.0) else None
    lower = quad(lambda t: (1 - t) * wet(t), 0, 1, points=crossing, epsabs=1e-13)[0]
    upper = quad(lambda t: t * wet(t), 0, 1, points=crossing, epsabs=1e-13)[0]
    return lower, upper


@pytest.mark.parametrize(
    "z_a, z_b", [(-7.0, 2.0), (2.0, -7.0), (-30.0, -21.0), (3.0, 12.0), (-0.5, 8.5), (-9.0, 0.0)]
)
def test_wet_shares_are_the_shape_function_integrals(z_a, z_b):
    lower, upper = wet_shares(np.array([z_a, z_b]))
    expected = _shares_by_quadrature(z_a, z_b)
    assert (lower[0], upper[0]) == pytest.approx(expected, abs=1e-10)


def test_wet_shares_sum_to_the_wetted_fraction():
    z = np.array([-40.0, -31.0, -22.0, -13.0, -4.0, 5.0, 14.0])
    lower, upper = wet_shares(z)
    fraction = np.clip(-z[:-1] / (z[1:] - z[:-1]), 0.0, 1.0)
    fraction[z[1:] <= 0.0] = 1.0
    assert lower + upper == pytest.approx(fraction, abs=1e-14)


def _node_mean(z: np.ndarray, i: int, profile) -> float:
    """int N_i f ds / int N_i ds over node i's wetted tributary (vertical riser)."""
    top, bottom = 0.0, 0.0
    for j in (i - 1, i):
        if not 0 <= j < z.size - 1:
            continue
        z_a, z_b = z[j], z[j + 1]
        shape = (
            (lambda s, a=z_a, b=z_b: (s - a) / (b - a))
            if j == i - 1
            else (lambda s, a=z_a, b=z_b: (b - s) / (b - a))
        )
        high = min(z_b, 0.0)
        if high <= z_a:
            continue
        top += quad(lambda s, f=shape: f(s) * profile(s), z_a, high, epsabs=1e-13)[0]
        bottom += quad(shape, z_a, high, epsabs=1e-13)[0]
    return top / bottom


def test_wave_zone_nodes_see_the_shape_weighted_mean_of_the_kinematics():
    """Vertical riser with 9 m elements piercing the surface, kinematics e^{kz} (T = 10 s):
    each wave-zone node's weighted value is the shape-weighted mean over its wetted
    tributary (3 Gauss points per element, exact to degree 5: the error of e^{kz} over 9 m
    is of order (k l)^6 / 2e6, below 1e-6)."""
    k = (2 * math.pi / 10.0) ** 2 / 9.80665
    z = np.arange(-60.0, 12.0, 9.0)  # nodes at -60 ... +3; the element (-6, +3) pierces
    x = np.zeros_like(z)
    px, pz, node, point, weight = load_quadrature(x, z)
    assert np.all(pz <= 0.0)
    profile = np.exp(k * pz)
    for i in range(z.size):
        mine = node == i
        if z[i] - 9.0 >= 0.0:  # no wetted tributary
            assert not mine.any()
            continue
        value = float(np.sum(weight[mine] * profile[point[mine]]))
        assert value == pytest.approx(_node_mean(z, i, lambda s: math.exp(k * s)), rel=1e-6)
    # the dry node above the surface sees the kinematics of the wet part below it, which a
    # point value at the node (in air: zero) would miss
    assert float(np.sum(weight[node == z.size - 1] * profile[point[node == z.size - 1]])) > 0.8


def test_deep_nodes_take_their_own_kinematics():
    z = np.linspace(-1500.0, 11.0, 61)
    x = np.zeros_like(z)
    px, pz, node, point, weight = load_quadrature(x, z)
    for i in np.flatnonzero(z + 40.0 < -WAVE_ZONE_DEPTH):
        mine = node == i
        assert mine.sum() == 1
        assert pz[point[mine]][0] == z[i]
        assert weight[mine][0] == pytest.approx(1.0, abs=1e-15)
    # every node has a wetted tributary (the top element pierces the surface): weights sum to 1
    assert np.bincount(node, weights=weight) == pytest.approx(np.ones(z.size), abs=1e-14)
