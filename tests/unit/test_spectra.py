"""PM and JONSWAP spectra: normalisation, moments, period conversions, the paper's sea."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import gamma as gamma_function

from tensim.physics.spectra import WaveSpectrum, dnv_gamma, make_spectrum, peak_period


def trapezoid_moment(spectrum: WaveSpectrum, order: int, f_lo: float, f_hi: float) -> float:
    """Independent moment: trapezoid rule on 400,000 points (error < 1e-8 relative here)."""
    f = np.linspace(f_lo, f_hi, 400_001)
    return float(np.trapezoid(f**order * spectrum.density(f), f))


@pytest.mark.parametrize(
    ("kind", "gamma"), [("pm", None), ("jonswap", 1.5), ("jonswap", 3.3), ("jonswap", 7.0)]
)
@pytest.mark.parametrize("period_name", ["tp", "tz", "t1"])
def test_integral_is_hs2_over_16_and_periods_match(kind, gamma, period_name) -> None:
    spectrum = make_spectrum(kind, 4.0, gamma=gamma, **{period_name: 9.0})
    # Wide band 0.005-5 Hz of a Tp <= 13 s sea: the lost tail is below 1e-5 of m0.
    m0 = trapezoid_moment(spectrum, 0, 1e-3, 5.0)
    assert m0 == pytest.approx(4.0**2 / 16, rel=5e-3)
    assert m0 == pytest.approx(1.0, rel=1e-4)
    m1 = trapezoid_moment(spectrum, 1, 1e-3, 20.0)
    m2 = trapezoid_moment(spectrum, 2, 1e-3, 200.0)  # f^-3 tail: 200 Hz loses 1e-6
    periods = {"tp": spectrum.tp, "tz": math.sqrt(m0 / m2), "t1": m0 / m1}
    assert periods[period_name] == pytest.approx(9.0, rel=1e-4)
    assert spectrum.tz() == pytest.approx(periods["tz"], rel=1e-4)
    assert spectrum.t1() == pytest.approx(periods["t1"], rel=1e-4)


def test_pm_of_the_paper_irregular_sea() -> None:
    # docs/theory.md#irregular-seas: Hs = 5 m, Tz = 10 s -> Tp = 14.077 s, peak 31.51 m2/Hz at
    # 0.07104 Hz; cut at 0.5 Hz Tz = 10.127 s (1.0 Hz: 10.032 s). Each within 0.05 %.
    spectrum = make_spectrum("pm", 5.0, tz=10.0)
    assert spectrum.tp == pytest.approx(14.077, rel=5e-4)
    assert spectrum.tp == pytest.approx(10.0 * (1.25 * math.pi) ** 0.25, rel=1e-12)
    f = np.linspace(0.05, 0.1, 500_001)
    density = spectrum.density(f)
    assert f[np.argmax(density)] == pytest.approx(0.07104, rel=5e-4)
    assert density.max() == pytest.approx(31.51, rel=5e-4)
    assert spectrum.tz(truncated=True) == pytest.approx(10.127, rel=5e-4)
    wider = WaveSpectrum("pm", 5.0, spectrum.tp, f_max=1.0)
    assert wider.tz(truncated=True) == pytest.approx(10.032, rel=5e-4)


def test_pm_moments_match_closed_forms() -> None:
    # m_n = Hs^2 fp^n Gamma(1 - n/4) (5/4)^(n/4) / 16 (module docstring).
    hs, tp = 3.0, 11.0
    spectrum = WaveSpectrum("pm", hs, tp)
    for order in (0, 1, 2):
        exact = hs**2 / tp**order * gamma_function(1 - order / 4) * 1.25 ** (order / 4) / 16
        assert spectrum.moment(order) == pytest.approx(exact, rel=1e-10)
    assert spectrum.t1() == pytest.approx(tp / (1.25**0.25 * gamma_function(0.75)), rel=1e-10)


def test_truncated_moments_are_the_band_integrals() -> None:
    spectrum = make_spectrum("jonswap", 6.0, tp=12.0, gamma=2.0, f_min=0.04, f_max=0.3)
    for order in (0, 1, 2):
        assert spectrum.moment(order, truncated=True) == pytest.approx(
            trapezoid_moment(spectrum, order, 0.04, 0.3), rel=1e-8
        )
    assert spectrum.significant_height(truncated=True) < 6.0
    f = np.array([0.03, 0.05, 0.31])
    np.testing.assert_array_equal(spectrum.density(f, truncated=True)[[0, 2]], 0.0)


def test_jonswap_period_ratio_against_dnv_fit() -> None:
    # DNV-RP-C205 Eq. 3.5.5.4 (fit, quoted accurate to about 0.5 %):
    # Tz/Tp = 0.6673 + 0.05037 g - 0.006230 g^2 + 0.0003341 g^3.
    for g in (1.0, 2.0, 3.3, 5.0, 7.0):
        spectrum = WaveSpectrum("jonswap", 2.0, 10.0, gamma=g)
        fit = 0.6673 + 0.05037 * g - 0.006230 * g**2 + 0.0003341 * g**3
        assert spectrum.tz() / 10.0 == pytest.approx(fit, rel=5e-3)
        # DNV's normalising approximation A = 1 - 0.287 ln(gamma), good to a few per cent.
        assert spectrum.normalisation == pytest.approx(1 - 0.287 * math.log(g), rel=2e-2)


def test_dnv_gamma_rule_and_joint_solution() -> None:
    assert dnv_gamma(3.0 * math.sqrt(4.0), 4.0) == 5.0
    assert dnv_gamma(6.0 * math.sqrt(4.0), 4.0) == 1.0
    assert dnv_gamma(4.0 * math.sqrt(4.0), 4.0) == pytest.approx(math.exp(5.75 - 4.6))
    tp, g = peak_period("jonswap", 4.0, tz=6.5)
    assert g == pytest.approx(dnv_gamma(tp, 4.0), rel=1e-12) and 1.0 < g < 5.0
    assert WaveSpectrum("jonswap", 4.0, tp, gamma=g).tz() == pytest.approx(6.5, rel=1e-9)


def test_bad_spectrum_parameters_are_refused() -> None:
    with pytest.raises(ValueError, match=r"exactly one of tp, tz, t1 \(got \['tp', 'tz'\]\)"):
        peak_period("pm", 2.0, tp=10.0, tz=8.0)
    with pytest.raises(ValueError, match=r"gamma must be in \[1.0, 20.0\] \(got 0.5\)"):
        WaveSpectrum("jonswap", 2.0, 10.0, gamma=0.5)
    with pytest.raises(ValueError, match=r"PM spectrum has gamma = 1 \(got 3.3\)"):
        make_spectrum("pm", 2.0, tp=10.0, gamma=3.3)


@pytest.mark.parametrize("order", [0, 1, 2, 3])
@pytest.mark.parametrize("band", [(0.0, math.inf), (0.2, 5.0), (0.6, 1.3), (1.1, math.inf)])
def test_pm_band_integrals_match_adaptive_quadrature(order, band):
    """The PM closed form (incomplete gamma) against scipy's adaptive quadrature of the shape."""
    from scipy.integrate import quad

    from tensim.physics.spectra import _pm_shape_integral, _shape

    lower, upper = band
    edges = [lower, *[e for e in (0.5, 1.0, 1.5, 3.0) if lower < e < upper], upper]
    expected = sum(
        quad(lambda x: x**order * float(_shape(x, 1.0)), a, b, epsabs=0.0, epsrel=1e-13, limit=200)[
            0
        ]
        for a, b in zip(edges[:-1], edges[1:], strict=True)
    )
    assert _pm_shape_integral(order, lower, upper) == pytest.approx(expected, rel=1e-10)
