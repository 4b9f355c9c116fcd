"""Regular and irregular waves: dispersion, elevation, kinematics, pressure (SI units).

Convention. A first-order component ``j`` has the elevation

    eta_j(x, y, t) = Re{ A_j exp(i (omega_j t - k_j (x cos(beta_j) + y sin(beta_j)))) }

(time dependence ``exp(+i omega t)``; ``A_j`` complex [m], ``|A_j|`` amplitude, ``arg A_j``
phase; ``beta_j`` [rad] the direction the waves travel towards, 0 = +x; z up from the mean
free surface, seabed at ``z = -h``). A regular wave of ``phase_deg`` ``phi`` has
``A = a exp(i phi)``: ``eta = a cos(omega t - k x + phi)``.

Linear (Airy) theory, with ``theta`` the phase above and ``d`` the unit heading vector:

    omega^2 = g k tanh(k h)                                        (dispersion)
    u = Re{ omega A cosh(k(z+h))/sinh(kh) e^(i theta) } d           (horizontal velocity)
    w = Re{ i omega A sinh(k(z+h))/sinh(kh) e^(i theta) }          (vertical velocity)
    p_dyn = Re{ rho g A cosh(k(z+h))/cosh(kh) e^(i theta) }        (dynamic pressure)

and the local acceleration is ``i omega`` times the velocity. Stokes second order in finite
depth (DNV-RP-C205 Sec. 3.2.3; Dean and Dalrymple, Water Wave Mechanics, Ch. 11), same
``theta``, first-order amplitude ``a``:

    eta_2 = k a^2/4 cosh(kh)(2 + cosh(2kh))/sinh^3(kh) cos(2 theta)
    u_2 = 3/4 omega k a^2 cosh(2k(z+h))/sinh^4(kh) cos(2 theta)
    w_2 = -3/4 omega k a^2 sinh(2k(z+h))/sinh^4(kh) sin(2 theta)
    p_2 = 3/4 rho g k a^2 tanh(kh)/sinh^2(kh) [cosh(2k(z+h))/sinh^2(kh) - 1/3] cos(2 theta)
          - 1/4 rho g k a^2 tanh(kh)/sinh^2(kh) [cosh(2k(z+h)) - 1]

(deep water: crest ``a + k a^2/2``, trough ``-a + k a^2/2``). Every hyperbolic ratio is
evaluated in exponentials of non-positive argument, so any depth works, including
``depth = inf``. The first-order components are kept separately (:attr:`WaveField.components`):
the hull excitation uses only those (docs/theory.md#airy-and-stokes-second-order).

Points above the instantaneous surface are in air: zero velocity and acceleration and zero
total pressure (``dynamic_pressure = rho g z`` there, so the total pressure ``-rho g z +
p_dyn`` is continuous). Regular waves evaluate the theory at the point itself (the profile
is continued above ``z = 0`` up to the crest); irregular seas use Wheeler stretching
(:mod:`tensim.physics.waves_synthesis`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from tensim.physics import waves_synthesis as synthesis
from tensim.physics.spectra import WaveSpectrum

STANDARD_GRAVITY = 9.80665  # [m/s2]
SEAWATER_DENSITY = 1025.0  # [kg/m3]
#: Default ramp: this many periods of a regular wave, or this long for an irregular sea.
RAMP_PERIODS_REGULAR = 10.0
RAMP_IRREGULAR = 100.0  # [s]
#: Miche breaking limit H/L <= BREAKING_STEEPNESS tanh(kh) (0.142 in deep water).
BREAKING_STEEPNESS = 0.142
#: The repeat period 2 pi / d_omega of a synthesis is the first multiple of this step that
#: exceeds the duration (and at least MIN_REPEAT_PERIOD) [s].
REPEAT_PERIOD_STEP = 100.0
MIN_REPEAT_PERIOD = 1000.0

#: Columns of each quantity the sea is evaluated for (``WaveField._evaluate``): dynamic
#: pressure; velocity (x, y, z); velocity and local acceleration.
QUANTITY_COLUMNS = {"pressure": 1, "velocity": 3, "kinematics": 6}
#: The power of omega in each quantity's coefficients (its highest derivative): weights
#: the components in the stretching's height count (``waves_synthesis.level_count``).
WEIGHT_ORDER = {"pressure": 0, "velocity": 1, "kinematics": 2}

_NEWTON_ITERATIONS = 8


def wavenumber(
    omega: np.ndarray | float, depth: float, gravity: float = STANDARD_GRAVITY
) -> np.ndarray:
    """Wavenumber ``k`` [rad/m] solving ``omega^2 = g k tanh(k h)`` exactly, vectorised.

    omega [rad/s] (any shape, >= 0), depth ``h`` [m] (``inf`` for deep water), gravity [m/s2].
    Newton's method on ``x tanh(x) = y`` (``x = kh``, ``y = omega^2 h / g``) from the explicit
    estimate of Fenton and McKee (1990), ``x0 = y coth(y^(3/4))^(2/3)`` (error < 5 %).
    Converges to machine precision in under 5 iterations; 8 are done, then the result is
    checked.
    """
    omega = np.asarray(omega, dtype=float)
    deep = omega**2 / gravity
    if math.isinf(depth):
        return deep
    if not depth > 0.0:
        raise ValueError(f"depth must be > 0 (got {depth} m)")
    y = deep * depth
    x = np.where(y > 0.0, y / np.tanh(np.maximum(y, 1e-300) ** 0.75) ** (2.0 / 3.0), 0.0)
    for _ in range(_NEWTON_ITERATIONS):
        tanh_x = np.tanh(x)
        slope = tanh_x + x * (1.0 - tanh_x**2)
        x = np.where(y > 0.0, x - (x * tanh_x - y) / np.where(slope > 0.0, slope, 1.0), 0.0)
    residual = np.abs(x * np.tanh(x) - y)
    if np.any(residual > 1e-12 * np.maximum(y, 1e-300)):
        raise ArithmeticError("dispersion relation did not converge")
    return x / depth


def wavelength(period: float, depth: float, gravity: float = STANDARD_GRAVITY) -> float:
    """Wavelength ``L = 2 pi / k`` [m] of a wave of ``period`` [s] in ``depth`` [m]."""
    return 2.0 * math.pi / float(wavenumber(2.0 * math.pi / period, depth, gravity))


def breaking_limit(period: float, depth: float, gravity: float = STANDARD_GRAVITY) -> float:
    """Miche's limiting steepness ``H/L = 0.142 tanh(kh)`` [-] (0.142 in deep water)."""
    k = float(wavenumber(2.0 * math.pi / period, depth, gravity))
    return BREAKING_STEEPNESS * (1.0 if math.isinf(depth) else math.tanh(k * depth))


