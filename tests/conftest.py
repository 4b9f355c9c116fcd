"""Shared fixtures: reference data location, case folder, numeric tolerances."""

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
