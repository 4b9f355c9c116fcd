"""Symmetric banded ``L D L^T`` factorisation and solve, in place and without allocation.

The implicit part of the imex step (docs/theory.md#coupled-integrator) is a symmetric
system on the riser's interleaved degrees of freedom ``(x_0, z_0, x_1, z_1, ...)``: the
axial elements couple ``x_i .. z_{i+1}`` and the bending springs ``x_{i-1} .. z_{i+1}``, so
the half-bandwidth is ``BAND = 5``. Storage: ``a[r, k] = S[r, r + k]`` (``k = 0..BAND``,
upper band); the factorisation overwrites ``a[r, 0]`` with ``d_r`` and ``a[r, k]`` with
``L[r + k, r]``. No pivoting: the matrix is the mass plus positive (semi-)definite
stiffness and damping terms (docs/theory.md#coupled-integrator). Cost ``O(n BAND^2)``.
"""

from __future__ import annotations

from numba import njit

#: Half-bandwidth of the interleaved riser system.
BAND = 5


@njit(cache=True, error_model="numpy")
def add_entry(a, r, s, value):
    """``S[r, s] += value`` (and its mirror) in the upper-band storage ``a``."""
    if r <= s:
        a[r, s - r] += value
    else:
        a[s, r - s] += value


@njit(cache=True, error_model="numpy")
def fix_dof(a, n, r):
    """Row and column ``r`` of the ``n x n`` system set to the identity (a prescribed
    degree of freedom, whose right side the caller sets to 0)."""
    for k in range(BAND + 1):
        a[r, k] = 0.0
    for q in range(max(0, r - BAND), r):
        a[q, r - q] = 0.0
    a[r, 0] = 1.0


@njit(cache=True, error_model="numpy")
def factor(a, n):
    """In-place ``S = L D L^T`` of the ``n x n`` banded matrix ``a`` (module docstring)."""
    for j in range(n):
        d = a[j, 0]
        for k in range(max(0, j - BAND), j):
            l_jk = a[k, j - k]
            d -= l_jk * l_jk * a[k, 0]
        a[j, 0] = d
        for i in range(j + 1, min(n, j + BAND + 1)):
            s = a[j, i - j]
            for k in range(max(0, i - BAND), j):
                s -= a[k, i - k] * a[k, j - k] * a[k, 0]
            a[j, i - j] = s / d


@njit(cache=True, error_model="numpy")
def solve_two(a, n, b, c):
    """Solve ``S y = b`` and ``S y = c`` in place with the factors of :func:`factor`;
    ``b`` and ``c`` are column indices of ``a`` holding the right sides."""
    for i in range(n):
        sb, sc = a[i, b], a[i, c]
        for k in range(max(0, i - BAND), i):
            lik = a[k, i - k]
            sb -= lik * a[k, b]
            sc -= lik * a[k, c]
        a[i, b], a[i, c] = sb, sc
    for i in range(n):
        a[i, b] /= a[i, 0]
        a[i, c] /= a[i, 0]
    for i in range(n - 1, -1, -1):
        sb, sc = a[i, b], a[i, c]
        for k in range(i + 1, min(n, i + BAND + 1)):
            lki = a[i, k - i]
            sb -= lki * a[k, b]
            sc -= lki * a[k, c]
        a[i, b], a[i, c] = sb, sc
