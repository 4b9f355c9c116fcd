"""The connected-state cache of disconnect runs (docs/theory.md#connected-state-cache): a
release from a stored state equals one from the state computed in memory bit for bit, and
the key ignores exactly what acts after the stored time."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from coupled_runs import CASES

import tensim
from tensim.io.cache import cache_key
from tensim.io.state_cache import locked_arrays
from tensim.solver import disconnect as dc
from tensim.solver.connected_cache import cached_connected, connected_payload
from tensim.solver.coupled_model import build_coupled_model

SHORT = [
    "solver.duration=45",
    "output.transient=10",
    "disconnect={phase_deg: 90, settle_time: 20, fit_periods: 1, "
    "set_down: {tension: 5.0 MN, duration: 5}, lmrp: {mass: 150 t, volume: 19.1}}",
]


def _store(folder: Path):
    def store(source, prefix, payload, compute):
        return locked_arrays(source, prefix, payload, compute, folder=folder)

    return store


def connected_key(model, stop_time: float) -> str:
    return cache_key(connected_payload(model, stop_time))


def _case(*extra: str) -> tensim.Case:
    return tensim.load_case(CASES / "disconnect.yaml", overrides=[*SHORT, *extra])


def _release(model, connected):
    case = model.case
    connected = dc.run_connected(model, case.disconnect.settle_time, connected=connected)
    return dc.branch(model, connected, dc.release_time_of(model, connected))


def test_a_release_from_the_cache_equals_one_from_memory(tmp_path: Path) -> None:
    case = _case()
    model = build_coupled_model(case)
    t_pre = dc.pre_release_time(case)
    assert t_pre == pytest.approx(15.0)
    direct = _release(model, dc.run_connected(model, t_pre))
    computed = cached_connected(model, t_pre, dc.run_connected, _store(tmp_path))
    assert not computed.cached
    assert len(list(tmp_path.glob("connected-*.npz"))) == 1
    read = cached_connected(model, t_pre, dc.run_connected, _store(tmp_path))
    assert read.cached
    from_cache = _release(model, read)
    assert from_cache.metadata["connected_state_cached"] is True
    for name, data in direct.channels.items():
        np.testing.assert_array_equal(from_cache.channels[name], data, err_msg=name)
    for name in ("disconnect_status", "lmrp_clearance_min", "stroke_min", "release_time"):
        assert from_cache.summary[name] == direct.summary[name]


def test_the_key_ignores_what_acts_after_the_stored_time() -> None:
    base = build_coupled_model(_case())
    key = connected_key(base, 15.0)

    def key_of(*extra: str) -> str:
        return connected_key(dataclasses.replace(base, case=_case(*extra)), 15.0)

    assert key_of("name=other", "disconnect.phase_deg=200") == key
    assert key_of("tensioner.anti_recoil.min_area=0.003", "mud.plastic_viscosity=0.05") == key
    assert key_of("disconnect.set_down.tension=4.9 MN") == key
    assert key_of("waves.amplitude=4.0") != key
    assert key_of("riser.internal_fluid_density=1400") != key
    assert connected_key(base, 16.0) != key


def test_an_unreadable_cache_file_is_recomputed(tmp_path: Path) -> None:
    case = _case()
    model = build_coupled_model(case)
    t_pre = dc.pre_release_time(case)
    cached_connected(model, t_pre, dc.run_connected, _store(tmp_path))
    (path,) = tmp_path.glob("connected-*.npz")
    path.write_bytes(b"not an npz file")
    again = cached_connected(model, t_pre, dc.run_connected, _store(tmp_path))
    assert not again.cached and again.step == int(round(t_pre / model.dt))


def test_a_release_after_the_run_is_a_run_error() -> None:
    from tensim.errors import RunError

    case = _case("solver.duration=25")  # the 90 deg phase after 20 s falls at 26.1 s
    with pytest.raises(RunError, match="lengthen solver.duration"):
        tensim.run(case)
