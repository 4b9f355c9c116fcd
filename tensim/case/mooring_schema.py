"""Case section ``mooring`` (SPEC Sec. 6). Owned by the mooring module."""

from __future__ import annotations

from tensim.case.types import StrictModel


class MooringSection(StrictModel):
    """Quasi-static taut-leg mooring lines."""
