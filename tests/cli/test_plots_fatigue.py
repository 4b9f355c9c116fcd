"""`tensim plot --kind rainflow | exceedance` on result files with and without fatigue data."""

from __future__ import annotations

import math

import numpy as np
import pytest
from typer.testing import CliRunner

from tensim.cli import app
from tensim.io.hdf5 import write_result
from tensim.post.fatigue import FatigueLocation, FatigueParameters, apply_fatigue
from tensim.post.sn_curve import dnv_curve
from tensim.result import Result

RUNNER = CliRunner()


def _result(name: str, amplitude: float, with_series: bool) -> Result:
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 2000.0, 0.1)
    x = sum(
        np.cos(2 * math.pi * f * t + p)
        for f, p in zip(rng.uniform(0.08, 0.12, 40), rng.uniform(0, 2 * math.pi, 40), strict=True)
    )
    tension = 6.17e6 + amplitude * x
    channels = {"tension": tension, "stroke": x / 10}
    summary = {"model": name, "transient": 0.0}
    result = Result(name, t, channels, summary, {}, {"probe_z": np.array([-10.0])})
    if with_series:
        result.series = {
            "time": t,
            "tension": tension,
            "stroke": x / 10,
            "probe_effective_tension": tension[:, None],
            "probe_bending_moment": 1e4 * x[:, None],
        }
        params = FatigueParameters(
            dnv_curve("D", "seawater_cp"),
            (FatigueLocation("riser_top", 1490.0),),
            0.5334,
            0.508,
            0.0127,
            1025.0,
            1025.0,
            9.80665,
        )
        apply_fatigue(result, params)
    return result


@pytest.mark.parametrize("kind", ["rainflow", "exceedance"])
@pytest.mark.parametrize("with_series", [True, False], ids=["series", "samples"])
def test_fatigue_plot_kinds(tmp_path, kind, with_series):
    first = write_result(_result("hysteretic", 1e5, with_series), tmp_path / "h.h5")
    second = write_result(_result("nonlinear", 5e4, with_series), tmp_path / "n.h5")
    target = tmp_path / f"{kind}.png"
    done = RUNNER.invoke(
        app, ["plot", str(first), "--kind", kind, "--compare", str(second), "--out", str(target)]
    )
    assert done.exit_code == 0, done.output
    assert target.stat().st_size > 10_000
