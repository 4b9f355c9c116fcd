"""Platform static equilibrium under hydrostatics (WAMIT semisub.hst), moorings and loads."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tensim.errors import RunError
from tensim.solver.statics import equilibrium_residual, solve_platform_equilibrium

RHO = 1025.0
G = 9.80665
VOLUME = 50710.0  # [m3] displaced volume of the MSS semisub (data README)
MASS = 51_979_800.0  # [kg] (data README, config_parameters.m)
TENSIONER = np.array(
    [0.0, 0.0, -6.17e6, 0.0, 0.0, 0.0]
)  # 3 cylinders at 6.17 MN (docs/theory.md#operating-point)


def read_hst(path: Path) -> np.ndarray:
    """WAMIT .hst: rows ``i j C_ij/(rho g)`` (ULEN = 1), returned dimensional [N/m ...]."""
    matrix = np.zeros((6, 6))
    for line in path.read_text().split("\n"):
        fields = line.split()
        if len(fields) == 3:
            matrix[int(fields[0]) - 1, int(fields[1]) - 1] = float(fields[2])
    return RHO * G * matrix


@pytest.fixture(scope="module")
def hydrostatics(reference_data):
    return read_hst(reference_data / "mss-semisub" / "semisub.hst")


def _buoyancy_and_weight():
    return (
        np.array([0.0, 0.0, RHO * G * VOLUME, 0.0, 0.0, 0.0]),
        np.array([0.0, 0.0, -MASS * G, 0.0, 0.0, 0.0]),
    )


def test_mooring_and_tensioner_set_the_platform_down(hydrostatics, hysy981_mooring):
    buoyancy, weight = _buoyancy_and_weight()
    x = solve_platform_equilibrium(hydrostatics, buoyancy, weight, [hysy981_mooring], TENSIONER)
    residual = equilibrium_residual(
        x, hydrostatics, buoyancy + weight + TENSIONER, [hysy981_mooring]
    )
    assert np.max(np.abs(residual)) < 1.0  # N, N m: against loads of 5e8 N
    assert np.all(np.abs(x[[0, 1, 3, 4, 5]]) < 1e-6)  # symmetric spread: heave only
    # linear estimate with the mooring's heave stiffness at zero offset; the taut lines'
    # vertical stiffness varies by ~1 % over 1.5 m of heave, so 1 % agreement
    unbalance = buoyancy[2] + weight[2] + TENSIONER[2] + hysy981_mooring.static_force()[2]
    linear = unbalance / (hydrostatics[2, 2] + hysy981_mooring.stiffness()[2, 2])
    assert x[2] == pytest.approx(linear, rel=0.01)
    assert -1.7 < x[2] < -1.3  # about 15 MN on 9.8 MN/m + 0.53 MN/m


def test_steady_surge_load(hydrostatics, hysy981_mooring):
    buoyancy, weight = _buoyancy_and_weight()
    # mass balanced so the platform floats level at zero offset (as the platform issue does)
    weight[2] = -(buoyancy[2] + TENSIONER[2] + hysy981_mooring.static_force()[2])
    push = np.array([1.0e6, 0.0, 0.0, 0.0, 0.0, 0.0])
    x = solve_platform_equilibrium(
        hydrostatics, buoyancy, weight, [hysy981_mooring], TENSIONER + push
    )
    constant = buoyancy + weight + TENSIONER + push
    assert np.max(np.abs(equilibrium_residual(x, hydrostatics, constant, [hysy981_mooring]))) < 1.0
    linear = np.linalg.solve(hydrostatics + hysy981_mooring.stiffness(), push)
    # 3.5 m offset on a curve that softens by ~2 % over it (restoring curve): 3 %
    assert x[0] == pytest.approx(linear[0], rel=0.03)
    assert x[4] == pytest.approx(linear[4], rel=0.05)
    assert 3.0 < x[0] < 4.0
    assert abs(x[1]) < 1e-6 and abs(x[5]) < 1e-8


def test_no_horizontal_restoring_is_a_run_error(hydrostatics):
    buoyancy, weight = _buoyancy_and_weight()
    with pytest.raises(RunError, match=r"no restoring stiffness in surge"):
        solve_platform_equilibrium(hydrostatics, buoyancy, weight, [], np.zeros(6))
