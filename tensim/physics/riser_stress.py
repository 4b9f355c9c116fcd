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

The functions are plain Python on floats, so numba compiles the same code for the solver.
"""

from __future__ import annotations

import math


def steel_area(outer_diameter: float, inner_diameter: float) -> float:
    """Wall area ``pi/4 (D_o^2 - D_i^2)`` [m2]."""
    return math.pi / 4.0 * (outer_diameter * outer_diameter - inner_diameter * inner_diameter)


def second_moment(outer_diameter: float, inner_diameter: float) -> float:
    """Second moment of area of the wall ``pi/64 (D_o^4 - D_i^4)`` [m4]."""
    return math.pi / 64.0 * (outer_diameter**4 - inner_diameter**4)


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


def von_mises(axial: float, hoop: float, radial: float) -> float:
    """von Mises equivalent stress [Pa] of three principal stresses."""
    return math.sqrt(0.5 * ((axial - hoop) ** 2 + (hoop - radial) ** 2 + (radial - axial) ** 2))
