"""Radiation memory of the Cummins equation: impulse response K(t) and a state-space fit.

Cummins (1962): ``(M + A_inf) x'' + mu(t) + C x = F``, ``mu(t) = int_0^t K(t - s) x'(s) ds``,
with (Ogilvie 1964)

    K(t) = (2 / pi) int_0^inf B(w) cos(w t) dw,
    A(w) = A_inf - (1 / w) int_0^inf K(t) sin(w t) dt.

**Interpolation and tail rule.** B(w) is interpolated monotonically (PCHIP) on the database
grid with B(0) = 0 (a 3-D body radiates no waves at zero frequency); above the highest
frequency ``w_max`` it decays as ``B(w_max) (w_max / w)^3`` up to ``TAIL_FACTOR w_max`` and
is zero beyond. A coarse grid is not refused: :func:`impulse_response` reconstructs A(w) from
K(t) by Ogilvie's relation and warns, naming the widest period gap, when the reconstruction
misses the database's A(w) by more than ``RECONSTRUCTION_TOLERANCE`` of its variation.

**State space.** Each significant entry K_ij is realised by the eigensystem realisation
algorithm (Kung 1978; Kristiansen, Hjulstad and Egeland 2005 for this use): the Hankel
matrix of the samples ``K_ij(n Ts)``, an SVD truncated to order r, and the continuous model
``A_c = log(A_d) / Ts`` (exact for a sampled impulse response), ``K_ij(t) = c exp(A_c t) b``.
The order is the smallest even r <= ``MAX_ORDER`` whose impulse response matches K_ij within
``FIT_TOLERANCE`` of its own peak max|K_ij|. The blocks are stacked into ``z' = Ar z + Br v``,
``mu = Cr z``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from tensim.physics.hydro import HydroDatabase

LOG = logging.getLogger(__name__)

TAIL_FACTOR = 3.0
TAIL_POWER = 3.0
RECONSTRUCTION_TOLERANCE = 0.05
FIT_TOLERANCE = 0.01
MAX_ORDER = 16
#: Off-diagonal entries smaller than this fraction of sqrt(max|K_ii| max|K_jj|) are dropped.
COUPLING_THRESHOLD = 1e-3


def damping_spline(db: HydroDatabase) -> tuple[np.ndarray, np.ndarray]:
    """Fine frequency grid (n,) [rad/s] and B(w) (n, 6, 6) on it, with the tail rule."""
    w_max = float(db.omega[-1])
    d_omega = min(0.002, 0.25 * float(np.min(np.diff(db.omega))))
    w = np.arange(0.0, TAIL_FACTOR * w_max + d_omega, d_omega)
    grid = np.concatenate([[0.0], db.omega])
    values = np.concatenate([np.zeros((1, 6, 6)), db.radiation_damping])
    inside = w <= w_max
    b = np.empty((w.size, 6, 6))
    from scipy.interpolate import PchipInterpolator  # only when a kernel is computed

    b[inside] = PchipInterpolator(grid, values, axis=0)(w[inside])
    b[~inside] = db.radiation_damping[-1] * (w_max / w[~inside])[:, None, None] ** TAIL_POWER
    return w, b


def impulse_response(db: HydroDatabase, t: np.ndarray, check: bool = True) -> np.ndarray:
    """K(t) (nt, 6, 6) [N/m/s ...] at times ``t`` [s] by the cosine transform of B(w).

    Trapezoidal rule on the fine grid of :func:`damping_spline`. With ``check``, A(w) is
    reconstructed on the database grid and a coarse grid is reported (module docstring).
    """
    w, b = damping_spline(db)
    weights = np.full(w.size, w[1] - w[0])
    weights[[0, -1]] *= 0.5
    kernel = np.cos(np.outer(t, w)) * weights
    k = (2.0 / np.pi) * np.tensordot(kernel, b, axes=(1, 0))
    if check:
        check_grid(db)
    return k


def reconstructed_added_mass(
    db: HydroDatabase, memory: float = 200.0, dt: float = 0.05
) -> np.ndarray:
    """A(w) (nw, 6, 6) from K(t) over ``[0, memory]`` s by Ogilvie's relation."""
    t = np.arange(0.0, memory + dt, dt)
    k = impulse_response(db, t, check=False)
    weights = np.full(t.size, dt)
    weights[[0, -1]] *= 0.5
    sines = np.sin(np.outer(db.omega, t)) * weights
    return db.added_mass_infinite - np.tensordot(sines, k, axes=(1, 0)) / db.omega[:, None, None]


def check_grid(db: HydroDatabase) -> float:
    """Largest A(w) reconstruction error over the diagonal DOFs, relative; warns when large."""
    a_rec = reconstructed_added_mass(db)
    worst, worst_dof = 0.0, 0
    for dof in range(6):
        span = np.max(np.abs(db.added_mass[:, dof, dof] - db.added_mass_infinite[dof, dof]))
        if span <= 0:
            continue
        err = np.max(np.abs(a_rec[:, dof, dof] - db.added_mass[:, dof, dof])) / span
        if err > worst:
            worst, worst_dof = float(err), dof
    if worst > RECONSTRUCTION_TOLERANCE:
        periods = db.periods
        gaps = np.abs(np.diff(db.omega))
        j = int(np.argmax(gaps))
        LOG.warning(
            "%s: the frequency grid limits K(t) accuracy: A(w) rebuilt from B(w) misses the "
            "database by %.1f %% of its variation (DOF %d); widest gap %.3g -> %.3g s",
            db.source or "hydrodynamic database",
            100 * worst,
            worst_dof + 1,
            periods[j],
            periods[j + 1],
        )
    return worst


