"""Table look-ups of the IMEX loop (docs/theory.md#coupled-integrator): row-linear
interpolation of the load and kinematics tables (whole-run or per-block, rows offset by
the caller) and the radiation zero-order-hold step in modal coordinates
(:mod:`tensim.solver.radiation_modal`). No views, no allocation: the loop runs without
reference counting.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, error_model="numpy")
def _row_weights(n, position):
    """(row i, weight f of row i+1) of a fractional row index; the last row beyond the end."""
    i = int(position)
    f = position - i
    if i >= n - 1:
        i, f = n - 2, 1.0
    return i, f


@njit(cache=True, error_model="numpy")
def _interp_2d(table, position, out):
    """Row-linear interpolation of ``table`` (n, a) at a fractional row into ``out`` (a,)
    (as :func:`tensim.solver.coupled_kernel._interp_into`, without views)."""
    i, f = _row_weights(table.shape[0], position)
    for a in range(table.shape[1]):
        out[a] = (1.0 - f) * table[i, a] + f * table[i + 1, a]


@njit(cache=True, error_model="numpy")
def _interp_3d(table, position, out):
    """Row-linear interpolation of ``table`` (n, a, b) into ``out`` (a, b)."""
    i, f = _row_weights(table.shape[0], position)
    for a in range(table.shape[1]):
        for b in range(table.shape[2]):
            out[a, b] = (1.0 - f) * table[i, a, b] + f * table[i + 1, a, b]


@njit(cache=True, error_model="numpy")
def _modal_radiation_step(pl, zr, work, v, force):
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
