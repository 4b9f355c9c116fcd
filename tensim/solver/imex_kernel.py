"""Compiled IMEX time loop of the coupled system (the default integrator, ``imex``).

See ``docs/theory.md#coupled-integrator``. One step ``H`` (about 25 ms, set by
:func:`tensim.model.time_step.imex_time_step`, not by the shortest riser element):

1. riser axial state at ``t_n`` (:func:`tensim.physics.riser.axial_forces_into`): element
   tangents, lengths, effective tensions and node forces; observables of the state;
2. slow riser loads (bending springs and dashpots, Morison with relative velocity, submerged
   weight) explicit, at the predicted mid-step state ``r + (H/2) v``, ``t + H/2`` (the
   bending's increment over the step is implicit in step 4, :mod:`tensim.solver.imex_bending`);
3. platform: mooring and loads at ``t_n`` (with the tensioner's tension and the riser's
   horizontal force at the connection), semi-implicit Euler, radiation states by the exact
   zero-order-hold step over ``H``;
4. riser: the axial part trapezoidal and implicit (:mod:`tensim.solver.imex_axial`), the top
   node moved horizontally with the platform's connection point and vertically by the
   Moreau stick/slip step on the Delassus scalar of the same factorisation
   (:func:`tensim.solver.stick_slip.ring_step`); the cylinders' gas and end stops at the
   predicted mid-step stroke; a step after which a slipping cylinder is stuck is taken again,
   for the riser, in sub-steps of at most 1 ms (docs/theory.md#stick-onset-sub-steps);
5. statistics of every step (with the continuous-time tension extreme
   ``n F_hyd(s) +- B`` at each stick onset), per-step series in the statistics window,
   samples every ``stride`` steps.

The loop advances ``state`` from ``start`` to ``stop`` and can be resumed from it (runs in
chunks for progress and interruption). Inputs are named tuples per subsystem
(:mod:`tensim.solver.imex_inputs`). The step helpers it shares with the released loop
(:mod:`tensim.solver.release_kernel`) are in :mod:`tensim.solver.coupled_platform`,
:mod:`tensim.solver.imex_riser` and :mod:`tensim.solver.cylinders`; this module keeps the
observation of a state (samples, statistics, series) and the end-of-step records. The same
function runs uncompiled (``.py_func``) as the plain-Python path of the tests.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tensim.jit import compiled_entry, compiled_helper
from tensim.physics.riser import tension_of_element, turning_angles_into
from tensim.physics.riser_angles import flex_joint_angles
from tensim.physics.riser_stress import fibre_von_mises_squared
from tensim.physics.tensioner import end_stop_raw
from tensim.physics.tensioner_friction import static_friction_bound_raw
from tensim.solver.coupled_kernel import END_STOP_TRAVEL, GAS_VOLUME, MOORING_TABLE, NOT_FINITE, OK
from tensim.solver.coupled_platform import connection_motion, platform_step, platform_tilt
from tensim.solver.cylinders import (
    cylinder_strokes,
    extreme_stroke,
    friction_parts,
    gas_volume_lost,
    hydraulic,
    same_cylinder,
)
from tensim.solver.imex_riser import axial_state, ring_update, slow_riser_loads
from tensim.solver.loop_statistics import (
    END_TENSION_HISTORY,
    accumulate_statistics,
    end_tension_extremes,
    minmax,
)

#: The loop entry is compiled without numba's reference counting: its arrays belong to the
#: caller, nothing in the loop allocates, and the atomic increments and decrements of the
#: named tuples' arrays at each helper call were about 40 % of the step (measured with perf).
NO_REFCOUNT: dict[str, Any] = {"_nrt": False}

# Scalars of the resumable state (``state.scalar``).
TENSION, STROKE, RATE, HYD_FORCE, ANY_STUCK, N_EVENTS, N_STOP, IN_CONTACT = range(8)
ONSET_TENSION, ONSET_TIME, LAST_STUCK_TENSION, TOP_TENSION, FRICTION = range(8, 13)
END_HISTORY = 13  # the end tensions of the two previous steps (END_TENSION_HISTORY slots)
N_SCALARS = END_HISTORY + END_TENSION_HISTORY
# Statistics slots added by this integrator after the reference layout (``STATS``):
# the largest |bending moment| [N m]; the square of the largest von Mises stress [Pa^2], its
# element and time [s].
STAT_MOMENT_MAX = 35
STAT_STRESS_SQUARED_MAX, STAT_STRESS_ELEMENT, STAT_STRESS_TIME = 36, 37, 38
N_STATS = 39


@compiled_helper
def state_turning_angles(st, wk, top_axis):
    """Turning angles of the state at t into ``wk.theta_out`` (and rates): the moments of
    the samples, envelopes and probes. The loads take them at the predicted mid-step state
    instead, whose ``r + (H/2) v`` would add the stiff modes' velocity to the moments of a
    fine mesh (+12 % on the largest moment at 0.16 m elements)."""
    turning_angles_into(
        st.rx, st.rz, st.vx, st.vz, 0.5 * math.pi, top_axis, wk.theta_out, wk.theta_rate_out
    )


@compiled_helper
def write_sample(j, st, wk, rs, ten, out, rd, flex_upper, flex_lower, bottom_t):
    """Output sample j of the state at the start of the step (its turning angles from
    :func:`state_turning_angles` first)."""
    for k in range(6):
        out.platform[j, k] = st.x[k]
    es, fa, fb, fcp = 0.0, 0.0, 0.0, 0.0
    for k in range(st.s_cyl.size):
        out.cylinder[j, k] = st.s_cyl[k] if ten.active[k] else np.nan
        if ten.active[k]:
            es += end_stop_raw(st.s_cyl[k], st.rate_cyl[k], ten.limit, ten.es_k, ten.es_c)
            a, b, c = friction_parts(
                st.fric_cyl[k],
                st.rate_cyl[k],
                st.stuck_cyl[k],
                ten.fs,
                ten.fc,
                ten.vl,
                ten.kv,
                ten.av,
                ten.stribeck,
                ten.viscous,
                ten.pressure,
            )
            fa, fb, fcp = fa + a, fb + b, fcp + c
    sc = st.scalar
    row = out.scalars[j]
    row[0], row[1], row[2], row[3] = sc[STROKE], sc[RATE], sc[TENSION], sc[TOP_TENSION]
    row[4], row[5], row[6], row[7] = sc[HYD_FORCE] - es, fa, fb, fcp
    row[8], row[9], row[10], row[11] = es, rd, st.rz[-1], bottom_t
    row[12], row[13] = flex_upper, flex_lower
    for m in range(wk.moor_t.size):
        out.mooring[j, m] = wk.moor_t[m]
    for e in range(wk.tension.size):
        out.tension[j, e] = wk.tension[e]
    # moments of the state at t (wk.theta_out, from _observe; the loads use mid-step ones)
    for e in range(st.rx.size):
        out.moment[j, e] = rs.bend_stiffness[e] * wk.theta_out[e]


@compiled_helper
def _series(i, st, wk, rs, out):
    """Per-step records of the statistics window (tension, stroke, riser probes)."""
    out.series_tension[i] = st.scalar[TENSION]
    out.series_stroke[i] = st.scalar[STROKE]
    for p in range(rs.probe_node.size):
        a, w = rs.probe_node[p], rs.probe_weight[p]
        b = min(a + 1, st.rx.size - 1)
        out.probe_tension[i, p] = (1.0 - w) * _node_tension(wk.tension, a) + w * _node_tension(
            wk.tension, b
        )
        moment_a = rs.bend_stiffness[a] * wk.theta_out[a]
        moment_b = rs.bend_stiffness[b] * wk.theta_out[b]
        out.probe_moment[i, p] = (1.0 - w) * moment_a + w * moment_b


@compiled_helper
def _node_tension(tension, node):
    """Effective tension at a node [N]: the mean of its elements' (one at the ends)."""
    if node == 0:
        return tension[0]
    if node >= tension.size:
        return tension[-1]
    return 0.5 * (tension[node - 1] + tension[node])


