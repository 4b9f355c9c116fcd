"""Mean wave drift load: irregular-sea expectation and platform response
(docs/theory.md#mean-wave-drift).

Database: the MSS semi-submersible WAMIT run (``data/mss-semisub``, ``semisub.9`` by pressure
integration), rho = 1025 kg/m3, g = 9.81 m/s2, deep water.

1. Irregular sea. With Rayleigh amplitudes ``|A_j|^2 = 2 S(f_j) df E_j``, ``E_j`` iid
   exponential of mean 1 and variance 1 (``tensim.physics.waves.irregular_components``), so
   ``F = sum_j w_j E_j`` with ``w_j = 2 S(f_j) D(f_j) df`` has the mean ``sum_j w_j`` (the
   Riemann sum of ``2 int S D df``) and the variance ``sum_j w_j^2``. The mean over M seeds is
   compared with the integral (fine trapezoidal rule) within 4 standard errors
   ``4 sqrt(sum_j w_j^2 / M)`` (about 6 % here) plus the Riemann-sum error, itself checked
   on the deterministic-amplitude sea to 1e-4 (df = 1/3700 Hz against D's tabulated spacing
   of 0.014 Hz or more: the piecewise-linear D is resolved by >= 50 components a segment;
   measured 5e-6).
2. Platform-only run, head seas, a = 2 m, T = 8 s, drag off (a linear system): the run with
   ``mean_drift: true`` minus the same run without isolates the response to the ramped
   constant load. Heave has a hydrostatic stiffness: the offset is ``F_3 / C_33``. Surge
   has none: after the ramp and the radiation memory the body accelerates uniformly at
   ``F_1 / (M + A_11(0))`` (Cummins with constant acceleration: the memory term tends to
   ``(A(0) - A_inf) a``), in the direction of the force (+x, the wave direction).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from mss_semisub import WAMIT_G

from tensim.case.schema import Case
from tensim.model.platform import build_platform_model
from tensim.physics.drift import drift_coefficients_at, mean_drift_force
from tensim.physics.spectra import make_spectrum
from tensim.physics.waves import irregular_components, repeat_period
from tensim.solver.platform import simulate, simulate_numpy

DEPTH = 1.0e4
SEEDS = 20
DURATION = 3600.0  # [s]: repeat period 3700 s, df = 2.7e-4 Hz


def _spectrum():
    return make_spectrum("jonswap", 6.0, tp=10.0, gamma=3.3, f_min=0.02, f_max=0.5)


def _expected(db, spectrum, heading: float) -> np.ndarray:
    """``2 int S(f) D(2 pi f) df`` (6,) on the spectrum's band, trapezoidal rule, 40001 points."""
    f = np.linspace(spectrum.f_min, spectrum.f_max, 40001)
    d = drift_coefficients_at(db, 2 * math.pi * f, np.full(f.size, heading))
    return np.trapezoid(2 * spectrum.density(f)[:, None] * d, f, axis=0)


@pytest.mark.parametrize("heading_deg", [0.0, 30.0])
def test_irregular_sea_mean_over_seeds_matches_the_spectral_integral(wamit_mss, heading_deg):
    spectrum = _spectrum()
    heading = math.radians(heading_deg)
    expected = _expected(wamit_mss, spectrum, heading)
    fixed = irregular_components(spectrum, heading, DEPTH, DURATION, 1, False, WAMIT_G)
    riemann = mean_drift_force(wamit_mss, fixed)
    horizontal = [0, 1] if heading_deg else [0]
    for dof in [*horizontal, 2]:
        assert riemann[dof] == pytest.approx(expected[dof], rel=1e-4), dof
    forces = np.array(
        [
            mean_drift_force(wamit_mss, irregular_components(spectrum, heading, DEPTH, DURATION, s))
            for s in range(SEEDS)
        ]
    )
    df = 1.0 / repeat_period(DURATION)
    w = 2 * spectrum.density(fixed.omega / (2 * math.pi))[:, None] * df
    w = w * drift_coefficients_at(wamit_mss, fixed.omega, fixed.heading)
    standard_error = np.sqrt(np.sum(w**2, axis=0) / SEEDS)
    for dof in [*horizontal, 2]:
        error = abs(forces[:, dof].mean() - expected[dof])
        assert error < 4 * standard_error[dof] + 1e-4 * abs(expected[dof]), dof
        assert standard_error[dof] < 0.03 * abs(expected[dof])  # the test has teeth


def _case(mean_drift: bool, duration: float, ramp: float | None = None) -> Case:
    return Case.model_validate(
        {
            "name": "drift",
            "environment": {"water_depth": DEPTH, "gravity": WAMIT_G},
            "waves": {"kind": "airy", "amplitude": 2.0, "period": 8.0, "heading_deg": 0.0},
            "platform": {
                "hydro_database": "unused.1",
                "drag": {"enabled": False},
                "mean_drift": mean_drift,
            },
            "solver": {"dt": 0.1, "duration": duration, "ramp": ramp},
            "output": {"dt": 0.1},
        }
    )


def test_platform_run_heave_offset_and_surge_acceleration(wamit_mss):
    """Tolerances: heave 0.2 % (residual free heave oscillation 1.5 % of the offset peak to
    peak, averaged over 9 periods: < 0.03 %); surge 1.5 % (the state-space radiation fit's
    A_11(0) is 2 % of A_11 below the database's, 0.4 % of M + A, and its DC gain
    B_11(0) = -800 N s adds 0.5 % of F_1 at the 4 m/s reached; measured 0.9 %)."""
    on = build_platform_model(_case(True, 600.0), database=wamit_mss)
    off = build_platform_model(_case(False, 600.0), database=wamit_mss)
    drift = on.mean_drift
    assert drift[0] > 0  # waves towards +x push the hull towards +x
    response = simulate(on) - simulate(off)
    t = on.dt * np.arange(response.shape[0])
    late = t >= 400.0
    heave = response[late, 2].mean()
    assert heave == pytest.approx(drift[2] / on.stiffness[2, 2], rel=2e-3)
    surge_fit = np.polyfit(t[t >= 300.0], response[t >= 300.0, 0], 2)
    acceleration = 2 * surge_fit[0]
    inertia = on.mass_matrix[0, 0] + wamit_mss.added_mass_zero[0, 0]
    assert acceleration == pytest.approx(drift[0] / inertia, rel=0.015)
    assert response[-1, 0] > 100.0  # it has drifted downwave


def test_kernel_matches_numpy_path_with_drift(wamit_mss):
    """The numba kernel (drift in the sampled load) and the BodyForce sum (MeanDrift model)."""
    model = build_platform_model(_case(True, 30.0, ramp=10.0), database=wamit_mss)
    fast = simulate(model, "state_space")
    slow = simulate_numpy(model)
    dofs = [0, 2, 4]
    scale = np.max(np.abs(slow[:, dofs]), axis=0)
    assert np.max(np.abs(fast[:, dofs] - slow[:, dofs]) / scale) < 1e-9
