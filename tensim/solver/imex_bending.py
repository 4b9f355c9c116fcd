"""The bending springs' implicit part in the imex step (docs/theory.md#coupled-integrator).

The bending moments ``M_i = k_i theta_i + c_i dtheta_i/dt`` are evaluated explicitly at the
predicted mid-step state ``r_p = r_n + (H/2) v_n`` with the velocities ``v_n``
(:func:`tensim.solver.imex_riser.slow_riser_loads`). Their increment over the step is
implicit through a constant operator, that of the vertical riser::

    theta_i ~ x_{i-1} / l_{i-1} - (1/l_{i-1} + 1/l_i) x_i + x_{i+1} / l_i   (+ const)
    K_b = G^T diag(k) G,  C_b = G^T diag(c) G   (pentadiagonal; G from the rest lengths)
    F_b(r_mid, v_mid) ~ F_b(r_p, v_n) - A_b dv / H,   A_b = (H/2) C_b + (H^2/4) K_b

applied as ``(1 + m) A_b`` on the lateral and ``m A_b`` on the vertical displacements (``m =
BENDING_MARGIN``), so the step matrix of :mod:`tensim.solver.imex_axial` becomes ``M + A_ax
+ A_b'``. The scheme is then the trapezoidal rule of the true bending stiffness ``K`` with
the mass raised to ``M + (H^2/4)(K' - K)``: stable when that is positive. The true tangent
of a riser inclined by ``alpha`` is ``K_b`` times ``[[cos^2, -sin cos], [-sin cos,
sin^2]](alpha)`` (less a stretch of order 1e-3), so ``K' - K`` is ``K_b`` times ``[[m +
sin^2, sin cos], [sin cos, m - sin^2]]``, whose eigenvalues are ``m +- sin(alpha)``:
positive semi-definite while ``sin(alpha) <= m``, up to 14.5 deg with ``m = 0.25`` (without
the margin, the lateral-vertical coupling ``alpha K_b`` makes the fine elements' modes grow
once ``alpha |K_b| H^2 / 4`` exceeds their mass: a 480-element riser in a 1.5 m/s current,
leaning 7.6 deg, did so at ``m = 0.1``). Where the step and mesh leave no other margin
(``tensim.model.time_step.imex_inclination_limit``), a run whose riser leans further at a
flex joint ends with an error. The margin acts only on the stiff, unresolved modes (a mass
change ``m (H^2/4) K_b``): statics are exact, and the resolved lateral response is
quasi-static against it. The step is no longer set by the shortest element. The top node's
horizontal motion is prescribed: its known mid-step shift enters the right side
(:func:`add_known_top_motion`).
"""

from __future__ import annotations

import numpy as np

from tensim.jit import compiled_helper
from tensim.model.time_step import BENDING_MARGIN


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


@compiled_helper
def add_known_top_motion(h, stiffness, damping, vx_top, top_dx, top_dvx, rhs_x, margin_step):
    """The bending terms of the top node's prescribed horizontal motion subtracted from
    ``rhs_x`` (N+1,) [N s]: ``H (K_b e_N (top_dx - H vx_top) / 2 + C_b e_N top_dvx / 2)``
    times ``1 + BENDING_MARGIN`` (the trapezoidal increment and the margin), its mid-step
    shift from the predicted state (``vx_top`` [m/s] the top node's horizontal velocity at
    the start of the step, ``top_dx`` [m] / ``top_dvx`` [m/s] its prescribed displacement and
    velocity change); ``stiffness``, ``damping`` (N+1, 3): the bands of ``K_b`` [N/m] and
    ``C_b`` [N s/m] (:func:`lateral_bending_bands`). ``margin_step`` [s] (``h`` or longer): the
    step whose margin a sub-step ``h`` keeps (:func:`tensim.solver.imex_axial._bending_bands`),
    which scales the margin's share by ``(margin_step / h)^2`` and ``margin_step / h``."""
    n = rhs_x.size - 1
    ratio = margin_step / h
    shift = 0.5 * (top_dx - h * vx_top) * (1.0 + BENDING_MARGIN * ratio * ratio)
    dv = 0.5 * top_dvx * (1.0 + BENDING_MARGIN * ratio)
    for i in range(max(n - 2, 0), n):
        k = n - i
        rhs_x[i] -= h * (stiffness[i, k] * shift + damping[i, k] * dv)
