"""The bending springs' implicit part in the imex step (docs/theory.md#coupled-integrator).

The bending moments ``M_i = k_i theta_i + c_i dtheta_i/dt`` are evaluated explicitly at the
predicted mid-step state ``r_p = r_n + (H/2) v_n`` with the velocities ``v_n``
(:func:`tensim.solver.imex_riser.slow_riser_loads`). Their increment over the step is
implicit through the constant lateral operator of the near-vertical riser::

    theta_i ~ x_{i-1} / l_{i-1} - (1/l_{i-1} + 1/l_i) x_i + x_{i+1} / l_i   (+ const)
    K_b = G^T diag(k) G,  C_b = G^T diag(c) G   (pentadiagonal, on the lateral x only)
    F_b(r_mid, v_mid) ~ F_b(r_p, v_n) - A_b dv / H,   A_b = (H/2) C_b + (H^2/4) K_b

(``G`` from the rest lengths), so the step matrix of :mod:`tensim.solver.imex_axial`
becomes ``M + A_ax + A_b``: the trapezoidal rule for the bending springs, unconditionally
stable without numerical damping, and the step no longer set by the shortest element. The
explicit remainder ``F_b - (-K_b x)`` is small: the actual lateral stiffness is below
``K_b`` by the stretch (about 1e-3) and the inclination squared. The top node's horizontal
motion is prescribed: its known mid-step shift enters the right side
(:func:`add_known_top_motion`).
"""

from __future__ import annotations

import numpy as np
from numba import njit


def lateral_bending_bands(rest_length: np.ndarray, springs: np.ndarray) -> np.ndarray:
    """Bands ``B[i, k] = (G^T diag(springs) G)[i, i + k]`` (k = 0, 1, 2), (N+1, 3), of the
    lateral operator of rotational springs ``springs`` (N+1,) [N m/rad] (or dashpots
    [N m s/rad]) on node displacements [m] (module docstring): [N/m] (or [N s/m])."""
    n = rest_length.size
    grad = np.zeros((n + 1, n + 1))
    inverse = 1.0 / rest_length
    for i in range(n + 1):
        if i > 0:
            grad[i, i - 1] += inverse[i - 1]
            grad[i, i] -= inverse[i - 1]
        if i < n:
            grad[i, i] -= inverse[i]
            grad[i, i + 1] += inverse[i]
    dense = grad.T @ (springs[:, None] * grad)
    bands = np.zeros((n + 1, 3))
    for k in range(3):
        bands[: n + 1 - k, k] = np.diagonal(dense, k)
    return bands


@njit(cache=True, error_model="numpy")
def add_known_top_motion(h, stiffness, damping, vx_top, top_dx, top_dvx, rhs_x):
    """The bending terms of the top node's prescribed horizontal motion subtracted from
    ``rhs_x`` (N+1,) [N s]: ``H (K_b e_N (top_dx - H vx_top) / 2 + C_b e_N top_dvx / 2)``,
    its mid-step shift from the predicted state (``vx_top`` [m/s] the top node's horizontal
    velocity at the start of the step, ``top_dx`` [m] / ``top_dvx`` [m/s] its prescribed
    displacement and velocity change); ``stiffness``, ``damping`` (N+1, 3): the bands of
    ``K_b`` [N/m] and ``C_b`` [N s/m] (:func:`lateral_bending_bands`)."""
    n = rhs_x.size - 1
    shift = 0.5 * (top_dx - h * vx_top)
    for i in range(max(n - 2, 0), n):
        k = n - i
        rhs_x[i] -= h * (stiffness[i, k] * shift + damping[i, k] * 0.5 * top_dvx)
