"""Wave spectra for plots: the run's target spectrum and a Welch estimate from a record.

``waves`` below is the sea state stored with a result (``result.metadata["waves"]``, written
by :func:`tensim.model.waves.wave_metadata`): plain numbers, never the case schema.
``target_spectrum(waves, f)`` is the one-sided variance density [m^2/Hz] the synthesis
draws from (zero outside ``f_min``-``f_max`` unless ``truncated=False``);
``welch_spectrum(signal, dt)`` estimates the one-sided density [units^2/Hz] of a sampled
record (Hann window, 50 % overlap; SciPy's ``welch`` with ``scaling='density'``, so the
integral of the estimate is the record's variance).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from scipy import signal as sps

from tensim.physics.spectra import spectrum_from_parameters

#: Default Welch segment length [s]: frequency resolution 1/600 s = 0.0017 Hz.
WELCH_SEGMENT = 600.0


Waves = Mapping[str, Any]


def has_spectrum(waves: Waves | None) -> bool:
    """True when the waves are irregular (``pm`` or ``jonswap``) and so have a spectrum."""
    return waves is not None and waves.get("kind") in ("pm", "jonswap")


def is_regular(waves: Waves | None) -> bool:
    """True for a regular wave (``airy`` or ``stokes2``): a line spectrum."""
    return waves is not None and waves.get("kind") in ("airy", "stokes2")


def target_spectrum(waves: Waves, frequency: np.ndarray, truncated: bool = True) -> np.ndarray:
    """``S(f)`` [m^2/Hz] of the run's irregular sea at ``frequency`` [Hz].

    Raises ValueError for regular waves or calm water (a line spectrum, see
    :func:`regular_line`).
    """
    return spectrum_from_parameters(waves).density(
        np.asarray(frequency, dtype=float), truncated=truncated
    )


def regular_line(waves: Waves) -> tuple[float, float]:
    """``(frequency [Hz], variance [m^2])`` of a regular wave's first-order line, ``a^2/2``."""
    period, amplitude = waves.get("period"), waves.get("amplitude")
    if not is_regular(waves) or period is None or amplitude is None:
        raise ValueError(f"waves of kind {waves.get('kind')!r} are not a regular wave")
    return 1.0 / float(period), 0.5 * float(amplitude) ** 2


def welch_spectrum(
    record: np.ndarray, dt: float, segment_duration: float = WELCH_SEGMENT
) -> tuple[np.ndarray, np.ndarray]:
    """``(f [Hz], S [units^2/Hz])``: Welch estimate of a record sampled every ``dt`` [s].

    Segments of ``segment_duration`` [s] (the whole record if shorter), Hann window, 50 %
    overlap, linear detrending off (the mean is removed).
    """
    record = np.asarray(record, dtype=float)
    if record.ndim != 1 or record.size < 8:
        raise ValueError(f"need a 1-D record of at least 8 samples (got shape {record.shape})")
    if not dt > 0.0:
        raise ValueError(f"dt must be > 0 s (got {dt} s)")
    per_segment = min(record.size, max(8, int(math.floor(segment_duration / dt))))
    return sps.welch(
        record,
        fs=1.0 / dt,
        window="hann",
        nperseg=per_segment,
        noverlap=per_segment // 2,
        detrend="constant",
        scaling="density",
    )
