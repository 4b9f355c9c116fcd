"""Statistics of the compiled loops over the statistics window (docs/theory.md#statistics).

Both time loops accumulate every step of the window into the same slots (the layout
:data:`tensim.solver.coupled_kernel.STATS`): extremes, sums for the mean and the standard
deviation, the two halves of the window, the stuck fraction.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, error_model="numpy")
def minmax(stats, i_min, value):
    """Widen the (min, max) pair of slots ``i_min``, ``i_min + 1`` of ``stats`` to ``value``."""
    if value < stats[i_min]:
        stats[i_min] = value
    if value > stats[i_min + 1]:
        stats[i_min + 1] = value


@njit(cache=True, error_model="numpy")
def accumulate_statistics(
    stats,
    first_half,
    tension,
    stroke,
    rd,
    top_t,
    bottom_t,
    moor_t,
    flex_upper,
    flex_lower,
    top_angle,
    stuck_cyl,
    active,
    n_active,
):
    """Accumulate one step of the statistics window into ``stats`` (layout
    :data:`tensim.solver.coupled_kernel.STATS`)."""
    minmax(stats, 0, tension)
    stats[2] += tension
    stats[3] += tension * tension
    stats[4] += 1.0
    minmax(stats, 5, stroke)
    minmax(stats, 7, rd)
    minmax(stats, 9, top_t)
    minmax(stats, 11, bottom_t)
    for m in range(moor_t.size):
        stats[13] = max(stats[13], moor_t[m])
    stats[14] = max(stats[14], abs(flex_upper))
    stats[15] = max(stats[15], abs(flex_lower))
    minmax(stats, 16 if first_half else 18, tension)
    n_stuck = 0.0
    for k in range(active.size):
        if active[k] and stuck_cyl[k]:
            n_stuck += 1.0
    stats[22] += n_stuck / n_active
    stats[23] += stroke
    stats[24] += stroke * stroke
    minmax(stats, 25, top_angle)
