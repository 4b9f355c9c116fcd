"""``tensim mooring CASE``: restoring curve, properties and plot files."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from tensim.cli import app
from tensim.commands.mooring import write_mooring_curve
from tensim.errors import CaseError
from tensim.io.cache import case_cache_dir, numba_cache_dir


@pytest.fixture()
def shared_cache(tmp_path_factory, monkeypatch):
    cache = Path(tmp_path_factory.getbasetemp()) / "mooring-cache"
    monkeypatch.setenv("TENSIM_CACHE", str(cache))
    return cache


def _read(path: Path) -> tuple[list[str], np.ndarray]:
    with path.open() as stream:
        rows = list(csv.reader(stream))
    return rows[0], np.array(rows[1:], dtype=float)


def test_writes_curve_properties_and_plot(cases_dir, tmp_path, shared_cache):
    paths = write_mooring_curve(cases_dir / "mooring" / "hysy981.yaml", tmp_path, [])
    names = sorted(p.name for p in paths)
    assert names == ["mooring_curve.csv", "mooring_curve.png", "mooring_properties.csv"]
    header, data = _read(tmp_path / "mooring_curve.csv")
    assert header == ["surge", "force_x"] + [f"tension_{i}" for i in range(1, 9)]
    surge, force = data[:, 0], data[:, 1]
    assert np.all(np.diff(force) < 0)  # restoring everywhere
    middle = np.argmin(np.abs(surge))
    assert surge[middle] == 0.0 and abs(force[middle]) < 1.0
    assert np.allclose(data[middle, 2:], 1.5e6, rtol=1e-5)
    slope = -np.gradient(force, surge)[middle]
    assert slope == pytest.approx(287.4e3, rel=0.01)
    properties = {
        row[0]: float(row[1])
        for row in csv.reader((tmp_path / "mooring_properties.csv").open())
        if row[0] != "quantity"
    }
    assert properties["stiffness_surge"] == pytest.approx(287.4e3, rel=1e-3)
    assert properties["stiffness_heave"] == pytest.approx(0.5347e6, rel=1e-3)
    assert properties["vertical_load"] == pytest.approx(8 * 1110e3, rel=1e-3)
    assert (tmp_path / "mooring_curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob("*.tmp"))


def test_override_and_cli(cases_dir, tmp_path, shared_cache):
    result = CliRunner().invoke(
        app,
        [
            "mooring",
            str(cases_dir / "mooring" / "hysy981.yaml"),
            "--out",
            str(tmp_path),
            "--set",
            "mooring.pretension=-1",
        ],
    )
    assert result.exit_code == 1
    assert "mooring.pretension" in result.output and "-1" in result.output
    result = CliRunner().invoke(
        app, ["mooring", str(cases_dir / "mooring" / "hysy981.yaml"), "--out", str(tmp_path)]
    )
    assert result.exit_code == 0, result.output
    assert (tmp_path / "mooring_curve.csv").is_file()


def test_case_without_mooring_is_a_case_error(tmp_path):
    case = tmp_path / "bare.yaml"
    case.write_text("name: bare\n")
    with pytest.raises(CaseError, match=r"bare\.yaml: mooring: section is missing"):
        write_mooring_curve(case, tmp_path, [])


def test_cache_dir_default_and_environment(tmp_path, monkeypatch):
    monkeypatch.delenv("TENSIM_CACHE", raising=False)
    assert case_cache_dir(tmp_path / "c.yaml") == tmp_path.resolve() / ".tensim-cache"
    monkeypatch.setenv("TENSIM_CACHE", str(tmp_path / "elsewhere"))
    assert case_cache_dir(tmp_path / "c.yaml") == tmp_path / "elsewhere"
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    assert numba_cache_dir() is None  # numba's default: __pycache__ beside each module
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "jit"))
    assert numba_cache_dir() == tmp_path / "jit"
