"""Statistics of channels computed on every solver step (docs/theory.md#statistics), not on output
samples."""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def channel_stats(prefix: str, values: np.ndarray) -> dict[str, float]:
    """``{prefix}_min/max/mean/std/range`` of a 1-D array of every-step values."""
    if values.size == 0:
        nan = math.nan
        return {f"{prefix}_{k}": nan for k in ("min", "max", "mean", "std", "range")}
    low = float(np.min(values))
    high = float(np.max(values))
    return {
        f"{prefix}_min": low,
        f"{prefix}_max": high,
        f"{prefix}_mean": float(np.mean(values)),
        f"{prefix}_std": float(np.std(values)),
        f"{prefix}_range": high - low,
    }


def cyclic_work(time: np.ndarray, force: np.ndarray, rate: np.ndarray, period: float) -> float:
    """Work done on the tensioner per cycle [J]: ``oint F ds`` over the last whole cycles.

    Integrates ``F v dt`` (trapezoid, every step) over the largest whole number of periods
    that ends at the last sample; NaN when the record is shorter than one period.
    """
    span = time[-1] - time[0]
    cycles = math.floor(span / period + 1e-9)
    if cycles < 1:
        return math.nan
    start = time[-1] - cycles * period
    i0 = int(np.searchsorted(time, start - 1e-9 * period))
    power = force[i0:] * rate[i0:]
    return float(np.trapezoid(power, time[i0:]) / cycles)


def summary_defaults() -> dict[str, Any]:
    """Every summary column (docs/user-guide.md#outputs), NaN (or empty) until a run fills it."""
    nan = math.nan
    columns: dict[str, Any] = {"case": "", "model": "", "status": "ok", "error": ""}
    for prefix in ("tension", "stroke"):
        for k in ("min", "max", "mean", "std", "range"):
            columns[f"{prefix}_{k}"] = nan
    for name in (
        "relative_displacement_min",
        "relative_displacement_max",
        "energy_per_cycle",
        "mooring_tension_max",
        "riser_stress_max",
        "flex_joint_angle_max",
        "simulated_time",
        "wall_time",
        "realtime_factor",
    ):
        columns[name] = nan
    columns["stroke_limit_events"] = 0
    return columns
