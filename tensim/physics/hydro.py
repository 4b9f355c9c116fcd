"""First-order hydrodynamic database of a rigid body, in dimensional SI.

**Complex-amplitude convention of tensim**: a harmonic quantity is ``Re{X exp(+i w t)}``
(WAMIT's convention; the waves module uses the same: a component's elevation is
``Re{A exp(i (w t - k (x cos b + y sin b)))}``). The excitation ``X(w, b)`` is the force per
unit wave amplitude, referred to the incident-wave elevation at the body origin, so a regular
wave ``eta(0, t) = a cos(w t)`` gives ``F(t) = Re{a X exp(i w t)}`` [N/m, N m/m]. Capytaine
uses ``exp(-i w t)``: its complex amplitudes are conjugated on reading
(:mod:`tensim.physics.bem`).

Degrees of freedom, 0-based: surge, sway, heave, roll, pitch, yaw; rotations about the body
origin (centre of the waterplane on the mean free surface). Units: added mass kg, kg m,
kg m2; damping N s/m, N s, N m s; restoring N/m, N, N m.

Readers: WAMIT files in :mod:`tensim.io.wamit`, NetCDF in :mod:`tensim.io.hydro_db`.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from tensim.errors import CaseError
from tensim.physics.base import DOF_NAMES

LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class HydroDatabase:
    """Frequency-domain hydrodynamic coefficients of one rigid body (dimensional SI).

    Arrays: ``omega`` (nw,) [rad/s] ascending, finite, > 0; ``added_mass`` and
    ``radiation_damping`` (nw, 6, 6); ``added_mass_infinite`` (6, 6); ``heading`` (nh,) [rad]
    ascending in [0, 2 pi); ``excitation`` (nw, nh, 6) complex, tensim convention (module
    docstring); ``hydrostatic_stiffness`` (6, 6), buoyancy only (the weight terms come with
    the mass properties); ``volume`` [m3] and ``centre_of_buoyancy`` (3,) [m];
    ``mass_matrix`` (6, 6) about the origin when the source provides one (WAMIT ``.frc``).
    ``mean_drift`` (nw, nh, 6) [N/m2, N m/m2]: mean wave drift force per unit wave amplitude
    squared, when the source provides it (WAMIT ``.9``, :mod:`tensim.physics.drift`).
    ``rho`` [kg/m3], ``g`` [m/s2], ``water_depth`` [m] (``inf`` for deep water).
    """

    omega: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    added_mass_infinite: np.ndarray
    heading: np.ndarray
    excitation: np.ndarray
    hydrostatic_stiffness: np.ndarray
    volume: float
    centre_of_buoyancy: np.ndarray
    rho: float
    g: float
    water_depth: float
    source: str = ""
    mass_matrix: np.ndarray | None = None
    added_mass_zero: np.ndarray | None = None
    mean_drift: np.ndarray | None = None

    def __post_init__(self) -> None:
        check_database(self)

    @property
    def periods(self) -> np.ndarray:
        """Wave periods [s] of the frequency grid (descending)."""
        return 2 * np.pi / self.omega

    def excitation_at(self, omega: np.ndarray, heading: np.ndarray) -> np.ndarray:
        """Excitation (n, 6) complex [N/m, N m/m] at frequencies ``omega`` and headings [rad].

        Linear interpolation of real and imaginary parts in frequency and in heading
        (periodic, 2 pi). Below the lowest frequency the excitation is taken from the lowest
        (its long-wave limit is smooth); above the highest it is zero (short waves do not
        excite the hull), both stated tail rules.
        """
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        heading = np.broadcast_to(np.asarray(heading, dtype=float), omega.shape)
        per_heading = np.empty((omega.size, self.heading.size, 6), dtype=complex)
        w = np.clip(omega, self.omega[0], self.omega[-1])
        for ih in range(self.heading.size):
            for dof in range(6):
                x = self.excitation[:, ih, dof]
                per_heading[:, ih, dof] = np.interp(w, self.omega, x.real) + 1j * np.interp(
                    w, self.omega, x.imag
                )
        per_heading[omega > self.omega[-1] * (1 + 1e-12)] = 0.0
        return interp_heading(self.heading, per_heading, heading)


def interp_heading(grid: np.ndarray, values: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """Periodic linear interpolation of ``values`` (n, nh, 6) over ``grid`` (nh,) [rad]."""
    n = values.shape[0]
    if grid.size == 1:
        off = np.abs(np.angle(np.exp(1j * (heading - grid[0]))))
        if np.any(off > 1e-6):
            raise CaseError(
                f"waves.heading_deg: the hydrodynamic database has only the heading "
                f"{math.degrees(grid[0]):.1f} deg "
                f"(got {np.degrees(heading[off > 1e-6][0]):.1f} deg)"
            )
        return values[:, 0, :]
    ext_grid = np.concatenate([grid, [grid[0] + 2 * np.pi]])
    ext_vals = np.concatenate([values, values[:, :1, :]], axis=1)
    h = np.mod(heading - grid[0], 2 * np.pi) + grid[0]
    out = np.empty((n, 6), dtype=complex)
    full_circle = grid[-1] - grid[0] > np.pi * 1.5
    for k in range(n):
        if not full_circle and not (grid[0] - 1e-9 <= h[k] <= grid[-1] + 1e-9):
            raise CaseError(
                f"waves.heading_deg: {math.degrees(heading[k]):.1f} deg lies outside the "
                f"database headings {math.degrees(grid[0]):.1f}..{math.degrees(grid[-1]):.1f} deg"
            )
        j = int(np.clip(np.searchsorted(ext_grid, h[k]) - 1, 0, ext_grid.size - 2))
        f = (h[k] - ext_grid[j]) / (ext_grid[j + 1] - ext_grid[j])
        out[k] = (1 - f) * ext_vals[k, j] + f * ext_vals[k, j + 1]
    return out


def check_database(db: HydroDatabase, where: str | None = None) -> None:
    """Raise :class:`CaseError` on wrong shapes, non-finite values or a non-physical grid."""
    src = where or db.source or "hydrodynamic database"
    nw, nh = db.omega.size, db.heading.size
    shapes = {
        "added_mass": (db.added_mass, (nw, 6, 6)),
        "radiation_damping": (db.radiation_damping, (nw, 6, 6)),
        "added_mass_infinite": (db.added_mass_infinite, (6, 6)),
        "excitation": (db.excitation, (nw, nh, 6)),
        "hydrostatic_stiffness": (db.hydrostatic_stiffness, (6, 6)),
        "centre_of_buoyancy": (db.centre_of_buoyancy, (3,)),
    }
    if db.mean_drift is not None:
        shapes["mean_drift"] = (db.mean_drift, (nw, nh, 6))
    problems = []
    for name, (arr, shape) in shapes.items():
        if arr.shape != shape:
            problems.append(f"{src}: {name} has shape {arr.shape}, expected {shape}")
        elif not np.all(np.isfinite(arr)):
            problems.append(f"{src}: {name} contains NaN or infinite values")
    if nw < 2:
        problems.append(f"{src}: needs at least 2 wave frequencies (got {nw})")
    elif not (
        np.all(np.isfinite(db.omega)) and np.all(db.omega > 0) and np.all(np.diff(db.omega) > 0)
    ):
        problems.append(f"{src}: frequencies must be finite, positive and strictly increasing")
    if nh < 1:
        problems.append(f"{src}: needs at least one wave heading")
    if not (db.volume > 0 and math.isfinite(db.volume)):
        problems.append(f"{src}: displaced volume must be > 0 (got {db.volume} m3)")
    if problems:
        raise CaseError(problems)
    for dof, name in enumerate(DOF_NAMES):
        if np.all(db.added_mass[:, dof, dof] == 0) and db.added_mass_infinite[dof, dof] == 0:
            raise CaseError(f"{src}: degree of freedom {name} is missing (zero added mass)")
    if db.hydrostatic_stiffness[2, 2] <= 0:
        raise CaseError(f"{src}: heave hydrostatic stiffness must be > 0 (no waterplane?)")
