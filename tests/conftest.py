"""Shared fixtures: reference data location, case folder, the MSS semi-submersible (hull and
WAMIT database) and the HYSY-981 mooring system."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
CASES = REPO / "cases"


@pytest.fixture(scope="session")
def reference_data() -> Path:
    """``$TENSIM_REFERENCE_DATA`` (the shared/data folder).

    Unset: the test is skipped with a reason (a user's clone). Set but missing: the test
    fails, so CI can never skip it silently.
    """
    value = os.environ.get("TENSIM_REFERENCE_DATA")
    if not value:
        pytest.skip("TENSIM_REFERENCE_DATA is not set (reference data not available)")
    path = Path(value)
    if not (path / "mss-semisub" / "semisub.1").is_file():
        pytest.fail(f"TENSIM_REFERENCE_DATA={value} is set but mss-semisub/semisub.1 is missing")
    return path


@pytest.fixture(scope="session")
def cases_dir() -> Path:
    """The shipped ``cases/`` folder."""
    return CASES


#: Water density [kg/m3] and gravity [m/s2] of the WAMIT run of the MSS semi-submersible.
WAMIT_RHO, WAMIT_G = 1025.0, 9.81
#: The MSS semi-submersible (``shared/data/mss-semisub``) as a tensim hull [m]: 115 x 80 m,
#: draft 21 m, columns 17.6 m square with 8.8 m corner radii (so round).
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


@pytest.fixture
def mss_hull_parameters() -> dict[str, float]:
    """The keyword arguments of :func:`mss_hull` (a fresh dict: tests may change it)."""
    return dict(MSS_HULL)


@pytest.fixture(scope="session")
def mss_hull():
    """The :class:`~tensim.physics.hull.HullGeometry` of the MSS semi-submersible."""
    from tensim.physics.hull import HullGeometry

    return HullGeometry(**MSS_HULL)


@pytest.fixture(scope="session")
def wamit_mss(reference_data):
    """The WAMIT database of the MSS semi-submersible (``semisub.1`` and its siblings)."""
    from tensim.io.wamit import read_wamit

    return read_wamit(reference_data / "mss-semisub" / "semisub.1", WAMIT_RHO, WAMIT_G)


@pytest.fixture(scope="session")
def hysy981_mooring(cases_dir, tmp_path_factory):
    """The mooring system of ``cases/mooring/hysy981.yaml``, tables cached for the session."""
    from tensim.case.load import load_case
    from tensim.model.mooring import build_mooring

    case = load_case(cases_dir / "mooring" / "hysy981.yaml")
    cache = Path(tmp_path_factory.getbasetemp()) / "mooring-cache"
    env = case.environment
    return build_mooring(case.mooring, env.water_depth, env.water_density, env.gravity, cache)
