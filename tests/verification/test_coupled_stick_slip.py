"""Stick-slip at stroke reversal in the coupled regular-waves-1 run
(docs/theory.md#stick-slip-and-the-moreau-step, docs/validation.md#stick-slip-and-convergence).

docs/theory.md#stick-slip-and-the-moreau-step: the riser is far stiffer axially than the gas, so at
each stroke reversal the stroke sticks while the platform turns and the friction swings from +2 Fs
to -2 Fs per cylinder: from the tension extreme at stick onset to breakaway the tension changes by
exactly 4 Fs n (Fs = Ar Ppr = 40950.66 N, n = 3 active cylinders), and each tension extreme
equals n [F_hyd(s_ext) +- 2 Fs] at the stroke extreme. Tolerances: 4 Fs n within 2 %
(the target), the extreme identity within 0.05 %, and the tension
range changes < 0.5 % for a tenfold smaller dt (the implicit connection).

Runs: regular1 (hysteretic), 300 s with statistics over 200-300 s (steady: the case's
transient_drift is ~4e-5, asserted below), so the dt / 10 run (0.2 ms) stays affordable (~15 s).
"""

from __future__ import annotations

import numpy as np
import pytest
from coupled_runs import CASES, SHORT, coupled_run

import tensim
from tensim.solver.operating_point import tensioner_from_section

FS = 40950.66  # [N] static friction Ar |Ppr| of one cylinder (docs/theory.md#friction)
N_ACTIVE = 3
DT = 0.02  # [s] the automatic imex step of the shipped case (regular1_short)


@pytest.fixture(scope="module")
def tensioner():
    case = tensim.load_case(CASES / "regular1.yaml")
    return tensioner_from_section(case.tensioner)


def test_window_is_steady(regular1_short):
    # docs/theory.md#statistics: the two halves of the window agree within 1 % for regular waves;
    # this shortened window is far inside that.
    assert regular1_short.summary["transient_drift"] < 1e-3


def test_static_friction(tensioner):
    assert tensioner.static_friction == pytest.approx(FS, rel=1e-6)
    assert tensioner.n_active == N_ACTIVE


def test_tension_drop_onset_to_breakaway_is_4_fs_n(regular1_short, record_property):
    events = np.asarray(regular1_short.metadata["stick_events"], dtype=float)
    # 100 s window at T = 10 s: two reversals per period, so about 20 stick events
    assert len(events) >= 18
    onset, onset_tension, breakaway, last_stuck_tension = events.T
    assert np.all(breakaway > onset)
    drop = np.abs(onset_tension - last_stuck_tension)
    ratio = drop / (4 * FS * N_ACTIVE)
    record_property("drop_over_4FSn_min_max", (float(ratio.min()), float(ratio.max())))
    print(
        f"stick events {len(events)}: (onset - last stuck) / (4 Fs n) in "
        f"{ratio.min():.4f}..{ratio.max():.4f}; stuck {np.median(breakaway - onset):.3f} s"
    )
    np.testing.assert_allclose(
        ratio, 1.0, rtol=0.02
    )  # docs/validation.md#stick-slip-and-convergence: within 2 %


def test_tension_extremes_identity(regular1_short, tensioner, record_property):
    s = regular1_short.summary
    expected_max = N_ACTIVE * (float(tensioner.hydraulic_force(s["stroke_max"])) + 2 * FS)
    expected_min = N_ACTIVE * (float(tensioner.hydraulic_force(s["stroke_min"])) - 2 * FS)
    record_property(
        "extreme_errors", (s["tension_max"] / expected_max - 1, s["tension_min"] / expected_min - 1)
    )
    assert s["tension_max"] == pytest.approx(expected_max, rel=5e-4)  # 0.05 %
    assert s["tension_min"] == pytest.approx(expected_min, rel=5e-4)  # 0.05 %


def test_tension_range_converged_in_dt(regular1_short, record_property):
    fine = coupled_run("regular1", *SHORT, f"solver.dt={DT / 10}")
    change = fine.summary["tension_range"] / regular1_short.summary["tension_range"] - 1
    record_property("tension_range_change_dt_over_10", float(change))
    print(
        f"tension range {regular1_short.summary['tension_range']:.1f} N at dt, "
        f"{fine.summary['tension_range']:.1f} N at dt / 10: {change:+.2e}"
    )
    assert (
        abs(change) < 0.005
    )  # docs/theory.md#stick-slip-and-the-moreau-step: < 0.5 % for a tenfold smaller dt