@dataclass(frozen=True)
class RadiationStateSpace:
    """``z' = a z + b v``, ``mu = c z``: a (n, n), b (n, 6), c (6, n); orders of each block."""

    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    blocks: tuple[tuple[int, int, int], ...]

    @property
    def n_states(self) -> int:
        """Number of radiation states."""
        return self.a.shape[0]

    def discretized(self, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """Exact step (Phi, Gamma) for a velocity held constant over ``dt`` [s] (ZOH)."""
        from scipy.linalg import expm

        n = self.n_states
        big = np.zeros((n + 6, n + 6))
        big[:n, :n] = self.a * dt
        big[:n, n:] = self.b * dt
        e = expm(big)
        return e[:n, :n], e[:n, n:]

    def impulse_response(self, t: np.ndarray) -> np.ndarray:
        """K(t) (nt, 6, 6) of the fitted model."""
        lam, vec = np.linalg.eig(self.a)
        left = self.c @ vec
        right = np.linalg.solve(vec, self.b)
        expo = np.exp(np.outer(t, lam))
        return np.real(np.einsum("ik,tk,kj->tij", left, expo, right))


def _hankel(h: np.ndarray) -> tuple[np.ndarray, ...]:
    """(u, s, vt) of the Hankel matrix H0 of the samples and the shifted matrix H1."""
    m = (h.size - 1) // 2
    idx = np.add.outer(np.arange(m), np.arange(m))
    h0, h1 = h[idx], h[idx + 1]
    u, s, vt = np.linalg.svd(h0)
    return u, s, vt, h1


def _era(
    h: np.ndarray, order: int, ts: float, hankel: tuple[np.ndarray, ...] | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Continuous (a, b, c) of order ``order`` from samples h_n = K(n ts), or None if unusable.

    ``hankel``: :func:`_hankel` of ``h``, computed once for all the orders tried.
    """
    u, s, vt, h1 = _hankel(h) if hankel is None else hankel
    if s[order - 1] <= 1e-12 * s[0]:
        return None
    ur, sr, vr = u[:, :order], s[:order], vt[:order]
    isq = 1.0 / np.sqrt(sr)
    ad = (isq[:, None] * (ur.T @ h1 @ vr.T)) * isq[None, :]
    bd = np.sqrt(sr) * vr[:, 0]
    cd = ur[0] * np.sqrt(sr)
    lam, vec = np.linalg.eig(ad)
    if np.any(np.abs(lam) >= 1.0) or np.any((np.abs(lam.imag) < 1e-12) & (lam.real <= 0)):
        return None
    ac = vec @ np.diag(np.log(lam) / ts) @ np.linalg.inv(vec)
    if np.max(np.abs(ac.imag)) > 1e-8 * np.max(np.abs(ac.real)):
        return None
    return ac.real, bd, cd


def fit_state_space(
    db: HydroDatabase,
    memory: float = 60.0,
    ts: float = 0.25,
    tolerance: float = FIT_TOLERANCE,
) -> RadiationStateSpace:
    """State-space model of the radiation memory (module docstring).

    ``memory`` [s]: length of K(t) used for the fit; ``ts`` [s]: its sampling interval.
    """
    t = np.arange(0.0, memory + 0.5 * ts, ts)
    k = impulse_response(db, t, check=False)
    peak = np.max(np.abs(k), axis=0)
    diag = np.diag(peak)
    a_blocks, b_cols, c_rows, blocks = [], [], [], []
    for i in range(6):
        for j in range(6):
            scale = np.sqrt(diag[i] * diag[j])
            if scale <= 0 or peak[i, j] < COUPLING_THRESHOLD * scale:
                continue
            fit = _fit_entry(k[:, i, j], t, ts, tolerance * peak[i, j])
            if fit is None:
                raise ValueError(f"no stable state-space fit of K[{i + 1},{j + 1}]")
            a, b, c = fit
            a_blocks.append(a)
            b_cols.append((j, b))
            c_rows.append((i, c))
            blocks.append((i, j, a.shape[0]))
    n = sum(a.shape[0] for a in a_blocks)
    big_a, big_b, big_c = np.zeros((n, n)), np.zeros((n, 6)), np.zeros((6, n))
    pos = 0
    for a, (j, b), (i, c) in zip(a_blocks, b_cols, c_rows, strict=True):
        r = a.shape[0]
        big_a[pos : pos + r, pos : pos + r] = a
        big_b[pos : pos + r, j] = b
        big_c[i, pos : pos + r] = c
        pos += r
    LOG.info("radiation state space: %d states over %d entries", n, len(blocks))
    return RadiationStateSpace(big_a, big_b, big_c, tuple(blocks))


def _fit_entry(
    h: np.ndarray, t: np.ndarray, ts: float, allowed: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    best = None
    hankel = _hankel(h)
    for order in range(2, MAX_ORDER + 1, 2):
        fit = _era(h, order, ts, hankel)
        if fit is None:
            continue
        a, b, c = fit
        lam, vec = np.linalg.eig(a)
        resp = np.real((c @ vec) @ (np.exp(np.outer(lam, t)) * np.linalg.solve(vec, b)[:, None]))
        err = float(np.max(np.abs(resp - h)))
        if best is None or err < best[0]:
            best = (err, fit)
        if err <= allowed:
            return fit
    if best is not None:
        LOG.warning("radiation fit: best error %.3g exceeds %.3g", best[0], allowed)
        return best[1]
    return None
