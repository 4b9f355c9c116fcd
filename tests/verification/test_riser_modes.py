"""Riser natural frequencies against independent references (docs/validation.md#riser-and-moordyn).

- Axial: a bar fixed at the wellhead, EA and mu = steel + internal fluid (which moves with
  the pipe), with the tension-ring mass M and the tensioner's linear stiffness k_t at the
  top: ``EA b cos(bL) = (M w^2 - k_t) sin(bL)``, ``b = w sqrt(mu/EA)``, first root solved
  here with brentq. Tolerance 2 % (the validation target); the lumped-mass error is O((bh)^2),
  ~1e-4.
- Lateral: an independent finite-difference eigenvalue of a pinned-pinned beam
  ``(EI w'')'' - (T w')' = w^2 m w`` with the effective tension varying linearly from the
  bottom to the top, m = steel + contents + normal added mass (Ca = 1), on the stretched
  length, 4000 points (second-order error ~1e-7). Tolerance 2 % (the validation target).
- Mesh convergence: doubling the elements moves both frequencies by < 0.5 % (the convergence
target).
- Rayleigh damping: the first axial mode's modal damping ratio is the requested 1 %.
The tensioner spring is ``3 gas_stiffness(s0)`` = 3 x 69.98 kN/m at the operating stroke of
3 cylinders at 6.17 MN (s0 = -2.9814 m; 73.856 kN/m per cylinder at mid-stroke).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import brentq

from tensim.case.riser_schema import RiserSection
from tensim.model.riser import build_riser
from tensim.physics.riser_statics import riser_modes, riser_statics

RHO, G, DEPTH = 1025.0, 9.80665, 1500.0
TOP_TENSION = 6.17e6
AREA_OUT = math.pi / 4 * 0.5334**2
AREA_IN = math.pi / 4 * 0.508**2
EA = 207e9 * (AREA_OUT - AREA_IN)
EI = 207e9 * math.pi / 64 * (0.5334**4 - 0.508**4)
RING = 30000.0


@pytest.fixture(scope="module")
def k_top(paper_tensioner) -> float:
    """The tensioner's linear stiffness at the top [N/m]: 3 cylinders at the operating stroke."""
    return 3 * float(paper_tensioner.gas_stiffness(paper_tensioner.operating_stroke))


def _solved(section: RiserSection, k_top: float):
    model = build_riser(section, DEPTH, RHO, G, top_stiffness=k_top)
    x, z, tension = riser_statics(model, TOP_TENSION)
    modes = riser_modes(model, x, z, top_stiffness=k_top)
    return model, z, modes


@pytest.fixture(scope="module")
def solved(k_top):
    return {
        key: _solved(
            RiserSection(grading=key[0], n_elements=key[1], internal_fluid_density=key[2]), k_top
        )
        for key in [
            ("graded", 60, RHO),
            ("graded", 120, RHO),
            ("uniform", 60, RHO),
            ("uniform", 120, RHO),
            ("graded", 60, 1500.0),
        ]
    }


def axial_reference(contents_density: float, k_top: float) -> float:
    """First axial frequency [Hz] of the bar with the top mass and spring k_top [N/m]."""
    mu = 7850 * (AREA_OUT - AREA_IN) + contents_density * AREA_IN
    speed = math.sqrt(EA / mu)

    def residual(bl: float) -> float:
        omega = bl * speed / 1500.0
        return EA * bl / 1500.0 * math.cos(bl) - (RING * omega**2 - k_top) * math.sin(bl)

    bl = brentq(residual, 0.1, math.pi / 2 + 0.5, xtol=1e-14)
    return bl * speed / 1500.0 / (2 * math.pi)


def lateral_reference(bottom: float, top: float, length: float, mass: float) -> float:
    """First frequency [Hz] of a pinned-pinned beam, tension linear from bottom to top [N]."""
    n = 4000
    h = length / (n + 1)
    y_half = (np.arange(n + 1) + 0.5) * h  # T at i + 1/2, i = 0..n
    t_half = bottom + (top - bottom) * y_half / length
    band = np.zeros((3, n))  # upper form: band[2 - k, j] = A[j - k, j]
    band[2] = (t_half[:-1] + t_half[1:]) / h**2 + 6 * EI / h**4
    band[2, 0] -= EI / h**4  # pinned: ghost w_-1 = -w_1 (w'' = 0)
    band[2, -1] -= EI / h**4
    band[1, 1:] = -t_half[1:-1] / h**2 - 4 * EI / h**4
    band[0, 2:] = EI / h**4
    eigenvalue = scipy.linalg.eig_banded(band, select="i", select_range=(0, 0), eigvals_only=True)[
        0
    ]
    return math.sqrt(eigenvalue / mass) / (2 * math.pi)


def test_top_stiffness_is_the_spec_value(paper_tensioner, k_top) -> None:
    assert float(paper_tensioner.gas_stiffness(0.0)) == pytest.approx(73856.0, rel=1e-4)
    assert k_top == pytest.approx(3 * 69980.0, rel=1e-3)


@pytest.mark.parametrize("key", [("graded", 60, RHO), ("uniform", 60, RHO), ("graded", 60, 1500.0)])
def test_axial_frequency_matches_the_bar(solved, k_top, key) -> None:
    _, _, modes = solved[key]
    frequency = modes.omega[modes.first(axial=True)] / (2 * math.pi)
    assert frequency == pytest.approx(axial_reference(key[2], k_top), rel=0.02)
    assert frequency == pytest.approx(axial_reference(key[2], k_top), rel=1e-3)  # measured 4e-5


@pytest.mark.parametrize("key", [("graded", 60, RHO), ("uniform", 60, RHO)])
def test_lateral_frequency_matches_the_beam(solved, key) -> None:
    model, z, modes = solved[key]
    stretched = z[-1] - z[0]
    weight_per_length = (model.total_submerged_weight - RING * G) / stretched
    top = TOP_TENSION - RING * G
    mass = (model.node_mass.sum() - RING + model.added_mass.sum()) / stretched
    reference = lateral_reference(top - weight_per_length * stretched, top, stretched, mass)
    frequency = modes.omega[modes.first(axial=False)] / (2 * math.pi)
    assert frequency == pytest.approx(reference, rel=0.02)
    assert frequency == pytest.approx(reference, rel=2e-3)  # measured 1e-4 to 5e-4


@pytest.mark.parametrize("grading", ["graded", "uniform"])
def test_mesh_convergence(solved, grading) -> None:
    coarse, fine = solved[(grading, 60, RHO)][2], solved[(grading, 120, RHO)][2]
    for axial in (True, False):
        f_coarse = coarse.omega[coarse.first(axial)]
        f_fine = fine.omega[fine.first(axial)]
        assert f_coarse == pytest.approx(f_fine, rel=5e-3)


def test_rayleigh_damping_is_one_percent_at_the_first_axial_mode(solved) -> None:
    """zeta = beta w / 2 times the riser's energy share: 1 % by construction (bar estimate)."""
    for key in [("graded", 60, RHO), ("uniform", 120, RHO)]:
        _, _, modes = solved[key]
        assert modes.damping_ratio[modes.first(axial=True)] == pytest.approx(0.01, rel=0.01)
