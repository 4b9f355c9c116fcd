"""Bad input through the CLI (docs/user-guide.md#exit-codes): exit code 1, one line naming file,
field and value, never a traceback, nothing written."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tensim.cli import app

GOOD = """\
name: bad
tensioner:
  n_cylinders: 3
  nominal_tension: 6.17 MN
  operating_point: {mode: stroke}
  hp_gas: {volume: 9380 L, pressure: 11.2 MPa}
  lp_gas: {volume: 2250 L, pressure: 0.1 MPa}
  cylinder: {piston_diameter: 560 mm, rod_diameter: 230 mm, stroke_limit: 7.62 m}
stroke: {amplitude: 1.0, period: 10.0}
solver: {dt: 0.01, duration: 20.0}
output: {dt: 0.1}
"""

# (id, YAML text replacements or full text, extra --set, expected pieces of the message)
CASES = [
    (
        "unknown-key",
        ("  n_cylinders: 3", "  n_cylinders: 3\n  colour: red"),
        [],
        ["tensioner.colour", "unknown key", "red"],
    ),
    ("missing-section", ("tensioner:\n", "tensioner_off:\n"), [], ["tensioner_off", "unknown key"]),
    ("stroke-without-tensioner", None, [], ["needs a 'tensioner' section"]),
    (
        "wrong-type",
        ("n_cylinders: 3", "n_cylinders: three"),
        [],
        ["tensioner.n_cylinders", "'three'"],
    ),
    (
        "negative-volume",
        ("volume: 9380 L", "volume: -9.38"),
        [],
        ["tensioner.hp_gas.volume", "greater than 0", "-9.38"],
    ),
    (
        "zero-volume",
        ("volume: 2250 L", "volume: 0"),
        [],
        ["tensioner.lp_gas.volume", "greater than 0", "got 0"],
    ),
    (
        "nan-volume",
        ("volume: 9380 L", "volume: .nan"),
        [],
        ["tensioner.hp_gas.volume", "finite", "nan"],
    ),
    (
        "infinite-volume",
        ("volume: 9380 L", "volume: .inf"),
        [],
        ["tensioner.hp_gas.volume", "finite", "inf"],
    ),
    (
        "rod-not-inside-piston",
        ("rod_diameter: 230 mm", "rod_diameter: 600 mm"),
        [],
        ["tensioner.cylinder", "rod_diameter must be < piston_diameter", "0.6"],
    ),
    (
        "stroke-limit-zero",
        ("stroke_limit: 7.62 m", "stroke_limit: 0"),
        [],
        ["tensioner.cylinder.stroke_limit", "greater than 0", "got 0"],
    ),
    (
        "initial-stroke-outside",
        ("{mode: stroke}", "{mode: initial_stroke, initial_stroke: 8.0}"),
        [],
        ["tensioner", "initial_stroke must lie inside the stroke limits", "8.0"],
    ),
    (
        "nominal-unreachable",
        ("6.17 MN", "9.5 MN"),
        [],
        ["tensioner.nominal_tension", "unreachable", "9.5000 MN"],
    ),
    ("bad-unit-string", ("9380 L", "9380 blorps"), [], ["tensioner.hp_gas.volume", "9380 blorps"]),
    (
        "unit-wrong-kind",
        ("9380 L", "11.2 MPa"),
        [],
        ["tensioner.hp_gas.volume", "wrong kind", "expected volume"],
    ),
    (
        "lp-gas-through-zero",
        ("volume: 2250 L", "volume: 1.5"),
        [],
        ["tensioner.lp_gas.volume", "reaches zero", "1.5"],
    ),
    ("unparsable-yaml", ("solver: {dt: 0.01", "solver: {dt: [0.01"), [], ["invalid YAML", "line"]),
    (
        "unsafe-yaml-tag",
        ("name: bad", "name: !!python/object/apply:os.system ['true']"),
        [],
        ["unsafe or unknown YAML tag"],
    ),
    (
        "missing-extends",
        ("name: bad", "name: bad\nextends: nowhere.yaml"),
        [],
        ["extends", "nowhere.yaml", "not found"],
    ),
    (
        "bad-set-path",
        None,
        ["tensioner..model=linear"],
        ["--set", "tensioner..model=linear", "dotted key path"],
    ),
    (
        "set-unknown-field",
        None,
        ["tensioner.cylinder.colour=red"],
        ["tensioner.cylinder.colour", "unknown key"],
    ),
    ("set-bad-model", None, ["tensioner.model=elastic"], ["tensioner.model", "'elastic'"]),
    ("failed-all-cylinders", None, ["tensioner.n_failed=3"], ["n_failed must be < n_cylinders"]),
]


def _write(tmp_path: Path, replacement) -> Path:
    text = GOOD
    if replacement is not None:
        old, new = replacement
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("replacement", "overrides", "pieces"),
    [c[1:] for c in CASES],
    ids=[c[0] for c in CASES],
)
@pytest.mark.parametrize("command", ["run", "validate"])
def test_bad_case_exits_1_with_one_clear_line(tmp_path, command, replacement, overrides, pieces):
    if pieces == ["needs a 'tensioner' section"]:
        path = tmp_path / "bad.yaml"
        path.write_text("name: bad\nstroke: {amplitude: 1.0, period: 10.0}\n")
    else:
        path = _write(tmp_path, replacement)
    args = (
        [command, str(path), "--out", str(tmp_path / "out")]
        if command == "run"
        else [command, str(path)]
    )
    for item in overrides:
        args += ["--set", item]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 1, result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1, result.output
    assert "Traceback" not in result.output
    assert str(path) in lines[0] or "--set" in lines[0]
    for piece in pieces:
        assert piece in lines[0], (piece, lines[0])
    assert not (tmp_path / "out").exists()


def test_real_process_exit_code_and_no_traceback(tmp_path):
    path = _write(tmp_path, ("volume: 9380 L", "volume: -1"))
    proc = subprocess.run(
        [sys.executable, "-m", "tensim.cli", "run", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
        stdin=subprocess.DEVNULL,
        cwd=tmp_path,
    )
    assert proc.returncode == 1
    assert proc.stdout == ""
    assert proc.stderr.strip().count("\n") == 0
    assert "tensioner.hp_gas.volume" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "results").exists()


def test_nothing_to_run(tmp_path):
    path = tmp_path / "empty.yaml"
    path.write_text(textwrap.dedent("name: empty\n"))
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 1
    assert "nothing to run" in result.output
