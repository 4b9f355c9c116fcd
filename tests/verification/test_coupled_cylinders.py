"""Cylinders off the moonpool axis (``tensioner.cylinder_radius``): each its own stroke.

Checks on regular waves 1 with the three cylinders on a 5 m circle: each cylinder's stroke
differs from the centre stroke by the platform's rotation times its lever arm (small-angle
kinematics, exact to rounding), the cylinder on the wave axis strokes most in head seas
(pitch), the energy balance still closes (target 2 %), and with radius 0 the per-cylinder
strokes all equal the centre stroke.
"""

from __future__ import annotations

import numpy as np
import pytest
from coupled_runs import SHORT

import tensim


@pytest.fixture(scope="module")
def offset_run(cases_dir):
    case = tensim.load_case(cases_dir / "regular1.yaml", [*SHORT, "tensioner.cylinder_radius=5"])
    return tensim.run(case)


def test_strokes_follow_the_platform_rotation(offset_run):
    r = offset_run
    strokes = r["cylinder_stroke"]
    azimuth = 2 * np.pi * np.arange(3) / 3
    x, y = 5 * np.cos(azimuth), 5 * np.sin(azimuth)
    expected = r["stroke"][:, None] + r["roll"][:, None] * y - r["pitch"][:, None] * x
    np.testing.assert_allclose(strokes, expected, atol=1e-9)
    keep = r.time >= 200
    ranges = np.ptp(strokes[keep], axis=0)
    assert ranges[0] > ranges[1] * 1.1  # the cylinder at +x feels the pitch most
    assert ranges[1] == pytest.approx(ranges[2], rel=1e-3)  # symmetric pair at +-120 deg


def test_energy_balance_with_offset_cylinders(offset_run):
    s = offset_run.summary
    net = (
        s["work_excitation"]
        + s["work_radiation"]
        + s["work_hull_drag"]
        + s["work_riser_hydro"]
        - s["work_structural_damping"]
        - s["work_friction"]
    )
    assert abs(net) < 0.02 * s["work_excitation"]


def test_radius_zero_gives_one_stroke(cases_dir):
    r = tensim.run(
        tensim.load_case(cases_dir / "regular1.yaml", ["solver.duration=30", "output.transient=0"])
    )
    np.testing.assert_allclose(
        r["cylinder_stroke"], np.repeat(r["stroke"][:, None], 3, 1), atol=1e-12
    )


def test_tension_channel_is_the_sum_of_its_parts(offset_run):
    """tension = hydraulic_force + end_stop_force + the three friction parts, every sample
    (stuck samples split the constraint force between the rest parts)."""
    r = offset_run
    parts = r["friction_stribeck"] + r["friction_viscous"] + r["friction_pressure"]
    np.testing.assert_allclose(
        r["tension"], r["hydraulic_force"] + r["end_stop_force"] + parts, rtol=0, atol=1e-6
    )
    assert np.any(r["friction_viscous"] != 0) and np.any(r["friction_stribeck"] != 0)
