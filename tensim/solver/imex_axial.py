"""The implicit half of the IMEX coupled step: riser axial springs and dashpots, trapezoidal
(and the bending springs' implicit factor, :mod:`tensim.solver.imex_bending`).

See ``docs/theory.md#coupled-integrator``. Over a step ``H`` the riser's axial element
forces (springs on the actual node distance, stiffness-proportional dashpots) are averaged
between the start and the end of the step (trapezoidal rule), linearised about the start::

    F_ax(n+1) ~ F_ax(n) - K dr - C dv,   dr = H v_n + (H/2) dv   (free degrees of freedom)
    [M + (H/2) C + (H^2/4) K] dv = H (F_slow + F_ax(n)) - (H/2) (K dr0 + C dv0) + H e F_top

``K = sum_j k_j t t^T + (T_j / l_j)(I - t t^T)`` (material and geometric stiffness of element
j, ``k_j = EA_j / l0_j``), ``C = sum_j c_j t t^T``, ``M`` the node masses with the normal added
mass. ``dr0`` / ``dv0`` are the known parts: ``H v_n`` for free degrees of freedom, the
prescribed displacement and velocity change for the top node's horizontal motion (moved
with the platform). The bending springs' implicit part is a factor of the step matrix that
filters the lateral right sides first (:mod:`tensim.solver.imex_bending`). The matrix is
block-tridiagonal (2x2 blocks, nodes 1..N; node 0 is
fixed, node N has its vertical degree of freedom only) and is factorised every step with
the block Thomas algorithm. A second back substitution gives ``S^-1 e`` for the unit load
``e`` on the tension ring, so the ring's vertical velocity responds to the tensioner's
friction ``F`` as ``u = u_free + H w F`` with the Delassus scalar ``w = e^T S^-1 e``: the
stick/slip step is the one-degree-of-freedom Moreau step with the effective mass ``1 / w``.
For a linear system the scheme is the trapezoidal rule: unconditionally stable, no
numerical damping, period error ``(omega H)^2 / 12``.
"""

from __future__ import annotations

from tensim.jit import compiled_helper
from tensim.solver.imex_bending import BENDING_MARGIN, add_known_top_motion


@compiled_helper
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


@compiled_helper
def implicit_axial_solve(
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
    bend_stiffness,
    bend_damping,
    mass_coupling,
    margin_step,
):
    """Velocity changes ``dv`` (N+1,) x 2 of one step and the ring's response ``S^-1 e``.

    ``rhs_x``, ``rhs_z`` (N+1,) hold ``H (F_slow + F_ax(n))`` [N s] on entry (the ring's
    vertical entry includes ``H`` times the tensioner's hydraulic force); the known-motion
    terms are added here. Element arrays (N,) come from
    :func:`tensim.physics.riser.axial_forces_into` at the start of the step;
    ``stiffness`` = EA/l0 [N/m], ``damping`` [N s/m]. ``top_dx`` [m] / ``top_dvx`` [m/s]:
    the prescribed horizontal displacement and velocity change of the top node. Writes
    ``dv`` for the step without friction into ``dvx``, ``dvz`` and ``S^-1 e`` into
    ``unit_x``, ``unit_z`` (node 0 and the top node's horizontal entries 0); returns the
    Delassus scalar ``w`` [1/kg]. ``work`` is (N+1, 15) scratch (columns 12-14: the
    elements' ``S`` blocks). ``free_bottom``: node 0's vertical degree of freedom is free
    (a released LMRP, docs/theory.md#release-time-step; its horizontal one stays fixed), and
    then ``dvz[0]``, ``unit_z[0]`` are its entries. ``bend_stiffness``, ``bend_damping``
    (N+1, 3): the bands of the bending springs' lateral operators ``K_b`` [N/m] and ``C_b``
    [N s/m] (:mod:`tensim.solver.imex_bending`; zeros: the axial step alone).
    ``mass_coupling`` (N,) [kg]: each element's lateral mass coupling ``b_j``
    (:func:`tensim.physics.riser.lateral_mass_coupling`; zeros: lumped masses).
    ``margin_step`` [s]: the step whose bending margin the matrix carries (``h``, or for a
    sub-step of a longer step that step's, :func:`_bending_bands`).
    """
    n = vx.size - 1
    _add_known_motion(
        h, vx, vz, tangent_x, tangent_z, length, tension, stiffness, damping,
        rhs_x, rhs_z, top_dx, top_dvx, work, free_bottom,
    )  # fmt: skip
    add_known_top_motion(
        h, bend_stiffness, bend_damping, vx[n], top_dx, top_dvx, rhs_x, margin_step
    )
    # the top node's prescribed horizontal velocity change through the mass: the coupling to
    # the node below, and its own added mass's horizontal-vertical term
    rhs_x[n - 1] -= mass_coupling[n - 1] * top_dvx  # (n = 1: row 0 is the fixed node's)
    tx, tz = tangent_x[n - 1], tangent_z[n - 1]
    rhs_z[n] += added_mass[n] * tx * tz / (tx * tx + tz * tz) * top_dvx
    first = 0 if free_bottom else 1
    _eliminate_forward(
        h, tangent_x, tangent_z, node_mass, added_mass, bend_stiffness, bend_damping,
        mass_coupling, rhs_x, rhs_z, work, first, margin_step,
    )  # fmt: skip
    _substitute_back(work, first, dvx, dvz, unit_x, unit_z)
    dvx[0], unit_x[0] = 0.0, 0.0
    if not free_bottom:
        dvz[0], unit_z[0] = 0.0, 0.0
    dvx[n], unit_x[n] = 0.0, 0.0
    return unit_z[n]


