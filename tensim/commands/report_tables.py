"""Comparison tables of ``tensim report``: the paper's numbers beside tensim's, pass/fail.

Paper values and tolerances come from ``tensim/data/paper_reference.yaml`` (one copy, also
read by the tests). See ``docs/fatigue.md#report``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from tensim.io.paper_reference import paper_reference, paper_tension
from tensim.result import Result

MN = 1e6
MODELS = ("hysteretic", "nonlinear")
FS = 40950.66  # [N] static friction of one Table 1 cylinder, kp |Ppr| (docs/theory.md#tensioner)
HEADER = "| target | paper | tensim | error | tolerance | result |\n|---|---|---|---|---|---|"


@dataclass
class Row:
    """One line of a comparison table; ``passed`` None: reported, not a target."""

    target: str
    paper: str
    tensim: str
    error: str
    tolerance: str
    passed: bool | None

    def markdown(self) -> str:
        verdict = "reported" if self.passed is None else ("pass" if self.passed else "**FAIL**")
        cells = (self.target, self.paper, self.tensim, self.error, self.tolerance, verdict)
        return "| " + " | ".join(cells) + " |"


def table(rows: list[Row]) -> list[str]:
    """Markdown lines of a comparison table."""
    return [HEADER, *(row.markdown() for row in rows), ""]


def rel_row(
    target: str,
    value: float,
    reference: float,
    tol: float | None,
    scale: float = MN,
    unit: str = "MN",
    digits: int = 4,
) -> Row:
    """A row comparing ``value`` with ``reference``; pass when within ``tol`` (relative)."""
    error = (value - reference) / abs(reference)
    return Row(
        target,
        f"{reference / scale:.{digits}f} {unit}",
        f"{value / scale:.{digits}f} {unit}",
        f"{error:+.2%}",
        "-" if tol is None else f"{tol:.2%}",
        None if tol is None else bool(abs(error) < tol),
    )


def cyclic_rows(results: Mapping[str, Result]) -> list[Row]:
    """Single cylinder (paper Sec. 3.2): tensions, loss ratios, energy per cycle."""
    ref = paper_reference()["single_cylinder"]
    exact, tol = ref["exact"], ref["tolerance"]
    rows = []
    for model in MODELS:
        low, high = exact[f"{model}_tension"]
        s = results[model].summary
        rows.append(
            rel_row(
                f"{model} tension min", s["tension_min"], low, tol["tension_relative"], digits=6
            )
        )
        rows.append(
            rel_row(
                f"{model} tension max", s["tension_max"], high, tol["tension_relative"], digits=6
            )
        )
    p_low, p_high = ref["nonlinear_tension"]
    s = results["nonlinear"].summary
    rows.append(
        rel_row("nonlinear tension min vs the paper's Fig. 5", s["tension_min"], p_low, 0.01)
    )
    rows.append(
        rel_row("nonlinear tension max vs the paper's Fig. 5", s["tension_max"], p_high, 0.01)
    )
    hyst = results["hysteretic"].summary
    keys = {
        "total": "friction",
        "viscous": "viscous",
        "stribeck": "stribeck",
        "pressure": "pressure",
    }
    for part, key in keys.items():
        value = 100 * hyst[f"{key}_loss_ratio_max"]
        e, p = exact["loss_ratio_percent"][part], ref["loss_ratio_percent"][part]
        ok = abs(value - e) < tol["ratio_exact_pp"] and abs(value - p) < tol["ratio_paper_pp"]
        rows.append(
            Row(
                f"max {part} loss ratio",
                f"{p:.1f} % (exact {e:.3f} %)",
                f"{value:.3f} %",
                f"{value - e:+.3f} / {value - p:+.3f} pp",
                f"{tol['ratio_exact_pp']} pp exact, {tol['ratio_paper_pp']} pp paper",
                ok,
            )
        )
    rows.append(
        rel_row(
            "energy per cycle",
            hyst["energy_per_cycle"],
            exact["energy_per_cycle"],
            tol["energy_relative"],
            scale=1e6,
            unit="MJ",
        )
    )
    return rows


def _tension(summary: Mapping[str, Any]) -> np.ndarray:
    return np.array([summary["tension_min"], summary["tension_max"], summary["tension_range"]])


def seed_stats(runs: Mapping[tuple[str, str, int], Result], model: str) -> tuple[np.ndarray, ...]:
    """Seed mean, spread (max - min) and per-seed rows of the irregular tension."""
    rows = np.array(
        [_tension(r.summary) for (c, m, _), r in runs.items() if c == "irregular" and m == model]
    )
    return rows.mean(axis=0), np.ptp(rows, axis=0), rows


def tension_rows(runs: Mapping[tuple[str, str, int], Result]) -> list[Row]:
    """Coupled tension targets of every (case, model) the paper quotes."""
    coupled = paper_reference()["coupled"]
    rows = []
    for (case, model), (p_min, p_max) in paper_tension().items():
        tol = coupled[case]["tolerance"]
        if case == "irregular":
            values, label = seed_stats(runs, model)[0], f"{case}, {model}: seed-mean"
        elif (case, model, 0) in runs:
            values, label = _tension(runs[(case, model, 0)].summary), f"{case}, {model}:"
        else:
            continue
        extremes = tol.get("extremes")
        rows += [
            rel_row(f"{label} tension min", values[0], p_min, extremes),
            rel_row(f"{label} tension max", values[1], p_max, extremes),
            rel_row(f"{label} tension range", values[2], p_max - p_min, tol["range"]),
        ]
    return rows


def finding_rows(runs: Mapping[tuple[str, str, int], Result]) -> list[Row]:
    """The paper's findings: range ratio, regular 2 moves more, stick-onset drop 4 Fs n."""
    band = paper_reference()["coupled"]["hysteretic_to_nonlinear_range"]
    paper = paper_tension()
    rows = []
    for case in ("regular1", "irregular"):
        if case == "regular1":
            ranges = [runs[(case, m, 0)].summary["tension_range"] for m in MODELS]
        else:
            ranges = [seed_stats(runs, m)[0][2] for m in MODELS]
        ratio = ranges[0] / ranges[1]
        p_h, p_n = paper[(case, "hysteretic")], paper[(case, "nonlinear")]
        rows.append(
            Row(
                f"{case}: hysteretic / nonlinear tension range",
                f"{(p_h[1] - p_h[0]) / (p_n[1] - p_n[0]):.3f}",
                f"{ratio:.3f}",
                "-",
                f"{band[0]}-{band[1]}",
                band[0] <= ratio <= band[1],
            )
        )
    r1, r2 = (
        runs[("regular1", "hysteretic", 0)].summary,
        runs[("regular2", "hysteretic", 0)].summary,
    )
    rd = [s["relative_displacement_max"] - s["relative_displacement_min"] for s in (r1, r2)]
    rows.append(
        Row(
            "regular 2 moves more than regular 1 (relative displacement range)",
            "8.5 m vs 2.4 m",
            f"{rd[1]:.3f} m vs {rd[0]:.3f} m",
            "-",
            "larger",
            rd[1] > rd[0] and r2["stroke_range"] > r1["stroke_range"],
        )
    )
    events = np.asarray(runs[("regular1", "hysteretic", 0)].metadata.get("stick_events", []))
    if events.size:
        n_cyl = 3
        drop = np.abs(events[:, 1] - events[:, 3]) / (4 * FS * n_cyl)
        rows.append(
            Row(
                f"regular 1: stick onset to breakaway / (4 Fs n), {len(events)} events",
                "1",
                f"{drop.min():.4f}-{drop.max():.4f}",
                f"{np.max(np.abs(drop - 1)):.2%}",
                "2 %",
                bool(np.all(np.abs(drop - 1) < 0.02)),
            )
        )
    return rows


