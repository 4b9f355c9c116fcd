"""Compiled time loop of the coupled system (SPEC Sec. 7), built from the assembled models.

One fixed step ``dt`` of symplectic (semi-implicit) Euler for every mechanical degree of
freedom, with the tensioner friction implicit (SPEC Sec. 2):

1. loads at ``t_k`` from the state at ``t_k``: platform (excitation, hydrostatics, radiation
   state-space output, hull drag, damping matrices, mooring tables, the tensioner's reaction
   ``-T_k`` and the riser's horizontal reaction at the connection point); riser (axial,
   bending, structural damping, submerged weight, Morison with relative velocity);
2. platform: ``v += dt (M + A_inf)^-1 F``, ``x += dt v``, radiation states by the exact
   zero-order-hold step ``z = Phi z + Gamma v``;
3. riser: interior nodes ``v += dt M_i^-1 f_i``, ``r += dt v``; wellhead fixed; top node
   moved horizontally with the platform's connection point and vertically by the Moreau
   step of :func:`tensim.solver.connection.riser_top_step` (gas and end stop explicit at
   ``s_k``, friction implicit at the end-of-step stroke rate);
4. statistics on every step inside the window (SPEC Sec. 7), with the continuous-time
   tension extreme ``n F_hyd +- B`` added at each stick onset; channels every ``stride``.

Stroke ``s = s_ref + (z_conn - z_top) - rd_ref``. Small-angle platform kinematics for the
connection point (the hydrodynamics are linear). The same function runs uncompiled
(``run_kernel.py_func``) as the plain-Python path of the tests.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from tensim.physics.mooring import mooring_force_kernel
from tensim.physics.riser import bending_moment, hydro_loads, internal_forces
from tensim.solver.connection import riser_top_step, stick_onset_tension
from tensim.solver.platform_kernel import _loads

# Sampled scalar channels (columns of ``scalars``), in this order.
SCALARS = (
    "stroke", "stroke_rate", "tension", "riser_top_tension", "hydraulic_force",
    "friction_stribeck", "friction_viscous", "friction_pressure", "end_stop_force",
    "relative_displacement", "riser_top_z", "riser_bottom_tension", "flex_joint_angle_upper",
    "flex_joint_angle_lower",
)
# Accumulators of ``stats``.
STATS = (
    "tension_min", "tension_max", "tension_sum", "tension_sumsq", "count",
    "stroke_min", "stroke_max", "rd_min", "rd_max", "top_tension_min", "top_tension_max",
    "bottom_tension_min", "bottom_tension_max", "mooring_tension_max", "flex_upper_max",
    "flex_lower_max", "first_half_min", "first_half_max", "second_half_min",
    "second_half_max", "net_work", "friction_work", "stuck_steps", "stroke_sum",
    "stroke_sumsq", "top_angle_min", "top_angle_max", "energy_time", "stick_events",
    "end_stop_events",
)
STAT = {name: i for i, name in enumerate(STATS)}
# Status codes returned by the kernel.
OK, NOT_FINITE, GAS_VOLUME, END_STOP_TRAVEL, MOORING_TABLE = 0, 1, 2, 3, 4


@njit(cache=True)
def _interp(table: np.ndarray, position: float) -> np.ndarray:
    """Row-linear interpolation of ``table`` (n, ...) at fractional index ``position``."""
    i = int(position)
    if i >= table.shape[0] - 1:
        return table[table.shape[0] - 1].copy()
    f = position - i
    return (1.0 - f) * table[i] + f * table[i + 1]


@njit(cache=True)
def _gas_force(s, ar, ap, va0, pa0, vb0, pb0, k, linear, f_lin, k_lin, s_lin):  # noqa: ANN001, ANN202
    if linear:
        return f_lin + k_lin * (s - s_lin)
    return pa0 * ar * (1.0 - ar * s / va0) ** (-k) - pb0 * ap * (1.0 + ap * s / vb0) ** (-k)


@njit(cache=True)
def _end_stop(s, v, limit, stiffness, damping):  # noqa: ANN001, ANN202
    if s > limit:
        return max(stiffness * (s - limit) + damping * v, 0.0)
    if s < -limit:
        return min(stiffness * (s + limit) + damping * v, 0.0)
    return 0.0


@njit(cache=True)
def _friction_parts(friction, v, stuck, n, fs, fc, vl, kv, av, stribeck, viscous, pressure):  # noqa: ANN001, ANN202
    """(Stribeck, viscous, pressure) split of the friction of all cylinders [N].

    Slipping: each part of Eq. (5) at the stroke rate. Stuck: the constraint force split
    between the rest parts that are on (Stribeck Fs and pressure Fs, equal shares).
    """
    if stuck:
        parts = (1.0 if stribeck else 0.0) + (1.0 if pressure else 0.0)
        if parts == 0.0:
            return 0.0, 0.0, 0.0
        share = friction / parts
        return (share if stribeck else 0.0), 0.0, (share if pressure else 0.0)
    sign = math.copysign(1.0, v) if v != 0.0 else 0.0
    a = n * (fc + (fs - fc) * math.exp(-abs(v) / vl)) * sign if stribeck else 0.0
    b = n * kv * abs(v) ** av * sign if viscous else 0.0
    c = n * fs * sign if pressure else 0.0
    return a, b, c


@njit(cache=True)
def _minmax(stats, i_min, value):  # noqa: ANN001, ANN202
    if value < stats[i_min]:
        stats[i_min] = value
    if value > stats[i_min + 1]:
        stats[i_min + 1] = value


@njit(cache=True)
def run_kernel(  # noqa: PLR0913, PLR0915
    n_steps, dt, stride, i_stats, i_energy, i_half,
    inv, stiffness, fconst, blin, bquad, pos, area, cd, mask, rho, phi, gamma, cr, exc, ufl,
    half_dt, x_platform, connection, d,
    has_mooring, fairleads, anchors, type_index, knots_x, knots_z, coef_h, coef_v, bounds,
    rest_length, ea, axial_damping, bend_stiffness, bend_damping, inv_mass, node_mass,
    node_weight, diameter, wet_length, cd_r, ca_r, cdax_r, fluid, load_dt, rx, rz,
    gas, linear, f_lin, k_lin, s_lin, n_active, fs, fc, vl, kv, av, stribeck, viscous,
    pressure, limit, es_k, es_c, travel, s_ref, rd_ref, s_start,
    out_platform, scalars, out_mooring, out_tension, out_moment, stats, events, stop_events,
):  # noqa: ANN001, ANN201
    """The coupled loop (module docstring). Returns (status, step, detail)."""
    nn = rx.size
    top = nn - 1
    x = x_platform.copy()
    v = np.zeros(6)
    zr = np.zeros(phi.shape[0])
    vx = np.zeros(nn)
    vz = np.zeros(nn)
    cx, cy, cz = connection[0], connection[1], connection[2]
    bound = 0.0
    if stribeck:
        bound += n_active * fs
    if pressure:
        bound += n_active * fs
    tension = 0.0
    stroke = s_start
    rate = 0.0
    stuck = False
    n_events = 0
    n_stop = 0
    in_contact = False
    onset_tension = 0.0
    last_stuck_tension = 0.0
    onset_time = 0.0
    hyd_force = _gas_force(stroke, gas[0], gas[1], gas[2], gas[3], gas[4], gas[5], gas[6],
                           linear, f_lin, k_lin, s_lin) * n_active
    tension = hyd_force
    friction = 0.0
    moor_t = np.zeros(fairleads.shape[0])
    for step in range(n_steps + 1):
        t = step * dt
        # ---- loads at t from the state at t ----
        tilt = x[4] * d[0] - x[3] * d[1]
        top_axis = 0.5 * math.pi - tilt
        fint_x, fint_z = internal_forces(rx, rz, vx, vz, rest_length, ea, axial_damping,
                                         bend_stiffness, bend_damping, 0.5 * math.pi, top_axis)
        kin = _interp(fluid, t / load_dt)
        fh_x, fh_z = hydro_loads(rx, rz, vx, vz, kin[:, 0], kin[:, 1], kin[:, 2], kin[:, 3],
                                 diameter, wet_length, cd_r, ca_r, cdax_r, rho)
        # riser observables of this state
        dx0, dz0 = rx[1] - rx[0], rz[1] - rz[0]
        l0 = math.sqrt(dx0 * dx0 + dz0 * dz0)
        bottom_t = ea[0] * (l0 - rest_length[0]) / rest_length[0]
        dxt, dzt = rx[top] - rx[top - 1], rz[top] - rz[top - 1]
        lt = math.sqrt(dxt * dxt + dzt * dzt)
        top_t = ea[top - 1] * (lt - rest_length[top - 1]) / rest_length[top - 1]
        flex_lower = math.atan2(dx0, dz0)
        top_angle = math.atan2(dxt, dzt)
        flex_upper = top_angle - tilt
        z_conn = x[2] + x[3] * cy - x[4] * cx + cz
        rd = z_conn - rz[top]
        if has_mooring:
            f_moor, moor_t, moor_status = mooring_force_kernel(
                x, fairleads, anchors, type_index, knots_x, knots_z, coef_h, coef_v, bounds)
            if moor_status >= 0:
                return MOORING_TABLE, step, float(moor_status)
        else:
            f_moor = np.zeros(6)
        # ---- output sample and statistics of the state at t ----
        if step % stride == 0:
            j = step // stride
            out_platform[j] = x
            es = _end_stop(stroke, rate, limit, es_k, es_c) * n_active
            fa, fb, fcp = _friction_parts(friction, rate, stuck, n_active, fs, fc, vl, kv, av,
                                          stribeck, viscous, pressure)
            row = scalars[j]
            row[0], row[1], row[2], row[3] = stroke, rate, tension, top_t
            row[4], row[5], row[6], row[7] = hyd_force - es, fa, fb, fcp
            row[8], row[9], row[10], row[11] = es, rd, rz[top], bottom_t
            row[12], row[13] = flex_upper, flex_lower
            out_mooring[j] = moor_t
            out_moment[j] = bending_moment(rx, rz, bend_stiffness, 0.5 * math.pi, top_axis)
            for e in range(nn - 1):
                ddx, ddz = rx[e + 1] - rx[e], rz[e + 1] - rz[e]
                out_tension[j, e] = ea[e] * (math.sqrt(ddx * ddx + ddz * ddz) - rest_length[e]) \
                    / rest_length[e]
        if step >= i_stats:
            _minmax(stats, 0, tension)
            stats[2] += tension
            stats[3] += tension * tension
            stats[4] += 1.0
            _minmax(stats, 5, stroke)
            _minmax(stats, 7, rd)
            _minmax(stats, 9, top_t)
            _minmax(stats, 11, bottom_t)
            for m in range(moor_t.size):
                if moor_t[m] > stats[13]:
                    stats[13] = moor_t[m]
            stats[14] = max(stats[14], abs(flex_upper))
            stats[15] = max(stats[15], abs(flex_lower))
            _minmax(stats, 16 if step < i_half else 18, tension)
            stats[22] += 1.0 if stuck else 0.0
            stats[23] += stroke
            stats[24] += stroke * stroke
            _minmax(stats, 25, top_angle)
        if step == n_steps:
            break
        # ---- platform step ----
        h = t / half_dt
        f = _loads(x, v, _interp(exc, h), _interp(ufl, h), stiffness, fconst, blin, bquad, pos,
                   area, cd, mask, rho) - cr @ zr + f_moor
        horizontal = fint_x[top] + fh_x[top]
        fxp, fyp = horizontal * d[0], horizontal * d[1]
        f[0] += fxp
        f[1] += fyp
        f[2] -= tension
        f[3] += -tension * cy - cz * fyp
        f[4] += tension * cx + cz * fxp
        f[5] += cx * fyp - cy * fxp
        v = v + dt * (inv @ f)
        x = x + dt * v
        zr = phi @ zr + gamma @ v
        # ---- riser step: interior nodes ----
        for i in range(1, top):
            gx = fint_x[i] + fh_x[i]
            gz = fint_z[i] + fh_z[i] - node_weight[i]
            vx[i] += dt * (inv_mass[i, 0, 0] * gx + inv_mass[i, 0, 1] * gz)
            vz[i] += dt * (inv_mass[i, 1, 0] * gx + inv_mass[i, 1, 1] * gz)
            rx[i] += dt * vx[i]
            rz[i] += dt * vz[i]
        # ---- top node: horizontal with the platform, vertical through the tensioner ----
        gxp = x[0] + x[4] * cz - x[5] * cy + cx
        gyp = x[1] + x[5] * cx - x[3] * cz + cy
        new_top_x = d[0] * gxp + d[1] * gyp
        vx[top] = (new_top_x - rx[top]) / dt
        rx[top] = new_top_x
        v_conn = v[2] + v[3] * cy - v[4] * cx
        es = _end_stop(stroke, rate, limit, es_k, es_c) * n_active
        hyd_force = _gas_force(stroke, gas[0], gas[1], gas[2], gas[3], gas[4], gas[5], gas[6],
                               linear, f_lin, k_lin, s_lin) * n_active + es
        other = fint_z[top] + fh_z[top] - node_weight[top]
        was_stuck, previous_rate = stuck, rate
        friction, rate, stuck, vz[top] = riser_top_step(
            node_mass[top], dt, vz[top], v_conn, other, hyd_force, n_active, fs, fc, vl, kv, av,
            stribeck, viscous, pressure)
        rz[top] += dt * vz[top]
        tension = hyd_force + friction
        z_conn = x[2] + x[3] * cy - x[4] * cx + cz
        stroke = s_ref + (z_conn - rz[top]) - rd_ref
        # ---- events and energy (step k -> k+1 belongs to the window if k+1 >= i_stats) ----
        if step + 1 >= i_stats:
            if stuck and not was_stuck and previous_rate != 0.0:
                onset_tension = stick_onset_tension(hyd_force, previous_rate, bound)
                onset_time = t + dt
                _minmax(stats, 0, onset_tension)
                _minmax(stats, 16 if step + 1 < i_half else 18, onset_tension)
                stats[28] += 1.0
            if was_stuck and not stuck and n_events < events.shape[0] and onset_time > 0.0:
                events[n_events, 0] = onset_time
                events[n_events, 1] = onset_tension
                events[n_events, 2] = t
                events[n_events, 3] = last_stuck_tension
                n_events += 1
            if stuck:
                last_stuck_tension = tension
        if step + 1 > i_energy:
            stats[20] += tension * rate * dt
            stats[21] += friction * rate * dt
            stats[27] += dt
        contact = abs(stroke) > limit
        if contact and not in_contact and n_stop < stop_events.shape[0]:
            stop_events[n_stop, 0] = t + dt
            stop_events[n_stop, 1] = stroke
            stop_events[n_stop, 2] = _end_stop(stroke, rate, limit, es_k, es_c) * n_active
            n_stop += 1
            stats[29] += 1.0
        elif contact and n_stop > 0:
            if abs(stroke) > abs(stop_events[n_stop - 1, 1]):
                stop_events[n_stop - 1, 1] = stroke
            force = _end_stop(stroke, rate, limit, es_k, es_c) * n_active
            if abs(force) > abs(stop_events[n_stop - 1, 2]):
                stop_events[n_stop - 1, 2] = force
        in_contact = contact
        # ---- failure checks ----
        if not (math.isfinite(stroke) and math.isfinite(x[2]) and math.isfinite(rz[top // 2])):
            return NOT_FINITE, step + 1, stroke
        if 1.0 - gas[0] * stroke / gas[2] <= 0.0 or 1.0 + gas[1] * stroke / gas[4] <= 0.0:
            return GAS_VOLUME, step + 1, stroke
        if abs(stroke) > limit + travel:
            return END_STOP_TRAVEL, step + 1, stroke
    return OK, n_steps, float(n_events)
