"""Time domain against frequency domain on the same database
(docs/validation.md#platform-capytaine-and-wamit).

The MSS semi-submersible WAMIT database (``data/mss-semisub``) in Airy waves of a = 0.5 m,
head seas, drag off. The steady amplitude at the forcing frequency is fitted by least squares
together with the free modes (a decaying sinusoid per mode, its frequency and decay fitted,
plus a mean and a drift) over at least 10 beat periods between the forcing and the free
heave/pitch periods. Reference: the RAO of
``[-w^2 (M + A(w)) + i w (B(w) + B_ext) + C] xi = X(w)`` at the database frequencies.

Tolerance 3 % (the validation target) of the RAO, or of the band's largest RAO where the RAO is
small: the time-domain model differs from the frequency-domain one by the K(t) reconstruction of
A(w) (2 % of A(w)'s variation, about 0.3 % of M + A) and the RK4 error at dt = 0.1 s
((w dt)^4 / 120 < 1e-7).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from mss_semisub import WAMIT_G
from scipy.optimize import least_squares

from tensim.case.schema import Case
from tensim.model.platform import build_platform_model
from tensim.physics.excitation import response_amplitude
from tensim.solver.platform import simulate

AMPLITUDE = 0.5
TOLERANCE = 0.03
HEAVE_PERIOD, PITCH_PERIOD = 22.5, 40.0  # [s] free periods of the MSS semisub, approximate


def _case(period: float, duration: float, dt: float, method: str, damping=None, offset=None):
    drag = {"enabled": False}
    if damping is not None:
        drag["linear_damping"] = damping
    platform = {"hydro_database": "unused.1", "drag": drag, "radiation": {"method": method}}
    if offset is not None:
        platform["initial_offset"] = offset
    waves = None if period <= 0 else {"kind": "airy", "amplitude": AMPLITUDE, "period": period}
    return Case.model_validate(
        {
            "name": "td_fd",
            "environment": {"water_depth": 1.0e4, "gravity": WAMIT_G},
            "waves": waves,
            "platform": platform,
            "solver": {"dt": dt, "duration": duration, "ramp": 2 * max(period, 1.0)},
            "output": {"dt": dt},
        }
    )


def _forced_amplitude(t, x, omega, free_guesses):
    """|a| of a cos(wt) + b sin(wt) fitted with free decaying modes, mean and drift."""

    def basis(params):
        cols = [np.cos(omega * t), np.sin(omega * t), np.ones_like(t), t - t[0]]
        for k in range(len(free_guesses)):
            wn, sigma = params[2 * k], params[2 * k + 1]
            env = np.exp(-sigma * (t - t[0]))
            cols += [env * np.cos(wn * t), env * np.sin(wn * t)]
        return np.column_stack(cols)

    def residual(params):
        a = basis(params)
        coef = np.linalg.lstsq(a, x, rcond=None)[0]
        return a @ coef - x

    start = []
    for wn in free_guesses:
        start += [wn, 0.0]
    fit = least_squares(residual, start, x_scale=[0.01] * len(start))
    a = basis(fit.x)
    coef = np.linalg.lstsq(a, x, rcond=None)[0]
    return math.hypot(coef[0], coef[1])


def _fd_rao(model, omega, damping=None):
    return np.abs(
        response_amplitude(
            model.database, np.array([omega]), 0.0, model.mass_matrix, model.stiffness, damping
        )[0]
    )


def _band_max(model):
    periods = np.array([8.0, 10.0, 12.0, 15.0])
    raos = np.abs(
        response_amplitude(
            model.database, 2 * np.pi / periods, 0.0, model.mass_matrix, model.stiffness
        )
    )
    return raos.max(axis=0)


def _beat(period, free):
    return 1.0 / abs(1.0 / period - 1.0 / free)


@pytest.mark.parametrize("method", ["state_space", "convolution"])
@pytest.mark.parametrize("period", [8.0, 10.0, 12.0, 15.0])
def test_rao_time_vs_frequency_domain(wamit_mss, period, method):
    window = 10 * max(_beat(period, HEAVE_PERIOD), _beat(period, PITCH_PERIOD))
    ramp = 2 * period
    duration = ramp + window + 20.0
    model = build_platform_model(_case(period, duration, 0.1, method), database=wamit_mss)
    x = simulate(model)
    t = model.dt * np.arange(x.shape[0])
    sel = t >= ramp + 10.0
    omega = 2 * np.pi / period
    fd = _fd_rao(model, omega) * AMPLITUDE
    band = _band_max(model) * AMPLITUDE
    for dof, free in ((2, HEAVE_PERIOD), (4, PITCH_PERIOD)):
        td = _forced_amplitude(t[sel], x[sel, dof], omega, [2 * np.pi / free])
        scale = max(fd[dof], 0.2 * band[dof])  # "near zero": below 20 % of the band max
        assert abs(td - fd[dof]) <= TOLERANCE * scale, (dof, td, fd[dof])


@pytest.mark.parametrize("method", ["state_space", "convolution"])
def test_rao_near_heave_resonance_with_damping(wamit_mss, method):
    """20 s: almost no radiation damping in heave; one linear heave damping in both models."""
    period = 20.0
    b33 = 2.0e6  # [N s/m] about 4 % of critical for the MSS semisub's heave
    damping = np.zeros((6, 6))
    damping[2, 2] = b33
    window = 10 * _beat(period, HEAVE_PERIOD)
    duration = 2 * period + window + 20.0
    model = build_platform_model(
        _case(period, duration, 0.1, method, damping.tolist()), database=wamit_mss
    )
    x = simulate(model)
    t = model.dt * np.arange(x.shape[0])
    sel = t >= 2 * period + 10.0
    omega = 2 * np.pi / period
    fd = _fd_rao(model, omega, damping) * AMPLITUDE
    td = _forced_amplitude(t[sel], x[sel, 2], omega, [2 * np.pi / HEAVE_PERIOD])
    assert abs(td - fd[2]) <= TOLERANCE * fd[2], (td, fd[2])


def test_free_decay_heave(wamit_mss):
    """Damped period and log decrement within 2 % of the frequency-domain prediction.

    FD prediction: the complex frequency w = w_d + i sigma (motion ~ exp(i w t)) solving
    ``-w^2 (m + A(w)) + i w (B(w) + B1) + C = 0`` in heave (uncoupled for this doubly
    symmetric hull), with A and B continued into the complex plane by their local linear
    interpolants on the database grid (Newton iteration). The frequency dependence matters:
    ``w dA/dw`` near 22 s is 3 % of m + A, so A and B frozen at w_d would miss the
    decrement by that much. Period 2 pi / w_d, decrement 2 pi sigma / w_d.
    """
    b33 = 2.0e6  # [N s/m] about 3 % of critical
    damping = np.zeros((6, 6))
    damping[2, 2] = b33
    case = _case(0.0, 300.0, 0.05, "state_space", damping.tolist(), [0, 0, 1.0, 0, 0, 0])
    model = build_platform_model(case, database=wamit_mss)
    x = simulate(model)[:, 2]
    t = model.dt * np.arange(x.size)
    # peaks by parabolic interpolation
    idx = np.where((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    peaks_t, peaks_x = [], []
    for i in idx:
        y0, y1, y2 = x[i - 1], x[i], x[i + 1]
        d = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
        peaks_t.append(t[i] + d * model.dt)
        peaks_x.append(y1 - 0.25 * (y0 - y2) * d)
    peaks_t, peaks_x = np.array(peaks_t[1:6]), np.array(peaks_x[1:6])
    period_td = float(np.mean(np.diff(peaks_t)))
    decrement_td = float(np.mean(np.log(peaks_x[:-1] / peaks_x[1:])))
    m, c = model.mass_matrix[2, 2], model.stiffness[2, 2]
    db = model.database
    w = complex(math.sqrt(c / (m + db.added_mass_infinite[2, 2])))
    for _ in range(50):
        j = int(np.clip(np.searchsorted(db.omega, w.real) - 1, 0, db.omega.size - 2))
        w0, w1 = db.omega[j], db.omega[j + 1]
        a0, a1 = db.added_mass[j, 2, 2], db.added_mass[j + 1, 2, 2]
        b0, b1 = db.radiation_damping[j, 2, 2], db.radiation_damping[j + 1, 2, 2]
        da, db_ = (a1 - a0) / (w1 - w0), (b1 - b0) / (w1 - w0)

        def impedance(x, a0=a0, b0=b0, w0=w0, da=da, db_=db_):
            return -x * x * (m + a0 + da * (x - w0)) + 1j * x * (b0 + b33 + db_ * (x - w0)) + c

        h = 1e-7
        step = impedance(w) / ((impedance(w + h) - impedance(w - h)) / (2 * h))
        w -= step
    period_fd = 2 * math.pi / w.real
    decrement_fd = 2 * math.pi * w.imag / w.real
    assert period_td == pytest.approx(period_fd, rel=0.02)
    assert decrement_td == pytest.approx(decrement_fd, rel=0.02)