@compiled_helper
def _observe(step, win, pl, mo, rs, ten, st, wk, out):
    """Axial state and slow loads of the state at step ``step``; its sample and statistics."""
    h = win.dt
    nn = st.rx.size
    top = nn - 1
    d = pl.d
    cx, cy, cz = pl.connection[0], pl.connection[1], pl.connection[2]
    sc = st.scalar
    axial_state(rs, st, wk)
    sc[TOP_TENSION] = wk.tension[top - 1]
    bottom_t = wk.tension[0]
    tilt = platform_tilt(st.x, d)
    top_angle, flex_upper, flex_lower = flex_joint_angles(  # docs/theory.md#flex-joint-angles
        st.rx, st.rz, rs.rest_length, rs.bend_stiffness, wk.tension[top - 1], bottom_t, tilt
    )
    rd = st.x[2] + st.x[3] * cy - st.x[4] * cx + cz - st.rz[top]
    if step % win.stride == 0 or step >= win.i_stats:
        state_turning_angles(st, wk, 0.5 * math.pi - tilt)
    mid_tilt = tilt + 0.5 * h * (st.v[4] * d[0] - st.v[3] * d[1])
    slow_riser_loads(rs, st, wk, (step + 0.5) * h, h, 0.5 * math.pi - mid_tilt)
    if step % win.stride == 0:
        write_sample(
            step // win.stride - win.sample0,
            st,
            wk,
            rs,
            ten,
            out,
            rd,
            flex_upper,
            flex_lower,
            bottom_t,
        )
    end_tension_extremes(
        out.stats, sc, END_HISTORY, sc[TOP_TENSION], bottom_t, step - 1 >= win.i_stats
    )
    if step >= win.i_stats:
        stats = out.stats
        accumulate_statistics(
            stats,
            step < win.i_half,
            sc[TENSION],
            sc[STROKE],
            rd,
            wk.moor_t,
            flex_upper,
            flex_lower,
            top_angle,
            st.stuck_cyl,
            ten.active,
            ten.n_active,
        )
        _stress_envelope(stats, rs, wk, step * h)
        _series(step - win.i_stats, st, wk, rs, out)


