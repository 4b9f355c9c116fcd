"""The implicit half of the IMEX coupled step: riser axial springs and dashpots, trapezoidal.

See ``docs/theory.md#coupled-integrator``. Over a step ``H`` the riser's axial element
forces (springs on the actual node distance, stiffness-proportional dashpots) are averaged
between the start and the end of the step (trapezoidal rule), linearised about the start::

    F_ax(n+1) ~ F_ax(n) - K dr - C dv,   dr = H v_n + (H/2) dv   (free degrees of freedom)
    [M + (H/2) C + (H^2/4) K] dv = H (F_slow + F_ax(n)) - (H/2) (K dr0 + C dv0) + H e F_top

``K = sum_j k_j t t^T + (T_j / l_j)(I - t t^T)`` (material and geometric stiffness of element
j, ``k_j = EA_j / l0_j``), ``C = sum_j c_j t t^T``, ``M`` the node masses with the normal added
mass. ``dr0`` / ``dv0`` are the known parts: ``H v_n`` for free degrees of freedom, the
prescribed displacement and velocity change for the top node's horizontal motion (moved
with the platform). The matrix is block-tridiagonal (2x2 blocks, nodes 1..N; node 0 is
fixed, node N has its vertical degree of freedom only) and is factorised every step with
the block Thomas algorithm. A second back substitution gives ``S^-1 e`` for the unit load
``e`` on the tension ring, so the ring's vertical velocity responds to the tensioner's
friction ``F`` as ``u = u_free + H w F`` with the Delassus scalar ``w = e^T S^-1 e``: the
stick/slip step is the one-degree-of-freedom Moreau step with the effective mass ``1 / w``.
For a linear system the scheme is the trapezoidal rule: unconditionally stable, no
numerical damping, period error ``(omega H)^2 / 12``.
"""

from __future__ import annotations

from numba import njit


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
    free_bottom=False,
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
    then ``dvz[0]``, ``unit_z[0]`` are its entries.
    """
    n = vx.size - 1
    _add_known_motion(
        h, vx, vz, tangent_x, tangent_z, length, tension, stiffness, damping,
        rhs_x, rhs_z, top_dx, top_dvx, work, free_bottom,
    )  # fmt: skip
    first = 0 if free_bottom else 1
    _eliminate_forward(tangent_x, tangent_z, node_mass, added_mass, rhs_x, rhs_z, work, first)
    _substitute_back(work, first, dvx, dvz, unit_x, unit_z)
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


@njit(cache=True, error_model="numpy")
def _eliminate_forward(tangent_x, tangent_z, node_mass, added_mass, rhs_x, rhs_z, work, first):
    """Forward elimination of the block Thomas algorithm over nodes ``first..N`` (2x2 blocks:
    node masses with the normal added mass, and the elements' ``S`` blocks in ``work``)."""
    n = node_mass.size - 1
    # block Thomas over nodes 1..n; work columns: 0-3 inverse of the reduced diagonal,
    # 4-7 upper block S_{i,i+1}, 8-9 reduced right side, 12-14 element j's S block
    for i in range(first, n + 1):
        if i > 0:
            sb_xx, sb_xz, sb_zz = work[i - 1, 12], work[i - 1, 13], work[i - 1, 14]
            tx = tangent_x[i - 1]
            tz = tangent_z[i - 1]
        else:  # the free bottom node: no element below
            sb_xx, sb_xz, sb_zz = 0.0, 0.0, 0.0
            tx, tz = 0.0, 0.0
        if i < n:
            tx += tangent_x[i]
            tz += tangent_z[i]
            sa_xx, sa_xz, sa_zz = work[i, 12], work[i, 13], work[i, 14]
        else:
            sa_xx, sa_xz, sa_zz = 0.0, 0.0, 0.0
        norm2 = tx * tx + tz * tz
        m, ma = node_mass[i], added_mass[i]
        d00 = m + ma * (1.0 - tx * tx / norm2) + sb_xx + sa_xx
        d01 = -ma * tx * tz / norm2 + sb_xz + sa_xz
        d11 = m + ma * (1.0 - tz * tz / norm2) + sb_zz + sa_zz
        d10 = d01
        b0, b1 = rhs_x[i], rhs_z[i]
        # lower block L_i = S_{i,i-1} = -S_below; at the top node its horizontal row is 0
        l00, l01, l10, l11 = -sb_xx, -sb_xz, -sb_xz, -sb_zz
        if i == n or i == 0:  # horizontal motion prescribed: trivial first row and column
            d00, d01, d10 = 1.0, 0.0, 0.0
            l00, l01 = 0.0, 0.0
            b0 = 0.0
        if i > first:
            p = i - 1
            i00, i01, i10, i11 = work[p, 0], work[p, 1], work[p, 2], work[p, 3]
            u00, u01, u10, u11 = work[p, 4], work[p, 5], work[p, 6], work[p, 7]
            # G = L D'^-1
            g00 = l00 * i00 + l01 * i10
            g01 = l00 * i01 + l01 * i11
            g10 = l10 * i00 + l11 * i10
            g11 = l10 * i01 + l11 * i11
            d00 -= g00 * u00 + g01 * u10
            d01 -= g00 * u01 + g01 * u11
            d10 -= g10 * u00 + g11 * u10
            d11 -= g10 * u01 + g11 * u11
            b0 -= g00 * work[p, 8] + g01 * work[p, 9]
            b1 -= g10 * work[p, 8] + g11 * work[p, 9]
        det = d00 * d11 - d01 * d10
        work[i, 0], work[i, 1] = d11 / det, -d01 / det
        work[i, 2], work[i, 3] = -d10 / det, d00 / det
        # upper block U_i = S_{i,i+1} = -S_above; towards the top node its first column is 0
        work[i, 4], work[i, 5] = -sa_xx, -sa_xz
        work[i, 6], work[i, 7] = -sa_xz, -sa_zz
        if i == n - 1:
            work[i, 4], work[i, 6] = 0.0, 0.0
        if i == 0:  # the bottom node's horizontal row is trivial
            work[i, 4], work[i, 5] = 0.0, 0.0
        work[i, 8], work[i, 9] = b0, b1


@njit(cache=True, error_model="numpy")
def _substitute_back(work, first, dvx, dvz, unit_x, unit_z):
    """Back substitution of the block Thomas algorithm, for the right side (``dv``) and for a
    unit vertical load on the top node (``S^-1 e``)."""
    n = dvx.size - 1
    # back substitution for the right side and for the unit ring load
    next_x, next_z, next_ux, next_uz = 0.0, 0.0, 0.0, 0.0
    for i in range(n, first - 1, -1):
        r0, r1 = work[i, 8], work[i, 9]
        e0, e1 = 0.0, 1.0 if i == n else 0.0
        if i < n:
            r0 -= work[i, 4] * next_x + work[i, 5] * next_z
            r1 -= work[i, 6] * next_x + work[i, 7] * next_z
            e0 -= work[i, 4] * next_ux + work[i, 5] * next_uz
            e1 -= work[i, 6] * next_ux + work[i, 7] * next_uz
        next_x = work[i, 0] * r0 + work[i, 1] * r1
        next_z = work[i, 2] * r0 + work[i, 3] * r1
        next_ux = work[i, 0] * e0 + work[i, 1] * e1
        next_uz = work[i, 2] * e0 + work[i, 3] * e1
        dvx[i], dvz[i], unit_x[i], unit_z[i] = next_x, next_z, next_ux, next_uz
