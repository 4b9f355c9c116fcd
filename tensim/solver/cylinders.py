"""The tensioner's cylinders in the compiled loops (docs/theory.md#tensioner).

Per cylinder: the gas force of the selected model (Eq. 7, or its tangent for ``linear``),
gas plus end stop, the stroke from the platform's motion, the split of the friction into the
output channels' parts, and the checks on the gas volumes. The laws are those of
:mod:`tensim.physics.tensioner` and :mod:`tensim.physics.tensioner_friction`; the functions
taking ``ten``, ``st`` read the imex loop's named tuples (:mod:`tensim.solver.imex_inputs`).
"""

from __future__ import annotations

from tensim.jit import compiled_entry, compiled_helper
from tensim.physics.tensioner import end_stop_raw, gas_margins_raw, hydraulic_force_raw
from tensim.physics.tensioner_friction import (
    pressure_friction,
    stribeck_friction,
    viscous_friction,
)


@compiled_helper
def gas_force(s, gas, linear, f_lin, k_lin, s_lin):
    """Gas force of one cylinder [N]: Eq. (7) (``gas`` = Ar, Ap, VA0, PA0, VB0, PB0, k), or
    the tangent ``f_lin + k_lin (s - s_lin)`` of the ``linear`` model."""
    if linear:
        return f_lin + k_lin * (s - s_lin)
    return hydraulic_force_raw(s, gas[0], gas[1], gas[2], gas[3], gas[4], gas[5], gas[6])


@compiled_helper
def gas_volume_lost(s, gas):
    """Whether a gas volume of a cylinder at stroke s [m] has reached zero."""
    hp, lp = gas_margins_raw(s, gas[0], gas[1], gas[2], gas[4])
    return hp <= 0.0 or lp <= 0.0


@compiled_helper
def friction_parts(friction, v, stuck, fs, fc, vl, kv, av, stribeck, viscous, pressure):
    """(Stribeck, viscous, pressure) split of one cylinder's friction [N].

    Slipping: each part of Eq. (5) at the stroke rate (the laws of
    :mod:`tensim.physics.tensioner`). Stuck: the constraint force split between the rest
    parts that are on (Stribeck Fs and pressure Fs, equal shares).
    """
    if stuck:
        parts = (1.0 if stribeck else 0.0) + (1.0 if pressure else 0.0)
        if parts == 0.0:
            return 0.0, 0.0, 0.0
        share = friction / parts
        return (share if stribeck else 0.0), 0.0, (share if pressure else 0.0)
    a = stribeck_friction(v, fs, fc, vl) if stribeck else 0.0
    b = viscous_friction(v, kv, av) if viscous else 0.0
    c = pressure_friction(v, fs) if pressure else 0.0
    return a, b, c


@compiled_helper
def cylinder_strokes(x, top_z, ten, connection, s_cyl):
    """Stroke of each cylinder [m] into ``s_cyl``; returns the stroke and relative
    displacement [m] at the moonpool centre."""
    cz = connection[2]
    for k in range(s_cyl.size):
        s_cyl[k] = (
            ten.s_ref
            + (x[2] + x[3] * ten.cyl_y[k] - x[4] * ten.cyl_x[k] + cz - top_z)
            - ten.rd_ref_cyl[k]
        )
    z_conn = x[2] + x[3] * connection[1] - x[4] * connection[0] + cz
    return ten.s_ref + (z_conn - top_z) - ten.rd_ref, z_conn - top_z


@compiled_entry
def hydraulic(ten, s, v):
    """Gas plus end-stop force of one cylinder [N] at stroke s [m], stroke rate v [m/s]."""
    return gas_force(s, ten.gas, ten.linear, ten.f_lin, ten.k_lin, ten.s_lin) + end_stop_raw(
        s, v, ten.limit, ten.es_k, ten.es_c
    )


@compiled_helper
def same_cylinder(st, ten, k):
    """Whether cylinder k has the previous one's stroke and rate (both active): the same
    hydraulic force (cylinders on one ring with no tilt lever arm)."""
    return (
        k > 0
        and ten.active[k - 1]
        and st.s_cyl[k] == st.s_cyl[k - 1]
        and st.rate_cyl[k] == st.rate_cyl[k - 1]
    )


@compiled_helper
def extreme_stroke(st, ten):
    """The stroke [m] of the active cylinder farthest from mid-stroke."""
    extreme = 0.0
    for k in range(st.s_cyl.size):
        if ten.active[k] and abs(st.s_cyl[k]) > abs(extreme):
            extreme = st.s_cyl[k]
    return extreme
