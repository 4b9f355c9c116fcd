"""Fast sums of harmonics onto a time grid, and Wheeler-stretched kinematics (SI units).

``harmonic_sum`` evaluates ``Re{ sum_j c_j exp(i omega_j t) }`` on ``t = t0 + dt*arange(n)``.
On a uniform frequency grid ``omega_j = omega_0 + j d_omega`` the sum over ``j`` at
``t_m = t_b + m dt`` is a chirp-z transform in ``m`` (``sum_j c'_j W^(j m)``, ``W = exp(i
d_omega dt)``), computed with FFTs (Bluestein's algorithm, ``scipy.signal.CZT``) in blocks of
output samples; this is exact for any ``dt`` and ``t0`` (no interpolation; the tests compare
it with the direct sum to 1e-11) and costs ``O((n + n_c) log)`` instead of ``O(n n_c)``.
Short blocks keep the chirp phase ``d_omega dt m^2 / 2`` small, hence its rounding error.

Wheeler stretching (DNV-RP-C205 Sec. 3.3.2) evaluates the linear kinematics of a point at
height ``z`` under the instantaneous elevation ``eta`` at the stretched height
``z_s = h (z - eta) / (h + eta)`` (``z - eta`` in infinite depth), so the mean-surface value
applies at the wave surface. Because ``z_s`` varies in time, the sum is done at a few fixed
heights (Chebyshev nodes spanning the range of ``z_s`` the point sees) and interpolated in
height at each instant (barycentric formula). The number of heights follows from the
Chebyshev interpolation error bound ``max|f^(L)| hw^L / (2^(L-1) L!)`` with
``|f^(L)| <= k^L |f|`` for the depth profiles, weighted by each component's amplitude.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache
from typing import Any

import numpy as np

#: Fewer components than this are summed directly (a regular wave has 1 or 2).
CZT_MIN_COMPONENTS = 16
#: Relative error target of the height interpolation of stretched kinematics.
STRETCH_TOLERANCE = 1e-7
#: Upper bound of the number of interpolation heights per point.
STRETCH_MAX_LEVELS = 48

_DIRECT_BLOCK = 2_000_000  # complex exponentials per block of the direct sum


def is_uniform_grid(omega: np.ndarray) -> bool:
    """True if ``omega`` [rad/s] is an equally spaced increasing grid (at least 2 values)."""
    if omega.size < 2:
        return False
    step = np.diff(omega)
    return bool(step[0] > 0.0 and np.all(np.abs(step - step[0]) <= 1e-9 * step[0]))


def harmonic_sum(
    omega: np.ndarray, coefficients: np.ndarray, t0: float, dt: float, n: int
) -> np.ndarray:
    """``Re{ sum_j coefficients[j, ...] exp(i omega_j t) }`` at ``t = t0 + dt*arange(n)``.

    omega: (n_c,) [rad/s]; coefficients: (n_c, ...) complex. Returns (n, ...) real.
    Chirp-z (FFT) on a uniform grid of at least ``CZT_MIN_COMPONENTS`` values, direct sum
    otherwise.
    """
    omega = np.asarray(omega, dtype=float)
    coefficients = np.asarray(coefficients, dtype=complex)
    tail = coefficients.shape[1:]
    if omega.size == 0 or n == 0:
        return np.zeros((n, *tail))
    flat = coefficients.reshape(omega.size, -1)
    if omega.size >= CZT_MIN_COMPONENTS and is_uniform_grid(omega):
        out = _chirp_sum(omega, flat, t0, dt, n)
    else:
        out = _direct_sum(omega, flat, t0, dt, n)
    return out.reshape((n, *tail))


def _direct_sum(omega: np.ndarray, flat: np.ndarray, t0: float, dt: float, n: int) -> np.ndarray:
    out = np.empty((n, flat.shape[1]))
    block = max(1, _DIRECT_BLOCK // omega.size)
    for start in range(0, n, block):
        t = t0 + dt * np.arange(start, min(n, start + block))
        angle = np.outer(t, omega)
        out[start : start + t.size] = np.cos(angle) @ flat.real - np.sin(angle) @ flat.imag
    return out


@lru_cache(maxsize=16)
def _czt(n_c: int, block: int, step: float) -> Any:
    """The chirp-z transform of ``n_c`` inputs onto ``block`` outputs, ratio exp(i step).

    Cached: building one (its chirps and FFTs) costs more than applying it, and a long
    record's kinematics apply the same transform at every height and time block.
    """
    from scipy.signal import CZT  # imported here: scipy.signal costs 0.4 s to import

    return CZT(n_c, block, w=np.exp(1j * step), a=1.0)


def _chirp_sum(omega: np.ndarray, flat: np.ndarray, t0: float, dt: float, n: int) -> np.ndarray:
    n_c = omega.size
    d_omega = (omega[-1] - omega[0]) / (n_c - 1)
    block = min(n, max(8192, 4 * n_c))
    transform = _czt(n_c, block, d_omega * dt)
    carrier = np.exp(1j * omega[0] * dt * np.arange(block))[:, None]
    out = np.empty((n, flat.shape[1]))
    for start in range(0, n, block):
        t_block = t0 + dt * start
        shifted = flat * np.exp(1j * omega * t_block)[:, None]
        values = (transform(shifted, axis=0) * carrier).real
        stop = min(n, start + block)
        out[start:stop] = values[: stop - start]
    return out


def chebyshev_levels(lower: float, upper: float, count: int) -> tuple[np.ndarray, np.ndarray]:
    """First-kind Chebyshev nodes on [lower, upper] [m] and their barycentric weights."""
    i = np.arange(count)
    angle = (2 * i + 1) * math.pi / (2 * count)
    nodes = 0.5 * (lower + upper) + 0.5 * (upper - lower) * np.cos(angle)
    weights = (-1.0) ** i * np.sin(angle)
    return nodes, weights


def level_count(weight: np.ndarray, k: np.ndarray, half_width: float) -> int:
    """Chebyshev nodes needed to interpolate ``sum_j weight_j f_j(z)`` over ``2 half_width``.

    weight: (n_c,) magnitude of each component at the top of the interval; k: (n_c,)
    wavenumbers [rad/m]. The bound per component is
    ``weight_j (k_j hw)^L / (2^(L-1) L!)``, summed, against ``STRETCH_TOLERANCE sum weight``.
    """
    total = float(np.sum(weight))
    if total == 0.0 or half_width <= 0.0:
        return 1
    x = np.maximum(k * half_width, 1e-300)
    for count in range(1, STRETCH_MAX_LEVELS + 1):
        log_bound = count * np.log(x) - (count - 1) * math.log(2.0) - math.lgamma(count + 1)
        if float(np.sum(weight * np.exp(log_bound))) <= STRETCH_TOLERANCE * total:
            return count
    return STRETCH_MAX_LEVELS


def stretched_series(
    omega: np.ndarray,
    coefficients_at: Callable[[float], np.ndarray],
    stretched_z: np.ndarray,
    weight_at_top: np.ndarray,
    k: np.ndarray,
    t0: float,
    dt: float,
) -> np.ndarray:
    """Time series at a point whose evaluation height ``stretched_z(t)`` varies in time.

    coefficients_at(z) -> (n_c, q) complex coefficients of the harmonic sum at height z [m];
    stretched_z: (n,) heights [m] at ``t0 + dt*arange(n)``, only the wet ones (<= 0) are used
    (the others get zeros); weight_at_top, k: see :func:`level_count`. Returns (n, q).
    """
    n = stretched_z.size
    wet = stretched_z <= 0.0
    probe = coefficients_at(0.0)
    out = np.zeros((n, probe.shape[1]))
    if not np.any(wet):
        return out
    lower, upper = float(stretched_z[wet].min()), float(stretched_z[wet].max())
    count = level_count(weight_at_top, k, 0.5 * (upper - lower))
    if count == 1:
        out[wet] = harmonic_sum(omega, coefficients_at(0.5 * (lower + upper)), t0, dt, n)[wet]
        return out
    nodes, weights = chebyshev_levels(lower, upper, count)
    numerator = np.zeros_like(out)
    denominator = np.zeros(n)
    exact = np.zeros(n, dtype=bool)
    exact_values = np.zeros_like(out)
    for z_level, w_level in zip(nodes, weights, strict=True):
        values = harmonic_sum(omega, coefficients_at(float(z_level)), t0, dt, n)
        distance = stretched_z - z_level
        hit = distance == 0.0
        exact |= hit
        exact_values[hit] = values[hit]
        with np.errstate(divide="ignore"):
            ratio = np.where(hit, 0.0, w_level / np.where(hit, 1.0, distance))
        numerator += ratio[:, None] * values
        denominator += ratio
    interpolated = numerator / np.where(exact, 1.0, denominator)[:, None]
    interpolated[exact] = exact_values[exact]
    out[wet] = interpolated[wet]
    return out