@compiled_helper
def _add_known_motion(
    h, vx, vz, tangent_x, tangent_z, length, tension, stiffness, damping,
    rhs_x, rhs_z, top_dx, top_dvx, work, free_bottom,
):  # fmt: skip
    """The known-motion terms of each element added to ``rhs`` (:func:`implicit_axial_solve`),
    and the elements' ``S`` blocks stored in ``work`` columns 12-14."""
    n = vx.size - 1
    # known-motion terms: dr0 = H v (free) / top_dx (top, horizontal); dv0 = top_dvx (top)
    for j in range(n):
        s = _element_blocks(
            tangent_x[j], tangent_z[j], length[j], tension[j], stiffness[j], damping[j], h
        )
        ax, axz, az, dx_, dxz = s[3], s[4], s[5], s[6], s[7]
        work[j, 12], work[j, 13], work[j, 14] = s[0], s[1], s[2]  # S block, for the solve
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


@compiled_helper
def _node_blocks(i, n, tangent_x, tangent_z, node_mass, added_mass, work):
    """Node i's diagonal block (d00, d01, d11) without bending, and the S blocks of the
    elements below and above it (xx, xz, zz each; zeros past the ends)."""
    if i > 0:
        sb_xx, sb_xz, sb_zz = work[i - 1, 12], work[i - 1, 13], work[i - 1, 14]
        tx, tz = tangent_x[i - 1], tangent_z[i - 1]
    else:  # the free bottom node: no element below
        sb_xx, sb_xz, sb_zz = 0.0, 0.0, 0.0
        tx, tz = 0.0, 0.0
    if i < n:
        tx += tangent_x[i]
        tz += tangent_z[i]
        sa_xx, sa_xz, sa_zz = work[i, 12], work[i, 13], work[i, 14]
    else:
        sa_xx, sa_xz, sa_zz = 0.0, 0.0, 0.0
    m, ma = node_mass[i], added_mass[i]
    scale = ma / (tx * tx + tz * tz)
    d00 = m + ma - scale * tx * tx + sb_xx + sa_xx
    d01 = -scale * tx * tz + sb_xz + sa_xz
    d11 = m + ma - scale * tz * tz + sb_zz + sa_zz
    return d00, d01, d11, sb_xx, sb_xz, sb_zz, sa_xx, sa_xz, sa_zz


@compiled_helper
def _band_entries(i, n, k_coef, c_coef, bend_k, bend_c):
    """``k_coef K_b + c_coef C_b`` at node i: the diagonal, the coupling to node i-1 and i+1,
    to node i-2 and i+2 (zeros past the ends)."""
    diag = c_coef * bend_c[i, 0] + k_coef * bend_k[i, 0]
    below, above, below2, above2 = 0.0, 0.0, 0.0, 0.0
    if i > 0:
        below = c_coef * bend_c[i - 1, 1] + k_coef * bend_k[i - 1, 1]
    if i < n:
        above = c_coef * bend_c[i, 1] + k_coef * bend_k[i, 1]
    if i >= 2:
        below2 = c_coef * bend_c[i - 2, 2] + k_coef * bend_k[i - 2, 2]
    if i + 2 <= n:
        above2 = c_coef * bend_c[i, 2] + k_coef * bend_k[i, 2]
    return diag, below, above, below2, above2


