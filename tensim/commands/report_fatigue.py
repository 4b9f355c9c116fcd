"""Fatigue section of ``tensim report``: hysteretic against nonlinear tensioner.

Damage per hour, life and the hysteretic / nonlinear damage ratio at the riser top and at
the wellhead (curve D in seawater with cathodic protection unless the case says
otherwise), with cycle-range histograms, and the axial-only closed form with the paper's
ranges (28.4). The damage comes from the solver's per-step series (``Result.series``);
a result without it is evaluated on its output samples instead and labelled provisional
(sampling at ``output.dt`` under-reads the ranges). See ``docs/fatigue.md#report``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from tensim.case.schema import Case
from tensim.commands.report_figures import cycle_histograms
from tensim.commands.report_tables import MODELS, Row, table
from tensim.io.paper_reference import paper_reference
from tensim.physics.riser import element_lengths
from tensim.physics.riser_stress import steel_area
from tensim.post.fatigue import (
    HOUR,
    FatigueParameters,
    fatigue_summary,
    life_years,
)
from tensim.post.sn_curve import miner_damage
from tensim.result import Result
from tensim.solver.postprocess import fatigue_parameters

MPA = 1e6


def sampled_series(result: Result, case: Case, params: FatigueParameters) -> Result:
    """A copy of ``result`` whose ``series`` is built from the output samples (provisional):
    effective tension interpolated between element mid-points, moment between nodes, along
    the unstretched arc length; ``probe_z`` the location's rest depth."""
    riser = case.riser
    assert riser is not None
    arc = np.concatenate(
        [[0.0], np.cumsum(element_lengths(riser.length, riser.n_elements, riser.grading))]
    )
    mid = 0.5 * (arc[1:] + arc[:-1])
    keep = result.time >= float(result.summary.get("transient", 0.0)) - 1e-9
    tension = result["riser_effective_tension"][keep]
    moment = result["riser_bending_moment"][keep]
    elevations = [loc.elevation for loc in params.locations]
    probe_t = np.column_stack([[np.interp(e, mid, row) for row in tension] for e in elevations])
    probe_m = np.column_stack([[np.interp(e, arc, row) for row in moment] for e in elevations])
    base = -case.environment.water_depth + riser.wellhead_height
    series = {
        "time": result.time[keep],
        "tension": result["tension"][keep],
        "stroke": result["stroke"][keep],
        "probe_effective_tension": probe_t,
        "probe_bending_moment": probe_m,
    }
    static = {"probe_z": base + np.array(elevations), "probe_elevation": np.array(elevations)}
    return Result(result.name, result.time, {}, dict(result.summary), {}, static, series)


def closed_form_rows(
    summaries: Mapping[str, Mapping[str, Any]], params: FatigueParameters
) -> list[Row]:
    """Axial only, one cycle per 10 s wave, SCF 1: the paper's ranges and tensim's."""
    ref = paper_reference()["fatigue_closed_form"]
    area = steel_area(params.outer_diameter, params.inner_diameter)
    cycles = 0.1 * HOUR

    def per_hour(tension_range: float) -> float:
        return cycles * miner_damage(
            np.array([tension_range / area]), np.array([1.0]), params.curve
        )

    rows, damage = [], {}
    for model in MODELS:
        paper_range = ref["tension_range"][model]
        damage[model] = per_hour(paper_range)
        ours = per_hour(float(summaries[model]["tension_range"]))
        rows.append(
            Row(
                f"{model}: axial closed form, damage per hour (stress range)",
                f"{damage[model]:.2e} ({paper_range / area / MPA:.1f} MPa)",
                f"{ours:.2e} ({float(summaries[model]['tension_range']) / area / MPA:.1f} MPa)",
                "-",
                "-",
                None,
            )
        )
    ratio = damage["hysteretic"] / damage["nonlinear"]
    ours = float(summaries["hysteretic"]["tension_range"]) / float(
        summaries["nonlinear"]["tension_range"]
    )
    rows.append(
        Row(
            "axial closed form: hysteretic / nonlinear damage",
            f"{ref['damage_ratio']}",
            f"{ratio:.2f} (tensim's ranges: {ours**5:.1f})",
            f"{ratio / ref['damage_ratio'] - 1:+.2%}",
            "0.5 %",
            abs(ratio / ref["damage_ratio"] - 1) < 0.005,
        )
    )
    return rows


def fatigue_section(
    results: Mapping[str, Result], case: Case, out: Path, label: str
) -> tuple[list[str], list[str]]:
    """Markdown lines and figure files of the fatigue comparison of ``results[model]``."""
    params = fatigue_parameters(case)
    if params is None:
        return ["## Fatigue", "", "The case has no `fatigue` section: skipped.", ""], []
    outputs, provisional = {}, False
    for model, result in results.items():
        if "probe_effective_tension" in result.series:
            source = result
        else:
            source, provisional = sampled_series(result, case, params), True
        outputs[model] = (source, fatigue_summary(source, params))
    rows = []
    for loc in params.locations:
        damage = {
            m: o.summary[f"fatigue_damage_per_hour_{loc.name}"] for m, (_, o) in outputs.items()
        }
        for model in MODELS:
            rows.append(
                Row(
                    f"{loc.name} ({loc.elevation:g} m): {model} damage per hour, life",
                    "-",
                    f"{damage[model]:.2e} /h, "
                    f"{life_years(damage[model], params.design_factor):.3g} years",
                    "-",
                    "-",
                    None,
                )
            )
        ratio = damage["hysteretic"] / damage["nonlinear"] if damage["nonlinear"] > 0 else math.nan
        rows.append(
            Row(
                f"{loc.name}: hysteretic / nonlinear damage",
                "28.4 (axial closed form)",
                f"{ratio:.3g}",
                "-",
                "-",
                None,
            )
        )
    panels: dict[str, dict[str, tuple[np.ndarray, np.ndarray]]] = {"tensioner tension": {}}
    for model, (_, output) in outputs.items():
        panels["tensioner tension"][model] = (
            output.static["tension_cycle_range"],
            output.static["tension_cycles"],
        )
        for loc in params.locations:
            key = f"stress at {loc.name}"
            panels.setdefault(key, {})[model] = (
                output.static[f"stress_cycle_range_{loc.name}"],
                output.static[f"stress_cycles_{loc.name}"],
            )
    units = {k: ((1e6, "MN") if k.startswith("tensioner") else (MPA, "MPa")) for k in panels}
    figure = cycle_histograms(panels, units, out / "fatigue_cycles.png")
    where = (
        "**Provisional**: these results carry no per-step series, so the damage is counted on "
        "the output samples (`output.dt`), which under-read the ranges; the per-step series "
        "replaces them automatically once the solver records it."
        if provisional
        else "Counted on every solver step of the statistics window (`Result.series`)."
    )
    lines = [
        "## Fatigue: hysteretic against nonlinear tensioner (docs/fatigue.md)",
        "",
        f"{label}; S-N curve {params.curve.name} ({params.curve.source}), SCF {params.scf:g}, "
        f"{params.n_points} points around the wall, worst point reported, DFF "
        f"{params.design_factor:g}. {where}",
        "",
        *table(closed_form_rows({m: r.summary for m, r in results.items()}, params)),
        *table(rows),
        f"![rainflow cycle-range histograms]({figure})",
        "",
    ]
    return lines, [figure]
