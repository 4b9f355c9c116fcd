"""Tensioner built from its case section, at its operating point (docs/theory.md#operating-point).

- ``mode: stroke`` keeps Table 1's pressures and solves the static stroke s0 with
  ``n_cylinders F_hyd(s0) = nominal_tension`` (3 cylinders, 6.17 MN: s0 = -2.981 m);
- ``mode: pressure`` keeps mid-stroke (s0 = 0) and scales PA0 so that
  ``n_cylinders (PA0 Ar - PB0 Ap) = nominal_tension`` (3 cylinders: 10.165 MPa);
- ``mode: initial_stroke`` takes s0 as given.

The operating point is that of the intact tensioner, also when ``n_failed > 0``. No gas
chamber may exceed ``tensioner.max_working_pressure`` over the stroke range ``+-stroke_limit``
(the HP gas peaks at ``+stroke_limit``, the LP gas at ``-stroke_limit``; the operating point
lies inside): checked before the static stroke is solved, so an over-rated pressure is named
as such (``docs/reliability.md#consistency-rules``).
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from tensim.case.tensioner_schema import TensionerSection
from tensim.errors import CaseError
from tensim.physics.tensioner import Tensioner, cylinder_areas

LOG = logging.getLogger(__name__)


def tensioner_from_section(section: TensionerSection, source: str = "case") -> Tensioner:
    """The :class:`Tensioner` of a validated section, at its operating point."""
    ap, ar = cylinder_areas(section.cylinder.piston_diameter, section.cylinder.rod_diameter)
    friction = section.friction
    tensioner = Tensioner(
        piston_area=ap,
        rod_annulus_area=ar,
        hp_volume=section.hp_gas.volume,
        hp_pressure=section.hp_gas.pressure,
        lp_volume=section.lp_gas.volume,
        lp_pressure=section.lp_gas.pressure,
        gas_exponent=section.gas_exponent,
        pressure_drop=friction.pressure_drop,
        coulomb_ratio=friction.coulomb_ratio,
        stribeck_velocity=friction.stribeck_velocity,
        viscous_coefficient=friction.viscous_coefficient,
        viscous_exponent=friction.viscous_exponent,
        stroke_limit=section.cylinder.stroke_limit,
        end_stop_stiffness=section.end_stop.stiffness,
        end_stop_damping=section.end_stop.damping,
        end_stop_travel=section.end_stop.travel,
        model=section.model,
        stribeck=friction.stribeck,
        viscous=friction.viscous,
        pressure=friction.pressure,
        n_cylinders=section.n_cylinders,
        n_failed=section.n_failed,
    )
    _check_gas_volumes(tensioner, source)
    tensioner = _at_operating_point(tensioner, section, source)
    LOG.info(
        "tensioner: %d cylinders (%d failed), s0 = %.4f m, PA0 = %.4f MPa, static tension %.4f MN",
        tensioner.n_cylinders,
        tensioner.n_failed,
        tensioner.operating_stroke,
        tensioner.hp_pressure / 1e6,
        tensioner.n_cylinders * float(tensioner.gas_force(tensioner.operating_stroke)) / 1e6,
    )
    return tensioner


def _check_gas_volumes(tensioner: Tensioner, source: str) -> None:
    """Both gas volumes must stay positive over the whole travel (limit + end-stop travel)."""
    travel = tensioner.travel_limit
    hp_margin, _ = tensioner.gas_margins(travel)
    _, lp_margin = tensioner.gas_margins(-travel)
    if hp_margin <= 0.0:
        s_zero = tensioner.hp_volume / tensioner.rod_annulus_area
        raise CaseError(
            f"{source}: tensioner.hp_gas.volume: the HP gas volume reaches zero at stroke "
            f"{s_zero:.3f} m, inside the travel +-{travel:.3f} m "
            f"(got {tensioner.hp_volume} m3; need > {tensioner.rod_annulus_area * travel:.4f} m3)"
        )
    if lp_margin <= 0.0:
        s_zero = -tensioner.lp_volume / tensioner.piston_area
        raise CaseError(
            f"{source}: tensioner.lp_gas.volume: the LP gas volume reaches zero at stroke "
            f"{s_zero:.3f} m, inside the travel +-{travel:.3f} m "
            f"(got {tensioner.lp_volume} m3; need > {tensioner.piston_area * travel:.4f} m3)"
        )


def _at_operating_point(tensioner: Tensioner, section: TensionerSection, source: str) -> Tensioner:
    mode = section.operating_point.mode
    n = tensioner.n_cylinders
    limit = tensioner.stroke_limit
    if mode == "initial_stroke":
        s0 = section.operating_point.initial_stroke
        assert s0 is not None  # guaranteed by the schema
        _check_pressure_rating(tensioner, section, source)
        return tensioner.with_operating_stroke(s0)
    target = section.nominal_tension
    assert target is not None  # guaranteed by the schema
    if mode == "pressure":
        pa0 = (target / n + tensioner.lp_pressure * tensioner.piston_area) / (
            tensioner.rod_annulus_area
        )
        scaled = replace(tensioner, hp_pressure=pa0, operating_stroke=0.0)
        _check_pressure_rating(scaled, section, source)
        return scaled
    _check_pressure_rating(tensioner, section, source)
    low = n * float(tensioner.gas_force(-limit))
    high = n * float(tensioner.gas_force(limit))
    if not low < target < high:
        raise CaseError(
            f"{source}: tensioner.nominal_tension: unreachable inside the stroke limits "
            f"+-{limit} m: {n} cylinders give {low / 1e6:.4f} to {high / 1e6:.4f} MN "
            f"(got {target / 1e6:.4f} MN)"
        )
    return tensioner.with_operating_stroke(_static_stroke(tensioner, target / n, limit))


def _check_pressure_rating(tensioner: Tensioner, section: TensionerSection, source: str) -> None:
    """Refuse gas pressures above ``max_working_pressure`` anywhere in ``+-stroke_limit``."""
    rating = section.max_working_pressure
    limit = tensioner.stroke_limit
    hp_peak = float(tensioner.hp_pressure_at(limit))
    lp_peak = float(tensioner.lp_pressure_at(-limit))
    rated = f"above tensioner.max_working_pressure {rating / 1e6:.2f} MPa"
    if hp_peak > rating:
        mid = tensioner.hp_pressure / 1e6
        if section.operating_point.mode == "pressure":
            assert section.nominal_tension is not None
            raise CaseError(
                f"{source}: tensioner.nominal_tension: {section.nominal_tension / 1e6:.4f} MN on "
                f"{tensioner.n_cylinders} cylinder(s) needs the HP gas pressure at {mid:.2f} MPa "
                f"at mid-stroke (mode 'pressure' scales tensioner.hp_gas.pressure) and "
                f"{hp_peak / 1e6:.2f} MPa at stroke +{limit} m, {rated}"
            )
        raise CaseError(
            f"{source}: tensioner.hp_gas.pressure: the HP gas pressure reaches "
            f"{hp_peak / 1e6:.2f} MPa at stroke +{limit} m ({mid:.2f} MPa at mid-stroke), "
            f"{rated}"
        )
    if lp_peak > rating:
        raise CaseError(
            f"{source}: tensioner.lp_gas.pressure: the LP gas pressure reaches "
            f"{lp_peak / 1e6:.2f} MPa at stroke -{limit} m "
            f"({tensioner.lp_pressure / 1e6:.2f} MPa at mid-stroke), {rated}"
        )


def _static_stroke(tensioner: Tensioner, force: float, limit: float) -> float:
    """Stroke [m] with ``F_gas(s) = force`` inside ``(-limit, limit)``.

    The gas force rises monotonically with the stroke (its stiffness is positive), so
    Newton's method safeguarded by bisection on the bracket converges to machine precision
    (scipy.optimize would cost 0.5 s of import on every run).
    """
    low, high = -limit, limit
    s = 0.0
    for _ in range(100):
        residual = float(tensioner.gas_force(s)) - force
        if residual > 0.0:
            high = s
        else:
            low = s
        step = residual / float(tensioner.gas_stiffness(s))
        candidate = s - step
        if not low < candidate < high:
            candidate = 0.5 * (low + high)
        if abs(candidate - s) <= 1e-13 * max(1.0, abs(s)):
            return float(np.float64(candidate))
        s = candidate
    return s
