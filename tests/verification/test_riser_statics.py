"""Riser static equilibrium against the exact effective-tension balance
(docs/theory.md#lumped-mass-model).

For a riser hanging under a vertical top force ``T_top`` the effective tension at arc
length s is ``T_top - W_ring - int_s^L w ds'`` (w: submerged weight per length). With the
lumped weights (half of each element to each node) this holds exactly at every element's
midpoint, so the vertical riser is checked to 1e-9 (the Newton tolerance), far inside the
target of 0.1 %; with a 20 m top offset the tension also carries the horizontal reaction
(``H^2 / 2T``, about 1e-4 of T), checked at the same 0.1 %.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.case.riser_schema import RiserSection
from tensim.model.riser import build_riser
from tensim.physics.riser_statics import riser_statics

RHO, G, DEPTH = 1025.0, 9.80665, 1500.0
TOP_TENSION = 6.17e6  # [N] the paper's mean tension
AREA_OUT = math.pi / 4 * 0.5334**2
AREA_IN = math.pi / 4 * 0.508**2
WEIGHT = (7850 * (AREA_OUT - AREA_IN) + RHO * AREA_IN - RHO * AREA_OUT) * G  # [N/m]


def _expected(model, lift_per_length: float = 0.0, zone: tuple[float, float] = (0.0, 0.0)):
    """T_top - ring weight - weight from each element midpoint to the top [N].

    Pipe weight ``WEIGHT`` per metre, less ``lift_per_length`` on the arc-length ``zone``.
    """
    s_mid = 0.5 * (model.arc_length[1:] + model.arc_length[:-1])
    length = model.arc_length[-1]
    covered = np.clip(zone[1] - np.maximum(s_mid, zone[0]), 0.0, None)
    return TOP_TENSION - 30000 * G - WEIGHT * (length - s_mid) + lift_per_length * covered


@pytest.mark.parametrize(
    ("grading", "n_elements"), [("uniform", 60), ("graded", 60), ("graded", 120)]
)
def test_effective_tension_is_top_tension_minus_weight_above(grading, n_elements) -> None:
    model = build_riser(RiserSection(grading=grading, n_elements=n_elements), DEPTH, RHO, G)
    x, z, tension = riser_statics(model, TOP_TENSION)
    assert tension == pytest.approx(_expected(model), rel=1e-9)
    assert np.all(x == 0.0)
    # stretch: sum of l0 T / EA, here against the continuous integral (linear tension)
    ea = 207e9 * (AREA_OUT - AREA_IN)
    t_mean = TOP_TENSION - 30000 * G - 0.5 * WEIGHT * 1500
    assert z[-1] - z[0] - 1500.0 == pytest.approx(1500.0 * t_mean / ea, rel=1e-6)


def test_effective_tension_with_buoyancy_modules() -> None:
    modules = {
        "outer_diameter": 1.0,
        "density": 480.0,
        "covered_length": 900.0,
        "distance_from_top": 300.0,
    }
    model = build_riser(
        RiserSection(grading="uniform", n_elements=75, buoyancy=modules), DEPTH, RHO, G
    )  # 20 m elements: the zone edges are nodes
    x, z, tension = riser_statics(model, TOP_TENSION)
    lift = (RHO - 480.0) * math.pi / 4 * (1.0**2 - 0.5334**2) * G
    assert tension == pytest.approx(_expected(model, lift, (300.0, 1200.0)), rel=1e-9)


def test_offset_riser_balances_within_the_spec_tolerance() -> None:
    model = build_riser(RiserSection(), DEPTH, RHO, G)
    x, z, tension = riser_statics(model, TOP_TENSION, top_x_offset=20.0)
    assert x[-1] == 20.0
    assert tension == pytest.approx(_expected(model), rel=1e-3)
    # pinned ends, no lateral load: the horizontal force is the same along the riser
    horizontal = tension * np.diff(x) / np.hypot(np.diff(x), np.diff(z))
    assert horizontal == pytest.approx(horizontal.mean(), rel=2e-3)
    # set-down of the top against the vertical riser, about offset^2 / (2 L) with stretch
    _, z_vertical, _ = riser_statics(model, TOP_TENSION)
    assert z_vertical[-1] - z[-1] == pytest.approx(20.0**2 / (2 * 1500.0), rel=0.03)


def test_too_small_top_tension_is_refused() -> None:
    model = build_riser(RiserSection(), DEPTH, RHO, G)
    with pytest.raises(ValueError, match="does not hold the submerged weight"):
        riser_statics(model, 2.0e6)


def test_static_state_is_at_rest_in_the_dynamic_forces() -> None:
    """The dynamic right side (internal forces - weights + top force) vanishes at statics."""
    from tensim.physics.riser import riser_internal_forces

    model = build_riser(RiserSection(flex_joint_stiffness_lower=5e6), DEPTH, RHO, G)
    x, z, _ = riser_statics(model, TOP_TENSION, top_x_offset=15.0)
    zero = np.zeros_like(x)
    fx, fz = riser_internal_forces(model, x, z, zero, zero)
    fz = fz - model.node_weight
    fz[-1] += TOP_TENSION
    assert np.max(np.abs(fx[1:-1])) < 1e-8 * TOP_TENSION
    assert np.max(np.abs(fz[1:])) < 1e-8 * TOP_TENSION


def test_wall_tension_with_seawater_inside() -> None:
    """Equal densities inside and out: T_wall = T_eff - rho g depth A_steel (Sparks)."""
    from tensim.physics.riser_stress import wall_tension_from_effective

    model = build_riser(RiserSection(), DEPTH, RHO, G)
    x, z, tension = riser_statics(model, TOP_TENSION)
    z_mid = 0.5 * (z[1:] + z[:-1])
    pressure = RHO * G * np.maximum(-z_mid, 0.0)  # seawater inside and out
    wall = wall_tension_from_effective(
        tension, pressure, pressure, model.inner_diameter, model.outer_diameter
    )
    expected = tension - RHO * G * np.maximum(-z_mid, 0.0) * (AREA_OUT - AREA_IN)
    assert wall == pytest.approx(expected, rel=1e-12)
    assert tension[0] - wall[0] == pytest.approx(RHO * G * 1500 * (AREA_OUT - AREA_IN), rel=0.01)
