"""``tensim report``: the validation report against the paper (see ``docs/fatigue.md#report``).

Runs (or reuses, from ``<out>/runs/``) the shipped cases: the single cylinder under
prescribed stroke (paper Sec. 3.2) and the coupled regular waves 1 and 2 and irregular
cases (paper Sec. 4) with both tensioner models, plus two convergence runs, then writes
``<out>/report.md`` and a self-contained ``<out>/report.html`` with PNG figures beside
them: the paper's Figs 3-7 and 9-16 recreated, tables of the paper's numbers
(``tensim/data/paper_reference.yaml``) beside tensim's with pass/fail, convergence,
extremes, the fatigue comparison of the two tensioner models, and the assumptions and
calibrations of the case files with their sources. ``quick``: 300 s coupled runs and one
irregular seed (for tests; the paper's targets are then indicative only).
"""

from __future__ import annotations

import datetime as dt
import hashlib
import logging
import re
import subprocess
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

import tensim
from tensim.commands import report_figures as figs
from tensim.commands.report_fatigue import fatigue_section
from tensim.commands.report_tables import (
    MODELS,
    convergence_rows,
    cyclic_rows,
    displacement_rows,
    finding_rows,
    seed_table,
    table,
    tension_rows,
)
from tensim.errors import CaseError
from tensim.io.paper_reference import paper_reference
from tensim.model.time_step import IMEX_ACCURACY_STEP
from tensim.result import Result

LOG = logging.getLogger(__name__)
MN = 1e6
QUICK = ("solver.duration=300", "output.transient=200")
QUICK_IRREGULAR = ("solver.duration=300", "output.transient=100")
CONVERGENCE = {  # the default integrator at its automatic step, the step halved, and the
    # riser elements doubled at the automatic step
    "base": QUICK,
    "half_dt": (*QUICK, f"solver.dt={IMEX_ACCURACY_STEP / 2!r}"),
    "double_elements": (*QUICK, "riser.n_elements=200"),
}
Runner = Callable[..., Result]  # runner(case_name, *overrides) -> Result


def find_cases(cases: Path | None) -> Path:
    """The shipped ``cases/`` folder: ``cases`` if given, else ./cases or the source tree's."""
    candidates = (
        [cases]
        if cases is not None
        else [Path("cases"), Path(tensim.__file__).parents[1] / "cases"]
    )
    for folder in candidates:
        if folder is not None and (folder / "regular1.yaml").is_file():
            return folder
    raise CaseError(f"--cases {candidates[0]}: no shipped cases here (regular1.yaml not found)")


def cached_runner(cases_dir: Path, store: Path) -> Runner:
    """Run ``cases_dir/<case>.yaml`` with overrides, reusing ``store/<case>-<hash>.h5`` when a
    complete file of the same resolved case exists (the hash is of the resolved case)."""
    from tensim.api import resolved_yaml
    from tensim.io.hdf5 import is_complete, read_result, write_result

    def run(case: str, *overrides: str) -> Result:
        loaded = tensim.load_case(cases_dir / f"{case}.yaml", overrides=list(overrides))
        key = hashlib.sha1(resolved_yaml(loaded).encode()).hexdigest()[:12]
        path = store / f"{case}-{key}.h5"
        if is_complete(path):
            return read_result(path)
        started = time.perf_counter()
        result = tensim.run(loaded)
        LOG.info("%s %s: %.1f s", case, " ".join(overrides), time.perf_counter() - started)
        store.mkdir(parents=True, exist_ok=True)
        write_result(result, path)
        return result

    return run


def _model(model: str) -> tuple[str, ...]:
    return () if model == "hysteretic" else (f"tensioner.model={model}",)


def coupled_runs(run: Runner, quick: bool, seeds: int) -> dict[tuple[str, str, int], Result]:
    """(case, model, seed) -> result; seed 0 for the regular cases."""
    regular, irregular = (QUICK, QUICK_IRREGULAR) if quick else ((), ())
    runs = {}
    for case in ("regular1", "regular2"):
        for model in MODELS if case == "regular1" or not quick else ("hysteretic",):
            runs[(case, model, 0)] = run(case, *regular, *_model(model))
    for model in MODELS:
        for seed in range(1, seeds + 1):
            extra = () if seed == 1 else (f"waves.seed={seed}",)
            runs[("irregular", model, seed)] = run("irregular", *irregular, *_model(model), *extra)
    return runs


def cyclic_section(run: Runner, out: Path) -> list[str]:
    """Single cylinder (paper Sec. 3.2): table and Figs 3-7."""
    results = {m: run("tensioner_cyclic", f"tensioner.model={m}") for m in MODELS}
    hyst = results["hysteretic"]
    files = [
        figs.fig03_friction_velocity(hyst, out / "fig03_friction_velocity.png"),
        figs.fig04_stribeck_time(hyst, out / "fig04_stribeck_time.png"),
        figs.fig05_tension_stroke(results, out / "fig05_tension_stroke.png"),
        figs.fig06_tension_time(hyst, out / "fig06_tension_time.png"),
        figs.fig07_loss_ratios(hyst, out / "fig07_loss_ratios.png"),
    ]
    ref = paper_reference()["single_cylinder"]
    return [
        "## Single cylinder, prescribed stroke (paper Sec. 3.2)",
        "",
        f"`cases/tensioner_cyclic.yaml`: {ref['source']}. Reference: the paper's quoted values "
        "and the exact values of the resolved model (two independent solvers).",
        "",
        *table(cyclic_rows(results)),
        *(f"![{name}]({name})\n" for name in files),
    ]


