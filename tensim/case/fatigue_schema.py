"""Case sections ``fatigue`` and ``extremes`` (see ``docs/fatigue.md``).

Example::

    fatigue:
      sn_curve: D                    # DNV-RP-C203 curve B1 ... W3, or a user curve:
                                     #   {m: 3, log_a: 11.764, m2: 5, log_a2: 15.606,
                                     #    switch_cycles: 1e6, k: 0.2}
      environment: seawater_cp       # air | seawater_cp | free_corrosion
      scf: 1.0                       # stress concentration factor [-]
      thickness_correction: true     # (t / 25 mm)^k for walls thicker than 25 mm
      design_factor: 1.0             # DFF: divides the life
      n_points: 8                    # points around the circumference (>= 8)
      locations:
        - {name: riser_top, elevation: 1490}   # [m] above the wellhead, unstretched riser
        - {name: wellhead, elevation: 0}
    extremes:
      duration: 3 h                  # [s] duration of the most probable maximum
      method: weibull3               # weibull3 | weibull2 | rayleigh | gpd
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag, model_validator

from tensim.case.riser_schema import RiserSection
from tensim.case.types import Length, NonNegative, Positive, StrictModel, Time
from tensim.post.extremes import METHODS, THREE_HOURS
from tensim.post.sn_curve import CURVE_NAMES, ENVIRONMENTS

CurveName = Literal["B1", "B2", "C", "C1", "C2", "D", "E", "F", "F1", "F3", "G", "W1", "W2", "W3"]
assert set(CurveName.__args__) == set(CURVE_NAMES)  # type: ignore[attr-defined]
Environment = Literal["air", "seawater_cp", "free_corrosion"]
assert set(Environment.__args__) == set(ENVIRONMENTS)  # type: ignore[attr-defined]
ExtremeMethod = Literal["weibull3", "weibull2", "rayleigh", "gpd"]
assert set(ExtremeMethod.__args__) == set(METHODS)  # type: ignore[attr-defined]


class UserSNCurve(StrictModel):
    """A user S-N curve ``log N = log_a - m log S`` (S in MPa), optionally two slopes:
    ``m2``, ``log_a2`` above ``switch_cycles`` (default: where the two lines cross);
    ``k`` thickness exponent [-]."""

    m: float = Field(gt=0.0, le=20.0)
    log_a: float = Field(gt=0.0, le=40.0)
    m2: float | None = Field(None, gt=0.0, le=20.0)
    log_a2: float | None = Field(None, gt=0.0, le=40.0)
    switch_cycles: float | None = Field(None, gt=0.0)
    k: float = Field(0.0, ge=0.0, le=1.0)

    @model_validator(mode="after")
    def _slopes(self) -> UserSNCurve:
        if (self.m2 is None) != (self.log_a2 is None):
            raise ValueError(
                f"a second slope needs both m2 and log_a2 (got m2={self.m2}, log_a2={self.log_a2})"
            )
        if self.switch_cycles is not None and self.m2 is None:
            raise ValueError(
                f"switch_cycles needs a second slope m2, log_a2 (got switch_cycles="
                f"{self.switch_cycles:g} with one slope)"
            )
        return self


def _curve_kind(value: Any) -> str:
    return "str" if isinstance(value, str) else "function-user"


#: A curve name or a user curve; the discriminator validates only the matching branch, so
#: a bad value gets one message (its tags are the ones tensim.case.load drops from paths).
SNCurveField = Annotated[
    Annotated[CurveName, Tag("str")] | Annotated[UserSNCurve, Tag("function-user")],
    Discriminator(_curve_kind),
]


class FatigueLocationSpec(StrictModel):
    """A riser location: ``name`` (summary column suffix), ``elevation`` [m] above the
    wellhead along the unstretched riser."""

    name: str = Field(min_length=1, max_length=40, pattern=r"^[A-Za-z][A-Za-z0-9_]*$")
    elevation: NonNegative[Length]


class FatigueSection(StrictModel):
    """Riser fatigue: S-N curve, environment, SCF, thickness correction, locations."""

    sn_curve: SNCurveField = "D"
    environment: Environment = "seawater_cp"
    scf: float = Field(1.0, ge=1.0, le=10.0)
    thickness_correction: bool = True
    design_factor: float = Field(1.0, ge=1.0, le=20.0)
    n_points: int = Field(8, ge=8, le=360)
    locations: list[FatigueLocationSpec] = Field(min_length=1, max_length=50)

    @model_validator(mode="after")
    def _unique(self) -> FatigueSection:
        names = [location.name for location in self.locations]
        twice = sorted({name for name in names if names.count(name) > 1})
        if twice:
            raise ValueError(f"locations: names must be unique (got {', '.join(twice)} twice)")
        return self


class ExtremesSection(StrictModel):
    """Most probable extremes: ``duration`` [s] (default 3 h) and the peak ``method``."""

    duration: Positive[Time] = THREE_HOURS
    method: ExtremeMethod = "weibull3"


def fatigue_problem(fatigue: FatigueSection | None, riser: RiserSection | None) -> str:
    """A one-line problem with the fatigue locations against the riser, or ``""``."""
    if fatigue is None:
        return ""
    if riser is None:
        return "fatigue: needs a 'riser' section (fatigue locations are on the riser)"
    for i, location in enumerate(fatigue.locations):
        if location.elevation > riser.length:
            return (
                f"fatigue.locations.{i}.elevation: must be within the riser, 0 to "
                f"{riser.length:g} m above the wellhead (got {location.elevation:g} m)"
            )
    return ""
