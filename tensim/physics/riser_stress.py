"""Stresses in the riser wall from the effective tension and the signed bending moment.

One place for the definitions shared by the strength check (von Mises) and the fatigue
stress: see ``docs/theory.md#riser-stress``. SI units: N, N m, Pa, m.

- Wall (true) tension from the effective tension (Sparks):
  ``N = T_e + p_i A_i - p_e A_e``, ``A_i = pi D_i^2 / 4``, ``A_e = pi D_o^2 / 4``.
- Fibre stress at angle ``theta`` around the circumference (0 = the tension side of a
  positive moment): ``sigma_x = N / A_s + M cos(theta) (D_o / 2) / I`` with the **signed**
  moment ``M``.
- Thick-wall (Lame) hoop and radial stress of internal pressure ``p_i`` and external
  pressure ``p_e`` at radius ``r``:
  ``sigma_h = (p_i a^2 - p_e b^2) / (b^2 - a^2) + (p_i - p_e) a^2 b^2 / ((b^2 - a^2) r^2)``,
  ``sigma_r = (p_i a^2 - p_e b^2) / (b^2 - a^2) - (p_i - p_e) a^2 b^2 / ((b^2 - a^2) r^2)``,
  ``a = D_i / 2``, ``b = D_o / 2``.
- von Mises of the three principal stresses (no shear: torsion is not modelled).
- Strength check (:func:`riser_section_stress`): the largest von Mises stress over
  ``n_points`` equally spaced angles around the circumference, at the outer and the inner
  fibre (bending ``M cos(theta) r / I`` at each radius, hoop and radial from Lame at each),
  pressures hydrostatic at the location's depth; utilisation against the API RP 16Q
  allowable ``f sigma_y`` (``f`` of :data:`ALLOWABLE_FRACTION`): see
  ``docs/reliability.md#riser-stress``.

- The same largest von Mises stress in closed form, for every solver step
  (:func:`fibre_von_mises_squared`): with ``c = (sigma_h + sigma_r)/2`` the square is
  ``(sigma_x - c)^2 + 3/4 (sigma_h - sigma_r)^2``, so around a fibre circle
  (``sigma_x = sigma_a + sigma_b cos(theta)``) it peaks at ``theta = 0`` or ``180 deg`` with
  ``(|sigma_a - c| + |sigma_b|)^2 + 3/4 (sigma_h - sigma_r)^2``.

The functions are plain Python on floats, registered with numba
(``numba.extending.register_jitable``): callable from Python as they are and from compiled
kernels, one definition for both.
"""

from __future__ import annotations

import math
from typing import TypeVar

import numpy as np
from numba.extending import register_jitable
from numpy.typing import NDArray

#: A stress [Pa]: a number, or an array of them (elementwise).
Stress = TypeVar("Stress", float, NDArray[np.float64])

#: API RP 16Q (1993), Table 3.2, maximum recommended von Mises stress as a fraction of the
#: yield stress, by riser operating mode (``riser.operating_mode``).
ALLOWABLE_FRACTION: dict[str, float] = {
    "drilling": 0.4,
    "non_drilling": 0.67,
    "disconnected": 0.67,
}


@register_jitable
def steel_area(outer_diameter: float, inner_diameter: float) -> float:
    """Wall area ``pi/4 (D_o^2 - D_i^2)`` [m2]."""
    return math.pi / 4.0 * (outer_diameter * outer_diameter - inner_diameter * inner_diameter)


@register_jitable
def second_moment(outer_diameter: float, inner_diameter: float) -> float:
    """Second moment of area of the wall ``pi/64 (D_o^4 - D_i^4)`` [m4]."""
    return math.pi / 64.0 * (outer_diameter**4 - inner_diameter**4)


@register_jitable
def wall_tension_from_effective(
    effective_tension: float,
    internal_pressure: float,
    external_pressure: float,
    inner_diameter: float,
    outer_diameter: float,
) -> float:
    """Wall tension [N]: ``N = T_e + p_i A_i - p_e A_e``."""
    area_in = math.pi / 4.0 * inner_diameter * inner_diameter
    area_out = math.pi / 4.0 * outer_diameter * outer_diameter
    return effective_tension + internal_pressure * area_in - external_pressure * area_out


