"""Compiled time loop of the riser after the LMRP's release (docs/theory.md#lmrp-release).

The connected run is :func:`tensim.solver.imex_kernel.run_imex`, unchanged, up to the
release step; from there this loop advances the same state with:

- the bottom node free vertically (:func:`tensim.solver.imex_axial.implicit_axial_solve`
  with ``free_bottom``)
  carrying the LMRP's mass and added mass, submerged weight, form drag, the wellhead's
  reaction ramped to zero and, if it comes back, the BOP contact;
- the axial mass and weight of the steel only and the internal fluid as its own rigid
  column (:mod:`tensim.physics.mud_column`): its wall friction on every node it wets and the
  exit loss at the bottom node act on the riser (explicit: their rates are below 5 1/s);
- the anti-recoil valve's quadratic damper in the ring's implicit Moreau step with the
  friction (:func:`tensim.solver.stick_slip.ring_step` with a
  :class:`~tensim.solver.stick_slip.RingValve`);
- each outer step ``H`` split into ``sub`` steps (``docs/theory.md#release-time-step``) while
  the release transient lasts, with the platform's radiation step of that length.

Outputs are sampled on the connected run's grid; the release's own scalars (``rs`` slots
below) hold the summary extremes and a per-sub-step trace over the resolved window.
"""

from __future__ import annotations

import math

from tensim.jit import compiled_entry, compiled_helper
from tensim.physics.lmrp import contact_force_raw, drag_force_raw, release_factor_raw
from tensim.physics.mud_column import (
    column_drive_raw,
    column_lengths_raw,
    column_mass_raw,
    exit_force_raw,
    inflow_force_raw,
    wall_force_raw,
)
from tensim.physics.recoil_valve import (
    rod_side_pressure_raw,
    valve_area_raw,
    valve_cap_raw,
    valve_coefficient_raw,
)
from tensim.physics.riser_angles import flex_joint_angles
from tensim.physics.tensioner import end_stop_raw, hp_pressure_raw
from tensim.solver import release_energy as energy
from tensim.solver.coupled_kernel import GAS_VOLUME, MOORING_TABLE, NOT_FINITE, OK
from tensim.solver.coupled_platform import connection_motion, platform_step, platform_tilt
from tensim.solver.cylinders import cylinder_strokes, gas_volume_lost, hydraulic
from tensim.solver.imex_kernel import (
    FRICTION,
    HYD_FORCE,
    RATE,
    STROKE,
    TENSION,
    TOP_TENSION,
    state_turning_angles,
    write_sample,
)
from tensim.solver.imex_riser import axial_state, ring_update, slow_riser_loads
from tensim.solver.stick_slip import RingValve

# Slots of the release scalars ``rs``.
(STARTED, REACTION, Z_LATCH, H_MUD, H_SEA, W_COL, T_TRIGGER, AREA, DP, LIFTED) = range(10)
(CLEAR_MIN, N_RECONTACT, IN_CONTACT, IMPACT_V, T_SAFE, STROKE_MIN, RING_V_MAX) = range(10, 17)
(RING_A_MAX, TEN_MIN, TEN_MIN_ELEM, TEN_MIN_TIME, P_MIN, COLLAPSE_MAX) = range(17, 23)
(STOP_HIT, STOP_V, STOP_F, H_MUD0, N_TRACE, T_STOP, EXIT_FLOW) = range(23, 30)
CLEAR_MIN_SAFE = 30  # clearance minimum once the safe clearance was reached
RING_V_CLOSED = 31  # ring speed maximum once the valve has closed
STROKE_RELEASE = 32  # stroke at release
N_RELEASE_SCALARS = 48  # 33-47: energy accumulators
#: Columns of the per-output-sample release channels ``rout``.
RELEASE_CHANNELS = (
    "lmrp_clearance",
    "lmrp_velocity",
    "valve_area",
    "valve_pressure_drop",
    "mud_level",
    "ring_velocity",
    "release_energy",
    "release_work",
)
#: Columns of the per-sub-step trace over the resolved window.
TRACE = (
    "time",
    "lmrp_z",
    "lmrp_velocity",
    "ring_z",
    "ring_velocity",
    "stroke",
    "tension",
    "stroke_rate",
)
assert (energy.H_MUD, energy.H_SEA, energy.W_COL) == (H_MUD, H_SEA, W_COL)
assert energy.E_START > STROKE_RELEASE and energy.E_FLUX < N_RELEASE_SCALARS
#: Lift-off: the LMRP counts as lifted once its clearance exceeds this [m].
LIFT_OFF = 0.05


