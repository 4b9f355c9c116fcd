"""The paper's reference values (``tensim/data/paper_reference.yaml``), read by the tests and
by ``tensim report`` (one copy; see ``docs/fatigue.md#report``)."""

from __future__ import annotations

import functools
from importlib import resources
from typing import Any

import yaml


@functools.lru_cache(maxsize=1)
def paper_reference() -> dict[str, Any]:
    """The parsed reference file (treat as read-only)."""
    text = resources.files("tensim").joinpath("data/paper_reference.yaml").read_text()
    data: dict[str, Any] = yaml.safe_load(text)
    return data


def paper_tension() -> dict[tuple[str, str], tuple[float, float]]:
    """Coupled (case, model) -> (min, max) tension [N] read from the paper's plots."""
    coupled = paper_reference()["coupled"]
    return {
        (case, model): (float(low), float(high))
        for case, entry in coupled.items()
        if isinstance(entry, dict)
        for model, (low, high) in entry["tension"].items()
    }


def paper_relative_displacement() -> dict[str, tuple[float, float]]:
    """Coupled case -> (min, max) relative displacement [m] (reported, never asserted)."""
    coupled = paper_reference()["coupled"]
    return {
        case: (float(entry["relative_displacement"][0]), float(entry["relative_displacement"][1]))
        for case, entry in coupled.items()
        if isinstance(entry, dict)
    }
