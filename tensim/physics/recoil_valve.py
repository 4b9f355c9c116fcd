"""Anti-recoil valve between a tensioner cylinder's rod side and its HP accumulator
(docs/theory.md#anti-recoil-valve).

Oil flow from the accumulator into the rod side of one cylinder is ``Q = -A_r ds/dt``
[m3/s] (the HP gas volume is ``V_A0 - A_r s``: when the stroke decreases the gas expands
and oil flows into the cylinder). Through the valve of area ``A_v`` and discharge
coefficient ``C_d`` (and an optional line of loss coefficient ``K`` and area ``A_l``)::

    dp = rho_o Q |Q| / 2 (1 / (C_d^2 A_v^2) + K / A_l^2)
    p_rod = max(p_gas - dp, p_floor)          (cavitation floor)

so each cylinder's upward pull ``p_rod A_r - p_B A_p`` loses ``A_r dp``: with ``Q = -A_r v``
that is a force ``c v |v|`` added to the tension like the friction (``sgn v``),
``c = rho_o A_r^3 / 2 (1 / (C_d^2 A_v^2) + K / A_l^2)`` [N s2/m2], limited on the recoil side
(v < 0) to ``-A_r (p_gas - p_floor)``. The ``*_raw`` functions take floats only and compile
with numba.
"""

from __future__ import annotations

import math

from numba.extending import register_jitable


@register_jitable
def valve_area_raw(t, t_trigger, lag, closing_time, open_area, min_area):
    """Valve area [m2] at time t [s]: ``open_area`` until ``t_trigger + lag``, then linear to
    ``min_area`` over ``closing_time`` [s]. ``t_trigger = inf``: not triggered (open)."""
    start = t_trigger + lag
    if t <= start:
        return open_area
    if closing_time <= 0.0 or t >= start + closing_time:
        return min_area
    return open_area + (min_area - open_area) * (t - start) / closing_time


def valve_pressure_drop_raw(q, rho, cd, area):
    """Valve pressure drop [Pa]: ``rho Q |Q| / (2 C_d^2 A_v^2)`` (signed like Q [m3/s])."""
    return rho * q * abs(q) / (2.0 * cd * cd * area * area)


def line_pressure_drop_raw(q, rho, k, area):
    """Line loss [Pa]: ``K rho Q |Q| / (2 A_l^2)`` (signed like Q; 0 for K = 0)."""
    return k * rho * q * abs(q) / (2.0 * area * area)


@register_jitable
def valve_coefficient_raw(ar, rho, cd, area, k_line, line_area):
    """Coefficient ``c`` [N s2/m2] of the cylinder force ``c v |v|`` (module docstring)."""
    inverse = 1.0 / (cd * cd * area * area)
    if k_line > 0.0:
        inverse += k_line / (line_area * line_area)
    return 0.5 * rho * ar**3 * inverse


@register_jitable
def valve_force_raw(v, c, cap):
    """Valve force on one cylinder's tension [N] and its slope dF/dv [N s/m].

    ``c v |v|`` with stroke rate v [m/s]; for v < 0 (oil into the rod side) not below
    ``-cap`` [N] (``cap = A_r (p_gas - p_floor)``: the rod side at the cavitation floor).
    """
    force = c * v * abs(v)
    if v < 0.0 and force < -cap:
        return -cap, 0.0
    return force, 2.0 * c * abs(v)


@register_jitable
def valve_cap_raw(ar, p_gas, floor):
    """Largest recoil-side valve force of one cylinder [N]: ``A_r max(p_gas - p_floor, 0)``
    (the rod side at the cavitation floor)."""
    return ar * max(p_gas - floor, 0.0)


@register_jitable
def rod_side_pressure_raw(p_gas, dp, floor):
    """Rod-side pressure [Pa]: gas pressure minus the valve and line drop, at least the floor."""
    return max(p_gas - dp, floor)


def terminal_rise_speed(cd, area, ar, dp, rho):
    """Steady stroke-rate magnitude [m/s] through a fixed orifice under a pressure drop dp [Pa]:
    ``v_t = (C_d A_v / A_r) sqrt(2 dp / rho_o)`` (``A_r v_t = Q``)."""
    if dp <= 0.0:
        return 0.0
    return cd * area / ar * math.sqrt(2.0 * dp / rho)