def _figures_coupled(
    runs: dict[tuple[str, str, int], Result], out: Path, cases_dir: Path
) -> list[str]:
    r1 = {m: runs[("regular1", m, 0)] for m in MODELS}
    irr = {m: runs[("irregular", m, 1)] for m in MODELS}
    files = [
        figs.tension_and(
            r1["hysteretic"],
            "relative_displacement",
            "relative displacement [m]",
            "Tension and relative displacement, regular waves 1 (paper Fig. 9)",
            out / "fig09_regular1_displacement.png",
        ),
        figs.tension_and(
            r1["hysteretic"],
            "stroke_rate",
            "relative velocity [m/s]",
            "Tension and relative velocity, regular waves 1 (paper Fig. 10)",
            out / "fig10_regular1_velocity.png",
        ),
        figs.model_comparison(
            r1,
            "regular waves 1, both tensioner models (paper Fig. 11)",
            out / "fig11_regular1_models.png",
        ),
        figs.fig12_regular_waves(
            {"regular1": r1["hysteretic"], "regular2": runs[("regular2", "hysteretic", 0)]},
            out / "fig12_regular_waves.png",
        ),
        figs.fig13_spectrum(
            irr["hysteretic"], irr["hysteretic"].metadata["waves"], out / "fig13_pm_spectrum.png"
        ),
        figs.tension_and(
            irr["hysteretic"],
            "relative_displacement",
            "relative displacement [m]",
            "Tension and relative displacement, irregular, seed 1 (paper Fig. 14)",
            out / "fig14_irregular_displacement.png",
        ),
        figs.tension_and(
            irr["hysteretic"],
            "stroke_rate",
            "relative velocity [m/s]",
            "Tension and relative velocity, irregular, seed 1 (paper Fig. 15)",
            out / "fig15_irregular_velocity.png",
        ),
        figs.model_comparison(
            irr,
            "irregular waves, seed 1, both models (paper Fig. 16)",
            out / "fig16_irregular_models.png",
        ),
    ]
    return [f"![{name}]({name})\n" for name in files]


def runs_step(runs: dict) -> float:
    """The solver step [s] of the shipped runs (``solver.dt: auto`` resolves per run)."""
    return float(next(iter(runs.values())).summary.get("solver_dt", float("nan")))


def coupled_section(
    run: Runner, out: Path, quick: bool, seeds: int, cases_dir: Path
) -> tuple[list[str], dict]:
    """Coupled cases (paper Sec. 4): targets, findings, seeds, Figs 9-16."""
    runs = coupled_runs(run, quick, seeds)
    base = tensim.load_case(cases_dir / "regular1.yaml")
    assert base.riser is not None
    window = (
        "the statistics window of 300 s runs (quick)"
        if quick
        else "800-1000 s (the paper's window)"
    )
    lines = [
        "## Coupled cases (paper Sec. 4)",
        "",
        f"Shipped cases, statistics over {window} on every solver step (dt "
        f"{runs_step(runs) * 1e3:g} ms, riser {base.riser.n_elements} {base.riser.grading} "
        f"elements), 3 cylinders at 6.17 MN (calibrated to the paper). Irregular: {seeds} seed(s).",
        "",
        "### Tension targets",
        "",
        *table(tension_rows(runs)),
        "### Findings",
        "",
        *table(finding_rows(runs)),
        "### Relative displacement (reported, not a target)",
        "",
        *table(displacement_rows(runs)),
        "### Irregular seeds",
        "",
        *seed_table(runs),
        "### Figures",
        "",
        *_figures_coupled(runs, out, cases_dir),
    ]
    return lines, runs


def convergence_section(run: Runner) -> list[str]:
    """Halving dt and doubling the riser elements, regular waves 1, 300 s runs."""
    results = {name: run("regular1", *overrides) for name, overrides in CONVERGENCE.items()}
    step = 1e3 * IMEX_ACCURACY_STEP  # [ms]
    return [
        "## Convergence (regular waves 1, hysteretic, 300 s, statistics over 200-300 s)",
        "",
        f"The default imex step ({step:g} ms) against {step / 2:g} ms, and the shipped 100 graded "
        f"elements (1.3 m at the top, 21 m in the middle) against 200, both at {step:g} ms (the "
        "bending is implicit). "
        "Target: changes < 0.5 % (docs/validation.md#stick-slip-and-convergence).",
        "",
        *table(convergence_rows(results)),
    ]


def _record(result: Result, name: str) -> tuple[np.ndarray, np.ndarray, str]:
    if name in result.series:
        return result.series["time"], result.series[name], "every solver step"
    keep = result.time >= float(result.summary.get("transient", 0.0)) - 1e-9
    return result.time[keep], result[name][keep], "output samples (provisional)"


