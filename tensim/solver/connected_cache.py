"""The connected state before a disconnect as named arrays, and its cache key
(docs/theory.md#connected-state-cache).

Every disconnect of one case (a phase study's points, a set-down or valve design loop) starts
from the same connected run up to :func:`tensim.solver.disconnect.pre_release_time`: it
depends on neither the ``disconnect`` section nor the valve (``tensioner.anti_recoil``) nor
``mud`` (all of them act only after that time). :func:`cached_connected` hands that state,
as arrays, to a ``store`` (``tensim.io.state_cache.locked_arrays``: ``connected-<key>.npz``
in the case's cache folder, shared by concurrent runs) and rebuilds it. The key is the
SHA-256 of

- the resolved case (``Case.model_dump(mode="json")``) without ``name``, ``description``,
  ``disconnect``, ``mud`` and ``tensioner.anti_recoil``,
- the stop time of the stored state [s] (exact float),
- the tensim version, the layout version below and the hash of the whole package's source
  (:func:`tensim.model.cached.source_hash`), so that a code change never reads a stale state.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from tensim._version import __version__
from tensim.model.cached import source_hash
from tensim.solver import imex_inputs as inputs
from tensim.solver.coupled_model import CoupledModel

#: store(source, prefix, payload, compute) -> (arrays, read from the cache)
Store = Callable[[str, str, dict, Callable[[], dict[str, np.ndarray]]], tuple[dict, bool]]


@dataclass
class ConnectedState:
    """The connected run advanced to ``step`` (copied before each branch)."""

    step: int
    state: inputs.State
    work: inputs.Work
    outputs: inputs.Outputs
    tensioner: inputs.Tensioner
    wall: float  # [s] of the connected run that computed it
    cached: bool = False  # read from the connected-state cache


#: Bumped whenever the stored layout changes (part of the key).
LAYOUT_VERSION = 1
_PARTS = ("state", "work", "outputs", "tensioner")


def connected_payload(model: CoupledModel, stop_time: float) -> dict[str, object]:
    """What the connected state of ``model``'s case at ``stop_time`` [s] depends on (the
    cache key is its SHA-256)."""
    data = model.case.model_dump(mode="json")
    for name in ("name", "description", "disconnect", "mud"):
        data.pop(name, None)
    if isinstance(data.get("tensioner"), dict):
        data["tensioner"].pop("anti_recoil", None)
    payload: dict[str, object] = {
        "case": data,
        "stop_time": float(stop_time),
        "version": __version__,
        "layout": LAYOUT_VERSION,
        "code": source_hash(),
    }
    return payload


def to_arrays(connected: ConnectedState) -> dict[str, np.ndarray]:
    """Flat ``{part.field: array}`` of a connected state (scalars as 0-d arrays)."""
    arrays: dict[str, np.ndarray] = {
        "step": np.asarray(connected.step),
        "wall": np.asarray(connected.wall),
    }
    for part in _PARTS:
        values = getattr(connected, part)
        for field in values._fields:
            arrays[f"{part}.{field}"] = np.asarray(getattr(values, field))
    return arrays


def from_arrays(model: CoupledModel, arrays: dict[str, np.ndarray]) -> ConnectedState:
    """The connected state stored by :func:`to_arrays`, rebuilt on fresh inputs of ``model``
    (raises KeyError/ValueError when the layout does not match)."""
    ten = inputs.tensioner_inputs(model)
    fresh: dict[str, Any] = {
        "tensioner": ten,
        "state": inputs.initial_state(model, ten),
        "work": inputs.workspace(model, ten.cyl_x.size),
        "outputs": inputs.outputs(model, inputs.window(model), model.probes[0].size),
    }
    parts = {}
    for part, values in fresh.items():
        rebuilt = {}
        for field in values._fields:
            old = getattr(values, field)
            stored = arrays[f"{part}.{field}"]
            if isinstance(old, np.ndarray):
                if stored.shape != old.shape or stored.dtype != old.dtype:
                    raise ValueError(f"{part}.{field}: stored {stored.shape} {stored.dtype}")
                rebuilt[field] = np.array(stored)
            else:
                rebuilt[field] = type(old)(stored.item())
        parts[part] = values._replace(**rebuilt)
    return ConnectedState(
        int(arrays["step"]),
        parts["state"],
        parts["work"],
        parts["outputs"],
        parts["tensioner"],
        float(arrays["wall"]),
    )


def cached_connected(
    model: CoupledModel,
    stop_time: float,
    compute: Callable[[CoupledModel, float], ConnectedState],
    store: Store | None,
) -> ConnectedState:
    """The connected state at ``stop_time`` [s] through ``store`` (None: computed)."""
    if store is None:
        return compute(model, stop_time)
    payload = connected_payload(model, stop_time)
    arrays, read = store(
        model.case.source, "connected", payload, lambda: to_arrays(compute(model, stop_time))
    )
    try:
        state = from_arrays(model, arrays)
    except (KeyError, ValueError):  # a stored layout that does not fit: recompute
        return compute(model, stop_time)
    state.cached = read
    return state
