"""Current profiles: uniform and power law (tensim.physics.current)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.physics.current import CurrentProfile, current_velocity


def test_uniform_current_everywhere_in_the_column() -> None:
    z = np.array([2.0, 0.0, -700.0, -1500.0])
    velocity = current_velocity(z, 1.2, math.radians(90.0), 0.0, 1500.0)
    np.testing.assert_allclose(velocity[:, 1], 1.2)
    np.testing.assert_allclose(velocity[:, [0, 2]], 0.0, atol=1e-15)


def test_power_law_profile() -> None:
    # One-seventh law, U0 = 1 m/s, d = 100 m: U(-50) = 0.5^(1/7) = 0.905724 m/s.
    profile = CurrentProfile(1.0, 0.0, 1.0 / 7.0, 100.0)
    speed = profile.velocity(np.array([3.0, 0.0, -50.0, -100.0, -120.0]))[:, 0]
    np.testing.assert_allclose(speed, [1.0, 1.0, 0.5 ** (1 / 7), 0.0, 0.0], rtol=1e-12)


def test_bad_current_parameters() -> None:
    with pytest.raises(ValueError, match=r"0 <= exponent <= 1 .*got 1.0 m/s, 2.0, 100.0 m"):
        current_velocity(np.zeros(1), 1.0, 0.0, 2.0, 100.0)
