"""Moreau step of the tension ring with the anti-recoil valve in each cylinder
(docs/theory.md#anti-recoil-valve).

The step of :func:`tensim.solver.stick_slip.ring_step` with each active cylinder's force
``F_k(v_k) + V_k(v_k)``: the friction (set-valued at rest, ``|F_k| <= B1``) plus the valve's
quadratic damper ``V_k = c v|v|`` (``tensim.physics.recoil_valve.valve_force_raw``, limited to
``-cap_k`` on the recoil side by the cavitation floor). ``V_k`` is continuous, zero at rest and
non-decreasing in ``v``, so the inclusion ``m (u - v_free)/dt = sum_k (F_k + V_k)(v_conn_k - u)``
keeps its structure: ``G(u)`` increases with u and jumps by ``2 B1`` per cylinder at each
``v_conn_k``; the solution is a breakpoint where that group sticks, or the root of the
smooth ``G`` between two breakpoints. The valve slope (about ``2 Z`` at 2 m/s) is inside the
implicit solve, so it sets no step limit.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from tensim.physics.recoil_valve import valve_force_raw
from tensim.physics.tensioner_friction import slip_friction_raw, static_friction_bound_raw
from tensim.solver.stick_slip import _MAX_ITERATIONS

_valve_force = njit(cache=True)(valve_force_raw)


@njit(cache=True)
def _residual(u, mass, dt, v_free, v_conn, active, skip, law, c_valve, cap):
    """``G(u) = m (u - v_free)/dt - sum_k (F_k + V_k)(v_conn_k - u)`` and ``dG/du``."""
    value = mass * (u - v_free) / dt
    slope = mass / dt
    for k in range(v_conn.size):
        v = v_conn[k] - u
        if active[k] and not skip[k] and v != 0.0:
            force, d_force = slip_friction_raw(v, 1.0, *law)
            valve, d_valve = _valve_force(v, c_valve, cap[k])
            value -= force + valve
            slope += d_force + d_valve
    return value, slope


@njit(cache=True)
def _outward(u, direction, mass, dt, v_free, v_conn, active, skip, law, c_valve, cap):
    step = max(abs(v_free - u), 1e-3)
    point = u + direction * step
    while (
        _residual(point, mass, dt, v_free, v_conn, active, skip, law, c_valve, cap)[0] * direction
        < 0
    ):
        step *= 2.0
        point += direction * step
    return point


@njit(cache=True)
def _root(lo, hi, mass, dt, v_free, v_conn, active, skip, law, c_valve, cap):
    u = 0.5 * (lo + hi)
    for _ in range(_MAX_ITERATIONS):
        g, dg = _residual(u, mass, dt, v_free, v_conn, active, skip, law, c_valve, cap)
        if g > 0.0:
            hi = u
        else:
            lo = u
        candidate = u - g / dg
        if not lo < candidate < hi:
            candidate = 0.5 * (lo + hi)
        if abs(candidate - u) <= 1e-15 + 1e-13 * abs(u) or hi - lo <= 1e-15 + 1e-13 * abs(u):
            return candidate
        u = candidate
    return u


@njit(cache=True)
def ring_step_valve(
    mass,
    dt,
    ring_velocity,
    v_conn,
    hydraulic_total,
    active,
    law,
    c_valve,
    cap,
    friction,
    valve,
    rate,
    stuck,
    work,
):
    """Ring velocity [m/s] at the end of the step (module docstring).

    mass [kg] = 1/w; ``hydraulic_total`` [N]: gas + end stops of all cylinders (already in
    ``ring_velocity`` when 0); ``law`` the friction tuple of one cylinder; ``c_valve``
    [N s2/m2] and ``cap`` (n,) [N] of the valve. Writes per cylinder ``friction``,
    ``valve`` [N], ``rate`` [m/s] and ``stuck``; ``work`` (n,) scratch.
    """
    fs, stribeck, pressure = law[0], law[5], law[7]
    n = v_conn.size
    v_free = ring_velocity + dt * hydraulic_total / mass
    bound = static_friction_bound_raw(1.0, fs, stribeck, pressure)
    group = np.zeros(n, dtype=np.bool_)
    count = 0
    for k in range(n):
        if active[k]:
            j = count
            while j > 0 and work[j - 1] > v_conn[k]:
                work[j] = work[j - 1]
                j -= 1
            work[j] = v_conn[k]
            count += 1
    lower = -np.inf
    solution = np.inf
    share = 0.0
    i = 0
    for i in range(count + 1):
        if i == count:
            solution = np.inf
            break
        if i > 0 and work[i] == work[i - 1]:
            continue
        point = work[i]
        size = 0
        for k in range(n):
            group[k] = active[k] and v_conn[k] == point
            size += 1 if group[k] else 0
        g_mid, _ = _residual(point, mass, dt, v_free, v_conn, active, group, law, c_valve, cap)
        if bound > 0.0 and g_mid - size * bound <= 0.0 <= g_mid + size * bound:
            solution, share = point, g_mid / size
            break
        if g_mid - size * bound > 0.0:
            solution = -np.inf
            break
        lower = point
    if not math.isfinite(solution):
        group[:] = False
        upper = work[i] if solution == -np.inf else np.inf
        start = upper if upper < np.inf else v_free
        lo = (
            lower
            if lower > -np.inf
            else _outward(start, -1.0, mass, dt, v_free, v_conn, active, group, law, c_valve, cap)
        )
        hi = (
            upper
            if upper < np.inf
            else _outward(lo, 1.0, mass, dt, v_free, v_conn, active, group, law, c_valve, cap)
        )
        solution = _root(lo, hi, mass, dt, v_free, v_conn, active, group, law, c_valve, cap)
    for k in range(n):
        friction[k] = 0.0
        valve[k] = 0.0
        rate[k] = 0.0
        stuck[k] = False
        if group[k]:
            friction[k] = share
            stuck[k] = True
        elif active[k]:
            rate[k] = v_conn[k] - solution
            if rate[k] != 0.0:
                friction[k], _ = slip_friction_raw(rate[k], 1.0, *law)
                valve[k], _ = _valve_force(rate[k], c_valve, cap[k])
    return solution
