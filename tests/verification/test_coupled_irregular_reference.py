"""The imex default against the reference scheme in an irregular sea (irregular seed 1).

See ``docs/theory.md#coupled-integrator``. The shipped irregular case (P-M Hs 5 m, Tz 10 s,
seed 1, 1000 s, statistics over the paper's 800-1000 s) run with the default ``imex``
(25 ms) and with ``symplectic_euler`` at its own automatic step (0.143 ms, shown converged in
its step on regular waves by ``tests/verification/test_coupled_convergence.py``): tension
extremes and range, stroke range, riser top- and bottom-tension ranges, the maximum bending
moment and the flex-joint angle agree within 0.5 %. Slow: the reference run takes about
3 minutes (the explicit bending dashpots of the 1.3 m top elements set its step).

The riser's end-tension extremes at stick onsets come from the step redone in 1 ms riser
sub-steps (docs/theory.md#stick-onset-sub-steps): without them a 20 ms step read the
top-tension range 0.87 % low, as it cannot resolve the cusp of the top tension where the
ring sticks (the dashpots' stress of the ring's change of acceleration).
"""

from __future__ import annotations

import pytest
from coupled_runs import coupled_run

pytestmark = pytest.mark.slow

TOLERANCE = 0.005  # < 0.5 %
WINDOW = ("waves.seed=1",)  # the shipped 1000 s run, statistics over 800-1000 s
REFERENCE = "solver.integrator=symplectic_euler"


def _quantities(*overrides: str) -> dict[str, float]:
    s = coupled_run("irregular", *WINDOW, *overrides).summary
    return {
        "tension_min": float(s["tension_min"]),
        "tension_max": float(s["tension_max"]),
        "tension_range": float(s["tension_range"]),
        "stroke_range": float(s["stroke_range"]),
        "top_tension_range": float(s["riser_top_tension_max"] - s["riser_top_tension_min"]),
        "bottom_tension_range": float(
            s["riser_bottom_tension_max"] - s["riser_bottom_tension_min"]
        ),
        "riser_bending_moment_max": float(s["riser_bending_moment_max"]),
        "flex_joint_angle_max": float(s["flex_joint_angle_max"]),
    }


QUANTITIES = tuple(
    (
        "tension_min",
        "tension_max",
        "tension_range",
        "stroke_range",
        "top_tension_range",
        "bottom_tension_range",
        "riser_bending_moment_max",
        "flex_joint_angle_max",
    )
)


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_imex_agrees_with_the_reference_in_irregular_waves(quantity, record_property):
    imex = _quantities()[quantity]
    reference = _quantities(REFERENCE)[quantity]
    value = imex / reference - 1
    record_property(f"irregular_imex_vs_reference_{quantity}", value)
    print(f"irregular seed 1: {quantity} reference {reference:.6g}, imex {imex:.6g} ({value:+.3%})")
    assert abs(value) < TOLERANCE
