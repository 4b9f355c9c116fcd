"""The implicit part of the symplectic-Euler coupled step (``symplectic_euler``, the
reference integrator of :mod:`tensim.solver.coupled_kernel`): the riser's axial dashpots
(docs/theory.md#coupled-integrator).

The explicit loads of the step (springs, bending, Morison, weight) are known; the dashpots
of the elements act at the end-of-step velocities, so the interior nodes' velocity update is
one block-tridiagonal linear solve per step, with the top node's velocity lagged.
"""

from __future__ import annotations

import math

from tensim.jit import compiled_helper


@compiled_helper
def implicit_axial_damping(
    vx,
    vz,
    rx,
    rz,
    gx,
    gz,
    dt,
    node_mass,
    added_mass,
    axial_damping,
    coupling,
    top_vx,
    w_inv,
    g,
):
    """Interior riser velocities with the axial dashpots implicit (block-tridiagonal solve).

    ``(M_ii + dt (D_i + D_{i-1})) v_i + (B_{i,i+1} - dt D_i) v_{i+1} + (B_{i,i-1} - dt
    D_{i-1}) v_{i-1} = (M v_old)_i + dt g_i`` with ``D_j = c_j t_j t_j^T`` of element j, the
    wellhead fixed and the top node's vertical velocity lagged (its own update follows); ``g``
    the explicit forces. The node mass ``M_ii = m I + m_a (I - n n^T) - (b_{i-1} + b_i) e_x
    e_x^T`` takes the added mass normal to the current node tangent (the mean direction of
    the adjacent elements), updated every step, and the lateral coupling ``B_{i,i+-1} = b
    e_x e_x^T`` of each element (``coupling`` (N,) [kg], docs/theory.md#lateral-mass).
    ``top_vx`` [m/s]: the top node's new horizontal velocity (prescribed by the platform).
    Block Thomas algorithm on 2x2 blocks; ``w_inv`` (N+1, 2, 2) and ``g`` (N+1, 2) are work
    arrays.
    """
    top = rx.size - 1
    for i in range(1, top):
        # element below (i-1) and above (i): off-diagonal blocks (xx, xz, zz), mass - dt D
        dxl, dzl = rx[i] - rx[i - 1], rz[i] - rz[i - 1]
        ll = dxl * dxl + dzl * dzl
        cl = dt * axial_damping[i - 1] / ll
        bl, bu = coupling[i - 1], coupling[i]
        lxx, lxz, lzz = bl - cl * dxl * dxl, -cl * dxl * dzl, -cl * dzl * dzl
        dxu, dzu = rx[i + 1] - rx[i], rz[i + 1] - rz[i]
        lu = dxu * dxu + dzu * dzu
        cu = dt * axial_damping[i] / lu
        uxx, uxz, uzz = bu - cu * dxu * dxu, -cu * dxu * dzu, -cu * dzu * dzu
        tx = dxl / math.sqrt(ll) + dxu / math.sqrt(lu)
        tz = dzl / math.sqrt(ll) + dzu / math.sqrt(lu)
        tn = tx * tx + tz * tz
        m, ma = node_mass[i], added_mass[i]
        m00 = m + ma * (1.0 - tx * tx / tn) - bl - bu
        m01 = -ma * tx * tz / tn
        m11 = m + ma * (1.0 - tz * tz / tn)
        r0 = m00 * vx[i] + m01 * vz[i] + bl * vx[i - 1] + bu * vx[i + 1] + dt * gx[i]
        r1 = m01 * vx[i] + m11 * vz[i] + dt * gz[i]
        a00 = m00 + (bl - lxx) + (bu - uxx)
        a01 = m01 - lxz - uxz
        a10 = a01
        a11 = m11 - lzz - uzz
        if i == top - 1:  # the top node's velocity (horizontal: new, vertical: lagged)
            r0 -= uxx * top_vx + uxz * vz[top]
            r1 -= uxz * top_vx + uzz * vz[top]
        if i > 1:  # eliminate v_{i-1} with the lower block L (= the upper block of i-1)
            k00 = lxx * w_inv[i - 1, 0, 0] + lxz * w_inv[i - 1, 1, 0]
            k01 = lxx * w_inv[i - 1, 0, 1] + lxz * w_inv[i - 1, 1, 1]
            k10 = lxz * w_inv[i - 1, 0, 0] + lzz * w_inv[i - 1, 1, 0]
            k11 = lxz * w_inv[i - 1, 0, 1] + lzz * w_inv[i - 1, 1, 1]
            a00 -= k00 * lxx + k01 * lxz
            a01 -= k00 * lxz + k01 * lzz
            a10 -= k10 * lxx + k11 * lxz
            a11 -= k10 * lxz + k11 * lzz
            r0 -= k00 * g[i - 1, 0] + k01 * g[i - 1, 1]
            r1 -= k10 * g[i - 1, 0] + k11 * g[i - 1, 1]
        det = a00 * a11 - a01 * a10
        w_inv[i, 0, 0], w_inv[i, 0, 1] = a11 / det, -a01 / det
        w_inv[i, 1, 0], w_inv[i, 1, 1] = -a10 / det, a00 / det
        g[i, 0], g[i, 1] = r0, r1
    next_x, next_z = 0.0, 0.0
    for i in range(top - 1, 0, -1):
        r0, r1 = g[i, 0], g[i, 1]
        if i < top - 1:  # subtract the upper block of i times v_{i+1}
            dxu, dzu = rx[i + 1] - rx[i], rz[i + 1] - rz[i]
            cu = dt * axial_damping[i] / (dxu * dxu + dzu * dzu)
            uxx, uxz, uzz = coupling[i] - cu * dxu * dxu, -cu * dxu * dzu, -cu * dzu * dzu
            r0 -= uxx * next_x + uxz * next_z
            r1 -= uxz * next_x + uzz * next_z
        vx[i] = w_inv[i, 0, 0] * r0 + w_inv[i, 0, 1] * r1
        vz[i] = w_inv[i, 1, 0] * r0 + w_inv[i, 1, 1] * r1
        next_x, next_z = vx[i], vz[i]
