"""The imex default against the reference scheme in an irregular sea (irregular seed 1).

See ``docs/theory.md#coupled-integrator``. The shipped irregular case (P-M Hs 5 m, Tz 10 s,
seed 1, 1000 s, statistics over the paper's 800-1000 s) run with the default ``imex``
(20 ms) and with ``symplectic_euler`` at its own automatic step (2.33 ms, shown converged in
its step on regular waves by ``tests/verification/test_coupled_convergence.py``): tension
extremes and range, stroke range, riser top- and bottom-tension ranges, the maximum bending
moment and the flex-joint angle agree within 0.5 %. Not slow: the two runs take about 10 s.

The riser top-tension range (the extremes of the top element's tension, a difference of two
numbers 6.6 times larger) is the most step-sensitive figure in irregular waves (measured):
over 800-1000 s imex is -0.10 % off the reference, but halving either step moves it (imex
20 -> 10 ms: -0.66 %; reference 2.33 -> 1.16 ms: -0.38 %, towards imex at 5-10 ms), and
over 200-400 s imex is -0.55 % off.
"""

from __future__ import annotations

import pytest
from coupled_runs import coupled_run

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
