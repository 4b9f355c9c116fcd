"""The stick/slip steps of the tensioner connection: Moreau-type steps on the stroke
(docs/theory.md#stick-slip-and-the-moreau-step).

At each stroke reversal the riser (axial EA/L about 2.9 MN/m) is far stiffer than the gas
(about 0.2 MN/m for 3 cylinders), so the stroke *sticks* while the platform turns and the
friction swings from ``+2 Fs`` to ``-2 Fs`` per cylinder. An explicit smooth sign would be a
damper of slope ``2 n Fs / v_eps``: unstable at any practical dt. Here the friction is the
unknown of a velocity-level step instead.

**The step.** Let ``v`` [m/s] be the stroke rate at the end of the step, ``m_eff`` [kg] the
effective mass of the stroke degree of freedom (the riser-top node's mass when the platform
motion is given; ``1 / (1/m_riser + 1/m_platform)`` for two free bodies) and ``v_free`` the
stroke rate at the end of the step with every force but friction applied explicitly. The
friction ``F`` (all cylinders, positive adds tension) changes the stroke rate by
``-dt F / m_eff``::

    v = v_free - dt F / m_eff
    stick:  F* = m_eff v_free / dt  (keeps v = 0);  stuck if |F*| <= B = n (Fs + Fs)
    slip:   m_eff v / dt + n F_fr(v) = F*,  sgn v = sgn F*          (scalar, implicit)

``B`` counts only the rest parts switched on (Stribeck ``Fs`` and pressure-dependent ``Fs``).
For ``v > 0`` the left side ``h(v)`` rises from ``h(0+) = B < F*`` to ``h(F* dt/m_eff) > F*``,
so the root is bracketed on ``(0, F* dt / m_eff]``. ``h`` is monotone (one root) when
``m_eff / dt > n ((Fs - Fc) / vl - kv)`` (the steepest negative slope of the Stribeck part,
at ``v = 0+``, partly offset by the viscous slope for ``av = 1``); with 30 t and dt = 1 ms
the left side is 3e7 N s/m against 1.0e6 N s/m. :func:`connection_is_monotone` checks it.
The root is found by Newton's method safeguarded by bisection on the bracket.

**Stick onsets and the tension extremes.** In continuous time the tension peaks at the
instant the stroke sticks: as ``v -> 0`` on the slip branch the friction tends to
``+-B`` and the tension to ``n F_hyd(s_ext) +- B`` (``n [F_hyd +- 2 Fs]``); at the onset the
constraint force jumps inside the bound (the riser top stops decelerating relative to
the platform), so the peak is a spike a few ms wide and the tension of the first stuck
step under-reads it by an amount that depends on dt (about 0.5 % of the range at 2 ms).
:func:`stick_onset_tension` gives the exact one-sided limit at the onset; the solver's
statistics include it as an event value, which removes the dt dependence of the range.

**The anti-recoil valve** (docs/theory.md#anti-recoil-valve). After a release each
cylinder's force is ``F_k(v_k) + V_k(v_k)``: the friction plus the valve's quadratic damper
``V_k = c v|v|`` (:func:`tensim.physics.recoil_valve.valve_force_raw`, limited to ``-cap_k``
on the recoil side by the cavitation floor). ``V_k`` is continuous, zero at rest and
non-decreasing in ``v``, so :func:`ring_step` keeps its structure with the valve in the
smooth part of ``G``; its slope (about ``2 Z`` at 2 m/s) is inside the implicit solve and
sets no step limit.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from tensim.jit import compiled_helper
from tensim.physics.recoil_valve import valve_force_raw
from tensim.physics.tensioner import Tensioner
from tensim.physics.tensioner_friction import slip_friction_raw, static_friction_bound_raw

_MAX_ITERATIONS = 100


class RingValve(NamedTuple):
    """The anti-recoil valve of every cylinder in :func:`ring_step` (module docstring)."""

    coefficient: float  # c [N s2/m2] of the damper c v|v|
    cap: np.ndarray  # (n,) recoil-side limit of each cylinder's valve force [N]
    force: np.ndarray  # (n,) written: each cylinder's valve force over the step [N]


@compiled_helper
def friction_step(
    v_free: float,
    effective_mass: float,
    dt: float,
    n: float,
    fs: float,
    fc: float,
    vl: float,
    kv: float,
    av: float,
    stribeck: bool,
    viscous: bool,
    pressure: bool,
) -> tuple[float, float, bool]:
    """Moreau step of the stroke degree of freedom (module docstring).

    v_free [m/s]: stroke rate at the end of the step without friction; effective_mass
    [kg]; dt [s]; n active cylinders; fs, fc [N], vl [m/s], kv [N s/m], av [-] and the three
    part switches of one cylinder. Returns (friction of all cylinders [N], stroke rate at
    the end of the step [m/s], stuck flag). With no rest friction (``B = 0``: gas-only
    model, or viscous only) the step never sticks and reduces to the explicit update.
    """
    rate = effective_mass / dt
    f_stick = rate * v_free
    bound = static_friction_bound_raw(n, fs, stribeck, pressure)
    if bound > 0.0 and abs(f_stick) <= bound:
        return f_stick, 0.0, True
    target = abs(f_stick)
    if target == 0.0:
        return 0.0, 0.0, False
    low = 0.0
    high = target / rate
    v = high
    for _ in range(_MAX_ITERATIONS):
        force, slope = slip_friction_raw(v, n, fs, fc, vl, kv, av, stribeck, viscous, pressure)
        residual = rate * v + force - target
        if residual > 0.0:
            high = v
        else:
            low = v
        step = residual / (rate + slope)
        candidate = v - step
        if not (low < candidate < high):
            candidate = 0.5 * (low + high)
        if abs(candidate - v) <= 1e-15 + 1e-13 * v or high - low <= 1e-15 + 1e-13 * v:
            v = candidate
            break
        v = candidate
    v = math.copysign(v, f_stick)
    force, _ = slip_friction_raw(v, n, fs, fc, vl, kv, av, stribeck, viscous, pressure)
    return force, v, False


@compiled_helper
def riser_top_step(
    mass: float,
    dt: float,
    riser_velocity: float,
    platform_velocity: float,
    other_force: float,
    hydraulic_force: float,
    n: float,
    fs: float,
    fc: float,
    vl: float,
    kv: float,
    av: float,
    stribeck: bool,
    viscous: bool,
    pressure: bool,
) -> tuple[float, float, bool, float]:
    """Symplectic-Euler velocity update of the riser-top node with the implicit friction.

    mass [kg] of the top node; riser_velocity [m/s] (vertical, up) at the start of the step;
    platform_velocity [m/s]: the connection point's vertical velocity over the step (its
    displacement increment / dt); other_force [N]: riser top element, weight, buoyancy,
    damping (explicit, up positive); hydraulic_force [N]: ``n F_hyd(s)`` plus end stop, all
    cylinders. The stroke rate is ``v = platform_velocity - riser_velocity``.
    Returns (friction [N], stroke rate [m/s], stuck flag, riser velocity at the end [m/s]).
    """
    free_velocity = riser_velocity + dt * (other_force + hydraulic_force) / mass
    friction, v, stuck = friction_step(
        platform_velocity - free_velocity,
        mass,
        dt,
        n,
        fs,
        fc,
        vl,
        kv,
        av,
        stribeck,
        viscous,
        pressure,
    )
    return friction, v, stuck, platform_velocity - v


@compiled_helper
def _ring_residual(u, mass, dt, v_free, v_conn, weight, law, valve):
    """``G(u) = m (u - v_free) / dt - sum_k (F_k + V_k)(v_conn_k - u)`` and ``dG/du``.

    The sum runs over the cylinders with ``weight[k] > 0``, each with the slip law of one
    cylinder (``law`` = (fs, fc, vl, kv, av, stribeck, viscous, pressure); F(0) = 0) times
    its weight: cylinders with equal ``v_conn`` are evaluated once (:func:`_weights`). The
    valve's ``V_k`` only with a :class:`RingValve` (else None).
    """
    value = mass * (u - v_free) / dt
    slope = mass / dt
    for k in range(v_conn.size):
        v = v_conn[k] - u
        if weight[k] > 0.0 and v != 0.0:
            force, d_force = slip_friction_raw(v, weight[k], *law)
            if valve is not None:
                damper, d_damper = valve_force_raw(v, valve.coefficient, valve.cap[k])
                force += damper
                d_force += d_damper
            value -= force
            slope += d_force
    return value, slope


@compiled_helper
def _weights(v_conn, active, skip, weight, valve):
    """Multiplicity of each active, not ``skip``-ped (``skip[k] != 0``) cylinder among those
    with the same ``v_conn`` (the first of a group counts them all, the others 0). With a
    valve every cylinder counts alone (each has its own cap)."""
    for k in range(v_conn.size):
        weight[k] = 0.0
        if not active[k] or skip[k] != 0.0:
            continue
        if valve is not None:
            weight[k] = 1.0
            continue
        first = k
        for j in range(k):
            if active[j] and skip[j] == 0.0 and v_conn[j] == v_conn[k]:
                first = j
                break
        weight[first] += 1.0


@compiled_helper
def _outward(u, direction, mass, dt, v_free, v_conn, weight, law, valve):
    """A point beyond ``u`` in ``direction`` (-1 or +1) where G has that direction's sign."""
    step = max(abs(v_free - u), 1e-3)
    point = u + direction * step
    while _ring_residual(point, mass, dt, v_free, v_conn, weight, law, valve)[0] * direction < 0:
        step *= 2.0
        point += direction * step
    return point