@compiled_helper(error_model="python")
def _column_loads(rel, rs, st, wk, rsc):
    """Column forces: wall friction and exit loss on the riser (into ``wk.gz``); returns the
    net force on the column [N] and its mass [kg]."""
    nn = st.rz.size
    area, d = rel.bore_area, rel.bore_diameter
    h_col = rsc[H_MUD] + rsc[H_SEA]
    mass = column_mass_raw(area, rel.rho_mud, rsc[H_MUD], rel.rho_w, rsc[H_SEA])
    if mass <= 0.0:
        return 0.0, 0.0
    rho = mass / (area * h_col)
    w = rsc[W_COL]
    z0 = st.rz[0]
    top = z0 + h_col
    force = column_drive_raw(area, rel.g, rel.rho_w, -z0, rel.rho_mud, rsc[H_MUD], rsc[H_SEA])
    for i in range(nn):
        low = st.rz[i] - 0.5 * (st.rz[i] - st.rz[i - 1]) if i > 0 else st.rz[0]
        high = st.rz[i] + 0.5 * (st.rz[i + 1] - st.rz[i]) if i < nn - 1 else st.rz[i]
        wet = min(high, top) - low
        if wet > 0.0:
            f = wall_force_raw(w - st.vz[i], rho, d, wet, rel.viscosity, rel.darcy)
            force += f
            wk.gz[i] -= f
    w_exit = w - st.vz[0]
    f_exit = exit_force_raw(w_exit, rho, area, rel.k_exit)
    force += f_exit + inflow_force_raw(w_exit, w, rel.rho_w, area)
    wk.gz[0] -= f_exit
    return force, mass


@compiled_helper(error_model="python")
def _bottom_loads(rel, st, wk, rsc, t_mid):
    """LMRP weight, drag, wellhead reaction (ramped) and BOP contact on node 0 [N]."""
    v0 = st.vz[0]
    clearance = st.rz[0] - rsc[Z_LATCH]
    wk.gz[0] += (
        -rel.lmrp_weight
        + drag_force_raw(v0, rel.rho_w, rel.lmrp_cd, rel.lmrp_area)
        + rsc[REACTION] * release_factor_raw(t_mid, rel.t_release, rel.ramp)
        + contact_force_raw(clearance, v0, rel.contact_k, rel.contact_c)
    )


@compiled_helper(error_model="python")
def _valve(rel, ten, st, rsc, t):
    """Valve coefficient [N s2/m2] at t, the caps per cylinder into ``caps``."""
    if not rel.has_valve:
        return 0.0
    area = valve_area_raw(t, rsc[T_TRIGGER], rel.lag, rel.closing_time, rel.open_area, rel.min_area)
    rsc[AREA] = area
    gas = ten.gas
    for k in range(st.s_cyl.size):
        p_gas = hp_pressure_raw(st.s_cyl[k], gas[0], gas[2], gas[3], gas[6])
        rel.caps[k] = valve_cap_raw(gas[0], p_gas, rel.p_floor)
    return valve_coefficient_raw(gas[0], rel.rho_oil, rel.cd, area, rel.k_line, rel.line_area)


@compiled_helper(error_model="python")
def _loads(rel, pl, rs, st, wk, rsc, t, h):
    """Axial state, slow loads and the release's extra loads at t; returns the column's
    (force, mass)."""
    axial_state(rs, st, wk)
    d = pl.d
    tilt = platform_tilt(st.x, d) + 0.5 * h * (st.v[4] * d[0] - st.v[3] * d[1])
    slow_riser_loads(rs, st, wk, t + 0.5 * h, h, 0.5 * math.pi - tilt)
    if rsc[STARTED] == 0.0:  # the wellhead's reaction balances node 0 at the release
        rsc[STARTED] = 1.0
        rsc[REACTION] = 0.0
        _bottom_loads(rel, st, wk, rsc, t + 0.5 * h)
        rsc[REACTION] = -(wk.fz[0] + wk.gz[0])
        wk.gz[0] += rsc[REACTION] * release_factor_raw(t + 0.5 * h, rel.t_release, rel.ramp)
    else:
        _bottom_loads(rel, st, wk, rsc, t + 0.5 * h)
    if rel.column:
        return _column_loads(rel, rs, st, wk, rsc)
    return 0.0, 0.0


