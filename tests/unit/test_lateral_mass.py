"""The riser's higher-order lateral mass (docs/theory.md#lateral-mass) on a tensioned string,
against the closed form.

A vertical chain of 12 elements, 100 m between pins, tension T = 2 MN held by a constant pull
on the top node (free vertically, fixed laterally), no bending, gravity, damping or fluid.
Started from the third mode ``x = A sin(3 pi s / L)`` (four elements per half wave, ``k h =
pi / 4``), stepped with the imex step (:func:`tensim.solver.imex_axial.implicit_axial_solve`
through ``pinned_chain.advance``) at a step of 1/400 of the period (trapezoidal period error
``(omega H)^2 / 12``, 2e-5).
Reference: the string's ``omega_3 = 3 pi sqrt(T / m) / L``. The chain's own error at ``k h =
pi / 4`` is, in the frequency:

- lumped masses: ``sin(k h / 2) / (k h / 2) - 1`` = -2.5 %;
- the average of lumped and consistent masses: ``sqrt(2 (1 - cos k h) / (1 - (1 - cos k h)
  / 6)) / (k h) - 1`` = -0.09 % (fourth order).

So the period is checked within 0.2 % with the coupling of
:func:`tensim.physics.riser.lateral_mass_coupling`, and shown to be off by more than 2 %
without it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pinned_chain import advance

from tensim.physics.riser import axial_forces_into, lateral_mass_coupling

N, SPAN, MU, EA, TENSION, MODE = 12, 100.0, 600.0, 4.0e9, 2.0e6, 3
OMEGA = MODE * math.pi * math.sqrt(TENSION / MU) / SPAN
PERIOD = 2.0 * math.pi / OMEGA
H = PERIOD / 400.0


def _period(coupling: np.ndarray) -> float:
    """Period [s] of the node at L/6 (an antinode of mode 3) over three periods."""
    length = SPAN / N
    rest = np.full(N, length / (1.0 + TENSION / EA))  # in equilibrium at T
    mass = np.full(N + 1, MU * length)
    mass[[0, -1]] *= 0.5
    z = np.linspace(0.0, SPAN, N + 1)
    x = 1e-3 * np.sin(MODE * np.pi * z / SPAN)
    vx, vz = np.zeros(N + 1), np.zeros(N + 1)
    zero_e = np.zeros(N)
    bands = (np.zeros((N + 1, 3)), np.zeros((N + 1, 3)))
    work = np.zeros((N + 1, 15))
    fx, fz = np.zeros(N + 1), np.zeros(N + 1)
    e = [np.zeros(N) for _ in range(4)]
    history = []
    for _ in range(int(round(3.2 * PERIOD / H))):
        fx[:], fz[:] = 0.0, 0.0
        axial_forces_into(x, z, vx, vz, rest, EA * np.ones(N), zero_e, fx, fz, *e)
        rhs_x, rhs_z = H * fx, H * fz
        advance(H, x, z, vx, vz, e, EA / rest, mass, rhs_x, rhs_z, TENSION, bands, coupling, work)
        history.append(x[N // 6])
    signal = np.array(history)
    t = H * np.arange(1, signal.size + 1)
    down = np.flatnonzero((signal[:-1] > 0) & (signal[1:] <= 0))
    crossings = t[down] + H * signal[down] / (signal[down] - signal[down + 1])
    assert crossings.size >= 3
    return float((crossings[-1] - crossings[0]) / (crossings.size - 1))


def test_averaged_mass_gives_the_string_period_with_four_elements_per_half_wave():
    coupling = lateral_mass_coupling(np.full(N, MU * SPAN / N))
    measured = _period(coupling)
    print(f"period {measured:.5f} s, closed form {PERIOD:.5f} s ({measured / PERIOD - 1:+.3%})")
    assert measured == pytest.approx(PERIOD, rel=2e-3)


def test_lumped_mass_alone_misses_it():
    measured = _period(np.zeros(N))
    print(f"lumped: period {measured:.5f} s, closed form {PERIOD:.5f} s")
    assert measured / PERIOD - 1 > 0.02  # the lumped chain's waves are 2.5 % slow
