"""V5: energy balance of the release through the coupled code
(docs/theory.md#energy-balance-of-the-release).

The shipped disconnect case (hysteretic friction, the valve closing, the 1.5 sg mud column
draining with wall friction and exit loss), in a calm sea, released at a time: the change of
the mechanical energy of riser, LMRP, tensioner gas and mud column equals the work done on
them (the platform on the cylinders, friction and valve losses, the loads on the riser, the
forces on the column, the sea pressure at the exit and the energy of the mud discharged).
The scale is the tensioner gas's energy change, computed here from the stored gas pressures
and cylinder strokes with the adiabatic law (independent of the kernel's accumulators).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from coupled_runs import CASES

import tensim

T_RELEASE = 60.0
AR = math.pi / 4 * (0.560**2 - 0.230**2)
AP = math.pi / 4 * 0.560**2
VA0, VB0, GAMMA = 9.38, 2.25, 1.4  # hysy981_base tensioner (paper Table 1)


@pytest.fixture(scope="module")
def released() -> tensim.Result:
    overrides = [
        "waves.kind=none",
        "riser.damping_ratio=0",  # axial structural damping is not counted
        "disconnect.phase_deg=null",
        "disconnect.settle_time=null",
        f"disconnect.time={T_RELEASE}",
        f"solver.duration={T_RELEASE + 120}",
        "output.transient=0",
    ]
    case = tensim.load_case(CASES / "disconnect.yaml", overrides=overrides)
    return tensim.run(case)


def test_v5_energy_balance_of_the_release(released: tensim.Result) -> None:
    summary = released.summary
    assert math.isnan(summary["end_stop_velocity"])  # no end-stop contact (not counted)
    assert summary["mud_discharged"] > 50.0  # the column drained
    after = np.isfinite(released.channels["release_energy"])
    energy = released.channels["release_energy"][after]
    work = released.channels["release_work"][after]
    s = released.channels["cylinder_stroke"][after]
    p_a = released.channels["hp_pressure"][after]
    p_b = released.channels["lp_pressure"][after]
    gas = np.sum(p_a[:, None] * (VA0 - AR * s) + p_b[:, None] * (VB0 + AP * s), axis=1)
    gas = gas / (GAMMA - 1.0)
    scale = float(np.max(np.abs(gas - gas[0])))
    error = float(np.max(np.abs(energy - work)))
    print(
        f"V5 gas energy change {scale / 1e6:.2f} MJ, mechanical energy change up to "
        f"{np.max(np.abs(energy)) / 1e6:.1f} MJ, balance error {error / 1e6:.4f} MJ "
        f"= {100 * error / scale:.3f} % of the gas's"
    )
    assert scale > 10.0e6
    assert error < 0.02 * scale