@compiled_helper(error_model="python")
def _sub_step(rel, pl, mo, rs, ten, st, wk, rsc, t, h, valve_cyl):
    """One step of length h [s] from t [s]; returns the mooring status (-1: ok)."""
    top = st.rx.size - 1
    f_col, m_col = _loads(rel, pl, rs, st, wk, rsc, t, h)
    horizontal = wk.fx[top] + wk.gx[top]
    status = platform_step(pl, mo, ten, st, wk, t, h, st.scalar[TENSION], horizontal)
    if status >= 0:
        return status
    top_dx, top_dvx = connection_motion(pl, ten, st, wk)
    v0_old = st.vz[0]
    u_old = st.vz[top]
    valve = RingValve(_valve(rel, ten, st, rsc, t + h), rel.caps, valve_cyl)
    energy.save_positions(rel, st)
    w_old, h_old = rsc[W_COL], (rsc[H_MUD], rsc[H_SEA])
    pull = ring_update(st, wk, rs, ten, h, top_dx, top_dvx, True, valve, h)  # bottom free
    if rel.column and m_col > 0.0:
        w_old = rsc[W_COL]
        rsc[W_COL] = w_old + h * f_col / m_col
        dh = h * (0.5 * (w_old + rsc[W_COL]) - 0.5 * (v0_old + st.vz[0]))
        if dh < 0.0:
            rsc[EXIT_FLOW] += -dh
        rsc[H_MUD], rsc[H_SEA] = column_lengths_raw(rsc[H_MUD], rsc[H_SEA], dh)
    _tensioner_release(rel, pl, ten, st, rsc, pull, t + h)
    _records(rel, rs, ten, st, wk, rsc, t + h, h, u_old, valve_cyl)
    energy.accumulate_work(rel, rs, ten, st, wk, rsc, h, f_col, m_col, w_old, h_old, valve_cyl)
    return -1


@compiled_helper(error_model="python")
def _tensioner_release(rel, pl, ten, st, rsc, pull, t):
    """Strokes, tension and the valve's stroke-rate trigger at the end of a step."""
    top = st.rx.size - 1
    v = st.v
    cx, cy = pl.connection[0], pl.connection[1]
    stroke, _ = cylinder_strokes(st.x, st.rz[top], ten, pl.connection, st.s_cyl)
    hyd = 0.0
    for k in range(st.s_cyl.size):
        if ten.active[k]:
            hyd += hydraulic(ten, st.s_cyl[k], st.rate_cyl[k])
    sc = st.scalar
    sc[TENSION], sc[STROKE] = hyd + pull, stroke
    sc[RATE] = v[2] + v[3] * cy - v[4] * cx - st.vz[top]
    sc[HYD_FORCE], sc[FRICTION] = hyd, pull
    if rel.trigger == 2 and not math.isfinite(rsc[T_TRIGGER]) and sc[RATE] < -rel.threshold:
        rsc[T_TRIGGER] = t


@compiled_helper(error_model="python")
def _records(rel, rs, ten, st, wk, rsc, t, h, u_old, valve_cyl):
    """Summary extremes of the released phase and the resolved-window trace."""
    top = st.rx.size - 1
    clearance = st.rz[0] - rsc[Z_LATCH]
    if rsc[LIFTED] == 0.0 and clearance > LIFT_OFF:
        rsc[LIFTED] = 1.0
    if rsc[LIFTED] > 0.0:
        rsc[CLEAR_MIN] = min(rsc[CLEAR_MIN], clearance)
        if clearance < 0.0 and rsc[IN_CONTACT] == 0.0:
            rsc[N_RECONTACT] += 1.0
            rsc[IMPACT_V] = min(rsc[IMPACT_V], st.vz[0])
        rsc[IN_CONTACT] = 1.0 if clearance < 0.0 else 0.0
    if not math.isfinite(rsc[T_SAFE]) and clearance >= rel.safe_clearance:
        rsc[T_SAFE] = t - rel.t_release
    if math.isfinite(rsc[T_SAFE]):
        rsc[CLEAR_MIN_SAFE] = min(rsc[CLEAR_MIN_SAFE], clearance)
    rsc[STROKE_MIN] = min(rsc[STROKE_MIN], st.scalar[STROKE])
    rsc[RING_V_MAX] = max(rsc[RING_V_MAX], abs(st.vz[top]))
    if rel.has_valve and t >= rsc[T_TRIGGER] + rel.lag + rel.closing_time:
        rsc[RING_V_CLOSED] = max(rsc[RING_V_CLOSED], abs(st.vz[top]))
    rsc[RING_A_MAX] = max(rsc[RING_A_MAX], abs(st.vz[top] - u_old) / h)
    for e in range(wk.tension.size):
        if wk.tension[e] < rsc[TEN_MIN]:
            rsc[TEN_MIN], rsc[TEN_MIN_ELEM], rsc[TEN_MIN_TIME] = wk.tension[e], e, t
    gas = ten.gas
    dp_max = 0.0
    for k in range(st.s_cyl.size):
        if ten.active[k]:
            p_gas = hp_pressure_raw(st.s_cyl[k], gas[0], gas[2], gas[3], gas[6])
            dp = -valve_cyl[k] / gas[0]  # valve force = -A_r dp
            dp_max = dp if abs(dp) > abs(dp_max) else dp_max
            rsc[P_MIN] = min(rsc[P_MIN], rod_side_pressure_raw(p_gas, dp, rel.p_floor))
            if st.s_cyl[k] < -ten.limit:
                rsc[STOP_HIT] = 1.0
                if not math.isfinite(rsc[T_STOP]):
                    rsc[T_STOP] = t
                    rsc[STOP_V] = st.rate_cyl[k]
                force = end_stop_raw(st.s_cyl[k], st.rate_cyl[k], ten.limit, ten.es_k, ten.es_c)
                rsc[STOP_F] = min(rsc[STOP_F], force)
    rsc[DP] = dp_max
    if rel.column:
        level = st.rz[0] + rsc[H_MUD] + rsc[H_SEA]
        rsc[COLLAPSE_MAX] = max(
            rsc[COLLAPSE_MAX], rel.rho_w * rel.g * max(-level, 0.0) / rel.collapse_pressure
        )


