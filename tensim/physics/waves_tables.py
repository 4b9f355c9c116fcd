"""Kinematics tables of long records (docs/theory.md#hydrodynamic-loads): the ramped fluid
velocity and acceleration of a :class:`~tensim.physics.waves.WaveField` at fixed points on a
time grid, built point by point (:meth:`WaveField.point_series`) in blocks of samples, so a
table needs little more memory than itself; stored in the caller's precision (rounded from
double).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from tensim.physics.waves import WaveField, ramp_factor

#: Samples per block when long records of kinematics are built (bounds the temporaries).
KINEMATICS_BLOCK = 16384


def _sample(
    field_: WaveField,
    t0: float,
    dt: float,
    n: int,
    points: np.ndarray,
    quantity: str,
    needed: np.ndarray | None,
    store: Callable[[slice, np.ndarray, np.ndarray], None],
) -> None:
    """Ramped series of ``quantity`` on ``t0 + dt * arange(n)`` handed to
    ``store(samples, rows, series (count, q))`` point by point, in blocks of
    :data:`KINEMATICS_BLOCK` samples (see :func:`sampled_kinematics`)."""
    if field_.components.size == 0:
        return
    for start in range(0, n, KINEMATICS_BLOCK):
        count = min(KINEMATICS_BLOCK, n - start)
        ramp = ramp_factor(t0 + dt * (start + np.arange(count)), field_.ramp_duration)
        block = slice(start, start + count)
        for rows, series, _ in field_.point_series(
            t0 + start * dt, dt, count, points, quantity, needed
        ):
            store(block, rows, series * ramp[:, None])


def sampled_kinematics(
    field_: WaveField,
    t0: float,
    dt: float,
    n: int,
    points: np.ndarray,
    acceleration: bool = True,
    dtype: npt.DTypeLike = np.float64,
    needed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Ramped :meth:`WaveField.kinematics` (n, m, 3) on ``t0 + dt * arange(n)``, built point
    by point in blocks of :data:`KINEMATICS_BLOCK` samples, so a 3-hour record needs little
    more memory than its result (of ``dtype``, rounded from double); ``acceleration=False``
    evaluates and keeps only the velocity; ``needed`` (m, 3) bool: the components each
    point needs (the others are zero and, in a stretched sea, not evaluated)."""
    points = np.atleast_2d(np.asarray(points, dtype=float))
    m = points.shape[0]
    velocity: np.ndarray = np.zeros((n, m, 3), dtype=dtype)
    accel: np.ndarray | None = np.zeros((n, m, 3), dtype=dtype) if acceleration else None

    def store(samples: slice, rows: np.ndarray, series: np.ndarray) -> None:
        velocity[samples, rows] = series[:, None, :3]
        if accel is not None:
            accel[samples, rows] = series[:, None, 3:]

    quantity = "kinematics" if acceleration else "velocity"
    _sample(field_, t0, dt, n, points, quantity, needed, store)
    if needed is not None:
        velocity[:, ~needed] = 0.0
        if accel is not None:
            accel[:, ~needed] = 0.0
    return velocity, accel


def plane_kinematics(
    field_: WaveField,
    t0: float,
    dt: float,
    n: int,
    points: np.ndarray,
    direction: np.ndarray,
    dtype: npt.DTypeLike = np.float64,
) -> np.ndarray:
    """Ramped kinematics in the vertical plane of the horizontal unit vector ``direction``
    (2,): (n, m, 4) of ``dtype`` [u.d, w, du/dt.d, dw/dt] [m/s, m/s2] at points (m, 3) on
    ``t0 + dt * arange(n)`` (as :func:`sampled_kinematics`)."""
    points = np.atleast_2d(np.asarray(points, dtype=float))
    out = np.zeros((n, points.shape[0], 4), dtype=dtype)
    d0, d1 = float(direction[0]), float(direction[1])

    def store(samples: slice, rows: np.ndarray, series: np.ndarray) -> None:
        plane = np.column_stack(
            [
                series[:, 0] * d0 + series[:, 1] * d1,
                series[:, 2],
                series[:, 3] * d0 + series[:, 4] * d1,
                series[:, 5],
            ]
        )
        out[samples, rows] = plane[:, None, :]

    _sample(field_, t0, dt, n, points, "kinematics", None, store)
    return out
