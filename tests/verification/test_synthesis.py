"""Irregular-sea synthesis: FFT (chirp-z) sums, statistics over seeds, Wheeler stretching."""

from __future__ import annotations

import numpy as np
import pytest

from tensim.physics import waves_synthesis as synthesis
from tensim.physics.spectra import make_spectrum
from tensim.physics.waves import WaveField, irregular_components, repeat_period

PAPER_SEA = make_spectrum("pm", 5.0, tz=10.0)  # docs/theory.md#irregular-seas, band 0.02-0.5 Hz


def direct(omega: np.ndarray, coefficients: np.ndarray, t: np.ndarray) -> np.ndarray:
    return (np.exp(1j * np.outer(t, omega)) @ coefficients).real


@pytest.mark.parametrize(("t0", "dt", "n"), [(0.0, 0.05, 30_000), (123.456, 0.0137, 9_000)])
def test_chirp_sum_equals_the_direct_sum(t0: float, dt: float, n: int) -> None:
    rng = np.random.default_rng(7)
    omega = 0.1 + 0.004 * np.arange(700)
    coefficients = rng.normal(size=(700, 2)) + 1j * rng.normal(size=(700, 2))
    fast = synthesis.harmonic_sum(omega, coefficients, t0, dt, n)
    pick = np.r_[0:40, n // 2 : n // 2 + 40, n - 40 : n]
    reference = direct(omega, coefficients, t0 + dt * pick)
    # Rounding of phases up to omega t = 400 rad, summed over 700 terms: 1e-11 of the scale.
    assert np.abs(fast[pick] - reference).max() < 1e-11 * np.abs(coefficients).sum(axis=0).max()


def test_repeat_period_exceeds_duration() -> None:
    for duration in (10.0, 999.0, 1000.0, 10_800.0):
        assert repeat_period(duration) > duration
    components = irregular_components(PAPER_SEA, 0.0, 1500.0, 10_800.0, 1)
    d_omega = np.diff(components.omega)
    assert np.allclose(d_omega, d_omega[0], rtol=1e-12, atol=0)
    assert 2 * np.pi / d_omega[0] > 10_800.0
    frequency = components.omega / (2 * np.pi)
    assert frequency.min() >= 0.02 and frequency.max() <= 0.5


def test_twenty_three_hour_records_reproduce_hs_and_tz() -> None:
    # 4 std and the mean zero-up-crossing period over 20 seeds of 3-hour records, against
    # the truncated spectrum (target: within 2 %). The seed-to-seed scatter of each is
    # about 2 %, so the mean of 20 has a standard error of 0.45 %.
    duration, dt = 10_800.0, 0.1
    n = int(duration / dt)
    heights, periods = [], []
    for seed in range(20):
        components = irregular_components(PAPER_SEA, 0.0, 1500.0, duration, seed)
        eta = components.time_series(np.ones(components.size), 0.0, dt, n)
        heights.append(4.0 * eta.std())
        periods.append(duration / np.count_nonzero((eta[:-1] < 0.0) & (eta[1:] >= 0.0)))
    assert np.mean(heights) == pytest.approx(PAPER_SEA.significant_height(truncated=True), rel=0.02)
    assert np.mean(periods) == pytest.approx(PAPER_SEA.tz(truncated=True), rel=0.02)
    assert np.std(heights) > 0.0  # random amplitudes: records differ in Hs


def test_same_seed_same_record_and_deterministic_amplitudes() -> None:
    first = irregular_components(PAPER_SEA, 0.0, 1500.0, 1000.0, 11)
    again = irregular_components(PAPER_SEA, 0.0, 1500.0, 1000.0, 11)
    other = irregular_components(PAPER_SEA, 0.0, 1500.0, 1000.0, 12)
    np.testing.assert_array_equal(first.amplitude, again.amplitude)
    assert not np.allclose(first.amplitude, other.amplitude)
    fixed = irregular_components(PAPER_SEA, 0.0, 1500.0, 1000.0, 11, random_amplitudes=False)
    df = 1.0 / repeat_period(1000.0)
    expected = np.sqrt(2.0 * PAPER_SEA.density(fixed.omega / (2 * np.pi)) * df)
    np.testing.assert_allclose(np.abs(fixed.amplitude), expected, rtol=1e-12)
    np.testing.assert_allclose(np.angle(fixed.amplitude), np.angle(first.amplitude), atol=1e-12)
    # Rayleigh: E|A|^2 = 2 S df, checked on the ensemble of all components (n = 528).
    ratio = np.abs(first.amplitude) ** 2 / expected**2
    assert ratio.mean() == pytest.approx(1.0, abs=4 / np.sqrt(ratio.size))


@pytest.mark.parametrize("depth", [60.0, 1500.0])
def test_wheeler_stretching_against_pointwise_evaluation(depth: float) -> None:
    components = irregular_components(PAPER_SEA, 0.3, depth, 600.0, 5)
    field = WaveField(components, 0.0, stretching=True)
    points = np.array([[0.0, 0.0, -2.0], [15.0, -4.0, -25.0], [0.0, 0.0, 1.5], [3, 1, -depth]])
    t0, dt, n = 10.0, 0.2, 2500
    velocity, acceleration = field.kinematics(t0, dt, n, points)
    pressure = field.dynamic_pressure(t0, dt, n, points)
    eta = field.elevation(t0, dt, n, points[:, 0], points[:, 1])
    worst = 0.0
    for i in range(0, n, 61):
        for j, (x, y, z) in enumerate(points):
            if z > eta[i, j]:
                assert not velocity[i, j].any() and pressure[i, j] == pytest.approx(
                    1025 * 9.80665 * z
                )
                continue
            stretched = depth * (z - eta[i, j]) / (depth + eta[i, j])  # DNV-RP-C205 3.3.2
            phase = components.phase_factor([x], [y])
            kin = field._linear_coefficients(np.array([stretched]), phase, False)[:, 0, :]
            dyn = field._linear_coefficients(np.array([stretched]), phase, True)[:, 0, 0]
            t = np.array([t0 + dt * i])
            exact = direct(components.omega, kin, t)[0]
            worst = max(
                worst,
                np.abs(exact[:3] - velocity[i, j]).max() / np.abs(velocity).max(),
                np.abs(exact[3:] - acceleration[i, j]).max() / np.abs(acceleration).max(),
                abs(direct(components.omega, dyn[:, None], t)[0, 0] - pressure[i, j])
                / np.abs(pressure[:, :2]).max(),
            )
    assert worst < 1e-6  # the interpolation tolerance (STRETCH_TOLERANCE = 1e-7, bound)
    assert np.abs(velocity[:, 3, 2]).max() < 1e-12  # seabed: no normal flow
    wet_top = velocity[:, 2, 0] != 0.0
    assert 0.0 < wet_top.mean() < 0.5  # the point 1.5 m above the mean level is sometimes wet
