"""`tensim sweep`: validation before running, pool vs Dask, failures, resume after a kill."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tensim.cli import app
from tensim.errors import CaseError
from tensim.sweep import grid_points, parse_values

SHORT = ["--set", "solver.duration=20", "--set", "output.transient=5"]
IGNORED = {"wall_time", "realtime_factor"}


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


def test_values_specs():
    assert parse_values("6:20:2", "waves.period") == [6, 8, 10, 12, 14, 16, 18, 20]
    assert parse_values("0.1:0.3:0.1", "x") == [0.1, 0.2, 0.3]
    assert parse_values("2,5,hysteretic", "x") == [2, 5, "hysteretic"]
    with pytest.raises(CaseError, match="empty value list"):
        parse_values("", "waves.period")
    with pytest.raises(CaseError, match="step > 0"):
        parse_values("6:2:1", "waves.period")
    points = grid_points("c", [("a", "1,2"), ("b", "3,4")], zipped=True)
    assert [p.values for p in points] == [{"a": 1, "b": 3}, {"a": 2, "b": 4}]
    assert len(grid_points("c", [("a", "1,2"), ("b", "3,4,5")])) == 6


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--param", "stroke.period", "--values", "10,-1"], "stroke.period"),
        (["--param", "stroke.colour", "--values", "1,2"], "stroke.colour: unknown key"),
        (["--param", "stroke.period", "--values", ""], "empty value list"),
        (["--param", "stroke.period"], "each --param needs one --values"),
    ],
)
def test_invalid_sweeps_are_rejected_before_any_run(tmp_path, cases_dir, args, message):
    out = tmp_path / "sweep"
    result = CliRunner().invoke(
        app, ["sweep", str(cases_dir / "tensioner_cyclic.yaml"), *args, "--out", str(out)]
    )
    assert result.exit_code == 1, result.output
    assert message in result.output
    assert not out.exists()


def test_failed_point_is_recorded_and_others_finish(tmp_path, cases_dir):
    out = tmp_path / "sweep"
    result = CliRunner().invoke(
        app,
        [
            "sweep",
            str(cases_dir / "tensioner_cyclic.yaml"),
            "--param",
            "stroke.amplitude",
            "--values",
            "1,9,2",
            "--workers",
            "2",
            "--out",
            str(out),
            *SHORT,
        ],
    )
    assert result.exit_code == 2, result.output
    rows = _rows(out / "summary.csv")
    assert [r["stroke.amplitude"] for r in rows] == ["1", "9", "2"]
    assert [r["status"] for r in rows] == ["ok", "failed", "ok"]
    assert "stroke past the end stop" in rows[1]["error"]
    assert float(rows[2]["stroke_range"]) == pytest.approx(4.0)


def test_points_file_with_weights(tmp_path, cases_dir):
    points = tmp_path / "points.csv"
    points.write_text("stroke.period,stroke.amplitude,weight\n8,1,0.25\n12,2,0.75\n")
    out = tmp_path / "sweep"
    result = CliRunner().invoke(
        app,
        [
            "sweep",
            str(cases_dir / "tensioner_cyclic.yaml"),
            "--points",
            str(points),
            "--workers",
            "1",
            "--out",
            str(out),
            *SHORT,
        ],
    )
    assert result.exit_code == 0, result.output
    rows = _rows(out / "summary.csv")
    assert [r["weight"] for r in rows] == ["0.25", "0.75"]
    assert [r["stroke.period"] for r in rows] == ["8", "12"]


def test_process_pool_and_dask_local_cluster_agree(tmp_path, cases_dir):
    pytest.importorskip("dask.distributed")
    common = [
        "sweep",
        str(cases_dir / "tensioner_cyclic.yaml"),
        "--param",
        "stroke.period",
        "--values",
        "6:11:1",
        "--workers",
        "2",
        *SHORT,
    ]
    pool = CliRunner().invoke(app, [*common, "--out", str(tmp_path / "pool")])
    assert pool.exit_code == 0, pool.output
    dask = CliRunner().invoke(app, [*common, "--local-cluster", "--out", str(tmp_path / "dask")])
    assert dask.exit_code == 0, dask.output
    a, b = _rows(tmp_path / "pool" / "summary.csv"), _rows(tmp_path / "dask" / "summary.csv")
    assert len(a) == 6
    for row_a, row_b in zip(a, b, strict=True):
        assert {k: v for k, v in row_a.items() if k not in IGNORED} == {
            k: v for k, v in row_b.items() if k not in IGNORED
        }


def test_killed_sweep_resumes_without_recomputing(tmp_path, cases_dir):
    out = tmp_path / "sweep"
    command = [
        sys.executable,
        "-m",
        "tensim.cli",
        "sweep",
        str(cases_dir / "tensioner_cyclic.yaml"),
        "--param",
        "stroke.period",
        "--values",
        "5:16:1",
        "--workers",
        "1",
        "--out",
        str(out),
        "--quiet",
        "--set",
        "solver.duration=200",
        "--set",
        "output.transient=5",
    ]
    proc = subprocess.Popen(
        command,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        done = len(_rows(out / "summary.csv")) if (out / "summary.csv").exists() else 0
        if done >= 2:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGTERM)
    proc.wait(timeout=60)
    finished = _rows(out / "summary.csv")
    assert 2 <= len(finished) < 12, "the sweep finished before it could be killed"
    from tensim.io.hdf5 import is_complete

    stamps = {}
    for row in finished:
        path = out / f"{row['case']}.h5"
        assert is_complete(path)
        stamps[path] = path.stat().st_mtime_ns
    for path in out.glob("*.h5"):
        if path not in stamps:
            assert not is_complete(path)
    assert not list(out.glob(".*.tmp"))
    rerun = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    rows = _rows(out / "summary.csv")
    assert len(rows) == 12 and all(r["status"] == "ok" for r in rows)
    for path, stamp in stamps.items():
        assert path.stat().st_mtime_ns == stamp


def test_wave_period_sweep_of_the_regular_case_pool_and_dask_agree(tmp_path, cases_dir):
    """A 6-point wave-period sweep of the coupled regular case (short duration)
    gives identical summary rows through the process pool and a Dask LocalCluster."""
    pytest.importorskip("dask.distributed")
    short = [
        "--set",
        "solver.duration=40",
        "--set",
        "output.transient=20",
        "--set",
        "solver.ramp=10",
    ]
    common = [
        "sweep",
        str(cases_dir / "regular1.yaml"),
        "--param",
        "waves.period",
        "--values",
        "8:13:1",
        "--workers",
        "2",
        "--quiet",
        *short,
    ]
    pool = CliRunner().invoke(app, [*common, "--out", str(tmp_path / "pool")])
    assert pool.exit_code == 0, pool.output
    dask = CliRunner().invoke(app, [*common, "--local-cluster", "--out", str(tmp_path / "dask")])
    assert dask.exit_code == 0, dask.output
    a, b = _rows(tmp_path / "pool" / "summary.csv"), _rows(tmp_path / "dask" / "summary.csv")
    assert [r["waves.period"] for r in a] == ["8", "9", "10", "11", "12", "13"]
    assert all(r["status"] == "ok" for r in a)
    for row_a, row_b in zip(a, b, strict=True):
        assert {k: v for k, v in row_a.items() if k not in IGNORED} == {
            k: v for k, v in row_b.items() if k not in IGNORED
        }
    ranges = [float(r["tension_range"]) for r in a]
    assert ranges[-1] > ranges[0]  # longer waves, larger heave, larger tension range


def test_sweep_plot_of_a_summary(tmp_path, cases_dir):
    out = tmp_path / "sweep"
    result = CliRunner().invoke(
        app,
        [
            "sweep",
            str(cases_dir / "tensioner_cyclic.yaml"),
            "--param",
            "stroke.period",
            "--values",
            "6,8,10",
            "--workers",
            "1",
            "--out",
            str(out),
            "--quiet",
            *SHORT,
        ],
    )
    assert result.exit_code == 0, result.output
    target = tmp_path / "periods.png"
    plotted = CliRunner().invoke(
        app,
        [
            "plot",
            str(out / "summary.csv"),
            "--kind",
            "sweep",
            "--x",
            "stroke.period",
            "--y",
            "tension_range",
            "--out",
            str(target),
        ],
    )
    assert plotted.exit_code == 0, plotted.output
    assert target.stat().st_size > 5000
    missing = CliRunner().invoke(
        app, ["plot", str(out / "summary.csv"), "--kind", "sweep", "--x", "nope", "--y", "x"]
    )
    assert missing.exit_code == 1 and "no column 'nope'" in missing.output
