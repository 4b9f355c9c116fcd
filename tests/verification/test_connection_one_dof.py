"""The implicit connection against the one-degree-of-freedom stick-slip reference
(docs/theory.md#one-degree-of-freedom-connection-reference).

Reference (two independent solvers, one exact and event-driven): the
connection point heaves ``A sin(2 pi t / T)`` after a smooth 3-period ramp; the riser top is
a 30 t mass on EA/L = 2.867 MN/m (E = 207 GPa, Table 4 section, L = 1500 m) with 1 % of
critical damping; 3 cylinders at nominal tension 6.17 MN (s0 = -2.9814 m).

Tolerances: the validation targets (0.2 % on the extremes, 0.05 % on the identity, 2 % on the
stick-to-breakaway swing, 0.5 % on the range under dt / 10). The steady state is reached
within the ramp (the stick-slip friction dissipates far more than the 1 % damping), so
8 periods at dt = 1 ms suffice; statistics over the last 2 periods.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from one_dof_reference import run_one_dof_reference

AREA = math.pi / 4 * (0.5334**2 - 0.508**2)  # [m2] Table 4 steel section
SPRING = 207e9 * AREA / 1500.0  # [N/m] EA/L = 2.867 MN/m
MASS = 3.0e4  # [kg]
ZETA = 0.01

# (model, A [m], T [s]) -> (tension min, max [MN]),
# docs/theory.md#one-degree-of-freedom-connection-reference
REFERENCE = {
    ("hysteretic", 1.06, 10.0): (5.7296, 6.6082),
    ("nonlinear", 1.06, 10.0): (5.9603, 6.3771),
    ("hysteretic", 3.5, 15.0): (5.1694, 7.0979),
}


def _run(paper_tensioner, model: str, amplitude: float, period: float, dt: float = 1e-3):
    return run_one_dof_reference(
        replace(paper_tensioner, model=model), amplitude, period, SPRING, MASS, ZETA, dt, 8 * period
    )


def test_spring_is_the_spec_value() -> None:
    assert SPRING == pytest.approx(2.867e6, rel=2e-4)


@pytest.mark.parametrize(("model", "amplitude", "period"), list(REFERENCE))
def test_tension_extremes_match_the_reference(paper_tensioner, model, amplitude, period) -> None:
    low, high = REFERENCE[(model, amplitude, period)]
    result = _run(paper_tensioner, model, amplitude, period)
    assert result["tension_min"] / 1e6 == pytest.approx(low, rel=2e-3)
    assert result["tension_max"] / 1e6 == pytest.approx(high, rel=2e-3)


def test_stroke_and_stuck_time_match_the_reference(paper_tensioner) -> None:
    """A = 1.06 m, T = 10 s: stroke -3.899 to -2.063 m, stuck 19.1 % of the time."""
    result = _run(paper_tensioner, "hysteretic", 1.06, 10.0)
    assert result["stroke_min"] == pytest.approx(-3.899, abs=2e-3)
    assert result["stroke_max"] == pytest.approx(-2.063, abs=2e-3)
    assert result["stuck_fraction"] == pytest.approx(0.191, abs=2e-3)


@pytest.mark.parametrize(("amplitude", "period"), [(1.06, 10.0), (3.5, 15.0)])
def test_extremes_are_gas_force_plus_minus_twice_static_friction(
    paper_tensioner, amplitude, period
) -> None:
    """tension extreme = n [F_hyd(s_ext) +- 2 Fs] at the stroke extremes, within 0.05 %."""
    result = _run(paper_tensioner, "hysteretic", amplitude, period)
    n, fs = paper_tensioner.n_active, paper_tensioner.static_friction
    top = n * (float(paper_tensioner.gas_force(result["stroke_max"])) + 2 * fs)
    bottom = n * (float(paper_tensioner.gas_force(result["stroke_min"])) - 2 * fs)
    assert result["tension_max"] == pytest.approx(top, rel=5e-4)
    assert result["tension_min"] == pytest.approx(bottom, rel=5e-4)


@pytest.mark.parametrize(("amplitude", "period"), [(1.06, 10.0), (3.5, 15.0)])
def test_stick_onset_to_breakaway_is_four_fs_n(paper_tensioner, amplitude, period) -> None:
    """From the extreme at each stick onset to breakaway the tension changes by 4 Fs n."""
    result = _run(paper_tensioner, "hysteretic", amplitude, period)
    swing = 4 * paper_tensioner.static_friction * paper_tensioner.n_active
    onsets = result["onset_time"]
    late = onsets > 3 * period  # steady state
    assert late.sum() >= 8  # two sticks per period
    checked = 0
    for t_on, tension_on in zip(onsets[late], result["onset_tension"][late], strict=True):
        after = np.flatnonzero(result["breakaway_time"] > t_on)
        if after.size == 0:
            continue
        change = tension_on - result["breakaway_tension"][after[0]]
        assert abs(change) == pytest.approx(swing, rel=0.02)
        checked += 1
    assert checked >= 8


@pytest.mark.parametrize(
    ("model", "amplitude", "period"),
    [("hysteretic", 1.06, 10.0), ("nonlinear", 1.06, 10.0), ("hysteretic", 3.5, 15.0)],
)
def test_range_converged_in_dt(paper_tensioner, model, amplitude, period) -> None:
    """dt = 1 ms against 0.1 ms: the tension range changes by < 0.5 %."""
    coarse = _run(paper_tensioner, model, amplitude, period, dt=1e-3)
    fine = _run(paper_tensioner, model, amplitude, period, dt=1e-4)
    range_coarse = coarse["tension_max"] - coarse["tension_min"]
    range_fine = fine["tension_max"] - fine["tension_min"]
    assert range_coarse == pytest.approx(range_fine, rel=5e-3)


def test_event_values_remove_the_dt_dependence(paper_tensioner) -> None:
    """Without the stick-onset event values the every-step range under-reads at 1 ms.

    The step-only maximum is the constraint force just after the onset jump; the event
    value is the continuous-time limit, so its error with dt is an order of magnitude
    smaller (measured: step-only -0.23 %, with events -0.001 % against dt = 0.1 ms).
    """
    coarse = _run(paper_tensioner, "hysteretic", 1.06, 10.0, dt=1e-3)
    fine = _run(paper_tensioner, "hysteretic", 1.06, 10.0, dt=1e-4)
    exact = fine["tension_max"] - fine["tension_min"]
    with_events = coarse["tension_max"] - coarse["tension_min"]
    steps_only = coarse["step_tension_max"] - coarse["step_tension_min"]
    assert abs(with_events / exact - 1) < 0.1 * abs(steps_only / exact - 1)
