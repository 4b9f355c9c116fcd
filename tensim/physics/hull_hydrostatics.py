"""Hydrostatics of the hull: exact (from the geometry) and from a panel mesh.

Displaced volume [m3], centre of buoyancy [m], waterplane area [m2] and its moments, and the
buoyancy restoring matrix (weight terms excluded: they come with the mass properties,
:mod:`tensim.physics.hull_mass`). Body frame as in :mod:`tensim.physics.hull`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tensim.physics.hull import HullGeometry


@dataclass(frozen=True)
class Hydrostatics:
    """Buoyancy properties at the mean position (full hull, weight not included).

    ``volume`` [m3]; ``centre_of_buoyancy`` (3,) [m]; ``waterplane_area`` [m2];
    ``waterplane_moments`` (S1, S2) = (int x dA, int y dA) [m3]; ``waterplane_inertia``
    (S11, S22, S12) = (int x^2 dA, int y^2 dA, int x y dA) [m4].
    """

    volume: float
    centre_of_buoyancy: np.ndarray
    waterplane_area: float
    waterplane_moments: tuple[float, float]
    waterplane_inertia: tuple[float, float, float]

    def stiffness(self, rho: float, g: float) -> np.ndarray:
        """Buoyancy restoring matrix (6, 6) about the origin [N/m, N, N m/rad] (Newman 1977 6.7).

        ``C33 = rho g S``, ``C34 = rho g S2``, ``C35 = -rho g S1``,
        ``C44 = rho g (S22 + V zb)``, ``C55 = rho g (S11 + V zb)``, ``C45 = -rho g S12``,
        ``C46 = -rho g V xb``, ``C56 = -rho g V yb``; the weight terms
        (``-m g zg`` in C44 and C55 ...) are added with the mass by the platform model.
        """
        s = self.waterplane_area
        s1, s2 = self.waterplane_moments
        s11, s22, s12 = self.waterplane_inertia
        v = self.volume
        xb, yb, zb = self.centre_of_buoyancy
        c = np.zeros((6, 6))
        c[2, 2] = s
        c[2, 3] = c[3, 2] = s2
        c[2, 4] = c[4, 2] = -s1
        c[3, 3] = s22 + v * zb
        c[4, 4] = s11 + v * zb
        c[3, 4] = c[4, 3] = -s12
        c[3, 5] = -v * xb
        c[4, 5] = -v * yb
        return rho * g * c


def exact_hydrostatics(geom: HullGeometry) -> Hydrostatics:
    """Hydrostatics of the exact (not meshed) geometry, for checks of the mesh."""
    a_col = geom.column_area
    h_col = geom.draft - geom.pontoon_height
    a_pon = geom.pontoon_plan_area
    v_pon = 2 * a_pon * geom.pontoon_height
    v_col = 4 * a_col * h_col
    volume = v_pon + v_col
    zb = (v_pon * (-geom.draft + geom.pontoon_height / 2) + v_col * (-h_col / 2)) / volume
    xc, yc = geom.column_centre
    rc, lx, ly = geom.column_corner_radius, geom.column_length, geom.column_width
    # second moments of a rounded rectangle about its centre: rectangle minus the corner
    # squares plus the quarter discs (parallel axis from each corner-circle centre)
    kx, ky = lx / 2 - rc, ly / 2 - rc
    q_sq = rc * rc
    q_disc = math.pi * rc * rc / 4
    sq_off, disc_off = rc / 2, 4 * rc / (3 * math.pi)
    ixx_rect = lx * ly**3 / 12
    iyy_rect = ly * lx**3 / 12
    i_sq = rc**4 / 12
    i_disc = (math.pi / 16 - 4 / (9 * math.pi)) * rc**4
    i_about_y = (
        iyy_rect
        - 4 * (i_sq + q_sq * (kx + sq_off) ** 2)
        + 4 * (i_disc + q_disc * (kx + disc_off) ** 2)
    )
    i_about_x = (
        ixx_rect
        - 4 * (i_sq + q_sq * (ky + sq_off) ** 2)
        + 4 * (i_disc + q_disc * (ky + disc_off) ** 2)
    )
    s11 = 4 * (i_about_y + a_col * xc * xc)
    s22 = 4 * (i_about_x + a_col * yc * yc)
    return Hydrostatics(
        volume=volume,
        centre_of_buoyancy=np.array([0.0, 0.0, zb]),
        waterplane_area=4 * a_col,
        waterplane_moments=(0.0, 0.0),
        waterplane_inertia=(s11, s22, 0.0),
    )


def mesh_hydrostatics(vertices: np.ndarray, faces: list[list[int]]) -> Hydrostatics:
    """Hydrostatics from a closed-at-the-waterline wetted mesh (normals into the water).

    Gauss divergence theorem with the face centroid rule (exact for the linear integrands of
    V, S, S1, S2 on planar panels; O(h^2) for the quadratic ones):
    ``V = int z n_z dS``, ``V xb = int x z n_z dS``, ``V zb = int z^2/2 n_z dS``,
    ``S = -int n_z dS``,
    ``S_ij = -int x_i x_j n_z dS`` (the waterplane closes the surface at z = 0).
    """
    centres, normals, areas = panel_geometry(vertices, faces)
    nz_da = normals[:, 2] * areas
    x, y, z = centres.T
    volume = float(np.sum(z * nz_da))
    vxb = float(np.sum(x * z * nz_da))
    vyb = float(np.sum(y * z * nz_da))
    vzb = float(np.sum(0.5 * z * z * nz_da))
    return Hydrostatics(
        volume=volume,
        centre_of_buoyancy=np.array([vxb, vyb, vzb]) / volume,
        waterplane_area=-float(np.sum(nz_da)),
        waterplane_moments=(-float(np.sum(x * nz_da)), -float(np.sum(y * nz_da))),
        waterplane_inertia=(
            -float(np.sum(x * x * nz_da)),
            -float(np.sum(y * y * nz_da)),
            -float(np.sum(x * y * nz_da)),
        ),
    )


def panel_geometry(
    vertices: np.ndarray, faces: list[list[int]]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centroids (n, 3), unit normals (n, 3) and areas (n,) of triangles and planar quads."""
    centres = np.empty((len(faces), 3))
    normals = np.empty((len(faces), 3))
    areas = np.empty(len(faces))
    for k, face in enumerate(faces):
        p = vertices[face]
        tris = [(p[0], p[1], p[2])] + ([(p[0], p[2], p[3])] if len(face) == 4 else [])
        cross = [np.cross(b - a, c - a) for a, b, c in tris]
        da = [0.5 * float(np.linalg.norm(cr)) for cr in cross]
        total = sum(da)
        vec = sum(cross)
        normals[k] = vec / np.linalg.norm(vec)
        areas[k] = total
        centres[k] = sum(d * (a + b + c) / 3 for d, (a, b, c) in zip(da, tris, strict=True)) / total
    return centres, normals, areas
