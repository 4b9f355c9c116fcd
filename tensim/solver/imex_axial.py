"""The implicit half of the IMEX coupled step: riser axial springs and dashpots and the
bending springs' tangent, trapezoidal.

See ``docs/theory.md#coupled-integrator``. Over a step ``H`` the riser's axial element
forces (springs on the actual node distance, stiffness-proportional dashpots) are averaged
between the start and the end of the step (trapezoidal rule), linearised about the start::

    F_ax(n+1) ~ F_ax(n) - K dr - C dv,   dr = H v_n + (H/2) dv   (free degrees of freedom)
    [M + (H/2) C + (H^2/4) K] dv = H (F_slow + F_ax(n)) - (H/2) (K dr0 + C dv0) + H e F_top

``K = sum_j k_j t t^T + (T_j / l_j)(I - t t^T)`` (material and geometric stiffness of element
j, ``k_j = EA_j / l0_j``), ``C = sum_j c_j t t^T``, ``M`` the node masses with the normal added
mass. ``dr0`` / ``dv0`` are the known parts: ``H v_n`` for free degrees of freedom, the
prescribed displacement and velocity change for the top node's horizontal motion (moved
with the platform). The bending springs add their tangent ``(H/2) C_b + (H^2/4) K_b``
(:mod:`tensim.solver.imex_bending`). The matrix is symmetric and banded on the interleaved
degrees of freedom (half-bandwidth 5; node 0 fixed, node N with its vertical degree of
freedom only) and is factorised every step (:mod:`tensim.solver.band_ldl`). A second
right side gives ``S^-1 e`` for the unit load ``e`` on the tension ring, so the ring's
vertical velocity responds to the tensioner's friction ``F`` as ``u = u_free + H w F`` with
the Delassus scalar ``w = e^T S^-1 e``: the stick/slip step is the one-degree-of-freedom
Moreau step with the effective mass ``1 / w``. For a linear system the scheme is the
trapezoidal rule: unconditionally stable, no numerical damping, period error
``(omega H)^2 / 12``.
"""

from __future__ import annotations

from numba import njit

from tensim.solver.band_ldl import BAND, factor, fix_dof, solve_two
from tensim.solver.imex_bending import add_bending_tangent

#: Columns of the work array after the band: the right side (then ``dv``) and the unit ring
#: load (then ``S^-1 e``).
RHS, UNIT = BAND + 1, BAND + 2


@njit(cache=True, error_model="numpy")
def _element_blocks(tx, tz, length, tension, k, c, h):
    """(S block, A = stiffness, D = damping) entries (xx, xz, zz) of one element."""
    g = tension / length  # geometric (string) stiffness [N/m]
    a_xx, a_xz, a_zz = (
        k * tx * tx + g * (1.0 - tx * tx),
        (k - g) * tx * tz,
        k * tz * tz + g * (1.0 - tz * tz),
    )
    d_xx, d_xz, d_zz = c * tx * tx, c * tx * tz, c * tz * tz
    q = 0.25 * h * h
    s_xx = 0.5 * h * d_xx + q * a_xx
    s_xz = 0.5 * h * d_xz + q * a_xz
    s_zz = 0.5 * h * d_zz + q * a_zz
    return s_xx, s_xz, s_zz, a_xx, a_xz, a_zz, d_xx, d_xz, d_zz