@compiled_helper
def _stress_envelope(stats, rs, wk, t):
    """Every-step envelopes of the bending moment and the von Mises stress of each element
    (at its more loaded end node; docs/theory.md#riser-stress)."""
    moment_below = abs(rs.bend_stiffness[0] * wk.theta_out[0])
    if moment_below > stats[STAT_MOMENT_MAX]:
        stats[STAT_MOMENT_MAX] = moment_below
    for e in range(wk.tension.size):
        moment_above = abs(rs.bend_stiffness[e + 1] * wk.theta_out[e + 1])
        if moment_above > stats[STAT_MOMENT_MAX]:
            stats[STAT_MOMENT_MAX] = moment_above
        moment = max(moment_below, moment_above)
        moment_below = moment_above
        axial = (wk.tension[e] + rs.wall_offset[e]) * rs.fibre[0]
        worst = max(
            fibre_von_mises_squared(axial, moment * rs.fibre[1], rs.hoop[e, 0], rs.radial[e, 0]),
            fibre_von_mises_squared(axial, moment * rs.fibre[2], rs.hoop[e, 1], rs.radial[e, 1]),
        )
        if worst > stats[STAT_STRESS_SQUARED_MAX]:
            stats[STAT_STRESS_SQUARED_MAX] = worst
            stats[STAT_STRESS_ELEMENT] = e
            stats[STAT_STRESS_TIME] = t


