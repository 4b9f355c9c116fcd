"""A step change of the radiation state-space step keeps the state's meaning.

The zero-order-hold step of ``z' = A z + B v`` is exact for an input held constant, so three
steps of ``h/3`` equal one step of ``h`` (the semigroup property of ``exp(A t)``). Checked on
the sparse modal rows of :func:`tensim.solver.radiation_modal.modal_step`, the fine step
expressed in the coarse step's modal coordinates (``basis_phi``), as at a disconnect's
release; the force ``c_out . z'`` must match the dense reference ``C z`` too.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

from tensim.solver.radiation_modal import modal_step

H = 0.02  # [s]


def _block(rng: np.random.Generator, m: int) -> np.ndarray:
    """A stable block with complex and real poles (a radiation fit's shape)."""
    poles = [-0.4 + 2.0j, -0.4 - 2.0j, -1.5 + 0.7j, -1.5 - 0.7j, -3.0][:m]
    vectors = rng.normal(size=(m, m)) + 1j * rng.normal(size=(m, m))
    for k in range(0, m - 1, 2):
        vectors[:, k + 1] = np.conj(vectors[:, k])
    if m % 2:
        vectors[:, -1] = vectors[:, -1].real
    return np.real(vectors @ np.diag(poles) @ np.linalg.inv(vectors))


def _zoh(a: np.ndarray, b: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    phi = expm(a * h)
    return phi, np.linalg.solve(a, (phi - np.eye(a.shape[0])) @ b)


def _apply(rows: tuple[np.ndarray, ...], z: np.ndarray, v: np.ndarray, blocks) -> np.ndarray:
    ptr, col, val, gamma_in, _ = rows
    out = np.empty_like(z)
    start = 0
    for _, j, m in blocks:
        for r in range(start, start + m):
            out[r] = sum(val[p] * z[col[p]] for p in range(ptr[r], ptr[r + 1])) + gamma_in[r] * v[j]
        start += m
    return out


def test_three_fine_steps_equal_one_coarse_step_in_the_same_coordinates():
    rng = np.random.default_rng(3)
    blocks = ((2, 2, 5), (4, 4, 4))
    n = sum(m for *_, m in blocks)
    a = np.zeros((n, n))
    b = np.zeros((n, 6))
    c = np.zeros((6, n))
    start = 0
    for i, j, m in blocks:
        a[start : start + m, start : start + m] = _block(rng, m)
        b[start : start + m, j] = rng.normal(size=m)
        c[i, start : start + m] = rng.normal(size=m)
        start += m
    phi, gamma = _zoh(a, b, H)
    phi_fine, gamma_fine = _zoh(a, b, H / 3)
    coarse = modal_step(phi, gamma, c, blocks)
    fine = modal_step(phi_fine, gamma_fine, c, blocks, basis_phi=phi)
    assert np.array_equal(coarse[4], fine[4])  # the same coordinates: the same output rows
    z0 = rng.normal(size=n)
    v = rng.normal(size=6)
    one = _apply(coarse, z0, v, blocks)
    three = z0
    for _ in range(3):
        three = _apply(fine, three, v, blocks)
    assert three == pytest.approx(one, rel=1e-9, abs=1e-12)
    # from rest (zero in every coordinate system) the force matches the dense step's C z
    dense = np.zeros(n)
    modal = np.zeros(n)
    for _ in range(6):
        dense = phi_fine @ dense + gamma_fine @ v
        modal = _apply(fine, modal, v, blocks)
    start = 0
    for i, _, m in blocks:
        rows = slice(start, start + m)
        assert fine[4][rows] @ modal[rows] == pytest.approx(c[i, rows] @ dense[rows], rel=1e-9)
        start += m
