"""Energy balance of the coupled system over steady regular-wave cycles
(docs/validation.md#stick-slip-and-convergence).

Over whole cycles of a steady periodic state the mechanical energy returns to its value,
so the work of every non-conservative load sums to zero: the waves' work on the hull
(first-order excitation) equals what radiation, hull drag, the riser's Morison loads,
structural damping and tensioner friction take out. Hydrostatics, gravity, the gas springs
and the quasi-static mooring are conservative. The target is 2 % of the excitation work
(the target); the scheme closes it to about 0.02 % (mid-step velocity quadrature), so the test
also guards the consistency of the force exchange between platform, tensioner and riser.
"""

from __future__ import annotations

import pytest

import tensim
from tensim.solver import coupled
from tensim.solver.coupled_model import build_coupled_model

WINDOW = ["solver.duration=400", "output.transient=200"]  # 20 cycles after the 100 s ramp


@pytest.fixture(scope="module")
def summary(cases_dir):
    return tensim.run(tensim.load_case(cases_dir / "regular1.yaml", WINDOW)).summary


def test_work_of_the_waves_equals_the_energy_dissipated(summary):
    dissipated = (
        -summary["work_radiation"]
        - summary["work_hull_drag"]
        - summary["work_riser_hydro"]
        + summary["work_structural_damping"]
        + summary["work_friction"]
    )
    assert summary["work_excitation"] > 0
    assert dissipated == pytest.approx(summary["work_excitation"], rel=0.02)
    assert abs(dissipated / summary["work_excitation"] - 1) < 0.002  # measured 0.02 %


def test_dissipative_terms_have_their_sign(summary):
    assert summary["work_radiation"] < 0
    assert summary["work_friction"] > 0
    assert summary["work_structural_damping"] > 0
    # friction work per wave period (energy_per_cycle) is the friction work over the window
    cycles = summary["energy_window"] / 10.0
    assert summary["energy_per_cycle"] == pytest.approx(summary["work_friction"] / cycles)


def test_compiled_and_plain_python_kernels_agree(cases_dir):
    """The numba kernels and their uncompiled Python functions (the plain path, every step
    helper in Python too) agree. Tolerance: round-off (1e-16) of CPython's against LLVM's
    floating-point evaluation order grows through 1600 stick-slip steps to about 1e-9; a
    wrong or missing term would differ by far more than 1e-8."""
    for integrator, dt in (("symplectic_euler", 0.0015625), ("imex", 0.0125)):
        case = tensim.load_case(
            cases_dir / "regular1.yaml",
            [
                "riser.n_elements=20",  # the plain path is slow: 6.5 m top elements, 1.7 ms limit
                "solver.duration=2.5",
                "output.transient=0",
                "output.dt=0.0625",
                "solver.ramp=1",
                f"solver.integrator={integrator}",
                f"solver.dt={dt}",
            ],
        )
        model = build_coupled_model(case)
        fast, status_fast, _, _, _ = coupled.simulate(model, compiled=True)
        slow, status_slow, _, _, _ = coupled.simulate(model, compiled=False)
        assert status_fast == status_slow == 0
        for name in ("scalars", "platform", "tension", "stats"):
            assert fast[name] == pytest.approx(slow[name], rel=1e-8, abs=1e-6), integrator
