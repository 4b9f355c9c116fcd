"""Direct-acting hydro-pneumatic riser tensioner (Wang & Liu 2018, Secs 2-3;
docs/theory.md#tensioner).

Per cylinder, with stroke ``s`` [m] from mid-stroke (positive compresses the high-pressure
gas and raises tension) and stroke rate ``v`` [m/s]:

- gas (adiabatic, Eq. 4 with the LP sign resolved in docs/theory.md#gas-law-and-areas):
  ``PA = PA0 (1 - Ar s / VA0)^-k``, ``PB = PB0 (1 + Ap s / VB0)^-k``
- hydraulic force (Eq. 7): ``F_hyd = PA Ar - PB Ap``, ``Ar = pi/4 (Dp^2 - Dr^2)``,
  ``Ap = pi/4 Dp^2``
- friction (Eq. 5): static ``Fs = Ar |Ppr|``, Coulomb ``Fc = c Fs``;
  Stribeck ``(Fc + (Fs - Fc) exp(-|v|/vl)) sgn v``, viscous ``kv |v|^av sgn v``,
  pressure-dependent ``Fs sgn v``; total ``F_T = F_hyd + F_fr`` (Eq. 6)
- end stop beyond ``|s| > stroke_limit``: a stiff spring-damper.

The ``*_raw`` functions take only floats and arrays (no objects), work on scalars and
numpy arrays alike, and compile unchanged with ``numba.njit`` for the coupled kernel.
The friction law is memoryless: a function of stroke rate only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numba.extending import register_jitable

Model = Literal["hysteretic", "nonlinear", "linear"]


@register_jitable
def hp_pressure_raw(s, ar, va0, pa0, k):
    """High-pressure gas pressure [Pa]: ``PA0 (1 - Ar s / VA0)^-k``."""
    return pa0 * (1.0 - ar * s / va0) ** (-k)


def lp_pressure_raw(s, ap, vb0, pb0, k):
    """Low-pressure gas pressure [Pa]: ``PB0 (1 + Ap s / VB0)^-k``."""
    return pb0 * (1.0 + ap * s / vb0) ** (-k)


@register_jitable
def gas_energy_raw(s, ar, ap, va0, pa0, vb0, pb0, k):
    """Internal energy of one cylinder's adiabatic HP and LP gas [J] at stroke s [m]:
    ``p V / (k - 1)`` of each, ``V_A = VA0 - Ar s``, ``V_B = VB0 + Ap s``; its derivative in s
    is the gas force ``PA Ar - PB Ap`` (docs/theory.md#energy-balance-of-the-release)."""
    va = va0 - ar * s
    vb = vb0 + ap * s
    return (pa0 * va0**k * va ** (1.0 - k) + pb0 * vb0**k * vb ** (1.0 - k)) / (k - 1.0)


@register_jitable
def hydraulic_force_raw(s, ar, ap, va0, pa0, vb0, pb0, k):
    """Gas force of one cylinder [N] (Eq. 7): ``PA Ar - PB Ap`` (self-contained for numba)."""
    return pa0 * (1.0 - ar * s / va0) ** (-k) * ar - pb0 * (1.0 + ap * s / vb0) ** (-k) * ap


@register_jitable
def hydraulic_stiffness_raw(s, ar, ap, va0, pa0, vb0, pb0, k):
    """``dF_hyd/ds`` of one cylinder [N/m]."""
    hp = k * pa0 * ar * ar / va0 * (1.0 - ar * s / va0) ** (-k - 1.0)
    lp = k * pb0 * ap * ap / vb0 * (1.0 + ap * s / vb0) ** (-k - 1.0)
    return hp + lp


def stribeck_raw(v, fs, fc, vl):
    """Stribeck friction [N]: ``(Fc + (Fs - Fc) exp(-|v|/vl)) sgn v``."""
    return (fc + (fs - fc) * np.exp(-np.abs(v) / vl)) * np.sign(v)


def viscous_raw(v, kv, av):
    """Viscous friction [N]: ``kv |v|^av sgn v``."""
    return kv * np.abs(v) ** av * np.sign(v)


def pressure_friction_raw(v, fs):
    """Pressure-dependent friction [N]: ``Fs sgn v`` (constant magnitude, paper Fig. 3)."""
    return fs * np.sign(v)


@register_jitable
def gas_margins_raw(s, ar, ap, va0, vb0):
    """Relative gas volumes ``(1 - Ar s / VA0, 1 + Ap s / VB0)`` [-] at stroke s [m]; both
    must stay > 0."""
    return 1.0 - ar * s / va0, 1.0 + ap * s / vb0


@register_jitable
def end_stop_raw(s, v, limit, stiffness, damping):
    """End-stop force [N] beyond ``|s| > limit``: spring-damper that only pushes.

    Beyond +limit the stop adds tension (``max(0, k d + c v)``), beyond -limit it removes
    tension (``min(0, ...)``); zero inside the limits.
    """
    over = np.maximum(s - limit, 0.0)
    under = np.minimum(s + limit, 0.0)
    upper = np.maximum(stiffness * over + damping * v, 0.0) * (over > 0.0)
    lower = np.minimum(stiffness * under + damping * v, 0.0) * (under < 0.0)
    return upper + lower


@dataclass(frozen=True)
class Tensioner:
    """Parameters of a tensioner of ``n_cylinders`` identical cylinders (SI units).

    ``operating_stroke`` s0 [m] is the static stroke; ``model`` selects the force law:
    ``hysteretic`` (gas + friction), ``nonlinear`` (gas only), ``linear`` (gas stiffness
    at s0). Friction switches ``stribeck``/``viscous``/``pressure`` act in ``hysteretic``.
    """

    piston_area: float  # Ap [m2], piston side, connected to the LP vessels
    rod_annulus_area: float  # Ar [m2], rod side, connected to the HP vessels
    hp_volume: float  # VA0 [m3]
    hp_pressure: float  # PA0 [Pa]
    lp_volume: float  # VB0 [m3]
    lp_pressure: float  # PB0 [Pa]
    gas_exponent: float  # k [-]
    pressure_drop: float  # Ppr [Pa]
    coulomb_ratio: float  # Fc / Fs [-]
    stribeck_velocity: float  # vl [m/s]
    viscous_coefficient: float  # kv [N s/m per (m/s)^(av-1)]
    viscous_exponent: float  # av [-]
    stroke_limit: float  # [m]
    end_stop_stiffness: float  # [N/m]
    end_stop_damping: float  # [N s/m]
    end_stop_travel: float  # [m] past the limit before the run fails
    model: Model = "hysteretic"
    stribeck: bool = True
    viscous: bool = True
    pressure: bool = True
    n_cylinders: int = 1
    n_failed: int = 0
    operating_stroke: float = 0.0  # s0 [m]

    @property
    def static_friction(self) -> float:
        """Fs = Ar |Ppr| [N] (kp = Ar, docs/theory.md#friction)."""
        return self.rod_annulus_area * abs(self.pressure_drop)

    @property
    def coulomb_friction(self) -> float:
        """Fc = coulomb_ratio * Fs [N]."""
        return self.coulomb_ratio * self.static_friction

    @property
    def n_active(self) -> int:
        """Cylinders carrying load."""
        return self.n_cylinders - self.n_failed

    @property
    def friction_bound(self) -> float:
        """Largest static friction of one cylinder at rest [N]: Stribeck Fs + pressure Fs."""
        if self.model != "hysteretic":
            return 0.0
        return self.static_friction * (float(self.stribeck) + float(self.pressure))

    @property
    def gas_parameters(self) -> tuple[float, float, float, float, float, float, float]:
        """``(Ar, Ap, VA0, PA0, VB0, PB0, k)``: the gas arguments of the ``*_raw`` laws."""
        return (
            self.rod_annulus_area,
            self.piston_area,
            self.hp_volume,
            self.hp_pressure,
            self.lp_volume,
            self.lp_pressure,
            self.gas_exponent,
        )

    def with_operating_stroke(self, s0: float) -> Tensioner:
        """A copy at another static stroke."""
        return replace(self, operating_stroke=s0)

    # --- per-cylinder laws -------------------------------------------------------------
    def hp_pressure_at(self, s: np.ndarray | float) -> np.ndarray:
        """High-pressure gas pressure [Pa] at stroke s [m]."""
        return np.asarray(
            hp_pressure_raw(
                s, self.rod_annulus_area, self.hp_volume, self.hp_pressure, self.gas_exponent
            )
        )

    def lp_pressure_at(self, s: np.ndarray | float) -> np.ndarray:
        """Low-pressure gas pressure [Pa] at stroke s [m]."""
        return np.asarray(
            lp_pressure_raw(
                s, self.piston_area, self.lp_volume, self.lp_pressure, self.gas_exponent
            )
        )

    def gas_force(self, s: np.ndarray | float) -> np.ndarray:
        """Nonlinear gas force of one cylinder [N] (Eq. 7)."""
        return np.asarray(hydraulic_force_raw(s, *self.gas_parameters))

    def gas_stiffness(self, s: np.ndarray | float) -> np.ndarray:
        """dF_hyd/ds of one cylinder [N/m]."""
        return np.asarray(hydraulic_stiffness_raw(s, *self.gas_parameters))

    def hydraulic_force(self, s: np.ndarray | float) -> np.ndarray:
        """Hydraulic force of one cylinder [N] in the selected model (linear: tangent at s0)."""
        if self.model == "linear":
            s0 = self.operating_stroke
            return np.asarray(self.gas_force(s0) + self.gas_stiffness(s0) * (np.asarray(s) - s0))
        return self.gas_force(s)

    def friction_parts(self, v: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(Stribeck, viscous, pressure-dependent) friction of one cylinder [N] at rate v."""
        v = np.asarray(v, dtype=float)
        zero = np.zeros_like(v)
        if self.model != "hysteretic":
            return zero, zero, zero
        fs, fc = self.static_friction, self.coulomb_friction
        stribeck = stribeck_raw(v, fs, fc, self.stribeck_velocity) if self.stribeck else zero
        viscous = (
            viscous_raw(v, self.viscous_coefficient, self.viscous_exponent)
            if self.viscous
            else zero
        )
        pressure = pressure_friction_raw(v, fs) if self.pressure else zero
        return np.asarray(stribeck), np.asarray(viscous), np.asarray(pressure)

    def end_stop_force(self, s: np.ndarray | float, v: np.ndarray | float) -> np.ndarray:
        """End-stop force of one cylinder [N]."""
        return np.asarray(
            end_stop_raw(
                np.asarray(s, dtype=float),
                np.asarray(v, dtype=float),
                self.stroke_limit,
                self.end_stop_stiffness,
                self.end_stop_damping,
            )
        )

    def cylinder_force(self, s: np.ndarray | float, v: np.ndarray | float) -> np.ndarray:
        """Tension of one cylinder [N]: hydraulic + friction + end stop (Eq. 6)."""
        stribeck, viscous, pressure = self.friction_parts(v)
        return self.hydraulic_force(s) + stribeck + viscous + pressure + self.end_stop_force(s, v)

    def tension(self, s: np.ndarray | float, v: np.ndarray | float) -> np.ndarray:
        """Tensioner force of all active cylinders [N] at a common stroke and rate."""
        return self.n_active * self.cylinder_force(s, v)

    # --- checks ------------------------------------------------------------------------
    def gas_margins(self, s: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Relative gas volumes ``1 - Ar s/VA0`` and ``1 + Ap s/VB0``; both must stay > 0."""
        return gas_margins_raw(
            np.asarray(s, dtype=float),
            self.rod_annulus_area,
            self.piston_area,
            self.hp_volume,
            self.lp_volume,
        )

    @property
    def travel_limit(self) -> float:
        """Stroke magnitude past which a run fails [m]: stroke limit + end-stop travel."""
        return self.stroke_limit + self.end_stop_travel


def cylinder_areas(piston_diameter: float, rod_diameter: float) -> tuple[float, float]:
    """(Ap, Ar) [m2]: piston area ``pi/4 Dp^2`` and rod-side annulus ``pi/4 (Dp^2 - Dr^2)``."""
    ap = math.pi / 4.0 * piston_diameter**2
    return ap, ap - math.pi / 4.0 * rod_diameter**2
