"""The MSS semi-submersible of the reference data (``$TENSIM_REFERENCE_DATA/mss-semisub``):
the water density and gravity of its WAMIT run and its hull as tensim parameters. The
fixtures of ``conftest.py`` build on them; tests that read the WAMIT files themselves import
them from here."""

from __future__ import annotations

#: Water density [kg/m3] and gravity [m/s2] of the WAMIT run of the MSS semi-submersible.
WAMIT_RHO, WAMIT_G = 1025.0, 9.81
#: The MSS semi-submersible as a tensim hull [m]: 115 x 80 m, draft 21 m, columns 17.6 m
#: square with 8.8 m corner radii (so round).
MSS_HULL = {
    "draft": 21.0,
    "pontoon_length": 115.0,
    "pontoon_width": 18.0,
    "pontoon_height": 10.0,
    "pontoon_spacing": 62.0,
    "pontoon_end_radius": 9.0,
    "column_length": 17.6,
    "column_width": 17.6,
    "column_corner_radius": 8.8,
    "column_spacing_x": 62.0,
}
