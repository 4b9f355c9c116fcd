"""Result HDF5 files (docs/user-guide.md#outputs): one group per run, datasets with
``units``/``long_name``.

Layout::

    /                 attrs: tensim_version, case_yaml, seed, wall_time, complete
    /<run name>/      attrs: summary_json, metadata_json
        time          (time,)     units "s"                  dimension scale
        node, element (node,) ... riser elevations [m]       dimension scales
        cylinder      (cylinder,) cylinder number            dimension scale
        node_z, ...   auxiliary coordinates (z at rest) on their dimension
        <channel>     (time, ...) units, long_name, dimensions from tensim.channels
        static/<name> time-independent arrays (riser_node_z, riser_node_elevation)
        series/       per-solver-step records of the statistics window (write_series):
          time        (m,)        dimension scale "time"
          theta       (p,)        dimension scale "theta" (when static has theta)
          <name>      (m, ...)    fatigue_stress_<location> is (time, theta)

Every dataset of the run group is attached to HDF5 dimension scales named as in
:mod:`tensim.channels`, so ``xarray.open_dataset(path, group=<run name>,
engine="h5netcdf")`` gives ``tension(time)``, ``riser_effective_tension(time, element)``,
... with their coordinates and no phony dimensions, the same dataset as
:meth:`tensim.result.Result.to_xarray`. Readable with h5py or xarray without tensim.
Written atomically.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from tensim._version import __version__
from tensim.channels import AUXILIARY, COORDINATES, describe, dimensions
from tensim.io.atomic import atomic_path
from tensim.result import Result

#: gzip (level 1) with byte shuffle: a third to a half off the size of a time history
GZIP: dict[str, Any] = {"compression": "gzip", "compression_opts": 1, "shuffle": True}


def storage_filters(name: str) -> dict[str, Any]:
    """HDF5 filters of dataset ``name``: gzip for time histories; none for the coordinates
    (``time``) and the riser's profiles (one column per node or element). A profile's
    float64 noise shrinks by only a quarter under gzip, at about 14 times the write time of
    the plain data (0.4 s of a regular1 run), so it is stored as it is."""
    if name in COORDINATES:
        return {}
    profile = any(d in ("node", "element") for d in dimensions(name))
    return {} if profile else GZIP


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
        for key, text in result.json_attributes().items():
            group.attrs[key] = text
        scales = _write_coordinates(group, result)
        for name, data in result.channels.items():
            ds = group.create_dataset(name, data=data, **storage_filters(name))
            ds.attrs["units"], ds.attrs["long_name"] = describe(name)
            _label(ds, dimensions(name), scales)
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
        ds = sub.create_dataset(name, data=data, **storage_filters(name))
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


def _write_coordinates(group: h5py.Group, result: Result) -> dict[str, h5py.Dataset]:
    """Coordinate datasets of ``result`` in ``group``; returns the dimension scales by name."""
    coords = result.coordinates()
    scales: dict[str, h5py.Dataset] = {}
    for name, (dims, values) in coords.items():
        if dims == (name,):
            ds = group.create_dataset(name, data=values)
            ds.attrs["units"], ds.attrs["long_name"] = describe(name)
            ds.make_scale(name)
            scales[name] = ds
    for name, (dims, values) in coords.items():
        if dims != (name,):
            ds = group.create_dataset(name, data=values)
            ds.attrs["units"], ds.attrs["long_name"] = describe(name)
            _label(ds, dims, scales)
    return scales


def _label(ds: h5py.Dataset, dims: tuple[str, ...], scales: dict[str, h5py.Dataset]) -> None:
    """Attach ``ds``'s axes to the dimension scales ``dims``; name its auxiliary coordinates
    (CF ``coordinates`` attribute) so xarray reads them as coordinates."""
    for axis, dim in enumerate(dims):
        ds.dims[axis].attach_scale(scales[dim])
    own = ds.name.rsplit("/", 1)[-1]
    aux = [a for dim in dims for a in AUXILIARY.get(dim, ()) if a in ds.parent and a != own]
    if aux:
        ds.attrs["coordinates"] = " ".join(aux)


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
            if k not in COORDINATES and isinstance(group[k], h5py.Dataset)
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
