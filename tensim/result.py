"""A labelled run result: time, named channels with units, summary and metadata (DESIGN rule 10)."""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tensim.channels import (
    AUXILIARY,
    COORDINATE_SOURCES,
    MIDPOINTS,
    describe,
    dimensions,
)


@dataclass
class Result:
    """Output of one run.

    ``time`` [s] is the output grid (``output.dt``); ``channels`` maps a channel name of
    :mod:`tensim.channels` to an array whose first axis is time. ``summary`` holds the
    statistics computed on every solver step (docs/user-guide.md#outputs). ``metadata``
    holds ``case_yaml``, ``tensim_version``, ``seed``, ``wall_time`` and ``complete``.
    ``static`` holds time-independent arrays (``riser_node_z``, ``riser_node_elevation``).
    Each channel's dimensions are those of :mod:`tensim.channels`; :meth:`coordinates` gives
    their coordinate values and :meth:`to_xarray` the labelled dataset (the same one
    ``xarray.open_dataset(file, group=name, engine="h5netcdf")`` reads from its HDF5 file).
    ``series`` holds per-solver-step records over the statistics window
    (``t >= output.transient``): ``series["time"]`` [s] and arrays whose first axis is that
    time (``tension``, ``stroke``, ``probe_effective_tension``, ``probe_bending_moment``,
    ``fatigue_stress_*``; see ``docs/fatigue.md#inputs``).
    """

    name: str
    time: np.ndarray
    channels: dict[str, np.ndarray] = field(default_factory=dict)
    summary: dict[str, Any] = field(default_factory=dict)
    metadata: dict[str, Any] = field(default_factory=dict)
    static: dict[str, np.ndarray] = field(default_factory=dict)
    series: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for name, data in self.channels.items():
            dims = dimensions(name)
            if data.ndim != len(dims):
                raise ValueError(
                    f"channel {name!r} has {data.ndim} dimension(s), the channel table says "
                    f"{len(dims)} ({', '.join(dims)})"
                )
            if data.shape[0] != self.time.shape[0]:
                raise ValueError(
                    f"channel {name!r} has {data.shape[0]} samples, time has {self.time.shape[0]}"
                )

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name]

    def __contains__(self, name: object) -> bool:
        return name in self.channels

    def __iter__(self) -> Iterator[str]:
        return iter(self.channels)

    def units(self, name: str) -> str:
        """SI units of a channel."""
        return describe(name)[0]

    @property
    def complete(self) -> bool:
        """True when the run reached its end time."""
        return bool(self.metadata.get("complete", False))

    def to_pandas(self) -> Any:
        """The 1-D channels as a DataFrame indexed by time [s]; 2-D channels are left out."""
        import pandas as pd

        columns: Mapping[str, np.ndarray] = {
            name: data for name, data in self.channels.items() if data.ndim == 1
        }
        return pd.DataFrame(dict(columns), index=pd.Index(self.time, name="time"))

    def sizes(self) -> dict[str, int]:
        """Length of every dimension the channels use; raises ValueError on a mismatch."""
        sizes: dict[str, int] = {"time": self.time.shape[0]}
        for name, data in self.channels.items():
            for dim, size in zip(dimensions(name), data.shape, strict=True):
                if sizes.setdefault(dim, size) != size:
                    raise ValueError(
                        f"channel {name!r}: dimension {dim!r} has length {size}, another "
                        f"channel has {sizes[dim]}"
                    )
        return sizes

    def _coordinate(self, name: str, size: int) -> np.ndarray | None:
        """Values of coordinate ``name`` of length ``size`` (None when unknown)."""
        if name == "time":
            return self.time
        source = self.static.get(COORDINATE_SOURCES.get(name, name))
        if source is not None and source.shape == (size,):
            return np.asarray(source)
        parent = MIDPOINTS.get(name)
        if parent is not None:
            ends = self._coordinate(parent, size + 1)
            return None if ends is None else 0.5 * (ends[1:] + ends[:-1])
        return None

    def coordinates(self) -> dict[str, tuple[tuple[str, ...], np.ndarray]]:
        """Coordinate variables of the channels' dimensions: name -> (dims, values).

        Each dimension gets a coordinate (from :data:`tensim.channels.COORDINATE_SOURCES`,
        mid-points of its parent, or the 1-based index when none is known) and its
        auxiliary coordinates when their values are known.
        """
        coords: dict[str, tuple[tuple[str, ...], np.ndarray]] = {}
        for dim, size in self.sizes().items():
            values = self._coordinate(dim, size)
            if values is None:
                values = np.arange(1, size + 1)
            coords[dim] = ((dim,), values)
            for aux in AUXILIARY.get(dim, ()):
                aux_values = self._coordinate(aux, size)
                if aux_values is not None:
                    coords[aux] = (dimensions(aux), aux_values)
        return coords

    def json_attributes(self) -> dict[str, str]:
        """``summary_json`` and ``metadata_json`` (without the case YAML) of the run group."""
        rest = {k: v for k, v in self.metadata.items() if k != "case_yaml"}
        return {
            "summary_json": json.dumps(jsonable(self.summary)),
            "metadata_json": json.dumps(jsonable(rest)),
        }

    def to_xarray(self) -> Any:
        """The labelled :class:`xarray.Dataset`: every channel on its named dimensions, the
        coordinates of :meth:`coordinates`, ``units`` and ``long_name`` on each variable."""
        import xarray as xr

        def variable(name: str, dims: tuple[str, ...], data: np.ndarray) -> Any:
            units, long_name = describe(name)
            return xr.Variable(dims, data, attrs={"units": units, "long_name": long_name})

        coords = {name: variable(name, dims, v) for name, (dims, v) in self.coordinates().items()}
        data_vars = {
            name: variable(name, dimensions(name), data) for name, data in self.channels.items()
        }
        return xr.Dataset(data_vars, coords=coords, attrs=self.json_attributes())


def jsonable(value: Any) -> Any:
    """``value`` with numpy scalars as Python numbers and non-finite floats as strings."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return value
