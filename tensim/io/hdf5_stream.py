"""Streaming HDF5 writer: a long run's channels appended chunk by chunk
(docs/user-guide.md#outputs).

The file has the layout of :mod:`tensim.io.hdf5` (one run group, ``time``, one dataset per
channel with ``units`` / ``long_name``, ``static/``, the summary and metadata as JSON
attributes, ``complete``), so :func:`tensim.io.hdf5.read_result` reads it unchanged. The
datasets grow along time (chunked; filters of :func:`tensim.io.hdf5.storage_filters`);
the run's arrays are never held whole: samples are kept until they fill whole chunks,
which are written once each (appending a few rows at a time to a compressed chunk would
decompress and recompress it every time).
The file is written beside its target and renamed into place by :meth:`StreamWriter.close`
(atomic, as :func:`tensim.io.hdf5.write_result`); a run that fails or is interrupted is
closed with ``complete = False`` and keeps the samples written so far.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import h5py
import numpy as np

from tensim._version import __version__
from tensim.channels import describe
from tensim.io.hdf5 import storage_filters
from tensim.result import Result, jsonable

#: Samples per HDF5 chunk along time.
CHUNK_SAMPLES = 4096


class StreamWriter:
    """Append-only writer of one run group at ``path`` (see the module)."""

    def __init__(self, path: Path, name: str) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        # whole chunks are written once each: no chunk cache (it would keep them all)
        self.file = h5py.File(self.tmp, "w", rdcc_nbytes=0)
        self.group = self.file.create_group(name)
        self.samples = 0
        self.pending: dict[str, list[np.ndarray]] = {}
        self.pending_rows = 0

    def __call__(self, time: np.ndarray, channels: dict[str, np.ndarray]) -> None:
        """Append samples: ``time`` (n,) [s] and channels whose first axis is time (the same
        channels every call; copied, so the caller may reuse its buffers)."""
        rows = int(np.asarray(time).shape[0])
        arrays = {"time": np.asarray(time, dtype=float), **channels}
        for name, data in arrays.items():
            self.pending.setdefault(name, []).append(np.array(data))
        self.samples += rows
        self.pending_rows += rows
        if self.pending_rows >= CHUNK_SAMPLES:
            self._flush(self.pending_rows - self.pending_rows % CHUNK_SAMPLES)

    def _flush(self, rows: int) -> None:
        """Write the first ``rows`` pending samples of every dataset."""
        if rows == 0:
            return
        for name, parts in self.pending.items():
            data = np.concatenate(parts)
            self._append(name, data[:rows])
            self.pending[name] = [data[rows:]]
        self.pending_rows -= rows

    def _append(self, name: str, data: np.ndarray) -> None:
        if name not in self.group:
            ds = self.group.create_dataset(
                name,
                shape=(0, *data.shape[1:]),
                maxshape=(None, *data.shape[1:]),
                dtype=data.dtype,
                chunks=(CHUNK_SAMPLES, *data.shape[1:]),
                **storage_filters(name),
            )
            ds.attrs["units"], ds.attrs["long_name"] = describe(name)
        ds = self.group[name]
        start = ds.shape[0]
        ds.resize(start + data.shape[0], axis=0)
        ds[start:] = data

    def close(self, result: Result) -> Path:
        """Write the summary, metadata and static arrays of ``result``, close and move the
        file into place; returns the path."""
        self._flush(self.pending_rows)
        meta = result.metadata
        f = self.file
        f.attrs["tensim_version"] = __version__
        f.attrs["case_yaml"] = str(meta.get("case_yaml", ""))
        f.attrs["seed"] = int(meta.get("seed", -1))
        f.attrs["wall_time"] = float(meta.get("wall_time", math.nan))
        f.attrs["complete"] = bool(meta.get("complete", False))
        self.group.attrs["summary_json"] = json.dumps(jsonable(result.summary))
        rest = {k: v for k, v in meta.items() if k != "case_yaml"}
        self.group.attrs["metadata_json"] = json.dumps(jsonable(rest))
        if "time" not in self.group:
            self._append("time", np.zeros(0))
        if result.static:
            static = self.group.create_group("static")
            for name, data in result.static.items():
                ds = static.create_dataset(name, data=data)
                ds.attrs["units"], ds.attrs["long_name"] = describe(name)
        f.close()
        os.replace(self.tmp, self.path)
        return self.path

    def discard(self) -> None:
        """Close and delete the temporary file (nothing is written at ``path``)."""
        try:
            self.file.close()
        finally:
            self.tmp.unlink(missing_ok=True)