@compiled_helper
def _bending_bands(i, n, h, margin_step, bend_k, bend_c):
    """The bending part of the step matrix at node i, lateral then vertical entries: the
    diagonal, the coupling to node i-1 and i+1, to node i-2 and i+2.

    Lateral ``(h/2) C_b + (h^2/4) K_b`` (the trapezoidal increment) plus the margin ``m ((H/2)
    C_b + (H^2/4) K_b)``, vertical the margin alone (:mod:`tensim.solver.imex_bending`), with
    ``H = margin_step``: for ``H = h``, ``(1 + m) A_b`` and ``m A_b``. The margin is a mass
    of the stiff bending modes; sub-steps of a step keep the step's, as a mass that changed
    at each switch of the step would pump those modes (an undamped riser did grow)."""
    ak = 0.25 * h * h + 0.25 * margin_step * margin_step * BENDING_MARGIN
    ac = 0.5 * h + 0.5 * margin_step * BENDING_MARGIN
    vk = 0.25 * margin_step * margin_step * BENDING_MARGIN
    vc = 0.5 * margin_step * BENDING_MARGIN
    diag, below, above, below2, above2 = _band_entries(i, n, ak, ac, bend_k, bend_c)
    v_diag, v_below, v_above, v_below2, v_above2 = _band_entries(i, n, vk, vc, bend_k, bend_c)
    return (
        diag, below, above, below2, above2, v_diag, v_below, v_above, v_below2, v_above2
    )  # fmt: skip