@compiled_helper
def _root(lo, hi, mass, dt, v_free, v_conn, weight, law, valve):
    """Root of the smooth G on (lo, hi) (G(lo) < 0 < G(hi)): Newton safeguarded by bisection."""
    u = 0.5 * (lo + hi)
    for _ in range(_MAX_ITERATIONS):
        g, dg = _ring_residual(u, mass, dt, v_free, v_conn, weight, law, valve)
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


@compiled_helper
def _sorted_breakpoints(v_conn, active, out):
    """The active cylinders' ``v_conn`` in increasing order into ``out`` (insertion sort);
    returns their number."""
    count = 0
    for k in range(v_conn.size):
        if active[k]:
            j = count
            while j > 0 and out[j - 1] > v_conn[k]:
                out[j] = out[j - 1]
                j -= 1
            out[j] = v_conn[k]
            count += 1
    return count


@compiled_helper
def _slip_root(lower, upper, mass, dt, v_free, v_conn, active, group, weight, law, valve):
    """Ring velocity with every cylinder slipping: the root of the smooth G between the
    breakpoints ``lower`` and ``upper`` (bracketed outward where they are infinite); clears
    the sticking ``group``."""
    for k in range(v_conn.size):
        group[k] = 0.0
    _weights(v_conn, active, group, weight, valve)
    start = upper if upper < np.inf else v_free
    lo = (
        lower
        if lower > -np.inf
        else _outward(start, -1.0, mass, dt, v_free, v_conn, weight, law, valve)
    )
    hi = (
        upper if upper < np.inf else _outward(lo, 1.0, mass, dt, v_free, v_conn, weight, law, valve)
    )
    return _root(lo, hi, mass, dt, v_free, v_conn, weight, law, valve)


