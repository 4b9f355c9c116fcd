"""A case without a ``disconnect`` section gives results identical to the parent commit's.

``data/no_disconnect_eab5c41.npz`` was written by commit eab5c41 (before the disconnect
sections existed) for ``cases/regular2.yaml`` with ``solver.duration=30``,
``output.transient=10``; the channels must agree to the last bit with single-threaded BLAS
(``OPENBLAS_NUM_THREADS=1``, as the parent's file was written; checked), and to 1e-10 otherwise
(a threaded BLAS sums in another order: about 1e-12 relative).
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

import tensim

DATA = Path(__file__).parent / "data" / "no_disconnect_eab5c41.npz"
CASES = Path(__file__).resolve().parents[2] / "cases"


def _same(actual: np.ndarray, expected: np.ndarray, name: str) -> None:
    if os.environ.get("OPENBLAS_NUM_THREADS") == "1":
        np.testing.assert_array_equal(actual, expected, err_msg=name)
    else:
        np.testing.assert_allclose(actual, expected, rtol=1e-10, atol=0.0, err_msg=name)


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
    _same(np.array(summary, dtype=float), ref["summary"], "summary")
