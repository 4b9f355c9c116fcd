"""The release phase: the first harmonic of the connection heave fitted over the last wave
periods (docs/theory.md#emergency-disconnect), against a synthetic heave of known phase."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.solver.disconnect import phase_release_time

PERIOD = 10.0
OMEGA = 2.0 * math.pi / PERIOD


def _expected(t_fit: float, phi: float, phase_deg: float) -> float:
    """First t >= t_fit with omega t + phi = phase (mod 2 pi), in closed form."""
    now = (OMEGA * t_fit + phi) % (2.0 * math.pi)
    return t_fit + ((math.radians(phase_deg) - now) % (2.0 * math.pi)) / OMEGA


@pytest.mark.parametrize("phase_deg", [0.0, 90.0, 200.0])
@pytest.mark.parametrize("drift", [0.0, 0.02])  # [m/s]: 0.6 m over the 30 s window
def test_phase_of_a_heave_with_a_linear_drift(phase_deg, drift):
    """A set-down lifts the platform (less riser pull-down) while the phase is fitted:
    ``0.4 sin(w t + phi)`` plus a mean and a linear drift (0.6 m over the fit window, more
    than the shipped set-down's) gives the release time of the harmonic alone, to 1e-6 s;
    a fit without the drift term misses it by about 0.2 s."""
    phi = 0.7
    time = np.arange(0.0, 300.0 + 1e-9, 0.1)
    heave = 1.5 + drift * (time - 270.0) + 0.4 * np.sin(OMEGA * time + phi)
    got = phase_release_time(time, heave, PERIOD, 300.0, phase_deg, 3)
    assert got == pytest.approx(_expected(300.0, phi, phase_deg), abs=1e-6)
