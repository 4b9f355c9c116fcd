"""First-order hydrodynamic database of a rigid body, in dimensional SI, and the WAMIT reader.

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

WAMIT's non-dimensional forms (length unit ``L``): ``A = Abar rho L^k``,
``B = Bbar rho w L^k`` with k = 3, 4, 5 for translation-translation, mixed, rotation-rotation
pairs; ``X = Xbar rho g L^m`` (m = 2 forces, 3 moments); ``C = Cbar rho g L^k`` with
k = 2, 3, 4. Period -1 rows are the zero-frequency limit, period 0 rows the infinite-frequency
limit.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tensim.errors import CaseError

LOG = logging.getLogger(__name__)

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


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
        return _interp_heading(self.heading, per_heading, heading)


def _interp_heading(grid: np.ndarray, values: np.ndarray, heading: np.ndarray) -> np.ndarray:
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


# ----------------------------------------------------------------------------------------
# WAMIT
# ----------------------------------------------------------------------------------------


def _length_power(i: int, j: int, base: int) -> int:
    """Exponent of the length unit for WAMIT pair (i, j), 0-based DOFs."""
    return base + (i >= 3) + (j >= 3)


def _read_rows(path: Path, min_cols: int) -> list[list[float]]:
    if not path.is_file():
        raise CaseError(f"{path}: WAMIT file not found")
    rows = []
    for lineno, line in enumerate(path.read_text().splitlines(), start=1):
        parts = line.split()
        if not parts:
            continue
        try:
            values = [float(p) for p in parts]
        except ValueError:
            raise CaseError(f"{path}:{lineno}: not a numeric WAMIT row: {line.strip()!r}") from None
        if len(values) < min_cols:
            raise CaseError(f"{path}:{lineno}: expected >= {min_cols} columns, got {len(values)}")
        if not all(math.isfinite(v) for v in values):
            raise CaseError(f"{path}:{lineno}: NaN or infinite value in {line.strip()!r}")
        rows.append(values)
    if not rows:
        raise CaseError(f"{path}: empty WAMIT file")
    return rows


def read_wamit_1(
    path: Path, rho: float, ulen: float = 1.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None, np.ndarray | None]:
    """Read a WAMIT ``.1`` file: (omega, A (nw,6,6), B (nw,6,6), A_inf or None, A_0 or None)."""
    rows = _read_rows(path, 4)
    finite: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    limits: dict[float, np.ndarray] = {}
    for values in rows:
        period, i, j = values[0], int(values[1]) - 1, int(values[2]) - 1
        if not (0 <= i < 6 and 0 <= j < 6):
            raise CaseError(f"{path}: mode indices must be 1..6 (got {i + 1}, {j + 1})")
        scale = rho * ulen ** _length_power(i, j, 3)
        if period <= 0:
            limits.setdefault(period, np.zeros((6, 6)))[i, j] = values[3] * scale
            continue
        if len(values) < 5:
            raise CaseError(f"{path}: period {period} s row has no damping column")
        a, b = finite.setdefault(period, (np.zeros((6, 6)), np.zeros((6, 6))))
        a[i, j] = values[3] * scale
        b[i, j] = values[4] * scale * (2 * np.pi / period)
    periods = np.array(sorted(finite, reverse=True))
    omega = 2 * np.pi / periods
    added = np.array([finite[p][0] for p in periods])
    damping = np.array([finite[p][1] for p in periods])
    return omega, added, damping, limits.get(0.0), limits.get(-1.0)


def read_wamit_3(
    path: Path, rho: float, g: float, ulen: float = 1.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Read a WAMIT ``.3`` file: (omega (nw,), heading (nh,) [rad], X (nw, nh, 6) complex)."""
    rows = _read_rows(path, 7)
    table: dict[tuple[float, float], np.ndarray] = {}
    seen: dict[tuple[float, float], set[int]] = {}
    for values in rows:
        period, beta, mode = values[0], values[1], int(values[2]) - 1
        if not 0 <= mode < 6:
            raise CaseError(f"{path}: mode index must be 1..6 (got {mode + 1})")
        scale = rho * g * ulen ** (2 + (mode >= 3))
        key = (period, beta)
        table.setdefault(key, np.zeros(6, dtype=complex))[mode] = (
            values[5] + 1j * values[6]
        ) * scale
        seen.setdefault(key, set()).add(mode)
    for key, modes in seen.items():
        if len(modes) != 6:
            missing = [DOF_NAMES[m] for m in range(6) if m not in modes]
            raise CaseError(
                f"{path}: period {key[0]} s, heading {key[1]} deg lacks the modes {missing}"
            )
    periods = sorted({k[0] for k in table}, reverse=True)
    betas = sorted({k[1] % 360.0 for k in table})
    x = np.zeros((len(periods), len(betas), 6), dtype=complex)
    for (period, beta), value in table.items():
        x[periods.index(period), betas.index(beta % 360.0)] = value
    return 2 * np.pi / np.array(periods), np.radians(betas), x


def read_wamit_hst(path: Path, rho: float, g: float, ulen: float = 1.0) -> np.ndarray:
    """Read a WAMIT ``.hst`` file: the restoring matrix (6, 6), weight terms included."""
    c = np.zeros((6, 6))
    for values in _read_rows(path, 3):
        i, j = int(values[0]) - 1, int(values[1]) - 1
        c[i, j] = values[2] * rho * g * ulen ** _length_power(i, j, 2)
    return c