@compiled_helper(error_model="python")
def _trace(rsc, st, trace, t):
    n = int(rsc[N_TRACE])
    if n < trace.shape[0]:
        top = st.rx.size - 1
        row = trace[n]
        row[0], row[1], row[2] = t, st.rz[0], st.vz[0]
        row[3], row[4], row[5], row[6], row[7] = (
            st.rz[top],
            st.vz[top],
            st.scalar[STROKE],
            st.scalar[TENSION],
            st.scalar[RATE],
        )
        rsc[N_TRACE] += 1.0


@compiled_helper(error_model="python")
def _sample_release(j, rel, pl, rs, ten, st, wk, out, rsc, rout):
    """Output sample j (the connected channels and the release channels)."""
    top = st.rx.size - 1
    cx, cy, cz = pl.connection[0], pl.connection[1], pl.connection[2]
    rd = st.x[2] + st.x[3] * cy - st.x[4] * cx + cz - st.rz[top]
    st.scalar[TOP_TENSION] = wk.tension[top - 1]
    tilt = platform_tilt(st.x, pl.d)
    _, flex_upper, flex_lower = flex_joint_angles(  # docs/theory.md#flex-joint-angles
        st.rx, st.rz, rs.rest_length, rs.bend_stiffness, wk.tension[top - 1], wk.tension[0], tilt
    )
    state_turning_angles(st, wk, 0.5 * math.pi - tilt)
    write_sample(j, st, wk, rs, ten, out, rd, flex_upper, flex_lower, wk.tension[0])
    row = rout[j]
    row[0], row[1] = st.rz[0] - rsc[Z_LATCH], st.vz[0]
    row[2] = rsc[AREA] if rel.has_valve else math.nan
    row[3] = rsc[DP] if rel.has_valve else math.nan
    row[4] = st.rz[0] + rsc[H_MUD] + rsc[H_SEA] if rel.column else math.nan
    row[5] = st.vz[top]
    row[6] = energy.mechanical_energy(rel, rs, ten, st, rsc) - rsc[energy.E_START]
    row[7] = energy.work_done(rsc)


@compiled_entry(error_model="python")
def run_release(win, pl_fine, pl, mo, rs, ten, rel, st, wk, out, rsc, rout, trace, start, stop):
    """Advance the released system from outer step ``start`` to ``stop``.

    Outer steps before ``rel.i_fine_end`` are split into ``rel.sub`` steps with the
    platform inputs ``pl_fine`` (radiation over the short step). Returns (status, step
    reached, detail) with the reference kernel's codes; end-stop contact is recorded, not
    an error.
    """
    valve_cyl = st.fric_cyl.copy()
    valve_cyl[:] = 0.0
    top = st.rx.size - 1
    for step in range(start, stop + (1 if stop == win.n_steps else 0)):
        if step % win.stride == 0 or step == start:
            _loads(rel, pl, rs, st, wk, rsc, step * win.dt, win.dt)
            if step == start:
                rsc[energy.E_START] = energy.mechanical_energy(rel, rs, ten, st, rsc)
            if step % win.stride == 0:
                _sample_release(step // win.stride, rel, pl, rs, ten, st, wk, out, rsc, rout)
        if step == win.n_steps:
            break
        fine = step < rel.i_fine_end
        sub = rel.sub if fine else 1
        h = win.dt / sub
        for q in range(sub):
            t = step * win.dt + q * h
            status = _sub_step(
                rel, pl_fine if fine else pl, mo, rs, ten, st, wk, rsc, t, h, valve_cyl
            )
            if status >= 0:
                return MOORING_TABLE, step, float(status)
            if fine:
                _trace(rsc, st, trace, t + h)
        extreme = st.scalar[STROKE]
        if not (math.isfinite(extreme) and math.isfinite(st.rz[top // 2])):
            return NOT_FINITE, step + 1, extreme
        for k in range(st.s_cyl.size):
            if gas_volume_lost(st.s_cyl[k], ten.gas):
                return GAS_VOLUME, step + 1, st.s_cyl[k]
    return OK, min(stop, win.n_steps), 0.0
