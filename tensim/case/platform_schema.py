"""Case section ``platform`` (SPEC Sec. 4). Owned by the platform hydrodynamics module."""

from __future__ import annotations

from tensim.case.types import StrictModel


class PlatformSection(StrictModel):
    """The floating platform: hydrodynamic database, hull, mass, drag."""

    hydro_database: str | None = None
    initial_offset: tuple[float, float, float, float, float, float] = (0, 0, 0, 0, 0, 0)
