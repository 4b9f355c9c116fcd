"""Waves of a case: the :class:`~tensim.physics.waves.WaveField` of a ``waves`` section.

Also the checks of a ``waves`` section that need the dispersion relation (the breaking limit
in the case's water depth) and :func:`wave_metadata`, the description of the sea state that a
run stores with its result so post-processing never re-reads the case
(docs/theory.md#waves).
"""

from __future__ import annotations

import math
from typing import Any

from tensim.case.waves_schema import REGULAR_KINDS, WavesSection
from tensim.physics.spectra import WaveSpectrum, spectrum_from_parameters
from tensim.physics.waves import (
    BREAKING_STEEPNESS,
    RAMP_IRREGULAR,
    RAMP_PERIODS_REGULAR,
    SEAWATER_DENSITY,
    STANDARD_GRAVITY,
    WaveField,
    breaking_limit,
    calm_components,
    irregular_components,
    regular_components,
    wavelength,
)

#: Keys of :func:`wave_metadata` per family (all SI: m, s, Hz, deg).
_REGULAR_METADATA = ("amplitude", "period", "heading_deg", "phase_deg")
_IRREGULAR_METADATA = ("hs", "tp", "tz", "t1", "gamma", "f_min", "f_max", "heading_deg", "seed")


def default_ramp(waves: WavesSection | None) -> float:
    """Default ramp [s]: 10 periods (regular), 100 s (irregular), 0 (calm)."""
    if waves is None or waves.kind == "none":
        return 0.0
    if waves.kind in ("airy", "stokes2"):
        assert waves.period is not None
        return RAMP_PERIODS_REGULAR * waves.period
    return RAMP_IRREGULAR


def spectrum_of(waves: WavesSection) -> WaveSpectrum:
    """The :class:`WaveSpectrum` of an irregular (``pm`` or ``jonswap``) waves section."""
    return spectrum_from_parameters(wave_metadata(waves))


def build_wave_field(
    waves: WavesSection | None,
    water_depth: float,
    gravity: float,
    duration: float,
    ramp: float | None,
    water_density: float = SEAWATER_DENSITY,
) -> WaveField:
    """The :class:`WaveField` of a case's ``waves`` section [SI].

    waves None or kind ``none``: calm water. ramp None: :func:`default_ramp`. duration [s]
    sets the synthesis grid of irregular seas (repeat period longer than the duration).
    """
    ramp_duration = default_ramp(waves) if ramp is None else float(ramp)
    if waves is None or waves.kind == "none":
        return WaveField(
            calm_components(water_depth),
            ramp_duration,
            gravity=gravity,
            water_density=water_density,
        )
    heading = math.radians(waves.heading_deg)
    if waves.kind in ("airy", "stokes2"):
        if waves.amplitude is None or waves.period is None:
            raise ValueError("a regular wave needs amplitude and period")
        components = regular_components(
            waves.amplitude,
            waves.period,
            heading,
            math.radians(waves.phase_deg),
            water_depth,
            gravity,
        )
        return WaveField(
            components,
            ramp_duration,
            second_order=waves.kind == "stokes2",
            gravity=gravity,
            water_density=water_density,
        )
    components = irregular_components(
        spectrum_of(waves),
        heading,
        water_depth,
        duration,
        waves.seed,
        waves.random_amplitudes,
        gravity,
    )
    return WaveField(
        components, ramp_duration, stretching=True, gravity=gravity, water_density=water_density
    )


def steepness_problem(waves: WavesSection, water_depth: float, gravity: float) -> str | None:
    """Why a regular wave is steeper than Miche's breaking limit, or None if it is not.

    ``H/L <= 0.142 tanh(kh)`` with H = 2 a and L the finite-depth wavelength (0.142 in deep
    water).
    """
    if waves.kind not in REGULAR_KINDS or waves.amplitude is None or waves.period is None:
        return None
    length = wavelength(waves.period, water_depth, gravity)
    steepness = 2.0 * waves.amplitude / length
    limit = breaking_limit(waves.period, water_depth, gravity)
    if steepness <= limit:
        return None
    where = "deep water" if math.isinf(water_depth) else f"depth {water_depth:g} m"
    rule = f"{BREAKING_STEEPNESS}" + ("" if math.isinf(water_depth) else " tanh(kh)")
    return (
        f"regular wave too steep: H/L = {steepness:.4f} (H = 2 amplitude = "
        f"{2 * waves.amplitude:g} m, L = {length:.2f} m, {where}) exceeds the breaking limit "
        f"H/L <= {rule} = {limit:.4f}"
    )


def wave_problems(waves: WavesSection | None, water_depth: float, gravity: float) -> str | None:
    """The breaking check of a case's waves: first in deep water (where L is largest, so it
    is a necessary condition, with standard gravity), then in the case's depth."""
    if waves is None:
        return None
    return steepness_problem(waves, math.inf, STANDARD_GRAVITY) or steepness_problem(
        waves, water_depth, gravity
    )


def wave_metadata(waves: WavesSection | None) -> dict[str, Any]:
    """The sea state as plain numbers, stored in a result's metadata under ``"waves"``.

    ``{"kind": ...}`` plus, for regular waves, ``amplitude`` [m], ``period`` [s],
    ``heading_deg``, ``phase_deg``; for irregular seas ``hs`` [m], ``tp`` / ``tz`` / ``t1``
    [s] (the one given, the others None), ``gamma``, ``f_min``, ``f_max`` [Hz],
    ``heading_deg``, ``seed``. Calm water or no waves: ``{"kind": "none"}``.
    """
    if waves is None or waves.kind == "none":
        return {"kind": "none"}
    keys = _REGULAR_METADATA if waves.kind in REGULAR_KINDS else _IRREGULAR_METADATA
    return {"kind": waves.kind, **{key: getattr(waves, key) for key in keys}}
