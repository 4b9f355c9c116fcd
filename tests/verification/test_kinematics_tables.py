"""Kinematics tables of long runs (docs/theory.md#hydrodynamic-loads) against the Wheeler-
stretched Airy kinematics summed term by term at each instant (DNV-RP-C205 Sec. 3.3.2).

The reference below is written from the formulas (cosh / sinh profiles, direct sums of
exp(i omega t)), not from tensim's coefficient functions. Tolerance: the stretching's
height interpolation is bounded to 1e-7 of the sum of each point's component magnitudes
(``STRETCH_TOLERANCE``); 1e-6 of the point's largest value leaves room for that sum.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.physics import waves_synthesis as synthesis
from tensim.physics.spectra import make_spectrum
from tensim.physics.waves import WaveComponents, WaveField, irregular_components, ramp_factor
from tensim.physics.waves_tables import plane_kinematics, sampled_kinematics

SEA = make_spectrum("pm", 5.0, tz=10.0)  # docs/theory.md#irregular-seas
DEPTH = 60.0  # [m] cosh(k h) stays finite up to k = 1 rad/m


def wheeler_reference(
    components: WaveComponents, point: np.ndarray, t: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(velocity, acceleration) (n, 3) at a fixed point, term by term at each instant."""
    c, h = components, components.depth
    x, y, z = point
    theta = c.omega[None, :] * t[:, None] - c.k * (x * np.cos(c.heading) + y * np.sin(c.heading))
    wave = c.amplitude * np.exp(1j * theta)  # (n, n_c)
    eta = wave.real.sum(axis=1)
    zs = h * (z - eta) / (h + eta)
    kh = c.k * h
    arg = c.k[None, :] * (zs[:, None] + h)
    horizontal = c.omega * wave * np.cosh(arg) / np.sinh(kh)
    vertical = 1j * c.omega * wave * np.sinh(arg) / np.sinh(kh)
    u = [
        (horizontal * np.cos(c.heading)).real.sum(axis=1),
        (horizontal * np.sin(c.heading)).real.sum(axis=1),
        vertical.real.sum(axis=1),
    ]
    a = [
        (1j * c.omega * horizontal * np.cos(c.heading)).real.sum(axis=1),
        (1j * c.omega * horizontal * np.sin(c.heading)).real.sum(axis=1),
        (1j * c.omega * vertical).real.sum(axis=1),
    ]
    dry = z > eta
    velocity, acceleration = np.column_stack(u), np.column_stack(a)
    velocity[dry] = 0.0
    acceleration[dry] = 0.0
    return velocity, acceleration


def two_headings() -> WaveComponents:
    """A short-crested sea: the paper's sea split between headings 0 and 40 degrees."""
    one = irregular_components(SEA, 0.0, DEPTH, 600.0, 3)
    heading = np.where(np.arange(one.size) % 2 == 0, 0.0, math.radians(40.0))
    return WaveComponents(one.omega, one.k, one.amplitude, heading, DEPTH)


POINTS = np.array(
    [
        [10.0, 29.0, -1.5],  # near the surface: many heights, sometimes dry
        [10.0, -29.0, -1.5],  # its mirror across the heading (head seas: the same)
        [-35.0, 0.0, -14.0],
        [3.0, 1.0, -DEPTH + 5.0],
    ]
)


@pytest.mark.parametrize("sea", ["head", "two headings"])
def test_sampled_kinematics_equal_the_wheeler_sum(sea: str) -> None:
    if sea == "head":
        components = irregular_components(SEA, 0.0, DEPTH, 600.0, 3)
    else:
        components = two_headings()
    field = WaveField(components, 50.0, stretching=True)
    t0, dt, n = 30.0, 0.1, 700  # across the end of the 50 s ramp
    velocity, acceleration = sampled_kinematics(field, t0, dt, n, POINTS)
    assert acceleration is not None
    t = t0 + dt * np.arange(n)
    ramp = ramp_factor(t, 50.0)[:, None]
    worst = 0.0  # relative to each point's own largest value (observed: 2.5e-8)
    for j, point in enumerate(POINTS):
        ref_v, ref_a = wheeler_reference(components, point, t)
        worst = max(
            worst,
            np.abs(velocity[:, j] - ramp * ref_v).max() / np.abs(ref_v).max(),
            np.abs(acceleration[:, j] - ramp * ref_a).max() / np.abs(ref_a).max(),
        )
    assert worst < 1e-6
    assert 0.0 < np.mean(velocity[:, 0, 0] == 0.0) < 0.5  # the top point is sometimes dry
    if sea == "head":  # port and starboard see the same sea, bit for bit
        assert np.array_equal(velocity[:, 0], velocity[:, 1])


def test_needed_components_and_the_plane_of_the_riser() -> None:
    components = two_headings()
    field = WaveField(components, 0.0, stretching=True)
    t0, dt, n = 100.0, 0.1, 400
    needed = np.array([[True, True, False], [False, False, True], [True, False, True], [0, 0, 0]])
    velocity, none = sampled_kinematics(
        field, t0, dt, n, POINTS, acceleration=False, needed=needed.astype(bool)
    )
    full, accel = field.kinematics(t0, dt, n, POINTS)
    assert none is None
    np.testing.assert_array_equal(velocity[:, ~needed.astype(bool)], 0.0)
    used = needed.astype(bool)  # velocity alone: its own height count, the same bound
    assert np.abs(velocity[:, used] - full[:, used]).max() < 1e-6 * np.abs(full).max()
    d = np.array([math.cos(0.3), math.sin(0.3)])
    plane = plane_kinematics(field, t0, dt, n, POINTS, d)
    expected = np.stack(
        [full[..., :2] @ d, full[..., 2], accel[..., :2] @ d, accel[..., 2]], axis=-1
    )
    assert np.abs(plane - expected).max() < 1e-12 * np.abs(accel).max()


def test_barycentric_interpolation_within_the_chebyshev_bound() -> None:
    # f(z) = exp(k z) on [lower, upper]: Chebyshev interpolation error at most
    # max|f^(L)| hw^L / (2^(L-1) L!) = k^L exp(k upper) hw^L / (2^(L-1) L!).
    k, lower, upper = 0.7, -9.0, -1.0
    z = np.linspace(lower, upper, 301)
    for count in (3, 6, 10):
        nodes, weights = synthesis.chebyshev_levels(lower, upper, count)
        values = np.exp(k * nodes)[None, :, None] * np.ones((2, 1, z.size))
        values[1] *= 2.0
        estimate = synthesis.barycentric(z, nodes, weights, values)
        half = 0.5 * (upper - lower)
        bound = (
            (k * half) ** count * math.exp(k * upper) / (2 ** (count - 1) * math.factorial(count))
        )
        assert np.abs(estimate[0] - np.exp(k * z)).max() <= bound * (1 + 1e-9) + 1e-15
        np.testing.assert_allclose(estimate[1], 2.0 * estimate[0], rtol=1e-14)
    at_node = synthesis.barycentric(nodes[2:3], nodes, weights, values[:, :, :1])
    assert at_node[0, 0] == values[0, 2, 0]  # a node's own value, exactly
