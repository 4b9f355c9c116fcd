"""Every shipped case file validates, runs (shortened) and plots through the CLI.

Runnable cases are told apart from fragments by what they describe: a mooring-only file
(``cases/mooring/``) is the input of ``tensim mooring`` and is extended by the coupled
cases; ``tensim validate`` accepts it as such and ``tensim run`` refuses it (exit 1) with a
pointer to ``tensim mooring``. Every other file is a run of its kind (coupled, platform
alone, prescribed stroke) and prints a final line fitting what it computed.
"""

from __future__ import annotations

import re
from pathlib import Path

import h5py
import pytest
from coupled_runs import CASES
from typer.testing import CliRunner

from tensim.case.load import load_case
from tensim.cli import app

RUNNER = CliRunner()
SHIPPED = sorted(p.relative_to(CASES).as_posix() for p in CASES.rglob("*.yaml"))
SHORT = ["--set", "solver.duration=30", "--set", "output.transient=10"]
#: Disconnect cases: connected to 20 s (cached there), release at 24 s, 6 s released.
SHORT_DISCONNECT = {
    "disconnect.yaml": [
        "--set",
        "disconnect={phase_deg: 0, settle_time: 20, fit_periods: 1, "
        "set_down: {tension: 5.0 MN, duration: 5}, lmrp: {mass: 150 t, "
        "volume: 19.1, drag_area: 16}}",
    ],
    "disconnect_irregular.yaml": [
        "--set",
        "disconnect.time=24",
        "--set",
        "disconnect.settle_time=10",
        "--set",
        "disconnect.set_down.duration=5",
    ],
}
#: Final line of ``tensim run`` by kind of case.
FINAL_LINE = {
    "coupled": r"^\S+: tension \d+\.\d{4}-\d+\.\d{4} MN, stroke -?\d+\.\d{3} to -?\d+\.\d{3} m, "
    r"\d+x real time$",
    "platform": r"^\S+: platform alone: heave -?\d+\.\d{3} to -?\d+\.\d{3} m, surge .* m, "
    r"pitch .* deg, \d+x real time$",
    "prescribed_stroke": r"^\S+: prescribed stroke -?\d+\.\d{3} to -?\d+\.\d{3} m: tension "
    r"\d+\.\d{4}-\d+\.\d{4} MN, friction energy \d+\.\d{4} MJ per cycle, \d+x real time$",
}
PLOT = {
    "coupled": ["--kind", "hysteresis"],
    "platform": ["--kind", "timeseries", "--channels", "heave", "--channels", "pitch"],
    "prescribed_stroke": ["--kind", "hysteresis"],
}


def test_every_case_file_is_covered():
    assert {"regular1.yaml", "irregular.yaml", "mooring/hysy981.yaml", "disconnect.yaml"} <= set(
        SHIPPED
    )
    assert len(SHIPPED) == 11, SHIPPED


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """``tensim run`` of every runnable shipped case, shortened: {case: (kind, out, output)}."""
    done = {}
    for name in SHIPPED:
        case = load_case(CASES / name)
        if case.kind == "none":
            continue
        out = tmp_path_factory.mktemp(Path(name).stem)
        extra = SHORT_DISCONNECT.get(name, [])
        result = RUNNER.invoke(app, ["run", str(CASES / name), "--out", str(out), *SHORT, *extra])
        done[name] = (case.kind, out, result)
    return done


@pytest.mark.parametrize("name", SHIPPED)
def test_validate(name):
    result = RUNNER.invoke(app, ["validate", str(CASES / name)])
    assert result.exit_code == 0, result.output
    assert result.output.startswith(f"{CASES / name}: ok (")


@pytest.mark.parametrize("name", SHIPPED)
def test_run_and_plot(name, runs, tmp_path):
    if name not in runs:  # a fragment: mooring only
        result = RUNNER.invoke(app, ["run", str(CASES / name), "--out", str(tmp_path)])
        assert result.exit_code == 1, result.output
        assert "nothing to run" in result.output and "tensim mooring" in result.output
        assert not list(tmp_path.iterdir())
        return
    kind, out, result = runs[name]
    assert result.exit_code == 0, result.output
    stem = load_case(CASES / name).name
    lines = [line for line in result.output.splitlines() if line and not line.startswith("WARN")]
    assert lines[-2:] == [f"wrote {out / (stem + '.h5')}", f"wrote {out / 'summary.csv'}"]
    assert re.match(FINAL_LINE[kind], lines[-3]), lines[-3]
    h5 = out / f"{stem}.h5"
    with h5py.File(h5) as f:
        assert bool(f.attrs["complete"])
        assert f[stem]["time"][-1] == pytest.approx(30.0)
    target = tmp_path / "plot.png"
    plotted = RUNNER.invoke(app, ["plot", str(h5), *PLOT[kind], "--out", str(target)])
    assert plotted.exit_code == 0, plotted.output
    assert target.stat().st_size > 5000


def test_hysteresis_plots_the_statistics_window_by_default(runs, tmp_path):
    from tensim.io.hdf5 import read_result
    from tensim.plots import statistics_start, time_window

    _, out, _ = runs["regular1.yaml"]
    result = read_result(out / "regular1.h5")
    assert statistics_start(result) == 10.0  # output.transient of the run
    window = time_window(result, statistics_start(result), None)
    assert window.time[0] == pytest.approx(10.0) and window.time[-1] == pytest.approx(30.0)
    assert window["tension"].max() <= result["tension"].max()
    # --from/--to change it; a window without samples is bad input (exit 1)
    target = tmp_path / "h.svg"
    args = ["plot", str(out / "regular1.h5"), "--kind", "hysteresis", "--format", "svg"]
    ok = RUNNER.invoke(app, [*args, "--from", "0", "--to", "12", "--out", str(target)])
    assert ok.exit_code == 0, ok.output
    empty = RUNNER.invoke(app, [*args, "--from", "50", "--out", str(target)])
    assert empty.exit_code == 1
    assert "fewer than two samples in the window" in empty.output


@pytest.mark.parametrize(
    "args",
    [
        ["plot", "r.h5", "--kind", "bogus"],
        ["run", "cases/regular1.yaml", "--bogus"],
        ["--bogus"],
        ["run"],
    ],
    ids=["bad-choice", "unknown-option", "unknown-top-level-option", "missing-argument"],
)
def test_usage_errors_exit_1(args):
    """A command-line usage error is bad input (exit 1), not click's 2 (2: a run failed)."""
    result = RUNNER.invoke(app, args)
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
