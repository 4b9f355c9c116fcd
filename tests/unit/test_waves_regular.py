"""Regular waves (Airy, Stokes 2), kinematics profiles, ramp, calm water, build_wave_field."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.case.waves_schema import WavesSection
from tensim.model.waves import build_wave_field
from tensim.physics.waves import (
    STANDARD_GRAVITY,
    WaveField,
    ramp_factor,
    regular_components,
    wavenumber,
)

G = STANDARD_GRAVITY
ORIGIN = np.array([0.0])


def stokes(a: float, period: float = 10.0, depth: float = 1500.0, **kw: float) -> WaveField:
    return WaveField(regular_components(a, period, 0.0, 0.0, depth), 0.0, second_order=True, **kw)


def test_stokes2_crest_and_trough_of_the_paper_wave() -> None:
    # docs/theory.md#airy-and-stokes-second-order: a = 5 m, T = 10 s, depth 1500 m: crest 5.503 m,
    # trough -4.497 m (deep water: +-a + k a^2 / 2 with k = 0.040255 rad/m). Sampled at dt = T/1000,
    # so the sampled extremes are within a (1 - cos(2 pi/1000)) = 1e-4 m of the true ones.
    eta = stokes(5.0).elevation(0.0, 0.01, 1001, ORIGIN, ORIGIN)[:, 0]
    assert eta.max() == pytest.approx(5.503, abs=1e-3)
    assert eta.min() == pytest.approx(-4.497, abs=1e-3)
    k = float(wavenumber(2 * math.pi / 10.0, 1500.0))
    assert eta.max() == pytest.approx(5.0 + k * 25.0 / 2.0, abs=2e-4)


def test_second_order_terms_vanish_as_amplitude_goes_to_zero() -> None:
    # In 30 m of water the bound harmonic and the second-order kinematics are not zero;
    # their ratio to the first-order part must fall like a (halving a halves the ratio).
    points = np.array([[0.0, 0.0, -5.0]])
    ratios = []
    for a in (0.4, 0.2, 0.1):
        full, linear = stokes(a, depth=30.0), WaveField(stokes(a, depth=30.0).components, 0.0)
        eta2 = full.elevation(0, 0.05, 200, ORIGIN, ORIGIN) - linear.elevation(
            0, 0.05, 200, ORIGIN, ORIGIN
        )
        u2 = full.kinematics(0, 0.05, 200, points)[0] - linear.kinematics(0, 0.05, 200, points)[0]
        p2 = full.dynamic_pressure(0, 0.05, 200, points) - linear.dynamic_pressure(
            0, 0.05, 200, points
        )
        ratios.append([np.abs(eta2).max() / a, np.abs(u2).max() / a, np.abs(p2).max() / a])
    ratios_array = np.array(ratios)
    assert np.all(ratios_array > 0)
    np.testing.assert_allclose(ratios_array[1] / ratios_array[0], 0.5, rtol=1e-6)
    np.testing.assert_allclose(ratios_array[2] / ratios_array[1], 0.5, rtol=1e-6)


def test_airy_kinematics_decay_as_exp_kz_in_deep_water() -> None:
    # Finite depth 1500 m, T = 10 s (L = 156 m): at heights more than 1.2 L above the seabed
    # the seabed term exp(-2k(z + h)) < exp(-4.8 pi) = 2.8e-7, so the profile is exp(kz)
    # within 1e-6.
    period, depth = 10.0, 1500.0
    field = WaveField(regular_components(1.0, period, 0.0, 0.0, depth), 0.0)
    k = float(wavenumber(2 * math.pi / period, depth))
    z = np.linspace(0.0, -depth + 1.2 * 2 * math.pi / k, 40)
    points = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
    # t = 0: u = omega a profile (crest), t = T/4: w = -omega a profile.
    u0 = field.kinematics(0.0, period / 4, 2, points)[0]
    pressure = field.dynamic_pressure(0.0, period / 4, 1, points)[0]
    np.testing.assert_allclose(u0[0, :, 0] / u0[0, 0, 0], np.exp(k * z), rtol=1e-6, atol=0)
    np.testing.assert_allclose(u0[1, :, 2] / u0[1, 0, 2], np.exp(k * z), rtol=1e-6, atol=0)
    np.testing.assert_allclose(pressure / pressure[0], np.exp(k * z), rtol=1e-6, atol=0)


def test_finite_depth_kinematics_satisfy_the_seabed_condition() -> None:
    depth = 40.0
    field = stokes(1.0, period=9.0, depth=depth)
    seabed = np.array([[0.0, 0.0, -depth], [25.0, -3.0, -depth]])
    velocity, acceleration = field.kinematics(0.0, 0.1, 90, seabed)
    scale = np.abs(velocity[..., 0]).max()
    assert scale > 0.1
    assert np.abs(velocity[..., 2]).max() < 1e-12 * scale
    assert np.abs(acceleration[..., 2]).max() < 1e-12 * scale


def test_points_above_the_surface_are_dry() -> None:
    field = stokes(2.0)
    points = np.array([[0.0, 0.0, 1.0]])
    velocity, acceleration = field.kinematics(0.0, 0.05, 200, points)
    eta = field.elevation(0.0, 0.05, 200, ORIGIN, ORIGIN)[:, 0]
    dry = eta < 1.0
    assert dry.any() and (~dry).any()
    assert np.all(velocity[dry] == 0.0) and np.all(acceleration[dry] == 0.0)
    assert np.all(np.abs(velocity[~dry, 0, 0]) > 0.0)
    pressure = field.dynamic_pressure(0.0, 0.05, 200, points)[:, 0]
    np.testing.assert_allclose(pressure[dry], 1025.0 * G * 1.0)


def test_heading_and_phase_convention() -> None:
    # eta = a cos(omega t - k (x cos b + y sin b) + phase).
    a, period, heading, phase = 1.5, 8.0, math.radians(30.0), math.radians(40.0)
    components = regular_components(a, period, heading, phase, 200.0)
    field = WaveField(components, 0.0)
    x, y = np.array([12.0, -7.0]), np.array([3.0, 20.0])
    eta = field.elevation(1.3, 0.7, 5, x, y)
    t = 1.3 + 0.7 * np.arange(5)[:, None]
    k, omega = components.k[0], components.omega[0]
    expected = a * np.cos(omega * t - k * (x * math.cos(heading) + y * math.sin(heading)) + phase)
    np.testing.assert_allclose(eta, expected, rtol=0, atol=1e-12)
    velocity, _ = field.kinematics(1.3, 0.7, 5, np.column_stack([x, y, [-3.0, -3.0]]))
    np.testing.assert_allclose(velocity[..., 1] / velocity[..., 0], math.tan(heading), rtol=1e-12)


def test_time_series_checks_transfer_rows() -> None:
    components = regular_components(1.0, 10.0, 0.0, 0.0, 100.0)
    with pytest.raises(ValueError, match="transfer must have 1 rows"):
        components.time_series(np.ones((2, 6)), 0.0, 0.1, 10)


def test_ramp_is_smooth_and_reaches_one() -> None:
    t = np.linspace(-5.0, 120.0, 12501)
    r = ramp_factor(t, 100.0)
    assert r[0] == 0.0 and r[-1] == 1.0
    assert np.all(np.diff(r) >= 0.0)
    assert float(ramp_factor(50.0, 100.0)) == pytest.approx(0.5)
    slope = np.gradient(r, t)
    assert (
        abs(slope[np.searchsorted(t, 0.0)]) < 1e-6 and abs(slope[np.searchsorted(t, 100.0)]) < 1e-6
    )
    np.testing.assert_array_equal(ramp_factor(t, 0.0), 1.0)


def test_build_calm_regular_and_defaults() -> None:
    calm = build_wave_field(None, 1500.0, G, 1000.0, None)
    assert calm.components.size == 0 and calm.ramp_duration == 0.0
    velocity, acceleration = calm.kinematics(0.0, 0.1, 10, np.array([[0.0, 0.0, -10.0]]))
    assert velocity.shape == (10, 1, 3) and not velocity.any() and not acceleration.any()
    assert not calm.elevation(0.0, 0.1, 10, ORIGIN, ORIGIN).any()
    assert not calm.dynamic_pressure(0.0, 0.1, 10, np.array([[0.0, 0.0, -10.0]])).any()
    waves = WavesSection(kind="stokes2", amplitude=5.0, period=15.0, heading_deg=90.0)
    field = build_wave_field(waves, 1500.0, G, 1000.0, None)
    assert field.ramp_duration == 150.0 and field.second_order and not field.stretching
    assert field.components.heading[0] == pytest.approx(math.pi / 2)
    assert build_wave_field(waves, 1500.0, G, 1000.0, 30.0).ramp_duration == 30.0
    irregular = build_wave_field(WavesSection(kind="pm", hs=5.0, tz=10.0), 1500.0, G, 1000.0, None)
    assert irregular.ramp_duration == 100.0 and irregular.stretching
