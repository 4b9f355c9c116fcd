"""The stick-onset sub-steps leave the riser's bending as the step resolves it.

See ``docs/theory.md#stick-onset-sub-steps``. The sub-steps redo a step in which a cylinder
sticks, for the end tensions at the onset; the bending moments are resolved by the step
itself, so sub-steps of any length must not change them. Reference: the same run without
sub-steps (``ONSET_SUBSTEP`` longer than the step).

Irregular seed 1 over 940-960 s holds a stick onset at 952.675 s. When the sub-steps spread
the top node's horizontal velocity change evenly while its displacement followed the
platform's step-end velocity, the top's position led its velocity; the implicit bending's
margin, a mass of the whole step, read that lead as an acceleration about ``(H / h) / 2``
times the step's, and the top element's stiff bending mode rang: the largest moment read
+37 % at 1 ms sub-steps of the 25 ms step, more at shorter ones. Tolerance 0.5 % (the
convergence target); sub-steps of 0.5 ms (50 per step) make the test the sharper.
"""

from __future__ import annotations

import pytest
from coupled_runs import CASES

import tensim
from tensim.model import time_step

WINDOW = ("waves.seed=1", "solver.duration=960", "output.transient=940")


def _moment(monkeypatch: pytest.MonkeyPatch, substep: float) -> tuple[float, float]:
    """(largest bending moment [N m], riser sub-step [s]) of the window with sub-steps of
    at most ``substep`` [s]."""
    monkeypatch.setattr(time_step, "ONSET_SUBSTEP", substep)
    summary = tensim.run(tensim.load_case(CASES / "irregular.yaml", overrides=list(WINDOW))).summary
    return float(summary["riser_bending_moment_max"]), float(summary["solver_inner_dt"])


def test_substeps_do_not_change_the_bending_moment(monkeypatch):
    without, step = _moment(monkeypatch, 1.0)
    with_substeps, inner = _moment(monkeypatch, 5e-4)
    assert inner == pytest.approx(5e-4) and step == pytest.approx(time_step.IMEX_ACCURACY_STEP)
    assert with_substeps == pytest.approx(without, rel=0.005)
