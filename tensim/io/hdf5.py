"""Result HDF5 files (SPEC Sec. 9): one group per run, datasets with ``units``/``long_name``.

Layout::

    /                 attrs: tensim_version, case_yaml, seed, wall_time, complete
    /<run name>/      attrs: summary_json, metadata_json
        time          (n,)        units "s"
        <channel>     (n, ...)    units, long_name from tensim.channels
        static/<name> time-independent arrays (riser_node_z)
        series/       per-solver-step records of the statistics window (write_series):
          time        (m,)        dimension scale "time"
          theta       (p,)        dimension scale "theta" (when static has theta)
          <name>      (m, ...)    fatigue_stress_<location> is (time, theta)

Readable with h5py or xarray without tensim. Written atomically.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from tensim import __version__
from tensim.channels import describe
from tensim.io.atomic import atomic_path
from tensim.result import Result


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return value


def _unjson(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _unjson(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_unjson(v) for v in value]
    if value in ("nan", "inf", "-inf"):
        return float(value)
    return value


def _write(result: Result, target: Any) -> None:
    """Write ``result`` into an HDF5 file at ``target`` (a path or a binary file object)."""
    meta = result.metadata
    with h5py.File(target, "w") as f:
        f.attrs["tensim_version"] = __version__
        f.attrs["case_yaml"] = str(meta.get("case_yaml", ""))
        f.attrs["seed"] = int(meta.get("seed", -1))
        f.attrs["wall_time"] = float(meta.get("wall_time", math.nan))
        f.attrs["complete"] = bool(meta.get("complete", False))
        group = f.create_group(result.name)
        group.attrs["summary_json"] = json.dumps(_jsonable(result.summary))
        rest = {k: v for k, v in meta.items() if k != "case_yaml"}
        group.attrs["metadata_json"] = json.dumps(_jsonable(rest))
        ds = group.create_dataset("time", data=result.time)
        ds.attrs["units"], ds.attrs["long_name"] = describe("time")
        for name, data in result.channels.items():
            ds = group.create_dataset(name, data=data, compression="gzip", compression_opts=1)
            ds.attrs["units"], ds.attrs["long_name"] = describe(name)
        if result.static:
            static = group.create_group("static")
            for name, data in result.static.items():
                ds = static.create_dataset(name, data=data)
                ds.attrs["units"], ds.attrs["long_name"] = describe(name)
        if result.series:
            write_series(group, result.series, result.static.get("theta"))


def write_series(group: h5py.Group, series: dict[str, np.ndarray], theta: Any = None) -> None:
    """Write per-step ``series`` (with its own ``time``) into ``group/series``.

    ``time`` is a dimension scale of axis 0; axis 1 of ``fatigue_stress_*`` is the ``theta``
    [rad] scale (when given) and of ``probe_*`` a ``location`` index scale, so xarray
    (h5netcdf) reads them as (time, theta) and (time, location); other arrays of more than
    one axis carry no scales (h5netcdf refuses a mix). Units from :mod:`tensim.channels`.
    """
    sub = group.create_group("series")
    scales = {"time": _scale(sub, "time", np.asarray(series["time"]))}
    if theta is not None:
        scales["theta"] = _scale(sub, "theta", np.asarray(theta))
    for name, data in series.items():
        if name == "time":
            continue
        data = np.asarray(data)
        ds = sub.create_dataset(name, data=data, compression="gzip", compression_opts=1)
        ds.attrs["units"], ds.attrs["long_name"] = describe(name)
        second = None
        if data.ndim == 2 and name.startswith("fatigue_stress_"):
            second = scales.get("theta")
        elif data.ndim == 2 and name.startswith("probe_"):
            if "location" not in scales:
                scales["location"] = _scale(sub, "location", np.arange(data.shape[1]))
            second = scales["location"]
        if data.ndim == 1 or second is not None:
            ds.dims[0].attach_scale(scales["time"])
        if second is not None:
            ds.dims[1].attach_scale(second)


def _scale(group: h5py.Group, name: str, data: np.ndarray) -> h5py.Dataset:
    ds = group.create_dataset(name, data=data)
    ds.attrs["units"], ds.attrs["long_name"] = describe(name)
    ds.make_scale(name)
    return ds


def read_series(group: h5py.Group) -> dict[str, np.ndarray]:
    """The ``series`` subgroup written by :func:`write_series` (the ``theta`` and
    ``location`` scales left out: ``theta`` is in ``static``); empty when absent."""
    if "series" not in group:
        return {}
    return {k: np.asarray(v) for k, v in group["series"].items() if k not in ("theta", "location")}


def write_result(result: Result, path: Path) -> Path:
    """Write ``result`` to ``path`` atomically; returns the path."""
    with atomic_path(path) as tmp:
        _write(result, tmp)
    return path


def result_bytes(result: Result) -> bytes:
    """The HDF5 file of ``result`` as bytes (built where the run ran, e.g. a sweep worker,
    so the client only writes them: :func:`write_bytes`)."""
    buffer = io.BytesIO()
    _write(result, buffer)
    return buffer.getvalue()


def write_bytes(data: bytes, path: Path) -> Path:
    """Write the bytes of :func:`result_bytes` to ``path`` atomically; returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return path


def read_result(path: str | Path) -> Result:
    """Read the first run group of a tensim HDF5 file into a :class:`Result`."""
    path = Path(path)
    with h5py.File(path, "r") as f:
        names = [k for k in f.keys() if isinstance(f[k], h5py.Group)]
        if not names:
            raise ValueError(f"{path}: no run group in this file")
        group = f[names[0]]
        metadata = _unjson(json.loads(group.attrs.get("metadata_json", "{}")))
        metadata["complete"] = bool(f.attrs.get("complete", False))
        metadata["case_yaml"] = str(f.attrs.get("case_yaml", ""))
        metadata["tensim_version"] = str(f.attrs.get("tensim_version", ""))
        summary = _unjson(json.loads(group.attrs.get("summary_json", "{}")))
        channels = {
            k: np.asarray(group[k])
            for k in group.keys()
            if k not in ("time", "static") and isinstance(group[k], h5py.Dataset)
        }
        static = {k: np.asarray(v) for k, v in group["static"].items()} if "static" in group else {}
        series = read_series(group)
        return Result(
            names[0], np.asarray(group["time"]), channels, summary, metadata, static, series
        )


def is_complete(path: Path) -> bool:
    """True when ``path`` is a readable tensim file whose ``complete`` flag is set."""
    try:
        with h5py.File(path, "r") as f:
            return bool(f.attrs.get("complete", False))
    except (OSError, KeyError):
        return False
