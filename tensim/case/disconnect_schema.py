"""Case sections of an emergency disconnect (docs/theory.md#emergency-disconnect): the
``disconnect`` event with its LMRP and criteria, the tensioner's ``anti_recoil`` valve and the
internal fluid ``mud``.

Example::

    disconnect:
      phase_deg: 60                 # or time: 600 [s]; phase of the connection heave
      settle_time: 400              # [s] connected run before the phase is fitted
      ramp: 0.05                    # [s] release ramp of the wellhead reaction
      set_down: {tension: 5.0 MN, duration: 30}   # optional, before release
      lmrp: {mass: 150 t, volume: 19.1, drag_coefficient: 1.2, drag_area: 16}
      safe_clearance: 5.0           # [m]
      contact_stiffness: 1.0e8      # [N/m] LMRP on the BOP
      criteria: [safe_clearance, no_recontact, no_compression, stroke_margin]
    tensioner:
      anti_recoil: {open_area: 0.05, min_area: 0.005, discharge_coefficient: 0.6,
                    lag: 0.2, closing_time: 1.0, trigger: command}
    mud: {density: 1500, plastic_viscosity: 0.03, model: column}
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from tensim.case.types import (
    Damping,
    Density,
    Force,
    Length,
    Mass,
    NonNegative,
    Positive,
    Pressure,
    Stiffness,
    StrictModel,
    Time,
    Velocity,
    Volume,
)

#: Criteria a disconnect case can state (docs/theory.md#disconnect-criteria), in the order
#: ``disconnect_status`` reports the first failed one.
Criterion = Literal[
    "safe_clearance", "no_recontact", "no_compression", "stroke_margin", "no_cavitation", "collapse"
]

CRITERIA: tuple[Criterion, ...] = (
    "safe_clearance",
    "no_recontact",
    "no_compression",
    "stroke_margin",
    "no_cavitation",
    "collapse",
)


class SetDown(StrictModel):
    """Tension set-down before release: the HP gas constant ``P V^k`` lowered so that the
    static tension becomes ``tension`` [N], linearly over ``duration`` [s] ending at release."""

    tension: Positive[Force]
    duration: Positive[Time]


class Lmrp(StrictModel):
    """Lower marine riser package released with the riser.

    ``mass`` [kg] in air; ``volume`` [m3] displaced (gives the added mass ``rho_w V`` and the
    buoyancy unless ``added_mass`` [kg] / ``submerged_weight`` [N] are given);
    ``drag_coefficient`` [-] on ``drag_area`` [m2] (vertical form drag).
    """

    mass: Positive[Mass]
    volume: NonNegative[Volume] | None = None
    added_mass: NonNegative[Mass] | None = None
    submerged_weight: Force | None = None
    drag_coefficient: float = Field(1.2, ge=0.0, le=10.0)
    drag_area: float = Field(0.0, ge=0.0, le=1000.0)

    @model_validator(mode="after")
    def _buoyancy_known(self) -> Lmrp:
        if self.volume is None and self.submerged_weight is None:
            raise ValueError("lmrp: give volume or submerged_weight (or both)")
        return self


class DisconnectSection(StrictModel):
    """The release of the LMRP from the wellhead (docs/theory.md#emergency-disconnect).

    Exactly one of ``time`` [s] (release instant) or ``phase_deg`` (phase of the first
    harmonic of the connection heave fitted over the last ``fit_periods`` wave periods
    before ``settle_time`` [s]; 0 deg = mean position moving up). With ``time``, an optional
    ``settle_time`` is where the connected state is cached, so that releases at several
    times of one sea share it (docs/theory.md#connected-state-cache). ``ramp`` [s]: the wellhead
    reaction goes to zero linearly over it; the run ends at ``solver.duration``.
    ``resolved_time`` [s]: the fine axial step is kept this long after release (None:
    ``3 L / c + 1 s``). ``contact_damping`` [N s/m] of the
    LMRP-BOP contact (spring ``contact_stiffness`` [N/m]).
    """

    time: Positive[Time] | None = None
    phase_deg: float | None = Field(None, ge=-360.0, le=360.0)
    settle_time: Positive[Time] | None = None
    fit_periods: int = Field(4, ge=1, le=50)
    ramp: NonNegative[Time] = 0.0
    resolved_time: Positive[Time] | None = None
    set_down: SetDown | None = None
    lmrp: Lmrp
    safe_clearance: Positive[Length] = 5.0
    contact_stiffness: Positive[Stiffness] = 1.0e8
    contact_damping: NonNegative[Damping] = 0.0
    riser_yield_strength: Positive[Pressure] = 552.0e6  # X80, assumed: collapse check
    criteria: tuple[Criterion, ...] = CRITERIA

    @model_validator(mode="after")
    def _one_instant(self) -> DisconnectSection:
        if (self.time is None) == (self.phase_deg is None):
            raise ValueError(
                "disconnect: give exactly one of time [s] or phase_deg "
                f"(got time = {self.time}, phase_deg = {self.phase_deg})"
            )
        if self.phase_deg is not None and self.settle_time is None:
            raise ValueError("disconnect.settle_time is required with phase_deg")
        if self.time is not None and self.settle_time is not None:
            before = self.time - (self.set_down.duration if self.set_down else 0.0)
            if self.settle_time > before:
                raise ValueError(
                    f"disconnect.settle_time ({self.settle_time} s) must not be after the "
                    f"release time minus the set-down ({before} s)"
                )
        if self.set_down is not None:
            start = self.time if self.time is not None else self.settle_time
            assert start is not None
            if self.set_down.duration > start:
                raise ValueError(
                    f"disconnect.set_down.duration ({self.set_down.duration} s) must end "
                    f"after t = 0 (release at {start} s or later)"
                )
        if len(set(self.criteria)) != len(self.criteria):
            raise ValueError(f"disconnect.criteria: repeated entries {list(self.criteria)}")
        return self


class LineLoss(StrictModel):
    """Optional quadratic line loss between accumulator and cylinder, of the valve's sign:
    ``dp = K rho_o Q |Q| / (2 A_line^2)`` [Pa]."""

    loss_coefficient: float = Field(gt=0.0, le=1.0e3)
    area: float = Field(gt=0.0, le=10.0)


class AntiRecoil(StrictModel):
    """Anti-recoil valve between each cylinder's rod side and its HP accumulator
    (docs/theory.md#anti-recoil-valve).

    Areas [m2]: ``open_area`` until ``t_trigger + lag`` [s], then linearly to ``min_area``
    over ``closing_time`` [s]. ``trigger``: ``command`` (the disconnect), ``stroke_rate``
    (the stroke rate falls below ``-threshold`` [m/s]) or ``none`` (stays open).
    ``oil_density`` [kg/m3]; the rod-side pressure never falls below
    ``cavitation_pressure`` [Pa] (absolute, vapour pressure of the oil).
    """

    open_area: float = Field(gt=0.0, le=10.0)
    min_area: float = Field(gt=0.0, le=10.0)
    discharge_coefficient: float = Field(0.6, gt=0.0, le=1.0)
    lag: NonNegative[Time] = 0.0
    closing_time: NonNegative[Time] = 0.5
    trigger: Literal["command", "stroke_rate", "none"] = "command"
    threshold: Positive[Velocity] | None = None
    oil_density: Positive[Density] = 850.0
    line_loss: LineLoss | None = None
    cavitation_pressure: NonNegative[Pressure] = 2.0e3

    @model_validator(mode="after")
    def _consistent(self) -> AntiRecoil:
        if self.min_area > self.open_area:
            raise ValueError(
                f"anti_recoil.min_area must be <= open_area "
                f"(got {self.min_area} m2 > {self.open_area} m2)"
            )
        if self.trigger == "stroke_rate" and self.threshold is None:
            raise ValueError("anti_recoil.threshold [m/s] is required with trigger 'stroke_rate'")
        if self.trigger != "stroke_rate" and self.threshold is not None:
            raise ValueError(
                f"anti_recoil.threshold is only used with trigger 'stroke_rate' "
                f"(trigger is '{self.trigger}', got threshold = {self.threshold} m/s)"
            )
        return self


class MudSection(StrictModel):
    """The riser's internal fluid after release (docs/theory.md#mud-column).

    ``density`` [kg/m3] (must equal ``riser.internal_fluid_density``: one value for the
    connected and the released run; None takes it). Wall friction: ``darcy_factor`` [-]
    constant, or from the Reynolds number with ``plastic_viscosity`` [Pa s] (Churchill's
    correlation; default 0.03 Pa s). ``exit_loss`` [-]: loss coefficient of the outflow at
    the LMRP (1: the jet's kinetic energy). ``model``: ``column`` (its own degree of
    freedom) or ``locked`` (moves with the pipe).
    """

    density: Positive[Density] | None = None
    plastic_viscosity: Positive[float] | None = None
    darcy_factor: float | None = Field(None, ge=0.0, le=1.0)
    exit_loss: float = Field(1.0, ge=0.0, le=10.0)
    model: Literal["column", "locked"] = "column"

    @model_validator(mode="after")
    def _one_friction_law(self) -> MudSection:
        if self.plastic_viscosity is not None and self.darcy_factor is not None:
            raise ValueError(
                "mud: give plastic_viscosity or darcy_factor, not both "
                f"(got {self.plastic_viscosity} Pa s and {self.darcy_factor})"
            )
        return self

    @property
    def viscosity(self) -> float:
        """Plastic viscosity [Pa s] used with the Reynolds number (default 0.03)."""
        return self.plastic_viscosity if self.plastic_viscosity is not None else 0.03


def check_disconnect_case(
    disconnect: DisconnectSection | None,
    duration: float,
    mud: MudSection | None,
    has_tensioner: bool,
    riser_fluid_density: float | None,
    anti_recoil_given: bool,
) -> None:
    """Cross-section rules of a disconnect case (raises ValueError with the fields)."""
    if disconnect is not None and not has_tensioner:
        raise ValueError("a 'disconnect' needs a coupled case (platform, tensioner, riser)")
    if disconnect is not None:
        start = disconnect.time if disconnect.time is not None else disconnect.settle_time
        if start is not None and start >= duration:
            raise ValueError(
                f"the disconnect (time or settle_time {start} s) must come before "
                f"solver.duration ({duration} s)"
            )
    if mud is not None and disconnect is None:
        raise ValueError("'mud' is only used with a 'disconnect' section")
    if anti_recoil_given and disconnect is None:
        raise ValueError("tensioner.anti_recoil is only used with a 'disconnect' section")
    if mud is not None and mud.density is not None and riser_fluid_density is not None:
        if abs(mud.density - riser_fluid_density) > 1e-9 * riser_fluid_density:
            raise ValueError(
                f"mud.density ({mud.density} kg/m3) must equal riser.internal_fluid_density "
                f"({riser_fluid_density} kg/m3): set both, or only the riser's"
            )
