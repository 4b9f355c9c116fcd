"""Coupled cases against the paper (docs/validation.md#coupled-cases-against-the-paper).

Wang & Liu (2018), Sec. 4, values read from the 800-1000 s plots .
Every run is the shipped 1000 s case, statistics over 800-1000 s (the paper's window),
taken on every solver step. Tolerances are the validation targets:
regular waves 1, both models: min and max within 2 %, range within 10 %; regular waves 2
(hysteretic): range within 10 %; irregular, both models: 5-seed mean of min and max within
3 %, of the range within 20 %; hysteretic / nonlinear range ratio within 1.6-2.4.
Relative displacement is reported beside the paper's, never asserted.

The irregular runs cost about 10-20 s each (10 runs; the hull-drag wave kinematics
dominate), so the 5-seed means are marked slow: ``pytest -m slow
tests/validation/test_coupled_paper.py``. One seed (seed 2, hysteretic) runs in the default
suite against the same targets: a regression check of the irregular path (the seed spread
of the range, 0.36 MN, means another single seed need not meet them); its run is shared
with the output-sampling check of ``tests/verification/test_output_dt_independence.py``.
"""

from __future__ import annotations

import numpy as np
import pytest
from coupled_runs import (
    PAPER_RELATIVE_DISPLACEMENT,
    PAPER_TENSION,
    SEEDS,
    paper_run,
    relative_error,
)

MODELS = ("hysteretic", "nonlinear")


def _tension(summary) -> tuple[float, float, float]:
    return (
        float(summary["tension_min"]),
        float(summary["tension_max"]),
        float(summary["tension_range"]),
    )


def _seed_stats(model: str) -> dict[str, tuple[float, float]]:
    """5-seed mean and spread (max - min over seeds) of tension min, max, range [N]."""
    rows = np.array([_tension(paper_run("irregular", model, seed).summary) for seed in SEEDS])
    return {
        name: (float(rows[:, j].mean()), float(np.ptp(rows[:, j])))
        for j, name in enumerate(("min", "max", "range"))
    }


def _report_relative_displacement(record_property, case: str, model: str, seed=None) -> None:
    s = paper_run(case, model, seed).summary
    lo, hi = PAPER_RELATIVE_DISPLACEMENT[case]
    text = (
        f"{case} {model}: relative displacement {s['relative_displacement_min']:.3f}-"
        f"{s['relative_displacement_max']:.3f} m (range "
        f"{s['relative_displacement_max'] - s['relative_displacement_min']:.3f} m); paper "
        f"{lo}-{hi} m (range {hi - lo:.2f} m)"
    )
    print(text)
    record_property(f"relative_displacement_{case}_{model}", text)


# --- regular waves 1, both models: min/max within 2 %, range within 10 % -----------------
@pytest.mark.parametrize("model", MODELS)
def test_regular1_tension_extremes(model, record_property):
    t_min, t_max, t_range = _tension(paper_run("regular1", model).summary)
    p_min, p_max = PAPER_TENSION[("regular1", model)]
    errors = {
        "min": relative_error(t_min, p_min),
        "max": relative_error(t_max, p_max),
        "range": relative_error(t_range, p_max - p_min),
    }
    record_property(f"regular1_{model}_errors", errors)
    print(
        f"regular1 {model}: {t_min / 1e6:.4f}-{t_max / 1e6:.4f} MN (paper {p_min / 1e6}-"
        f"{p_max / 1e6}), errors " + ", ".join(f"{k} {v:+.2%}" for k, v in errors.items())
    )
    assert abs(errors["min"]) < 0.02  # within 2 %
    assert abs(errors["max"]) < 0.02  # within 2 %
    assert abs(errors["range"]) < 0.10  # within 10 %
    _report_relative_displacement(record_property, "regular1", model)


# --- regular waves 2, hysteretic: range within 10 % ------------------------------------
def test_regular2_tension_range(record_property):
    _, _, t_range = _tension(paper_run("regular2", "hysteretic").summary)
    p_min, p_max = PAPER_TENSION[("regular2", "hysteretic")]
    error = relative_error(t_range, p_max - p_min)
    record_property("regular2_range_error", error)
    print(f"regular2 hysteretic: range {t_range / 1e6:.4f} MN, paper 1.96 MN, error {error:+.2%}")
    assert abs(error) < 0.10  # within 10 %
    _report_relative_displacement(record_property, "regular2", "hysteretic")


