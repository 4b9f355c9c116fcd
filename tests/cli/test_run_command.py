"""`tensim run` and `tensim plot` on the prescribed-stroke case, end to end."""

from __future__ import annotations

import csv

import h5py
import numpy as np
import pytest
from typer.testing import CliRunner

from tensim.cli import app

RUNNER = CliRunner()


@pytest.fixture(scope="module")
def outputs(tmp_path_factory, cases_dir):
    out = tmp_path_factory.mktemp("runs")
    for model in ("hysteretic", "nonlinear"):
        result = RUNNER.invoke(
            app,
            [
                "run",
                str(cases_dir / "tensioner_cyclic.yaml"),
                "--out",
                str(out / model),
                "--set",
                f"tensioner.model={model}",
                "--quiet",
            ],
        )
        assert result.exit_code == 0, result.output
    return out


def test_files_and_channels(outputs):
    path = outputs / "hysteretic" / "tensioner_cyclic.h5"
    with h5py.File(path) as f:
        assert bool(f.attrs["complete"]) is True
        assert "tensioner_cyclic" in f.attrs["case_yaml"]
        group = f["tensioner_cyclic"]
        for name in (
            "time",
            "stroke",
            "stroke_rate",
            "tension",
            "hydraulic_force",
            "friction_stribeck",
            "friction_viscous",
            "friction_pressure",
            "hp_pressure",
            "lp_pressure",
        ):
            assert name in group
            assert group[name].attrs["units"]
            assert group[name].attrs["long_name"]
        assert group["tension"].attrs["units"] == "N"
        assert group["time"][1] - group["time"][0] == pytest.approx(0.01)
    assert not list((outputs / "hysteretic").glob(".*tmp"))


def test_summary_columns(outputs):
    with (outputs / "nonlinear" / "summary.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 1
    row = rows[0]
    for column in (
        "case",
        "model",
        "status",
        "error",
        "tension_min",
        "tension_max",
        "tension_mean",
        "tension_std",
        "tension_range",
        "stroke_min",
        "stroke_max",
        "stroke_range",
        "energy_per_cycle",
        "stroke_limit_events",
        "simulated_time",
        "wall_time",
        "realtime_factor",
    ):
        assert column in row
    assert row["model"] == "nonlinear" and row["status"] == "ok"
    assert float(row["tension_min"]) == pytest.approx(1.908945e6, rel=5e-4)
    assert float(row["realtime_factor"]) > 1


def test_open_result_api(outputs):
    import tensim

    result = tensim.open_result(outputs / "hysteretic" / "tensioner_cyclic.h5")
    frame = result.to_pandas()
    assert frame["tension"].max() == pytest.approx(result["tension"].max())
    assert result.summary["model"] == "hysteretic"
    assert result.complete
    assert np.all(np.diff(result.time) > 0)


@pytest.mark.parametrize("kind", ["hysteresis", "friction", "timeseries"])
@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_plots(outputs, tmp_path, kind, fmt):
    target = tmp_path / f"plot.{fmt}"
    result = RUNNER.invoke(
        app,
        [
            "plot",
            str(outputs / "hysteretic" / "tensioner_cyclic.h5"),
            "--kind",
            kind,
            "--compare",
            str(outputs / "nonlinear" / "tensioner_cyclic.h5"),
            "--format",
            fmt,
            "--out",
            str(target),
        ],
    )
    assert result.exit_code == 0, result.output
    assert target.stat().st_size > 5000


def test_plot_of_missing_channel_is_bad_input(outputs, tmp_path):
    result = RUNNER.invoke(
        app,
        [
            "plot",
            str(outputs / "hysteretic" / "tensioner_cyclic.h5"),
            "--kind",
            "spectrum",
            "--out",
            str(tmp_path / "s.png"),
        ],
    )
    assert result.exit_code == 1
    assert "wave_elevation" in result.output


def test_stroke_past_end_stop_fails_with_exit_2_and_incomplete_file(tmp_path, cases_dir):
    result = RUNNER.invoke(
        app,
        [
            "run",
            str(cases_dir / "tensioner_cyclic.yaml"),
            "--out",
            str(tmp_path),
            "--set",
            "stroke.amplitude=9.0",
        ],
    )
    assert result.exit_code == 2
    assert "stroke past the end stop" in result.output and "t = " in result.output
    with h5py.File(tmp_path / "tensioner_cyclic.h5") as f:
        assert bool(f.attrs["complete"]) is False
        assert f["tensioner_cyclic"]["time"][-1] < 3.0
    with (tmp_path / "summary.csv").open() as f:
        row = next(csv.DictReader(f))
    assert row["status"] == "failed" and "end stop" in row["error"]


def test_end_stop_contacts_are_events(tmp_path, cases_dir):
    import tensim

    case = tensim.load_case(cases_dir / "tensioner_cyclic.yaml", ["stroke.amplitude=7.8"])
    result = tensim.run(case)
    assert result.summary["stroke_limit_events"] == 8  # both ends, four cycles
    time, stroke, force = result.metadata["events"][0]
    assert abs(stroke) == pytest.approx(7.8, rel=1e-6)
    assert force == pytest.approx(5e7 * 0.18, rel=0.01)


def test_schema_command():
    result = RUNNER.invoke(app, ["schema"])
    assert result.exit_code == 0
    assert '"tensioner"' in result.output and '"nominal_tension"' in result.output
