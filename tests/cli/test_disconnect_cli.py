"""``tensim run`` of the shipped disconnect case through the CLI, shortened: the HDF5 holds the
disconnect channels and the summary its columns; the valve's stroke-rate trigger
(docs/theory.md#anti-recoil-valve)."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import h5py
import numpy as np
import pytest
from coupled_runs import CASES
from typer.testing import CliRunner

import tensim
from tensim.cli import app

RUNNER = CliRunner()
#: Connected to 15 s (cached), set-down to 20 s, release at the next 0 deg phase, 10 s after.
SHORT = [
    "--set",
    "solver.duration=45",
    "--set",
    "output.transient=10",
    "--set",
    "disconnect={phase_deg: 0, settle_time: 20, fit_periods: 1, "
    "set_down: {tension: 5.0 MN, duration: 5}, lmrp: {mass: 150 t, volume: 19.1, drag_area: 16}}",
]
CHANNELS = (
    "lmrp_clearance",
    "lmrp_velocity",
    "valve_area",
    "valve_pressure_drop",
    "mud_level",
    "ring_velocity",
)
COLUMNS = (
    "release_time",
    "lmrp_clearance_min",
    "recontact",
    "time_to_safe_clearance",
    "stroke_min",
    "stroke_margin",
    "stroke_travel",
    "riser_effective_tension_min",
    "riser_effective_tension_min_elevation",
    "riser_effective_tension_min_time",
    "ring_velocity_max",
    "ring_acceleration_max",
    "ring_velocity_max_after_closing",
    "cylinder_pressure_min",
    "mud_discharged",
    "collapse_utilisation_max",
    "valve_trigger_time",
    "disconnect_status",
)


def _run(out: Path, *extra: str) -> None:
    args = ["run", str(CASES / "disconnect.yaml"), "--out", str(out), *SHORT, *extra]
    result = RUNNER.invoke(app, args)
    assert result.exit_code == 0, result.output


@pytest.fixture(scope="module")
def runs(tmp_path_factory) -> tuple[Path, Path]:
    first, second = tmp_path_factory.mktemp("first"), tmp_path_factory.mktemp("second")
    _run(first)
    _run(second)  # reads the connected state the first one stored
    return first, second


def test_the_file_has_the_disconnect_channels_and_summary(runs) -> None:
    first, _ = runs
    with h5py.File(first / "disconnect.h5") as f:
        assert bool(f.attrs["complete"])
        group = f["disconnect"]
        for name in CHANNELS:
            assert name in group, name
            assert group[name].attrs["units"] and group[name].attrs["long_name"]
        time = group["time"][:]
        release = np.isfinite(group["lmrp_clearance"][:])
        assert time[-1] == pytest.approx(45.0)
        assert 20.0 <= time[release][0] <= 20.0 + 15.0 + 0.1  # within a period after settling
        assert "ring_z" in group["series"] and "lmrp_z" in group["series"]
    (row,) = csv.DictReader((first / "summary.csv").open())
    for name in COLUMNS:
        assert name in row, name
    assert row["status"] == "ok"
    assert row["disconnect_status"] in (
        "pass",
        "safe_clearance",
        "no_recontact",
        "no_compression",
        "stroke_margin",
        "no_cavitation",
        "collapse",
    )
    assert float(row["valve_trigger_time"]) == 0.0  # trigger: command
    assert float(row["mud_discharged"]) > 0.0


def test_a_second_run_reads_the_connected_state_and_gives_the_same_file(runs) -> None:
    first, second = runs
    a, b = tensim.open_result(first / "disconnect.h5"), tensim.open_result(second / "disconnect.h5")
    for name in ("stroke", "tension", *CHANNELS):
        np.testing.assert_array_equal(a.channels[name], b.channels[name], err_msg=name)
    with h5py.File(second / "disconnect.h5") as f:
        metadata = json.loads(f["disconnect"].attrs["metadata_json"])
    assert metadata["connected_state_cached"] is True


def _trigger_run(tmp_path: Path, threshold: float) -> tensim.Result:
    _run(
        tmp_path,
        "--set",
        "tensioner.anti_recoil.trigger=stroke_rate",
        "--set",
        f"tensioner.anti_recoil.threshold={threshold}",
    )
    return tensim.open_result(tmp_path / "disconnect.h5")


def test_the_stroke_rate_trigger_fires_when_the_rate_falls_below_minus_the_threshold(
    tmp_path: Path,
) -> None:
    threshold = 1.0
    result = _trigger_run(tmp_path, threshold)
    summary, series = result.summary, result.series
    fired = float(summary["valve_trigger_time"])
    release = float(summary["release_time"])
    t = series["time"] - release
    below = np.flatnonzero(series["stroke_rate"] < -threshold)
    assert below.size, "the recoil never reached the threshold"
    assert fired == pytest.approx(t[below[0]], abs=1e-9)
    assert np.all(series["stroke_rate"][: below[0]] >= -threshold)
    valve = result.channels["valve_area"]
    after = result.time - release
    lag, closing = 2.0, 2.0  # cases/disconnect.yaml
    assert np.all(valve[(after >= 0) & (after <= fired + lag)] == pytest.approx(0.05))
    assert np.all(valve[after >= fired + lag + closing + 1e-6] == pytest.approx(0.0015))


def test_a_threshold_never_reached_leaves_the_valve_open(tmp_path: Path) -> None:
    result = _trigger_run(tmp_path, 50.0)
    assert math.isnan(float(result.summary["valve_trigger_time"]))
    valve = result.channels["valve_area"]
    assert np.all(valve[np.isfinite(valve)] == pytest.approx(0.05))
