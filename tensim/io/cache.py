"""Where tensim keeps its caches, and the on-disk array cache.

Two caches, both safe to delete (everything in them is recomputed on the next run):

- **Mooring tables** (fairlead forces of each line type, pretension spans): ``.npz`` files in
  ``$TENSIM_CACHE`` when it is set, else in ``.tensim-cache/`` beside the case file
  (:func:`case_cache_dir`). Each file is keyed by a SHA-256 hash of everything that
  determines it (:func:`cache_key`), so a changed input never reads a stale table.
- **Compiled kernels** (numba ``cache=True``): numba's own cache, ``__pycache__`` beside each
  module, or ``$NUMBA_CACHE_DIR`` when it is set (:func:`numba_cache_dir`).

Files are written atomically (:mod:`tensim.io.atomic`); an unreadable file is recomputed.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np

from tensim.io.atomic import atomic_path

LOG = logging.getLogger(__name__)

#: Environment variables that move the caches.
CACHE_ENV = "TENSIM_CACHE"
NUMBA_CACHE_ENV = "NUMBA_CACHE_DIR"
#: Folder created beside the case file when ``$TENSIM_CACHE`` is not set.
CACHE_FOLDER = ".tensim-cache"
#: Largest total size of a cache folder [MB] (least recently used files deleted beyond it).
CACHE_MAX_MB = 2000.0
CACHE_MAX_ENV = "TENSIM_CACHE_MAX_MB"
#: Entry of each cache file holding its full key (checked on reading).
KEY_ENTRY = "_cache_key"


def case_cache_dir(case_path: Path) -> Path:
    """Cache folder of a case: ``$TENSIM_CACHE`` if set, else ``.tensim-cache/`` beside it."""
    value = os.environ.get(CACHE_ENV)
    return Path(value) if value else Path(case_path).resolve().parent / CACHE_FOLDER


def source_cache_dir(source: str | Path) -> Path:
    """:func:`case_cache_dir` of a case loaded from ``source`` (the working folder's when
    ``source`` is no file, e.g. a case built in memory)."""
    path = Path(source)
    return case_cache_dir(path if path.exists() else Path.cwd() / "case.yaml")


def numba_cache_dir() -> Path | None:
    """``$NUMBA_CACHE_DIR`` when set; None means numba's default (``__pycache__`` beside
    each compiled module)."""
    value = os.environ.get(NUMBA_CACHE_ENV)
    return Path(value) if value else None


def cache_key(payload: dict[str, object]) -> str:
    """SHA-256 (hex) of a payload of numbers, arrays, strings and dataclasses.

    Floats are hashed exactly (``float.hex``), so two inputs share a key only when they are
    bit-for-bit equal.
    """
    text = json.dumps(payload, sort_keys=True, default=_jsonable)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _jsonable(value: object) -> object:
    if isinstance(value, np.ndarray):
        if np.iscomplexobj(value):
            return [[float(v.real).hex(), float(v.imag).hex()] for v in value.ravel()]
        return [float(v).hex() for v in value.ravel()]
    if isinstance(value, float):
        return value.hex()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.asdict(value)
    raise TypeError(f"not serialisable in a cache key: {type(value).__name__}")


def cached_arrays(
    cache_dir: Path | None,
    prefix: str,
    payload: dict[str, object],
    compute: Callable[[], dict[str, np.ndarray]],
) -> dict[str, np.ndarray]:
    """Arrays from ``<cache_dir>/<prefix>-<hash>.npz``, computed and stored when absent.

    The file holds the full key (entry ``KEY_ENTRY``); a file whose key differs is
    recomputed.

    ``cache_dir`` None disables the cache. A file that cannot be read is recomputed, one
    that cannot be written is skipped (both with a warning).
    """
    if cache_dir is None:
        return compute()
    key = cache_key(payload)
    path = Path(cache_dir) / f"{prefix}-{key[:20]}.npz"
    if path.is_file():
        try:
            with np.load(path, allow_pickle=False) as stored:
                if KEY_ENTRY not in stored.files or str(stored[KEY_ENTRY]) == key:
                    return {name: stored[name] for name in stored.files if name != KEY_ENTRY}
            LOG.warning("cache %s holds another key: recomputing", path)
        except (OSError, ValueError) as exc:
            LOG.warning("cache %s unreadable (%s): recomputing", path, exc)
    arrays = compute()
    try:
        with atomic_path(path) as tmp, open(tmp, "wb") as stream:
            np.savez(stream, **arrays, **{KEY_ENTRY: np.array(key)})  # type: ignore[arg-type]
        prune(Path(cache_dir), keep=path)
    except OSError as exc:
        LOG.warning("cache %s not written (%s)", path, exc)
    return arrays


def prune(cache_dir: Path, keep: Path | None = None) -> None:
    """Delete the least recently used ``.npz`` files of ``cache_dir`` until they take at
    most ``$TENSIM_CACHE_MAX_MB`` (default ``CACHE_MAX_MB``) megabytes (a sweep writes a
    few tens of MB of kinematics per point)."""
    limit = float(os.environ.get(CACHE_MAX_ENV, CACHE_MAX_MB)) * 1e6
    files = []
    for item in cache_dir.glob("*.npz"):
        try:
            stat = item.stat()
        except OSError:
            continue
        files.append((max(stat.st_atime, stat.st_mtime), stat.st_size, item))
    total = sum(size for _, size, _ in files)
    for _, size, item in sorted(files):
        if total <= limit:
            break
        if item != keep:
            item.unlink(missing_ok=True)
            total -= size