@compiled_helper
def _eliminate_forward(
    h, tangent_x, tangent_z, node_mass, added_mass, bend_k, bend_c, coupling,
    rhs_x, rhs_z, work, first, margin_step,
):  # fmt: skip
    """Forward elimination over nodes ``first..N`` of the block-pentadiagonal system (2x2
    blocks: masses with the normal added mass and the lateral coupling ``b_j`` of each
    element (``coupling``, docs/theory.md#lateral-mass), the elements' ``S`` blocks in
    ``work``, and the bending part ``A_b``, which couples node i to i+1 and i+2 with
    diagonal blocks).

    Each node's row is reduced to ``y_i + P_i y_{i+1} + Q_i y_{i+2} = c_i``: ``work`` columns
    0-3 ``P``, 4-7 ``Q``, 8-9 ``c`` for the right side, 10-11 for the unit ring load (zero
    but at node N, as the load is: nothing to eliminate); 12-14 hold the elements' ``S``
    blocks on entry.
    """
    n = node_mass.size - 1
    for i in range(first, n + 1):
        d00, d01, d11, sb_xx, sb_xz, sb_zz, sa_xx, sa_xz, sa_zz = _node_blocks(
            i, n, tangent_x, tangent_z, node_mass, added_mass, work
        )
        bd, bl, bu, bl2, bu2, vd, vl, vu, vl2, vu2 = _bending_bands(
            i, n, h, margin_step, bend_k, bend_c
        )
        b_below = coupling[i - 1] if i > 0 else 0.0
        b_above = coupling[i] if i < n else 0.0
        d00 += bd - b_below - b_above
        d11 += vd
        d10 = d01
        # blocks S_{i,i-1}, S_{i,i+1} (2x2), S_{i,i-2} = diag(wl), S_{i,i+2} = diag(wu)
        l00, l01, l10, l11 = -sb_xx + bl + b_below, -sb_xz, -sb_xz, -sb_zz + vl
        u00, u01, u10, u11 = -sa_xx + bu + b_above, -sa_xz, -sa_xz, -sa_zz + vu
        wl0, wl1, wu0, wu1 = bl2, vl2, bu2, vu2
        b0, b1 = rhs_x[i], rhs_z[i]
        if i == n or i == 0:  # horizontal motion prescribed: trivial row and column
            d00, d01, d10 = 1.0, 0.0, 0.0
            l00, l01, wl0, b0 = 0.0, 0.0, 0.0, 0.0
            u00, u01, wu0 = 0.0, 0.0, 0.0
        if i == n - 1:  # the top node's horizontal column
            u00, u10 = 0.0, 0.0
        if i == n - 2:
            wu0 = 0.0
        if i - 2 >= first:  # substitute y_{i-2} = c - P y_{i-1} - Q y_i
            p = i - 2  # diag(wl0, wl1) times the rows of P, Q, c
            l00, l01 = l00 - wl0 * work[p, 0], l01 - wl0 * work[p, 1]
            l10, l11 = l10 - wl1 * work[p, 2], l11 - wl1 * work[p, 3]
            d00, d01 = d00 - wl0 * work[p, 4], d01 - wl0 * work[p, 5]
            d10, d11 = d10 - wl1 * work[p, 6], d11 - wl1 * work[p, 7]
            b0, b1 = b0 - wl0 * work[p, 8], b1 - wl1 * work[p, 9]
        if i - 1 >= first:  # substitute y_{i-1} = c - P y_i - Q y_{i+1}
            p = i - 1
            p00, p01, p10, p11 = work[p, 0], work[p, 1], work[p, 2], work[p, 3]
            q00, q01, q10, q11 = work[p, 4], work[p, 5], work[p, 6], work[p, 7]
            d00 -= l00 * p00 + l01 * p10
            d01 -= l00 * p01 + l01 * p11
            d10 -= l10 * p00 + l11 * p10
            d11 -= l10 * p01 + l11 * p11
            u00 -= l00 * q00 + l01 * q10
            u01 -= l00 * q01 + l01 * q11
            u10 -= l10 * q00 + l11 * q10
            u11 -= l10 * q01 + l11 * q11
            c0, c1 = work[p, 8], work[p, 9]
            b0 -= l00 * c0 + l01 * c1
            b1 -= l10 * c0 + l11 * c1
        inverse_det = 1.0 / (d00 * d11 - d01 * d10)
        i00, i01 = d11 * inverse_det, -d01 * inverse_det
        i10, i11 = -d10 * inverse_det, d00 * inverse_det
        work[i, 0] = i00 * u00 + i01 * u10
        work[i, 1] = i00 * u01 + i01 * u11
        work[i, 2] = i10 * u00 + i11 * u10
        work[i, 3] = i10 * u01 + i11 * u11
        work[i, 4], work[i, 5] = i00 * wu0, i01 * wu1
        work[i, 6], work[i, 7] = i10 * wu0, i11 * wu1
        work[i, 8], work[i, 9] = i00 * b0 + i01 * b1, i10 * b0 + i11 * b1
        # the unit ring load e = (0, 1) at node N: its reduced rows are zero below N
        work[i, 10], work[i, 11] = (i01, i11) if i == n else (0.0, 0.0)


@compiled_helper
def _substitute_back(work, first, dvx, dvz, unit_x, unit_z):
    """Back substitution ``y_i = c_i - P_i y_{i+1} - Q_i y_{i+2}`` for the right side
    (``dv``) and for a unit vertical load on the top node (``S^-1 e``)."""
    n = dvx.size - 1
    x1, z1, ux1, uz1 = 0.0, 0.0, 0.0, 0.0  # node i+1
    x2, z2, ux2, uz2 = 0.0, 0.0, 0.0, 0.0  # node i+2
    for i in range(n, first - 1, -1):
        p00, p01, p10, p11 = work[i, 0], work[i, 1], work[i, 2], work[i, 3]
        q00, q01, q10, q11 = work[i, 4], work[i, 5], work[i, 6], work[i, 7]
        x = work[i, 8] - p00 * x1 - p01 * z1 - q00 * x2 - q01 * z2
        z = work[i, 9] - p10 * x1 - p11 * z1 - q10 * x2 - q11 * z2
        ux = work[i, 10] - p00 * ux1 - p01 * uz1 - q00 * ux2 - q01 * uz2
        uz = work[i, 11] - p10 * ux1 - p11 * uz1 - q10 * ux2 - q11 * uz2
        dvx[i], dvz[i], unit_x[i], unit_z[i] = x, z, ux, uz
        x2, z2, ux2, uz2 = x1, z1, ux1, uz1
        x1, z1, ux1, uz1 = x, z, ux, uz
