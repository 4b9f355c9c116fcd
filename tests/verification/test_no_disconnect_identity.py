"""A case without a ``disconnect`` section gives results identical to the parent commit's.

``data/no_disconnect_eab5c41.npz`` was written by commit eab5c41 (before the disconnect
sections existed) for ``cases/regular2.yaml`` with ``solver.duration=30``,
``output.transient=10``. At the disconnect merge the channels agreed to the last bit with
single-threaded BLAS. The performance rewrite of the imex loop that came after (modal
radiation coordinates, reordered sums, the numpy error model) changes the round-off only:
measured 7.3e-11 of the largest riser effective tension, 1.6e-12 of the top tension,
7.6e-12 of the summary values. So the check is to 1e-9 of each channel's largest magnitude:
far below any physical change (a changed law or step moves these by 1e-4 or more).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from coupled_runs import CASES

import tensim

DATA = Path(__file__).parent / "data" / "no_disconnect_eab5c41.npz"


ROUND_OFF = 1e-9  # of the channel's largest magnitude


def _same(actual: np.ndarray, expected: np.ndarray, name: str) -> None:
    scale = float(np.max(np.abs(expected)))
    np.testing.assert_allclose(actual, expected, rtol=0.0, atol=ROUND_OFF * scale, err_msg=name)


def test_no_disconnect_identical_to_parent() -> None:
    ref = np.load(DATA)
    case = tensim.load_case(
        CASES / "regular2.yaml", overrides=["solver.duration=30", "output.transient=10"]
    )
    result = tensim.run(case)
    np.testing.assert_array_equal(result.time, ref["time"])
    for name in (
        "tension",
        "stroke",
        "heave",
        "riser_top_tension",
        "riser_effective_tension",
        "cylinder_stroke",
    ):
        _same(np.asarray(result.channels[name]), ref[name], name)
    summary = [
        result.summary[k]
        for k in ("tension_min", "tension_max", "stroke_min", "stroke_max", "energy_per_cycle")
    ]
    for value, expected, key in zip(
        summary,
        ref["summary"],
        ("tension_min", "tension_max", "stroke_min", "stroke_max", "energy_per_cycle"),
        strict=True,
    ):
        _same(np.array([value], dtype=float), np.array([expected]), key)
