"""Before its set-down, a disconnect case runs exactly as the same case without one.

The connected part of a disconnect run (docs/theory.md#connected-state-cache) goes through
the disconnect module's own loop driver, chunked and cached; the plain run goes through the
coupled solver. ``cases/disconnect.yaml`` (release after ``settle_time`` = 300 s, a set-down
over the 30 s before it) against the same case with ``disconnect``, ``mud`` and
``tensioner.anti_recoil`` removed: every channel agrees to round-off (1e-9 of its largest
magnitude) until the set-down starts at 270 s, and differs after it (the pre-charge falls),
so the check can fail both ways.
"""

from __future__ import annotations

import numpy as np
import pytest
from coupled_runs import CASES

import tensim

ROUND_OFF = 1e-9  # of the channel's largest magnitude
SET_DOWN_START = 270.0  # [s] settle_time 300 s less the 30 s set-down
CHANNELS = ("tension", "stroke", "heave", "riser_top_tension", "riser_effective_tension")


@pytest.fixture(scope="module")
def pair() -> tuple[tensim.Result, tensim.Result]:
    base = ["solver.duration=320"]
    released = tensim.run(tensim.load_case(CASES / "disconnect.yaml", base))
    plain = tensim.load_case(
        CASES / "disconnect.yaml",
        [*base, "disconnect=null", "mud=null", "tensioner.anti_recoil=null"],
    )
    return released, tensim.run(plain)


@pytest.mark.parametrize("name", CHANNELS)
def test_identical_until_the_set_down(pair, name: str) -> None:
    released, plain = pair
    before = plain.time <= SET_DOWN_START
    expected = np.asarray(plain.channels[name])[before]
    actual = np.asarray(released.channels[name])[: expected.shape[0]]
    np.testing.assert_array_equal(released.time[: before.sum()], plain.time[before])
    scale = float(np.max(np.abs(expected)))
    np.testing.assert_allclose(actual, expected, rtol=0.0, atol=ROUND_OFF * scale, err_msg=name)


def test_the_set_down_lowers_the_tension_after_it_starts(pair) -> None:
    released, plain = pair
    window = (plain.time > SET_DOWN_START + 5.0) & (plain.time < 300.0)
    lowered = np.asarray(released.channels["tension"])[: plain.time.size][window]
    assert np.mean(lowered) < np.mean(np.asarray(plain.channels["tension"])[window]) - 1e5
