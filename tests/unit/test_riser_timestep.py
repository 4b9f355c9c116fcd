"""The riser's explicit time-step limit against its eigenvalues (docs/theory.md#time-step-rule).

``stable_time_step`` bounds the highest frequency by Gershgorin, so it must lie at or
below ``2 / w_max`` of the linearised model (undamped) and not far below (within 10 %:
the bound is tight for the axial chain); a symplectic-Euler run of the linearised riser
just below ``2 / w_max`` stays bounded and just above it grows (growth factor about 1.5
per step at 1.02 x the limit).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.case.riser_schema import RiserSection
from tensim.model.riser import build_riser
from tensim.physics.riser_statics import (
    linearise,
    riser_modes,
    riser_statics,
    stable_time_step,
)

RHO, G, DEPTH = 1025.0, 9.80665, 1500.0
K_TOP = 2.1e5  # [N/m] about 3 cylinders' gas stiffness at s0


def _state(**fields):
    model = build_riser(RiserSection(**fields), DEPTH, RHO, G, top_stiffness=K_TOP)
    x, z, _ = riser_statics(model, 6.17e6)
    return model, x, z


@pytest.fixture(scope="module", params=[("graded", 60), ("uniform", 40)])
def undamped(request):
    grading, n = request.param
    return _state(grading=grading, n_elements=n, damping_ratio=0.0)


def test_limit_is_safe_and_tight(undamped) -> None:
    model, x, z = undamped
    omega_max = riser_modes(model, x, z, K_TOP).omega.max()
    limit = stable_time_step(model)
    assert limit <= 2.0 / omega_max
    assert limit >= 0.9 * 2.0 / omega_max


def _symplectic_growth(model, x, z, dt: float, steps: int = 400) -> float:
    stiffness, _, mass = linearise(model, x, z)
    stiffness[-1, -1] += K_TOP
    free = np.ones(stiffness.shape[0], dtype=bool)
    free[[0, 1, stiffness.shape[0] - 2]] = False
    k = stiffness[np.ix_(free, free)]
    acceleration = -np.linalg.solve(mass[np.ix_(free, free)], k)
    q = np.random.default_rng(1).normal(size=k.shape[0]) * 1e-3
    v = np.zeros_like(q)
    start = np.linalg.norm(q)
    for _ in range(steps):
        v += dt * (acceleration @ q)
        q += dt * v
    return float(np.linalg.norm(q) / start)


def test_symplectic_euler_is_stable_below_and_unstable_above(undamped) -> None:
    model, x, z = undamped
    omega_max = riser_modes(model, x, z, K_TOP).omega.max()
    assert _symplectic_growth(model, x, z, 0.98 * 2 / omega_max) < 20.0
    assert _symplectic_growth(model, x, z, 1.02 * 2 / omega_max) > 1e6


def test_damped_limit_follows_the_overdamped_highest_mode() -> None:
    """With beta K damping: dt <= (2/w)(sqrt(1 + zeta^2) - zeta), zeta = beta w / 2."""
    model, x, z = _state(grading="graded", n_elements=60)
    omega_max = riser_modes(model, x, z, K_TOP).omega.max()
    zeta = 0.5 * model.rayleigh_beta * omega_max
    exact = 2 / omega_max * (math.sqrt(1 + zeta**2) - zeta)
    limit = stable_time_step(model)
    assert exact * 0.9 <= limit <= exact
    assert stable_time_step(model, implicit_damping=True) <= 2 / omega_max
    assert zeta > 1.0  # the highest modes are overdamped at 1 % on the first axial mode
