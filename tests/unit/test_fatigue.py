"""Riser fatigue post-processing on synthetic results (docs/fatigue.md).

Every expected value is written here from the closed forms (ASTM E1049-85's example,
``N = T_e + p_i A_i - p_e A_e``, ``sigma = N/A_s + M cos(theta) D_o/(2I)``,
``n / (10^log_a S^-m)``), not taken from the code under test.
"""

from __future__ import annotations

import math

import h5py
import numpy as np
import pytest

from tensim.io.hdf5 import read_result, write_result
from tensim.post.fatigue import (
    FatigueLocation,
    FatigueParameters,
    apply_fatigue,
    fatigue_summary,
    probe_weights,
    rainflow_cycles,
    turning_points,
    weighted_totals,
)
from tensim.post.sn_curve import dnv_curve
from tensim.result import Result

D_O, D_I = 0.5334, 0.508
A_S = math.pi / 4 * (D_O**2 - D_I**2)
I_W = math.pi / 64 * (D_O**4 - D_I**4)
RHO_W, RHO_I, G = 1025.0, 1500.0, 9.80665
MPA = 1e6


def _params(**changes) -> FatigueParameters:
    base = dict(
        curve=dnv_curve("D", "seawater_cp"),
        locations=(FatigueLocation("top", 1490.0), FatigueLocation("deep", 500.0)),
        outer_diameter=D_O,
        inner_diameter=D_I,
        wall_thickness=0.5 * (D_O - D_I),
        internal_fluid_density=RHO_I,
        water_density=RHO_W,
        gravity=G,
    )
    base.update(changes)
    return FatigueParameters(**base)


def _result(tension: np.ndarray, moment: np.ndarray, z: np.ndarray, dt: float) -> Result:
    n = tension.shape[0]
    time = 800.0 + dt * np.arange(n)
    series = {
        "time": time,
        "tension": tension[:, 0] + 1.0,
        "stroke": np.zeros(n),
        "probe_effective_tension": tension,
        "probe_bending_moment": moment,
    }
    static = {"probe_z": z, "probe_elevation": np.array([1490.0, 500.0])}
    return Result("synthetic", time[::50], {}, {}, {}, static, series)


def test_astm_e1049_example_counts_exactly():
    """ASTM E1049-85 Sec. 5.4.4 / Fig. 6: ranges 3 (0.5), 4 (1.5), 6 (0.5), 8 (1.0), 9 (0.5)."""
    ranges, counts = rainflow_cycles(np.array([-2, 1, -3, 5, -1, 3, -4, 4, -2], dtype=float))
    table: dict[float, float] = {}
    for r, c in zip(ranges, counts, strict=True):
        table[float(r)] = table.get(float(r), 0.0) + float(c)
    assert table == {3.0: 0.5, 4.0: 1.5, 6.0: 0.5, 8.0: 1.0, 9.0: 0.5}


def test_turning_points_keep_reversals_and_ends():
    x = np.array([0.0, 1.0, 2.0, 2.0, 1.0, 1.5, 1.5, 3.0, 0.0])
    assert turning_points(x).tolist() == [0.0, 2.0, 1.0, 3.0, 0.0]


def test_probe_weights_interpolate_linearly():
    arc = np.array([0.0, 10.0, 40.0, 100.0])
    assert probe_weights(arc, 25.0) == (1, 0.5)
    assert probe_weights(arc, 0.0) == (0, 0.0)
    assert probe_weights(arc, 100.0) == (2, 1.0)
    with pytest.raises(ValueError, match=r"within the riser, 0 to 100 m .* \(got 101 m\)"):
        probe_weights(arc, 101.0)


def test_stress_is_wall_tension_and_signed_moment_and_worst_point_is_found():
    """Location 'deep' at z = -1000 m: +-M0 bending at 0.1 Hz, constant effective tension.

    The signed moment gives one cycle of range 2 M0 D_o / (2I) per period at theta = 0 and
    pi (|M| would give two half-range cycles: 16x less damage on m = 5)."""
    dt, n_cycles = 0.05, 100
    t = dt * np.arange(int(round(n_cycles * 10.0 / dt)) + 1)
    m0 = 6.0e4  # [N m]: bending stress amplitude m0 D_o / (2 I) = 22.7 MPa
    moment = np.column_stack([np.zeros_like(t), -m0 * np.cos(2 * math.pi * 0.1 * t)])
    tension = np.full((t.size, 2), 3.0e6)
    z = np.array([-10.0, -1000.0])
    result = _result(tension, moment, z, dt)
    out = fatigue_summary(result, _params())
    stress = out.series["fatigue_stress_deep"]
    assert stress.shape == (t.size, 8)
    wall = (
        3.0e6
        + RHO_I * G * 1000.0 * math.pi / 4 * D_I**2
        - RHO_W * G * 1000.0 * math.pi / 4 * D_O**2
    )
    amplitude = m0 * D_O / (2 * I_W)
    np.testing.assert_allclose(stress[0, 0], wall / A_S - amplitude, rtol=1e-12)
    np.testing.assert_allclose(stress[0, 4], wall / A_S + amplitude, rtol=1e-12)
    np.testing.assert_allclose(stress[:, 2], wall / A_S, rtol=1e-9)  # neutral axis
    assert 2 * amplitude / MPA < 83.4  # on the m = 5 branch
    expected = n_cycles / (10**15.606 * (2 * amplitude / MPA) ** -5)
    hours = (t[-1] - t[0]) / 3600.0
    assert out.summary["fatigue_damage_per_hour_deep"] == pytest.approx(expected / hours, rel=1e-9)
    assert out.summary["fatigue_worst_theta_deep"] in (0.0, math.pi)
    assert out.summary["fatigue_damage_per_hour_top"] == 0.0
    assert out.summary["fatigue_life_years_top"] == math.inf
    life = 1 / (expected / hours * 8766.0)
    assert out.summary["fatigue_life_years_deep"] == pytest.approx(life, rel=1e-9)
    assert out.static["stress_cycles_deep"].sum() == pytest.approx(n_cycles, abs=1e-12)


