"""The validated case: root model and the sections shared by all runs
(docs/user-guide.md#case-files).

A section that is omitted or ``null`` means that component is absent: ``platform`` +
``waves`` alone is a free-floating platform run, ``tensioner`` + ``stroke`` alone a
prescribed-stroke run. All values are SI after validation.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, PrivateAttr, model_validator

from tensim.case.disconnect_schema import DisconnectSection, MudSection, check_disconnect_case
from tensim.case.fatigue_schema import ExtremesSection, FatigueSection, fatigue_problem
from tensim.case.mooring_schema import MooringSection
from tensim.case.platform_schema import PlatformSection
from tensim.case.riser_schema import RiserSection
from tensim.case.tensioner_schema import StrokeSection, TensionerSection
from tensim.case.types import (
    Density,
    Length,
    NonNegative,
    Positive,
    StrictModel,
    Time,
    Velocity,
)
from tensim.case.waves_schema import WavesSection


class Current(StrictModel):
    """Current profile on Morison members: uniform (exponent 0) or power law [m/s]."""

    surface_speed: NonNegative[Velocity]
    heading_deg: float = Field(0.0, ge=-360.0, le=360.0)
    exponent: float = Field(0.0, ge=0.0, le=1.0)


class EnvironmentSection(StrictModel):
    """Water depth [m], water density [kg/m3], gravity [m/s2], current."""

    water_depth: Positive[Length] = 1500.0
    water_density: Positive[Density] = 1025.0
    gravity: float = Field(9.80665, gt=9.7, lt=9.9)
    current: Current | None = None


class SolverSection(StrictModel):
    """Fixed-step time integration [s]. ``ramp`` None: the default of
    docs/theory.md#ramp-and-current.

    ``integrator`` names the coupled scheme (``docs/theory.md#coupled-integrator``):
    ``imex`` (default: riser axial springs and dashpots implicit by the trapezoidal rule,
    bending, Morison and the platform explicit, the tensioner friction a Moreau step on the
    ring's Delassus scalar; a step of about 25 ms) or ``symplectic_euler`` (the reference:
    semi-implicit Euler with the axial dashpots and the friction implicit, dt below 90 % of
    the highest axial mode's explicit limit). ``dt: auto`` (default) takes each
    integrator's step from its stability and accuracy rule (``tensim.model.time_step``); a
    given dt is checked against that rule. Prescribed-stroke runs are exact; platform-only
    runs use RK4.
    """

    dt: Literal["auto"] | Positive[Time] = Field("auto", union_mode="left_to_right")
    duration: Positive[Time] = 1000.0
    ramp: NonNegative[Time] | None = None
    integrator: Literal["imex", "symplectic_euler"] = "imex"


class OutputSection(StrictModel):
    """Output sampling interval and the transient excluded from statistics [s]."""

    dt: Positive[Time] = 0.1
    transient: NonNegative[Time] = 0.0


class Case(StrictModel):
    """A complete tensim case, every value in SI."""

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.=\-]+$")
    description: str = ""
    environment: EnvironmentSection = EnvironmentSection()
    waves: WavesSection | None = None
    stroke: StrokeSection | None = None
    tensioner: TensionerSection | None = None
    platform: PlatformSection | None = None
    riser: RiserSection | None = None
    mooring: MooringSection | None = None
    solver: SolverSection = SolverSection()
    output: OutputSection = OutputSection()
    fatigue: FatigueSection | None = None
    extremes: ExtremesSection = ExtremesSection()
    disconnect: DisconnectSection | None = None
    mud: MudSection | None = None
    _source: str = PrivateAttr(default="")

    @property
    def source(self) -> str:
        """The case file this case was loaded from (for messages), or its name."""
        return self._source or self.name

    @model_validator(mode="after")
    def _runnable(self) -> Case:
        if self.stroke is not None and self.tensioner is None:
            raise ValueError("a prescribed 'stroke' needs a 'tensioner' section")
        if problem := fatigue_problem(self.fatigue, self.riser):
            raise ValueError(problem)
        if self.output.transient >= self.solver.duration:
            raise ValueError(
                f"output.transient must be < solver.duration (got {self.output.transient} s "
                f">= {self.solver.duration} s)"
            )
        if self.solver.dt != "auto" and self.output.dt < self.solver.dt:
            raise ValueError(
                f"output.dt must be >= solver.dt (got {self.output.dt} s < {self.solver.dt} s)"
            )
        check_disconnect_case(
            self.disconnect,
            self.solver.duration,
            self.mud,
            self.platform is not None and self.tensioner is not None and self.riser is not None,
            self.riser.internal_fluid_density if self.riser is not None else None,
            self.tensioner is not None and self.tensioner.anti_recoil is not None,
        )
        return self

    @property
    def kind(self) -> Literal["prescribed_stroke", "coupled", "platform", "none"]:
        """What kind of run this case describes (``none``: nothing to run, e.g. mooring only)."""
        if self.stroke is not None:
            return "prescribed_stroke"
        if self.platform is not None and self.tensioner is not None and self.riser is not None:
            return "coupled"
        if self.platform is not None:
            return "platform"
        return "none"
