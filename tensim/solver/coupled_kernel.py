"""Compiled time loop of the coupled system
(docs/theory.md#coupled-integrator), built from the assembled models.

One fixed step ``dt`` of symplectic (semi-implicit) Euler for every mechanical degree of
freedom, with the tensioner friction implicit (docs/theory.md#stick-slip-and-the-moreau-step):

1. loads at ``t_k`` from the state at ``t_k``: platform (excitation, hydrostatics, radiation
   state-space output, hull drag, damping matrices, mooring tables, the tensioner's reaction
   ``-T_k`` and the riser's horizontal reaction at the connection point); riser (axial,
   bending, structural damping, submerged weight, Morison with relative velocity);
2. platform: ``v += dt (M + A_inf)^-1 F``, ``x += dt v``, radiation states by the exact
   zero-order-hold step ``z = Phi z + Gamma v``;
3. riser: interior nodes ``v += dt M_i^-1 f_i``, ``r += dt v``; wellhead fixed; top node
   moved horizontally with the platform's connection point and vertically by the Moreau
   step of :func:`tensim.solver.stick_slip.riser_top_step` (gas and end stop explicit at
   ``s_k``, friction implicit at the end-of-step stroke rate);
4. statistics on every step inside the window (docs/theory.md#statistics), with the continuous-time
   tension extreme ``n F_hyd +- B`` added at each stick onset; channels every ``stride``.

Stroke ``s = s_ref + (z_conn - z_top) - rd_ref``. Small-angle platform kinematics for the
connection point (the hydrodynamics are linear). The same function runs uncompiled
(``run_kernel.py_func``) as the plain-Python path of the tests.
"""

from __future__ import annotations

import math

import numpy as np

from tensim.jit import compiled_entry
from tensim.physics.mooring import mooring_force_into
from tensim.physics.riser import element_tension, internal_forces_into, tension_of_element
from tensim.physics.riser_angles import flex_joint_angles
from tensim.physics.riser_hydro import hydro_loads_into
from tensim.physics.tensioner import end_stop_raw
from tensim.physics.tensioner_friction import static_friction_bound_raw
from tensim.solver.coupled_platform import connection_loads_into
from tensim.solver.cylinders import friction_parts, gas_force, gas_volume_lost
from tensim.solver.euler_axial import implicit_axial_damping
from tensim.solver.loop_statistics import (
    END_TENSION_HISTORY,
    accumulate_statistics,
    end_tension_extremes,
    minmax,
)
from tensim.solver.loop_tables import interp_rows, radiation_step
from tensim.solver.platform_kernel import _loads
from tensim.solver.stick_slip import ring_step

# Sampled scalar channels (columns of ``scalars``), in this order.
SCALARS = (
    "stroke",
    "stroke_rate",
    "tension",
    "riser_top_tension",
    "hydraulic_force",
    "friction_stribeck",
    "friction_viscous",
    "friction_pressure",
    "end_stop_force",
    "relative_displacement",
    "riser_top_z",
    "riser_bottom_tension",
    "flex_joint_angle_upper",
    "flex_joint_angle_lower",
)
# Accumulators of ``stats``.
STATS = (
    "tension_min",
    "tension_max",
    "tension_sum",
    "tension_sumsq",
    "count",
    "stroke_min",
    "stroke_max",
    "rd_min",
    "rd_max",
    "top_tension_min",
    "top_tension_max",
    "bottom_tension_min",
    "bottom_tension_max",
    "mooring_tension_max",
    "flex_upper_max",
    "flex_lower_max",
    "first_half_min",
    "first_half_max",
    "second_half_min",
    "second_half_max",
    "net_work",
    "friction_work",
    "stuck_steps",
    "stroke_sum",
    "stroke_sumsq",
    "top_angle_min",
    "top_angle_max",
    "energy_time",
    "stick_events",
    "end_stop_events",
    "work_excitation",
    "work_radiation",
    "work_hull_drag",
    "work_riser_hydro",
    "work_structural_damping",
)
STAT = {name: i for i, name in enumerate(STATS)}
# Status codes returned by the kernel.
OK, NOT_FINITE, GAS_VOLUME, END_STOP_TRAVEL, MOORING_TABLE = 0, 1, 2, 3, 4


