"""The long-run paths give the results of the ordinary ones
(docs/theory.md#coupled-integrator).

- kinematics tabulated per block of simulated time (``kinematics_blocked``) against the
  whole-run tables: the same rows of the same grid, so the summary agrees to rounding;
- channels streamed to the HDF5 file chunk by chunk (tensim/io/hdf5_stream.py) against the
  file written whole (tensim/io/hdf5.py): the same datasets, bit for bit;
- the radiation step in modal coordinates against the dense zero-order-hold step;
- a cache file whose stored key differs from the requested one is recomputed.
"""

from __future__ import annotations

import numpy as np
import pytest
from coupled_runs import CASES, SHORT

import tensim
from tensim import api
from tensim.io.cache import cached_arrays
from tensim.io.hdf5 import read_result
from tensim.solver import coupled_model

SUMMARY = ("tension_min", "tension_max", "stroke_min", "stroke_max", "flex_joint_angle_max")


def test_blocked_kinematics_reproduce_the_whole_run_tables(monkeypatch):
    case = tensim.load_case(CASES / "irregular.yaml", list(SHORT))
    whole = tensim.run(case)
    monkeypatch.setattr(coupled_model, "KINEMATICS_TABLE_LIMIT", 0.0)
    monkeypatch.setattr("tensim.solver.coupled.BLOCK_TIME", 60.0)  # several blocks
    blocked = tensim.run(case)
    for name in SUMMARY:
        assert blocked.summary[name] == pytest.approx(whole.summary[name], rel=1e-9)
    assert np.max(np.abs(blocked["heave"] - whole["heave"])) < 1e-8


@pytest.mark.parametrize("chunk", [4096, 64])  # 64: whole chunks written as runs go on
def test_streamed_file_equals_the_file_written_whole(tmp_path, monkeypatch, chunk):
    case = tensim.load_case(CASES / "regular1.yaml", ["solver.duration=60", "output.transient=20"])
    api.run_and_write(case, tmp_path / "whole")
    monkeypatch.setattr(api, "STREAM_SAMPLES", 10)
    monkeypatch.setattr("tensim.io.hdf5_stream.CHUNK_SAMPLES", chunk)
    api.run_and_write(case, tmp_path / "streamed")
    a = read_result(tmp_path / "whole" / "regular1.h5")
    b = read_result(tmp_path / "streamed" / "regular1.h5")
    assert b.complete and np.array_equal(a.time, b.time)
    assert set(a.channels) == set(b.channels)
    for name in a.channels:
        assert np.array_equal(a[name], b[name], equal_nan=True), name
    for name in ("tension_range", "riser_stress_max", "riser_bending_moment_max"):
        assert b.summary[name] == a.summary[name]


def test_modal_radiation_step_equals_the_dense_step():
    from tensim.solver import imex_inputs as inputs
    from tensim.solver.loop_tables import modal_radiation_step, radiation_step

    model = coupled_model.build_coupled_model(
        tensim.load_case(CASES / "regular1.yaml", ["solver.duration=10", "output.transient=0"])
    )
    pl = inputs.platform_inputs(model)
    n = pl.phi.shape[0]
    dense, modal, work = np.zeros(n), np.zeros(n), np.zeros(n)
    largest, error = 0.0, 0.0
    for k in range(2000):
        v = np.sin(0.01 * k * np.arange(1, 7))
        f_dense, f_modal = np.zeros(6), np.zeros(6)
        radiation_step(
            pl.phi, pl.gamma, pl.cr, pl.block_start, pl.block_in, pl.block_out, dense, work, v,
            f_dense,
        )  # fmt: skip
        modal_radiation_step(pl, modal, work, v, f_modal)
        largest = max(largest, float(np.max(np.abs(f_dense))))
        error = max(error, float(np.max(np.abs(f_modal - f_dense))))
    assert pl.rad_val.size < 3 * n  # block diagonal: at most two entries per row
    assert error < 1e-10 * largest


def test_cache_folder_is_pruned_to_its_size_limit(tmp_path, monkeypatch):
    monkeypatch.setenv("TENSIM_CACHE_MAX_MB", "0.002")  # 2 kB: room for one file
    for k in range(3):
        cached_arrays(tmp_path, f"x{k}", {"k": float(k)}, lambda: {"a": np.zeros(100)})
    assert [p.name[:2] for p in tmp_path.glob("*.npz")] == ["x2"]  # the newest is kept


def test_cache_file_with_another_key_is_recomputed(tmp_path):
    calls = []

    def compute():
        calls.append(1)
        return {"a": np.arange(3.0)}

    cached_arrays(tmp_path, "x", {"k": 1.0}, compute)
    cached_arrays(tmp_path, "x", {"k": 1.0}, compute)
    assert len(calls) == 1
    (path,) = tmp_path.glob("x-*.npz")
    with np.load(path) as stored:
        arrays = {name: stored[name] for name in stored.files}
    arrays["_cache_key"] = np.array("another key")
    np.savez(path, **arrays)
    assert np.array_equal(cached_arrays(tmp_path, "x", {"k": 1.0}, compute)["a"], np.arange(3.0))
    assert len(calls) == 2


def test_envelopes_of_a_failed_run_skip_its_unfilled_samples():
    # a run that fails inside its statistics window leaves its later samples NaN (and may
    # end in non-finite values): the envelopes are those of the finite samples, and NaN
    # when there are none, never an error
    from tensim.solver.coupled import _riser_envelopes

    model = coupled_model.build_coupled_model(
        tensim.load_case(CASES / "regular1.yaml", ["solver.duration=10", "output.transient=0"])
    )
    n_el = model.riser_x.size - 1
    rows = 5
    moment = np.full((rows, n_el + 1), np.nan)
    tension = np.full((rows, n_el), np.nan)
    moment[:2] = 1.0e4  # two finite samples [N m], then the failure
    tension[:2] = 6.0e6
    moment[1, 3] = 3.0e4
    keep = np.ones(rows, dtype=bool)
    channels = {"riser_bending_moment": moment, "riser_effective_tension": tension}
    envelope = _riser_envelopes(model, channels, keep)
    assert envelope["riser_bending_moment_max"] == 3.0e4
    assert np.isfinite(envelope["riser_stress_max"]) and envelope["riser_stress_max"] > 0.0
    empty = _riser_envelopes(model, {k: np.full_like(v, np.nan) for k, v in channels.items()}, keep)
    assert np.isnan(empty["riser_stress_max"]) and np.isnan(empty["riser_bending_moment_max"])