@compiled_helper
def _tensioner_state(step, win, pl, ten, st, wk, out, friction, was_stuck):
    """Strokes, tension, stick onsets and stick/slip events at the end of a step."""
    h = win.dt
    t = step * h
    top = st.rx.size - 1
    x, v = st.x, st.v
    cx, cy = pl.connection[0], pl.connection[1]
    bound = static_friction_bound_raw(1.0, ten.fs, ten.stribeck, ten.pressure)
    sc = st.scalar
    stats = out.stats
    stroke, _ = cylinder_strokes(x, st.rz[top], ten, pl.connection, st.s_cyl)
    hyd_force = 0.0
    hyd_k = 0.0
    any_stuck = False
    onset_shift = 0.0
    newly_stuck = False
    for k in range(st.s_cyl.size):
        if not ten.active[k]:
            hyd_k = 0.0
        elif not same_cylinder(st, ten, k):  # else the previous cylinder's force
            hyd_k = hydraulic(ten, st.s_cyl[k], st.rate_cyl[k])
        if ten.active[k]:
            if st.stuck_cyl[k]:
                any_stuck = True
                if not wk.prev_stuck[k] and wk.prev_rate[k] != 0.0:
                    # continuous-time limit at the onset: this cylinder's friction at +-B1
                    newly_stuck = True
                    onset_shift += math.copysign(bound, wk.prev_rate[k]) - st.fric_cyl[k]
        hyd_force += hyd_k
        st.tens_cyl[k] = hyd_k + st.fric_cyl[k] if ten.active[k] else 0.0
    tension = hyd_force + friction
    v_conn = v[2] + v[3] * cy - v[4] * cx
    sc[TENSION], sc[STROKE], sc[RATE] = tension, stroke, v_conn - st.vz[top]
    sc[HYD_FORCE], sc[FRICTION] = hyd_force, friction
    sc[ANY_STUCK] = 1.0 if any_stuck else 0.0
    if step + 1 >= win.i_stats:  # step k -> k+1 belongs to the window if k+1 >= i_stats
        if newly_stuck:
            sc[ONSET_TENSION] = tension + onset_shift
            sc[ONSET_TIME] = t + h
            minmax(stats, 0, sc[ONSET_TENSION])
            minmax(stats, 16 if step + 1 < win.i_half else 18, sc[ONSET_TENSION])
            stats[28] += 1.0
        n_events = int(sc[N_EVENTS])
        if was_stuck and not any_stuck and n_events < out.events.shape[0]:
            if sc[ONSET_TIME] > 0.0:
                out.events[n_events, 0] = sc[ONSET_TIME]
                out.events[n_events, 1] = sc[ONSET_TENSION]
                out.events[n_events, 2] = t
                out.events[n_events, 3] = sc[LAST_STUCK_TENSION]
                sc[N_EVENTS] += 1.0
        if any_stuck:
            sc[LAST_STUCK_TENSION] = tension


