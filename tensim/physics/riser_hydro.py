"""Morison loads on the lumped-mass riser (docs/theory.md#hydrodynamic-loads): node
tangents, the node mass matrices with the normal added mass, and the drag and inertia
loads of the relative flow at every node. Compiled with numba, called by both kernels.
"""

from __future__ import annotations

import math

import numpy as np

from tensim.jit import compiled_entry, compiled_helper
from tensim.physics.morison import morison_force, morison_point

_morison = compiled_helper(morison_force, error_model="python")
_morison_point = compiled_helper(morison_point, error_model="python")


@compiled_helper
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


@compiled_entry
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


@compiled_helper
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


@compiled_helper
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
    below_x, below_z = 0.0, 0.0  # unit vector of the element below node i
    for i in range(n + 1):
        above_x, above_z = 0.0, 0.0
        if i < n:
            dx, dz = x[i + 1] - x[i], z[i + 1] - z[i]
            length = math.sqrt(dx * dx + dz * dz)
            above_x, above_z = dx / length, dz / length
        tx, tz = below_x + above_x, below_z + above_z
        below_x, below_z = above_x, above_z
        if wet_length[i] <= 0.0:
            continue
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


#: Gauss-Legendre points per wetted element in the wave zone.
WAVE_ZONE_POINTS = 3
#: Depth of the wave zone [m]: elements reaching above it take the kinematics averaged over
#: their wetted part; deeper, the longest sea's kinematics (k = 0.02 rad/m) have decayed to
#: e^-2 of their surface value and vary by less than 1 % over an element ((k l)^2 / 12).
WAVE_ZONE_DEPTH = 100.0


def load_quadrature(
    x: np.ndarray, z: np.ndarray, water_level: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Points where the fluid kinematics are evaluated, and their weights at the nodes.

    The Morison load of the wetted part of element ``j`` goes to its nodes by the linear
    shape functions (docs/theory.md#hydrodynamic-loads), so the kinematics a node sees is
    the shape-weighted mean ``int N_i u ds / int N_i ds`` over its wetted tributary: in the
    wave zone (:data:`WAVE_ZONE_DEPTH`) by Gauss-Legendre points on each element's wetted
    part (:func:`tensim.physics.riser.wet_interval`), deeper by the node's own value.

    x, z: (N+1,) static node positions [m]. Returns ``(px, pz, node, point, weight)``: the
    points' positions [m] and the sparse weights (node, point, weight [-]) whose sum over a
    node's entries is 1 (nodes with no wetted tributary have no entry).
    """
    from tensim.physics.riser import wet_interval

    n = x.size - 1
    gauss, gauss_weight = np.polynomial.legendre.leggauss(WAVE_ZONE_POINTS)
    px: list[float] = []
    pz: list[float] = []
    entries: dict[tuple[int, int], float] = {}
    node_point: dict[int, int] = {}

    def add_point(xp: float, zp: float) -> int:
        px.append(xp)
        pz.append(zp)
        return len(px) - 1

    for j in range(n):
        t0, t1 = wet_interval(float(z[j]), float(z[j + 1]), water_level)
        if t1 <= t0:
            continue
        length = math.hypot(x[j + 1] - x[j], z[j + 1] - z[j])
        if max(z[j], z[j + 1]) > water_level - WAVE_ZONE_DEPTH:
            for g, w in zip(gauss, gauss_weight, strict=True):
                t = t0 + (t1 - t0) * 0.5 * (g + 1.0)
                ds = 0.5 * w * (t1 - t0) * length
                zp = min(z[j] + t * (z[j + 1] - z[j]), water_level)
                p = add_point(x[j] + t * (x[j + 1] - x[j]), zp)
                entries[(j, p)] = ds * (1.0 - t)
                entries[(j + 1, p)] = ds * t
            continue
        for i in (j, j + 1):  # deep: the node's own kinematics for its half
            if i not in node_point:
                node_point[i] = add_point(float(x[i]), float(z[i]))
            key = (i, node_point[i])
            entries[key] = entries.get(key, 0.0) + 0.5 * length
    node = np.array([k[0] for k in entries], dtype=np.int64)
    point = np.array([k[1] for k in entries], dtype=np.int64)
    weight = np.array(list(entries.values()))
    total = np.bincount(node, weights=weight, minlength=n + 1)
    return np.array(px), np.array(pz), node, point, weight / total[node]
