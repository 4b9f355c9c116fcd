"""The bending springs' part of the implicit imex solve (docs/theory.md#coupled-integrator).

The bending moments ``M_i = k_i theta_i + c_i dtheta_i/dt`` are evaluated explicitly at the
predicted mid-step state ``r_p = r_n + (H/2) v_n`` (:func:`tensim.solver.imex_riser.slow_riser_loads`);
the increment of the step is implicit through their tangent at ``r_p``::

    F_b(r_mid, v_mid) ~ F_b(r_p, v_n) - K_b (H/4) dv - C_b dv / 2,
    K_b = sum_i k_i g_i g_i^T,   C_b = sum_i c_i g_i g_i^T,   g_i = d theta_i / d r,

(the Gauss-Newton tangent of the energy ``sum 1/2 k theta^2``; the dropped term
``k theta d2theta/dr2`` is of relative size ``theta``, about 1e-3), so the step adds
``(H/2) C_b + (H^2/4) K_b`` to the implicit matrix: the trapezoidal rule for the bending
springs, unconditionally stable without numerical damping, with the time step no longer set
by the shortest element. ``g_i`` has entries ``a_{i-1}`` on node i-1, ``-a_{i-1} - a_i``
on node i and ``a_i`` on node i+1, ``a_j = (-dz_j, dx_j) / l_j^2`` (``d phi_j / d r_{j+1}``).
The top node's horizontal motion is prescribed: its known displacement and velocity change
over the step enter the right side.
"""

from __future__ import annotations

from numba import njit

from tensim.solver.band_ldl import add_entry


@njit(cache=True, error_model="numpy")
def _element_normal(x, z, j):
    """``a_j = d phi_j / d r_{j+1} = (-dz_j, dx_j) / l_j^2`` [1/m] of element j."""
    dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
    l2 = dx * dx + dz * dz
    return -dz / l2, dx / l2


@njit(cache=True, error_model="numpy")
def _gradient(x, z, i):
    """``d theta_i / d r`` on the degrees of freedom ``2(i-1) .. 2(i+1)+1`` [1/m]."""
    n = x.size - 1
    bx, bz, ax, az = 0.0, 0.0, 0.0, 0.0
    if i > 0:
        bx, bz = _element_normal(x, z, i - 1)
    if i < n:
        ax, az = _element_normal(x, z, i)
    return (bx, bz, -bx - ax, -bz - az, ax, az)


@njit(cache=True, error_model="numpy")
def add_bending_tangent(h, x, z, vx_top, top_dx, top_dvx, stiffness, damping, a, rhs):
    """``(H/2) C_b + (H^2/4) K_b`` added into the banded matrix ``a`` and the prescribed top
    motion's terms into the interleaved right side column ``rhs`` of ``a`` [N s].

    ``x``, ``z`` (N+1,): the predicted mid-step node positions [m] where the explicit moments
    are taken; ``stiffness`` [N m/rad], ``damping`` [N m s/rad] (N+1,): the rotational springs
    and dashpots. ``vx_top`` [m/s]: the top node's horizontal velocity at the start of the
    step, ``top_dx`` [m] / ``top_dvx`` [m/s] its prescribed displacement and velocity change:
    its mid-step position differs from the predicted one by ``(top_dx - H vx_top) / 2`` and
    its mid-step velocity from ``vx_top`` by ``top_dvx / 2``.
    """
    n = x.size - 1
    ndof = 2 * (n + 1)
    shift = 0.5 * (top_dx - h * vx_top)
    top_x = 2 * n
    for i in range(n + 1):
        g = _gradient(x, z, i)
        base = 2 * (i - 1)
        q = 0.5 * h * damping[i] + 0.25 * h * h * stiffness[i]
        top = top_x - base  # the top node's horizontal entry in g, if any
        known = 0.0
        if 0 <= top < 6:
            known = h * (stiffness[i] * shift + damping[i] * 0.5 * top_dvx) * g[top]
        for r in range(6):
            dof_r = base + r
            if dof_r < 0 or dof_r >= ndof:
                continue
            a[dof_r, rhs] -= known * g[r]
            for s in range(r, 6):
                dof_s = base + s
                if dof_s < ndof:
                    add_entry(a, dof_r, dof_s, q * g[r] * g[s])
