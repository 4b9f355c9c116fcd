"""WAMIT output files read into a :class:`~tensim.physics.hydro.HydroDatabase` (dimensional SI).

Files of one run share a stem ``X``: ``X.1`` (added mass and radiation damping), ``X.3``
(excitation, Haskind), ``X.hst`` (hydrostatic restoring), ``X.frc`` (mass matrix, alternative
form 2) and, optionally, ``X.9`` (mean drift by pressure integration). WAMIT's time
convention is ``exp(+i w t)``, the one tensim uses (:mod:`tensim.physics.hydro`), so complex
amplitudes are taken as they are.

Non-dimensional forms (length unit ``L`` = ULEN): ``A = Abar rho L^k``,
``B = Bbar rho w L^k`` with k = 3, 4, 5 for translation-translation, mixed, rotation-rotation
pairs; ``X = Xbar rho g L^m`` (m = 2 forces, 3 moments); ``C = Cbar rho g L^k`` with
k = 2, 3, 4. Period -1 rows are the zero-frequency limit, period 0 rows the infinite-frequency
limit.

``.9`` rows are ``PER BETA1 BETA2 I Mod Pha Re Im``, per unit wave amplitude squared (WAMIT
manual, Ch. 5 "numeric output files"; the same scaling in the MSS toolbox's
``wamit2vessel.m``)::

    Dbar_i = D_i / (rho g L)      i = 1, 2, 3 (forces)
    Dbar_i = D_i / (rho g L^2)    i = 4, 5, 6 (moments)

The coefficient is real: the ``Re`` column is read (``Im`` is round-off). Modes 1..6 are in
the global frame; the negative modes -4, -5, -6 (moments in the body-fixed frame) are
skipped, as are rows with ``BETA1 != BETA2`` (bidirectional pairs) and period -1 / 0 rows.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np

from tensim.errors import CaseError
from tensim.physics.base import DOF_NAMES
from tensim.physics.hydro import HydroDatabase

LOG = logging.getLogger(__name__)

#: Relative tolerance on the period and heading grids shared by ``.9`` and ``.1`` / ``.3``.
GRID_RTOL = 1e-6


def _require_all_modes(path: Path, seen: dict[tuple[float, float], set[int]]) -> None:
    """CaseError unless every (period, heading) pair has all six modes (0-based in ``seen``)."""
    for key, modes in seen.items():
        if len(modes) != 6:
            missing = [DOF_NAMES[m] for m in range(6) if m not in modes]
            raise CaseError(
                f"{path}: period {key[0]} s, heading {key[1]} deg lacks the modes {missing}"
            )


def read_wamit_9(
    path: Path, rho: float, g: float, ulen: float = 1.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Read a WAMIT ``.9`` file: (omega (nw,) ascending, heading (nh,) [rad], D (nw, nh, 6)).

    ``D`` [N/m2, N m/m2] dimensional (module docstring: ``D = Dbar rho g L^(1 or 2)``).
    Raises :class:`CaseError` on a missing mode or a heading/period pair without data.
    """
    path = Path(path)
    table: dict[tuple[float, float], np.ndarray] = {}
    seen: dict[tuple[float, float], set[int]] = {}
    skipped = 0
    for values in _read_rows(path, 8):
        period, beta1, beta2, mode = values[0], values[1], values[2], int(values[3])
        if period <= 0 or mode < 0 or abs(beta1 - beta2) > 1e-9:
            skipped += 1
            continue
        if not 1 <= mode <= 6:
            raise CaseError(f"{path}: mode index must be 1..6 or -4..-6 (got {mode})")
        i = mode - 1
        scale = rho * g * ulen ** (1 + (i >= 3))
        key = (period, beta1 % 360.0)
        table.setdefault(key, np.zeros(6))[i] = values[6] * scale
        seen.setdefault(key, set()).add(i)
    if not table:
        raise CaseError(f"{path}: no unidirectional mean drift rows (BETA1 = BETA2, modes 1..6)")
    _require_all_modes(path, seen)
    periods = sorted({k[0] for k in table}, reverse=True)
    betas = sorted({k[1] for k in table})
    if len(table) != len(periods) * len(betas):
        raise CaseError(f"{path}: not every period has every heading ({len(table)} pairs)")
    d = np.zeros((len(periods), len(betas), 6))
    for (period, beta), value in table.items():
        d[periods.index(period), betas.index(beta)] = value
    LOG.debug("%s: %d rows skipped (limits, body-frame moments, heading pairs)", path, skipped)
    return 2 * np.pi / np.array(periods), np.radians(betas), d


def check_drift_grid(
    path: Path, omega: np.ndarray, heading: np.ndarray, db_omega: np.ndarray, db_heading: np.ndarray
) -> None:
    """Raise :class:`CaseError` unless the ``.9`` grid equals the database's (``.1``, ``.3``)."""
    if omega.shape != db_omega.shape or not np.allclose(omega, db_omega, rtol=GRID_RTOL):
        raise CaseError(
            f"{path}: its {omega.size} periods differ from the {db_omega.size} of the .1 file"
        )
    if heading.shape != db_heading.shape or not np.allclose(heading, db_heading, atol=1e-9):
        raise CaseError(
            f"{path}: its headings {np.degrees(heading).round(1).tolist()} deg differ from "
            f"those of the .3 file {np.degrees(db_heading).round(1).tolist()} deg"
        )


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
    _require_all_modes(path, seen)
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
    omega_9, heading_9, drift = read_wamit_9(path, rho, g, ulen)
    check_drift_grid(path, omega_9, heading_9, omega, heading)
    return drift
