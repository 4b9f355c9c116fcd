"""Spectrum helpers for plots (tensim.post.spectrum)."""

from __future__ import annotations

import numpy as np
import pytest

from tensim.physics.spectra import make_spectrum
from tensim.physics.waves import irregular_components
from tensim.post.spectrum import has_spectrum, regular_line, target_spectrum, welch_spectrum


def test_target_spectrum_is_the_case_spectrum() -> None:
    waves = {"kind": "pm", "hs": 5.0, "tz": 10.0}
    f = np.array([0.01, 0.07104, 0.6])
    density = target_spectrum(waves, f)
    assert density[0] == 0.0 and density[2] == 0.0
    assert density[1] == pytest.approx(31.51, rel=5e-4)
    assert target_spectrum(waves, f, truncated=False)[2] > 0.0
    assert has_spectrum(waves) and not has_spectrum(None)
    regular = {"kind": "airy", "amplitude": 2.0, "period": 8.0}
    assert regular_line(regular) == (0.125, 2.0)
    with pytest.raises(ValueError, match="waves of kind 'airy' have no spectrum"):
        target_spectrum(regular, f)


def test_welch_estimate_of_a_synthesised_record_follows_the_target() -> None:
    spectrum = make_spectrum("pm", 5.0, tz=10.0)
    components = irregular_components(spectrum, 0.0, 1500.0, 10_800.0, 4, random_amplitudes=False)
    dt = 0.25
    eta = components.time_series(np.ones(components.size), 0.0, dt, int(10_800 / dt))
    f, estimate = welch_spectrum(eta, dt)
    # The estimate's integral is the record's variance (Parseval, Hann-windowed: ~1 %).
    assert np.trapezoid(estimate, f) == pytest.approx(eta.var(), rel=0.02)
    near_peak = (f > 0.06) & (f < 0.1)
    ratio = estimate[near_peak].mean() / spectrum.density(f[near_peak]).mean()
    assert ratio == pytest.approx(1.0, rel=0.1)  # 36 averaged segments: about +-8 % scatter
    with pytest.raises(ValueError, match=r"dt must be > 0 s \(got 0.0 s\)"):
        welch_spectrum(eta, 0.0)
