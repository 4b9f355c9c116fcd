"""Case section ``platform`` (docs/user-guide.md#case-files, docs/theory.md#platform).

Keys (all SI after loading; rotations in rad):

- ``hydro_database``: a NetCDF database (``.nc``, from ``tensim hydro``) or a WAMIT ``.1``
  file with ``.3``, ``.hst`` (and ``.frc``) beside it; relative to the case file.
- ``hull``: dimensions for ``tensim hydro`` and the Morison drag members.
- ``mass``: mass [kg] (omitted: buoyancy minus the vertical loads), centre of gravity [m],
  radii of gyration about the CoG [m] or a full 6x6 mass matrix about the origin.
- ``drag``: Morison drag on columns and pontoons, optional damping matrices.
- ``radiation``: ``state_space`` (default, faster) or ``convolution``.
- ``mean_drift``: add the mean wave drift load ``r(t) sum_j |A_j|^2 D(w_j, beta_j)``
  (:mod:`tensim.physics.drift`); needs drift coefficients in the database (WAMIT ``.9``
  beside the ``.1`` file, or a NetCDF database written from one). Default false.
- ``vertical_load`` [N]: static downward load of the riser tensioner and mooring; in a
  platform-only run it is applied as a constant force so the platform floats at its draft.
- ``initial_offset`` [m, rad]: initial displacement, e.g. for free-decay runs.
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field, model_validator

from tensim.case.types import Force, Length, Mass, NonNegative, Positive, StrictModel, Time

Matrix6 = tuple[
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
    tuple[float, float, float, float, float, float],
]


class PontoonsSection(StrictModel):
    """Two pontoons along x [m]; ``spacing`` between their centrelines."""

    length: Positive[Length]
    width: Positive[Length]
    height: Positive[Length]
    spacing: Positive[Length]
    end_radius: NonNegative[Length] = 0.0


class ColumnsSection(StrictModel):
    """Four columns on the pontoon centrelines at x = +-spacing_x / 2 [m]."""

    shape: Literal["circular", "rectangular"] = "rectangular"
    diameter: Positive[Length] | None = None
    length: Positive[Length] | None = None
    width: Positive[Length] | None = None
    corner_radius: NonNegative[Length] = 0.0
    spacing_x: Positive[Length]

    @model_validator(mode="after")
    def _dimensions(self) -> ColumnsSection:
        if self.shape == "circular":
            if self.diameter is None or self.length is not None or self.width is not None:
                raise ValueError("a circular column takes 'diameter' only (no length/width)")
        elif self.diameter is not None or self.length is None or self.width is None:
            raise ValueError("a rectangular column takes 'length' and 'width' (no diameter)")
        return self

    def plan(self) -> tuple[float, float, float]:
        """(length along x, width along y, corner radius) [m]."""
        if self.shape == "circular":
            assert self.diameter is not None
            return self.diameter, self.diameter, self.diameter / 2
        assert self.length is not None and self.width is not None
        return self.length, self.width, self.corner_radius


class MeshSection(StrictModel):
    """Panel mesh: target panel size [m], lid against irregular frequencies."""

    panel_size: Positive[Length] = 3.0
    lid: bool = True


class BemSection(StrictModel):
    """Frequency grid and headings of ``tensim hydro``.

    ``periods`` [s] explicitly, or ``n_frequencies`` equally spaced in frequency between
    ``period_max`` and ``period_min``.
    """

    periods: list[Positive[Time]] | None = None
    period_min: Positive[Time] = 4.0
    period_max: Positive[Time] = 40.0
    n_frequencies: int = Field(40, ge=2, le=400)
    headings_deg: list[float] = [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0]

    def omega(self) -> list[float]:
        """Angular frequencies [rad/s], ascending."""
        if self.periods is not None:
            return sorted(2 * math.pi / p for p in self.periods)
        w0, w1 = 2 * math.pi / self.period_max, 2 * math.pi / self.period_min
        step = (w1 - w0) / (self.n_frequencies - 1)
        return [w0 + k * step for k in range(self.n_frequencies)]


class HullSection(StrictModel):
    """Hull dimensions [m] for the BEM mesh and the drag members."""

    draft: Positive[Length]
    pontoons: PontoonsSection
    columns: ColumnsSection
    mesh: MeshSection = MeshSection()
    bem: BemSection = BemSection()


class MassSection(StrictModel):
    """Mass [kg], CoG [m], radii of gyration about the CoG [m] or a 6x6 matrix about the origin."""

    mass: Positive[Mass] | None = None
    centre_of_gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radii_of_gyration: tuple[float, float, float] | None = None
    matrix: Matrix6 | None = None

    @model_validator(mode="after")
    def _one_form(self) -> MassSection:
        if (self.radii_of_gyration is None) == (self.matrix is None):
            raise ValueError("give exactly one of 'radii_of_gyration' and 'matrix'")
        if self.matrix is not None and self.mass is not None:
            raise ValueError("'matrix' already holds the mass: do not give 'mass' too")
        if self.radii_of_gyration is not None and min(self.radii_of_gyration) <= 0:
            raise ValueError(f"radii_of_gyration must be > 0 (got {self.radii_of_gyration} m)")
        return self


class DragSection(StrictModel):
    """Morison drag on the hull (Cd assumed) and optional damping matrices about the origin.

    ``column_cd`` (1.0, assumed) on the columns' horizontal relative velocity;
    ``pontoon_heave_cd`` (2.0, assumed, heave-plate-like) on the pontoons' vertical relative
    velocity; members split into strips of ``strip_length`` [m]. ``linear_damping`` [N s/m ...]
    and ``quadratic_damping`` [N s2/m2 ...]: F = -B1 v - B2 |v| v (elementwise).
    """

    enabled: bool = True
    column_cd: NonNegative[float] = 1.0
    pontoon_heave_cd: NonNegative[float] = 2.0
    strip_length: Positive[Length] = 2.0
    linear_damping: Matrix6 | None = None
    quadratic_damping: Matrix6 | None = None


class RadiationSection(StrictModel):
    """Radiation memory: state-space fit (default) or direct convolution of K(t)."""

    method: Literal["state_space", "convolution"] = "state_space"
    memory: Positive[Time] = 60.0
    fit_tolerance: float = Field(0.01, gt=0.0, lt=0.2)


class PlatformSection(StrictModel):
    """The floating platform: hydrodynamic database, hull, mass, drag."""

    hydro_database: str | None = None
    hull: HullSection | None = None
    mass: MassSection | None = None
    drag: DragSection = DragSection()
    radiation: RadiationSection = RadiationSection()
    mean_drift: bool = False
    vertical_load: NonNegative[Force] = 0.0
    initial_offset: tuple[float, float, float, float, float, float] = (0, 0, 0, 0, 0, 0)
