"""Table look-ups and the radiation step of the compiled loops
(docs/theory.md#coupled-integrator): row-linear interpolation of the load and kinematics
tables (whole-run or per-block, rows offset by the caller) and the radiation zero-order-hold
step, dense per block (the reference loop) or in modal coordinates
(:mod:`tensim.solver.radiation_modal`, the imex loop). The imex loop's functions take no
views and allocate nothing: it runs without reference counting.
"""

from __future__ import annotations

import numpy as np

from tensim.jit import compiled_helper


@compiled_helper
def interp_rows(table: np.ndarray, position: float, out: np.ndarray) -> None:
    """Row-linear interpolation of ``table`` (n, ...) at fractional index ``position``,
    written into ``out`` (the shape of one row); the last row holds beyond the end."""
    i = int(position)
    f = position - i
    if i >= table.shape[0] - 1:
        i, f = table.shape[0] - 2, 1.0
    a = table[i].ravel()
    b = table[i + 1].ravel()
    flat = out.ravel()
    for k in range(flat.size):
        flat[k] = (1.0 - f) * a[k] + f * b[k]


@compiled_helper
def radiation_step(phi, gamma, cr, block_start, block_in, block_out, zr, work, v, force):
    """Block state-space radiation: ``z_b = Phi_b z_b + Gamma_b v_j`` per (i, j) entry, then
    ``force_i -= C_b z_b``; each block drives one force DOF from one velocity DOF."""
    for b in range(block_in.size):
        s0, s1, j = block_start[b], block_start[b + 1], block_in[b]
        for r in range(s0, s1):
            acc = gamma[r, j] * v[j]
            for c in range(s0, s1):
                acc += phi[r, c] * zr[c]
            work[r] = acc
        i = block_out[b]
        acc = 0.0
        for r in range(s0, s1):
            zr[r] = work[r]
            acc += cr[i, r] * zr[r]
        force[i] -= acc


@compiled_helper
def _row_weights(n, position):
    """(row i, weight f of row i+1) of a fractional row index; the last row beyond the end."""
    i = int(position)
    f = position - i
    if i >= n - 1:
        i, f = n - 2, 1.0
    return i, f


@compiled_helper
def interp_2d(table, position, out):
    """Row-linear interpolation of ``table`` (n, a) at a fractional row into ``out`` (a,)
    (as :func:`interp_rows`, without views)."""
    i, f = _row_weights(table.shape[0], position)
    for a in range(table.shape[1]):
        out[a] = (1.0 - f) * table[i, a] + f * table[i + 1, a]


@compiled_helper
def interp_3d(table, position, out):
    """Row-linear interpolation of ``table`` (n, a, b) into ``out`` (a, b)."""
    i, f = _row_weights(table.shape[0], position)
    for a in range(table.shape[1]):
        for b in range(table.shape[2]):
            out[a, b] = (1.0 - f) * table[i, a, b] + f * table[i + 1, a, b]


@compiled_helper
def modal_radiation_step(pl, zr, work, v, force):
    """Radiation ZOH step in modal coordinates (:mod:`tensim.solver.radiation_modal`):
    ``z'_r <- sum val z'_col + gamma_r v_j`` per block, then ``force_i -= sum c_r z'_r``."""
    for b in range(pl.block_in.size):
        s0, s1, j = pl.block_start[b], pl.block_start[b + 1], pl.block_in[b]
        vj = v[j]
        for r in range(s0, s1):
            acc = pl.rad_gamma[r] * vj
            for p in range(pl.rad_ptr[r], pl.rad_ptr[r + 1]):
                acc += pl.rad_val[p] * zr[pl.rad_col[p]]
            work[r] = acc
        acc = 0.0
        for r in range(s0, s1):
            zr[r] = work[r]
            acc += pl.rad_c[r] * work[r]
        force[pl.block_out[b]] -= acc
