"""A labelled run result: time, named channels with units, summary and metadata (DESIGN rule 10)."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tensim.channels import describe


@dataclass
class Result:
    """Output of one run.

    ``time`` [s] is the output grid (``output.dt``); ``channels`` maps a channel name of
    :mod:`tensim.channels` to an array whose first axis is time. ``summary`` holds the
    statistics computed on every solver step (SPEC Sec. 9 summary columns). ``metadata``
    holds ``case_yaml``, ``tensim_version``, ``seed``, ``wall_time`` and ``complete``.
    ``static`` holds time-independent arrays (``riser_node_z``). ``series`` holds
    per-solver-step records over the statistics window (``t >= output.transient``):
    ``series["time"]`` [s] and arrays whose first axis is that time (``tension``,
    ``stroke``, ``probe_effective_tension``, ``probe_bending_moment``, ``fatigue_stress_*``;
    see ``docs/fatigue.md#inputs``).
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
            describe(name)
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
