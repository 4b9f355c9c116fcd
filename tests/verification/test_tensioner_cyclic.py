"""Paper Sec. 3.2 (prescribed stroke 5 sin(2 pi t/10) m, one cylinder) against the exact values
of docs/theory.md#prescribed-stroke-check-values.

The reference numbers are the exact values of the resolved equations (checked against the
paper's Figs 5 and 7, docs/theory.md#gas-law-and-areas); tolerances are those of
docs/validation.md#tensioner-under-prescribed-stroke: tensions
within 0.05 %, loss ratios within 0.05 percentage points of tensim's exact values and
within 0.2 of the paper's, energy per cycle within 0.1 % of the independent closed form.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import tensim

CASE = "tensioner_cyclic.yaml"


@pytest.fixture(scope="module")
def hysteretic(cases_dir):
    return tensim.run(tensim.load_case(cases_dir / CASE))


@pytest.fixture(scope="module")
def nonlinear(cases_dir):
    return tensim.run(tensim.load_case(cases_dir / CASE, ["tensioner.model=nonlinear"]))


def test_nonlinear_tension_range(nonlinear):
    assert nonlinear.summary["tension_min"] == pytest.approx(1.908945e6, rel=5e-4)
    assert nonlinear.summary["tension_max"] == pytest.approx(2.682622e6, rel=5e-4)


def test_hysteretic_tension_range(hysteretic):
    assert hysteretic.summary["tension_min"] == pytest.approx(1.795447e6, rel=5e-4)
    assert hysteretic.summary["tension_max"] == pytest.approx(2.788087e6, rel=5e-4)


@pytest.mark.parametrize(
    ("column", "exact", "paper"),
    [
        ("friction_loss_ratio_max", 13.666, 13.6),
        ("viscous_loss_ratio_max", 10.495, 10.4),
        ("stribeck_loss_ratio_max", 2.241, 2.1),
        ("pressure_loss_ratio_max", 2.281, 2.2),
    ],
)
def test_loss_ratios(hysteretic, column, exact, paper):
    percent = 100.0 * hysteretic.summary[column]
    assert percent == pytest.approx(exact, abs=0.05)
    # The paper reads its ratios off Fig. 7 to one decimal; Stribeck differs by 0.14.
    assert percent == pytest.approx(paper, abs=0.2)


def test_energy_per_cycle_matches_closed_form(hysteretic):
    """Loop area = pi kv w a^2 + 4 a (Fs + Fc) (+ ~100 J of the exponential Stribeck term)."""
    a, omega = 5.0, 2 * math.pi / 10.0
    fs = 0.25 * math.pi * (0.56**2 - 0.23**2) * 2e5
    fc = 0.5 * fs
    closed_form = math.pi * 65818 * omega * a**2 + 4 * a * (fs + fc)
    assert closed_form == pytest.approx(4.4765e6, rel=1e-4)
    assert hysteretic.summary["energy_per_cycle"] == pytest.approx(closed_form, rel=1e-3)


def test_nonlinear_loop_has_no_area(nonlinear):
    t, s, f = nonlinear.time, nonlinear["stroke"], nonlinear["tension"]
    one_cycle = t >= t[-1] - 10.0
    gross = np.trapezoid(np.abs(f[one_cycle] * nonlinear["stroke_rate"][one_cycle]), t[one_cycle])
    assert abs(nonlinear.summary["energy_per_cycle"]) < 1e-6 * gross
    assert s.max() == pytest.approx(5.0)


def test_statistics_use_every_step_not_samples(cases_dir):
    """A coarse output.dt must not change the statistics (docs/theory.md#statistics)."""
    fine = tensim.run(tensim.load_case(cases_dir / CASE))
    coarse = tensim.run(tensim.load_case(cases_dir / CASE, ["output.dt=0.5"]))
    assert coarse.summary["tension_max"] == fine.summary["tension_max"]
    assert coarse.time.size < fine.time.size / 10
