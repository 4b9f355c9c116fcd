"""The implicit solve of the imex step against a dense linear solve of the same system.

Reference: the trapezoidal step of the linearised system assembled densely with numpy from
the element stiffness ``k t t^T + (T/l)(I - t t^T)`` and damping ``c t t^T`` matrices and the
bending springs' lateral operator ``sum_i k_i g_i g_i^T``, ``g_i`` the lateral gradient of the
turning angle ``theta_i`` of a vertical chain by central differences of
:func:`tensim.physics.riser.turning_angles` (written here, independently of the banded
elimination and the band assembly under test). The bending margin is a mass of the margin's
step ``H``: the step itself, or 20 steps for a 1 ms sub-step of a 20 ms step
(docs/theory.md#stick-onset-sub-steps).
"""

from __future__ import annotations

import numpy as np
import pytest

from tensim.physics.riser import axial_forces_into, turning_angles
from tensim.solver.imex_axial import implicit_axial_solve
from tensim.solver.imex_bending import BENDING_MARGIN, lateral_bending_bands


def _chain(n=6, seed=3):
    rng = np.random.default_rng(seed)
    rest = rng.uniform(5.0, 12.0, n)
    z = np.concatenate([[0.0], np.cumsum(rest * 1.001)])
    x = np.concatenate([[0.0], np.cumsum(rng.uniform(-0.3, 0.3, n))])
    vx, vz = rng.normal(0, 0.2, n + 1), rng.normal(0, 0.2, n + 1)
    vx[0] = vz[0] = 0.0
    ea = rng.uniform(2e9, 5e9, n)
    damping = rng.uniform(1e5, 1e6, n)
    mass = rng.uniform(2e3, 8e3, n + 1)
    added = rng.uniform(1e3, 3e3, n + 1)
    return x, z, vx, vz, rest, ea, damping, mass, added


def _lateral_gradients(rest):
    """``d theta_i / d x_j`` (N+1, N+1) of the vertical chain with element lengths ``rest``."""
    n1 = rest.size + 1
    z = np.concatenate([[0.0], np.cumsum(rest)])
    zero = np.zeros(n1)
    grad = np.zeros((n1, n1))
    step = 1e-6
    for j in range(n1):
        plus, minus = zero.copy(), zero.copy()
        plus[j], minus[j] = step, -step
        theta_plus = turning_angles(plus, z, zero, zero, np.pi / 2, np.pi / 2)[0]
        theta_minus = turning_angles(minus, z, zero, zero, np.pi / 2, np.pi / 2)[0]
        grad[:, j] = (theta_plus - theta_minus) / (2 * step)
    return grad


def _dense_reference(
    h, x, z, vx, vz, rest, ea, c, mass, added, force_x, force_z, top_dx, top_dvx, kb, cb, b,
    margin_step,
):  # fmt: skip
    n = rest.size
    dof = 2 * (n + 1)
    K = np.zeros((dof, dof))
    C = np.zeros((dof, dof))
    M = np.zeros((dof, dof))
    f = np.zeros(dof)
    f[0::2], f[1::2] = force_x, force_z
    node_t = np.zeros((n + 1, 2))
    for j in range(n):
        d = np.array([x[j + 1] - x[j], z[j + 1] - z[j]])
        length = np.linalg.norm(d)
        t = d / length
        rate = (np.array([vx[j + 1] - vx[j], vz[j + 1] - vz[j]])) @ t
        tension = ea[j] * (length - rest[j]) / rest[j] + c[j] * rate
        a = ea[j] / rest[j] * np.outer(t, t) + tension / length * (np.eye(2) - np.outer(t, t))
        dmp = c[j] * np.outer(t, t)
        idx = [2 * j, 2 * j + 1, 2 * j + 2, 2 * j + 3]
        K[np.ix_(idx, idx)] += np.block([[a, -a], [-a, a]])
        C[np.ix_(idx, idx)] += np.block([[dmp, -dmp], [-dmp, dmp]])
        node_t[j] += t
        node_t[j + 1] += t
    for i in range(n + 1):
        tn = node_t[i] / np.linalg.norm(node_t[i])
        M[2 * i : 2 * i + 2, 2 * i : 2 * i + 2] = mass[i] * np.eye(2) + added[i] * (
            np.eye(2) - np.outer(tn, tn)
        )
    for j in range(n):  # lateral coupling of element j's nodes: b [[-1, 1], [1, -1]]
        M[2 * j, 2 * j] -= b[j]
        M[2 * j + 2, 2 * j + 2] -= b[j]
        M[2 * j, 2 * j + 2] += b[j]
        M[2 * j + 2, 2 * j] += b[j]
    grad = _lateral_gradients(rest)
    # the bending operator: the trapezoidal increment (h) on the lateral displacements, the
    # margin (a mass of the step H = margin_step) on the lateral and the vertical ones
    big, m = margin_step, BENDING_MARGIN
    Ab = np.zeros((dof, dof))
    lateral_k, lateral_c = grad.T @ np.diag(kb) @ grad, grad.T @ np.diag(cb) @ grad
    for part, (fk, fc) in (
        (0, (0.25 * h * h + 0.25 * big * big * m, 0.5 * h + 0.5 * big * m)),
        (1, (0.25 * big * big * m, 0.5 * big * m)),
    ):
        Ab[part::2, part::2] = fk * lateral_k + fc * lateral_c
    Kb, Cb = np.zeros((dof, dof)), np.zeros((dof, dof))  # lateral, for the top's known shift
    Kb[0::2, 0::2] = (1.0 + m * (big / h) ** 2) * lateral_k
    Cb[0::2, 0::2] = (1.0 + m * big / h) * lateral_c
    v = np.zeros(dof)
    v[0::2], v[1::2] = vx, vz
    dr0 = h * v
    dv0 = np.zeros(dof)
    top_x = 2 * n
    dr0[top_x], dv0[top_x] = top_dx, top_dvx
    dr0[0:2] = 0.0
    free = [k for k in range(2, dof) if k != top_x]
    S = M + 0.5 * h * C + 0.25 * h * h * K + Ab
    rhs = h * f - 0.5 * h * (K @ dr0 + C @ dv0) - M[:, top_x] * top_dvx
    # the bending loads in f are at the predicted mid-step state: the top node's known shift
    rhs -= h * (Kb[:, top_x] * 0.5 * (top_dx - h * vx[-1]) + Cb[:, top_x] * 0.5 * top_dvx)
    dv = np.zeros(dof)
    dv[free] = np.linalg.solve(S[np.ix_(free, free)], rhs[free])
    e = np.zeros(dof)
    e[-1] = 1.0
    unit = np.zeros(dof)
    unit[free] = np.linalg.solve(S[np.ix_(free, free)], e[free])
    return dv, unit


