"""Mean wave drift load on the hull (optional): the force model.

Coefficients ``D_i(w, beta)`` [N/m2, N m/m2] are the mean (time-averaged, second-order) force
and moment per unit wave amplitude squared in a regular wave of frequency ``w`` [rad/s] and
heading ``beta`` [rad] (0 = waves towards +x), about the body origin, degrees of freedom as
in :mod:`tensim.physics.hydro`. For the wave components ``A_j`` (complex [m]) the constant
load is

    F_i = r(t) sum_j |A_j|^2 D_i(w_j, beta_j)                                       (1)

with ``r(t)`` the wave ramp. A regular wave of amplitude ``a`` gives ``a^2 D(w, beta)``; for
an irregular sea ``E|A_j|^2 = 2 S(w_j) dw`` so the expected value of (1) is
``2 int S(w) D(w, beta) dw`` (Newman's mean-drift approximation, slow drift not modelled).

The coefficients come from a WAMIT ``.9`` file (:mod:`tensim.io.wamit`), stored with the
database (``HydroDatabase.mean_drift``).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from tensim.errors import CaseError
from tensim.physics.hydro import HydroDatabase, interp_heading
from tensim.physics.waves import WaveComponents, ramp_factor

LOG = logging.getLogger(__name__)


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
    return interp_heading(db.heading, per_heading.astype(complex), heading).real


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
