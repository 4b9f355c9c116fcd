"""Hydrodynamic database: WAMIT reader, NetCDF round trip, bad files (tensim.physics.hydro)."""

from __future__ import annotations

import numpy as np
import pytest
from mss_semisub import WAMIT_G, WAMIT_RHO

from tensim.errors import CaseError
from tensim.io.hydro_db import load_database, save_database
from tensim.io.wamit import read_wamit


def test_wamit_dimensionalisation(wamit_mss):
    """Hand check against rows of semisub.1, .3 and .hst (ULEN = 1)."""
    k10 = int(np.argmin(np.abs(wamit_mss.periods - 10.0)))
    w = 2 * np.pi / 10.0
    assert wamit_mss.added_mass[k10, 2, 2] == pytest.approx(5.961171e4 * WAMIT_RHO)
    assert wamit_mss.radiation_damping[k10, 2, 2] == pytest.approx(4.913216e3 * WAMIT_RHO * w)
    assert wamit_mss.added_mass_infinite[2, 2] == pytest.approx(5.784468e4 * WAMIT_RHO)
    # .3 row: 10 s, 0 deg, mode 3: Re -5.266772E+02, Im 3.776315E+02 (exp(+iwt), kept)
    assert wamit_mss.excitation[k10, 0, 2] == pytest.approx(
        (-526.6772 + 377.6315j) * WAMIT_RHO * WAMIT_G
    )
    assert wamit_mss.hydrostatic_stiffness[2, 2] == pytest.approx(973.1387 * WAMIT_RHO * WAMIT_G)
    # weight term removed: C44 buoyancy = .hst C44 + rho g V zg, zg = -0.5 m
    assert wamit_mss.hydrostatic_stiffness[3, 3] == pytest.approx(
        (2.803592e5 - 50712.0 * 0.5) * WAMIT_RHO * WAMIT_G
    )
    assert wamit_mss.volume == pytest.approx(51979800.0 / WAMIT_RHO)
    assert np.degrees(wamit_mss.heading).tolist() == pytest.approx(list(range(0, 190, 10)))


def test_netcdf_round_trip(wamit_mss, tmp_path):
    path = save_database(wamit_mss, tmp_path / "db.nc")
    back = load_database(path)
    for name in (
        "omega",
        "added_mass",
        "radiation_damping",
        "excitation",
        "heading",
        "hydrostatic_stiffness",
        "added_mass_infinite",
        "mass_matrix",
    ):
        assert np.array_equal(getattr(back, name), getattr(wamit_mss, name)), name
    assert back.volume == wamit_mss.volume


def test_nan_in_wamit_file_is_a_case_error(wamit_mss_copy):
    path = wamit_mss_copy
    lines = path.read_text().splitlines()
    lines[30] = lines[30].replace(lines[30].split()[3], "NaN")
    path.write_text("\n".join(lines))
    with pytest.raises(CaseError, match=r"s\.1:\d+: NaN or infinite value"):
        read_wamit(path, WAMIT_RHO, WAMIT_G)


def test_missing_mode_in_excitation_is_a_case_error(wamit_mss_copy, tmp_path):
    path = wamit_mss_copy
    p3 = tmp_path / "s.3"
    rows = [r for r in p3.read_text().splitlines() if r.split()[2] != "6"]
    p3.write_text("\n".join(rows))
    with pytest.raises(CaseError, match=r"lacks the modes \['yaw'\]"):
        read_wamit(path, WAMIT_RHO, WAMIT_G)


def test_missing_degree_of_freedom_is_a_case_error(wamit_mss_copy):
    path = wamit_mss_copy
    rows = [r for r in path.read_text().splitlines() if not (r.split()[1] == "4" == r.split()[2])]
    path.write_text("\n".join(rows))
    with pytest.raises(CaseError, match="degree of freedom roll is missing"):
        read_wamit(path, WAMIT_RHO, WAMIT_G)


def test_nan_in_netcdf_is_a_case_error(wamit_mss, tmp_path):
    import xarray as xr

    path = save_database(wamit_mss, tmp_path / "db.nc")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        ds = ds.load()
    ds["added_mass"][3, 2, 2] = np.nan
    ds.to_netcdf(tmp_path / "bad.nc", engine="h5netcdf")
    with pytest.raises(CaseError, match="added_mass contains NaN"):
        load_database(tmp_path / "bad.nc")
