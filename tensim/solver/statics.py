"""Static equilibrium of the platform under hydrostatics, gravity, moorings and steady loads.

The platform's displacement ``x = [surge, sway, heave, roll, pitch, yaw]`` (m, rad) about
the body origin (waterplane centre at the mean surface) solves the static balance

    R(x) = B0 + W0 + F_const - C x + sum_k F_k(x) = 0                          (1)

with ``C`` the 6x6 linear hydrostatic restoring matrix about the body origin (WAMIT
``.hst`` convention: it includes the gravity terms of the mass, so ``-C x`` is the change of
buoyancy plus weight moments with displacement), ``B0`` the buoyancy load at zero offset
(``[0, 0, rho g V, rho g V y_b, -rho g V x_b, 0]``), ``W0`` the weight at zero offset
(``[0, 0, -m g, -m g y_g, m g x_g, 0]``), ``F_const`` position-independent loads (the riser
tensioner's vertical pull, a steady wind or current load) and ``F_k`` position-dependent
force models such as the mooring (:class:`~tensim.physics.base.BodyForce`, evaluated at
zero velocity). Every load is in the global frame, moments about the body origin [N, N m].

(1) is solved by Newton's method with the Jacobian ``-C + sum_k dF_k/dx`` (a model's own
``stiffness(x)`` when it has one, else central differences) and step halving when the
residual does not decrease.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

import numpy as np

from tensim.errors import RunError
from tensim.physics.base import DOF_NAMES, BodyForce

LOG = logging.getLogger(__name__)

#: Convergence: Newton step below 1e-9 m (translations) / 1e-9 rad (rotations).
STEP_TOLERANCE = 1.0e-9
#: Convergence: each residual force below 1e-9 of the largest constant load, at least 1e-3 N.
RELATIVE_RESIDUAL = 1.0e-9
MAX_ITERATIONS = 60
_FD_STEPS = np.array([1.0e-3, 1.0e-3, 1.0e-3, 1.0e-5, 1.0e-5, 1.0e-5])


def _model_stiffness(model: BodyForce, x: np.ndarray) -> np.ndarray:
    """``-dF/dx`` of one model (its ``stiffness`` method, or central differences)."""
    stiffness = getattr(model, "stiffness", None)
    if callable(stiffness):
        return np.asarray(stiffness(x), dtype=float)
    result = np.empty((6, 6))
    zero = np.zeros(6)
    for j in range(6):
        dx = np.zeros(6)
        dx[j] = _FD_STEPS[j]
        df = model.force(0.0, x + dx, zero) - model.force(0.0, x - dx, zero)
        result[:, j] = -df / (2.0 * _FD_STEPS[j])
    return result


def equilibrium_residual(
    x: np.ndarray,
    hydrostatic_stiffness: np.ndarray,
    constant: np.ndarray,
    models: Sequence[BodyForce],
) -> np.ndarray:
    """Net static load ``R(x)`` of Eq. (1) [N, N m]; ``constant = B0 + W0 + F_const``."""
    zero = np.zeros(6)
    total = constant - hydrostatic_stiffness @ x
    for model in models:
        total = total + model.force(0.0, x, zero)
    return total


def solve_platform_equilibrium(
    hydrostatic_stiffness: np.ndarray,
    buoyancy: np.ndarray,
    weight: np.ndarray,
    models: Sequence[BodyForce],
    constant_loads: np.ndarray,
    x0: np.ndarray | None = None,
) -> np.ndarray:
    """Static displacement ``x`` (6,) [m, rad] solving Eq. (1) of this module.

    Args:
        hydrostatic_stiffness: ``C`` (6, 6) about the body origin [N/m, N, N m/rad].
        buoyancy: ``B0`` (6,) buoyancy load at zero offset [N, N m].
        weight: ``W0`` (6,) gravity load at zero offset [N, N m] (negative heave force).
        models: position-dependent loads (e.g. the :class:`MooringSystem`).
        constant_loads: ``F_const`` (6,) steady loads, e.g. the tensioner's ``[0, 0, -T,
            ...]`` at its connection point [N, N m].
        x0: starting displacement (default zero).

    Raises RunError when a degree of freedom has no restoring stiffness (e.g. surge without
    moorings) or Newton's method does not converge.
    """
    stiffness_c = np.asarray(hydrostatic_stiffness, dtype=float)
    constant = (
        np.asarray(buoyancy, dtype=float)
        + np.asarray(weight, dtype=float)
        + np.asarray(constant_loads, dtype=float)
    )
    x = np.zeros(6) if x0 is None else np.array(x0, dtype=float)
    scale = max(float(np.max(np.abs(constant))), 1.0)
    tolerance = max(RELATIVE_RESIDUAL * scale, 1.0e-3)
    residual = equilibrium_residual(x, stiffness_c, constant, models)
    for iteration in range(1, MAX_ITERATIONS + 1):
        stiffness = stiffness_c + sum(
            (_model_stiffness(m, x) for m in models), start=np.zeros((6, 6))
        )
        _check_restoring(stiffness)
        step = np.linalg.solve(stiffness, residual)
        norm = float(np.linalg.norm(residual))
        factor = 1.0
        while True:
            trial = x + factor * step
            trial_residual = equilibrium_residual(trial, stiffness_c, constant, models)
            if np.linalg.norm(trial_residual) < norm or factor < 1.0e-3:
                break
            factor *= 0.5
        x, residual = trial, trial_residual
        if np.max(np.abs(factor * step)) < STEP_TOLERANCE or np.max(np.abs(residual)) < tolerance:
            LOG.info(
                "static equilibrium in %d Newton iterations: %s (residual %.3g)",
                iteration,
                np.array2string(x, precision=6),
                float(np.max(np.abs(residual))),
            )
            return x
    raise RunError(
        f"platform static equilibrium not found in {MAX_ITERATIONS} Newton iterations "
        f"(largest residual {float(np.max(np.abs(residual))):.4g} N or N m)",
        state=", ".join(f"{n} {v:.4g}" for n, v in zip(DOF_NAMES, x, strict=True)),
    )


def _check_restoring(stiffness: np.ndarray) -> None:
    diagonal = np.diag(stiffness)
    scale = float(np.max(np.abs(stiffness)))
    for j, value in enumerate(diagonal):
        if value <= 1.0e-12 * scale:
            raise RunError(
                f"platform statics: no restoring stiffness in {DOF_NAMES[j]} (got "
                f"{value:.4g}); a free-floating platform needs moorings for surge, sway and yaw"
            )
