"""Validation report: fresh runs of the paper's cases against the paper
(docs/validation.md#coupled-cases-against-the-paper).

Runs the single-cylinder prescribed-stroke case (paper Sec. 3) and the three coupled cases
(paper Sec. 4: regular waves 1 and 2, irregular with 5 seeds), both tensioner models, and
writes ``<out>/report.md`` with the tables of docs/validation.md (paper vs tensim, pass/fail per
target) and the paper's figures as PNG files beside it:

- ``cyclic_loops.png``: single-cylinder tension vs stroke, both models (paper Fig. 5);
- ``<case>_timeseries.png``: tension and relative displacement, 800-1000 s, both models
  (paper Figs 9-10, 14-15 and the irregular Figs 12-13 layout);
- ``<case>_loops.png``: tension vs relative displacement, both models (Figs 11c, 16c).

Usage: ``.venv/bin/python tools/validation_report.py [--out results/validation] [--seeds 5]``
(about 2-3 minutes: the irregular runs dominate).
"""

from __future__ import annotations

import argparse
import datetime as dt
import logging
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import tensim
from tensim.io.atomic import atomic_path, write_text_atomic
from tensim.result import Result

LOG = logging.getLogger("validation_report")
REPO = Path(__file__).resolve().parents[1]
CASES = REPO / "cases"
MN = 1e6
FS = 40950.66  # [N] static friction of one cylinder (docs/theory.md#friction)
N_CYL = 3
MODELS = ("hysteretic", "nonlinear")

# paper, read from the 800-1000 s plots): tension [N] (min, max)
PAPER_TENSION = {
    ("regular1", "hysteretic"): (5.728e6, 6.605e6),
    ("regular1", "nonlinear"): (5.948e6, 6.397e6),
    ("regular2", "hysteretic"): (5.19e6, 7.15e6),
    ("irregular", "hysteretic"): (5.635e6, 6.579e6),
    ("irregular", "nonlinear"): (5.826e6, 6.356e6),
}
PAPER_RD = {"regular1": (5.4, 7.8), "regular2": (2.0, 10.5), "irregular": (4.85, 7.3)}
CASE_TITLES = {
    "regular1": "regular waves 1 (Stokes 2, a = 5 m, T = 10 s)",
    "regular2": "regular waves 2 (Stokes 2, a = 5 m, T = 15 s)",
    "irregular": "irregular waves (PM, Hs = 5 m, Tz = 10 s)",
}
# docs/validation.md#tensioner-under-prescribed-stroke, single cylinder: exact values and the
# paper's loss ratios [%]
CYCLIC_EXACT = {
    ("nonlinear", "tension_min"): 1.908945e6,
    ("nonlinear", "tension_max"): 2.682622e6,
    ("hysteretic", "tension_min"): 1.795447e6,
    ("hysteretic", "tension_max"): 2.788087e6,
}
LOSS_RATIOS = {  # key: (tensim's exact value, paper) [%]
    "friction_loss_ratio_max": ("total", 13.666, 13.6),
    "viscous_loss_ratio_max": ("viscous", 10.495, 10.4),
    "stribeck_loss_ratio_max": ("Stribeck", 2.241, 2.1),
    "pressure_loss_ratio_max": ("pressure-dependent", 2.281, 2.2),
}
ENERGY_EXACT = 4.4765e6  # [J] per cycle, docs/theory.md#prescribed-stroke-check-values


@dataclass
class Row:
    """One line of a comparison table."""

    target: str
    paper: str
    tensim: str
    error: str
    tolerance: str
    passed: bool | None  # None: reported, not asserted

    def markdown(self) -> str:
        verdict = "reported" if self.passed is None else ("pass" if self.passed else "**FAIL**")
        cells = (self.target, self.paper, self.tensim, self.error, self.tolerance, verdict)
        return "| " + " | ".join(cells) + " |"


HEADER = "| target | paper | tensim | error | tolerance | result |\n|---|---|---|---|---|---|"


def rel_row(
    target: str,
    value: float,
    reference: float,
    tol: float,
    scale: float = MN,
    unit: str = "MN",
    digits: int = 4,
) -> Row:
    """A row comparing ``value`` with ``reference`` within a relative tolerance."""
    error = (value - reference) / abs(reference)
    return Row(
        target,
        f"{reference / scale:.{digits}f} {unit}",
        f"{value / scale:.{digits}f} {unit}",
        f"{error:+.2%}",
        f"{tol:.2%}",
        abs(error) < tol,
    )


