"""Current profile on Morison members: uniform or power law (DNV-RP-C205 Sec. 4.1.4), SI units.

    U(z) = U0 ((z + d) / d)^alpha      for -d <= z <= 0

with ``U0`` the surface speed [m/s], ``d`` the water depth [m] and ``alpha`` the exponent
(0: uniform; 1/7 is the classic tidal profile). Above the mean surface (inside a wave crest)
the surface value is used; at and below the seabed the speed is 0 (``alpha > 0``) or ``U0``
(uniform). The current flows horizontally towards ``heading`` [rad] (0 = +x).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def current_velocity(
    z: np.ndarray, surface_speed: float, heading: float, exponent: float, depth: float
) -> np.ndarray:
    """Current velocity (m, 3) [m/s] at heights z (m,) [m] (z up from the mean surface).

    surface_speed U0 [m/s] >= 0, heading [rad], exponent alpha in [0, 1], depth d [m] > 0
    (``inf``: uniform at any depth).
    """
    z = np.atleast_1d(np.asarray(z, dtype=float))
    if surface_speed < 0.0 or not 0.0 <= exponent <= 1.0 or not depth > 0.0:
        raise ValueError(
            "need surface_speed >= 0, 0 <= exponent <= 1 and depth > 0 "
            f"(got {surface_speed} m/s, {exponent}, {depth} m)"
        )
    if exponent == 0.0 or math.isinf(depth):
        speed = np.full(z.shape, surface_speed)
    else:
        height = np.clip((np.minimum(z, 0.0) + depth) / depth, 0.0, 1.0)
        speed = surface_speed * height**exponent
    out = np.zeros((*z.shape, 3))
    out[..., 0] = speed * math.cos(heading)
    out[..., 1] = speed * math.sin(heading)
    return out


@dataclass(frozen=True)
class CurrentProfile:
    """Parameters of :func:`current_velocity`: U0 [m/s], heading [rad], exponent, depth [m]."""

    surface_speed: float
    heading: float
    exponent: float
    depth: float

    def velocity(self, z: np.ndarray) -> np.ndarray:
        """(m, 3) current velocity [m/s] at heights z [m]."""
        return current_velocity(z, self.surface_speed, self.heading, self.exponent, self.depth)
