"""On-disk cache of the start-up arrays that are pure functions of a case
(docs/user-guide.md#caches).

The wave kinematics at the riser nodes and the hull-drag strips, and the riser's static
shape, cost about a second per run and depend only on numbers of the case. They are kept
in :func:`tensim.io.cache.cached_arrays` files keyed by everything they are computed from:
the explicit inputs of the computation (``payload``) and the source code of the tensim
package (:func:`source_hash`), so an edited model never reads a stale file. The key is
stored in the file too and checked on reading. ``TENSIM_NO_CACHE=1`` turns the cache off.
"""

from __future__ import annotations

import functools
import hashlib
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np

from tensim.io.cache import cached_arrays, source_cache_dir

PACKAGE = Path(__file__).resolve().parents[1]
#: Set to 1 to compute everything afresh (no cache files read or written).
NO_CACHE_ENV = "TENSIM_NO_CACHE"


@functools.cache
def source_hash() -> str:
    """SHA-256 (hex) of every ``.py`` file of the tensim package (path and contents)."""
    digest = hashlib.sha256()
    for path in sorted(PACKAGE.rglob("*.py")):
        digest.update(str(path.relative_to(PACKAGE)).encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def cache_dir_of(source: str) -> Path | None:
    """Cache folder of a case loaded from ``source`` (the working folder's when the case
    was not read from a file); None when ``TENSIM_NO_CACHE`` is set."""
    if os.environ.get(NO_CACHE_ENV, "") not in ("", "0"):
        return None
    return source_cache_dir(source)


def cached_case_arrays(
    source: str,
    prefix: str,
    payload: dict[str, object],
    compute: Callable[[], dict[str, np.ndarray]],
) -> dict[str, np.ndarray]:
    """``compute()`` through the cache of the case at ``source`` (see the module)."""
    return cached_arrays(cache_dir_of(source), prefix, {"code": source_hash(), **payload}, compute)
