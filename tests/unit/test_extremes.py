"""Extreme statistics against closed forms and an independent implementation (scipy.stats).

- A narrow-band Gaussian process (400 equal cosines at random frequencies in 0.095-0.105 Hz
  and random phases: not periodic over the record) has Rayleigh peaks; with N peaks the
  most probable maximum is ``sigma sqrt(2 ln N)`` (Cartwright & Longuet-Higgins 1956).
  Target: within 3 %.
- The 3-parameter Weibull maximum-likelihood fit is compared with
  ``scipy.stats.weibull_min.fit`` (Nelder-Mead on the full likelihood, an independent
  code path) on the same peaks: the MPM within 1 % (the likelihood is flat along the
  location/shape ridge, so the parameters themselves agree less tightly than the quantile).
- The Gumbel fit is compared with ``scipy.stats.gumbel_r.fit`` and with known parameters.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from tensim.post.extremes import (
    extremes_summary,
    fit_peaks,
    gumbel_fit,
    mean_upcrossing_peaks,
    most_probable_maximum,
    most_probable_minimum,
    seed_maxima,
)


@pytest.fixture(scope="module")
def narrow_band():
    rng = np.random.default_rng(7)
    t = np.arange(0.0, 1.2e5, 0.5)
    freqs = rng.uniform(0.095, 0.105, 400)
    phases = rng.uniform(0.0, 2 * math.pi, freqs.size)
    x = np.full(t.size, 3.0)
    for f, p in zip(freqs, phases, strict=True):
        x += 0.25 * np.cos(2 * math.pi * f * t + p)
    return t, x


def test_narrow_band_mpm_is_sigma_sqrt_2lnN(narrow_band):
    t, x = narrow_band
    peaks, mean, rate = mean_upcrossing_peaks(t, x)
    assert peaks.size >= 1e4
    assert rate == pytest.approx(0.1, rel=0.01)  # narrow band: the centre frequency
    duration = t[-1] - t[0]
    sigma = float(np.std(x))
    for method in ("weibull3", "weibull2", "rayleigh"):
        mpm = most_probable_maximum(t, x, duration, method)
        reference = mean + sigma * math.sqrt(2 * math.log(duration * rate))
        assert (mpm.value - mean) == pytest.approx(reference - mean, rel=0.03), method
    low = most_probable_minimum(t, x, duration)
    reference = mean - sigma * math.sqrt(2 * math.log(duration * rate))
    assert (mean - low.value) == pytest.approx(mean - reference, rel=0.03)


def test_weibull3_against_scipy(narrow_band):
    t, x = narrow_band
    peaks, _, _ = mean_upcrossing_peaks(t, x)
    ours = fit_peaks(peaks, "weibull3")
    shape, loc, scale = stats.weibull_min.fit(peaks)
    n = 10800 * 0.1
    theirs = loc + scale * (math.log(n)) ** (1 / shape)
    assert ours.quantile(1 - 1 / n) == pytest.approx(theirs, rel=0.01)
    ll_ours = np.sum(
        stats.weibull_min.logpdf(
            peaks, ours.parameters["shape"], ours.parameters["loc"], ours.parameters["scale"]
        )
    )
    ll_theirs = np.sum(stats.weibull_min.logpdf(peaks, shape, loc, scale))
    assert ll_ours >= ll_theirs - 1e-6 * abs(ll_theirs)  # ours is a maximum too
    assert ours.ks < 0.02  # Rayleigh-like peaks are well fitted


def test_gpd_tail_against_rayleigh(narrow_band):
    """Generalised Pareto over the 70 % peak threshold: MPM within 3 % of sigma sqrt(2 ln N)."""
    t, x = narrow_band
    duration = t[-1] - t[0]
    mpm = most_probable_maximum(t, x, duration, "gpd")
    sigma = float(np.std(x))
    reference = sigma * math.sqrt(2 * math.log(mpm.n_peaks_design))
    assert mpm.value - mpm.mean == pytest.approx(reference, rel=0.03)
    assert mpm.fit.ks < 0.05


def test_regular_signal_uses_the_largest_peak():
    t = np.arange(0.0, 200.0, 0.01)
    x = 6e6 + 4e5 * np.sin(2 * math.pi * t / 10.0)
    mpm = most_probable_maximum(t, x)
    assert mpm.fit.method == "sample_max"
    assert mpm.value == pytest.approx(6.4e6, rel=1e-6)


def test_gumbel_against_scipy_and_truth():
    rng = np.random.default_rng(3)
    sample = stats.gumbel_r.rvs(loc=10.0, scale=2.0, size=4000, random_state=rng)
    mode, beta = gumbel_fit(sample)
    loc, scale = stats.gumbel_r.fit(sample)
    assert mode == pytest.approx(loc, rel=1e-4)  # two MLE solvers on one likelihood
    assert beta == pytest.approx(scale, rel=1e-3)
    assert mode == pytest.approx(10.0, abs=0.15)  # 3 standard errors (1.1 beta / sqrt(n))
    summary = seed_maxima(sample[:5])
    assert summary["p90"] == pytest.approx(
        summary["mode"] - summary["beta"] * math.log(-math.log(0.9))
    )
    with pytest.raises(ValueError, match=r"needs >= 2 different maxima \(got \[1.0\]\)"):
        gumbel_fit(np.array([1.0]))


def test_unknown_method_message():
    with pytest.raises(ValueError, match=r"extreme method must be one of weibull3, .* \(got 'x'\)"):
        fit_peaks(np.ones(30), "x")


def test_summary_columns(narrow_band):
    t, x = narrow_band
    out = extremes_summary({"time": t, "tension": x, "stroke": -x}, 10800.0)
    for key in ("tension_mpm", "tension_mpm_min", "stroke_mpm", "extreme_method", "tension_mpm_ks"):
        assert key in out
    assert out["tension_mpm"] > np.max(x[: t.size // 100])
    assert out["stroke_mpm"] == pytest.approx(-out["tension_mpm_min"], rel=1e-9)
