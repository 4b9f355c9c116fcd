"""Unit strings in case files (``"9380 L"``, ``"11.2 MPa"``) converted to SI floats.

The pint registry is created once, lazily, the first time a unit string is met, so that
cases written in plain SI numbers never pay for it (docs/theory.md#conventions).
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


#: Units common in case files, converted without pint (creating pint's registry costs about
#: 0.9 s): unit -> (factor to SI, kind). Anything else goes through pint.
COMMON_UNITS: dict[str, tuple[float, str]] = {
    "m": (1.0, "length"),
    "mm": (1e-3, "length"),
    "cm": (1e-2, "length"),
    "km": (1e3, "length"),
    "m2": (1.0, "area"),
    "m3": (1.0, "volume"),
    "L": (1e-3, "volume"),
    "l": (1e-3, "volume"),
    "s": (1.0, "time"),
    "min": (60.0, "time"),
    "h": (3600.0, "time"),
    "Hz": (1.0, "frequency"),
    "m/s": (1.0, "velocity"),
    "kg": (1.0, "mass"),
    "t": (1e3, "mass"),
    "N": (1.0, "force"),
    "kN": (1e3, "force"),
    "MN": (1e6, "force"),
    "Pa": (1.0, "pressure"),
    "kPa": (1e3, "pressure"),
    "MPa": (1e6, "pressure"),
    "GPa": (1e9, "pressure"),
    "bar": (1e5, "pressure"),
    "N/m": (1.0, "stiffness"),
    "kN/m": (1e3, "stiffness"),
    "MN/m": (1e6, "stiffness"),
    "kg/m": (1.0, "mass_per_length"),
    "kg/m3": (1.0, "density"),
    "rad": (1.0, "angle"),
    "deg": (math.pi / 180.0, "angle"),
}
#: Kinds that share a dimension: a stiffness [N/m] is also a force per length.
_SAME_DIMENSION = {"stiffness": "force_per_length", "force_per_length": "stiffness"}


def _common(text: str, kind: str) -> float | None:
    """SI value of ``"<number> <unit>"`` for a unit of :data:`COMMON_UNITS`, else None."""
    number, _, unit = text.partition(" ")
    entry = COMMON_UNITS.get(unit.strip())
    if entry is None:
        return None
    try:
        value = float(number)
    except ValueError:
        return None
    factor, unit_kind = entry
    if unit_kind != kind and _SAME_DIMENSION.get(unit_kind) != kind:
        return None  # let pint give the wrong-kind message
    return value * factor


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
    common = _common(text, kind)
    if common is not None:
        return common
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
    """Reject NaN and infinities (docs/user-guide.md#exit-codes)."""
    if not math.isfinite(value):
        raise ValueError(f"must be a finite number (got {value})")
    return value
