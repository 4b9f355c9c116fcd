"""Fast sums of harmonics onto a time grid, and Wheeler-stretched kinematics (SI units).

``harmonic_sum`` evaluates ``Re{ sum_j c_j exp(i omega_j t) }`` on ``t = t0 + dt*arange(n)``.
On a uniform frequency grid ``omega_j = omega_0 + j d_omega`` the sum over ``j`` at
``t_m = t_b + m dt`` is a chirp-z transform in ``m`` (``sum_j c'_j W^(j m)``, ``W = exp(i
d_omega dt)``), computed with FFTs (Bluestein's algorithm on ``scipy.fft``, its chirps and
kernel transform planned once per shape) in blocks of output samples, many series per batch
of transforms; this is exact for any ``dt`` and ``t0`` (no interpolation; the tests compare
it with the direct sum to 1e-11) and costs ``O((n + n_c) log)`` instead of ``O(n n_c)``.
Short blocks keep the chirp phase ``d_omega dt m^2 / 2`` small, hence its rounding error.

Wheeler stretching (DNV-RP-C205 Sec. 3.3.2) evaluates the linear kinematics of a point at
height ``z`` under the instantaneous elevation ``eta`` at the stretched height
``z_s = h (z - eta) / (h + eta)`` (``z - eta`` in infinite depth), so the mean-surface value
applies at the wave surface. Because ``z_s`` varies in time, the sum is done at a few fixed
heights (Chebyshev nodes spanning the range of ``z_s`` the point sees, all summed in one
call) and interpolated in height at each instant (barycentric formula). The number of
heights follows from the Chebyshev interpolation error bound ``max|f^(L)| hw^L / (2^(L-1)
L!)`` with ``|f^(L)| <= k^L |f|`` for the depth profiles, weighted by each component's
amplitude in the quantity interpolated (``omega |A|`` for a velocity, ``omega^2 |A|`` with
accelerations).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

#: Fewer components than this are summed directly (a regular wave has 1 or 2).
CZT_MIN_COMPONENTS = 16
#: Relative error target of the height interpolation of stretched kinematics.
STRETCH_TOLERANCE = 1e-7
#: Upper bound of the number of interpolation heights per point.
STRETCH_MAX_LEVELS = 48

#: Output samples per chirp-z transform (at least; 4 n_c when more components).
CZT_BLOCK = 8192
#: Series per batch of FFTs (bounds the transforms' temporaries).
CZT_ROWS = 16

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
    coefficients = np.asarray(coefficients, dtype=complex)
    tail = coefficients.shape[1:]
    if coefficients.shape[0] == 0 or n == 0:
        return np.zeros((n, *tail))
    rows = coefficients.reshape(coefficients.shape[0], -1).T
    return harmonic_rows(omega, rows, t0, dt, n).T.reshape((n, *tail))


def harmonic_rows(omega: np.ndarray, rows: np.ndarray, t0: float, dt: float, n: int) -> np.ndarray:
    """:func:`harmonic_sum` with the series along rows: rows (q, n_c) complex -> (q, n) real."""
    omega = np.asarray(omega, dtype=float)
    rows = np.asarray(rows, dtype=complex)
    if omega.size == 0 or n == 0:
        return np.zeros((rows.shape[0], n))
    if omega.size >= CZT_MIN_COMPONENTS and is_uniform_grid(omega):
        return _chirp_sum(omega, rows, t0, dt, n)
    return _direct_sum(omega, rows, t0, dt, n)


def _direct_sum(omega: np.ndarray, rows: np.ndarray, t0: float, dt: float, n: int) -> np.ndarray:
    out = np.empty((rows.shape[0], n))
    block = max(1, _DIRECT_BLOCK // omega.size)
    for start in range(0, n, block):
        t = t0 + dt * np.arange(start, min(n, start + block))
        angle = np.outer(omega, t)
        out[:, start : start + t.size] = rows.real @ np.cos(angle) - rows.imag @ np.sin(angle)
    return out


@dataclass(frozen=True)
class _ChirpPlan:
    """Bluestein's chirp-z plan for ``n_c`` inputs onto ``block`` outputs (see
    :func:`_chirp_plan`): input chirp (n_c,), FFT of the kernel (nfft,), output factor
    (block,)."""

    chirp: np.ndarray
    kernel: np.ndarray
    output: np.ndarray


@lru_cache(maxsize=8)
def _chirp_plan(n_c: int, block: int, step: float, carrier: float) -> _ChirpPlan:
    """Plan of ``y_m = exp(i carrier m) sum_j u_j W^(j m)``, ``W = exp(i step)``,
    ``m < block``: with ``j m = (j^2 + m^2 - (m - j)^2) / 2`` it is the convolution of
    ``u_j W^(j^2/2)`` with ``W^(-k^2/2)`` times ``W^(m^2/2)``, done with FFTs of length
    ``nfft >= n_c + block - 1`` (no wrap-around onto the kept outputs).

    Cached: a long record's kinematics apply the same plan at every height and time block.
    """
    from scipy import fft

    nfft = fft.next_fast_len(n_c + block - 1)
    j = np.arange(n_c, dtype=float)
    m = np.arange(block, dtype=float)
    chirp = np.exp(0.5j * step * j**2)
    lag = np.zeros(nfft, dtype=complex)
    lag[:block] = np.exp(-0.5j * step * m**2)  # k = 0 .. block - 1
    lag[nfft - n_c + 1 :] = np.exp(-0.5j * step * j[:0:-1] ** 2)  # k = -(n_c - 1) .. -1
    output = np.exp(0.5j * step * m**2 + 1j * carrier * m)
    return _ChirpPlan(chirp, fft.fft(lag), output)


def _chirp_sum(omega: np.ndarray, rows: np.ndarray, t0: float, dt: float, n: int) -> np.ndarray:
    """Chirp-z sums of rows (q, n_c) onto (q, n), in blocks of output samples and of at
    most ``CZT_ROWS`` rows (bounded temporaries)."""
    from scipy import fft

    columns, n_c = rows.shape
    d_omega = (omega[-1] - omega[0]) / (n_c - 1)
    block = min(n, max(CZT_BLOCK, 4 * n_c))
    plan = _chirp_plan(n_c, block, d_omega * dt, omega[0] * dt)
    nfft = plan.kernel.size
    out = np.empty((columns, n))
    for start in range(0, n, block):
        factor = np.exp(1j * omega * (t0 + dt * start)) * plan.chirp
        count = min(block, n - start)
        for first in range(0, columns, CZT_ROWS):
            batch = rows[first : first + CZT_ROWS]
            padded = np.zeros((batch.shape[0], nfft), dtype=complex)
            np.multiply(batch, factor, out=padded[:, :n_c])
            spectrum = fft.fft(padded, axis=-1, overwrite_x=True)
            spectrum *= plan.kernel
            convolved = fft.ifft(spectrum, axis=-1, overwrite_x=True)
            values = convolved[:, :count] * plan.output[:count]
            out[first : first + batch.shape[0], start : start + count] = values.real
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
    coefficients_at: Callable[[np.ndarray], np.ndarray],
    stretched_z: np.ndarray,
    weight_at_top: np.ndarray,
    k: np.ndarray,
    t0: float,
    dt: float,
    columns: int,
) -> np.ndarray:
    """Time series at a point whose evaluation height ``stretched_z(t)`` varies in time.

    coefficients_at(levels (L,) [m]) -> (columns, L, n_c) complex coefficients of the
    harmonic sum at those heights; stretched_z: (n,) heights [m] at ``t0 + dt*arange(n)``,
    only the wet ones (<= 0) are used (the others get zeros); weight_at_top, k: see
    :func:`level_count`. Returns (columns, n). All heights are summed together.
    """
    n = stretched_z.size
    wet = stretched_z <= 0.0
    out = np.zeros((columns, n))
    if not np.any(wet):
        return out
    lower, upper = float(stretched_z[wet].min()), float(stretched_z[wet].max())
    count = level_count(weight_at_top, k, 0.5 * (upper - lower))
    if count == 1:
        nodes, weights = np.array([0.5 * (lower + upper)]), np.ones(1)
    else:
        nodes, weights = chebyshev_levels(lower, upper, count)
    rows = coefficients_at(nodes).reshape(columns * count, omega.size)
    values = harmonic_rows(omega, rows, t0, dt, n).reshape(columns, count, n)
    if count == 1:
        out[:, wet] = values[:, 0, wet]
    else:
        out[:, wet] = barycentric(stretched_z, nodes, weights, values)[:, wet]
    return out


def barycentric(
    z: np.ndarray, nodes: np.ndarray, weights: np.ndarray, values: np.ndarray
) -> np.ndarray:
    """Barycentric interpolation (second form) at heights z (n,) of values (q, L, n) known
    at the nodes (L,) with weights (L,): ``sum_l w_l v_l / (z - z_l) / sum_l w_l / (z - z_l)``,
    the node's value where z hits a node. Returns (q, n)."""
    distance = z[None, :] - nodes[:, None]
    hit = distance == 0.0
    ratio = np.where(hit, 0.0, weights[:, None] / np.where(hit, 1.0, distance))
    with np.errstate(divide="ignore", invalid="ignore"):  # samples with a hit: replaced below
        out = np.einsum("ln,qln->qn", ratio, values) / np.sum(ratio, axis=0)
    level, sample = np.nonzero(hit)
    out[:, sample] = values[:, level, sample]
    return out
