"""Mean wave drift: WAMIT ``.9`` reader, force model, NetCDF storage, case errors.

Reference values are transcribed by hand from ``data/mss-semisub/semisub.9`` (columns
``PER BETA1 BETA2 I Mod Pha Re Im``). WAMIT's non-dimensional mean drift (WAMIT manual,
Ch. 5, numeric output files; the same scaling in the MSS toolbox's ``wamit2vessel.m``):
``Dbar = D / (rho g L)`` for forces and ``D / (rho g L^2)`` for moments, per unit wave
amplitude squared, ``L`` = ULEN = 1 m in this run.
"""

from __future__ import annotations

import dataclasses
import logging
import math

import numpy as np
import pytest
from mss_semisub import WAMIT_G, WAMIT_RHO

from tensim.case.schema import Case
from tensim.errors import CaseError
from tensim.io.hydro_db import load_database, save_database
from tensim.io.wamit import read_wamit, read_wamit_9
from tensim.model.platform import build_platform_model
from tensim.physics.drift import MeanDrift, mean_drift_force
from tensim.physics.waves import ramp_factor, regular_components
from tensim.solver.platform import force_models

DEPTH = 1.0e4


def _index(db, period: float, heading_deg: float) -> tuple[int, int]:
    k = int(np.argmin(np.abs(db.periods - period)))
    h = int(np.argmin(np.abs(np.degrees(db.heading) - heading_deg)))
    assert db.periods[k] == pytest.approx(period) and np.degrees(db.heading[h]) == heading_deg
    return k, h


# (period [s], heading [deg], mode 1..6, Re column of semisub.9)
ROWS = [
    (4.5, 0.0, 1, 1.309227e01),
    (4.5, 0.0, 6, -5.705727e-04),  # Pha -180: the sign is in the Re column
    (4.5, 10.0, 5, 1.299103e02),  # mode 5, not the body-frame -5 row (1.298719E+02)
    (10.0, 0.0, 1, 1.716895e01),
    (10.0, 0.0, 3, 3.523010e01),
    (20.0, 90.0, 2, 4.220827e-02),
]


@pytest.mark.parametrize(("period", "heading", "mode", "dbar"), ROWS)
def test_wamit_9_dimensionalisation(wamit_mss, period, heading, mode, dbar):
    k, h = _index(wamit_mss, period, heading)
    ulen = 1.0
    scale = WAMIT_RHO * WAMIT_G * (ulen if mode <= 3 else ulen**2)
    assert wamit_mss.mean_drift[k, h, mode - 1] == pytest.approx(dbar * scale, rel=1e-6)


def test_wamit_9_length_unit(reference_data):
    """ULEN = 2: forces scale with L, moments with L^2 (the formula above)."""
    path = reference_data / "mss-semisub" / "semisub.9"
    _, _, d1 = read_wamit_9(path, WAMIT_RHO, WAMIT_G, ulen=1.0)
    _, _, d2 = read_wamit_9(path, WAMIT_RHO, WAMIT_G, ulen=2.0)
    np.testing.assert_allclose(d2[..., :3], 2 * d1[..., :3], rtol=1e-12)
    np.testing.assert_allclose(d2[..., 3:], 4 * d1[..., 3:], rtol=1e-12)


def test_regular_wave_force_is_a_squared_times_coefficient(wamit_mss):
    """a = 2 m: F = 4 D(omega) on the grid; linear in omega between grid points."""
    k, h = _index(wamit_mss, 10.0, 0.0)
    c = regular_components(2.0, 10.0, 0.0, 0.7, DEPTH, WAMIT_G)
    np.testing.assert_allclose(
        mean_drift_force(wamit_mss, c), 4 * wamit_mss.mean_drift[k, h], rtol=1e-12
    )
    k1, _ = _index(wamit_mss, 8.5, 0.0)
    k2, _ = _index(wamit_mss, 8.0, 0.0)
    w, w1, w2 = 2 * math.pi / 8.25, wamit_mss.omega[k1], wamit_mss.omega[k2]
    f = (w - w1) / (w2 - w1)
    expected = 4 * ((1 - f) * wamit_mss.mean_drift[k1, 0] + f * wamit_mss.mean_drift[k2, 0])
    c = regular_components(2.0, 8.25, 0.0, 0.0, DEPTH, WAMIT_G)
    np.testing.assert_allclose(mean_drift_force(wamit_mss, c), expected, rtol=1e-12)


def test_heading_is_interpolated(wamit_mss):
    k, _ = _index(wamit_mss, 10.0, 0.0)
    c = regular_components(1.0, 10.0, math.radians(5.0), 0.0, DEPTH, WAMIT_G)
    expected = 0.5 * (wamit_mss.mean_drift[k, 0] + wamit_mss.mean_drift[k, 1])
    np.testing.assert_allclose(mean_drift_force(wamit_mss, c), expected, rtol=1e-12)