def test_regular2_larger_motions_than_regular1():
    """Regular waves 2 gives larger motions than regular waves 1."""
    r1 = paper_run("regular1", "hysteretic").summary
    r2 = paper_run("regular2", "hysteretic").summary
    for key in ("stroke_range", "tension_range"):
        assert r2[key] > r1[key], key
    rd1 = r1["relative_displacement_max"] - r1["relative_displacement_min"]
    rd2 = r2["relative_displacement_max"] - r2["relative_displacement_min"]
    assert rd2 > rd1


# --- hysteretic / nonlinear range ratio 1.6-2.4 ----------------------------------------
def test_regular1_range_ratio(record_property):
    ratio = (
        paper_run("regular1", "hysteretic").summary["tension_range"]
        / paper_run("regular1", "nonlinear").summary["tension_range"]
    )
    record_property("regular1_range_ratio", ratio)
    print(f"regular1 hysteretic/nonlinear range ratio {ratio:.3f} (paper 0.877/0.449 = 1.953)")
    assert 1.6 <= ratio <= 2.4


# --- irregular, one seed in the default suite: the 5-seed targets as a regression check ----
DEFAULT_SEED = 2


def test_irregular_one_seed_tension(record_property):
    t_min, t_max, t_range = _tension(paper_run("irregular", "hysteretic", DEFAULT_SEED).summary)
    p_min, p_max = PAPER_TENSION[("irregular", "hysteretic")]
    errors = {
        "min": relative_error(t_min, p_min),
        "max": relative_error(t_max, p_max),
        "range": relative_error(t_range, p_max - p_min),
    }
    record_property("irregular_seed2_hysteretic_errors", errors)
    print(
        f"irregular seed {DEFAULT_SEED} hysteretic: {t_min / 1e6:.4f}-{t_max / 1e6:.4f} MN, "
        "errors " + ", ".join(f"{k} {v:+.2%}" for k, v in errors.items())
    )
    assert abs(errors["min"]) < 0.03  # the 5-seed mean's target (docs/validation.md): 3 %
    assert abs(errors["max"]) < 0.03  # 3 %
    assert abs(errors["range"]) < 0.20  # 20 %


# --- irregular, 5 seeds: means of min/max within 3 %, range within 20 %-----------------
@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_irregular_seed_mean_tension(model, record_property):
    stats = _seed_stats(model)
    p_min, p_max = PAPER_TENSION[("irregular", model)]
    paper = {"min": p_min, "max": p_max, "range": p_max - p_min}
    errors = {name: relative_error(stats[name][0], paper[name]) for name in paper}
    spread = {name: stats[name][1] for name in paper}
    record_property(f"irregular_{model}_errors", errors)
    record_property(f"irregular_{model}_seed_spread_N", spread)
    print(
        f"irregular {model}: 5-seed means "
        + ", ".join(f"{k} {stats[k][0] / 1e6:.4f} MN ({errors[k]:+.2%})" for k in paper)
        + "; seed spread (max-min over seeds) "
        + ", ".join(f"{k} {spread[k] / 1e6:.4f} MN" for k in paper)
    )
    assert abs(errors["min"]) < 0.03  # within 3 %
    assert abs(errors["max"]) < 0.03  # within 3 %
    assert abs(errors["range"]) < 0.20  # within 20 %
    for seed in SEEDS:
        _report_relative_displacement(record_property, "irregular", model, seed)


@pytest.mark.slow
def test_irregular_range_ratio(record_property):
    ratio = _seed_stats("hysteretic")["range"][0] / _seed_stats("nonlinear")["range"][0]
    record_property("irregular_range_ratio", ratio)
    print(f"irregular hysteretic/nonlinear 5-seed range ratio {ratio:.3f} (paper 1.781)")
    assert 1.6 <= ratio <= 2.4
