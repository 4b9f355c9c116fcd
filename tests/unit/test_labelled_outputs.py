"""Result files open in xarray with named dimensions and coordinates, no phony dimensions,
and equal ``Result.to_xarray()`` (HDF5 dimension scales, docs in tensim/io/hdf5.py)."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from tensim.io.hdf5 import read_result, write_result
from tensim.result import Result

N_TIME, N_NODES = 21, 5


def _result() -> Result:
    t = np.linspace(0.0, 2.0, N_TIME)
    lengths = np.array([9.0, 36.0, 36.0, 9.0])
    elevation = np.concatenate([[0.0], np.cumsum(lengths)])
    z = -100.0 + elevation * 1.001  # stretched at rest
    channels = {
        "tension": 6e6 + 1e5 * np.sin(t),
        "cylinder_stroke": np.column_stack([np.sin(t), np.cos(t), np.full(N_TIME, np.nan)]),
        "riser_effective_tension": np.outer(np.ones(N_TIME), [5.0e6, 5.5e6, 6.0e6, 6.1e6]),
        "riser_bending_moment": np.outer(np.sin(t), np.arange(N_NODES, dtype=float)),
        "mooring_tension_1": np.full(N_TIME, 1.5e6),
    }
    static = {"riser_node_z": z, "riser_node_elevation": elevation}
    return Result("demo", t, channels, {"case": "demo"}, {"complete": True}, static)


@pytest.fixture()
def opened(tmp_path):
    path = write_result(_result(), tmp_path / "demo.h5")
    with xr.open_dataset(path, group="demo", engine="h5netcdf") as ds:
        yield ds.load()


def test_dimensions_and_coordinates(opened):
    ds = opened
    assert not [d for d in ds.dims if "phony" in str(d)]
    assert ds["tension"].dims == ("time",)
    assert ds["riser_effective_tension"].dims == ("time", "element")
    assert ds["riser_bending_moment"].dims == ("time", "node")
    assert ds["cylinder_stroke"].dims == ("time", "cylinder")
    assert ds["mooring_tension_1"].dims == ("time",)
    assert "time" in ds.indexes and ds["time"].attrs["units"] == "s"
    np.testing.assert_allclose(ds["time"], np.linspace(0.0, 2.0, N_TIME))
    # node: unstretched elevation above the wellhead; element: mid-points written out
    np.testing.assert_allclose(ds["node"], [0.0, 9.0, 45.0, 81.0, 90.0])
    np.testing.assert_allclose(ds["element"], [4.5, 27.0, 63.0, 85.5])
    assert ds["element"].attrs["units"] == "m" and "wellhead" in ds["element"].attrs["long_name"]
    assert set(ds.coords) == {"time", "node", "element", "cylinder", "node_z", "element_z"}
    np.testing.assert_allclose(ds["element_z"], -100.0 + 1.001 * np.array([4.5, 27, 63, 85.5]))
    np.testing.assert_array_equal(ds["cylinder"], [1, 2, 3])
    assert ds["riser_bending_moment"].attrs["units"] == "N m"
    top = ds["riser_effective_tension"].sel(element=90.0, method="nearest")
    np.testing.assert_allclose(top, 6.1e6)


def test_to_xarray_is_the_file(opened):
    xr.testing.assert_identical(_result().to_xarray(), opened)


def test_round_trip_ignores_coordinates(tmp_path):
    path = write_result(_result(), tmp_path / "demo.h5")
    back = read_result(path)
    assert set(back.channels) == set(_result().channels)
    np.testing.assert_array_equal(back.static["riser_node_elevation"], [0, 9, 45, 81, 90])


def test_channel_with_wrong_dimensions_is_refused():
    with pytest.raises(ValueError, match=r"'riser_bending_moment' has 1 dimension\(s\)"):
        Result("x", np.zeros(3), {"riser_bending_moment": np.zeros(3)})


def test_unknown_coordinates_fall_back_to_numbers():
    result = Result("x", np.zeros(2), {"riser_bending_moment": np.zeros((2, 3))})
    dims, values = result.coordinates()["node"]
    assert dims == ("node",)
    np.testing.assert_array_equal(values, [1, 2, 3])
    assert "node_z" not in result.coordinates()


def test_coupled_result_is_labelled(tmp_path, regular1_short):
    path = write_result(regular1_short, tmp_path / "regular1.h5")
    with xr.open_dataset(path, group="regular1", engine="h5netcdf") as ds:
        assert ds.sizes["element"] == 100 and ds.sizes["node"] == 101
        assert float(ds["node"][0]) == 0.0 and float(ds["node"][-1]) == pytest.approx(1500.0)
        assert ds["riser_effective_tension"].dims == ("time", "element")
        z = ds["node_z"].values
        assert z[0] == pytest.approx(-1500.0) and np.all(np.diff(z) > 0)
        assert not [d for d in ds.dims if "phony" in str(d)]