def test_scf_and_design_factor():
    """SCF 1.2 scales the range (damage x 1.2^5 on m = 5); DFF 3 divides the life."""
    dt = 0.05
    t = dt * np.arange(2001)
    tension = np.column_stack([3e6 - 2e5 * np.cos(2 * math.pi * 0.1 * t)] * 2)
    result = _result(tension, np.zeros_like(tension), np.array([-10.0, -1000.0]), dt)
    base = fatigue_summary(result, _params()).summary
    scaled = fatigue_summary(result, _params(scf=1.2, design_factor=3.0)).summary
    ratio = scaled["fatigue_damage_per_hour_top"] / base["fatigue_damage_per_hour_top"]
    assert ratio == pytest.approx(1.2**5, rel=1e-12)
    life = 1 / (scaled["fatigue_damage_per_hour_top"] * 8766.0 * 3.0)
    assert scaled["fatigue_life_years_top"] == pytest.approx(life, rel=1e-12)


def test_probe_elevations_must_match_the_locations():
    t = np.arange(0.0, 10.0, 0.1)
    result = _result(np.ones((t.size, 2)), np.zeros((t.size, 2)), np.array([-10.0, -1000.0]), 0.1)
    result.static["probe_elevation"] = np.array([1490.0, 400.0])
    with pytest.raises(ValueError, match=r"probe_elevation \[1490.0, 400.0\] m does not match"):
        fatigue_summary(result, _params())


def test_missing_series_message():
    result = Result("r", np.zeros(2), series={"time": np.zeros(2)})
    with pytest.raises(ValueError, match="fatigue needs series .*missing: tension"):
        fatigue_summary(result, _params())


def test_series_and_fatigue_outputs_round_trip_through_hdf5(tmp_path):
    dt = 0.1
    t = dt * np.arange(1001)
    tension = np.column_stack([3e6 - 2e5 * np.cos(2 * math.pi * 0.1 * t)] * 2)
    result = apply_fatigue(
        _result(tension, 1e4 * tension / 3e6, np.array([-10.0, -1000.0]), dt), _params()
    )
    path = write_result(result, tmp_path / "r.h5")
    back = read_result(path)
    np.testing.assert_array_equal(
        back.series["fatigue_stress_top"], result.series["fatigue_stress_top"]
    )
    np.testing.assert_array_equal(back.series["time"], result.series["time"])
    np.testing.assert_array_equal(back.static["tension_cycles"], result.static["tension_cycles"])
    with h5py.File(path) as f:
        ds = f["synthetic/series/fatigue_stress_top"]
        assert ds.attrs["units"] == "Pa"
        assert ds.dims[0][0].name.endswith("series/time")
        assert ds.dims[1][0].name.endswith("series/theta")
        assert f["synthetic/series/theta"].shape == (8,)
    import xarray as xr

    with xr.open_dataset(
        path, group="synthetic/series", engine="h5netcdf", phony_dims="sort"
    ) as ds:
        assert ds["fatigue_stress_top"].dims == ("time", "theta")
        assert ds["probe_bending_moment"].dims == ("time", "location")


def test_weighted_totals_normalise_weights():
    rows = [
        {"weight": 2.0, "fatigue_damage_per_hour_top": 1e-6, "fatigue_design_factor": 3.0},
        {"weight": 6.0, "fatigue_damage_per_hour_top": 3e-6, "fatigue_design_factor": 3.0},
    ]
    (total,) = weighted_totals(rows)
    assert total["damage_per_hour"] == pytest.approx(0.25 * 1e-6 + 0.75 * 3e-6, rel=1e-15)
    assert total["life_years"] == pytest.approx(1 / (2.5e-6 * 8766 * 3), rel=1e-12)
    rows[1]["fatigue_damage_per_hour_top"] = ""  # a failed point
    (partial,) = weighted_totals(rows)
    assert partial["complete"] is False and math.isnan(partial["damage_per_hour"])
    with pytest.raises(ValueError, match=r"weights must be finite, >= 0 .*\(got \[-1.0\]\)"):
        weighted_totals([{"weight": -1.0, "fatigue_damage_per_hour_top": 1.0}])