def displacement_rows(runs: Mapping[tuple[str, str, int], Result]) -> list[Row]:
    """Relative displacement beside the paper's (reported, not a target)."""
    coupled = paper_reference()["coupled"]
    rows = []
    for case in ("regular1", "regular2", "irregular"):
        lo, hi = coupled[case]["relative_displacement"]
        for model in MODELS:
            found = [r.summary for (c, m, _), r in runs.items() if c == case and m == model]
            if not found:
                continue
            rd_min = float(np.mean([s["relative_displacement_min"] for s in found]))
            rd_max = float(np.mean([s["relative_displacement_max"] for s in found]))
            rows.append(
                Row(
                    f"{case}, {model}: relative displacement"
                    + (" (seed mean)" if case == "irregular" else ""),
                    f"{lo}-{hi} m" if model == "hysteretic" else "-",
                    f"{rd_min:.3f}-{rd_max:.3f} m ({rd_max - rd_min:.3f} m)",
                    "-",
                    "-",
                    None,
                )
            )
    return rows


def seed_table(runs: Mapping[tuple[str, str, int], Result]) -> list[str]:
    """Per-seed irregular tension with the mean and the spread."""
    lines = ["| model | seed | tension min (MN) | max (MN) | range (MN) |", "|---|---|---|---|---|"]
    for model in MODELS:
        mean, spread, per_seed = seed_stats(runs, model)
        seeds = [s for (c, m, s) in runs if c == "irregular" and m == model]
        for seed, row in zip(seeds, per_seed, strict=True):
            lines.append(f"| {model} | {seed} | " + " | ".join(f"{v / MN:.4f}" for v in row) + " |")
        lines.append(f"| {model} | **mean** | " + " | ".join(f"{v / MN:.4f}" for v in mean) + " |")
        lines.append(
            f"| {model} | spread (max-min) | " + " | ".join(f"{v / MN:.4f}" for v in spread) + " |"
        )
    return [*lines, ""]


def convergence_rows(results: Mapping[str, Result]) -> list[Row]:
    """Halving dt and doubling the riser elements: changes < 0.5 % (docs/theory.md)."""
    quantities = {
        "tension range": lambda s: s["tension_range"],
        "riser top-angle range": lambda s: s["riser_top_angle_range"],
        "max bending moment": lambda s: s["riser_bending_moment_max"],
        "bottom-tension range": lambda s: (
            s["riser_bottom_tension_max"] - s["riser_bottom_tension_min"]
        ),
    }
    rows = []
    for name, reference in (("half_dt", "base"), ("double_elements", "base")):
        for label, get in quantities.items():
            ref, value = get(results[reference].summary), get(results[name].summary)
            change = value / ref - 1
            rows.append(
                Row(
                    f"{name} vs {reference}: {label}",
                    "-",
                    f"{ref:.6g} -> {value:.6g}",
                    f"{change:+.3%}",
                    "0.5 %",
                    abs(change) < 0.005,
                )
            )
    return rows