def ramp_factor(t: np.ndarray | float, ramp_duration: float) -> np.ndarray:
    """Smooth start ``r(t)``: 0 for t <= 0, 1 for t >= ramp_duration [s], C2 in between.

    ``r = 10 s^3 - 15 s^4 + 6 s^5`` with ``s = t / ramp_duration`` (first and second
    derivatives vanish at both ends). ``ramp_duration = 0``: 1 everywhere.
    """
    t = np.asarray(t, dtype=float)
    if ramp_duration <= 0.0:
        return np.ones_like(t)
    s = np.clip(t / ramp_duration, 0.0, 1.0)
    return s**3 * (10.0 - 15.0 * s + 6.0 * s**2)


def _seabed_terms(k: np.ndarray, z: np.ndarray, depth: float) -> tuple[np.ndarray, ...]:
    """``exp(kz)``, ``exp(-k(z+2h))`` (broadcast over k and z), ``q = exp(-2kh)``,
    ``1 - q``, ``1 + q`` (shaped as k; they broadcast with the others)."""
    up = np.exp(k * z)
    if math.isinf(depth):
        zero = np.zeros_like(up)
        return up, zero, zero, np.ones_like(up), np.ones_like(up)
    down = np.exp(-k * (z + 2.0 * depth))
    q = np.exp(-2.0 * k * depth)
    return up, down, q, -np.expm1(-2.0 * k * depth), 1.0 + q


