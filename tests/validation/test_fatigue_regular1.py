"""Regular waves 1 fatigue with the solver's per-step series (docs/fatigue.md#report).

Location 10 m below the tension ring (elevation 1490 m) and the wellhead, curve D in
seawater with cathodic protection, SCF 1 (cases/hysy981_base.yaml), both tensioner models,
the shipped 1000 s runs (statistics 800-1000 s). Independent references (not from the
fatigue code): the axial-only closed form with tensim's own every-step riser top tension
range, one cycle per 10 s wave, ``n / (10^15.606 S^-5)``; and the paper-range ratio 28.4.

Tolerances, stated before the numbers existed: the damage at 1490 m is at least 0.7x the
axial closed form (the wall-tension range at 1490 m is within a few % of the top element's,
and bending, small below a pinned upper flex joint, only adds) and at most 10x (bending
and the stick-slip wiggles' small cycles add, not an order of magnitude); the hysteretic /
nonlinear damage ratio lies between 5 and 45 (28.4 axial with the paper's ranges, 32 with
tensim's; bending, common to both models, pulls it down).
"""

from __future__ import annotations

import math

import pytest
from coupled_runs import paper_run

from tensim.physics.riser_stress import steel_area

MODELS = ("hysteretic", "nonlinear")
AREA = steel_area(0.5334, 0.508)


def _axial_closed_form(summary) -> float:
    stress_range = (summary["riser_top_tension_max"] - summary["riser_top_tension_min"]) / AREA
    return 360.0 / (10**15.606 * (stress_range / 1e6) ** -5)  # 360 cycles per hour, m = 5


def test_regular1_fatigue_both_models(record_property):
    damage = {}
    for model in MODELS:
        result = paper_run("regular1", model)
        assert result.series, "the coupled Result has no per-step series yet"
        s = result.summary
        damage[model] = s["fatigue_damage_per_hour_riser_top"]
        closed = _axial_closed_form(s)
        print(
            f"{model}: {damage[model]:.3e} /h at 1490 m (axial closed form {closed:.3e}), "
            f"life {s['fatigue_life_years_riser_top']:.3g} years, wellhead "
            f"{s['fatigue_damage_per_hour_wellhead']:.3e} /h"
        )
        record_property(f"regular1_{model}_damage_per_hour", damage[model])
        assert 0.7 * closed <= damage[model] <= 10.0 * closed
        assert s["fatigue_life_years_riser_top"] == pytest.approx(
            1.0 / (damage[model] * 8766.0), rel=1e-12
        )
        assert math.isfinite(s["tension_mpm"])
    ratio = damage["hysteretic"] / damage["nonlinear"]
    record_property("regular1_damage_ratio", ratio)
    assert 5.0 <= ratio <= 45.0
