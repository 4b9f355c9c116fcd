"""Case section ``mooring`` (docs/user-guide.md#case-files, docs/theory.md#mooring).

Example (the HYSY-981 default is ``cases/mooring/hysy981.yaml``)::

    mooring:
      pretension: 1.5 MN             # or anchor_radius, or an anchor per line
      fairlead_radius: 47.0          # [m] body frame, along each line's azimuth
      fairlead_z: -15.0              # [m] body frame (origin: waterplane centre)
      line_types:
        wire_polyester_wire:
          segments:                  # from the anchor to the fairlead
            - {name: lower_wire, length: 90, diameter: 140 mm, mass_per_length: 97,
               material_density: 7850, axial_stiffness: 1.74e9, mbl: 1.69e7}
            - ...
      lines:
        - {line_type: wire_polyester_wire, azimuth_deg: 22.5}
        - ...

The anchors lie on a flat, frictionless seabed (``z = -environment.water_depth``).
``anchor_depth`` [m] (optional) states the seabed depth the layout was designed for; a case
whose ``environment.water_depth`` differs is refused at validate time
(``docs/reliability.md#consistency-rules``).
"""

from __future__ import annotations

from pydantic import Field, model_validator

from tensim.case.types import (
    Density,
    Force,
    ForcePerLength,
    Length,
    MassPerLength,
    NonNegative,
    Positive,
    StrictModel,
)


class SegmentSpec(StrictModel):
    """One homogeneous segment: exactly one of ``submerged_weight`` or ``material_density``.

    ``submerged_weight`` [N/m] is the weight in water per length; ``material_density``
    [kg/m3] gives it from the mass and the material's own volume, ``w = m g (1 - rho_w /
    rho_m)`` (never from the nominal diameter, docs/theory.md#taut-leg-lines).
    """

    name: str = Field("segment", min_length=1)
    length: Positive[Length]
    diameter: Positive[Length]
    mass_per_length: Positive[MassPerLength]
    submerged_weight: Positive[ForcePerLength] | None = None
    material_density: Positive[Density] | None = None
    axial_stiffness: Positive[Force]
    mbl: Positive[Force]
    hydrodynamic_diameter: Positive[Length] | None = None

    @model_validator(mode="after")
    def _one_weight(self) -> SegmentSpec:
        given = [
            k for k in ("submerged_weight", "material_density") if getattr(self, k) is not None
        ]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of submerged_weight [N/m] or material_density [kg/m3] "
                f"(got {', '.join(given) or 'neither'})"
            )
        return self


class LineTypeSpec(StrictModel):
    """A line design: its segments, listed from the anchor to the fairlead."""

    segments: list[SegmentSpec] = Field(min_length=1)


class LineSpec(StrictModel):
    """One line: type, azimuth (direction from the platform towards the anchor, degrees
    anticlockwise from +x), and optionally its own fairlead [m, body frame] and anchor
    [x, y] [m, global frame, on the seabed]."""

    line_type: str = Field(min_length=1)
    azimuth_deg: float = Field(ge=-360.0, le=360.0)
    fairlead: tuple[Length, Length, Length] | None = None
    anchor: tuple[Length, Length] | None = None


class TableSpec(StrictModel):
    """Extent and resolution of each line type's fairlead-force table.

    The table covers every line's nominal span +- ``horizontal_margin`` and nominal fairlead
    height +- ``vertical_margin`` [m]; a platform position outside it is a run error.
    """

    horizontal_margin: Positive[Length] = 60.0
    vertical_margin: Positive[Length] = 12.0
    span_points: int = Field(81, ge=8, le=1000)
    height_points: int = Field(13, ge=4, le=200)


class MooringSection(StrictModel):
    """Quasi-static taut-leg (or catenary) mooring lines, solved with MoorPy.

    Anchors: per line ``anchor``, else ``anchor_radius`` [m] from the platform centre along
    the azimuth, else the span that gives ``pretension`` [N] at the fairlead at zero offset.
    Fairleads: per line ``fairlead``, else ``fairlead_radius`` [m] along the azimuth at
    ``fairlead_z`` [m] (body frame). ``anchor_depth`` [m]: the seabed depth below the mean
    surface that the anchors (and the line lengths) were laid out for, when stated.
    """

    line_types: dict[str, LineTypeSpec] = Field(min_length=1)
    lines: list[LineSpec] = Field(min_length=1)
    pretension: Positive[Force] | None = None
    anchor_radius: Positive[Length] | None = None
    fairlead_radius: NonNegative[Length] | None = None
    fairlead_z: Length | None = None
    anchor_depth: Positive[Length] | None = None
    table: TableSpec = TableSpec.model_validate({})

    @model_validator(mode="after")
    def _consistent(self) -> MooringSection:
        problems: list[str] = []
        for i, line in enumerate(self.lines):
            if line.line_type not in self.line_types:
                problems.append(
                    f"lines.{i}.line_type: unknown line type (got {line.line_type!r}; "
                    f"defined: {', '.join(sorted(self.line_types))})"
                )
        needs_anchor = [i for i, line in enumerate(self.lines) if line.anchor is None]
        if self.pretension is not None and self.anchor_radius is not None:
            problems.append(
                f"give pretension or anchor_radius, not both (got pretension {self.pretension} N"
                f", anchor_radius {self.anchor_radius} m)"
            )
        elif needs_anchor and self.pretension is None and self.anchor_radius is None:
            problems.append(
                f"lines {needs_anchor} have no anchor: give pretension [N], anchor_radius [m] "
                "or an anchor per line"
            )
        needs_fairlead = [i for i, line in enumerate(self.lines) if line.fairlead is None]
        if needs_fairlead and (self.fairlead_radius is None or self.fairlead_z is None):
            problems.append(
                f"lines {needs_fairlead} have no fairlead: give fairlead_radius and fairlead_z "
                "[m] or a fairlead per line"
            )
        if self.fairlead_z is not None and self.fairlead_z >= 0.0:
            problems.append(f"fairlead_z: must be below the surface, < 0 (got {self.fairlead_z} m)")
        problems += self._weight_problems()
        if self.pretension is not None:
            problems += self._pretension_problems(self.pretension)
        if problems:
            raise ValueError("; ".join(problems))
        return self

    def _weight_problems(self) -> list[str]:
        problems = []
        for name, line_type in self.line_types.items():
            for j, seg in enumerate(line_type.segments):
                where = f"line_types.{name}.segments.{j}"
                # in water a segment weighs less than in air: w < m g (g < 9.9 m/s2 in any
                # case); material_density against the water density is checked at build
                if seg.submerged_weight is not None and (
                    seg.submerged_weight >= 9.9 * seg.mass_per_length
                ):
                    problems.append(
                        f"{where}.submerged_weight: must be below the weight in air m g "
                        f"(got {seg.submerged_weight} N/m for {seg.mass_per_length} kg/m)"
                    )
        return problems

    def _pretension_problems(self, pretension: float) -> list[str]:
        problems = []
        for line in self.lines:
            line_type = self.line_types.get(line.line_type)
            if line_type is None or line.anchor is not None:
                continue
            weakest = min(seg.mbl for seg in line_type.segments)
            if pretension >= weakest:
                problems.append(
                    f"pretension: must be below the smallest MBL of line type {line.line_type!r}"
                    f", {weakest:.6g} N (got {pretension:.6g} N)"
                )
                break
        return problems
