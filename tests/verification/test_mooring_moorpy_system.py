"""The assembled 6-DOF mooring load against MoorPy solving the whole system directly.

Reference: a MoorPy ``System`` with the platform as a coupled ``Body`` and all eight
three-segment lines (free connection points), solved at each platform position with
MoorPy's own kinematics and force summation; tensim uses its tables and its own rigid-body
assembly. Both are quasi-static with the same catenary, so they differ only by the spline
interpolation (< 1e-3, see the table tests) and the equilibrium tolerances.
"""

from __future__ import annotations

import numpy as np
import pytest


@pytest.fixture(scope="module")
def moorpy_platform(hysy981_mooring):
    """``force(x)``: MoorPy's line load on the platform body at displacement ``x``."""
    import moorpy

    rho, g = 1025.0, 9.80665
    system = moorpy.System(depth=1500.0, rho=rho, g=g)
    body = system.addBody(-1, np.zeros(6))
    for i, line_type in enumerate(hysy981_mooring.line_types):
        anchor, fairlead = hysy981_mooring.anchors[i], hysy981_mooring.fairleads_body[i]
        system.addPoint(1, anchor)
        lengths = np.cumsum([s.length for s in line_type.segments])
        for j, seg in enumerate(line_type.segments):
            if j == len(line_type.segments) - 1:
                point = system.addPoint(1, fairlead)
                body.attachPoint(point.number, fairlead)
            else:
                system.addPoint(0, anchor + (fairlead - anchor) * lengths[j] / lengths[-1])
            props = {
                "name": seg.name,
                "m": seg.mass_per_length,
                "w": seg.submerged_weight,
                "d_vol": seg.volume_diameter(rho, g),
                "EA": seg.axial_stiffness,
                "MBL": seg.mbl,
                "d_nom": seg.diameter,
                "material": seg.name,
                "Cd": 0.0,
                "CdAx": 0.0,
                "Ca": 0.0,
                "CaAx": 0.0,
            }
            n = len(system.pointList)
            system.addLine(seg.length, props, nSegs=10, pointA=n - 1, pointB=n)
    system.initialize()

    def force(x: np.ndarray) -> np.ndarray:
        body.setPosition(np.asarray(x, dtype=float))
        system.solveEquilibrium(tol=1e-6, maxIter=2000)
        return np.asarray(body.getForces(lines_only=True), dtype=float)

    return force


def test_six_dof_load_matches_moorpy_system(hysy981_mooring, moorpy_platform):
    for x in (
        np.zeros(6),
        np.array([5.0, -3.0, -1.0, 0.01, 0.02, 0.03]),
        np.array([-12.0, 8.0, 2.0, -0.03, 0.01, -0.05]),
    ):
        reference = moorpy_platform(x)
        tensim = hysy981_mooring.static_force(x)
        scale = np.array([1.0, 1.0, 1.0, 50.0, 50.0, 50.0]) * np.abs(reference[2])
        # 1e-5 of the vertical load (x 50 m lever for moments): spline error ~1e-6 measured
        assert np.all(np.abs(tensim - reference) <= 1e-5 * scale), (x, tensim - reference)


def test_surge_stiffness_within_2_percent_of_moorpy_finite_difference(
    hysy981_mooring, moorpy_platform
):
    stiffness = hysy981_mooring.stiffness(np.zeros(6))
    for j in (0, 2):  # surge and heave, central differences of +-0.5 m
        dx = np.zeros(6)
        dx[j] = 0.5
        reference = -(moorpy_platform(dx) - moorpy_platform(-dx)) / 1.0
        assert stiffness[j, j] == pytest.approx(reference[j], rel=0.02)
        assert stiffness[j, j] == pytest.approx(reference[j], rel=1e-3)  # measured 1.4e-4
    assert stiffness[0, 0] == pytest.approx(287.4e3, rel=1e-3)  # estimate: about 4 x 71 kN/m
