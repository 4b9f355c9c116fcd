"""The imex step's implicit bending (docs/theory.md#coupled-integrator) on a pinned tensioned
beam, against the closed form.

A vertical chain of 40 elements, 100 m between pins, tension T = 2 MN held by a constant pull
on the top node (free vertically, fixed laterally), no gravity, no damping, no fluid. Started
from the first mode ``x = A sin(pi s / L)``, stepped with the imex step (axial and bending
implicit, :func:`tensim.solver.imex_axial.implicit_axial_solve`) at H = 20 ms, about 3 times
the explicit limit of its bending. Reference: the first natural frequency of a pinned
tensioned Euler-Bernoulli beam, ``m w_tt + EI w_ssss - T w_ss = 0`` with
``w = sin(pi s / L) cos(omega t)``: ``m omega^2 = EI (pi/L)^4 + T (pi/L)^2``, i.e.::

    omega_1 = (pi / L)^2 sqrt(EI / m) sqrt(1 + T L^2 / (EI pi^2))

The lumped discretisation is off by about ``(pi h / L)^2 / 12`` (5e-4) and the trapezoidal
step by ``(omega H)^2 / 24`` (6e-5), so the tolerance is 0.2 %. The amplitude is kept (no
numerical damping) within 1 %.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pinned_chain import advance

from tensim.physics.riser import axial_forces_into, bending_forces_into
from tensim.solver.imex_bending import lateral_bending_bands

N, SPAN, EI, MU, EA, TENSION = 40, 100.0, 1.35e8, 600.0, 4.0e9, 2.0e6
H = 0.02


def _omega_closed_form() -> float:
    factor = math.sqrt(1.0 + TENSION * SPAN**2 / (EI * math.pi**2))
    return (math.pi / SPAN) ** 2 * math.sqrt(EI / MU) * factor


def _chain():
    length = SPAN / N
    rest = np.full(N, length / (1.0 + TENSION / EA))  # in equilibrium at T
    mass = np.full(N + 1, MU * length)
    mass[[0, -1]] *= 0.5
    springs = np.full(N + 1, EI / length)
    springs[[0, -1]] = 0.0  # pinned
    return rest, mass, springs


def _explicit_limit(rest, mass, springs) -> float:
    """``2 / omega_max`` of the lateral bending springs alone (the explicit step's limit)."""
    bands = lateral_bending_bands(rest, springs)[1:-1]
    k = np.diag(bands[:, 0]) + np.diag(bands[:-1, 1], 1) + np.diag(bands[:-1, 1], -1)
    k += np.diag(bands[:-2, 2], 2) + np.diag(bands[:-2, 2], -2)
    omega2 = np.linalg.eigvals(k / mass[1:-1, None]).real.max()
    return 2.0 / math.sqrt(omega2)


def _run(duration: float):
    rest, mass, springs = _chain()
    z = np.linspace(0.0, SPAN, N + 1)
    x = 1e-3 * np.sin(np.pi * z / SPAN)
    vx, vz = np.zeros(N + 1), np.zeros(N + 1)
    zero_n, zero_e = np.zeros(N + 1), np.zeros(N)
    stiffness_band = lateral_bending_bands(rest, springs)
    damping_band = np.zeros_like(stiffness_band)
    work = np.zeros((N + 1, 15))
    f = [np.zeros(N + 1) for _ in range(4)]
    e = [np.zeros(N) for _ in range(4)]
    out = [np.zeros(N + 1) for _ in range(2)]
    history = []
    for _ in range(int(round(duration / H))):
        fx, fz, gx, gz = f
        for a in f:
            a[:] = 0.0
        axial_forces_into(x, z, vx, vz, rest, EA * np.ones(N), zero_e, fx, fz, *e)
        theta, rate = out
        bending_forces_into(
            x + 0.5 * H * vx, z + 0.5 * H * vz, vx, vz, springs, zero_n,
            0.5 * np.pi, 0.5 * np.pi, gx, gz, theta, rate,
        )  # fmt: skip
        rhs_x, rhs_z = H * (fx + gx), H * (fz + gz)
        bands = (stiffness_band, damping_band)
        advance(H, x, z, vx, vz, e, EA / rest, mass, rhs_x, rhs_z, TENSION, bands, zero_e, work)
        history.append(x[N // 2])
    return np.array(history), _explicit_limit(rest, mass, springs)


def test_first_mode_of_a_pinned_tensioned_beam_at_a_step_above_the_explicit_limit():
    omega = _omega_closed_form()
    period = 2 * math.pi / omega
    middle, limit = _run(3.2 * period)
    assert H > 3.0 * limit  # the explicit bending would be unstable at this step
    t = H * np.arange(1, middle.size + 1)
    down = np.flatnonzero((middle[:-1] > 0) & (middle[1:] <= 0))
    crossings = t[down] + H * middle[down] / (middle[down] - middle[down + 1])
    measured = (crossings[-1] - crossings[0]) / (crossings.size - 1)
    print(f"period {measured:.5f} s, closed form {period:.5f} s, explicit limit {limit:.4f} s")
    assert crossings.size >= 3
    assert measured == pytest.approx(period, rel=2e-3)
    assert np.abs(middle[-int(period / H) :]).max() == pytest.approx(1e-3, rel=1e-2)
