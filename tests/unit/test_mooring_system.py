"""Spread-mooring assembly: symmetry, rotation convention, moments, derived outputs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.physics.mooring import rotation_matrix


def test_zero_net_horizontal_force_and_moment_at_zero_offset(hysy981_mooring):
    load = hysy981_mooring.static_force()
    vertical = -load[2]
    assert vertical == pytest.approx(8 * 1110e3, rel=1e-3)  # 8 x V_fair (1110 kN per line)
    # 8 equal lines at 45 deg: everything else cancels to round-off of 1e6 N forces
    assert np.all(np.abs(load[[0, 1, 5]]) < 1e-6 * vertical)
    assert np.all(np.abs(load[[3, 4]]) < 1e-6 * vertical * 50.0)


def test_surge_and_sway_stiffness_equal(hysy981_mooring):
    stiffness = hysy981_mooring.stiffness()
    assert stiffness[1, 1] == pytest.approx(stiffness[0, 0], rel=0.01)
    assert stiffness[4, 4] == pytest.approx(stiffness[3, 3], rel=0.01)
    assert stiffness[2, 2] > 0.4e6  # vertical stiffness of the taut lines: 0.535 MN/m
    assert np.allclose(stiffness, stiffness.T, rtol=0, atol=1e-6 * np.abs(stiffness).max())


def test_offset_direction_gives_restoring_force(hysy981_mooring):
    for azimuth in np.radians([0.0, 30.0, 45.0, 200.0]):
        x = np.array([10 * math.cos(azimuth), 10 * math.sin(azimuth), 0, 0, 0, 0])
        load = hysy981_mooring.static_force(x)
        assert np.dot(load[:2], x[:2]) < 0
        # the restoring force of a 4-fold symmetric spread is nearly isotropic
        assert np.hypot(*load[:2]) == pytest.approx(
            hysy981_mooring.static_force(np.array([10.0, 0, 0, 0, 0, 0]))[0] * -1, rel=0.03
        )


def test_rotation_matrix_convention():
    roll, pitch, yaw = 0.1, -0.2, 0.3
    rx = np.array(
        [[1, 0, 0], [0, math.cos(roll), -math.sin(roll)], [0, math.sin(roll), math.cos(roll)]]
    )
    ry = np.array(
        [[math.cos(pitch), 0, math.sin(pitch)], [0, 1, 0], [-math.sin(pitch), 0, math.cos(pitch)]]
    )
    rz = np.array(
        [[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]]
    )
    r = rotation_matrix(roll, pitch, yaw)
    assert np.allclose(r, rz @ ry @ rx, atol=1e-15)
    assert np.allclose(r @ r.T, np.eye(3), atol=1e-15)
    # positive pitch turns the bow (+x) down: right-handed about +y
    assert (rotation_matrix(0, 0.1, 0) @ [1, 0, 0])[2] < 0


def test_moment_is_arm_cross_force(hysy981_mooring):
    """Moment about the body origin = sum (R r_i) x F_i, and the arms move rigidly."""
    x = np.array([4.0, -2.0, 0.5, 0.01, -0.01, 0.02])
    step = 1e-5
    dx = np.zeros(6)
    dx[5] = step
    arms = hysy981_mooring.geometry(x)[3]
    horizontal, vertical = hysy981_mooring.line_forces(x)
    units = hysy981_mooring.geometry(x)[2]
    forces = np.column_stack([horizontal[:, None] * units, -vertical])
    moment = np.cross(arms, forces).sum(axis=0)
    assert np.allclose(hysy981_mooring.static_force(x)[3:], moment, rtol=1e-12, atol=1e-3)
    # a pure yaw about the origin moves every fairlead by ez x arm: the work rate is M_z
    moved = (hysy981_mooring.geometry(x + dx)[3] - hysy981_mooring.geometry(x - dx)[3]) / (2 * step)
    assert np.allclose(moved, np.cross([0, 0, 1], arms), atol=1e-6)


def test_tensions_uplift_and_utilisation(hysy981_mooring):
    zero = np.zeros(6)
    assert np.allclose(hysy981_mooring.fairlead_tensions(zero), 1.5e6, rtol=1e-5)
    assert np.allclose(hysy981_mooring.anchor_uplift(zero), 848.2e3, rtol=1e-3)
    # the largest utilisation is the polyester's top: 1.5 MN less the upper wire's weight
    upper_wire = hysy981_mooring.line_types[0].segments[-1]
    horizontal, vertical = hysy981_mooring.line_forces(zero)
    poly_top = math.hypot(horizontal[0], vertical[0] - upper_wire.submerged_weight * 90.0)
    assert np.allclose(hysy981_mooring.utilisation(zero), poly_top / 1.0e7, rtol=1e-9)
    surge = np.array([20.0, 0, 0, 0, 0, 0])
    tensions = hysy981_mooring.fairlead_tensions(surge)
    # surge towards the anchors of lines 1 and 8 (azimuths 22.5, 337.5 deg) slackens them;
    # lines 4 and 5 (157.5, 202.5 deg) take the load; mirror lines stay equal
    assert tensions[0] < 1.5e6 < tensions[3]
    assert tensions[0] == pytest.approx(tensions[7], rel=1e-12)
    assert tensions[3] == pytest.approx(tensions[4], rel=1e-12)