@register_jitable
def fibre_stress(
    wall_tension: float,
    moment: float,
    theta: float,
    area: float,
    inertia: float,
    outer_diameter: float,
) -> float:
    """Axial stress [Pa] at the outer fibre at angle ``theta`` [rad]:
    ``N / A_s + M cos(theta) (D_o / 2) / I`` (signed moment)."""
    return wall_tension / area + moment * math.cos(theta) * 0.5 * outer_diameter / inertia


@register_jitable
def lame_stresses(
    internal_pressure: float,
    external_pressure: float,
    inner_diameter: float,
    outer_diameter: float,
    radius: float,
) -> tuple[float, float]:
    """(hoop, radial) stress [Pa] of a thick-walled tube at ``radius`` [m] (Lame)."""
    a2 = 0.25 * inner_diameter * inner_diameter
    b2 = 0.25 * outer_diameter * outer_diameter
    span = b2 - a2
    mean = (internal_pressure * a2 - external_pressure * b2) / span
    varying = (internal_pressure - external_pressure) * a2 * b2 / (span * radius * radius)
    return mean + varying, mean - varying


@register_jitable
def von_mises(axial: float, hoop: float, radial: float) -> float:
    """von Mises equivalent stress [Pa] of three principal stresses."""
    return math.sqrt(0.5 * ((axial - hoop) ** 2 + (hoop - radial) ** 2 + (radial - axial) ** 2))


@register_jitable
def fibre_von_mises_squared(axial: Stress, bending: Stress, hoop: Stress, radial: Stress) -> Stress:
    """Square [Pa^2] of the largest von Mises stress around one fibre circle (scalars in the
    compiled loops, or arrays of the same shape elementwise).

    ``axial`` [Pa] the wall tension over the steel area, ``bending`` [Pa] the bending stress
    amplitude at the fibre's radius (``M r / I``, either sign), ``hoop`` and ``radial`` [Pa]
    the Lame stresses at that radius: ``(|axial - c| + |bending|)^2 + 3/4 (hoop - radial)^2``
    with ``c = (hoop + radial) / 2`` (the maximum over ``theta`` of the von Mises square of
    ``axial + bending cos(theta)``, reached at ``theta = 0`` or ``180 deg``).
    """
    excess = abs(axial - 0.5 * (hoop + radial)) + abs(bending)
    spread = hoop - radial
    return excess * excess + 0.75 * spread * spread


@register_jitable
def riser_section_stress(
    effective_tension: float,
    moment: float,
    z: float,
    internal_fluid_density: float,
    water_density: float,
    gravity: float,
    outer_diameter: float,
    inner_diameter: float,
    n_points: int,
    yield_stress: float,
    allowable_fraction: float,
) -> tuple[float, float]:
    """(largest von Mises stress [Pa], utilisation [-]) of one riser location.

    effective_tension [N]; moment [N m], signed, in the wave plane; z [m] the location's
    elevation (negative below the mean free surface: hydrostatic pressures
    ``rho g max(-z, 0)`` inside, internal fluid open to the surface, and outside);
    internal_fluid_density, water_density [kg/m3]; gravity [m/s2]; outer_diameter,
    inner_diameter [m]; n_points (>= 2) angles ``theta_k = 2 pi k / n_points``;
    yield_stress [Pa]; allowable_fraction [-] (``ALLOWABLE_FRACTION[operating_mode]``).
    The utilisation is ``stress / (allowable_fraction yield_stress)``: > 1 exceeds the
    API RP 16Q allowable.
    """
    depth = max(-z, 0.0)
    p_in = internal_fluid_density * gravity * depth
    p_out = water_density * gravity * depth
    wall = wall_tension_from_effective(
        effective_tension, p_in, p_out, inner_diameter, outer_diameter
    )
    axial = wall / steel_area(outer_diameter, inner_diameter)
    inertia = second_moment(outer_diameter, inner_diameter)
    hoop_out, radial_out = lame_stresses(
        p_in, p_out, inner_diameter, outer_diameter, 0.5 * outer_diameter
    )
    hoop_in, radial_in = lame_stresses(
        p_in, p_out, inner_diameter, outer_diameter, 0.5 * inner_diameter
    )
    bend_out = moment * 0.5 * outer_diameter / inertia
    bend_in = moment * 0.5 * inner_diameter / inertia
    worst = 0.0
    for k in range(n_points):
        c = math.cos(2.0 * math.pi * k / n_points)
        worst = max(
            worst,
            von_mises(axial + bend_out * c, hoop_out, radial_out),
            von_mises(axial + bend_in * c, hoop_in, radial_in),
        )
    return worst, worst / (allowable_fraction * yield_stress)