def run(case: str, *overrides: str) -> Result:
    """Run ``cases/<case>.yaml`` with overrides (fresh, in-process)."""
    started = time.perf_counter()
    result = tensim.run(tensim.load_case(CASES / f"{case}.yaml", overrides=list(overrides)))
    LOG.info("%s %s: %.1f s", case, " ".join(overrides), time.perf_counter() - started)
    return result


# --- single cylinder (paper Sec. 3) ------------------------------------------------------
def cyclic_section(out: Path) -> list[str]:
    results = {m: run("tensioner_cyclic", f"tensioner.model={m}") for m in MODELS}
    rows = []
    for (model, key), exact in CYCLIC_EXACT.items():
        rows.append(
            rel_row(
                f"{model} {key.replace('_', ' ')}",
                results[model].summary[key],
                exact,
                5e-4,
                digits=6,
            )
        )
    hyst = results["hysteretic"].summary
    for key, (label, exact, paper) in LOSS_RATIOS.items():
        value = 100 * hyst[key]
        ok = abs(value - exact) < 0.05 and abs(value - paper) < 0.2
        rows.append(
            Row(
                f"max {label} loss ratio",
                f"{paper:.1f} % (exact {exact:.3f} %)",
                f"{value:.3f} %",
                f"{value - exact:+.3f} / {value - paper:+.3f} pp",
                "0.05 pp exact, 0.2 pp paper",
                ok,
            )
        )
    rows.append(
        rel_row(
            "energy per cycle", hyst["energy_per_cycle"], ENERGY_EXACT, 1e-3, scale=1e6, unit="MJ"
        )
    )
    _plot_cyclic(results, out / "cyclic_loops.png")
    return [
        "## Single cylinder, prescribed stroke (paper Sec. 3)",
        "",
        "`cases/tensioner_cyclic.yaml`: one Table 1 cylinder, s = 5 sin(2 pi t / 10) m from "
        "mid-stroke. Reference: the exact values of "
        "docs/theory.md#prescribed-stroke-check-values (two independent solvers) and the "
        "paper's quoted loss ratios.",
        "",
        HEADER,
        *(row.markdown() for row in rows),
        "",
        "![single cylinder loops](cyclic_loops.png)",
        "",
    ]