@compiled_helper
def _cylinder_forces(solution, share, v_conn, active, group, law, friction, rate, stuck, valve):
    """Each cylinder's friction, stroke rate and stuck flag (and valve force) at the ring
    velocity ``solution``: the sticking ``group`` shares ``share``, the others slip."""
    for k in range(v_conn.size):
        friction[k] = 0.0
        rate[k] = 0.0
        stuck[k] = False
        if valve is not None:
            valve.force[k] = 0.0
        if group[k] != 0.0:
            friction[k] = share
            stuck[k] = True
        elif active[k]:
            rate[k] = v_conn[k] - solution
            if k > 0 and active[k - 1] and group[k - 1] == 0.0 and rate[k - 1] == rate[k]:
                friction[k] = friction[k - 1]  # the same law at the same rate
            elif rate[k] != 0.0:
                friction[k], _ = slip_friction_raw(rate[k], 1.0, *law)
            if valve is not None and rate[k] != 0.0:
                valve.force[k], _ = valve_force_raw(rate[k], valve.coefficient, valve.cap[k])


@compiled_helper
def ring_step(
    mass: float,
    dt: float,
    ring_velocity: float,
    v_conn: np.ndarray,
    other_force: float,
    hydraulic: np.ndarray,
    active: np.ndarray,
    fs: float,
    fc: float,
    vl: float,
    kv: float,
    av: float,
    stribeck: bool,
    viscous: bool,
    pressure: bool,
    friction: np.ndarray,
    rate: np.ndarray,
    stuck: np.ndarray,
    work: np.ndarray,
    valve: RingValve | None = None,
) -> float:
    """Moreau step of a tension ring held by several cylinders, each with its own stroke.

    The ring (riser top node, vertical velocity ``u``, mass [kg]) is pulled by every active
    cylinder k with ``hydraulic[k]`` (gas + end stop, explicit) and its friction ``F_k``, a
    set-valued function of the stroke rate ``v_k = v_conn[k] - u`` (``|F_k| <= B1`` at rest,
    ``B1 = Fs + Fs``). The step solves the monotone inclusion

        m (u - v_free) / dt = sum_k F_k(v_conn_k - u),   v_free = u0 + dt (other + sum hyd) / m

    ``G(u)`` (left minus right side) increases with u (``m/dt`` exceeds the Stribeck slopes,
    :func:`connection_is_monotone`) and jumps up by ``2 B1`` per cylinder where u crosses a
    ``v_conn_k``: the solution is either such a breakpoint, where that group of cylinders
    sticks and takes the friction that closes the balance (shared equally), or the root of
    the smooth G between two breakpoints (all slipping). With all cylinders at one point
    this is exactly :func:`riser_top_step` with ``n`` cylinders. Writes ``friction``,
    ``rate`` and ``stuck`` (per cylinder) and returns the ring's velocity at the end of the
    step; ``work`` (3 n,) is scratch. Inactive (failed) cylinders get zeros. ``valve``: the
    anti-recoil valve's damper added to each cylinder's force (module docstring; writes
    ``valve.force``), None without one.
    """
    law = (fs, fc, vl, kv, av, stribeck, viscous, pressure)
    n = v_conn.size
    pulled = 0.0
    for k in range(n):
        if active[k]:
            pulled += hydraulic[k]
    v_free = ring_velocity + dt * (other_force + pulled) / mass
    bound = static_friction_bound_raw(1.0, fs, stribeck, pressure)
    group = work[n : 2 * n]  # 1.0: in the sticking group
    weight = work[2 * n : 3 * n]
    for k in range(n):
        group[k] = 0.0
    count = _sorted_breakpoints(v_conn, active, work)
    lower = -np.inf
    solution = np.inf
    share = 0.0
    for i in range(count + 1):
        if i == count:  # beyond the last breakpoint
            solution = np.inf
            break
        if i > 0 and work[i] == work[i - 1]:
            continue
        point = work[i]
        size = 0
        for k in range(n):
            group[k] = 1.0 if active[k] and v_conn[k] == point else 0.0
            size += 1 if group[k] != 0.0 else 0
        _weights(v_conn, active, group, weight, valve)
        g_mid, _ = _ring_residual(point, mass, dt, v_free, v_conn, weight, law, valve)
        if bound > 0.0 and g_mid - size * bound <= 0.0 <= g_mid + size * bound:
            solution, share = point, g_mid / size  # the group sticks and closes the balance
            break
        if g_mid - size * bound > 0.0:  # G(point-) > 0: the root lies below this point
            solution = -np.inf
            break
        lower = point
    if not math.isfinite(solution):  # all slip: the root of the smooth G in (lower, upper)
        upper = work[i] if solution == -np.inf else np.inf
        solution = _slip_root(
            lower, upper, mass, dt, v_free, v_conn, active, group, weight, law, valve
        )
    _cylinder_forces(solution, share, v_conn, active, group, law, friction, rate, stuck, valve)
    return solution