def depth_profiles(
    k: np.ndarray, z: np.ndarray, depth: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Linear depth profiles at heights z [m], broadcast over k [rad/m] and z:

    ``cosh(k(z+h))/sinh(kh)``, ``sinh(k(z+h))/sinh(kh)``, ``cosh(k(z+h))/cosh(kh)``.
    At ``k = 0`` (infinitely long wave) the first two are taken as their ``kh -> 0`` limits
    times ``kh`` (velocity ``omega A / (kh)`` is finite only for omega > 0), i.e. 0.
    """
    up, down, _, one_minus_q, one_plus_q = _seabed_terms(k, z, depth)
    safe = np.where(one_minus_q > 0.0, one_minus_q, 1.0)
    horizontal = np.where(one_minus_q > 0.0, (up + down) / safe, 0.0)
    vertical = np.where(one_minus_q > 0.0, (up - down) / safe, 0.0)
    return horizontal, vertical, (up + down) / one_plus_q


@dataclass(frozen=True)
class WaveComponents:
    """First-order wave components (see the module convention).

    omega: (n,) [rad/s], for irregular seas a uniform grid ``j0*d_omega + j*d_omega``;
    k: (n,) [rad/m] from the exact finite-depth dispersion relation; amplitude: (n,) complex
    [m]; heading: (n,) [rad]; depth [m].
    """

    omega: np.ndarray
    k: np.ndarray
    amplitude: np.ndarray
    heading: np.ndarray
    depth: float

    @property
    def size(self) -> int:
        """Number of components."""
        return int(self.omega.size)

    def phase_factor(self, x: np.ndarray, y: np.ndarray, order: int = 1) -> np.ndarray:
        """``exp(-i order k_j (x cos beta_j + y sin beta_j))``: (n, m) for m points [m]."""
        x = np.asarray(x, dtype=float).ravel()
        y = np.asarray(y, dtype=float).ravel()
        along = np.outer(np.cos(self.heading), x) + np.outer(np.sin(self.heading), y)
        return np.exp(-1j * order * self.k[:, None] * along)

    def time_series(self, transfer: np.ndarray, t0: float, dt: float, n: int) -> np.ndarray:
        """``Re{ sum_j transfer[j, ...] A_j exp(i omega_j t) }`` on ``t = t0 + dt*arange(n)``.

        transfer: (n_components, ...) complex (e.g. excitation per unit amplitude, (n, 6)).
        Returns (n, ...) real. FFT-based (chirp-z) when the grid is uniform, direct sum
        otherwise (:func:`tensim.physics.waves_synthesis.harmonic_sum`).
        """
        transfer = np.asarray(transfer, dtype=complex)
        if transfer.shape[:1] != (self.size,):
            raise ValueError(
                f"transfer must have {self.size} rows, one per component (got {transfer.shape})"
            )
        shape = (self.size,) + (1,) * (transfer.ndim - 1)
        coefficients = transfer * self.amplitude.reshape(shape)
        return synthesis.harmonic_sum(self.omega, coefficients, t0, dt, n)


def calm_components(depth: float) -> WaveComponents:
    """No waves: zero components."""
    empty = np.zeros(0)
    return WaveComponents(empty, empty, empty.astype(complex), empty, depth)


def regular_components(
    amplitude: float,
    period: float,
    heading: float,
    phase: float,
    depth: float,
    gravity: float = STANDARD_GRAVITY,
) -> WaveComponents:
    """One component of amplitude [m], period [s], heading [rad] and phase [rad]."""
    omega = np.array([2.0 * math.pi / period])
    return WaveComponents(
        omega,
        wavenumber(omega, depth, gravity),
        np.array([amplitude * np.exp(1j * phase)]),
        np.array([heading]),
        depth,
    )


def repeat_period(duration: float) -> float:
    """Repeat period ``2 pi / d_omega`` [s] of a synthesis: exceeds ``duration`` [s]."""
    span = max(duration, MIN_REPEAT_PERIOD)
    return REPEAT_PERIOD_STEP * (math.floor(span / REPEAT_PERIOD_STEP) + 1)


def irregular_components(
    spectrum: WaveSpectrum,
    heading: float,
    depth: float,
    duration: float,
    seed: int,
    random_amplitudes: bool = True,
    gravity: float = STANDARD_GRAVITY,
) -> WaveComponents:
    """Components of a unidirectional sea on the grid ``f_j = j / T_rep`` inside the band.

    ``T_rep = repeat_period(duration)`` [s]. Amplitudes: ``|A_j| = sqrt(2 S(f_j) df)`` times
    ``sqrt(-ln U_j)`` when random (Rayleigh, ``E|A_j|^2 = 2 S(f_j) df``), phases uniform in
    [0, 2 pi), both from ``numpy.random.default_rng(seed)`` (U first, then the phases, drawn
    in either case so the phases do not depend on ``random_amplitudes``).
    """
    period = repeat_period(duration)
    first = math.ceil(spectrum.f_min * period - 1e-9)
    last = math.floor(spectrum.f_max * period + 1e-9)
    index = np.arange(max(first, 1), last + 1)
    frequency = index / period
    omega = 2.0 * math.pi * frequency
    mean_square = 2.0 * spectrum.density(frequency) / period
    rng = np.random.default_rng(seed)
    uniform = 1.0 - rng.random(index.size)  # (0, 1]
    phase = 2.0 * math.pi * rng.random(index.size)
    modulus = np.sqrt(mean_square * (-np.log(uniform) if random_amplitudes else 1.0))
    return WaveComponents(
        omega,
        wavenumber(omega, depth, gravity),
        modulus * np.exp(1j * phase),
        np.full(index.size, heading),
        depth,
    )


def _stokes2_elevation_factor(k: np.ndarray, depth: float) -> np.ndarray:
    """``k/4 cosh(kh)(2 + cosh 2kh)/sinh^3(kh)`` [1/m] = ``k/2 (1+q)(1+4q+q^2)/(1-q)^3``."""
    _, _, q, one_minus_q, one_plus_q = _seabed_terms(k, np.zeros_like(k), depth)
    return 0.5 * k * one_plus_q * (1.0 + 4.0 * q + q**2) / one_minus_q**3


def _stokes2_velocity_profiles(
    k: np.ndarray, z: np.ndarray, depth: float
) -> tuple[np.ndarray, np.ndarray]:
    """``cosh(2k(z+h))/sinh^4(kh)`` and ``sinh(2k(z+h))/sinh^4(kh)`` (0 in deep water)."""
    if math.isinf(depth):
        zero = np.zeros(np.broadcast_shapes(k.shape, z.shape))
        return zero, zero
    _, _, _, one_minus_q, _ = _seabed_terms(k, z, depth)
    near = np.exp(2.0 * k * (z - depth))
    far = np.exp(-2.0 * k * (z + 3.0 * depth))
    return 8.0 * (near + far) / one_minus_q**4, 8.0 * (near - far) / one_minus_q**4


def _stokes2_pressure_profiles(
    k: np.ndarray, z: np.ndarray, depth: float
) -> tuple[np.ndarray, np.ndarray]:
    """Second-order pressure per ``rho g k a^2``: oscillating (cos 2 theta) and mean parts."""
    up, down, q, one_minus_q, one_plus_q = _seabed_terms(k, z, depth)
    if math.isinf(depth):
        return np.zeros_like(up), -0.5 * up**2
    near = np.exp(2.0 * k * (z - depth))
    far = np.exp(-2.0 * k * (z + 3.0 * depth))
    oscillating = 0.75 * (
        8.0 * (near + far) / (one_plus_q * one_minus_q**3)
        - 4.0 * q / (3.0 * one_plus_q * one_minus_q)
    )
    mean = -0.5 * (up**2 + down**2 - 2.0 * q) / (one_plus_q * one_minus_q)
    return oscillating, mean


@dataclass(frozen=True)
class WaveField:
    """The sea of one run: first-order components plus the Stokes-2 bound harmonic.

    components: first-order components (hull excitation uses these); ramp_duration [s]
    (applied by the caller with :func:`ramp_factor`); second_order: add the Stokes-2 terms of
    each component (regular ``stokes2``); stretching: Wheeler stretching (irregular seas);
    gravity [m/s2]; water_density [kg/m3].
    """

    components: WaveComponents
    ramp_duration: float
    second_order: bool = False
    stretching: bool = False
    gravity: float = STANDARD_GRAVITY
    water_density: float = SEAWATER_DENSITY

    def elevation(self, t0: float, dt: float, n: int, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Full elevation [m] (with the Stokes-2 harmonic): (n, m) at points x, y (m,) [m]."""
        c = self.components
        phase = c.phase_factor(x, y)
        eta = c.time_series(phase, t0, dt, n)
        if self.second_order and c.size:
            factor = _stokes2_elevation_factor(c.k, c.depth)
            coefficients = (factor * c.amplitude**2)[:, None] * c.phase_factor(x, y, 2)
            eta += synthesis.harmonic_sum(2.0 * c.omega, coefficients, t0, dt, n)
        return eta

    @property
    def unidirectional(self) -> bool:
        """True if every component travels the same way (the horizontal kinematics are one
        series along that heading)."""
        heading = self.components.heading
        return bool(heading.size and np.all(heading == heading[0]))

    def _reduced_coefficients(
        self, z: np.ndarray, phase: np.ndarray, quantity: str, select: np.ndarray | None = None
    ) -> np.ndarray:
        """(r, m, n_c) coefficients at heights z (m,) with the phase factors (n_c, m) of the
        independent columns of ``quantity`` (:meth:`_expand`), or of the ``select`` ones:
        pressure [p]; velocity [u_h, w] in a unidirectional sea (u_h along the heading),
        [u, v, w] otherwise; kinematics: those and their local accelerations."""
        c = self.components
        horizontal, vertical, pressure_profile = depth_profiles(c.k[None, :], z[:, None], c.depth)
        a_phase = c.amplitude * phase.T
        if quantity == "pressure":
            return (self.water_density * self.gravity * pressure_profile * a_phase)[None]
        wa = c.omega * a_phase
        along = wa * horizontal
        if self.unidirectional:
            parts = [along, 1j * wa * vertical]
        else:
            parts = [along * np.cos(c.heading), along * np.sin(c.heading), 1j * wa * vertical]
        if quantity == "kinematics":
            parts += [1j * c.omega * part for part in parts]
        if select is not None:
            parts = [parts[i] for i in select]
        return np.stack(parts)

    def _reduced_selection(self, needed: np.ndarray, quantity: str) -> np.ndarray:
        """(m, r) the reduced columns that give the ``needed`` (m, 3) velocity components
        (x, y, z) of each point (and their accelerations)."""
        if quantity == "pressure":
            return np.ones((needed.shape[0], 1), dtype=bool)
        if self.unidirectional:
            needed = np.column_stack([needed[:, 0] | needed[:, 1], needed[:, 2]])
        return np.tile(needed, 2) if quantity == "kinematics" else needed

    def _expand(self, reduced: np.ndarray, quantity: str) -> np.ndarray:
        """The columns of ``quantity`` (last axis: 1 pressure, 3 velocity, 6 velocity and
        acceleration) from the reduced ones of :meth:`_reduced_coefficients`, which are
        linear in them (coefficients or series alike)."""
        if quantity == "pressure" or not self.unidirectional:
            return reduced
        beta = self.components.heading[0]
        cos, sin = np.cos(beta), np.sin(beta)
        parts = []
        for first in range(0, reduced.shape[-1], 2):
            horizontal = reduced[..., first]
            parts += [horizontal * cos, horizontal * sin, reduced[..., first + 1]]
        return np.stack(parts, axis=-1)

    def _linear_coefficients(self, z: np.ndarray, phase: np.ndarray, pressure: bool) -> np.ndarray:
        """(n_c, m, q) coefficients at heights z (m,): q = 6 (velocity, acceleration) or 1."""
        quantity = "pressure" if pressure else "kinematics"
        reduced = self._reduced_coefficients(z, phase, quantity).transpose(2, 1, 0)
        return self._expand(reduced, quantity)

    def _second_order_series(
        self,
        z: np.ndarray,
        x: np.ndarray,
        y: np.ndarray,
        t0: float,
        dt: float,
        n: int,
        pressure: bool,
    ) -> np.ndarray:
        """Stokes-2 velocity+acceleration (n, m, 6) or pressure (n, m, 1) at fixed points."""
        c = self.components
        a2 = (c.amplitude**2)[:, None] * c.phase_factor(x, y, 2)
        k, zz = c.k[:, None], z[None, :]
        if pressure:
            oscillating, mean = _stokes2_pressure_profiles(k, zz, c.depth)
            scale = self.water_density * self.gravity * c.k[:, None]
            series = synthesis.harmonic_sum(2 * c.omega, scale * oscillating * a2, t0, dt, n)
            series += np.sum(scale * mean * np.abs(c.amplitude[:, None]) ** 2, axis=0)
            return series[..., None]
        g_c, g_s = _stokes2_velocity_profiles(k, zz, c.depth)
        wa = (0.75 * c.omega * c.k)[:, None] * a2
        direction = np.stack([np.cos(c.heading), np.sin(c.heading)], axis=-1)[:, None, :]
        velocity = np.concatenate(
            [(wa * g_c)[..., None] * direction, (1j * wa * g_s)[..., None]], axis=-1
        )
        coefficients = np.concatenate([velocity, 2j * c.omega[:, None, None] * velocity], axis=-1)
        return synthesis.harmonic_sum(2 * c.omega, coefficients, t0, dt, n)

    def _distinct(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The distinct points (d, 3) as the sea sees them and, per point, its row there: in
        a unidirectional sea points at the same height and distance along the heading
        (e.g. port and starboard in head seas) have the same kinematics, bit for bit."""
        key = points
        if self.unidirectional:
            beta = self.components.heading[:1]
            along = np.outer(np.cos(beta), points[:, 0]) + np.outer(np.sin(beta), points[:, 1])
            key = np.column_stack([along[0], points[:, 2]])
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        return points[first], inverse.reshape(-1)

    def point_series(
        self,
        t0: float,
        dt: float,
        n: int,
        points: np.ndarray,
        quantity: str,
        needed: np.ndarray | None = None,
    ) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """Per distinct point (:meth:`_distinct`): (the rows of ``points`` (m, 3) at it, its
        series (n, q) of ``quantity`` (a key of :data:`QUANTITY_COLUMNS`; columns as
        :meth:`_expand`), its elevation (n,)) on ``t0 + dt*arange(n)``; zero in air, ramp
        not applied.

        ``needed`` (m, 3) bool: the velocity components (x, y, z) each point needs (with
        their accelerations); a stretched sea evaluates only those of some row at the point
        (the others are zero). One point at a time: the temporaries are a point's."""
        c = self.components
        distinct, inverse = self._distinct(points)
        x, y, z = distinct[:, 0], distinct[:, 1], distinct[:, 2]
        eta = self.elevation(t0, dt, n, x, y)
        if self.stretching:
            wanted = np.zeros((distinct.shape[0], 3), dtype=bool)
            np.logical_or.at(wanted, inverse, True if needed is None else needed)
            select = self._reduced_selection(wanted, quantity)
            for i in range(distinct.shape[0]):
                reduced = self._stretched(t0, dt, n, distinct[i], eta[:, i], quantity, select[i])
                yield np.flatnonzero(inverse == i), self._expand(reduced, quantity), eta[:, i]
            return
        coefficients = self._reduced_coefficients(z, c.phase_factor(x, y), quantity)
        series = synthesis.harmonic_rows(c.omega, coefficients.reshape(-1, c.size), t0, dt, n)
        out = self._expand(
            series.reshape(coefficients.shape[:2] + (n,)).transpose(2, 1, 0), quantity
        )
        if self.second_order:
            q = QUANTITY_COLUMNS[quantity]
            out += self._second_order_series(z, x, y, t0, dt, n, quantity == "pressure")[..., :q]
        out[z[None, :] > eta] = 0.0
        for i in range(distinct.shape[0]):
            yield np.flatnonzero(inverse == i), out[:, i], eta[:, i]

    def _evaluate(
        self, t0: float, dt: float, n: int, points: np.ndarray, quantity: str
    ) -> tuple[np.ndarray, np.ndarray]:
        """(n, m, q) of ``quantity`` (:meth:`_expand`) and the elevation (n, m) at points."""
        m = points.shape[0]
        out = np.zeros((n, m, QUANTITY_COLUMNS[quantity]))
        eta = np.zeros((n, m))
        if self.components.size:
            for rows, series, elevation in self.point_series(t0, dt, n, points, quantity):
                out[:, rows] = series[:, None, :]
                eta[:, rows] = elevation[:, None]
        return out, eta

    def _stretched(
        self,
        t0: float,
        dt: float,
        n: int,
        point: np.ndarray,
        eta: np.ndarray,
        quantity: str,
        select: np.ndarray,
    ) -> np.ndarray:
        """Wheeler-stretched reduced columns (n, r) at a point (3,) under the elevation eta
        (n,) there, the ``select`` (r,) bool ones (the others zero); zero in air."""
        c = self.components
        h = c.depth
        x, y, z = point
        out = np.zeros((n, select.size))
        columns = np.flatnonzero(select)
        if columns.size == 0:
            return out
        phase = c.phase_factor(x, y)
        zs = z - eta if math.isinf(h) else h * (z - eta) / (h + eta)

        def coefficients_at(levels: np.ndarray) -> np.ndarray:
            return self._reduced_coefficients(levels, phase, quantity, columns)

        wet = zs <= 0.0
        top = float(zs[wet].max()) if np.any(wet) else 0.0
        profile, _, _ = depth_profiles(c.k, np.array(top), h)
        weight = c.omega ** WEIGHT_ORDER[quantity] * np.abs(c.amplitude) * profile
        series = synthesis.stretched_series(
            c.omega, coefficients_at, zs, weight, c.k, t0, dt, columns.size
        )
        out[:, columns] = series.T
        out[z > eta] = 0.0
        return out

    def kinematics(
        self, t0: float, dt: float, n: int, points: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Fluid velocity and local acceleration (n, m, 3) [m/s, m/s2] at fixed points (m, 3).

        z [m] from the mean surface; points above the instantaneous surface get zero. Wheeler
        stretching for irregular seas, full Stokes 2 for ``stokes2``; ramp and current NOT
        included.
        """
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out, _ = self._evaluate(t0, dt, n, points, "kinematics")
        return out[..., :3], out[..., 3:]

    def dynamic_pressure(self, t0: float, dt: float, n: int, points: np.ndarray) -> np.ndarray:
        """Dynamic pressure ``p + rho g z`` [Pa], (n, m) at fixed points (m, 3) [m].

        Above the instantaneous surface the total pressure is zero: ``rho g z`` there. Ramp
        NOT applied.
        """
        points = np.atleast_2d(np.asarray(points, dtype=float))
        out, eta = self._evaluate(t0, dt, n, points, "pressure")
        z = points[None, :, 2]
        return np.where(z > eta, self.water_density * self.gravity * z, out[..., 0])