def _plot_cyclic(results: dict[str, Result], path: Path) -> None:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for model, result in results.items():
        last = result.time >= result.time[-1] - 10.0  # the last cycle
        ax.plot(result["stroke"][last], result["tension"][last] / MN, label=model)
    ax.set_xlabel("stroke [m]")
    ax.set_ylabel("tension [MN]")
    ax.set_title("One cylinder, prescribed stroke 5 m at 10 s (paper Fig. 5)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)


# --- coupled cases (paper Sec. 4) --------------------------------------------------------
def coupled_runs(seeds: int) -> dict[tuple[str, str, int | None], Result]:
    runs: dict[tuple[str, str, int | None], Result] = {}
    for case in ("regular1", "regular2"):
        for model in MODELS:
            runs[(case, model, None)] = run(case, f"tensioner.model={model}")
    for model in MODELS:
        for seed in range(1, seeds + 1):
            runs[("irregular", model, seed)] = run(
                "irregular", f"tensioner.model={model}", f"waves.seed={seed}"
            )
    return runs


def _tension(summary: dict) -> np.ndarray:
    return np.array([summary["tension_min"], summary["tension_max"], summary["tension_range"]])


def regular_rows(runs) -> list[Row]:
    rows = []
    for model in MODELS:
        t = _tension(runs[("regular1", model, None)].summary)
        p_min, p_max = PAPER_TENSION[("regular1", model)]
        rows += [
            rel_row(f"regular 1, {model}: tension min", t[0], p_min, 0.02),
            rel_row(f"regular 1, {model}: tension max", t[1], p_max, 0.02),
            rel_row(f"regular 1, {model}: tension range", t[2], p_max - p_min, 0.10),
        ]
    t = _tension(runs[("regular2", "hysteretic", None)].summary)
    p_min, p_max = PAPER_TENSION[("regular2", "hysteretic")]
    rows += [
        rel_row("regular 2, hysteretic: tension min", t[0], p_min, 0.02),
        rel_row("regular 2, hysteretic: tension max", t[1], p_max, 0.02),
        rel_row("regular 2, hysteretic: tension range", t[2], p_max - p_min, 0.10),
    ]
    rows[-3].tolerance = rows[-2].tolerance = "-"
    rows[-3].passed = rows[-2].passed = None  # the validation targets only the range here
    return rows


def irregular_stats(runs, model: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """5-seed mean, spread (max - min) and per-seed table of tension (min, max, range)."""
    rows = np.array(
        [_tension(r.summary) for (c, m, _), r in runs.items() if c == "irregular" and m == model]
    )
    return rows.mean(axis=0), np.ptp(rows, axis=0), rows


def irregular_rows(runs) -> list[Row]:
    rows = []
    for model in MODELS:
        mean, _, _ = irregular_stats(runs, model)
        p_min, p_max = PAPER_TENSION[("irregular", model)]
        rows += [
            rel_row(f"irregular, {model}: seed-mean tension min", mean[0], p_min, 0.03),
            rel_row(f"irregular, {model}: seed-mean tension max", mean[1], p_max, 0.03),
            rel_row(f"irregular, {model}: seed-mean tension range", mean[2], p_max - p_min, 0.20),
        ]
    return rows


def finding_rows(runs) -> list[Row]:
    rows = []
    for case, label in (("regular1", "regular 1"), ("irregular", "irregular")):
        if case == "regular1":
            ranges = [runs[(case, m, None)].summary["tension_range"] for m in MODELS]
        else:
            ranges = [irregular_stats(runs, m)[0][2] for m in MODELS]
        ratio = ranges[0] / ranges[1]
        p_h, p_n = PAPER_TENSION[(case, "hysteretic")], PAPER_TENSION[(case, "nonlinear")]
        paper = (p_h[1] - p_h[0]) / (p_n[1] - p_n[0])
        rows.append(
            Row(
                f"{label}: hysteretic / nonlinear range",
                f"{paper:.3f}",
                f"{ratio:.3f}",
                "-",
                "1.6-2.4",
                1.6 <= ratio <= 2.4,
            )
        )
    r1 = runs[("regular1", "hysteretic", None)].summary
    r2 = runs[("regular2", "hysteretic", None)].summary
    rd = [s["relative_displacement_max"] - s["relative_displacement_min"] for s in (r1, r2)]
    rows.append(
        Row(
            "regular 2 moves more than regular 1 (rel. displacement range)",
            "8.5 m vs 2.4 m",
            f"{rd[1]:.3f} m vs {rd[0]:.3f} m",
            "-",
            "larger",
            rd[1] > rd[0] and r2["stroke_range"] > r1["stroke_range"],
        )
    )
    events = np.asarray(runs[("regular1", "hysteretic", None)].metadata["stick_events"])
    drop = np.abs(events[:, 1] - events[:, 3]) / (4 * FS * N_CYL)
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


def displacement_rows(runs) -> list[Row]:
    rows = []
    for case in ("regular1", "regular2", "irregular"):
        lo, hi = PAPER_RD[case]
        for model in MODELS:
            found = [r.summary for (c, m, _), r in runs.items() if c == case and m == model]
            rd_min = np.mean([s["relative_displacement_min"] for s in found])
            rd_max = np.mean([s["relative_displacement_max"] for s in found])
            note = " (seed mean)" if case == "irregular" else ""
            paper = f"{lo}-{hi} m ({hi - lo:.2f} m)" if model == "hysteretic" else "-"
            rows.append(
                Row(
                    f"{case}, {model}: relative displacement{note}",
                    paper,
                    f"{rd_min:.3f}-{rd_max:.3f} m ({rd_max - rd_min:.3f} m)",
                    "-",
                    "-",
                    None,
                )
            )
    return rows


def seed_table(runs) -> list[str]:
    lines = ["| model | seed | tension min (MN) | max (MN) | range (MN) |", "|---|---|---|---|---|"]
    for model in MODELS:
        mean, spread, per_seed = irregular_stats(runs, model)
        for seed, row in enumerate(per_seed, start=1):
            lines.append(f"| {model} | {seed} | " + " | ".join(f"{v / MN:.4f}" for v in row) + " |")
        lines.append(f"| {model} | **mean** | " + " | ".join(f"{v / MN:.4f}" for v in mean) + " |")
        lines.append(
            f"| {model} | spread (max-min) | " + " | ".join(f"{v / MN:.4f}" for v in spread) + " |"
        )
    return lines


def _window(result: Result) -> np.ndarray:
    return result.time >= 800.0


def plot_case(runs, case: str, out: Path) -> list[str]:
    import matplotlib.pyplot as plt

    seed = 1 if case == "irregular" else None
    results = {m: runs[(case, m, seed)] for m in MODELS if (case, m, seed) in runs}
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for model, result in results.items():
        w = _window(result)
        axes[0].plot(result.time[w], result["tension"][w] / MN, lw=0.9, label=model)
        axes[1].plot(result.time[w], result["relative_displacement"][w], lw=0.9, label=model)
    axes[0].set_ylabel("tension [MN]")
    axes[1].set_ylabel("relative displacement [m]")
    axes[1].set_xlabel("time [s]")
    title = CASE_TITLES[case] + (", seed 1" if seed else "")
    axes[0].set_title(title)
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    with atomic_path(out / f"{case}_timeseries.png") as tmp:
        fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(7, 5))
    for model, result in results.items():
        w = _window(result)
        ax.plot(result["relative_displacement"][w], result["tension"][w] / MN, lw=0.8, label=model)
    ax.set_xlabel("relative displacement [m]")
    ax.set_ylabel("tension [MN]")
    ax.set_title(f"Tension vs relative displacement, 800-1000 s\n{title}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with atomic_path(out / f"{case}_loops.png") as tmp:
        fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)
    return [
        f"![{case} time series]({case}_timeseries.png)",
        "",
        f"![{case} loops]({case}_loops.png)",
        "",
    ]


def coupled_section(out: Path, seeds: int) -> list[str]:
    runs = coupled_runs(seeds)
    base = tensim.load_case(CASES / "regular1.yaml")
    riser = base.riser
    assert riser is not None
    lines = [
        "## Coupled cases (paper Sec. 4)",
        "",
        "Shipped cases, 1000 s, statistics over 800-1000 s on every solver step "
        f"(dt {base.solver.dt * 1e3:g} ms, riser {riser.n_elements} {riser.grading} elements), "
        f"3 cylinders at 6.17 MN (calibrated to the paper). Irregular: {seeds} seeds.",
        "",
        "### Tension targets",
        "",
        HEADER,
        *(row.markdown() for row in regular_rows(runs) + irregular_rows(runs)),
        "",
        "### Findings",
        "",
        HEADER,
        *(row.markdown() for row in finding_rows(runs)),
        "",
        "### Relative displacement (reported, not required)",
        "",
        HEADER,
        *(row.markdown() for row in displacement_rows(runs)),
        "",
        "### Irregular seeds",
        "",
        *seed_table(runs),
        "",
        "### Figures (800-1000 s)",
        "",
    ]
    for case in ("regular1", "regular2", "irregular"):
        lines += plot_case(runs, case, out)
    return lines


def _commit() -> str:
    try:
        return subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=REPO,
            check=True,
            capture_output=True,
            text=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "results" / "validation")
    parser.add_argument("--seeds", type=int, default=5, help="irregular seeds (default 5)")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    logging.getLogger("tensim").setLevel(logging.ERROR)
    args.out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    lines = cyclic_section(args.out) + coupled_section(args.out, args.seeds)
    header = [
        "# tensim validation report",
        "",
        f"Generated {dt.datetime.now().isoformat(timespec='seconds')} by "
        f"`tools/validation_report.py`, tensim {tensim.__version__}, commit {_commit()}, "
        f"{time.perf_counter() - started:.0f} s. Paper: Wang & Liu (2018), Ocean Engineering, "
        "doi 10.1016/j.oceaneng.2018.08.004; targets and tolerances: "
        "docs/validation.md#coupled-cases-against-the-paper.",
        "",
    ]
    report = args.out / "report.md"
    write_text_atomic(report, "\n".join(header + lines) + "\n")
    LOG.info("wrote %s", report)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
