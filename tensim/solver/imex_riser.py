"""The riser's part of an imex step (docs/theory.md#coupled-integrator), shared by the
connected loop (:mod:`tensim.solver.imex_kernel`) and the released one
(:mod:`tensim.solver.release_kernel`): the axial state of the riser at the start of the
step, the slow loads (bending, Morison, weight) explicit at the predicted mid-step state,
the implicit solve (axial, and the bending's increment) with the cylinders' gas at the
mid-step stroke on the ring (:mod:`tensim.solver.imex_axial`), and the ring's stick/slip step
that closes the step.
"""

from __future__ import annotations

import math

from tensim.jit import compiled_helper
from tensim.physics.riser import axial_forces_into, bending_forces_into
from tensim.physics.riser_hydro import hydro_loads_into
from tensim.solver.cylinders import hydraulic, same_cylinder
from tensim.solver.imex_axial import implicit_axial_solve
from tensim.solver.loop_tables import interp_3d
from tensim.solver.stick_slip import ring_step


@compiled_helper
def axial_state(rs, st, wk):
    """Element tangents, lengths and tensions of the state, and its axial forces in
    ``wk.fx``, ``wk.fz`` (cleared first)."""
    for i in range(st.rx.size):
        wk.fx[i] = 0.0
        wk.fz[i] = 0.0
    axial_forces_into(
        st.rx,
        st.rz,
        st.vx,
        st.vz,
        rs.rest_length,
        rs.axial_stiffness,
        rs.axial_damping,
        wk.fx,
        wk.fz,
        wk.tangent_x,
        wk.tangent_z,
        wk.length,
        wk.tension,
    )


@compiled_helper
def slow_riser_loads(rs, st, wk, t_mid, h, top_axis):
    """Bending, Morison and weight at the predicted mid-step state into ``wk.gx``, ``wk.gz``."""
    nn = st.rx.size
    for i in range(nn):
        wk.mx[i] = st.rx[i] + 0.5 * h * st.vx[i]
        wk.mz[i] = st.rz[i] + 0.5 * h * st.vz[i]
        wk.gx[i] = 0.0
        wk.gz[i] = -rs.node_weight[i]
    bending_forces_into(
        wk.mx,
        wk.mz,
        st.vx,
        st.vz,
        rs.bend_stiffness,
        rs.bend_damping,
        0.5 * math.pi,
        top_axis,
        wk.gx,
        wk.gz,
        wk.theta,
        wk.theta_rate,
    )
    for i in range(nn):
        wk.hx[i] = -wk.gx[i]
        wk.hz[i] = -wk.gz[i]
    interp_3d(rs.fluid, t_mid / rs.load_dt - rs.fluid_row0, wk.kin)
    hydro_loads_into(
        wk.mx,
        wk.mz,
        st.vx,
        st.vz,
        wk.kin,
        rs.diameter,
        rs.wet_length,
        rs.cd,
        rs.ca,
        rs.cdax,
        rs.rho,
        wk.gx,
        wk.gz,
    )
    for i in range(nn):  # the Morison part alone, for its work
        wk.hx[i] += wk.gx[i]
        wk.hz[i] += wk.gz[i]


@compiled_helper
def axial_solve(st, wk, rs, ten, h, top_dx, top_dvx, free_bottom, margin_step):
    """Right sides ``H (F_slow + F_ax)``, the cylinders' gas at the mid-step stroke on the
    ring, and the implicit solve (:func:`implicit_axial_solve`: axial, and the bending
    springs' increment; ``free_bottom``: a released riser; ``margin_step``: the bending
    margin's step, ``h`` or the longer step of a sub-step). Returns the ring's Delassus
    scalar ``w`` [1/kg]."""
    nn = st.rx.size
    top = nn - 1
    for i in range(nn):
        wk.rhs_x[i] = h * (wk.gx[i] + wk.fx[i])
        wk.rhs_z[i] = h * (wk.gz[i] + wk.fz[i])
    hyd = 0.0
    for k in range(st.s_cyl.size):
        wk.prev_rate[k] = st.rate_cyl[k]
        wk.prev_stuck[k] = st.stuck_cyl[k]
        wk.zero[k] = 0.0
        st.hyd_cyl[k] = 0.0
        if ten.active[k]:
            if same_cylinder(st, ten, k):
                st.hyd_cyl[k] = st.hyd_cyl[k - 1]
            else:
                s_mid = st.s_cyl[k] + 0.5 * h * st.rate_cyl[k]
                st.hyd_cyl[k] = hydraulic(ten, s_mid, st.rate_cyl[k])
            hyd += st.hyd_cyl[k]
    wk.rhs_z[top] += h * hyd
    return implicit_axial_solve(
        h,
        st.vx,
        st.vz,
        wk.tangent_x,
        wk.tangent_z,
        wk.length,
        wk.tension,
        rs.axial_spring,
        rs.axial_damping,
        rs.node_mass,
        rs.added_mass,
        wk.rhs_x,
        wk.rhs_z,
        top_dx,
        top_dvx,
        wk.dvx,
        wk.dvz,
        wk.unit_x,
        wk.unit_z,
        wk.thomas,
        free_bottom,
        rs.bend_band,
        rs.bend_damping_band,
        rs.mass_coupling,
        margin_step,
    )


@compiled_helper
def ring_update(st, wk, rs, ten, h, top_dx, top_dvx, free_bottom, valve, margin_step):
    """Implicit axial solve (:func:`axial_solve`) and the ring's stick/slip step
    (:func:`tensim.solver.stick_slip.ring_step`, with the anti-recoil ``valve`` after a
    release, else None); advances the riser state. ``top_dx`` [m], ``top_dvx`` [m/s]: the top
    node's prescribed horizontal motion; ``free_bottom``: a released riser (node 0 free);
    ``margin_step`` [s]: the bending margin's step (``h``; :func:`axial_solve`).

    Returns the friction (plus valve) force of all cylinders [N] over the step."""
    top = st.rx.size - 1
    w = axial_solve(st, wk, rs, ten, h, top_dx, top_dvx, free_bottom, margin_step)
    u = ring_step(
        1.0 / w,
        h,
        st.vz[top] + wk.dvz[top],
        wk.vconn_cyl,
        0.0,
        wk.zero,
        ten.active,
        ten.fs,
        ten.fc,
        ten.vl,
        ten.kv,
        ten.av,
        ten.stribeck,
        ten.viscous,
        ten.pressure,
        st.fric_cyl,
        st.rate_cyl,
        st.stuck_cyl,
        wk.ring,
        valve,
    )
    pull = 0.0
    for k in range(st.s_cyl.size):
        if valve is None:
            pull += st.fric_cyl[k]
        else:
            pull += st.fric_cyl[k] + valve.force[k]
    impulse = h * pull
    for i in range(0 if free_bottom else 1, top):
        dvx = wk.dvx[i] + impulse * wk.unit_x[i]
        dvz = wk.dvz[i] + impulse * wk.unit_z[i]
        st.rx[i] += h * (st.vx[i] + 0.5 * dvx)
        st.rz[i] += h * (st.vz[i] + 0.5 * dvz)
        st.vx[i] += dvx
        st.vz[i] += dvz
    st.rz[top] += 0.5 * h * (st.vz[top] + u)
    st.vz[top] = u
    st.rx[top] += top_dx
    st.vx[top] += top_dvx
    return pull
