"""Riser-only loop with a driven top node (``bench/riser_driven.py``, the harness shared with
the MoorDyn benchmark; docs/validation.md#riser-and-moordyn).

- Zero motion: the static state is a rest state of the dynamic forces, so the tensions
  stay at the statics (to 1e-6 relative: the loop adds only round-off).
- A slow horizontal motion (a quarter period of 1600 s under a ramp of 400 s, so the top
  comes to rest at 5 m; the first lateral period is about 30 s) is quasi-static: the top
  angle equals that of the statics with the same top offset within 1 %. (A 400 s period
  is not slow enough: the drag of the lagging riser at about 0.05 m/s is some 7 % of the
  horizontal top reaction, and the angle is 3.6 % low; the drag falls with the square of
  the speed.)
- The compiled and the plain-Python loop agree to round-off.
- Against MoorDyn v2 (skipped when the package is not installed): the same line, same
  loads, 60 s; the steady ranges agree within the 2 % target (measured 0.1, 0.5, 0.02 %).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from tensim.case.riser_schema import RiserSection
from tensim.model.riser import build_riser
from tensim.physics.riser_statics import riser_statics

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
from riser_driven import TopMotion, driven_riser, run_driven

DEPTH = 1510.0  # [m] every node wet
TOP_TENSION = 6.17e6  # [N]
STIFFNESS = 3 * 70e3  # [N/m] tensioner's linear stiffness


@pytest.fixture(scope="module")
def model():
    section = RiserSection(grading="uniform", n_elements=60)
    return build_riser(section, DEPTH, 1025.0, 9.80665, STIFFNESS)


@pytest.fixture(scope="module")
def spring_setup(model):
    return driven_riser(model, TOP_TENSION, STIFFNESS, "spring")


@pytest.mark.parametrize("vertical", ["spring", "fixed"])
def test_static_state_is_preserved(model, spring_setup, vertical: str) -> None:
    setup = spring_setup if vertical == "spring" else driven_riser(model, TOP_TENSION, 0.0, "fixed")
    result = run_driven(setup, TopMotion(amplitude=0.0), 5.0)
    top, bottom = setup.tension[-1], setup.tension[0]
    assert np.max(np.abs(result["top_tension"] - top)) <= 1e-6 * top
    assert np.max(np.abs(result["bottom_tension"] - bottom)) <= 1e-6 * bottom
    assert np.max(np.abs(result["top_angle"])) < 1e-9


def test_slow_motion_gives_the_quasi_static_top_angle(model, spring_setup) -> None:
    motion = TopMotion(amplitude=5.0, period=1600.0, ramp=400.0)  # X = 5 m at rest, t = 400 s
    result = run_driven(spring_setup, motion, 400.0)
    x, z, _ = riser_statics(model, TOP_TENSION, 5.0)
    expected = math.atan2(x[-1] - x[-2], z[-1] - z[-2])
    assert result["top_angle"][-1] == pytest.approx(expected, rel=0.01)


def test_compiled_and_python_loops_agree(spring_setup) -> None:
    motion = TopMotion(amplitude=5.0, period=10.0, ramp=0.0)
    duration = 40 * spring_setup.dt
    compiled = run_driven(spring_setup, motion, duration)
    plain = run_driven(spring_setup, motion, duration, compiled=False)
    np.testing.assert_allclose(compiled.channels, plain.channels, rtol=1e-12, atol=1e-9)


def test_motion_velocity_is_the_derivative_of_the_offset() -> None:
    motion = TopMotion(amplitude=5.0, period=10.0, ramp=20.0)
    t = np.linspace(0.5, 30.0, 60)
    h = 1e-5
    numeric = (motion.offset(t + h) - motion.offset(t - h)) / (2 * h)
    np.testing.assert_allclose(motion.velocity(t), numeric, atol=1e-6)


def test_too_large_time_step_is_refused(model) -> None:
    with pytest.raises(ValueError, match=r"dt must be in \(0, .* s for this riser mesh"):
        driven_riser(model, TOP_TENSION, STIFFNESS, "spring", dt=0.05)


def test_agrees_with_moordyn(spring_setup) -> None:
    pytest.importorskip("moordyn", reason="moordyn (MoorDyn v2) is not installed")
    from riser_driven import run_moordyn

    motion = TopMotion(amplitude=5.0, period=10.0, ramp=20.0)
    duration = 60.0
    ours = run_driven(spring_setup, motion, duration)
    theirs, _ = run_moordyn(spring_setup, motion, duration)
    window_ours = ours.time >= duration - 20.0
    window_theirs = theirs.time >= duration - 20.0
    for name in ("top_tension", "bottom_tension", "top_angle"):
        a = np.ptp(ours[name][window_ours])
        b = np.ptp(theirs[name][window_theirs])
        assert a == pytest.approx(b, rel=0.02), name
