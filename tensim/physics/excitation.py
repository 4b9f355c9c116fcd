"""First-order wave excitation of the hull and the frequency-domain equation of motion.

Excitation (first order only, docs/theory.md#airy-and-stokes-second-order): for wave components
``A_j`` at ``omega_j``, heading ``beta_j``, ``F(t) = r(t) Re{ sum_j X(omega_j, beta_j) A_j exp(i
omega_j t) }`` [N, N m] with ``X`` from the database (tensim's ``exp(+i w t)`` convention, referred
to the elevation at the body origin) and ``r(t)`` the wave ramp. Evaluated once on the solver grid
by :meth:`WaveComponents.time_series` (inverse FFT on uniform grids).

Frequency domain (the reference of the time-domain tests):

    [-w^2 (M + A(w)) + i w (B(w) + B_ext) + C] xi(w) = X(w, beta)

gives the response amplitude operator ``xi`` per unit wave amplitude [m/m, rad/m].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tensim.physics.hydro import HydroDatabase
from tensim.physics.waves import WaveComponents, ramp_factor


def excitation_series(
    db: HydroDatabase,
    components: WaveComponents,
    ramp_duration: float,
    t0: float,
    dt: float,
    n: int,
) -> np.ndarray:
    """Excitation force (n, 6) [N, N m] on ``t = t0 + dt * arange(n)`` [s], ramp applied."""
    if components.size == 0:
        return np.zeros((n, 6))
    transfer = db.excitation_at(components.omega, components.heading)
    force = components.time_series(transfer, t0, dt, n)
    t = t0 + dt * np.arange(n)
    return force * np.asarray(ramp_factor(t, ramp_duration)).reshape(n, 1)


@dataclass(frozen=True)
class SampledForce:
    """A force known on a uniform grid, linearly interpolated: the ``BodyForce`` protocol.

    ``t0`` [s], ``dt`` [s], ``values`` (n, 6) [N, N m]; outside the grid the end values hold.
    """

    t0: float
    dt: float
    values: np.ndarray

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Force (6,) at time ``t`` [s]; independent of the motion."""
        s = (t - self.t0) / self.dt
        i = int(np.clip(np.floor(s), 0, self.values.shape[0] - 2))
        f = float(np.clip(s - i, 0.0, 1.0))
        return (1.0 - f) * self.values[i] + f * self.values[i + 1]


def response_amplitude(
    db: HydroDatabase,
    omega: np.ndarray,
    heading: float,
    mass_matrix: np.ndarray,
    stiffness: np.ndarray,
    external_damping: np.ndarray | None = None,
) -> np.ndarray:
    """RAO (n, 6) complex [m/m, rad/m] at frequencies ``omega`` [rad/s] (module docstring).

    A(w) and B(w) are interpolated linearly on the database grid (exact on grid points).
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    b_ext = np.zeros((6, 6)) if external_damping is None else external_damping
    x = db.excitation_at(omega, np.full(omega.shape, heading))
    out = np.empty((omega.size, 6), dtype=complex)
    for k, w in enumerate(omega):
        a = _interp_matrix(db.omega, db.added_mass, w)
        b = _interp_matrix(db.omega, db.radiation_damping, w)
        lhs = -w * w * (mass_matrix + a) + 1j * w * (b + b_ext) + stiffness
        out[k] = np.linalg.solve(lhs, x[k])
    return out


def _interp_matrix(grid: np.ndarray, values: np.ndarray, w: float) -> np.ndarray:
    flat = values.reshape(values.shape[0], -1)
    return np.array([np.interp(w, grid, col) for col in flat.T]).reshape(values.shape[1:])
