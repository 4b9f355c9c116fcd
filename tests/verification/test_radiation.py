"""Radiation memory: K(t), Ogilvie consistency, state space against convolution."""

from __future__ import annotations

import logging
import math
from dataclasses import replace

import numpy as np

from tensim.physics.radiation import (
    check_grid,
    fit_state_space,
    impulse_response,
    reconstructed_added_mass,
)


def test_added_mass_rebuilt_from_damping(wamit_mss):
    """Ogilvie: A(w) from K(t) matches WAMIT's A(w) at 8-15 s within 5 % of its variation."""
    a = reconstructed_added_mass(wamit_mss)
    band = (wamit_mss.periods >= 8) & (wamit_mss.periods <= 15)
    for dof in (0, 2, 4):
        span = np.ptp(wamit_mss.added_mass[:, dof, dof])
        err = np.abs(a[band, dof, dof] - wamit_mss.added_mass[band, dof, dof])
        assert err.max() <= 0.05 * span, dof


def test_coarse_grid_warns_naming_the_gap(wamit_mss, caplog):
    keep = np.isin(np.round(wamit_mss.periods, 3), [30.0, 20.0, 15.0, 12.0, 10.0, 8.0, 6.0, 5.0])
    coarse = replace(
        wamit_mss,
        omega=wamit_mss.omega[keep],
        added_mass=wamit_mss.added_mass[keep],
        radiation_damping=wamit_mss.radiation_damping[keep],
        excitation=wamit_mss.excitation[keep],
        mean_drift=None if wamit_mss.mean_drift is None else wamit_mss.mean_drift[keep],
        source="coarse",
    )
    with caplog.at_level(logging.WARNING, logger="tensim.physics.radiation"):
        worst = check_grid(coarse)
    assert worst > check_grid(wamit_mss)
    assert "frequency grid limits K(t) accuracy" in caplog.text
    assert "widest gap" in caplog.text


def test_state_space_matches_convolution_for_broadband_motion(wamit_mss):
    """mu(t) = int K(t-s) v(s) ds (trapezoid, dt = 0.05 s) vs the fitted model (exact ZOH
    steps) for a velocity with 30 components over 5-40 s in every DOF: within 2 % of the
    largest |mu| of each DOF (docs/validation.md#platform-capytaine-and-wamit)."""
    dt, n = 0.05, 8000
    t = dt * np.arange(n)
    rng = np.random.default_rng(4)
    periods = np.linspace(5.0, 40.0, 30)
    v = np.zeros((n, 6))
    for dof in range(6):
        amp = rng.uniform(0.2, 1.0, periods.size) * (0.01 if dof >= 3 else 1.0)
        ph = rng.uniform(0, 2 * math.pi, periods.size)
        v[:, dof] = np.sum(amp * np.sin(np.outer(t, 2 * np.pi / periods) + ph), axis=1)
    memory = 60.0
    k = impulse_response(wamit_mss, np.arange(0.0, memory + dt / 2, dt), check=False)
    mu_conv = np.zeros((n, 6))
    w = np.full(k.shape[0], dt)
    w[[0, -1]] *= 0.5
    kw = k * w[:, None, None]
    for i in range(k.shape[0], n):
        window = v[i - k.shape[0] + 1 : i + 1][::-1]
        mu_conv[i] = np.einsum("kij,kj->i", kw, window)
    ss = fit_state_space(wamit_mss, memory=memory)
    phi, gamma = ss.discretized(dt)
    z = np.zeros(ss.n_states)
    mu_ss = np.zeros((n, 6))
    for i in range(1, n):
        z = phi @ z + gamma @ (0.5 * (v[i - 1] + v[i]))
        mu_ss[i] = ss.c @ z
    sel = slice(k.shape[0], n)
    for dof in range(6):
        scale = np.max(np.abs(mu_conv[sel, dof]))
        assert np.max(np.abs(mu_ss[sel, dof] - mu_conv[sel, dof])) <= 0.02 * scale, dof


def test_fitted_model_is_stable(wamit_mss):
    ss = fit_state_space(wamit_mss)
    assert np.max(np.linalg.eigvals(ss.a).real) < 0