@pytest.mark.parametrize(("period", "end_period"), [(3.0, 4.5), (200.0, 100.0)])
def test_outside_the_band_holds_the_end_value_and_warns(wamit_mss, caplog, period, end_period):
    k, h = _index(wamit_mss, end_period, 0.0)
    c = regular_components(2.0, period, 0.0, 0.0, DEPTH, WAMIT_G)
    with caplog.at_level(logging.WARNING, logger="tensim.physics.drift"):
        force = mean_drift_force(wamit_mss, c)
    np.testing.assert_allclose(force, 4 * wamit_mss.mean_drift[k, h], rtol=1e-12)
    assert "mean drift tabulated for 0.06283..1.396 rad/s (periods 4.5..100 s)" in caplog.text
    assert "100.00 % of sum |A|^2" in caplog.text


def test_force_model_is_ramped_and_constant_after(wamit_mss):
    value = np.arange(1.0, 7.0)
    model = MeanDrift(value, ramp_duration=40.0)
    x = v = np.zeros(6)
    np.testing.assert_array_equal(model.force(0.0, x, v), np.zeros(6))
    np.testing.assert_allclose(model.force(10.0, x, v), float(ramp_factor(10.0, 40.0)) * value)
    np.testing.assert_array_equal(model.force(50.0, x, v), value)
    np.testing.assert_allclose(model.series(0.0, 10.0, 6)[1], model.force(10.0, x, v))


def test_netcdf_round_trip_and_files_without_drift(wamit_mss, tmp_path):
    back = load_database(save_database(wamit_mss, tmp_path / "db.nc"))
    assert np.array_equal(back.mean_drift, wamit_mss.mean_drift)
    old = load_database(
        save_database(dataclasses.replace(wamit_mss, mean_drift=None), tmp_path / "o.nc")
    )
    assert old.mean_drift is None


def test_shipped_netcdf_database_without_drift_still_loads(cases_dir):
    assert load_database(cases_dir / "hydro" / "hysy981.nc").mean_drift is None


def _case(mean_drift: bool) -> Case:
    return Case.model_validate(
        {
            "name": "drift",
            "environment": {"water_depth": DEPTH, "gravity": WAMIT_G},
            "waves": {"kind": "airy", "amplitude": 2.0, "period": 8.0},
            "platform": {
                "hydro_database": "unused.1",
                "drag": {"enabled": False},
                "mean_drift": mean_drift,
            },
            "solver": {"dt": 0.1, "duration": 20.0},
            "output": {"dt": 0.1},
        }
    )


def test_mean_drift_without_coefficients_is_a_case_error(wamit_mss):
    db = dataclasses.replace(wamit_mss, mean_drift=None)
    with pytest.raises(CaseError, match=r"platform\.mean_drift: true needs .*semisub\.1 has none"):
        build_platform_model(_case(True), database=db)
    assert not np.any(build_platform_model(_case(False), database=db).mean_drift)


def test_force_models_include_drift_only_when_enabled(wamit_mss):
    on = build_platform_model(_case(True), database=wamit_mss)
    off = build_platform_model(_case(False), database=wamit_mss)
    k, h = _index(wamit_mss, 8.0, 0.0)
    np.testing.assert_allclose(on.mean_drift, 4 * wamit_mss.mean_drift[k, h], rtol=1e-12)
    assert sum(isinstance(m, MeanDrift) for m in force_models(on)) == 1
    assert not any(isinstance(m, MeanDrift) for m in force_models(off))
    assert off.wave_load() is off.excitation
    t_half = 0.05 * np.arange(on.excitation.shape[0])
    drift = np.asarray(ramp_factor(t_half, on.ramp_duration))[:, None] * on.mean_drift
    np.testing.assert_allclose(on.wave_load(), on.excitation + drift, rtol=1e-12)


def test_drift_file_with_other_periods_is_a_case_error(wamit_mss_copy, tmp_path):
    path = wamit_mss_copy
    p9 = tmp_path / "s.9"
    rows = [r for r in p9.read_text().splitlines() if float(r.split()[0]) != 10.0]
    p9.write_text("\n".join(rows))
    with pytest.raises(CaseError, match=r"s\.9: its 28 periods differ from the 29 of the \.1"):
        read_wamit(path, WAMIT_RHO, WAMIT_G)


def test_drift_file_missing_a_mode_is_a_case_error(wamit_mss_copy, tmp_path):
    path = wamit_mss_copy
    p9 = tmp_path / "s.9"
    rows = [r for r in p9.read_text().splitlines() if r.split()[3] != "3"]
    p9.write_text("\n".join(rows))
    with pytest.raises(CaseError, match=r"s\.9: period .* lacks the modes \['heave'\]"):
        read_wamit(path, WAMIT_RHO, WAMIT_G)
