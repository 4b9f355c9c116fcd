"""Rigid-body mass properties of the platform, and the mass that lets it float at its draft.

Mass [kg], centre of gravity [m], inertia [kg m2]; matrices about the body origin (the centre
of the waterplane on the mean free surface), degrees of freedom as in
:mod:`tensim.physics.hydro`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tensim.errors import CaseError


@dataclass(frozen=True)
class MassProperties:
    """Rigid-body mass [kg], centre of gravity (3,) [m] and inertia about the CoG (3, 3) [kg m2]."""

    mass: float
    centre_of_gravity: np.ndarray
    inertia_cog: np.ndarray

    @classmethod
    def from_radii(
        cls, mass: float, centre_of_gravity: np.ndarray, radii_of_gyration: np.ndarray
    ) -> MassProperties:
        """Principal inertia ``m k_i^2`` from the radii of gyration about the CoG [m]."""
        radii = np.asarray(radii_of_gyration, dtype=float)
        return cls(mass, np.asarray(centre_of_gravity, float), np.diag(mass * radii**2))

    @classmethod
    def from_matrix(cls, matrix: np.ndarray, source: str = "mass matrix") -> MassProperties:
        """Mass properties from a 6x6 rigid-body mass matrix about the origin.

        Expected form ``[[m I, -m S(rg)], [m S(rg), I_o]]`` with ``S`` the cross-product
        matrix; ``I_cog = I_o + m S(rg) S(rg)`` (parallel-axis theorem).
        """
        m_mat = np.asarray(matrix, dtype=float)
        if m_mat.shape != (6, 6) or not np.all(np.isfinite(m_mat)):
            raise CaseError(f"{source}: must be a finite 6x6 matrix (got shape {m_mat.shape})")
        mass = float(m_mat[0, 0])
        if mass <= 0 or not np.allclose(np.diag(m_mat)[:3], mass, rtol=1e-6):
            raise CaseError(f"{source}: translational block must be m I with m > 0")
        if not np.allclose(m_mat, m_mat.T, rtol=1e-6, atol=1e-6 * mass):
            raise CaseError(f"{source}: must be symmetric")
        s = m_mat[3:, :3] / mass
        rg = np.array([s[2, 1], s[0, 2], s[1, 0]])
        skew = _skew(rg)
        inertia_cog = m_mat[3:, 3:] + mass * skew @ skew
        return cls(mass, rg, inertia_cog)

    def matrix(self) -> np.ndarray:
        """Rigid-body mass matrix (6, 6) about the body origin [kg, kg m, kg m2]."""
        m = self.mass
        skew = _skew(self.centre_of_gravity)
        out = np.zeros((6, 6))
        out[:3, :3] = m * np.eye(3)
        out[:3, 3:] = -m * skew
        out[3:, :3] = m * skew
        out[3:, 3:] = self.inertia_cog - m * skew @ skew
        return out

    def weight_stiffness(self, g: float) -> np.ndarray:
        """Restoring (6, 6) from the weight for small rotations about the origin [N m/rad].

        ``C44 = C55 = -m g zg``, ``C46 = m g xg``, ``C56 = m g yg`` (WAMIT convention).
        """
        xg, yg, zg = self.centre_of_gravity
        c = np.zeros((6, 6))
        c[3, 3] = c[4, 4] = -self.mass * g * zg
        c[3, 5] = self.mass * g * xg
        c[4, 5] = self.mass * g * yg
        return c


def _skew(r: np.ndarray) -> np.ndarray:
    x, y, z = r
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def balanced_mass(
    buoyancy_force: float,
    external_vertical_load: float,
    g: float,
    mass: float | None,
    tolerance: float = 0.005,
) -> float:
    """The platform mass [kg]: ``(rho g V - F_down) / g`` when not given, else checked.

    ``external_vertical_load`` [N] is the static downward pull of riser tensioner and mooring.
    A given mass must balance within ``tolerance`` of the buoyancy (0.5 %: about 0.1 m of
    draft for HYSY-981), or a :class:`CaseError` states the numbers.
    """
    required = (buoyancy_force - external_vertical_load) / g
    if required <= 0:
        raise CaseError(
            f"platform: the vertical loads ({external_vertical_load:.4g} N) exceed the "
            f"buoyancy ({buoyancy_force:.4g} N)"
        )
    if mass is None:
        return required
    if abs(mass - required) > tolerance * buoyancy_force / g:
        raise CaseError(
            f"platform.mass.mass: {mass:.6g} kg does not balance buoyancy {buoyancy_force:.6g} N "
            f"minus vertical loads {external_vertical_load:.6g} N (needs {required:.6g} kg, "
            f"tolerance {tolerance:.1%} of the displacement)"
        )
    return mass
