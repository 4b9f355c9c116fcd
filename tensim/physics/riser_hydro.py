"""Morison loads on the lumped-mass riser (docs/theory.md#hydrodynamic-loads): node
tangents, the node mass matrices with the normal added mass, and the drag and inertia
loads of the relative flow at every node. Compiled with numba, called by both kernels.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from tensim.physics.morison import morison_force, morison_point

_morison = njit(cache=True)(morison_force)
_morison_point = njit(cache=True)(morison_point)


@njit(cache=True, error_model="numpy")
def node_tangents(x: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangent at each node [-], (N+1,) x 2: the mean of the adjacent element directions."""
    n = x.size - 1
    tx = np.zeros(n + 1)
    tz = np.zeros(n + 1)
    for j in range(n):
        dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
        length = math.sqrt(dx * dx + dz * dz)
        for i in (j, j + 1):
            tx[i] += dx / length
            tz[i] += dz / length
    norm = np.sqrt(tx * tx + tz * tz)
    return tx / norm, tz / norm


@njit(cache=True, error_model="numpy")
def node_mass_matrices(
    x: np.ndarray, z: np.ndarray, node_mass: np.ndarray, added_mass: np.ndarray
) -> np.ndarray:
    """2x2 mass matrix of each node [kg], (N+1, 2, 2): ``m I + m_a (I - t t^T)``.

    The internal fluid moves with the pipe (in ``m``); the added mass acts normal to the
    node tangent ``t`` only (Morison's independence principle).
    """
    tx, tz = node_tangents(x, z)
    out = np.empty((x.size, 2, 2))
    for i in range(x.size):
        out[i, 0, 0] = node_mass[i] + added_mass[i] * (1.0 - tx[i] * tx[i])
        out[i, 0, 1] = -added_mass[i] * tx[i] * tz[i]
        out[i, 1, 0] = out[i, 0, 1]
        out[i, 1, 1] = node_mass[i] + added_mass[i] * (1.0 - tz[i] * tz[i])
    return out


@njit(cache=True, error_model="numpy")
def hydro_loads(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    fluid_u: np.ndarray,
    fluid_w: np.ndarray,
    fluid_ax: np.ndarray,
    fluid_az: np.ndarray,
    diameter: np.ndarray,
    wet_length: np.ndarray,
    cd: float,
    ca: float,
    cd_axial: float,
    rho: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Morison loads on the nodes [N], (N+1,) x 2, without the added-mass reaction.

    ``physics/morison.py`` per node with its tangent, diameter and wetted length, fluid
    velocity (u, w) [m/s] (waves + current) and acceleration (ax, az) [m/s2] at the node:
    normal drag ``1/2 rho Cd D l |u_n| u_n`` on the relative velocity, Froude-Krylov and
    added-mass inertia ``rho (1 + Ca) V a_f,n``, axial skin friction
    ``1/2 rho Cd_ax pi D l |u_t| u_t``. The ``-Ca rho V a_m,n`` reaction is on the left
    side (:func:`node_mass_matrices`), so the member acceleration passed is zero.
    """
    m = x.size
    tx, tz = node_tangents(x, z)
    tangent = np.zeros((m, 3))
    fluid_v = np.zeros((m, 3))
    fluid_a = np.zeros((m, 3))
    member_v = np.zeros((m, 3))
    tangent[:, 0], tangent[:, 2] = tx, tz
    fluid_v[:, 0], fluid_v[:, 2] = fluid_u, fluid_w
    fluid_a[:, 0], fluid_a[:, 2] = fluid_ax, fluid_az
    member_v[:, 0], member_v[:, 2] = vx, vz
    force = _morison(
        fluid_v,
        fluid_a,
        member_v,
        np.zeros((m, 3)),
        tangent,
        diameter,
        wet_length,
        cd,
        ca,
        cd_axial,
        rho,
    )
    return force[:, 0].copy(), force[:, 2].copy()


@njit(cache=True, error_model="numpy")
def hydro_loads_into(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    fluid: np.ndarray,
    diameter: np.ndarray,
    wet_length: np.ndarray,
    cd: float,
    ca: float,
    cd_axial: float,
    rho: float,
    fx: np.ndarray,
    fz: np.ndarray,
) -> None:
    """:func:`hydro_loads` added into ``fx``, ``fz`` (N+1,) without allocating.

    ``fluid`` (N+1, 4): u, w [m/s], du/dt, dw/dt [m/s2] at the nodes; node tangents as in
    :func:`node_tangents`; the per-node Morison load of :func:`morison_point`.
    """
    n = x.size - 1
    for i in range(n + 1):
        if wet_length[i] <= 0.0:
            continue
        tx = 0.0
        tz = 0.0
        for j in (i - 1, i):
            if 0 <= j < n:
                dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
                length = math.sqrt(dx * dx + dz * dz)
                tx += dx / length
                tz += dz / length
        norm = math.sqrt(tx * tx + tz * tz)
        gx, gz = _morison_point(
            fluid[i, 0],
            fluid[i, 1],
            fluid[i, 2],
            fluid[i, 3],
            vx[i],
            vz[i],
            tx / norm,
            tz / norm,
            diameter[i],
            wet_length[i],
            cd,
            ca,
            cd_axial,
            rho,
        )
        fx[i] += gx
        fz[i] += gz
