"""`tensim plot` on a coupled irregular-sea result: spectrum against the target, hysteresis
against the relative displacement (paper Figs 11c/16c), time series of any channels."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from tensim.cli import app

RUNNER = CliRunner()


@pytest.fixture(scope="module")
def result_file(tmp_path_factory, cases_dir):
    out = tmp_path_factory.mktemp("irregular")
    run = RUNNER.invoke(
        app,
        [
            "run",
            str(cases_dir / "irregular.yaml"),
            "--out",
            str(out),
            "--quiet",
            "--set",
            "solver.duration=300",
            "--set",
            "output.transient=100",
        ],
    )
    assert run.exit_code == 0, run.output
    return out / "irregular.h5"


@pytest.mark.parametrize(
    ("kind", "extra"),
    [
        ("spectrum", []),
        ("hysteresis", []),
        (
            "timeseries",
            [
                "--channels",
                "tension",
                "--channels",
                "relative_displacement",
                "--channels",
                "heave",
                "--channels",
                "mooring_tension_1",
            ],
        ),
    ],
)
def test_plot_kinds_on_a_coupled_result(result_file, tmp_path, kind, extra):
    target = tmp_path / f"{kind}.png"
    result = RUNNER.invoke(
        app, ["plot", str(result_file), "--kind", kind, *extra, "--out", str(target)]
    )
    assert result.exit_code == 0, result.output
    assert target.stat().st_size > 10000
