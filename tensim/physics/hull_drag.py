"""Morison drag on the hull's columns and pontoons, with the relative velocity.

The inertia of the hull is in the BEM database; only viscous drag is added here. Each drag
element ``e`` at body position ``r_e`` (mean position, small motions) has per global
direction ``d`` a projected area ``A_ed`` [m2] and coefficient ``Cd_ed``, and a mask ``m_ed``
of the directions that make up its flow speed:

    u_rel = u_fluid(r_e, t) - (v + omega x r_e),      s = sqrt(sum_d m_ed u_rel,d^2)
    F_ed = 1/2 rho Cd_ed A_ed s u_rel,d,               M = sum_e r_e x F_e

Columns: horizontal drag on the horizontal relative velocity (mask x, y), area = strip length
x the column's breadth across the flow direction (Cd 1.0, assumed). Pontoons: heave drag on
the vertical relative velocity (mask z), area = strip length x pontoon width (Cd 2.0,
heave-plate-like, assumed). Strip centres lie below the mean waterline (the columns' wetted
part only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tensim.physics.hull import HullGeometry


@dataclass(frozen=True)
class DragElements:
    """Element arrays: positions (n, 3) [m], areas (n, 3) [m2], cd (n, 3), speed_mask (n, 3)."""

    positions: np.ndarray
    areas: np.ndarray
    cd: np.ndarray
    speed_mask: np.ndarray

    @property
    def size(self) -> int:
        """Number of elements."""
        return int(self.positions.shape[0])

    @property
    def used_components(self) -> np.ndarray:
        """(n, 3) bool: the fluid velocity components the drag law reads at each element
        (those of its speed and those with a drag area); the others never enter a force."""
        return (self.speed_mask != 0.0) | (self.areas * self.cd != 0.0)


def hull_drag_elements(
    geom: HullGeometry, column_cd: float, pontoon_heave_cd: float, strip_length: float
) -> DragElements:
    """Drag strips of the four columns (wetted part) and two pontoons (module docstring)."""
    pos, area, cd, mask = [], [], [], []
    xc, yc = geom.column_centre
    z_top = -geom.draft + geom.pontoon_height
    n_col = max(1, math.ceil(-z_top / strip_length))
    dz = -z_top / n_col
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            for k in range(n_col):
                pos.append((sx * xc, sy * yc, z_top + (k + 0.5) * dz))
                area.append((geom.column_width * dz, geom.column_length * dz, 0.0))
                cd.append((column_cd, column_cd, 0.0))
                mask.append((1.0, 1.0, 0.0))
    n_pon = max(1, math.ceil(geom.pontoon_length / strip_length))
    dx = geom.pontoon_length / n_pon
    z_mid = -geom.draft + geom.pontoon_height / 2
    for sy in (-1.0, 1.0):
        for k in range(n_pon):
            x = -geom.pontoon_length / 2 + (k + 0.5) * dx
            pos.append((x, sy * geom.pontoon_spacing / 2, z_mid))
            area.append((0.0, 0.0, geom.pontoon_width * dx))
            cd.append((0.0, 0.0, pontoon_heave_cd))
            mask.append((0.0, 0.0, 1.0))
    return DragElements(np.array(pos), np.array(area), np.array(cd), np.array(mask))


def drag_force(
    elements: DragElements, fluid_velocity: np.ndarray, velocity: np.ndarray, rho: float
) -> np.ndarray:
    """Generalised drag force (6,) [N, N m] about the origin (module docstring).

    ``fluid_velocity`` (n, 3) [m/s] at the elements; ``velocity`` (6,) platform velocity.
    """
    r = elements.positions
    body = velocity[:3] + np.cross(velocity[3:], r)
    rel = fluid_velocity - body
    speed = np.sqrt(np.sum(elements.speed_mask * rel * rel, axis=1))
    f = 0.5 * rho * elements.cd * elements.areas * speed[:, None] * rel
    return np.concatenate([f.sum(axis=0), np.cross(r, f).sum(axis=0)])