@pytest.mark.parametrize("margin", [1.0, 20.0])  # the margin's step over h (sub-steps: 20)
@pytest.mark.parametrize("coupled_mass", [0.0, 1.0])
@pytest.mark.parametrize("bending", [0.0, 1.0])
@pytest.mark.parametrize("h", [0.001, 0.02])
def test_block_solve_equals_dense_trapezoidal_step(h, bending, coupled_mass, margin):
    x, z, vx, vz, rest, ea, c, mass, added = _chain()
    n = rest.size
    fx, fz = np.zeros(n + 1), np.zeros(n + 1)
    tx, tz, length, tension = (np.zeros(n) for _ in range(4))
    axial_forces_into(x, z, vx, vz, rest, ea, c, fx, fz, tx, tz, length, tension)
    rng = np.random.default_rng(7)
    slow_x, slow_z = rng.normal(0, 1e4, n + 1), rng.normal(0, 1e4, n + 1)
    force_x, force_z = fx + slow_x, fz + slow_z
    top_dx, top_dvx = 0.01, 0.05
    kb = bending * np.random.default_rng(11).uniform(1e6, 3e7, n + 1)  # [N m/rad]
    cb = 0.01 * kb
    # an element's coupling b = m_e / 12 is under a sixth of its nodes' lumped masses
    b = coupled_mass * np.minimum(mass[:-1], mass[1:]) / 6.0
    dv_ref, unit_ref = _dense_reference(
        h, x, z, vx, vz, rest, ea, c, mass, added, force_x, force_z, top_dx, top_dvx, kb, cb, b,
        margin * h,
    )  # fmt: skip
    rhs_x, rhs_z = h * force_x, h * force_z
    dvx, dvz, ux, uz = (np.zeros(n + 1) for _ in range(4))
    w = implicit_axial_solve(
        h,
        vx,
        vz,
        tx,
        tz,
        length,
        tension,
        ea / rest,
        c,
        mass,
        added,
        rhs_x,
        rhs_z,
        top_dx,
        top_dvx,
        dvx,
        dvz,
        ux,
        uz,
        np.zeros((n + 1, 15)),
        False,
        lateral_bending_bands(rest, kb),
        lateral_bending_bands(rest, cb),
        b,
        margin * h,
    )
    scale = np.abs(dv_ref).max()
    assert np.abs(dvx - dv_ref[0::2]).max() < 1e-10 * scale
    assert np.abs(dvz - dv_ref[1::2]).max() < 1e-10 * scale
    assert w == pytest.approx(unit_ref[-1], rel=1e-10)
    assert np.abs(uz - unit_ref[1::2]).max() < 1e-10 * abs(w)
    assert np.abs(ux - unit_ref[0::2]).max() < 1e-10 * abs(w)
