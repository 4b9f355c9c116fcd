"""The tensioner friction law compiled for the time-stepping kernels
(docs/theory.md#friction): the parts of :mod:`tensim.physics.tensioner` (Stribeck,
viscous, pressure-dependent), their sum on the slip branch with its slope, and the static
bound at rest. One definition, called by every kernel and by the implicit connection
steps of :mod:`tensim.solver.stick_slip`.
"""

from __future__ import annotations

from tensim.jit import compiled_helper
from tensim.physics.tensioner import pressure_friction_raw, stribeck_raw, viscous_raw

#: The friction part laws of :mod:`tensim.physics.tensioner`, compiled for the kernels.
stribeck_friction = compiled_helper(stribeck_raw)
viscous_friction = compiled_helper(viscous_raw)
pressure_friction = compiled_helper(pressure_friction_raw)


@compiled_helper
def slip_friction_raw(
    v: float,
    n: float,
    fs: float,
    fc: float,
    vl: float,
    kv: float,
    av: float,
    stribeck: bool,
    viscous: bool,
    pressure: bool,
) -> tuple[float, float]:
    """Friction of ``n`` cylinders [N] on the slip branch at stroke rate v != 0 [m/s].

    ``n [(Fc + (Fs - Fc) exp(-|v|/vl)) + kv |v|^av + Fs] sgn v`` (paper Eq. 5), each part
    switched by its flag and evaluated by the laws of :mod:`tensim.physics.tensioner`.
    Returns (force [N], d force / d|v| [N s/m]) (the slope for Newton's method).
    """
    speed = abs(v)
    force = 0.0
    slope = 0.0
    if stribeck:
        part = stribeck_friction(v, fs, fc, vl)
        force += part
        slope -= (abs(part) - fc) / vl  # (Fs - Fc) exp(-|v|/vl) / vl
    if viscous:
        force += viscous_friction(v, kv, av)
        if av == 1.0:
            slope += kv
        elif speed > 0.0:
            slope += kv * av * speed ** (av - 1.0)
    if pressure:
        force += pressure_friction(v, fs)
    return n * force, n * slope


@compiled_helper
def static_friction_bound_raw(n: float, fs: float, stribeck: bool, pressure: bool) -> float:
    """Largest friction of ``n`` cylinders at rest [N]: ``n (Fs [Stribeck] + Fs [pressure])``."""
    total = 0.0
    if stribeck:
        total += fs
    if pressure:
        total += fs
    return n * total