def extremes_section(runs: dict[tuple[str, str, int], Result], out: Path) -> list[str]:
    """MPM over 3 h of tension (both sides) and stroke, irregular seed 1; Gumbel of seeds."""
    from tensim.plots import draw_exceedance
    from tensim.post.extremes import (
        MIN_PEAKS,
        THREE_HOURS,
        most_probable_maximum,
        most_probable_minimum,
        seed_maxima,
    )

    lines = ["## Extremes (irregular waves, 3 h most probable values, 3-parameter Weibull)", ""]
    lines += [
        "| model | quantity | MPM max | MPM min | peaks | KS distance | record |",
        "|---|---|---|---|---|---|---|",
    ]
    records = {}
    for model in MODELS:
        result = runs[("irregular", model, 1)]
        for name, scale, unit in (("tension", MN, "MN"), ("stroke", 1.0, "m")):
            t, x, where = _record(result, name)
            high, low = most_probable_maximum(t, x), most_probable_minimum(t, x)
            lines.append(
                f"| {model} | {name} | {high.value / scale:.4f} {unit} | {low.value / scale:.4f} "
                f"{unit} | {high.fit.n_peaks} | {high.fit.method} ({high.fit.ks:.3f}) | {where} |"
            )
            if name == "tension":
                records[model] = (t, x)
    lines.append("")
    fig = draw_exceedance(figs.pyplot(), records, THREE_HOURS, "weibull3", "tension", MN, "MN")
    name = "extremes_exceedance.png"
    fig.savefig(out / name, dpi=110)
    figs.pyplot().close(fig)
    for model in MODELS:
        maxima = np.array(
            [
                r.summary["tension_max"]
                for (c, m, _), r in runs.items()
                if c == "irregular" and m == model
            ]
        )
        if maxima.size >= 2 and np.ptp(maxima) > 0:
            g = seed_maxima(maxima)
            lines.append(
                f"- {model}: Gumbel fit of {maxima.size} seed maxima (every step, statistics "
                f"window): mode {g['mode'] / MN:.4f} MN, 90 % value {g['p90'] / MN:.4f} MN, "
                f"coefficient of variation {g['cov']:.2%}"
            )
    lines.append(
        f"- Fewer than {MIN_PEAKS} peaks (a 200 s window): no fit, the largest peak is shown "
        "(method sample_max); a 3-hour MPM needs about an hour of simulated sea per seed."
    )
    return [*lines, "", f"![{name}]({name})", ""]


def assumptions_section(cases_dir: Path) -> list[str]:
    """Every case-file line marked assumed or calibrated, with its file and line."""
    lines = ["## Assumptions and calibrations (from the shipped case files)", ""]
    for path in sorted(cases_dir.rglob("*.yaml")):
        for number, text in enumerate(path.read_text().splitlines(), start=1):
            if re.search(r"assumed|calibrat", text, re.IGNORECASE):
                where = path.relative_to(cases_dir.parent)
                lines.append(f"- `{where}:{number}`: `{text.strip()}`")
    return [*lines, ""]


def _commit() -> str:
    try:
        done = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=Path(tensim.__file__).parent,
            check=True,
            capture_output=True,
            text=True,
        )
        return done.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def run_report(
    out: Path,
    quick: bool = False,
    cases: Path | None = None,
    seeds: int | None = None,
    runner: Runner | None = None,
) -> list[Path]:
    """Write ``out/report.md`` and ``out/report.html`` (figures beside them); returns both."""
    from tensim.io.atomic import write_text_atomic
    from tensim.io.html import markdown_to_html

    started = time.perf_counter()
    cases_dir = find_cases(cases)
    out.mkdir(parents=True, exist_ok=True)
    run = runner if runner is not None else cached_runner(cases_dir, out / "runs")
    n_seeds = (
        seeds if seeds is not None else (1 if quick else len(paper_reference()["coupled"]["seeds"]))
    )
    body = cyclic_section(run, out)
    coupled, runs = coupled_section(run, out, quick, n_seeds, cases_dir)
    body += coupled + convergence_section(run)
    body += extremes_section(runs, out)
    base = tensim.load_case(cases_dir / "regular1.yaml")
    label = "Regular waves 1, " + ("300 s runs (quick)" if quick else "800-1000 s")
    lines, _ = fatigue_section({m: runs[("regular1", m, 0)] for m in MODELS}, base, out, label)
    body += lines + assumptions_section(cases_dir)
    header = [
        "# tensim validation report",
        "",
        f"Generated {dt.datetime.now().isoformat(timespec='seconds')} by `tensim report"
        f"{' --quick' if quick else ''}`, tensim {tensim.__version__}, commit {_commit()}, "
        f"{time.perf_counter() - started:.0f} s. Paper: {paper_reference()['paper']}; "
        "reference values: `tensim/data/paper_reference.yaml`.",
        "",
    ]
    text = "\n".join(header + body) + "\n"
    write_text_atomic(out / "report.md", text)
    write_text_atomic(out / "report.html", markdown_to_html(text, "tensim validation report"))
    return [out / "report.md", out / "report.html"]
