"""Morison load on slender member segments, vectorised over segments (SI units).

For a segment of diameter ``D`` [m], length ``L`` [m] and unit tangent ``t``, in water of
density ``rho`` [kg/m3], with fluid velocity ``u`` and acceleration ``a_f`` (local) and member
velocity ``v`` and acceleration ``a_m`` at its centre (all (m, 3), global frame):

    u_rel = u - v,  u_t = (u_rel . t) t,  u_n = u_rel - u_t,  (.)_n likewise for a_f, a_m
    F = 1/2 rho Cd D L |u_n| u_n                                   (normal drag)
      + rho (pi D^2 / 4) L [(1 + Ca) a_f,n - Ca a_m,n]             (Froude-Krylov + added mass)
      + 1/2 rho Cd_axial pi D L |u_t| u_t                           (axial skin friction)

(DNV-RP-C205 Eq. 6.1 for the normal part, the independence principle: only the normal
components load a cylinder transversely). Force per unit length: pass ``length = 1``.

The function is plain numpy and also compiles with ``numba.njit`` (no Python objects; the
per-segment coefficients may be scalars or (m,) arrays); the tests check both give the
same numbers.
"""

from __future__ import annotations

import numpy as np


def morison_force(
    fluid_velocity: np.ndarray,
    fluid_acceleration: np.ndarray,
    member_velocity: np.ndarray,
    member_acceleration: np.ndarray,
    tangent: np.ndarray,
    diameter: np.ndarray | float,
    length: np.ndarray | float,
    cd_normal: np.ndarray | float,
    ca: np.ndarray | float,
    cd_axial: np.ndarray | float,
    rho: float,
) -> np.ndarray:
    """Morison force [N] on each of m segments, (m, 3); see the module docstring.

    fluid_velocity, member_velocity [m/s], fluid_acceleration, member_acceleration [m/s2],
    tangent (normalised here): (m, 3). diameter, length [m], cd_normal, ca, cd_axial [-]:
    scalars or (m,). rho [kg/m3].
    """
    m = tangent.shape[0]
    norm = np.sqrt(np.sum(tangent * tangent, axis=1)).reshape((m, 1))
    unit = tangent / norm
    relative = fluid_velocity - member_velocity
    along = np.sum(relative * unit, axis=1)
    normal = relative - along.reshape((m, 1)) * unit
    normal_speed = np.sqrt(np.sum(normal * normal, axis=1))
    fluid_normal = (
        fluid_acceleration - np.sum(fluid_acceleration * unit, axis=1).reshape((m, 1)) * unit
    )
    member_normal = (
        member_acceleration - np.sum(member_acceleration * unit, axis=1).reshape((m, 1)) * unit
    )
    ones = np.ones(m)
    drag = (0.5 * rho * cd_normal * diameter * length * normal_speed * ones).reshape((m, 1))
    volume = 0.25 * np.pi * diameter * diameter * length * ones
    froude_krylov = (rho * (1.0 + ca) * volume).reshape((m, 1))
    added = (rho * ca * volume).reshape((m, 1))
    skin = 0.5 * rho * cd_axial * np.pi * diameter * length * np.abs(along) * along * ones
    return (
        drag * normal
        + froude_krylov * fluid_normal
        - added * member_normal
        + skin.reshape((m, 1)) * unit
    )


def morison_point(
    u: float,
    w: float,
    ax: float,
    az: float,
    vx: float,
    vz: float,
    tx: float,
    tz: float,
    diameter: float,
    length: float,
    cd_normal: float,
    ca: float,
    cd_axial: float,
    rho: float,
) -> tuple[float, float]:
    """:func:`morison_force` for one segment in a vertical plane, member acceleration zero.

    Fluid velocity (u, w) [m/s] and acceleration (ax, az) [m/s2], member velocity (vx, vz)
    [m/s], unit tangent (tx, tz): the same equations (module docstring) written on scalars,
    so a compiled loop evaluates them without allocating. Returns the force (fx, fz) [N].
    """
    ru, rw = u - vx, w - vz
    along = ru * tx + rw * tz
    nu, nw = ru - along * tx, rw - along * tz
    speed = (nu * nu + nw * nw) ** 0.5
    drag = 0.5 * rho * cd_normal * diameter * length * speed
    a_along = ax * tx + az * tz
    inertia = rho * (1.0 + ca) * 0.25 * np.pi * diameter * diameter * length
    skin = 0.5 * rho * cd_axial * np.pi * diameter * length * abs(along) * along
    fx = drag * nu + inertia * (ax - a_along * tx) + skin * tx
    fz = drag * nw + inertia * (az - a_along * tz) + skin * tz
    return fx, fz