@njit(cache=True, error_model="numpy")
def implicit_riser_solve(
    h,
    vx,
    vz,
    tangent_x,
    tangent_z,
    length,
    tension,
    stiffness,
    damping,
    node_mass,
    added_mass,
    rhs_x,
    rhs_z,
    top_dx,
    top_dvx,
    dvx,
    dvz,
    unit_x,
    unit_z,
    work,
    free_bottom,
    bend_x,
    bend_z,
    bend_stiffness,
    bend_damping,
):
    """Velocity changes ``dv`` (N+1,) x 2 of one step and the ring's response ``S^-1 e``.

    ``rhs_x``, ``rhs_z`` (N+1,) hold ``H (F_slow + F_ax(n))`` [N s] on entry (the ring's
    vertical entry includes ``H`` times the tensioner's hydraulic force; the slow loads hold
    the bending moments at the predicted mid-step positions ``bend_x``, ``bend_z`` [m]); the
    known-motion terms are added here. Element arrays (N,) come from
    :func:`tensim.physics.riser.axial_forces_into` at the start of the step;
    ``stiffness`` = EA/l0 [N/m], ``damping`` [N s/m]. ``top_dx`` [m] / ``top_dvx`` [m/s]:
    the prescribed horizontal displacement and velocity change of the top node.
    ``bend_stiffness`` [N m/rad], ``bend_damping`` [N m s/rad] (N+1,): the rotational springs
    and dashpots, implicit through their tangent (:mod:`tensim.solver.imex_bending`; zeros:
    the axial part alone). Writes ``dv`` for the step without friction into ``dvx``, ``dvz``
    and ``S^-1 e`` into ``unit_x``, ``unit_z`` (node 0 and the top node's horizontal entries
    0); returns the Delassus scalar ``w`` [1/kg]. ``work`` is (2(N+1), BAND + 3) scratch.
    ``free_bottom``: node 0's vertical degree of freedom is free (a released LMRP,
    docs/theory.md#release-time-step; its horizontal one stays fixed), and then ``dvz[0]``,
    ``unit_z[0]`` are its entries.
    """
    n = vx.size - 1
    ndof = 2 * (n + 1)
    for r in range(ndof):
        for k in range(BAND + 3):
            work[r, k] = 0.0
    _add_known_motion(
        h, vx, vz, tangent_x, tangent_z, length, tension, stiffness, damping,
        rhs_x, rhs_z, top_dx, top_dvx, work, free_bottom,
    )  # fmt: skip
    _add_masses(tangent_x, tangent_z, node_mass, added_mass, rhs_x, rhs_z, work)
    add_bending_tangent(
        h, bend_x, bend_z, vx[n], top_dx, top_dvx, bend_stiffness, bend_damping, work, RHS
    )
    work[ndof - 1, UNIT] = 1.0
    for r in (0, 1, 2 * n):  # prescribed: x_0, z_0 (unless released), x_N
        if r != 1 or not free_bottom:
            fix_dof(work, ndof, r)
            work[r, RHS] = 0.0
    factor(work, ndof)
    solve_two(work, ndof, RHS, UNIT)
    for i in range(n + 1):
        dvx[i], dvz[i] = work[2 * i, RHS], work[2 * i + 1, RHS]
        unit_x[i], unit_z[i] = work[2 * i, UNIT], work[2 * i + 1, UNIT]
    dvx[0], unit_x[0] = 0.0, 0.0
    if not free_bottom:
        dvz[0], unit_z[0] = 0.0, 0.0
    dvx[n], unit_x[n] = 0.0, 0.0
    return unit_z[n]


@njit(cache=True, error_model="numpy")
def _add_known_motion(
    h, vx, vz, tangent_x, tangent_z, length, tension, stiffness, damping,
    rhs_x, rhs_z, top_dx, top_dvx, work, free_bottom,
):  # fmt: skip
    """The known-motion terms of each element added to ``rhs`` (:func:`implicit_riser_solve`),
    and the elements' ``S`` blocks added into the banded matrix ``work``."""
    n = vx.size - 1
    # known-motion terms: dr0 = H v (free) / top_dx (top, horizontal); dv0 = top_dvx (top)
    for j in range(n):
        s = _element_blocks(
            tangent_x[j], tangent_z[j], length[j], tension[j], stiffness[j], damping[j], h
        )
        ax, axz, az, dx_, dxz = s[3], s[4], s[5], s[6], s[7]
        _add_element_block(work, j, s[0], s[1], s[2])
        r0x_a = 0.0 if j == 0 else h * vx[j]
        r0z_a = h * vz[j] if (j > 0 or free_bottom) else 0.0
        r0x_b = top_dx if j + 1 == n else h * vx[j + 1]
        r0z_b = h * vz[j + 1]
        v0x_b = top_dvx if j + 1 == n else 0.0
        drx, drz = r0x_b - r0x_a, r0z_b - r0z_a
        fx = 0.5 * h * (ax * drx + axz * drz + dx_ * v0x_b)
        fz = 0.5 * h * (axz * drx + az * drz + dxz * v0x_b)
        rhs_x[j] += fx
        rhs_z[j] += fz
        rhs_x[j + 1] -= fx
        rhs_z[j + 1] -= fz


@njit(cache=True, error_model="numpy")
def _add_element_block(work, j, s_xx, s_xz, s_zz):
    """Element j's ``[[S, -S], [-S, S]]`` on nodes j, j+1 into the banded matrix."""
    a, b = 2 * j, 2 * j + 2
    for r in (a, b):
        work[r, 0] += s_xx
        work[r, 1] += s_xz
        work[r + 1, 0] += s_zz
    work[a, 2] -= s_xx
    work[a, 3] -= s_xz
    work[a + 1, 1] -= s_xz
    work[a + 1, 2] -= s_zz


@njit(cache=True, error_model="numpy")
def _add_masses(tangent_x, tangent_z, node_mass, added_mass, rhs_x, rhs_z, work):
    """Node masses with the normal added mass (normal to the mean of the adjacent elements'
    tangents) into the banded matrix, and the right sides into its ``RHS`` column."""
    n = node_mass.size - 1
    for i in range(n + 1):
        tx, tz = 0.0, 0.0
        if i > 0:
            tx += tangent_x[i - 1]
            tz += tangent_z[i - 1]
        if i < n:
            tx += tangent_x[i]
            tz += tangent_z[i]
        norm2 = tx * tx + tz * tz
        m, ma = node_mass[i], added_mass[i]
        work[2 * i, 0] += m + ma * (1.0 - tx * tx / norm2)
        work[2 * i, 1] += -ma * tx * tz / norm2
        work[2 * i + 1, 0] += m + ma * (1.0 - tz * tz / norm2)
        work[2 * i, RHS] += rhs_x[i]
        work[2 * i + 1, RHS] += rhs_z[i]
