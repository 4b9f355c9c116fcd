"""Building blocks of the case schema: a strict base model and SI quantity types.

Each quantity type accepts a plain number (SI) or a unit string converted once at load
(``Volume`` accepts ``9.38`` or ``"9380 L"``). NaN and infinities are rejected.

Example::

    class HpGas(StrictModel):
        volume: Positive[Volume]
"""

from __future__ import annotations

from typing import Annotated, Any, TypeVar

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field

from tensim.case.units import check_finite, to_si


class StrictModel(BaseModel):
    """Base of every case section: unknown keys are errors, instances are immutable."""

    model_config = ConfigDict(
        extra="forbid", frozen=True, validate_default=True, allow_inf_nan=False
    )


def _converter(kind: str) -> Any:
    def convert(value: Any) -> Any:
        if isinstance(value, bool):
            raise ValueError(f"expected a number of {kind}, got a boolean ({value})")
        if isinstance(value, str):
            return to_si(value, kind)
        return value

    return BeforeValidator(convert)


def _quantity(kind: str) -> Any:
    return Annotated[float, _converter(kind), AfterValidator(check_finite)]


Length = _quantity("length")
Volume = _quantity("volume")
Time = _quantity("time")
Frequency = _quantity("frequency")
Velocity = _quantity("velocity")
Mass = _quantity("mass")
Force = _quantity("force")
Pressure = _quantity("pressure")
Stiffness = _quantity("stiffness")
Damping = _quantity("damping")
Density = _quantity("density")
MassPerLength = _quantity("mass_per_length")
ForcePerLength = _quantity("force_per_length")

T = TypeVar("T")
Positive = Annotated[T, Field(gt=0)]
NonNegative = Annotated[T, Field(ge=0)]
