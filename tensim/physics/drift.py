"""Mean wave drift load on the hull (SPEC Sec. 4, optional): WAMIT ``.9`` reader and force model.

Coefficients ``D_i(w, beta)`` [N/m2, N m/m2] are the mean (time-averaged, second-order) force
and moment per unit wave amplitude squared in a regular wave of frequency ``w`` [rad/s] and
heading ``beta`` [rad] (0 = waves towards +x), about the body origin, degrees of freedom as
in :mod:`tensim.physics.hydro`. For the wave components ``A_j`` (complex [m]) the constant
load is

    F_i = r(t) sum_j |A_j|^2 D_i(w_j, beta_j)                                       (1)

with ``r(t)`` the wave ramp. A regular wave of amplitude ``a`` gives ``a^2 D(w, beta)``; for
an irregular sea ``E|A_j|^2 = 2 S(w_j) dw`` so the expected value of (1) is
``2 int S(w) D(w, beta) dw`` (Newman's mean-drift approximation, slow drift not modelled).

WAMIT ``.9`` (mean drift by pressure integration; ``.8`` holds the momentum-conservation
result with the horizontal modes only), one row per period, heading pair and mode:
``PER BETA1 BETA2 I Mod Pha Re Im``. Non-dimensional form (WAMIT manual, Ch. 5 "numeric
output files"; the same scaling in the MSS toolbox's ``wamit2vessel.m``)

    Dbar_i = D_i / (rho g L)      i = 1, 2, 3 (forces)
    Dbar_i = D_i / (rho g L^2)    i = 4, 5, 6 (moments)

per unit wave amplitude squared, ``L`` = ULEN. The coefficient is real: the ``Re`` column is
read (``Im`` is round-off). Modes 1..6 are in the global frame; the negative modes -4, -5, -6
(moments in the body-fixed frame) are skipped, as are rows with ``BETA1 != BETA2``
(bidirectional pairs) and period -1 / 0 rows (the limits, as in ``.1``).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tensim.errors import CaseError
from tensim.physics.hydro import DOF_NAMES, HydroDatabase, _interp_heading, _read_rows
from tensim.physics.waves import WaveComponents, ramp_factor

LOG = logging.getLogger(__name__)

#: Relative tolerance on the period and heading grids shared by ``.9`` and ``.1`` / ``.3``.
GRID_RTOL = 1e-6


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
    for key, modes in seen.items():
        if len(modes) != 6:
            missing = [DOF_NAMES[m] for m in range(6) if m not in modes]
            raise CaseError(
                f"{path}: period {key[0]} s, heading {key[1]} deg lacks the modes {missing}"
            )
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


def drift_coefficients_at(db: HydroDatabase, omega: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """``D(omega_j, beta_j)`` (n, 6) [N/m2, N m/m2] from ``db.mean_drift``.

    Linear interpolation in frequency; outside the tabulated band the end values are held
    (the caller warns). Periodic linear interpolation in heading, as for the excitation.
    """
    if db.mean_drift is None:
        raise CaseError(f"{db.source}: no mean drift coefficients")
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    heading = np.broadcast_to(np.asarray(heading, dtype=float), omega.shape)
    w = np.clip(omega, db.omega[0], db.omega[-1])
    per_heading = np.empty((omega.size, db.heading.size, 6))
    for ih in range(db.heading.size):
        for dof in range(6):
            per_heading[:, ih, dof] = np.interp(w, db.omega, db.mean_drift[:, ih, dof])
    return _interp_heading(db.heading, per_heading.astype(complex), heading).real


def mean_drift_force(db: HydroDatabase, components: WaveComponents) -> np.ndarray:
    """Mean drift load (6,) [N, N m] of ``components``, ramp not applied: equation (1).

    ``F_i = sum_j |A_j|^2 D_i(omega_j, beta_j)``. Components outside the database band
    ``[omega_0, omega_end]`` take the end coefficients; a warning names the band and the
    fraction of ``sum |A_j|^2`` outside it. Calm water: zeros.
    """
    if components.size == 0:
        return np.zeros(6)
    energy = np.abs(components.amplitude) ** 2
    outside = (components.omega < db.omega[0] * (1 - 1e-12)) | (
        components.omega > db.omega[-1] * (1 + 1e-12)
    )
    if np.any(outside):
        share = float(energy[outside].sum() / max(energy.sum(), 1e-300))
        LOG.warning(
            "%s: mean drift tabulated for %.4g..%.4g rad/s (periods %.3g..%.3g s); %d wave "
            "components (%.2f %% of sum |A|^2) lie outside, the end values are held",
            db.source,
            db.omega[0],
            db.omega[-1],
            2 * math.pi / db.omega[-1],
            2 * math.pi / db.omega[0],
            int(outside.sum()),
            100 * share,
        )
    coefficients = drift_coefficients_at(db, components.omega, components.heading)
    return energy @ coefficients


@dataclass(frozen=True)
class MeanDrift:
    """The mean drift load as a ``BodyForce``: ``F(t) = r(t) F_drift`` [N, N m].

    ``value`` (6,) from :func:`mean_drift_force` [N, N m]; ``ramp_duration`` [s] of the
    wave ramp :func:`tensim.physics.waves.ramp_factor` (time from the start of the run).
    """

    value: np.ndarray
    ramp_duration: float

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Force (6,) at time ``t`` [s]; independent of the motion."""
        return float(ramp_factor(t, self.ramp_duration)) * self.value

    def series(self, t0: float, dt: float, n: int) -> np.ndarray:
        """The load (n, 6) on ``t = t0 + dt * arange(n)`` [s], ramp applied."""
        r = np.asarray(ramp_factor(t0 + dt * np.arange(n), self.ramp_duration))
        return r.reshape(n, 1) * self.value.reshape(1, 6)
