"""Platform model: numba kernel against the plain-numpy BodyForce path; input errors."""

from __future__ import annotations

import numpy as np
import pytest

from tensim.case.load import load_case
from tensim.errors import CaseError
from tensim.model.platform import build_platform_model
from tensim.solver.platform import simulate, simulate_numpy


def test_kernel_matches_numpy_path_with_drag_and_waves(cases_dir):
    """Same equations, two implementations: agreement to round-off (1e-9 of the motion)."""
    case = load_case(
        cases_dir / "platform_regular.yaml",
        ["solver.duration=40", "solver.dt=0.1", "output.transient=0", "waves.period=10"],
    )
    model = build_platform_model(case)
    fast = simulate(model, "state_space")
    slow = simulate_numpy(model)
    in_plane = [0, 2, 4]  # head seas: sway, roll, yaw stay at round-off (1e-17)
    scale = np.max(np.abs(slow[:, in_plane]), axis=0)
    assert np.max(np.abs(fast[:, in_plane] - slow[:, in_plane]) / scale) < 1e-9
    assert np.max(np.abs(slow[:, 2])) > 0.1  # waves do move it


def test_unbalanced_mass_is_a_case_error(cases_dir):
    case = load_case(cases_dir / "platform_decay.yaml", ["platform.vertical_load=0"])
    with pytest.raises(CaseError, match="does not balance buoyancy"):
        build_platform_model(case)


def test_drag_ignores_the_fluid_components_a_strip_does_not_use(cases_dir):
    """The hull tables hold only the components each strip's drag law reads (the others
    zero, docs/theory.md#hydrodynamic-loads): the drag force is the same, bit for bit."""
    from tensim.model.platform import _drag_elements
    from tensim.physics.hull_drag import drag_force

    case = load_case(cases_dir / "irregular.yaml")
    assert case.platform is not None
    drag = _drag_elements(case.platform)
    used = drag.used_components
    assert used[:, :2].any() and used[:, 2].any() and not used.all()  # columns and pontoons
    rng = np.random.default_rng(2)
    for _ in range(20):
        fluid = rng.normal(size=(drag.size, 3))
        velocity = rng.normal(size=6) * [1, 1, 1, 0.01, 0.01, 0.01]
        full = drag_force(drag, fluid, velocity, 1025.0)
        assert np.array_equal(drag_force(drag, np.where(used, fluid, 0.0), velocity, 1025.0), full)
