"""End tangents of the riser (flex-joint and top angles) against tensioned-beam solutions.

docs/theory.md#flex-joint-angles. References:

- the exact solution of ``EI w'''' - T w'' = 0`` over one element, solved here as a 4x4
  linear system (constants of ``a + b s + c cosh(s/lam) + d sinh(s/lam)``): the law is exact
  for it, so agreement is to round-off;
- a pinned-pinned beam-string under a uniform lateral load, closed form
  ``w'' = -(q/T) [1 - cosh((s - L/2)/lam) / cosh(L/(2 lam))]``, against the lumped-mass
  chain's own static equilibrium (the model's internal forces) at the shipped 9 m top
  elements.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.physics.riser import internal_forces
from tensim.physics.riser_angles import end_tangent_offset, flex_joint_angles

EI = 207e9 * math.pi / 64 * (0.5334**4 - 0.508**4)  # Table 4 riser [N m2]


def _exact_element(h, tension, end_moment, far_moment, offset):
    """(w'(0), chord, M(h)) of EI w'''' = T w'' on [0, 3h], w(0)=0, EI w''(0)=M_end,
    w(3h)=offset, EI w''(3h)=M_far: the end element is [0, h]."""
    span = 3.0 * h
    if tension == 0.0:  # cubic
        rows = [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 2.0 * EI, 0.0],
            [1.0, span, span**2, span**3],
            [0.0, 0.0, 2.0 * EI, 6.0 * EI * span],
        ]
        a, b, c, d = np.linalg.solve(np.array(rows), [0.0, end_moment, offset, far_moment])
        return b, (a + b * h + c * h * h + d * h**3 - a) / h, EI * (2 * c + 6 * d * h)
    lam = math.sqrt(EI / tension)

    def w(s):
        return np.array([1.0, s, math.cosh(s / lam), math.sinh(s / lam)])

    def m(s):
        return EI / lam**2 * np.array([0.0, 0.0, math.cosh(s / lam), math.sinh(s / lam)])

    coef = np.linalg.solve(
        np.array([w(0.0), m(0.0), w(span), m(span)]), [0.0, end_moment, offset, far_moment]
    )
    slope0 = coef[1] + coef[3] / lam
    return slope0, (w(h) - w(0.0)) @ coef / h, m(h) @ coef


@pytest.mark.parametrize("tension", [0.0, 1.0e3, 1.0e6, 6.0e6, 1.0e8])
@pytest.mark.parametrize("end_moment", [0.0, 4.0e4])
def test_offset_is_exact_for_the_unloaded_tensioned_element(tension, end_moment):
    """w'(0) = chord - offset for the homogeneous solution, from the untensioned cubic
    (x = 0, series branch at x = 5.6e-5) to the string limit (x = 56)."""
    h = 9.0
    slope0, chord, m_h = _exact_element(h, tension, end_moment, -3.0e4, 0.05)
    got = chord - end_tangent_offset(h, tension, EI, end_moment, m_h)
    assert got == pytest.approx(slope0, rel=1e-9, abs=1e-12)
    if tension <= 6.0e6:  # the chord alone is off (not in the string limit)
        assert abs(chord - slope0) > 1e-3 * abs(slope0)


def test_compressed_element_takes_the_untensioned_beam():
    assert end_tangent_offset(9.0, -1.0e5, EI, 1.0e4, 2.0e4) == end_tangent_offset(
        9.0, 0.0, EI, 1.0e4, 2.0e4
    )


def _chain_equilibrium(n, length, tension, q):
    """Lateral node positions of the chain (model internal forces) pinned at both ends,
    pre-stretched to ``tension`` [N] and loaded by ``q`` [N/m] lumped on the nodes."""
    l0 = np.full(n, length / n)
    ea = np.full(n, 1.0e9)  # soft enough that the deflection adds < 0.1 % tension
    stretched = l0 * (1.0 + tension / ea)
    z = np.concatenate([[0.0], np.cumsum(stretched)])
    bend = np.concatenate([[0.0], EI / (0.5 * (l0[1:] + l0[:-1])), [0.0]])
    zero = np.zeros(n + 1)
    load = np.full(n + 1, q * length / n)

    def residual(x):
        fx, _ = internal_forces(
            x, z, zero, zero, l0, ea, np.zeros(n), bend, zero, 0.5 * math.pi, 0.5 * math.pi
        )
        return fx + load

    x = np.zeros(n + 1)
    for _ in range(3):  # Newton on the interior nodes with a finite-difference Jacobian
        r0 = residual(x)[1:-1]
        jac = np.empty((n - 1, n - 1))
        for k in range(n - 1):
            xp = x.copy()
            xp[k + 1] += 1e-6
            jac[:, k] = (residual(xp)[1:-1] - r0) / 1e-6
        x[1:-1] -= np.linalg.solve(jac, r0)
    return x, z, l0, bend


@pytest.mark.parametrize("h", [9.0, 4.5, 2.25])
def test_chain_end_tangent_against_the_loaded_beam_string(h):
    """Pinned-pinned beam-string, L = 90 m, T = 6 MN, q = 0.5 kN/m, from the model's own
    static equilibrium. The law takes the end element as unloaded, so its error is the load
    carried inside that element, ``(q h / T)(1/2 - tanh(r/2)/r)`` (measured: chord -4.4 %,
    law -2.25 %, law plus that term +0.09 % at 9 m): asserted within 0.2 % of the exact
    slope once that term is added, and at least 1.5x closer than the chord."""
    length, tension, q = 90.0, 6.0e6, 500.0
    lam = math.sqrt(EI / tension)
    exact = q / tension * (length / 2 - lam * math.tanh(length / (2 * lam)))  # w'(0)
    n = round(length / h)
    x, z, l0, bend = _chain_equilibrium(n, length, tension, q)
    top, upper, lower = flex_joint_angles(x, z, l0, bend, tension, tension, 0.0)
    chord = math.atan2(x[1] - x[0], z[1] - z[0])
    r = h / lam
    in_element = q * h / tension * (0.5 - math.tanh(0.5 * r) / r)
    assert lower + in_element == pytest.approx(exact, rel=2e-3)
    assert abs(lower - exact) < abs(chord - exact) / 1.5
    assert top == pytest.approx(-lower, rel=1e-6)  # symmetric: the top slope is -w'(0)
    assert upper == top
