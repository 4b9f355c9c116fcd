"""Case sections of the hydro-pneumatic tensioner (docs/theory.md#tensioner) and the prescribed
stroke."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from tensim.case.disconnect_schema import AntiRecoil
from tensim.case.types import (
    Damping,
    Force,
    Length,
    NonNegative,
    Positive,
    Pressure,
    Stiffness,
    StrictModel,
    Time,
    Velocity,
    Volume,
)


class Cylinder(StrictModel):
    """Cylinder bore and stroke (paper Table 1)."""

    piston_diameter: Positive[Length] = 0.560
    rod_diameter: Positive[Length] = 0.230
    stroke_limit: Positive[Length] = 7.62

    @model_validator(mode="after")
    def _rod_inside_piston(self) -> Cylinder:
        if self.rod_diameter >= self.piston_diameter:
            raise ValueError(
                f"rod_diameter must be < piston_diameter "
                f"(got {self.rod_diameter} m >= {self.piston_diameter} m)"
            )
        return self


class EndStop(StrictModel):
    """Stiff spring-damper acting beyond the stroke limit [N/m, N s/m, m]."""

    stiffness: Positive[Stiffness] = 5.0e7
    damping: NonNegative[Damping] = 1.0e6
    travel: Positive[Length] = 0.5


class Gas(StrictModel):
    """Initial gas volume [m3] and pressure [Pa] of one cylinder's vessels."""

    volume: Positive[Volume]
    pressure: Positive[Pressure]


class Friction(StrictModel):
    """Cylinder friction data (paper Sec. 3.1); each part switchable."""

    stribeck: bool = True
    viscous: bool = True
    pressure: bool = True
    stribeck_velocity: Positive[Velocity] = 0.05
    pressure_drop: NonNegative[Pressure] = 2.0e5
    coulomb_ratio: float = Field(0.5, gt=0.0, le=1.0)
    viscous_coefficient: NonNegative[Damping] = 65818.0
    viscous_exponent: float = Field(1.0, gt=0.0, le=3.0)


class OperatingPoint(StrictModel):
    """How the static stroke and pressures are set (docs/theory.md#operating-point)."""

    mode: Literal["stroke", "pressure", "initial_stroke"] = "stroke"
    initial_stroke: Length | None = None

    @model_validator(mode="after")
    def _initial_stroke_only_in_its_mode(self) -> OperatingPoint:
        if self.mode == "initial_stroke" and self.initial_stroke is None:
            raise ValueError("initial_stroke is required when mode is 'initial_stroke'")
        if self.mode != "initial_stroke" and self.initial_stroke is not None:
            raise ValueError(
                f"initial_stroke is only allowed with mode 'initial_stroke' (mode is "
                f"'{self.mode}', got initial_stroke = {self.initial_stroke} m)"
            )
        return self


#: 5000 psi [Pa]: a common working-pressure rating of riser-tensioner gas vessels (assumed).
DEFAULT_MAX_WORKING_PRESSURE = 5000 * 6894.757293168


class TensionerSection(StrictModel):
    """The direct-acting hydro-pneumatic riser tensioner (paper Table 1).

    ``nominal_tension`` [N] sets the operating point in ``operating_point.mode`` ``stroke``
    and ``pressure`` and is refused with ``initial_stroke`` (which it would not affect).
    ``max_working_pressure`` [Pa] is the rating no gas chamber may exceed at the operating
    point or over the stroke range (default 5000 psi = 34.47 MPa; checked at validate time,
    ``docs/reliability.md#consistency-rules``).
    """

    model: Literal["hysteretic", "nonlinear", "linear"] = "hysteretic"
    n_cylinders: int = Field(1, ge=1, le=24)
    n_failed: int = Field(0, ge=0)
    cylinder_radius: NonNegative[Length] = 0.0
    platform_connection: tuple[Length, Length, Length] = (0.0, 0.0, 8.0)
    nominal_tension: Positive[Force] | None = None
    operating_point: OperatingPoint = OperatingPoint()
    cylinder: Cylinder = Cylinder()
    end_stop: EndStop = EndStop()
    hp_gas: Gas = Gas(volume=9.380, pressure=11.2e6)
    lp_gas: Gas = Gas(volume=2.250, pressure=0.1e6)
    gas_exponent: float = Field(1.4, ge=1.0, le=1.67)
    friction: Friction = Friction()
    max_working_pressure: Positive[Pressure] = DEFAULT_MAX_WORKING_PRESSURE
    anti_recoil: AntiRecoil | None = None  # with a disconnect only

    @model_validator(mode="after")
    def _consistent(self) -> TensionerSection:
        if self.n_failed >= self.n_cylinders:
            raise ValueError(
                f"n_failed must be < n_cylinders (got n_failed = {self.n_failed}, "
                f"n_cylinders = {self.n_cylinders})"
            )
        s0 = self.operating_point.initial_stroke
        limit = self.cylinder.stroke_limit
        if s0 is not None and abs(s0) >= limit:
            raise ValueError(
                f"operating_point.initial_stroke must lie inside the stroke limits "
                f"+-{limit} m (got {s0} m)"
            )
        if self.operating_point.mode in ("stroke", "pressure") and self.nominal_tension is None:
            raise ValueError(
                f"nominal_tension is required with operating_point.mode "
                f"'{self.operating_point.mode}'"
            )
        if self.operating_point.mode == "initial_stroke" and self.nominal_tension is not None:
            raise ValueError(
                f"nominal_tension is not used with operating_point.mode 'initial_stroke' "
                f"(the stroke is given, initial_stroke = {s0} m, and the tension follows from "
                f"the gas): remove it, or set it to null where a parent case sets it "
                f"(got nominal_tension = {self.nominal_tension:.6g} N)"
            )
        return self


class StrokeSection(StrictModel):
    """Prescribed stroke s = amplitude sin(2 pi t / period) from mid-stroke (paper Sec. 3.2)."""

    amplitude: NonNegative[Length]
    period: Positive[Time]
