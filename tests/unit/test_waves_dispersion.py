"""Exact finite-depth dispersion relation omega^2 = g k tanh(k h) (tensim.physics.waves)."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from tensim.physics.waves import STANDARD_GRAVITY, wavelength, wavenumber

G = STANDARD_GRAVITY


def test_residual_below_1e_12_over_periods_and_depths() -> None:
    periods = np.geomspace(1.0, 30.0, 200)
    depths = np.geomspace(1.0, 5000.0, 150)
    omega = 2.0 * np.pi / periods
    for depth in depths:
        k = wavenumber(omega, depth)
        residual = np.abs(G * k * np.tanh(k * depth) - omega**2) / omega**2
        assert residual.max() < 1e-12, depth


def test_vectorised_over_any_shape() -> None:
    omega = np.linspace(0.2, 3.0, 12).reshape(3, 4)
    k = wavenumber(omega, 80.0)
    assert k.shape == (3, 4)
    assert k[1, 2] == pytest.approx(float(wavenumber(omega[1, 2], 80.0)), rel=1e-15)


def test_deep_water_limit() -> None:
    # kh > 20: tanh(kh) = 1 - 8e-18, so k = omega^2 / g to machine precision.
    omega = 2.0 * np.pi / np.array([3.0, 5.0, 8.0])
    k = wavenumber(omega, 5000.0)
    np.testing.assert_allclose(k, omega**2 / G, rtol=1e-14)
    np.testing.assert_allclose(wavenumber(omega, math.inf), omega**2 / G, rtol=0)


def test_shallow_water_limit() -> None:
    # kh = 0.067 for T = 30 s in 1 m: k = k0 (1 + (k0 h)^2/6 + 11 (k0 h)^4/360 + ...),
    # k0 = omega / sqrt(g h): the first correction is 7.5e-4, the next 6e-7.
    omega = 2.0 * np.pi / 30.0
    depth = 1.0
    k = float(wavenumber(omega, depth))
    k_shallow = omega / math.sqrt(G * depth)
    assert k == pytest.approx(k_shallow, rel=1e-3)
    kh = k_shallow * depth
    assert k == pytest.approx(k_shallow * (1 + kh**2 / 6), rel=1e-6)
    assert k == pytest.approx(k_shallow * (1 + kh**2 / 6 + 11 * kh**4 / 360), rel=1e-8)


def test_matches_30_digit_reference() -> None:
    mpmath.mp.dps = 30
    omega = 2 * mpmath.pi / mpmath.mpf("12.3")
    depth = mpmath.mpf("87.6")
    g = mpmath.mpf("9.80665")
    k_ref = mpmath.findroot(lambda k: g * k * mpmath.tanh(k * depth) - omega**2, omega**2 / g)
    k = float(wavenumber(2 * math.pi / 12.3, 87.6))
    assert abs(k - float(k_ref)) / float(k_ref) < 1e-12


def test_zero_frequency_and_wavelength() -> None:
    assert float(wavenumber(0.0, 100.0)) == 0.0
    # Deep water L0 = g T^2 / (2 pi) = 156.13 m for T = 10 s.
    assert wavelength(10.0, 1500.0) == pytest.approx(G * 100 / (2 * math.pi), rel=1e-12)


def test_bad_depth_is_refused() -> None:
    with pytest.raises(ValueError, match=r"depth must be > 0 \(got -3.0 m\)"):
        wavenumber(1.0, -3.0)
