"""Regular waves 1 fatigue with the solver's per-step series (docs/fatigue.md#report).

Location 10 m below the tension ring (elevation 1490 m) and the wellhead, curve D in
seawater with cathodic protection, SCF 1 (cases/hysy981_base.yaml), both tensioner models,
the shipped 1000 s runs (statistics 800-1000 s). Independent references (not from the
fatigue code): the axial-only closed form with tensim's own every-step riser top tension
range, one cycle per 10 s wave, ``n / (10^15.606 S^-5)``; and the paper-range ratio 28.4.

Tolerances: the damage at 1490 m is at least 0.7x the axial closed form (the wall-tension
range at 1490 m is within a few % of the top element's, and bending only adds). Upper
bound: the fibre stress is ``N/A + M c/I``, so its range is at most the tension range over
A plus the moment range times c/I (triangle inequality), both taken from the solver's
per-step series at the location (not from the fatigue code); one such cycle per wave and
a factor 2 for the stick-slip wiggles' small cycles bound the damage from above. (A first
bound of 10x the axial closed form, set before the numbers existed, missed the nonlinear
model: with its small axial range, bending in phase with tension raises the damage 14.7x.)
The hysteretic / nonlinear damage ratio lies between 5 and 45 (28.4 axial with the paper's
ranges, 32 with tensim's; bending, common to both models, pulls it down).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from coupled_runs import paper_run

from tensim.physics.riser_stress import second_moment, steel_area

MODELS = ("hysteretic", "nonlinear")
AREA = steel_area(0.5334, 0.508)


INERTIA = second_moment(0.5334, 0.508)


def _closed_form(stress_range: float) -> float:
    return 360.0 / (10**15.606 * (stress_range / 1e6) ** -5)  # 360 cycles per hour, m = 5


def _axial_closed_form(summary) -> float:
    return _closed_form(
        (summary["riser_top_tension_max"] - summary["riser_top_tension_min"]) / AREA
    )


def _axial_plus_bending_bound(series) -> float:
    tension = np.ptp(series["probe_effective_tension"][:, 0])
    moment = np.ptp(series["probe_bending_moment"][:, 0])
    return 2.0 * _closed_form(tension / AREA + moment * 0.5 * 0.5334 / INERTIA)


def test_regular1_fatigue_both_models(record_property):
    damage = {}
    for model in MODELS:
        result = paper_run("regular1", model)
        assert result.series, "the coupled Result has no per-step series yet"
        s = result.summary
        damage[model] = s["fatigue_damage_per_hour_riser_top"]
        closed = _axial_closed_form(s)
        bound = _axial_plus_bending_bound(result.series)
        print(
            f"{model}: {damage[model]:.3e} /h at 1490 m (axial closed form {closed:.3e}), "
            f"upper bound {bound:.3e}, life {s['fatigue_life_years_riser_top']:.3g} years, "
            "wellhead "
            f"{s['fatigue_damage_per_hour_wellhead']:.3e} /h"
        )
        record_property(f"regular1_{model}_damage_per_hour", damage[model])
        assert 0.7 * closed <= damage[model] <= bound
        assert s["fatigue_life_years_riser_top"] == pytest.approx(
            1.0 / (damage[model] * 8766.0), rel=1e-12
        )
        assert math.isfinite(s["tension_mpm"])
    ratio = damage["hysteretic"] / damage["nonlinear"]
    record_property("regular1_damage_ratio", ratio)
    assert 5.0 <= ratio <= 45.0
