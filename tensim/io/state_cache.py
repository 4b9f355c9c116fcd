"""On-disk cache of solver states as named arrays, shared by concurrent runs
(docs/theory.md#connected-state-cache).

``<folder>/<prefix>-<key>.npz``, the key the SHA-256 of a payload
(:func:`tensim.io.cache.cache_key`); the folder is :func:`tensim.io.cache.case_cache_dir` of
the case file (or of the working folder when the case was not loaded from a file). A lock
file beside it serialises concurrent computations of one key: the first computes and
writes (atomically), the others wait and read. An unreadable file is recomputed; a folder
that cannot be written runs without the cache.
"""

from __future__ import annotations

import contextlib
import fcntl
import logging
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from tensim.io.atomic import atomic_path
from tensim.io.cache import cache_key, source_cache_dir

LOG = logging.getLogger(__name__)


@contextlib.contextmanager
def _locked(path: Path) -> Iterator[None]:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as stream:
        fcntl.flock(stream, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(stream, fcntl.LOCK_UN)


def locked_arrays(
    source: str,
    prefix: str,
    payload: dict[str, object],
    compute: Callable[[], dict[str, np.ndarray]],
    folder: Path | None = None,
) -> tuple[dict[str, np.ndarray], bool]:
    """(arrays, read from the cache) for ``payload``: read, or computed and stored."""
    folder = source_cache_dir(source) if folder is None else Path(folder)
    path = folder / f"{prefix}-{cache_key(payload)[:20]}.npz"
    try:
        with _locked(path.with_suffix(".lock")):
            if path.is_file():
                try:
                    with np.load(path, allow_pickle=False) as stored:
                        arrays = {name: stored[name] for name in stored.files}
                    LOG.info("state read from %s", path)
                    return arrays, True
                except (OSError, ValueError) as exc:
                    LOG.warning("state %s unreadable (%s): recomputing", path, exc)
            arrays = compute()
            with atomic_path(path) as tmp, open(tmp, "wb") as stream:
                np.savez(stream, **arrays)  # type: ignore[arg-type]
            return arrays, False
    except OSError as exc:  # no writable cache folder: run without it
        LOG.warning("state cache at %s not usable (%s)", path, exc)
        return compute(), False
