"""Post-processing of a run's per-step series: fatigue and extremes (``docs/fatigue.md``).

The assembly step between the case schema and :mod:`tensim.post.fatigue` /
:mod:`tensim.post.extremes`, which take plain numbers only. :func:`postprocess` is called
by :func:`tensim.api.run_case` on every result; it does nothing until the solver fills
``Result.series`` (``docs/fatigue.md#inputs``).
"""

from __future__ import annotations

from tensim.case.fatigue_schema import FatigueSection, UserSNCurve
from tensim.case.schema import Case
from tensim.case.waves_schema import IRREGULAR_KINDS
from tensim.post.extremes import SAMPLE_MAX, extremes_summary
from tensim.post.fatigue import (
    FatigueLocation,
    FatigueParameters,
    apply_fatigue,
)
from tensim.post.sn_curve import SNCurve, dnv_curve
from tensim.result import Result


def sn_curve(section: FatigueSection) -> SNCurve:
    """The S-N curve of a fatigue section: a DNV-RP-C203 curve by name, or the user's."""
    curve = section.sn_curve
    if isinstance(curve, UserSNCurve):
        return SNCurve(
            name="user",
            m1=curve.m,
            log_a1=curve.log_a,
            m2=curve.m2,
            log_a2=curve.log_a2,
            n_switch=curve.switch_cycles,
            k=curve.k,
            source="case file (user curve)",
        )
    return dnv_curve(curve, section.environment)


def fatigue_parameters(case: Case) -> FatigueParameters | None:
    """Plain-number fatigue parameters of a case (None without a ``fatigue`` section)."""
    section, riser = case.fatigue, case.riser
    if section is None or riser is None:
        return None
    env = case.environment
    return FatigueParameters(
        curve=sn_curve(section),
        locations=tuple(FatigueLocation(loc.name, loc.elevation) for loc in section.locations),
        outer_diameter=riser.outer_diameter,
        inner_diameter=riser.inner_diameter,
        wall_thickness=0.5 * (riser.outer_diameter - riser.inner_diameter),
        internal_fluid_density=riser.internal_fluid_density,
        water_density=env.water_density,
        gravity=env.gravity,
        scf=section.scf,
        thickness_correction=section.thickness_correction,
        design_factor=section.design_factor,
        n_points=section.n_points,
    )


def postprocess(result: Result, case: Case) -> Result:
    """Add fatigue (when the case has a ``fatigue`` section and the series has probes) and
    extremes (when the series has ``tension``) to ``result``, in place. Extremes are fitted
    to the peaks in an irregular sea only; a deterministic record (regular waves, a
    prescribed stroke, no waves) reports its own extremes (``docs/fatigue.md#extremes``)."""
    series = result.series
    if not series or "time" not in series:
        return result
    params = fatigue_parameters(case)
    if params is not None and "probe_effective_tension" in series:
        apply_fatigue(result, params)
    if "tension" in series:
        extremes = case.extremes
        random_sea = case.waves is not None and case.waves.kind in IRREGULAR_KINDS
        method = extremes.method if random_sea else SAMPLE_MAX
        result.summary.update(extremes_summary(series, extremes.duration, method))
    return result
