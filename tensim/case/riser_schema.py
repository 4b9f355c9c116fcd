"""Case section ``riser`` (docs/user-guide.md#case-files, docs/theory.md#riser).

Example (defaults: paper Table 4, E = 207 GPa assumed)::

    riser:
      length: 1500                   # [m] unstretched, wellhead to tension ring
      outer_diameter: 0.5334         # [m]
      inner_diameter: 0.508          # [m]
      density: 7850                  # [kg/m3] steel
      youngs_modulus: 2.07e11        # [Pa]
      internal_fluid_density: 1025   # [kg/m3] seawater (mud: e.g. 1500)
      n_elements: 100
      grading: graded                # graded (fine at the top 15 m and the flex joints) | uniform
      top_mass: 30 t                 # tension ring and slip joint, assumed
      buoyancy: {outer_diameter: 1.2, density: 500, covered_length: 1000, distance_from_top: 150}
      yield_stress: 552 MPa          # API 5L X80 (80 ksi), assumed: the paper gives no grade
      operating_mode: drilling       # drilling | non_drilling | disconnected (API RP 16Q)
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from tensim.case.types import Density, Length, Mass, NonNegative, Positive, Pressure, StrictModel


class BuoyancyModules(StrictModel):
    """Syntactic-foam buoyancy modules on part of the riser.

    ``outer_diameter`` [m] of the modules, ``density`` [kg/m3] of the foam, ``covered_length``
    [m] of riser covered, starting ``distance_from_top`` [m] below the tension ring.
    """

    outer_diameter: Positive[Length]
    density: Positive[Density]
    covered_length: Positive[Length]
    distance_from_top: NonNegative[Length] = 0.0


class RiserSection(StrictModel):
    """Top-tensioned drilling riser (paper Table 4), SI units.

    Flex-joint stiffnesses are rotational [N m/rad] (0: pinned). ``damping_ratio`` is the
    Rayleigh (stiffness-proportional) structural damping at the first axial mode [-].
    Hydrodynamic coefficients are Morison's, per unit length, on the outer (module)
    diameter: normal drag ``drag_coefficient``, normal added mass
    ``added_mass_coefficient``, axial skin friction ``axial_drag_coefficient`` (on the
    wetted perimeter; small, assumed).

    ``yield_stress`` [Pa] of the pipe steel: default API 5L grade X80, specified minimum
    yield 80 ksi = 551.6 MPa, rounded to 552 MPa (assumed; the paper names no grade).
    ``operating_mode`` sets the API RP 16Q allowable von Mises stress: 0.4 of the yield
    stress while ``drilling``, 0.67 ``non_drilling`` (connected) and ``disconnected``
    (``docs/reliability.md#riser-stress``).
    """

    length: Positive[Length] = 1500.0
    inner_diameter: Positive[Length] = 0.508
    outer_diameter: Positive[Length] = 0.5334
    density: Positive[Density] = 7850.0
    youngs_modulus: Positive[Pressure] = 2.07e11
    internal_fluid_density: Positive[Density] = 1025.0
    n_elements: int = Field(100, ge=2, le=5000)
    grading: Literal["graded", "uniform"] = "graded"
    wellhead_height: NonNegative[Length] = 0.0
    top_mass: NonNegative[Mass] = 30000.0
    damping_ratio: float = Field(0.01, ge=0.0, le=0.2)
    flex_joint_stiffness_lower: float = Field(0.0, ge=0.0)
    flex_joint_stiffness_upper: float = Field(0.0, ge=0.0)
    drag_coefficient: float = Field(1.2, ge=0.0, le=5.0)
    added_mass_coefficient: float = Field(1.0, ge=0.0, le=5.0)
    axial_drag_coefficient: float = Field(0.008, ge=0.0, le=1.0)
    buoyancy: BuoyancyModules | None = None
    yield_stress: Positive[Pressure] = 552.0e6
    operating_mode: Literal["drilling", "non_drilling", "disconnected"] = "drilling"

    @model_validator(mode="after")
    def _consistent(self) -> RiserSection:
        if self.inner_diameter >= self.outer_diameter:
            raise ValueError(
                f"inner_diameter must be < outer_diameter "
                f"(got {self.inner_diameter} m >= {self.outer_diameter} m)"
            )
        modules = self.buoyancy
        if modules is not None:
            if modules.outer_diameter <= self.outer_diameter:
                raise ValueError(
                    f"buoyancy.outer_diameter must be > outer_diameter "
                    f"(got {modules.outer_diameter} m <= {self.outer_diameter} m)"
                )
            end = modules.distance_from_top + modules.covered_length
            if end > self.length:
                raise ValueError(
                    f"buoyancy modules must lie on the riser: distance_from_top + "
                    f"covered_length = {end} m > length {self.length} m"
                )
        return self
