"""HDF5 and summary CSV writers: round trip, units attributes, atomicity."""

from __future__ import annotations

import math

import h5py
import numpy as np
import pytest

from tensim.io.atomic import atomic_path
from tensim.io.hdf5 import is_complete, read_result, write_result
from tensim.io.summary import read_summary, write_summary
from tensim.result import Result


def _result(complete=True):
    t = np.linspace(0, 1, 11)
    return Result(
        "demo",
        t,
        {"tension": 1e6 + t, "stroke": np.sin(t), "cylinder_stroke": np.ones((11, 3))},
        summary={"case": "demo", "tension_max": 1e6 + 1, "energy_per_cycle": math.nan},
        metadata={"complete": complete, "case_yaml": "name: demo\n", "seed": 7},
    )


def test_round_trip_with_units(tmp_path):
    path = write_result(_result(), tmp_path / "demo.h5")
    back = read_result(path)
    np.testing.assert_array_equal(back["tension"], 1e6 + back.time)
    assert back["cylinder_stroke"].shape == (11, 3)
    assert back.summary["tension_max"] == 1e6 + 1
    assert math.isnan(back.summary["energy_per_cycle"])
    assert back.complete and is_complete(path)
    with h5py.File(path) as f:
        assert f["demo/tension"].attrs["units"] == "N"
        assert f["demo/time"].attrs["units"] == "s"
        assert f.attrs["seed"] == 7


def test_unknown_channel_is_refused():
    with pytest.raises(KeyError, match="not in tensim.channels"):
        Result("x", np.zeros(2), {"tension_typo": np.zeros(2)})


def test_interrupted_write_leaves_nothing(tmp_path):
    target = tmp_path / "out.h5"
    with pytest.raises(RuntimeError), atomic_path(target) as tmp:
        tmp.write_bytes(b"half")
        raise RuntimeError("killed")
    assert not target.exists()
    assert list(tmp_path.iterdir()) == []


def test_incomplete_flag(tmp_path):
    path = write_result(_result(complete=False), tmp_path / "p.h5")
    assert not is_complete(path)
    (tmp_path / "garbage.h5").write_bytes(b"not hdf5")
    assert not is_complete(tmp_path / "garbage.h5")


def test_summary_csv_keeps_spec_columns_first(tmp_path):
    path = write_summary(
        [{"case": "a", "waves.period": 10.0}, {"case": "b", "x": 1}], tmp_path / "summary.csv"
    )
    rows = read_summary(path)
    assert list(rows[0])[:3] == ["case", "model", "status"]
    assert rows[0]["waves.period"] == "10.0" and rows[1]["x"] == "1"
    assert rows[0]["tension_min"] == ""


def test_bytes_built_elsewhere_write_the_same_file(tmp_path):
    """A sweep worker builds the file as bytes; the client writes them (no shared disk)."""
    from tensim.io.hdf5 import result_bytes, write_bytes

    path = write_bytes(result_bytes(_result()), tmp_path / "w.h5")
    back = read_result(path)
    np.testing.assert_array_equal(back["stroke"], np.sin(back.time))
    assert back.complete and back.summary["case"] == "demo"


def test_riser_profiles_are_stored_plain_and_histories_gzipped(tmp_path):
    """The riser's profiles (a column per node or element) barely compress, so they are
    written without filters; the time histories keep gzip. Both read back exactly."""
    t = np.linspace(0, 1, 11)
    rng = np.random.default_rng(3)
    moment = rng.normal(size=(11, 5))
    result = Result(
        "demo",
        t,
        {"tension": 1e6 + t, "riser_bending_moment": moment},
        summary={"case": "demo"},
        metadata={"complete": True},
    )
    result.static["riser_node_elevation"] = np.arange(5.0)
    path = write_result(result, tmp_path / "demo.h5")
    with h5py.File(path) as f:
        assert f["demo/riser_bending_moment"].compression is None
        assert f["demo/tension"].compression == "gzip"
        assert f["demo/time"].compression is None
    np.testing.assert_array_equal(read_result(path)["riser_bending_moment"], moment)
