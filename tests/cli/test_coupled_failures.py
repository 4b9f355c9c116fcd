"""`tensim run` on coupled cases that fail or run degraded (docs/user-guide.md#exit-codes).

- A run that diverges (stroke past the end stop's travel) stops with exit code 2, a one-line
  message with the time and the state, a partial HDF5 file marked incomplete and a summary
  row with status ``failed`` (docs/user-guide.md#exit-codes).
- Gas volume through zero cannot be reached by a valid case: a travel that would let the
  LP gas reach zero is refused as bad input (exit 1) before any run.
- A too-large ``solver.dt`` is bad input (exit 1) naming ``solver.dt`` and the limit
  (docs/theory.md#statistics).
- ``tensioner.n_failed=1`` (the N-1 case, docs/theory.md#operating-point) runs and reports a lower
mean
  tension than the intact tensioner.
"""

from __future__ import annotations

import csv
import re

import h5py
import pytest
from coupled_runs import CASES, SHORT
from typer.testing import CliRunner

from tensim.cli import app

RUNNER = CliRunner()
SET_SHORT = [arg for item in SHORT for arg in ("--set", item)]


def invoke(case: str, out, *overrides: str):
    args = ["run", str(CASES / f"{case}.yaml"), "--out", str(out), "--quiet", *SET_SHORT]
    for item in overrides:
        args += ["--set", item]
    return RUNNER.invoke(app, args)


def read_summary(path) -> dict[str, str]:
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 1
    return rows[0]


@pytest.fixture(scope="module")
def diverged(tmp_path_factory):
    # regular2 with a = 9 m drives the stroke to about -7.64 m (the end stop holds it at the
    # default 0.5 m travel); a 0.01 m travel makes that a failure at about t = 127 s.
    out = tmp_path_factory.mktemp("diverged")
    result = invoke("regular2", out, "waves.amplitude=9", "tensioner.end_stop.travel=0.01")
    return out, result


def test_divergence_exit_code_and_message(diverged):
    _, result = diverged
    assert result.exit_code == 2, result.output
    message = result.output.strip().splitlines()
    assert len(message) == 1  # one-line message, no traceback
    assert "Traceback" not in result.output
    assert re.search(r"t = \d+\.\d+ s", message[0]), message[0]  # the time
    assert "end stop's travel" in message[0]
    assert re.search(r"stroke -?\d+\.\d+ m", message[0]), message[0]  # the state
    assert "heave" in message[0]


def test_divergence_keeps_partial_hdf5_marked_incomplete(diverged):
    out, result = diverged
    path = out / "regular2.h5"
    assert path.is_file()
    failure_time = float(re.search(r"t = (\d+\.\d+) s", result.output).group(1))
    with h5py.File(path) as f:
        assert bool(f.attrs["complete"]) is False
        group = f["regular2"]
        time = group["time"][:]
        assert 0 < time[-1] <= failure_time < 300.0
        assert len(group["tension"]) == len(time)
        assert abs(group["stroke"][-1]) > 7.62  # in the end stop when it failed
    assert not list(out.glob(".*tmp"))


def test_divergence_summary_row_failed(diverged):
    out, _ = diverged
    row = read_summary(out / "summary.csv")
    assert row["status"] == "failed"
    assert "end stop's travel" in row["error"]


def test_gas_volume_through_zero_is_refused_before_running(tmp_path):
    # docs/theory.md#gas-law-and-areas: the LP gas volume reaches zero at s = -9.135 m; a 3 m travel
    # past the 7.62 m limit would allow it, so the case is bad input (exit 1), nothing is run.
    result = invoke("regular2", tmp_path, "tensioner.end_stop.travel=3")
    assert result.exit_code == 1, result.output
    assert "tensioner.lp_gas.volume" in result.output
    assert "-9.135 m" in result.output
    assert not (tmp_path / "regular2.h5").exists()


def test_too_large_dt_is_bad_input(tmp_path):
    result = invoke("regular1", tmp_path, "solver.dt=0.01", "solver.integrator=symplectic_euler")
    assert result.exit_code == 1, result.output
    assert "solver.dt" in result.output
    assert re.search(r"must be <= 0\.000143\d* s", result.output), result.output
    assert "(got 0.01 s)" in result.output
    assert not (tmp_path / "regular1.h5").exists()


def test_too_large_imex_dt_names_its_explicit_limits(tmp_path):
    result = invoke("regular1", tmp_path, "solver.dt=0.05")
    assert result.exit_code == 1, result.output
    assert re.search(r"solver\.dt: must be <= 0\.0255\d* s .*imex", result.output), result.output
    assert "end stop" in result.output and "(got 0.05 s)" in result.output


def test_n_minus_one_runs_with_lower_mean_tension(tmp_path, regular1_short):
    result = invoke("regular1", tmp_path, "tensioner.n_failed=1")
    assert result.exit_code == 0, result.output
    row = read_summary(tmp_path / "summary.csv")
    assert row["status"] == "ok"
    with h5py.File(tmp_path / "regular1.h5") as f:
        assert bool(f.attrs["complete"]) is True
    intact = regular1_short.summary
    mean = float(row["tension_mean"])
    print(f"N-1 mean tension {mean / 1e6:.4f} MN, intact {intact['tension_mean'] / 1e6:.4f} MN")
    # two of three cylinders keep the intact operating point (docs/theory.md#operating-point); the
    # riser then settles at a new static stroke, so the mean is about, not exactly, 2/3 of intact
    assert mean < 0.75 * intact["tension_mean"]
    assert mean > 0.6 * intact["tension_mean"]


def test_imex_stops_a_riser_leaning_past_its_bending_stability(tmp_path):
    """480 elements (0.27 m at the top) at the 25 ms step in a 3 m/s current: the lower flex
    joint leans about 15 deg, past the 14.5 deg to which the implicit bending's explicit
    remainder is stable for that mesh (sin(alpha) < 0.25 + 4 / (H omega_b)^2): the run ends
    with exit 2 naming the angle and the way out, its file kept marked incomplete; 30
    elements (4.3 m at the top, limit 40 deg) in the same current lean as far and run."""
    current = "environment.current={surface_speed: 3.0}"
    result = invoke("regular1", tmp_path, current, "riser.n_elements=480")
    assert result.exit_code == 2, result.output
    assert re.search(r"leaned 1[4-9]\.\d deg at a flex joint, beyond the 14\.5 deg", result.output)
    assert "symplectic_euler" in result.output
    with h5py.File(tmp_path / "regular1.h5") as f:
        assert not f.attrs["complete"]
    coarse = invoke("regular1", tmp_path / "coarse", current, "riser.n_elements=30")
    assert coarse.exit_code == 0, coarse.output
    angle = float(read_summary(tmp_path / "coarse" / "summary.csv")["flex_joint_angle_max"])
    assert angle > 0.2  # leaning like the fine mesh, yet within the 30-element limit
