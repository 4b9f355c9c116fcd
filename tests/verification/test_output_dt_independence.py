"""Summary statistics do not depend on the output sampling ``output.dt`` (docs/theory.md#statistics:
statistics on every accepted solver step, never on the stored samples).

Irregular sea, seed 2, hysteretic, the paper's 1000 s run (statistics over 800-1000 s),
stored every 0.1 s and every 0.5 s: the tension and stroke ranges, the riser stress, the
bending moment, the flex-joint angle and the mooring tension maxima agree within 0.1 %.
Sampling at 0.5 s would under-read a tension range by several per cent (up to
6 % at 0.1 s), so the check can fail. The 0.1 s run is the default-suite paper run of
``tests/validation/test_coupled_paper.py`` (shared in-process cache).

The bending-moment and von Mises stress maxima are taken on every solver step too (the
kernel's envelopes), so they agree as the tension range does.
"""

from __future__ import annotations

import numpy as np
import pytest
from coupled_runs import coupled_run, paper_run

TOLERANCE = 1e-3  # brief: within 0.1 %
SEED = 2

KEYS = [
    "tension_range",
    "tension_min",
    "tension_max",
    "stroke_range",
    "riser_stress_max",
    "riser_bending_moment_max",
    "flex_joint_angle_max",
    "mooring_tension_max",
]


@pytest.fixture(scope="module")
def pair():
    fine = paper_run("irregular", "hysteretic", SEED)
    coarse = coupled_run(
        "irregular", "tensioner.model=hysteretic", f"waves.seed={SEED}", "output.dt=0.5"
    )
    assert fine.time[1] - fine.time[0] == pytest.approx(0.1)
    assert coarse.time[1] - coarse.time[0] == pytest.approx(0.5)
    return fine.summary, coarse.summary, fine


@pytest.mark.parametrize("key", KEYS)
def test_statistic_does_not_depend_on_output_dt(pair, key):
    fine, coarse, _ = pair
    difference = (coarse[key] - fine[key]) / abs(fine[key])
    print(f"{key}: 0.1 s {fine[key]:.6g}, 0.5 s {coarse[key]:.6g}, difference {difference:+.2e}")
    assert abs(difference) < TOLERANCE


def test_samples_alone_would_under_read_the_range(pair):
    """The check has teeth: the 0.1 s samples' own tension range is below the summary's."""
    fine, _, result = pair
    keep = result.time >= 800.0
    sampled = np.ptp(result["tension"][keep])
    print(f"sampled range {sampled:.6g} N, every-step range {fine['tension_range']:.6g} N")
    assert sampled < (1.0 - TOLERANCE) * fine["tension_range"]
