"""The platform's part of a coupled step (docs/theory.md#coupled-integrator): the riser's
and the tensioner's loads on the platform at the connection (both loops), and for the imex
loops, connected (:mod:`tensim.solver.imex_kernel`) and released
(:mod:`tensim.solver.release_kernel`), the whole platform step: mooring and hull loads at
``t``, the semi-implicit Euler step, the radiation states by the exact zero-order-hold step,
and the connection point's motion that the riser top follows. Small-angle kinematics (the
hydrodynamics are linear).
"""

from __future__ import annotations

from tensim.jit import compiled_helper
from tensim.physics.mooring import mooring_force_into
from tensim.solver.loop_tables import interp_2d, interp_3d, modal_radiation_step
from tensim.solver.platform_kernel import _loads_into


@compiled_helper
def platform_tilt(x, d):
    """Tilt of the platform in the riser plane [rad] (heading vector ``d``)."""
    return x[4] * d[0] - x[3] * d[1]


@compiled_helper
def connection_loads_into(f, horizontal, tension, d, connection, tens_cyl, cyl_x, cyl_y):
    """Add the riser's and the tensioner's loads on the platform to ``f`` (6,) [N, N m]: the
    riser's horizontal force [N] in the riser plane (heading vector ``d``) at the connection
    point (body frame [m]), the tension [N] down, and each cylinder's tension ``tens_cyl``
    [N] at its position (``cyl_x``, ``cyl_y``) [m] in roll and pitch."""
    cx, cy, cz = connection[0], connection[1], connection[2]
    fxp, fyp = horizontal * d[0], horizontal * d[1]
    f[0] += fxp
    f[1] += fyp
    f[2] -= tension
    f[3] += -cz * fyp
    f[4] += cz * fxp
    for k in range(tens_cyl.size):
        f[3] -= tens_cyl[k] * cyl_y[k]
        f[4] += tens_cyl[k] * cyl_x[k]
    f[5] += cx * fyp - cy * fxp


@compiled_helper
def platform_step(pl, mo, ten, st, wk, t, h, tension, horizontal):
    """Semi-implicit Euler step h [s] of the platform from t [s] with the tensioner's ``tension``
    and the riser's ``horizontal`` force [N] at the connection; returns the mooring status
    (-1: ok)."""
    x, v = st.x, st.v
    status = -1
    if mo.has:
        status = mooring_force_into(
            x,
            mo.fairleads,
            mo.anchors,
            mo.type_index,
            mo.knots_x,
            mo.knots_z,
            mo.coef_h,
            mo.coef_v,
            mo.bounds,
            wk.f_moor,
            wk.moor_t,
            wk.spline,
        )
        if status >= 0:
            return status
    hh = t / pl.half_dt
    interp_2d(pl.exc, hh, wk.fexc)
    interp_3d(pl.ufl, hh - pl.ufl_row0, wk.uhull)
    f = wk.f_total
    _loads_into(
        x,
        v,
        wk.fexc,
        wk.uhull,
        pl.stiffness,
        pl.fconst,
        pl.blin,
        pl.bquad,
        pl.pos,
        pl.area,
        pl.cd,
        pl.mask,
        pl.rho,
        f,
    )
    for k in range(6):
        restoring = 0.0
        for m in range(6):
            restoring += pl.stiffness[k, m] * x[m]
        wk.f_hull[k] = f[k] - wk.fexc[k] - pl.fconst[k] + restoring
        f[k] += wk.f_moor[k]
    connection_loads_into(
        f, horizontal, tension, pl.d, pl.connection, st.tens_cyl, ten.cyl_x, ten.cyl_y
    )
    for k in range(6):
        wk.f_rad[k] = -f[k]
    modal_radiation_step(pl, st.zr, wk.zwork, v, f)
    for k in range(6):
        wk.f_rad[k] += f[k]
        wk.v_old[k] = v[k]
    for k in range(6):
        acc = 0.0
        for m in range(6):
            acc += pl.inv[k, m] * f[m]
        v[k] += h * acc
    for k in range(6):
        x[k] += h * v[k]
    return status


@compiled_helper
def connection_motion(pl, ten, st, wk):
    """The riser top's prescribed horizontal motion over the step just taken by the
    platform: returns (displacement [m], velocity change [m/s]) of the top node in the riser
    plane; the vertical velocity of each cylinder's connection point into ``wk.vconn_cyl``."""
    x, v, d = st.x, st.v, pl.d
    cx, cy, cz = pl.connection[0], pl.connection[1], pl.connection[2]
    top = st.rx.size - 1
    gxp = x[0] + x[4] * cz - x[5] * cy + cx
    gyp = x[1] + x[5] * cx - x[3] * cz + cy
    new_top_x = d[0] * gxp + d[1] * gyp
    v_conn_x = d[0] * (v[0] + v[4] * cz - v[5] * cy) + d[1] * (v[1] + v[5] * cx - v[3] * cz)
    for k in range(st.s_cyl.size):
        wk.vconn_cyl[k] = v[2] + v[3] * ten.cyl_y[k] - v[4] * ten.cyl_x[k]
    return new_top_x - st.rx[top], v_conn_x - st.vx[top]