@compiled_helper
def _failure(st, ten):
    """(status, detail) of the state after a step: finite, gas volumes, end-stop travel."""
    top = st.rx.size - 1
    extreme = extreme_stroke(st, ten)
    stroke = st.scalar[STROKE]
    if not (math.isfinite(stroke) and math.isfinite(st.x[2]) and math.isfinite(st.rz[top // 2])):
        return NOT_FINITE, stroke
    if gas_volume_lost(extreme, ten.gas):
        return GAS_VOLUME, extreme
    if abs(extreme) > ten.limit + ten.travel:
        return END_STOP_TRAVEL, extreme
    return OK, 0.0


@compiled_entry(**NO_REFCOUNT)
def run_imex(win, pl, mo, rs, ten, st, wk, out, start, stop):
    """Advance the coupled state from step ``start`` to ``stop`` (module docstring).

    Each step observes the state (sample, statistics) and advances it; the state at
    ``stop`` is observed only when it is the last step of the run, so chunks resume without
    counting a step twice. Returns (status, step reached, detail), the reference kernel's
    status codes.
    """
    h = win.dt
    top = st.rx.size - 1
    for step in range(start, stop):
        t = step * h
        _observe(step, win, pl, mo, rs, ten, st, wk, out)
        horizontal = wk.fx[top] + wk.gx[top]
        status = platform_step(pl, mo, ten, st, wk, t, h, st.scalar[TENSION], horizontal)
        if status >= 0:
            return MOORING_TABLE, step, float(status)
        top_dx, top_dvx = connection_motion(pl, ten, st, wk)
        _save_step_start(st, wk)
        was_stuck = st.scalar[ANY_STUCK] > 0.0
        # the riser's step; a step after which a slipping cylinder is stuck is taken again in
        # sub-steps (docs/theory.md#stick-onset-sub-steps); one call site of the riser step
        n_sub = 1
        friction = 0.0
        while True:
            for j in range(n_sub):
                if n_sub > 1:
                    _substep_loads(step, j, n_sub, win, pl, rs, st, wk, out)
                # the top's velocity change in the first sub-step, then its step-end velocity
                # (that of the platform's step) over the sub-steps' equal displacements
                top_dvx_j = top_dvx if j == 0 else 0.0
                friction = ring_update(
                    st, wk, rs, ten, h / n_sub, top_dx / n_sub, top_dvx_j, False, None, h
                )
                if n_sub > 1:
                    for k in range(st.s_cyl.size):  # recomputed at the step's end
                        st.s_cyl[k] += h / n_sub * st.rate_cyl[k]
            if n_sub > 1 or win.onset_substeps <= 1 or not _sticks(st, wk, ten):
                break
            n_sub = win.onset_substeps
            _restart_step(st, wk)
        if n_sub > 1:
            _substeps_end(step, win, rs, st, wk, out)
        _tensioner_state(step, win, pl, ten, st, wk, out, friction, was_stuck)
        if step + 1 > win.i_energy:
            _energy(out.stats, st, wk, rs, h)
        _end_stop_events(out.stats, st, ten, out, t + h)
        status, detail = _failure(st, ten)
        if status != OK:
            return status, step + 1, detail
    if stop == win.n_steps:
        _observe(stop, win, pl, mo, rs, ten, st, wk, out)
    return OK, stop, 0.0


@compiled_helper
def _save_step_start(st, wk):
    """The riser's and the cylinders' state at the start of the step (``wk.*_old``,
    ``wk.*_save``), for the energy rule and for a step redone in sub-steps."""
    for i in range(st.rx.size):
        wk.vx_old[i] = st.vx[i]
        wk.vz_old[i] = st.vz[i]
        wk.rx_save[i] = st.rx[i]
        wk.rz_save[i] = st.rz[i]
    for k in range(st.s_cyl.size):
        wk.cyl_save[0, k] = st.rate_cyl[k]
        wk.cyl_save[1, k] = 1.0 if st.stuck_cyl[k] else 0.0
        wk.cyl_save[2, k] = st.fric_cyl[k]
        wk.cyl_save[3, k] = st.s_cyl[k]


@compiled_helper
def _sticks(st, wk, ten):
    """Whether a slipping cylinder stuck in the step just taken (a stick onset)."""
    for k in range(st.s_cyl.size):
        if ten.active[k] and st.stuck_cyl[k] and not wk.prev_stuck[k] and wk.prev_rate[k] != 0.0:
            return True
    return False


@compiled_helper
def _substep_loads(step, j, n_sub, win, pl, rs, st, wk, out):
    """Sub-step j of ``n_sub`` of a step redone at a stick onset
    (docs/theory.md#stick-onset-sub-steps): the axial state and the slow loads of the
    sub-state (at the sub-step's midpoint, the platform's tilt interpolated over the step),
    and its end tensions into the extremes through the centred sub-step mean
    (``wk.sub_ends``: the top and bottom tensions of the two previous sub-states).

    The platform's step and the connection's velocity stay those of the step; the bending
    margin of the sub-step's solve is the step's (:func:`tensim.solver.imex_axial._bending_bands`).
    """
    h = win.dt / n_sub
    top = st.rx.size - 1
    d = pl.d
    axial_state(rs, st, wk)
    t_mid = (step + (j + 0.5) / n_sub) * win.dt
    tilt_rate = st.v[4] * d[0] - st.v[3] * d[1]  # the platform is at the step's end
    tilt_mid = platform_tilt(st.x, d) - ((step + 1) * win.dt - t_mid) * tilt_rate
    slow_riser_loads(rs, st, wk, t_mid, h, 0.5 * math.pi - tilt_mid)
    _substep_extremes(
        j, step >= win.i_stats, out.stats, wk.sub_ends, wk.tension[top - 1], wk.tension[0]
    )


@compiled_helper
def _substep_extremes(j, in_window, stats, ends, top_t, bottom_t):
    """Sub-state j's end tensions [N]: the centred sub-step mean ``(T_{j-2} + 2 T_{j-1} +
    T_j) / 4`` of the one before into the extremes (``stats`` slots 9-12) from ``j = 2``, and
    ``ends`` (top, bottom of j-2; top, bottom of j-1) shifted; sub-state 0 is the step's
    start, already in ``ends[2:]``."""
    if j > 1 and in_window:
        minmax(stats, 9, 0.25 * (ends[0] + 2.0 * ends[2] + top_t))
        minmax(stats, 11, 0.25 * (ends[1] + 2.0 * ends[3] + bottom_t))
    if j > 0:
        ends[0], ends[1] = ends[2], ends[3]
        ends[2], ends[3] = top_t, bottom_t


@compiled_helper
def _substeps_end(step, win, rs, st, wk, out):
    """The end of a step taken in sub-steps: the last sub-state's centred mean with the
    step's end state into the extremes, and the step's previous rate and stuck flag back."""
    top = st.rx.size - 1
    top_t = tension_of_element(
        st.rx, st.rz, st.vx, st.vz, rs.rest_length, rs.axial_stiffness, rs.axial_damping, top - 1
    )
    bottom_t = tension_of_element(
        st.rx, st.rz, st.vx, st.vz, rs.rest_length, rs.axial_stiffness, rs.axial_damping, 0
    )
    _substep_extremes(2, step >= win.i_stats, out.stats, wk.sub_ends, top_t, bottom_t)
    for k in range(st.s_cyl.size):
        wk.prev_rate[k] = wk.cyl_save[4, k]
        wk.prev_stuck[k] = wk.cyl_save[5, k] != 0.0


@compiled_helper
def _restart_step(st, wk):
    """The riser's and the cylinders' state back at the start of the step
    (:func:`_save_step_start`), keeping the step's previous rate and stuck flag (written by
    the first pass's solve) in ``wk.cyl_save`` rows 4-5, and the start's end tensions in
    ``wk.sub_ends`` (the state's axial state is still that of the start)."""
    for k in range(st.s_cyl.size):
        wk.cyl_save[4, k] = wk.prev_rate[k]
        wk.cyl_save[5, k] = 1.0 if wk.prev_stuck[k] else 0.0
        st.rate_cyl[k] = wk.cyl_save[0, k]
        st.stuck_cyl[k] = wk.cyl_save[1, k] != 0.0
        st.fric_cyl[k] = wk.cyl_save[2, k]
        st.s_cyl[k] = wk.cyl_save[3, k]
    for i in range(st.rx.size):
        st.rx[i], st.rz[i] = wk.rx_save[i], wk.rz_save[i]
        st.vx[i], st.vz[i] = wk.vx_old[i], wk.vz_old[i]
    top = st.rx.size - 1  # the step's start: sub-state 0 of the centred sub-step means
    wk.sub_ends[2], wk.sub_ends[3] = wk.tension[top - 1], wk.tension[0]


@compiled_helper
def _energy(stats, st, wk, rs, h):
    """Work of each load over one step with the mid-step velocities (second-order rule)."""
    for k in range(st.tens_cyl.size):
        stats[20] += st.tens_cyl[k] * st.rate_cyl[k] * h
        stats[21] += st.fric_cyl[k] * st.rate_cyl[k] * h
    stats[27] += h
    for k in range(6):
        mid = 0.5 * (st.v[k] + wk.v_old[k]) * h
        stats[30] += wk.fexc[k] * mid
        stats[31] += wk.f_rad[k] * mid
        stats[32] += wk.f_hull[k] * mid
    nn = st.rx.size
    for i in range(1, nn):
        stats[33] += (
            0.5 * (wk.hx[i] * (st.vx[i] + wk.vx_old[i]) + wk.hz[i] * (st.vz[i] + wk.vz_old[i])) * h
        )
    power = 0.0
    for e in range(nn - 1):
        tx, tz = wk.tangent_x[e], wk.tangent_z[e]
        rate = 0.5 * (
            (st.vx[e + 1] + wk.vx_old[e + 1] - st.vx[e] - wk.vx_old[e]) * tx
            + (st.vz[e + 1] + wk.vz_old[e + 1] - st.vz[e] - wk.vz_old[e]) * tz
        )
        power += rs.axial_damping[e] * rate * rate
    for e in range(nn):
        power += rs.bend_damping[e] * wk.theta_rate[e] * wk.theta_rate[e]
    stats[34] += power * h


@compiled_helper
def _end_stop_events(stats, st, ten, out, t):
    """End-stop contacts: one event per contact with its largest stroke and force."""
    extreme = extreme_stroke(st, ten)
    contact = abs(extreme) > ten.limit
    force = 0.0
    for k in range(st.s_cyl.size):
        if ten.active[k]:
            force += end_stop_raw(st.s_cyl[k], st.rate_cyl[k], ten.limit, ten.es_k, ten.es_c)
    sc = st.scalar
    n_stop = int(sc[N_STOP])
    if contact and sc[IN_CONTACT] == 0.0 and n_stop < out.stops.shape[0]:
        out.stops[n_stop, 0] = t
        out.stops[n_stop, 1] = extreme
        out.stops[n_stop, 2] = force
        sc[N_STOP] += 1.0
        stats[29] += 1.0
    elif contact and n_stop > 0:
        if abs(extreme) > abs(out.stops[n_stop - 1, 1]):
            out.stops[n_stop - 1, 1] = extreme
        if abs(force) > abs(out.stops[n_stop - 1, 2]):
            out.stops[n_stop - 1, 2] = force
    sc[IN_CONTACT] = 1.0 if contact else 0.0
