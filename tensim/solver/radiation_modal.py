"""The radiation zero-order-hold step in real modal coordinates, stored sparse
(docs/theory.md#coupled-integrator).

The state-space radiation model is a stack of blocks ``z_b' = A_b z_b + B_b v_j``,
``mu_i = C_b z_b`` (one block per (i, j) entry, order about 13). Its exact step over ``H`` is
``z_b(n+1) = Phi_b z_b(n) + Gamma_b v_j`` with ``Phi_b = exp(A_b H)``: a dense
``m x m`` product per block. In the real modal basis ``T_b`` of ``A_b`` (the real and
imaginary parts of its eigenvectors) ``T^-1 Phi_b T`` is block diagonal with 1x1 (real
eigenvalue) and 2x2 (complex pair) blocks, so the step costs ``O(m)``; the change of
basis ``z = T z'`` is exact, so the forces are those of the dense step to rounding
(checked here on the transformed matrices). A block whose eigenvector basis is
ill-conditioned, or whose transformed step is not block diagonal to rounding, keeps its
dense rows (every row is stored as a sparse row either way).
"""

from __future__ import annotations

import numpy as np

#: Largest condition number of an eigenvector basis used for the modal form.
MAX_CONDITION = 1.0e8
#: Off-block entries of the transformed step below this (relative to its largest) are zero.
OFF_BLOCK = 1.0e-11


def _real_basis(a: np.ndarray) -> tuple[np.ndarray, list[list[int]]] | None:
    """Real modal basis T of ``a`` and the groups of coupled columns, or None."""
    lam, vec = np.linalg.eig(a)
    columns: list[np.ndarray] = []
    groups: list[list[int]] = []
    for k in range(lam.size):
        if lam[k].imag > 0.0:
            groups.append([len(columns), len(columns) + 1])
            columns += [vec[:, k].real, vec[:, k].imag]
        elif lam[k].imag == 0.0:
            groups.append([len(columns)])
            columns.append(vec[:, k].real)
    if len(columns) != a.shape[0]:
        return None
    basis = np.column_stack(columns)
    if np.linalg.cond(basis) > MAX_CONDITION:
        return None
    return basis, groups


def modal_step(
    phi: np.ndarray,
    gamma: np.ndarray,
    c: np.ndarray,
    blocks: tuple[tuple[int, int, int], ...],
    basis_phi: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Sparse rows of the step in modal coordinates.

    ``phi`` (n, n) and ``gamma`` (n, 6): the dense ZOH step of the stacked model; ``c``
    (6, n); ``blocks`` (output i, input j, order m) in state order. ``basis_phi`` (n, n):
    the step whose modal basis defines the coordinates (default ``phi``): give the model's
    own step when ``phi`` is a step of another length (a step change at an event), so the
    radiation state keeps its meaning across the change. Returns ``(ptr, col, val,
    gamma_in, c_out)``: row r of the step is ``z'_r <- sum_p val[p] z'_{col[p]} +
    gamma_in[r] v_j`` (p from ``ptr[r]`` to ``ptr[r+1]``), the force ``mu_i = sum_r
    c_out[r] z'_r`` over the block's rows.
    """
    reference = phi if basis_phi is None else basis_phi
    ptr = [0]
    col: list[int] = []
    val: list[float] = []
    gamma_in = np.zeros(phi.shape[0])
    c_out = np.zeros(phi.shape[0])
    start = 0
    for i, j, m in blocks:
        rows = slice(start, start + m)
        phi_b, gamma_b, c_b = phi[rows, rows], gamma[rows, j], c[i, rows]
        found = _real_basis_of_step(reference[rows, rows])
        if found is None:
            basis, groups = np.eye(m), [list(range(m))]
        else:
            basis, groups, _ = found
        step = np.linalg.solve(basis, phi_b @ basis)
        if not _block_diagonal(step, groups):  # same coordinates, dense rows
            groups = [list(range(m))]
        gamma_in[rows] = np.linalg.solve(basis, gamma_b)
        c_out[rows] = c_b @ basis
        for group in groups:
            for r in group:
                for q in group:
                    col.append(start + q)
                    val.append(float(step[r, q]))
                ptr.append(len(col))
        start += m
    return (
        np.array(ptr, dtype=np.int64),
        np.array(col, dtype=np.int64),
        np.array(val),
        gamma_in,
        c_out,
    )


def _block_diagonal(step: np.ndarray, groups: list[list[int]]) -> bool:
    """Whether ``step`` is zero to rounding outside the diagonal blocks of ``groups``."""
    mask = np.zeros_like(step, dtype=bool)
    for group in groups:
        mask[np.ix_(group, group)] = True
    scale = np.max(np.abs(step))
    return bool(np.max(np.abs(step[~mask]), initial=0.0) <= OFF_BLOCK * scale)


def _real_basis_of_step(phi_b: np.ndarray) -> tuple[np.ndarray, list[list[int]], np.ndarray] | None:
    """(T, groups, T^-1 Phi T) when ``Phi`` is block diagonal in its real modal basis."""
    found = _real_basis(phi_b)
    if found is None:
        return None
    basis, groups = found
    step = np.linalg.solve(basis, phi_b @ basis)
    if not _block_diagonal(step, groups):
        return None
    return basis, groups, step
