"""Lower marine riser package (LMRP) after release from the wellhead
(docs/theory.md#lmrp-release).

A lumped mass at the riser's bottom node: mass ``M`` [kg] plus added mass, submerged
weight ``W`` [N] (``M g - rho_w g V`` from its volume when not given), vertical form drag
``-1/2 rho_w C_d A |v| v``; before release the wellhead carries it. At release the
wellhead's reaction ``R0`` on the bottom node goes to zero linearly over the ramp. If the
LMRP comes back down (clearance ``delta < 0`` above its latched height) the BOP pushes it
with a stiff contact ``k (-delta) - c v`` (never pulling).
"""

from __future__ import annotations

from numba.extending import register_jitable


def lmrp_properties(mass, volume, added_mass, submerged_weight, rho_w, g):
    """(added mass [kg], submerged weight [N]) from the case values (None: derived).

    Added mass ``rho_w V`` (C_a = 1 on the displaced volume) unless given; submerged weight
    ``(M - rho_w V) g`` unless given.
    """
    volume = 0.0 if volume is None else volume
    added = rho_w * volume if added_mass is None else added_mass
    weight = (mass - rho_w * volume) * g if submerged_weight is None else submerged_weight
    return float(added), float(weight)


@register_jitable
def drag_force_raw(v, rho_w, cd, area):
    """Vertical form drag [N] at velocity v [m/s]: ``-1/2 rho_w C_d A |v| v``."""
    return -0.5 * rho_w * cd * area * abs(v) * v


@register_jitable
def contact_force_raw(clearance, v, stiffness, damping):
    """BOP contact force on the LMRP [N, up]: ``max(k (-delta) - c v, 0)`` for delta < 0."""
    if clearance >= 0.0:
        return 0.0
    return max(-stiffness * clearance - damping * v, 0.0)


@register_jitable
def release_factor_raw(t, t_release, ramp):
    """Fraction of the wellhead reaction still acting at t [s]: 1 before release, linear to 0
    over ``ramp`` [s] (0: sudden)."""
    if t <= t_release:
        return 1.0
    if ramp <= 0.0 or t >= t_release + ramp:
        return 0.0
    return 1.0 - (t - t_release) / ramp
