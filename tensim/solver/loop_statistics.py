"""Statistics of the compiled loops over the statistics window (docs/theory.md#statistics).

Both time loops accumulate every step of the window into the same slots (the layout
:data:`tensim.solver.coupled_kernel.STATS`): extremes, sums for the mean and the standard
deviation, the two halves of the window, the stuck fraction.
"""

from __future__ import annotations

from tensim.jit import compiled_helper


@compiled_helper
def minmax(stats, i_min, value):
    """Widen the (min, max) pair of slots ``i_min``, ``i_min + 1`` of ``stats`` to ``value``."""
    if value < stats[i_min]:
        stats[i_min] = value
    if value > stats[i_min + 1]:
        stats[i_min + 1] = value


#: Slots of the end-tension history (:func:`end_tension_extremes`) from its offset.
END_TENSION_HISTORY = 5


@compiled_helper
def end_tension_extremes(stats, history, at, top_t, bottom_t, in_window):
    """Widen the riser top- and bottom-tension extremes (``stats`` slots 9-12) with the
    centred step mean ``(T_{n-2} + 2 T_{n-1} + T_n) / 4`` of step ``n - 1``
    (docs/theory.md#statistics).

    The trapezoidal imex step leaves the stiff, unresolved axial mode of the ring on the
    short top element (about 50 Hz) ringing at the two-step period after a stick onset; the
    mean removes that ringing exactly and changes a resolved signal by ``(omega h)^2 / 4``
    of its amplitude (under 1e-4 in the reference scheme's step). Call it at every step
    with step ``n``'s end tensions [N]; ``in_window``: step ``n - 1`` is in the statistics
    window. ``history[at:at + 5]``: the previous two top and bottom tensions and a flag.
    """
    if history[at + 4] == 0.0:  # the first step: no earlier values
        history[at], history[at + 1] = top_t, top_t
        history[at + 2], history[at + 3] = bottom_t, bottom_t
        history[at + 4] = 1.0
    if in_window:
        minmax(stats, 9, 0.25 * (history[at + 1] + 2.0 * history[at] + top_t))
        minmax(stats, 11, 0.25 * (history[at + 3] + 2.0 * history[at + 2] + bottom_t))
    history[at + 1], history[at] = history[at], top_t
    history[at + 3], history[at + 2] = history[at + 2], bottom_t


@compiled_helper
def accumulate_statistics(
    stats,
    first_half,
    tension,
    stroke,
    rd,
    moor_t,
    flex_upper,
    flex_lower,
    top_angle,
    stuck_cyl,
    active,
    n_active,
):
    """Accumulate one step of the statistics window into ``stats`` (layout
    :data:`tensim.solver.coupled_kernel.STATS`); the riser's end tensions go through
    :func:`end_tension_extremes`."""
    minmax(stats, 0, tension)
    stats[2] += tension
    stats[3] += tension * tension
    stats[4] += 1.0
    minmax(stats, 5, stroke)
    minmax(stats, 7, rd)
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