@compiled_helper
def stick_onset_tension(hydraulic_force: float, approach_stroke_rate: float, bound: float) -> float:
    """Continuous-time tension extreme at a slip-to-stick transition [N].

    ``n F_hyd(s_ext) + B sgn(v_approach)``: the one-sided limit of the slip friction as the
    stroke rate tends to zero from the side it approached on (``B = n (Fs + Fs)``).
    """
    return hydraulic_force + math.copysign(bound, approach_stroke_rate)


def connection_is_monotone(tensioner: Tensioner, effective_mass: float, dt: float) -> bool:
    """Whether the slip equation has a unique root: ``m_eff/dt > n ((Fs - Fc)/vl - kv)``.

    Conservative: the viscous slope counts only for ``av >= 1`` (for ``av < 1`` it is
    infinite at rest and the condition holds anyway near ``v = 0``).
    """
    if tensioner.model != "hysteretic" or not tensioner.stribeck:
        return True
    fs, fc = tensioner.static_friction, tensioner.coulomb_friction
    viscous = tensioner.viscous_coefficient if tensioner.viscous else 0.0
    steepest = tensioner.n_active * ((fs - fc) / tensioner.stribeck_velocity - viscous)
    return effective_mass / dt > steepest


def friction_arguments(tensioner: Tensioner) -> tuple[Any, ...]:
    """``(n, fs, fc, vl, kv, av, stribeck, viscous, pressure)`` for the njit kernels.

    All switches are off outside the hysteretic model (gas only).
    """
    on = tensioner.model == "hysteretic"
    return (
        float(tensioner.n_active),
        tensioner.static_friction,
        tensioner.coulomb_friction,
        tensioner.stribeck_velocity,
        tensioner.viscous_coefficient,
        tensioner.viscous_exponent,
        on and tensioner.stribeck,
        on and tensioner.viscous,
        on and tensioner.pressure,
    )


def gas_arguments(tensioner: Tensioner) -> tuple[float, ...]:
    """``(Ar, Ap, VA0, PA0, VB0, PB0, k)`` for :func:`hydraulic_force_raw` in a kernel."""
    return tensioner.gas_parameters
