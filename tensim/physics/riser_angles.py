"""End tangents and flex-joint angles of the lumped-mass riser
(docs/theory.md#flex-joint-angles).

An end element carries no load between its nodes (the model lumps loads and masses on the
nodes), so its shape solves ``EI w'''' - T w'' = 0`` between the bending moments of its
end nodes; its end tangent follows in closed form. Compiled with numba, called by both
kernels.
"""

from __future__ import annotations

import math

import numpy as np

from tensim.jit import compiled_helper
from tensim.physics.riser import _wrap


@compiled_helper
def end_shape_factors(x: float) -> tuple[float, float]:
    """Shape factors (f_adj, f_end) [-] of the end tangent for ``x = T h^2 / EI`` [-].

    With ``r = sqrt(x)`` (docs/theory.md#flex-joint-angles): ``f_adj = (1 - r / sinh r) / r^2``
    and ``f_end = (r coth r - 1) / r^2``; both tend to the cubic-beam values 1/6 and 1/3 as
    ``x -> 0`` (series below ``x = 1e-3``); a compressed element (``x < 0``) takes the
    untensioned beam (``x = 0``).
    """
    if x < 1e-3:
        x = max(x, 0.0)
        f_adj = 1.0 / 6.0 - 7.0 * x / 360.0 + 31.0 * x * x / 15120.0
        return f_adj, 1.0 / 3.0 - x / 45.0 + 2.0 * x * x / 945.0
    r = math.sqrt(x)
    e2 = math.exp(-2.0 * r)
    r_over_sinh = 2.0 * r * math.exp(-r) / (1.0 - e2)
    r_coth = r * (1.0 + e2) / (1.0 - e2)
    return (1.0 - r_over_sinh) / x, (r_coth - 1.0) / x


@compiled_helper
def end_tangent_offset(
    length: float, tension: float, ei: float, end_moment: float, adjacent_moment: float
) -> float:
    """End tangent minus chord of an end element [rad] (docs/theory.md#flex-joint-angles).

    The element of length ``h`` [m] under effective tension ``T`` [N] carries no load between
    its nodes (the model lumps loads and masses on the nodes), so its lateral deflection
    solves ``EI w'''' - T w'' = 0`` between the bending moments ``M_end`` at the end node (the
    flex joint's) and ``M_adj`` at the adjacent node [N m]. With ``s`` from the end node
    and the curvature ``kappa = w''``: ``w'(0) - chord = -h (kappa_adj f_adj + kappa_end
    f_end)`` (:func:`end_shape_factors`). Returns ``h (M_adj f_adj + M_end f_end) / EI``
    with ``EI`` [N m2]; the caller gives it the sign of its frame.
    """
    f_adj, f_end = end_shape_factors(tension * length * length / ei)
    return length * (adjacent_moment * f_adj + end_moment * f_end) / ei


@compiled_helper
def flex_joint_angles(
    x: np.ndarray,
    z: np.ndarray,
    rest_length: np.ndarray,
    bend_stiffness: np.ndarray,
    top_tension: float,
    bottom_tension: float,
    tilt: float,
) -> tuple[float, float, float]:
    """(top angle, upper flex-joint angle, lower flex-joint angle) [rad] of node positions.

    Angles from the vertical towards +x of the riser's end tangents
    (docs/theory.md#flex-joint-angles): each end element's chord corrected by
    :func:`end_tangent_offset` with the model's own moments ``k_i theta_i``
    (:func:`turning_angles`) and ``EI = k_i l*_i`` at the adjacent node. The upper angle is
    the top tangent less the platform ``tilt`` [rad] (top axis ``pi/2 - tilt`` from +x);
    the lower one is from the vertical wellhead axis. ``top_tension``, ``bottom_tension``
    [N]: effective tensions of the end elements.
    """
    n = x.size - 1
    dxt, dzt = x[n] - x[n - 1], z[n] - z[n - 1]
    dx0, dz0 = x[1] - x[0], z[1] - z[0]
    top_chord = math.atan2(dxt, dzt)
    bottom_chord = math.atan2(dx0, dz0)
    if n < 2:
        return top_chord, top_chord - tilt, bottom_chord
    phi_top = math.atan2(dzt, dxt)
    phi_below = math.atan2(z[n - 1] - z[n - 2], x[n - 1] - x[n - 2])
    phi_0 = math.atan2(dz0, dx0)
    phi_1 = math.atan2(z[2] - z[1], x[2] - x[1])
    m_top = bend_stiffness[n] * _wrap(0.5 * math.pi - tilt - phi_top)
    m_below = bend_stiffness[n - 1] * _wrap(phi_top - phi_below)
    ei_top = bend_stiffness[n - 1] * 0.5 * (rest_length[n - 1] + rest_length[n - 2])
    m_0 = bend_stiffness[0] * _wrap(phi_0 - 0.5 * math.pi)
    m_1 = bend_stiffness[1] * _wrap(phi_1 - phi_0)
    ei_bottom = bend_stiffness[1] * 0.5 * (rest_length[0] + rest_length[1])
    top_length = math.sqrt(dxt * dxt + dzt * dzt)
    bottom_length = math.sqrt(dx0 * dx0 + dz0 * dz0)
    top = top_chord - end_tangent_offset(top_length, top_tension, ei_top, m_top, m_below)
    lower = bottom_chord + end_tangent_offset(bottom_length, bottom_tension, ei_bottom, m_0, m_1)
    return top, top - tilt, lower
