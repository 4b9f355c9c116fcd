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
