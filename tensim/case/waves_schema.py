"""Case section ``waves`` (SPEC Secs 3 and 8). Owned by the waves module."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from tensim.case.types import Frequency, Length, NonNegative, Positive, StrictModel, Time


class WavesSection(StrictModel):
    """Regular (airy, stokes2) or irregular (pm, jonswap) waves; ``none`` for calm water."""

    kind: Literal["airy", "stokes2", "pm", "jonswap", "none"] = "none"
    amplitude: NonNegative[Length] | None = None
    period: Positive[Time] | None = None
    heading_deg: float = Field(0.0, ge=-360.0, le=360.0)
    phase_deg: float = Field(0.0, ge=-360.0, le=360.0)
    hs: NonNegative[Length] | None = None
    tp: Positive[Time] | None = None
    tz: Positive[Time] | None = None
    t1: Positive[Time] | None = None
    gamma: float | None = None
    f_min: Positive[Frequency] = 0.02
    f_max: Positive[Frequency] = 0.5
    random_amplitudes: bool = True
    seed: int = 1
