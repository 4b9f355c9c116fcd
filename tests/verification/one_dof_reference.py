"""The one-degree-of-freedom stick-slip reference of the tensioner connection
(docs/theory.md#one-degree-of-freedom-connection-reference), used by
``test_connection_one_dof.py``: the connection point heaves as prescribed, the riser top is
one mass on one axial spring, and the tensioner acts through the implicit connection step
:func:`tensim.solver.stick_slip.riser_top_step` of the reference integrator.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numba import njit

from tensim.physics.tensioner import (
    Tensioner,
    end_stop_raw,
    hydraulic_force_raw,
    hydraulic_stiffness_raw,
)
from tensim.physics.tensioner_friction import static_friction_bound_raw
from tensim.solver.stick_slip import (
    friction_arguments,
    gas_arguments,
    riser_top_step,
    stick_onset_tension,
)


@njit(cache=True, error_model="numpy")
def _platform_heave(t: float, amplitude: float, omega: float, ramp_time: float) -> float:
    """Prescribed heave at the connection [m]: ``r(t) A sin(w t)``, half-cosine ramp r."""
    ramp = 1.0
    if t < ramp_time:
        ramp = 0.5 * (1.0 - math.cos(math.pi * t / ramp_time))
    return ramp * amplitude * math.sin(omega * t)


@njit(cache=True, error_model="numpy")
def _one_dof_kernel(
    amplitude,
    period,
    ramp_time,
    spring,
    mass,
    damping,
    dt,
    n_steps,
    s0,
    linear,
    gas,
    stop,
    friction_args,
):
    """Time loop of the 1-DOF reference; arrays per step, stick-onset and breakaway events."""
    ar, ap, va0, pa0, vb0, pb0, k = gas
    n, fs, fc, vl, kv, av, stribeck, viscous, pressure = friction_args
    limit, stop_stiffness, stop_damping = stop
    bound = static_friction_bound_raw(n, fs, stribeck, pressure)
    f0 = hydraulic_force_raw(s0, ar, ap, va0, pa0, vb0, pb0, k)
    k0 = hydraulic_stiffness_raw(s0, ar, ap, va0, pa0, vb0, pb0, k)
    preload = n * f0  # static tension = spring preload + weight
    omega = 2.0 * math.pi / period
    tension = np.empty(n_steps)
    hydraulic = np.empty(n_steps)
    stroke = np.empty(n_steps)
    rate = np.empty(n_steps)
    riser = np.empty(n_steps)
    platform = np.empty(n_steps)
    stuck = np.zeros(n_steps, dtype=np.bool_)
    onset_step = np.empty(n_steps // 2 + 1, dtype=np.int64)
    onset_tension = np.empty(n_steps // 2 + 1)
    breakaway_step = np.empty(n_steps // 2 + 1, dtype=np.int64)
    n_onsets = 0
    n_breakaways = 0
    s, v, u, z = s0, 0.0, 0.0, 0.0
    zp_old = 0.0
    was_stuck = False
    for i in range(n_steps):
        t_new = (i + 1) * dt
        zp = _platform_heave(t_new, amplitude, omega, ramp_time)
        up = (zp - zp_old) / dt
        if linear:
            gas_force = n * (f0 + k0 * (s - s0))
        else:
            gas_force = n * hydraulic_force_raw(s, ar, ap, va0, pa0, vb0, pb0, k)
        gas_force += n * end_stop_raw(s, v, limit, stop_stiffness, stop_damping)
        other = -preload - spring * z - damping * u
        friction, v_new, now_stuck, u = riser_top_step(
            mass, dt, u, up, other, gas_force, n, fs, fc, vl, kv, av, stribeck, viscous, pressure
        )
        if now_stuck and not was_stuck and v != 0.0:
            onset_step[n_onsets] = i
            onset_tension[n_onsets] = stick_onset_tension(gas_force, v, bound)
            n_onsets += 1
        if was_stuck and not now_stuck:
            breakaway_step[n_breakaways] = i - 1
            n_breakaways += 1
        v = v_new
        s += dt * v
        z += dt * u
        zp_old = zp
        was_stuck = now_stuck
        tension[i] = gas_force + friction
        hydraulic[i] = gas_force
        stroke[i] = s
        rate[i] = v
        riser[i] = z
        platform[i] = zp
        stuck[i] = now_stuck
    return (
        tension,
        hydraulic,
        stroke,
        rate,
        riser,
        platform,
        stuck,
        onset_step[:n_onsets],
        onset_tension[:n_onsets],
        breakaway_step[:n_breakaways],
    )


def run_one_dof_reference(
    tensioner: Tensioner,
    amplitude: float,
    period: float,
    spring: float,
    mass: float,
    damping_ratio: float,
    dt: float,
    duration: float,
    ramp_periods: float = 3.0,
    window_periods: int = 2,
) -> dict[str, Any]:
    """The one-degree-of-freedom stick-slip reference of
    docs/theory.md#one-degree-of-freedom-connection-reference.

    The connection point heaves ``A sin(2 pi t / T)`` (half-cosine ramp over
    ``ramp_periods``); the riser top is a mass ``mass`` [kg] on an axial spring ``spring``
    [N/m] to the wellhead with ``damping_ratio`` of critical damping, pulled up by the
    tensioner at its operating stroke ``s0`` (static: spring preload + weight =
    ``n F_hyd(s0)``). Stroke ``s = s0 + z_platform - z_riser``. Integrated with the implicit
    connection (:func:`riser_top_step`) at fixed ``dt`` [s] for ``duration`` [s].

    Returns a dict of every-step arrays (``time``, ``tension`` [N], ``hydraulic_force``,
    ``stroke`` [m], ``stroke_rate`` [m/s], ``riser_z``, ``platform_z`` [m], ``stuck``),
    events (``onset_time``, ``onset_tension``, ``breakaway_time``, ``breakaway_tension``)
    and statistics over the last ``window_periods`` periods: ``tension_min``/``max`` (every
    step and the stick-onset event values), ``step_tension_min``/``max`` (steps only),
    ``stroke_min``/``max``, ``stuck_fraction``.
    """
    n_steps = round(duration / dt)
    critical = 2.0 * math.sqrt(spring * mass)
    stop = (tensioner.stroke_limit, tensioner.end_stop_stiffness, tensioner.end_stop_damping)
    out = _one_dof_kernel(
        float(amplitude),
        float(period),
        ramp_periods * period,
        float(spring),
        float(mass),
        damping_ratio * critical,
        float(dt),
        n_steps,
        tensioner.operating_stroke,
        tensioner.model == "linear",
        gas_arguments(tensioner),
        stop,
        friction_arguments(tensioner),
    )
    tension, hydraulic, stroke, rate, riser, platform, stuck, i_on, t_on, i_off = out
    time = dt * np.arange(1, n_steps + 1)
    window = time > time[-1] - window_periods * period + 1e-9 * period
    on_window = window[i_on]
    extremes = np.concatenate([tension[window], t_on[on_window]])
    return {
        "time": time,
        "tension": tension,
        "hydraulic_force": hydraulic,
        "stroke": stroke,
        "stroke_rate": rate,
        "riser_z": riser,
        "platform_z": platform,
        "stuck": stuck,
        "onset_time": time[i_on],
        "onset_tension": t_on,
        "onset_hydraulic_force": hydraulic[i_on],
        "breakaway_time": time[i_off],
        "breakaway_tension": tension[i_off],
        "tension_min": float(extremes.min()),
        "tension_max": float(extremes.max()),
        "step_tension_min": float(tension[window].min()),
        "step_tension_max": float(tension[window].max()),
        "stroke_min": float(stroke[window].min()),
        "stroke_max": float(stroke[window].max()),
        "stuck_fraction": float(np.mean(stuck[window])),
    }
