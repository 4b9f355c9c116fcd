"""Fairlead-force tables: interpolation accuracy, range errors, numba path, disk cache."""

from __future__ import annotations

import numpy as np
import pytest

from tensim.errors import RunError
from tensim.model import mooring as mooring_model
from tensim.model.mooring import load_or_tabulate
from tensim.physics.mooring import mooring_force_kernel
from tensim.physics.mooring_line import MoorPyLine
from tensim.physics.mooring_table import bicubic


def test_interpolation_error_below_0p1_percent(hysy981_mooring):
    """Spline against direct MoorPy solutions at cell centres (the worst places of an
    interpolating spline), over the whole table including the seabed-contact corner."""
    table = hysy981_mooring.tables[0]
    rng = np.random.default_rng(5)
    cells_x = rng.choice(table.spans.size - 1, size=24, replace=False)
    cells_z = rng.integers(0, table.heights.size - 1, size=24)
    spans = 0.5 * (table.spans[cells_x] + table.spans[cells_x + 1])
    heights = 0.5 * (table.heights[cells_z] + table.heights[cells_z + 1])
    solver = MoorPyLine(table.line_type, 1025.0, 9.80665, float(table.heights[-1]))
    h_table, v_table = table.evaluate(spans, heights)
    worst = 0.0
    for x, z, h, v in zip(spans, heights, h_table, v_table, strict=True):
        exact = solver.solve(float(x), float(z), warm_start=False)
        error = np.hypot(h - exact.horizontal, v - exact.vertical) / exact.tension
        worst = max(worst, float(error))
    assert worst < 1e-3


def test_position_outside_table_is_an_error_naming_the_offset(hysy981_mooring):
    x = np.array([70.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    with pytest.raises(RunError, match=r"mooring line \d: span .* outside its table .*surge 70"):
        hysy981_mooring.static_force(x)
    with pytest.raises(RunError, match=r"heave 20\.000 m"):
        hysy981_mooring.fairlead_tensions(np.array([0.0, 0.0, 20.0, 0.0, 0.0, 0.0]))


def test_numba_bicubic_matches_scipy(hysy981_mooring):
    table = hysy981_mooring.tables[0]
    tx, tz, c_h, c_v = table.spline_arrays()
    rng = np.random.default_rng(1)
    spans = rng.uniform(*table.span_range, size=50)
    heights = rng.uniform(*table.height_range, size=50)
    spans[:2] = table.span_range  # both ends of the closed interval
    heights[:2] = table.height_range
    h_ref, v_ref = table.evaluate(spans, heights)
    dh_dx, dh_dz, dv_dx, dv_dz = table.derivatives(spans, heights)
    for i in range(spans.size):
        h, hx, hz = bicubic(tx, tz, c_h, spans[i], heights[i])
        v, vx, vz = bicubic(tx, tz, c_v, spans[i], heights[i])
        # same spline, different summation order: round-off only
        assert h == pytest.approx(h_ref[i], rel=1e-12)
        assert v == pytest.approx(v_ref[i], rel=1e-12)
        assert [hx, hz, vx, vz] == pytest.approx(
            [dh_dx[i], dh_dz[i], dv_dx[i], dv_dz[i]], rel=1e-9, abs=1e-6
        )


def test_numba_kernel_matches_python_path(hysy981_mooring):
    arrays = hysy981_mooring.kernel_arrays()
    rng = np.random.default_rng(2)
    for _ in range(20):
        x = np.concatenate(
            [rng.uniform(-20, 20, 2), rng.uniform(-3, 3, 1), rng.uniform(-0.05, 0.05, 3)]
        )
        force, tensions, status = mooring_force_kernel(x, *arrays)
        assert status == -1
        assert np.allclose(force, hysy981_mooring.static_force(x), rtol=1e-12, atol=1e-5)
        assert np.allclose(tensions, hysy981_mooring.fairlead_tensions(x), rtol=1e-12)
    _, _, status = mooring_force_kernel(np.array([70.0, 0, 0, 0, 0, 0]), *arrays)
    assert status >= 0
    with pytest.raises(RunError, match="surge 70"):
        hysy981_mooring.check_kernel_status(status, np.array([70.0, 0, 0, 0, 0, 0]))


def test_table_cache_reused_and_keyed_by_inputs(hysy981_mooring, tmp_path, monkeypatch):
    table = hysy981_mooring.tables[0]
    spans = np.linspace(1500.0, 1560.0, 8)
    heights = np.linspace(1480.0, 1490.0, 4)
    built = load_or_tabulate(table.line_type, spans, heights, 1025.0, 9.80665, tmp_path)
    assert len(list(tmp_path.glob("mooring-table-*.npz"))) == 1

    def refuse(*args, **kwargs):
        raise AssertionError("the cached table should have been read")

    monkeypatch.setattr(mooring_model, "tabulate", refuse)
    again = load_or_tabulate(table.line_type, spans, heights, 1025.0, 9.80665, tmp_path)
    assert np.array_equal(again.horizontal, built.horizontal)
    with pytest.raises(AssertionError, match="cached table"):  # another density, another key
        load_or_tabulate(table.line_type, spans, heights, 1020.0, 9.80665, tmp_path)
    assert not list(tmp_path.glob("*.tmp"))  # atomic write left no temporary file
