"""The force-model interface the solver sums over (DESIGN rule 1).

A rigid-body force model returns the generalised force on the platform, in the global
frame, about the platform reference point (the body origin: centre of the waterplane at
the mean free surface), as a ``(6,)`` array ``[Fx, Fy, Fz, Mx, My, Mz]`` in N and N m,
given the time ``t`` [s] and the platform's displacement ``x`` and velocity ``v``, each
``(6,)``: ``[surge, sway, heave, roll, pitch, yaw]`` in m and rad (small-angle rotations
about the reference point), and their rates.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

#: The platform's six degrees of freedom, 0-based, in the order of every (6,) array.
DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


class BodyForce(Protocol):
    """A load on the platform: ``force(t, x, v) -> (6,)`` [N, N m]."""

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray: ...
