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


@pytest.mark.parametrize(("duration", "rel"), [(0.25, 1e-10), (2.5, 1e-8)])
def test_compiled_and_plain_python_kernels_agree(cases_dir, duration, rel):
    """The numba kernels and their uncompiled Python functions (the plain path, every step
    helper in Python too) agree. The two evaluate the same floating-point operations in a
    different order here and there; the stick-slip dynamics amplify that round-off, not
    monotonically. Measured (largest relative difference beyond 1e-6 absolute): 3e-13
    after 0.25 s (160 reference steps), so 1e-10 there; after 2.5 s 1.2e-9 (reference
    scheme) and 5.1e-9 (imex), after 1 s up to 2.2e-8, so 1e-8 at 2.5 s, where the run
    is stuck 43 % of the time and slips the rest (95 % stuck in the first 0.25 s). A wrong
    or missing term differs by far more."""
    for integrator, dt in (("symplectic_euler", 0.0015625), ("imex", 0.0125)):
        case = tensim.load_case(
            cases_dir / "regular1.yaml",
            [
                "riser.n_elements=20",  # the plain path is slow: 6.5 m top elements, 1.7 ms limit
                f"solver.duration={duration}",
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
            assert fast[name] == pytest.approx(slow[name], rel=rel, abs=1e-6), integrator
