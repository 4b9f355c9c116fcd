"""On-disk cache of the connected state before a disconnect
(docs/theory.md#connected-state-cache).

Every disconnect of one case (a phase study's points, a set-down or valve design loop) starts
from the same connected run up to :func:`tensim.solver.disconnect.pre_release_time`: it
depends on neither the ``disconnect`` section nor the valve (``tensioner.anti_recoil``) nor
``mud`` (all of them act only after that time). That state is stored once as
``connected-<key>.npz`` in the case's cache folder (:func:`tensim.io.cache.case_cache_dir`)
and reused. The key is the SHA-256 of

- the resolved case (``Case.model_dump(mode="json")``) without ``name``, ``description``,
  ``disconnect``, ``mud`` and ``tensioner.anti_recoil``,
- the stop time of the stored state [s] (exact float),
- the tensim version, the layout version below and a hash of the source of the modules that
  run the connected part, so that a code change never reads a stale state.

Concurrent computations of one key (the workers of a sweep) are serialised with a lock file
beside it: the first computes and writes, the others wait and read.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import logging
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from tensim._version import __version__
from tensim.io.atomic import atomic_path
from tensim.io.cache import cache_key, case_cache_dir
from tensim.solver import imex_inputs as inputs
from tensim.solver.coupled_model import CoupledModel

LOG = logging.getLogger(__name__)

#: Bumped whenever the stored layout changes (part of the key).
LAYOUT_VERSION = 1
#: Modules whose code determines the connected state (their source is hashed into the key).
_CODE = ("imex_kernel", "coupled_kernel", "imex_inputs", "coupled_model", "connection")
_PARTS = ("state", "work", "outputs", "tensioner")


def _code_hash() -> str:
    digest = hashlib.sha256()
    here = Path(__file__).resolve().parent
    for name in _CODE:
        path = here / f"{name}.py"
        if path.is_file():
            digest.update(path.read_bytes())
    return digest.hexdigest()


def connected_key(model: CoupledModel, stop_time: float) -> str:
    """Cache key (hex) of the connected state of ``model``'s case at ``stop_time`` [s]."""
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
        "code": _code_hash(),
    }
    return cache_key(payload)


def cache_folder(model: CoupledModel) -> Path:
    """The case's cache folder (beside the case file, or the working folder)."""
    source = Path(model.case.source)
    return case_cache_dir(source if source.exists() else Path.cwd() / "case.yaml")


def to_arrays(connected: Any) -> dict[str, np.ndarray]:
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


def from_arrays(model: CoupledModel, arrays: dict[str, np.ndarray]) -> Any:
    """The connected state stored by :func:`to_arrays`, rebuilt on fresh inputs of ``model``
    (raises KeyError/ValueError when the layout does not match)."""
    from tensim.solver.disconnect import ConnectedState

    ten = inputs.tensioner_inputs(model)
    fresh = {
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


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as stream:
        fcntl.flock(stream, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(stream, fcntl.LOCK_UN)


def cached_connected(
    model: CoupledModel,
    stop_time: float,
    compute: Callable[[CoupledModel, float], Any],
    folder: Path | None = None,
) -> Any:
    """The connected state at ``stop_time`` [s]: read from the cache, or ``compute(model,
    stop_time)`` and stored. ``folder`` None: :func:`cache_folder`. Its ``wall`` is the
    wall time of the run that computed it; ``metadata`` of the result says if it was read."""
    folder = cache_folder(model) if folder is None else folder
    path = folder / f"connected-{connected_key(model, stop_time)[:20]}.npz"
    try:
        with _locked(path.with_suffix(".lock")):
            if path.is_file():
                try:
                    with np.load(path, allow_pickle=False) as stored:
                        state = from_arrays(model, {name: stored[name] for name in stored.files})
                    LOG.info("connected state read from %s", path)
                    state.cached = True
                    return state
                except (OSError, ValueError, KeyError) as exc:
                    LOG.warning("connected state %s unreadable (%s): recomputing", path, exc)
            state = compute(model, stop_time)
            with atomic_path(path) as tmp, open(tmp, "wb") as stream:
                np.savez(stream, **to_arrays(state))  # type: ignore[arg-type]
            return state
    except OSError as exc:  # no writable cache folder: run without it
        LOG.warning("connected-state cache at %s not usable (%s)", path, exc)
        return compute(model, stop_time)