def read_wamit_frc(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """Read the mass matrix (6, 6) [kg ...] and XCG (3,) [m] of an alternative-form-2 ``.frc``.

    Layout (WAMIT manual, alternative form 2): title; RAOs flags; rho; XCG; IMASS and the
    6x6 mass matrix about the origin; IDAMP and the damping matrix; ISTIF and the stiffness.
    """
    lines = [ln for ln in path.read_text().splitlines() if ln.strip()]
    try:
        xcg = np.array([float(v) for v in lines[3].split()[:3]])
        if int(lines[4].split()[0]) != 1:
            raise CaseError(f"{path}: no mass matrix (IMASS = 0); give platform.mass instead")
        mass = np.array([[float(v) for v in lines[5 + k].split()[:6]] for k in range(6)])
    except (IndexError, ValueError):
        raise CaseError(f"{path}: not an alternative-form-2 WAMIT .frc file") from None
    if not (np.all(np.isfinite(mass)) and np.all(np.isfinite(xcg))):
        raise CaseError(f"{path}: NaN or infinite value in the mass matrix")
    return mass, xcg


def read_wamit(
    path_1: Path, rho: float, g: float, ulen: float = 1.0, water_depth: float = math.inf
) -> HydroDatabase:
    """The database from WAMIT ``X.1``, ``X.3``, ``X.hst`` and (optionally) ``X.frc``, ``X.9``.

    The restoring of ``.hst`` includes the weight terms of a freely floating body
    (``-rho g V zg`` in C44 and C55 with ``zg`` the XCG of ``.frc``); they are removed so the
    stored matrix is buoyancy only. The displaced volume is ``M[0, 0] / rho`` from ``.frc``
    (WAMIT's freely floating assumption); without ``.frc`` it is taken from C33 and the
    restoring is used as is with zg = 0 (a warning says so). The mean drift coefficients are
    read from ``X.9`` when it is there (its periods and headings must be those of ``.1`` and
    ``.3``), otherwise ``mean_drift`` is None.
    """
    path_1 = Path(path_1)
    stem = path_1.with_suffix("")  # water_depth [m]: that of the WAMIT run (.pot HBOT)
    omega, added, damping, a_inf, a_zero = read_wamit_1(path_1, rho, ulen)
    omega_x, heading, x = read_wamit_3(stem.with_suffix(".3"), rho, g, ulen)
    if omega_x.shape != omega.shape or not np.allclose(omega_x, omega, rtol=1e-6):
        raise CaseError(f"{stem}.3: its periods differ from those of {path_1.name}")
    c_total = read_wamit_hst(stem.with_suffix(".hst"), rho, g, ulen)
    frc = stem.with_suffix(".frc")
    mass_matrix = None
    if frc.is_file():
        mass_matrix, xcg = read_wamit_frc(frc)
        volume = mass_matrix[0, 0] / rho
    else:
        LOG.warning("%s: no .frc file; displaced volume unknown, buoyancy restoring = .hst", stem)
        xcg = np.zeros(3)
        volume = float("nan")
    weight = rho * g * volume if math.isfinite(volume) else 0.0
    c_buoy = c_total.copy()
    c_buoy[3, 3] += weight * xcg[2]
    c_buoy[4, 4] += weight * xcg[2]
    c_buoy[3, 5] -= weight * xcg[0]
    c_buoy[4, 5] -= weight * xcg[1]
    if not math.isfinite(volume):
        raise CaseError(f"{stem}.frc: needed for the displaced volume (mass of the free body)")
    if a_inf is None:
        raise CaseError(f"{path_1}: no infinite-frequency (period 0) rows")
    # the height of the centre of buoyancy is not separable from C44 = rho g (S22 + V zb):
    # only its horizontal position (from C46 = -rho g V xb) is known; zb is stored as 0.
    xb = -c_buoy[3, 5] / (rho * g * volume)
    yb = -c_buoy[4, 5] / (rho * g * volume)
    mean_drift = _read_drift(stem.with_suffix(".9"), rho, g, ulen, omega, heading)
    return HydroDatabase(
        omega=omega,
        added_mass=added,
        radiation_damping=damping,
        added_mass_infinite=a_inf,
        heading=heading,
        excitation=x,
        hydrostatic_stiffness=c_buoy,
        volume=volume,
        centre_of_buoyancy=np.array([xb, yb, 0.0]),
        rho=rho,
        g=g,
        water_depth=water_depth,
        source=str(path_1),
        mass_matrix=mass_matrix,
        added_mass_zero=a_zero,
        mean_drift=mean_drift,
    )


def _read_drift(
    path: Path, rho: float, g: float, ulen: float, omega: np.ndarray, heading: np.ndarray
) -> np.ndarray | None:
    """``D`` (nw, nh, 6) from the WAMIT ``.9`` file at ``path``, None when there is none."""
    if not path.is_file():
        return None
    from tensim.physics.drift import check_drift_grid, read_wamit_9

    omega_9, heading_9, drift = read_wamit_9(path, rho, g, ulen)
    check_drift_grid(path, omega_9, heading_9, omega, heading)
    return drift
