"""Energy balance of the released system (docs/theory.md#energy-balance-of-the-release).

Mechanical energy of riser, LMRP, tensioner gas and mud column::

    E = sum_i 1/2 m_i vz_i^2 + 1/2 (m_i + m_a,i) vx_i^2        (free nodes; LMRP in m_0)
      + sum_e 1/2 EA_e / l0_e (l_e - l0_e)^2                     (axial strain)
      + sum_i W_i z_i + W_LMRP z_0                               (weight in water)
      + sum_k E_gas(s_k)                                         (adiabatic HP and LP gas)
      + 1/2 m_c w^2 + U_c                                        (mud column)

and the work done on it since the release, accumulated every (sub-)step of length h::

    W = sum h F_k v_conn,k                  platform on the cylinders (gas + friction + valve)
      - sum h (F_fr,k + F_v,k) r_k          friction and valve dissipation (r_k stroke rate)
      + sum_i g_i . dx_i                    every other load on the riser nodes (wall friction,
                                            exit loss, LMRP drag, wellhead ramp, contact,
                                            bending, Morison), weights excluded
      + h w (F_wall + F_exit + F_in)        those forces on the column
      + h w p_e A                           the sea's pressure at the exit, p_e = rho_w g D
      + dm (w^2 / 2 + g z_e)                energy of the fluid entering (dm > 0) or of the
                                            mud discharged (dm < 0) at the exit

so that ``E(t) - E(t_r) = W(t)``; the difference, against the energy exchanged, is the
balance's error. Axial structural damping and end-stop contact are not counted (switch them
off for the check).
"""

from __future__ import annotations

import math

from tensim.jit import compiled_helper
from tensim.physics.mud_column import column_drive_raw, column_energy_raw, column_mass_raw
from tensim.physics.tensioner import gas_energy_raw

#: Slots of the release scalars (tensim.solver.release_kernel) used here.
E_START, W_PLATFORM, D_TENSIONER, W_LOADS, W_COLUMN, W_EXIT, E_FLUX = range(33, 40)
(H_MUD, H_SEA, W_COL) = (3, 4, 5)


@compiled_helper(error_model="python")
def mechanical_energy(rel, rs, ten, st, rsc):
    """E [J] of the released system (module docstring)."""
    nn = st.rz.size
    top = nn - 1
    energy = 0.0
    for i in range(nn):
        energy += 0.5 * rs.node_mass[i] * st.vz[i] ** 2 + rs.node_weight[i] * st.rz[i]
        if 0 < i < top:
            energy += 0.5 * (rs.node_mass[i] + rs.added_mass[i]) * st.vx[i] ** 2
    energy += rel.lmrp_weight * st.rz[0]
    for e in range(nn - 1):
        dx, dz = st.rx[e + 1] - st.rx[e], st.rz[e + 1] - st.rz[e]
        stretch = math.sqrt(dx * dx + dz * dz) - rs.rest_length[e]
        energy += 0.5 * rs.axial_stiffness[e] / rs.rest_length[e] * stretch * stretch
    gas = ten.gas
    for k in range(st.s_cyl.size):
        if ten.active[k]:
            s = st.s_cyl[k]
            if ten.linear:
                ds = s - ten.s_lin
                energy += ten.f_lin * ds + 0.5 * ten.k_lin * ds * ds
            else:
                energy += gas_energy_raw(s, gas[0], gas[1], gas[2], gas[3], gas[4], gas[5], gas[6])
    if rel.column:
        energy += column_energy_raw(
            rel.bore_area,
            rel.g,
            rel.rho_w,
            rel.rho_mud,
            st.rz[0],
            rsc[H_MUD],
            rsc[H_SEA],
            rsc[W_COL],
        )
    return energy


@compiled_helper(error_model="python")
def save_positions(rel, st):
    """Node positions before a step, into the release's scratch arrays."""
    for i in range(st.rz.size):
        rel.x_old[i] = st.rx[i]
        rel.z_old[i] = st.rz[i]


@compiled_helper(error_model="python")
def accumulate_work(rel, rs, ten, st, wk, rsc, h, f_col, m_col, w_old, h_old, valve_cyl):
    """Add one step's work (module docstring) to the release scalars. ``f_col`` [N] and
    ``m_col`` [kg]: the column's net force and mass at the step's start, ``w_old`` [m/s] its
    velocity, ``h_old`` (mud, sea water) lengths [m] before the step."""
    nn = st.rz.size
    top = nn - 1
    platform, dissipation = 0.0, 0.0
    for k in range(st.s_cyl.size):
        if ten.active[k]:
            losses = st.fric_cyl[k] + valve_cyl[k]
            platform += (st.hyd_cyl[k] + losses) * wk.vconn_cyl[k]
            dissipation += losses * st.rate_cyl[k]
    rsc[W_PLATFORM] += h * platform
    rsc[D_TENSIONER] += h * dissipation
    loads = 0.0
    for i in range(nn):
        vertical = wk.gz[i] + rs.node_weight[i] + (rel.lmrp_weight if i == 0 else 0.0)
        loads += vertical * (st.rz[i] - rel.z_old[i])
        if 0 < i < top:
            loads += wk.gx[i] * (st.rx[i] - rel.x_old[i])
    rsc[W_LOADS] += loads
    if rel.column and m_col > 0.0:
        z_exit = rel.z_old[0]
        w_mid = 0.5 * (w_old + rsc[W_COL])
        drive = column_drive_raw(
            rel.bore_area, rel.g, rel.rho_w, -z_exit, rel.rho_mud, h_old[0], h_old[1]
        )
        pressure = rel.rho_w * rel.g * (-z_exit) * rel.bore_area
        rsc[W_COLUMN] += h * w_mid * (f_col - drive)
        rsc[W_EXIT] += h * w_mid * pressure
        m_new = column_mass_raw(rel.bore_area, rel.rho_mud, rsc[H_MUD], rel.rho_w, rsc[H_SEA])
        z_mid = 0.5 * (z_exit + st.rz[0])
        rsc[E_FLUX] += (m_new - m_col) * (0.5 * w_mid * w_mid + rel.g * z_mid)


@compiled_helper(error_model="python")
def work_done(rsc):
    """W [J] since the release (module docstring)."""
    return (
        rsc[W_PLATFORM]
        - rsc[D_TENSIONER]
        + rsc[W_LOADS]
        + rsc[W_COLUMN]
        + rsc[W_EXIT]
        + rsc[E_FLUX]
    )
