"""The shipped HYSY-981 hull and database (cases/hull/hysy981.yaml, cases/hydro/hysy981.nc).

Calibration targets (docs/theory.md#mass-and-calibration): heave RAO at the moonpool centre about
0.21 at 10 s and 0.70 at 15 s, head seas, radiation damping included, mooring/riser vertical
stiffness neglected. The shipped hull (15 m square columns at x = +-35 m, assumed/calibrated values
in the case file) reaches about 0.22 and 0.64: the check bands below are the reached values
+-5 %, so a regression of the database or the hull shows; the miss at 15 s is reported.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.case.load import load_case
from tensim.model.platform import build_platform_model, hull_geometry
from tensim.physics.excitation import response_amplitude
from tensim.physics.hull_hydrostatics import exact_hydrostatics
from tensim.solver.platform import run_platform


@pytest.fixture(scope="module")
def hysy(cases_dir):
    case = load_case(cases_dir / "platform_decay.yaml", ["solver.duration=10"])
    return case, build_platform_model(case)


def test_floats_at_its_draft_with_the_case_loads(hysy):
    case, model = hysy
    residual = model.buoyancy - model.mass * model.database.g - model.static_vertical_load
    assert abs(residual) < 0.005 * model.buoyancy
    exact = exact_hydrostatics(hull_geometry(case.platform.hull))
    assert model.database.volume == pytest.approx(exact.volume, rel=2e-3)


def test_heave_rao_and_natural_period(hysy):
    _, model = hysy
    db = model.database
    rao = np.abs(
        response_amplitude(
            db, 2 * np.pi / np.array([10.0, 15.0]), 0.0, model.mass_matrix, model.stiffness
        )
    )[:, 2]
    assert rao[0] == pytest.approx(0.22, rel=0.05)
    assert rao[1] == pytest.approx(0.64, rel=0.05)
    m, c = model.mass_matrix[2, 2], model.stiffness[2, 2]
    w = math.sqrt(c / (m + db.added_mass_infinite[2, 2]))
    for _ in range(30):
        w = math.sqrt(c / (m + np.interp(w, db.omega, db.added_mass[:, 2, 2])))
    assert 2 * math.pi / w == pytest.approx(24.9, abs=0.5)


def test_free_decay_run(cases_dir):
    case = load_case(cases_dir / "platform_decay.yaml", ["solver.duration=60"])
    result = run_platform(case)
    heave = result["heave"]
    assert heave[0] == pytest.approx(1.0)
    assert result.summary["heave_min"] < -0.5  # it oscillates about its draft
    assert abs(result.summary["pitch_max"]) < 1e-9
    assert result.summary["realtime_factor"] > 0
