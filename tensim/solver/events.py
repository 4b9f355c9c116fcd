"""End-stop contact events: contiguous intervals where the stroke is past its limit."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class EndStopEvent:
    """One end-stop contact: start time [s], extreme stroke [m], peak end-stop force [N]."""

    time: float
    stroke: float
    force: float


def end_stop_events(
    time: np.ndarray, stroke: np.ndarray, force: np.ndarray, limit: float
) -> list[EndStopEvent]:
    """Contacts found on every-step arrays: each run of ``|stroke| > limit`` is one event."""
    contact = np.abs(stroke) > limit
    if not contact.any():
        return []
    edges = np.diff(contact.astype(np.int8), prepend=0, append=0)
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1)
    events = []
    for i0, i1 in zip(starts, ends, strict=True):
        k = i0 + int(np.argmax(np.abs(stroke[i0:i1])))
        j = i0 + int(np.argmax(np.abs(force[i0:i1])))
        events.append(EndStopEvent(float(time[i0]), float(stroke[k]), float(force[j])))
    return events