@compiled_entry
def run_kernel(
    n_steps,
    dt,
    stride,
    i_stats,
    i_energy,
    i_half,
    inv,
    stiffness,
    fconst,
    blin,
    bquad,
    pos,
    area,
    cd,
    mask,
    rho,
    phi,
    gamma,
    cr,
    block_start,
    block_in,
    block_out,
    exc,
    ufl,
    half_dt,
    x_platform,
    connection,
    d,
    has_mooring,
    fairleads,
    anchors,
    type_index,
    knots_x,
    knots_z,
    coef_h,
    coef_v,
    bounds,
    rest_length,
    ea,
    axial_damping,
    bend_stiffness,
    bend_damping,
    added_mass,
    node_mass,
    mass_coupling,
    node_weight,
    diameter,
    wet_length,
    cd_r,
    ca_r,
    cdax_r,
    fluid,
    load_dt,
    rx,
    rz,
    gas,
    linear,
    f_lin,
    k_lin,
    s_lin,
    n_active,
    fs,
    fc,
    vl,
    kv,
    av,
    stribeck,
    viscous,
    pressure,
    limit,
    es_k,
    es_c,
    travel,
    s_ref,
    rd_ref,
    cyl_x,
    cyl_y,
    active,
    rd_ref_cyl,
    s_start_cyl,
    out_platform,
    scalars,
    out_mooring,
    out_tension,
    out_moment,
    out_cylinder,
    stats,
    events,
    stop_events,
):
    """The coupled loop (module docstring). Returns (status, step, detail)."""
    nn = rx.size
    top = nn - 1
    x = x_platform.copy()
    v = np.zeros(6)
    zr = np.zeros(phi.shape[0])
    zwork = np.zeros(phi.shape[0])
    vx = np.zeros(nn)
    vz = np.zeros(nn)
    fx = np.zeros(nn)
    fz = np.zeros(nn)
    theta = np.zeros(nn)
    theta_rate = np.zeros(nn)
    no_damping = np.zeros(nn - 1)
    kin = np.zeros((nn, 4))
    fexc = np.zeros(6)
    uhull = np.zeros((ufl.shape[1], 3))
    w_inv = np.zeros((nn, 2, 2))
    g_work = np.zeros((nn, 2))
    end_history = np.zeros(END_TENSION_HISTORY)
    f_moor = np.zeros(6)
    f_hull = np.zeros(6)
    f_rad = np.zeros(6)
    hx = np.zeros(nn)
    hz = np.zeros(nn)
    v_old = np.zeros(6)
    vx_old = np.zeros(nn)
    vz_old = np.zeros(nn)
    moor_t = np.zeros(fairleads.shape[0])
    spline_work = np.zeros((9, 4))
    cx, cy, cz = connection[0], connection[1], connection[2]
    n_cyl = cyl_x.size
    bound = static_friction_bound_raw(1.0, fs, stribeck, pressure)  # one cylinder at rest
    s_cyl = s_start_cyl.copy()
    rate_cyl = np.zeros(n_cyl)
    stuck_cyl = np.zeros(n_cyl, dtype=np.bool_)
    prev_rate = np.zeros(n_cyl)
    prev_stuck = np.zeros(n_cyl, dtype=np.bool_)
    fric_cyl = np.zeros(n_cyl)
    hyd_cyl = np.zeros(n_cyl)
    tens_cyl = np.zeros(n_cyl)
    vconn_cyl = np.zeros(n_cyl)
    ring_work = np.zeros(3 * n_cyl)
    for k in range(n_cyl):
        if active[k]:
            hyd_cyl[k] = gas_force(s_cyl[k], gas, linear, f_lin, k_lin, s_lin)
            tens_cyl[k] = hyd_cyl[k]
    stroke = s_ref + (x[2] + x[3] * cy - x[4] * cx + cz - rz[top]) - rd_ref
    rate = 0.0
    any_stuck = False
    n_events = 0
    n_stop = 0
    in_contact = False
    onset_tension = 0.0
    last_stuck_tension = 0.0
    onset_time = 0.0
    hyd_force = np.sum(hyd_cyl)
    tension = hyd_force
    friction = 0.0
    for step in range(n_steps + 1):
        t = step * dt
        # ---- loads at t from the state at t ----
        tilt = x[4] * d[0] - x[3] * d[1]
        top_axis = 0.5 * math.pi - tilt
        internal_forces_into(
            rx,
            rz,
            vx,
            vz,
            rest_length,
            ea,
            no_damping,
            bend_stiffness,
            bend_damping,
            0.5 * math.pi,
            top_axis,
            fx,
            fz,
            theta,
            theta_rate,
        )
        interp_rows(fluid, t / load_dt, kin)
        for i in range(nn):
            hx[i] = -fx[i]
            hz[i] = -fz[i]
        hydro_loads_into(rx, rz, vx, vz, kin, diameter, wet_length, cd_r, ca_r, cdax_r, rho, fx, fz)
        for i in range(nn):
            hx[i] += fx[i]
            hz[i] += fz[i]
        # riser observables of this state (effective tension includes the dashpot)
        bottom_t = tension_of_element(rx, rz, vx, vz, rest_length, ea, axial_damping, 0)
        top_t = tension_of_element(rx, rz, vx, vz, rest_length, ea, axial_damping, top - 1)
        dxt, dzt = rx[top] - rx[top - 1], rz[top] - rz[top - 1]
        lt = math.sqrt(dxt * dxt + dzt * dzt)
        top_angle, flex_upper, flex_lower = flex_joint_angles(  # docs/theory.md#flex-joint-angles
            rx, rz, rest_length, bend_stiffness, top_t, bottom_t, tilt
        )
        z_conn = x[2] + x[3] * cy - x[4] * cx + cz
        rd = z_conn - rz[top]
        if has_mooring:
            moor_status = mooring_force_into(
                x,
                fairleads,
                anchors,
                type_index,
                knots_x,
                knots_z,
                coef_h,
                coef_v,
                bounds,
                f_moor,
                moor_t,
                spline_work,
            )
            if moor_status >= 0:
                return MOORING_TABLE, step, float(moor_status)
        # ---- output sample and statistics of the state at t ----
        if step % stride == 0:
            j = step // stride
            out_platform[j] = x
            es, fa, fb, fcp = 0.0, 0.0, 0.0, 0.0
            for k in range(n_cyl):
                out_cylinder[j, k] = s_cyl[k] if active[k] else np.nan
                if active[k]:
                    es += end_stop_raw(s_cyl[k], rate_cyl[k], limit, es_k, es_c)
                    a, b, c = friction_parts(
                        fric_cyl[k],
                        rate_cyl[k],
                        stuck_cyl[k],
                        fs,
                        fc,
                        vl,
                        kv,
                        av,
                        stribeck,
                        viscous,
                        pressure,
                    )
                    fa, fb, fcp = fa + a, fb + b, fcp + c
            row = scalars[j]
            row[0], row[1], row[2], row[3] = stroke, rate, tension, top_t
            row[4], row[5], row[6], row[7] = hyd_force - es, fa, fb, fcp
            row[8], row[9], row[10], row[11] = es, rd, rz[top], bottom_t
            row[12], row[13] = flex_upper, flex_lower
            out_mooring[j] = moor_t
            for e in range(nn):
                out_moment[j, e] = bend_stiffness[e] * theta[e]
            out_tension[j] = element_tension(rx, rz, vx, vz, rest_length, ea, axial_damping)
        end_tension_extremes(stats, end_history, 0, top_t, bottom_t, step - 1 >= i_stats)
        if step >= i_stats:
            accumulate_statistics(
                stats,
                step < i_half,
                tension,
                stroke,
                rd,
                moor_t,
                flex_upper,
                flex_lower,
                top_angle,
                stuck_cyl,
                active,
                n_active,
            )
        if step == n_steps:
            break
        # ---- platform step ----
        h = t / half_dt
        interp_rows(exc, h, fexc)
        interp_rows(ufl, h, uhull)
        f = _loads(x, v, fexc, uhull, stiffness, fconst, blin, bquad, pos, area, cd, mask, rho)
        for k in range(6):
            restoring = 0.0
            for m in range(6):
                restoring += stiffness[k, m] * x[m]
            f_hull[k] = f[k] - fexc[k] - fconst[k] + restoring
            f[k] += f_moor[k]
        connection_loads_into(f, fx[top], tension, d, connection, tens_cyl, cyl_x, cyl_y)
        for k in range(6):
            f_rad[k] = -f[k]
        radiation_step(phi, gamma, cr, block_start, block_in, block_out, zr, zwork, v, f)
        for k in range(6):
            f_rad[k] += f[k]
        for k in range(6):
            v_old[k] = v[k]
            acc = 0.0
            for m in range(6):
                acc += inv[k, m] * f[m]
            v[k] += dt * acc
        for k in range(6):
            x[k] += dt * v[k]
        # ---- riser step: interior nodes, axial dashpots implicit ----
        for i in range(nn):
            vx_old[i] = vx[i]
            vz_old[i] = vz[i]
        for i in range(1, top):
            fz[i] -= node_weight[i]
        gxp = x[0] + x[4] * cz - x[5] * cy + cx  # the top node follows the platform
        gyp = x[1] + x[5] * cx - x[3] * cz + cy
        new_top_x = d[0] * gxp + d[1] * gyp
        implicit_axial_damping(
            vx, vz, rx, rz, fx, fz, dt, node_mass, added_mass, axial_damping,
            mass_coupling, (new_top_x - rx[top]) / dt, w_inv, g_work,
        )  # fmt: skip
        for i in range(1, top):
            rx[i] += dt * vx[i]
            rz[i] += dt * vz[i]
        # ---- top node: horizontal with the platform, vertical through the tensioner ----
        v_conn = v[2] + v[3] * cy - v[4] * cx
        hyd_force = 0.0
        for k in range(n_cyl):
            vconn_cyl[k] = v[2] + v[3] * cyl_y[k] - v[4] * cyl_x[k]
            hyd_cyl[k] = 0.0
            if active[k]:
                hyd_cyl[k] = gas_force(s_cyl[k], gas, linear, f_lin, k_lin, s_lin) + end_stop_raw(
                    s_cyl[k], rate_cyl[k], limit, es_k, es_c
                )
                hyd_force += hyd_cyl[k]
            prev_rate[k] = rate_cyl[k]
            prev_stuck[k] = stuck_cyl[k]
        damp_top = (
            axial_damping[top - 1]
            * ((vx[top] - vx[top - 1]) * dxt + (vz[top] - vz[top - 1]) * dzt)
            / (lt * lt)
        )
        other = fz[top] - node_weight[top] - damp_top * dzt
        vx[top] = (new_top_x - rx[top]) / dt
        rx[top] = new_top_x
        was_stuck = any_stuck
        vz[top] = ring_step(
            node_mass[top],
            dt,
            vz[top],
            vconn_cyl,
            other,
            hyd_cyl,
            active,
            fs,
            fc,
            vl,
            kv,
            av,
            stribeck,
            viscous,
            pressure,
            fric_cyl,
            rate_cyl,
            stuck_cyl,
            ring_work,
        )
        rz[top] += dt * vz[top]
        friction = 0.0
        any_stuck = False
        onset_shift = 0.0
        newly_stuck = False
        for k in range(n_cyl):
            tens_cyl[k] = hyd_cyl[k] + fric_cyl[k] if active[k] else 0.0
            friction += fric_cyl[k]
            if active[k] and stuck_cyl[k]:
                any_stuck = True
                if not prev_stuck[k] and prev_rate[k] != 0.0:
                    # continuous-time limit at the onset: this cylinder's friction at +-B1
                    newly_stuck = True
                    onset_shift += math.copysign(bound, prev_rate[k]) - fric_cyl[k]
            s_cyl[k] = (
                s_ref + (x[2] + x[3] * cyl_y[k] - x[4] * cyl_x[k] + cz - rz[top]) - rd_ref_cyl[k]
            )
        tension = hyd_force + friction
        z_conn = x[2] + x[3] * cy - x[4] * cx + cz
        stroke = s_ref + (z_conn - rz[top]) - rd_ref
        rate = v_conn - vz[top]
        # ---- events and energy (step k -> k+1 belongs to the window if k+1 >= i_stats) ----
        if step + 1 >= i_stats:
            if newly_stuck:
                onset_tension = tension + onset_shift
                onset_time = t + dt
                minmax(stats, 0, onset_tension)
                minmax(stats, 16 if step + 1 < i_half else 18, onset_tension)
                stats[28] += 1.0
            if was_stuck and not any_stuck and n_events < events.shape[0] and onset_time > 0.0:
                events[n_events, 0] = onset_time
                events[n_events, 1] = onset_tension
                events[n_events, 2] = t
                events[n_events, 3] = last_stuck_tension
                n_events += 1
            if any_stuck:
                last_stuck_tension = tension
        if step + 1 > i_energy:
            for k in range(n_cyl):
                stats[20] += tens_cyl[k] * rate_cyl[k] * dt
                stats[21] += fric_cyl[k] * rate_cyl[k] * dt
            stats[27] += dt
            # work of the loads over the step with the mid-step velocity (v_k + v_k+1) / 2:
            # the second-order quadrature of int F . v dt (F_k . v_k or F_k . v_k+1 alone
            # are first order and miss the balance by about 3 omega dt)
            for k in range(6):
                mid = 0.5 * (v[k] + v_old[k]) * dt
                stats[30] += fexc[k] * mid
                stats[31] += f_rad[k] * mid
                stats[32] += f_hull[k] * mid
            for i in range(1, nn):
                stats[33] += 0.5 * (hx[i] * (vx[i] + vx_old[i]) + hz[i] * (vz[i] + vz_old[i])) * dt
            damping_power = 0.0
            for e in range(nn - 1):
                ddx, ddz = rx[e + 1] - rx[e], rz[e + 1] - rz[e]
                stretch = ((vx[e + 1] - vx[e]) * ddx + (vz[e + 1] - vz[e]) * ddz) / math.sqrt(
                    ddx * ddx + ddz * ddz
                )
                damping_power += axial_damping[e] * stretch * stretch
            for e in range(nn):
                damping_power += bend_damping[e] * theta_rate[e] * theta_rate[e]
            stats[34] += damping_power * dt
        extreme = 0.0  # the stroke of the cylinder farthest out
        for k in range(n_cyl):
            if active[k] and abs(s_cyl[k]) > abs(extreme):
                extreme = s_cyl[k]
        contact = abs(extreme) > limit
        stop_force = 0.0
        for k in range(n_cyl):
            if active[k]:
                stop_force += end_stop_raw(s_cyl[k], rate_cyl[k], limit, es_k, es_c)
        if contact and not in_contact and n_stop < stop_events.shape[0]:
            stop_events[n_stop, 0] = t + dt
            stop_events[n_stop, 1] = extreme
            stop_events[n_stop, 2] = stop_force
            n_stop += 1
            stats[29] += 1.0
        elif contact and n_stop > 0:
            if abs(extreme) > abs(stop_events[n_stop - 1, 1]):
                stop_events[n_stop - 1, 1] = extreme
            if abs(stop_force) > abs(stop_events[n_stop - 1, 2]):
                stop_events[n_stop - 1, 2] = stop_force
        in_contact = contact
        # ---- failure checks ----
        if not (math.isfinite(stroke) and math.isfinite(x[2]) and math.isfinite(rz[top // 2])):
            return NOT_FINITE, step + 1, stroke
        if gas_volume_lost(extreme, gas):
            return GAS_VOLUME, step + 1, extreme
        if abs(extreme) > limit + travel:
            return END_STOP_TRAVEL, step + 1, extreme
    return OK, n_steps, float(n_events)
