"""Case section ``riser`` (SPEC Sec. 5). Owned by the riser module."""

from __future__ import annotations

from pydantic import Field

from tensim.case.types import Density, Length, Positive, Pressure, StrictModel


class RiserSection(StrictModel):
    """Top-tensioned drilling riser (paper Table 4)."""

    length: Positive[Length] = 1500.0
    inner_diameter: Positive[Length] = 0.508
    outer_diameter: Positive[Length] = 0.5334
    density: Positive[Density] = 7850.0
    youngs_modulus: Positive[Pressure] = 2.07e11
    internal_fluid_density: Positive[Density] = 1025.0
    n_elements: int = Field(60, ge=2, le=5000)
