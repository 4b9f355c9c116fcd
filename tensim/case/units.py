"""Unit strings in case files (``"9380 L"``, ``"11.2 MPa"``) converted to SI floats.

The pint registry is created once, lazily, the first time a unit string is met, so that
cases written in plain SI numbers never pay for it (SPEC Sec. 1).
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

#: pint dimensionality of each quantity kind used by the schema.
DIMENSIONS: dict[str, str] = {
    "length": "[length]",
    "area": "[length] ** 2",
    "volume": "[length] ** 3",
    "time": "[time]",
    "frequency": "1 / [time]",
    "velocity": "[length] / [time]",
    "mass": "[mass]",
    "force": "[mass] * [length] / [time] ** 2",
    "pressure": "[mass] / [length] / [time] ** 2",
    "stiffness": "[mass] / [time] ** 2",
    "damping": "[mass] / [time]",
    "density": "[mass] / [length] ** 3",
    "mass_per_length": "[mass] / [length]",
    "force_per_length": "[mass] / [time] ** 2",
    "angle": "",
    "dimensionless": "",
}


@lru_cache(maxsize=1)
def registry() -> Any:
    """The shared pint UnitRegistry (created on first use)."""
    import pint

    return pint.UnitRegistry()


def to_si(value: str, kind: str) -> float:
    """Convert a unit string of quantity ``kind`` (a key of :data:`DIMENSIONS`) to SI.

    A bare number string is taken as SI already. Raises ``ValueError`` with a message that
    names the accepted kind when the string is unparsable or of the wrong dimension.
    """
    text = value.strip()
    try:
        number = float(text)
    except ValueError:
        pass
    else:
        return number
    ureg = registry()
    try:
        quantity = ureg.Quantity(text)
    except Exception:  # pint raises several unrelated types for unparsable text
        raise ValueError(f"not a number with a unit of {kind} (got {value!r})") from None
    wanted = DIMENSIONS[kind]
    if kind == "angle":
        if quantity.dimensionless:
            return float(quantity.to("radian").magnitude)
    elif not wanted:
        if quantity.dimensionless:
            return float(quantity.to("").magnitude)
    elif quantity.check(wanted):
        return float(quantity.to_base_units().magnitude)
    raise ValueError(
        f"unit of the wrong kind: expected {kind}, got {quantity.units:~} (got {value!r})"
    )


def check_finite(value: float) -> float:
    """Reject NaN and infinities (SPEC Sec. 13)."""
    if not math.isfinite(value):
        raise ValueError(f"must be a finite number (got {value})")
    return value
