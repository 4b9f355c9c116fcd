"""Shared fixtures: reference data location, case folder, the paper's tensioner and its
shared regular-waves-1 run, the MSS semi-submersible (hull and WAMIT database) and the
HYSY-981 mooring system. Their numbers live in the helper modules :mod:`coupled_runs` (case
folder, shortened window, the in-process run cache) and :mod:`mss_semisub`."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from coupled_runs import CASES, SHORT, coupled_run
from mss_semisub import MSS_HULL, WAMIT_G, WAMIT_RHO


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


@pytest.fixture(scope="session")
def paper_tensioner():
    """The paper's tensioner: 3 cylinders at 6.17 MN nominal, defaults otherwise (at its
    operating point)."""
    from tensim.case.tensioner_schema import TensionerSection
    from tensim.solver.operating_point import tensioner_from_section

    return tensioner_from_section(TensionerSection(n_cylinders=3, nominal_tension=6.17e6))


@pytest.fixture(scope="session")
def regular1_short():
    """The shortened regular-waves-1 run (:data:`coupled_runs.SHORT`), run once per process
    and shared with the modules that call :func:`coupled_runs.coupled_run` directly."""
    return coupled_run("regular1", *SHORT)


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


@pytest.fixture
def wamit_mss_copy(reference_data, tmp_path) -> Path:
    """A fresh copy of the MSS WAMIT files in ``tmp_path`` as ``s.1``, ``s.3``, ``s.hst``,
    ``s.frc`` and ``s.9`` (tests may damage them); the path of ``s.1``."""
    for ext in (".1", ".3", ".hst", ".frc", ".9"):
        shutil.copy(reference_data / "mss-semisub" / f"semisub{ext}", tmp_path / f"s{ext}")
    return tmp_path / "s.1"


@pytest.fixture(scope="session")
def hysy981_mooring(cases_dir, tmp_path_factory):
    """The mooring system of ``cases/mooring/hysy981.yaml``, tables cached for the session."""
    from tensim.case.load import load_case
    from tensim.model.mooring import build_mooring

    case = load_case(cases_dir / "mooring" / "hysy981.yaml")
    cache = Path(tmp_path_factory.getbasetemp()) / "mooring-cache"
    env = case.environment
    return build_mooring(case.mooring, env.water_depth, env.water_density, env.gravity, cache)
