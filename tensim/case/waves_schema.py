"""Case section ``waves`` (docs/user-guide.md#case-files, docs/theory.md#waves).

``kind``: ``airy`` | ``stokes2`` (regular: ``amplitude`` a [m] is the first-order amplitude,
H = 2a; ``period`` [s]; ``phase_deg``: ``eta = a cos(omega t - k x + phase)``), ``pm`` |
``jonswap`` (irregular: ``hs`` [m] and exactly one of ``tp``, ``tz``, ``t1`` [s] of the
untruncated spectrum; ``gamma`` for JONSWAP, the DNV-RP-C205 rule when absent; band
``f_min``-``f_max`` [Hz]; ``random_amplitudes``, ``seed``), ``none`` (calm; other keys are
ignored, so ``--set waves.kind=none`` switches waves off). ``heading_deg``: direction the
waves travel towards, 0 = +x. Keys of the other family (``hs`` on a regular wave, ``amplitude``
on an irregular sea) are errors. The breaking limit needs the dispersion relation and the
case's depth: :func:`tensim.model.waves.wave_problems`, run by ``tensim validate`` and before
every run.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, field_validator, model_validator

from tensim.case.types import Frequency, Length, StrictModel, Time

REGULAR_KINDS = ("airy", "stokes2")
IRREGULAR_KINDS = ("pm", "jonswap")
#: Accepted range of the JONSWAP peak-enhancement factor ``gamma`` [-] (1 is PM): the range
#: of ``tensim.physics.spectra`` (the schema imports no physics; a unit test keeps them equal).
GAMMA_MIN = 1.0
GAMMA_MAX = 20.0
#: Highest band edge accepted [Hz] (a 0.64 m wavelength; far beyond any sea state of a rig).
F_MAX_LIMIT = 2.0
_REGULAR_KEYS = ("amplitude", "period", "phase_deg")
_IRREGULAR_KEYS = ("hs", "tp", "tz", "t1", "gamma", "random_amplitudes", "seed", "f_min", "f_max")


class WavesSection(StrictModel):
    """Regular (airy, stokes2) or irregular (pm, jonswap) waves; ``none`` for calm water."""

    kind: Literal["airy", "stokes2", "pm", "jonswap", "none"] = "none"
    amplitude: Length | None = None
    period: Time | None = None
    heading_deg: float = Field(0.0, ge=-360.0, le=360.0)
    phase_deg: float = Field(0.0, ge=-360.0, le=360.0)
    hs: Length | None = None
    tp: Time | None = None
    tz: Time | None = None
    t1: Time | None = None
    gamma: float | None = None
    f_min: Frequency = 0.02
    f_max: Frequency = 0.5
    random_amplitudes: bool = True
    seed: int = 1

    @field_validator("amplitude", "hs")
    @classmethod
    def _height(cls, value: float | None) -> float | None:
        if value is not None and value < 0.0:
            raise ValueError(f"must be >= 0 m (got {value} m)")
        return value

    @field_validator("period", "tp", "tz", "t1")
    @classmethod
    def _period(cls, value: float | None) -> float | None:
        if value is not None and not value > 0.0:
            raise ValueError(f"must be > 0 s (got {value} s)")
        return value

    @field_validator("gamma")
    @classmethod
    def _gamma(cls, value: float | None) -> float | None:
        if value is not None and not (GAMMA_MIN <= value <= GAMMA_MAX and math.isfinite(value)):
            raise ValueError(f"must be in [{GAMMA_MIN:g}, {GAMMA_MAX:g}] (got {value})")
        return value

    @field_validator("f_min", "f_max")
    @classmethod
    def _frequency(cls, value: float) -> float:
        if not 0.0 < value <= F_MAX_LIMIT:
            raise ValueError(f"must be in (0, {F_MAX_LIMIT:g}] Hz (got {value} Hz)")
        return value

    @field_validator("seed")
    @classmethod
    def _seed(cls, value: int) -> int:
        if value < 0:
            raise ValueError(f"must be >= 0 (got {value})")
        return value

    @model_validator(mode="after")
    def _consistent(self) -> WavesSection:
        if self.kind in REGULAR_KINDS:
            self._check_regular()
        elif self.kind in IRREGULAR_KINDS:
            self._check_irregular()
        return self

    def _foreign_keys(self, keys: tuple[str, ...], family: str) -> None:
        # A key of the other family at its default value is harmless (a resolved case, as
        # stored with every result, lists every key with its value): only other values are
        # refused.
        fields = type(self).model_fields
        given = sorted(
            k
            for k in keys
            if k in self.model_fields_set
            and getattr(self, k) is not None
            and getattr(self, k) != fields[k].default
        )
        if given:
            raise ValueError(
                f"{', '.join(given)} apply to {family}, not to kind {self.kind!r} (remove them)"
            )

    def _check_regular(self) -> None:
        self._foreign_keys(_IRREGULAR_KEYS, "irregular seas (pm, jonswap)")
        missing = [k for k in ("amplitude", "period") if getattr(self, k) is None]
        if missing:
            raise ValueError(
                f"a regular wave (kind {self.kind!r}) needs {' and '.join(missing)} "
                "(amplitude a [m], first-order, H = 2a; period [s])"
            )

    def _check_irregular(self) -> None:
        self._foreign_keys(_REGULAR_KEYS, "regular waves (airy, stokes2)")
        if self.hs is None:
            raise ValueError(f"an irregular sea (kind {self.kind!r}) needs hs [m]")
        periods = [k for k in ("tp", "tz", "t1") if getattr(self, k) is not None]
        if len(periods) != 1:
            got = ", ".join(f"{k} = {getattr(self, k)} s" for k in periods) or "none"
            raise ValueError(f"give exactly one of tp, tz, t1 (got {got})")
        if self.kind == "pm" and self.gamma is not None:
            raise ValueError(
                f"gamma applies to kind 'jonswap' only; pm is gamma = 1 (got {self.gamma})"
            )
        if not self.f_min < self.f_max:
            raise ValueError(
                f"f_min must be < f_max (got f_min = {self.f_min} Hz, f_max = {self.f_max} Hz)"
            )
