"""Regenerating the shipped database reproduces it (slow: about 2 minutes of Capytaine)."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from tensim.commands.hydro import run_hydro
from tensim.io.hydro_db import load_database


@pytest.mark.slow
def test_tensim_hydro_reproduces_shipped_database(cases_dir, tmp_path):
    hull = tmp_path / "hull"
    hull.mkdir()
    shutil.copy(cases_dir / "hull" / "hysy981.yaml", hull / "hysy981.yaml")
    path = run_hydro(hull / "hysy981.yaml", [])
    new, shipped = load_database(path), load_database(cases_dir / "hydro" / "hysy981.nc")
    for name in (
        "added_mass",
        "radiation_damping",
        "excitation",
        "added_mass_infinite",
        "hydrostatic_stiffness",
    ):
        a, b = getattr(new, name), getattr(shipped, name)
        assert np.allclose(a, b, rtol=1e-6, atol=1e-9 * np.max(np.abs(b))), name
