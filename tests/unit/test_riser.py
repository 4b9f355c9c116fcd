"""Unit tests of the lumped-mass riser model (docs/theory.md#riser): schema, mesh, masses,
kernels."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from tensim.case.riser_schema import RiserSection
from tensim.model.riser import build_riser
from tensim.physics.riser import (
    BOTTOM_FINE_ZONE,
    BOTTOM_FINEST,
    TOP_FINE_ZONE,
    TOP_FINEST,
    bending_moment,
    element_lengths,
    riser_internal_forces,
    turning_angles,
)
from tensim.physics.riser_hydro import hydro_loads, node_mass_matrices

RHO, G, DEPTH = 1025.0, 9.80665, 1500.0
AREA_OUT = math.pi / 4 * 0.5334**2
AREA_IN = math.pi / 4 * 0.508**2


def _model(**kw):
    return build_riser(RiserSection(**kw), DEPTH, RHO, G)


def test_schema_defaults_are_table_4() -> None:
    section = RiserSection()
    assert (section.length, section.outer_diameter, section.inner_diameter) == (
        1500.0,
        0.5334,
        0.508,
    )
    assert section.density == 7850.0 and section.youngs_modulus == 2.07e11
    assert section.top_mass == 30000.0 and section.damping_ratio == 0.01


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"inner_diameter": 0.6}, "inner_diameter must be < outer_diameter"),
        (
            {"buoyancy": {"outer_diameter": 0.5, "density": 500, "covered_length": 100}},
            "buoyancy.outer_diameter must be > outer_diameter",
        ),
        (
            {
                "buoyancy": {
                    "outer_diameter": 1.2,
                    "density": 500,
                    "covered_length": 1450,
                    "distance_from_top": 100,
                }
            },
            "must lie on the riser",
        ),
        ({"n_elemnts": 10}, "Extra inputs are not permitted"),
        ({"grading": "cosine"}, "'graded' or 'uniform'"),
    ],
)
def test_schema_rejects_bad_input(fields, message) -> None:
    with pytest.raises(ValidationError, match=message):
        RiserSection(**fields)


def test_schema_accepts_unit_strings() -> None:
    section = RiserSection(top_mass="30 t", length="1.5 km")
    assert section.top_mass == pytest.approx(30000.0)
    assert section.length == pytest.approx(1500.0)


@pytest.mark.parametrize("grading", ["graded", "uniform"])
def test_element_lengths_cover_the_riser(grading) -> None:
    lengths = element_lengths(1500.0, 100, grading)
    assert lengths.size == 100
    assert lengths.sum() == pytest.approx(1500.0, rel=1e-14)
    assert np.all(np.abs(np.diff(np.log(lengths))) < 0.2)  # smooth: neighbours within 22 %


def test_graded_mesh_is_fine_at_the_top_and_the_lower_flex_joint() -> None:
    """The size ratios of the rule: top zone at TOP_FINEST of the middle size, the lower flex
    joint's zone at BOTTOM_FINEST (docs/theory.md#lumped-mass-model)."""
    lengths = element_lengths(1500.0, 100, "graded")
    upper = np.cumsum(lengths)
    lower = upper - lengths
    top = lengths[lower > 1500.0 - TOP_FINE_ZONE]
    bottom = lengths[upper < BOTTOM_FINE_ZONE]
    middle = lengths.max()
    assert top.size >= 10
    assert np.ptp(top) < 1e-3 * top.min() and top.min() == pytest.approx(lengths.min())
    assert top.min() / middle == pytest.approx(TOP_FINEST, rel=0.01)
    assert bottom.size >= 3
    assert bottom.max() / middle == pytest.approx(BOTTOM_FINEST, rel=0.01)
    assert np.sum(lengths > 0.99 * middle) > 40  # a uniform middle section


def test_masses_and_weights() -> None:
    """Node masses sum to (steel + contents) L + ring; weights to the submerged weight."""
    model = _model(grading="graded")
    steel, contents = 7850 * (AREA_OUT - AREA_IN), RHO * AREA_IN
    assert model.node_mass.sum() == pytest.approx((steel + contents) * 1500 + 30000, rel=1e-12)
    submerged = (steel + contents - RHO * AREA_OUT) * G * 1500 + 30000 * G
    assert model.total_submerged_weight == pytest.approx(submerged, rel=1e-12)
    assert model.added_mass.sum() == pytest.approx(RHO * AREA_OUT * 1500, rel=1e-12)


def test_mud_and_buoyancy_modules_change_mass_and_weight() -> None:
    base = _model()
    mud = _model(internal_fluid_density=1500.0)
    extra = (1500.0 - RHO) * AREA_IN * 1500
    assert mud.node_mass.sum() - base.node_mass.sum() == pytest.approx(extra, rel=1e-10)
    modules = {
        "outer_diameter": 1.2,
        "density": 500.0,
        "covered_length": 1000.0,
        "distance_from_top": 200.0,
    }
    buoyed = _model(buoyancy=modules, grading="uniform", n_elements=75)  # 20 m elements
    annulus = math.pi / 4 * (1.2**2 - 0.5334**2)
    lift = (RHO - 500.0) * annulus * G * 1000.0
    assert base.total_submerged_weight - buoyed.total_submerged_weight == pytest.approx(
        lift, rel=1e-10
    )
    assert buoyed.hydro_diameter.max() == pytest.approx(1.2)


def _energy(model, x, z) -> float:
    """Independent strain energy: sum 1/2 EA/l0 (l - l0)^2 + sum 1/2 k theta^2 (pinned)."""
    dx, dz = np.diff(x), np.diff(z)
    length = np.hypot(dx, dz)
    axial = 0.5 * model.axial_stiffness / model.rest_length * (length - model.rest_length) ** 2
    phi = np.arctan2(dz, dx)
    theta = np.diff(np.concatenate([[math.pi / 2], phi, [math.pi / 2]]))
    return float(axial.sum() + 0.5 * np.sum(model.bend_stiffness * theta**2))


@pytest.fixture(scope="module")
def bent():
    """A stiff-flex-joint model in a stretched, curved, random configuration."""
    model = _model(
        n_elements=12,
        grading="uniform",
        flex_joint_stiffness_lower=1e7,
        flex_joint_stiffness_upper=3e6,
        length=120.0,
    )
    rng = np.random.default_rng(3)
    x = model.node_x + 0.5 * np.sin(np.linspace(0, 3, model.node_x.size)) + 0.01 * rng.random(13)
    z = model.node_z * 1.001 + 0.01 * rng.random(13)
    return model, x, z


def test_internal_forces_are_minus_the_energy_gradient(bent) -> None:
    model, x, z = bent
    zero = np.zeros_like(x)
    fx, fz = riser_internal_forces(model, x, z, zero, zero)
    h = 1e-6
    for i in range(x.size):
        for coord, force in ((x, fx), (z, fz)):
            coord[i] += h
            up = _energy(model, x, z)
            coord[i] -= 2 * h
            down = _energy(model, x, z)
            coord[i] += h
            gradient = (up - down) / (2 * h)
            scale = np.max(np.abs(fz))
            assert force[i] == pytest.approx(-gradient, abs=1e-6 * scale)


def test_internal_forces_balance_with_pinned_ends(bent) -> None:
    """Pinned ends: internal forces sum to zero force and zero moment (Newton's third law)."""
    model, x, z = bent
    pinned = build_riser(
        RiserSection(n_elements=12, grading="uniform", length=120.0), DEPTH, RHO, G
    )
    zero = np.zeros_like(x)
    fx, fz = riser_internal_forces(pinned, x, z, zero, zero)
    scale = np.max(np.abs(fz))
    assert abs(fx.sum()) < 1e-9 * scale and abs(fz.sum()) < 1e-9 * scale
    assert abs(np.sum(x * fz - z * fx)) < 1e-9 * scale * 120.0


def test_rigid_motion_is_force_free() -> None:
    """A rigid translation and rotation (axes rotated with it) leaves no elastic force."""
    model = _model(n_elements=10, grading="uniform", length=100.0, flex_joint_stiffness_lower=1e6)
    angle = 0.3
    x = 5.0 + math.sin(angle) * model.arc_length
    z = -3.0 + math.cos(angle) * model.arc_length
    zero = np.zeros_like(x)
    axis = math.pi / 2 - angle
    fx, fz = riser_internal_forces(model, x, z, zero, zero, bottom_axis=axis, top_axis=axis)
    assert np.max(np.abs(fx)) < 1e-3 and np.max(np.abs(fz)) < 1e-3


def test_structural_damping_dissipates(bent) -> None:
    model, x, z = bent
    rng = np.random.default_rng(7)
    zero = np.zeros_like(x)
    elastic = riser_internal_forces(model, x, z, zero, zero)
    for _ in range(5):
        vx, vz = rng.normal(size=x.size), rng.normal(size=x.size)
        fx, fz = riser_internal_forces(model, x, z, vx, vz)
        power = np.sum((fx - elastic[0]) * vx + (fz - elastic[1]) * vz)
        assert power < 0.0


def test_bending_moment_of_a_circular_arc() -> None:
    """Nodes on a circle of radius R (chords l0): M = EI theta / l0 -> EI / R (chord: 1e-6)."""
    model = _model(n_elements=20, grading="uniform", length=200.0)
    radius = 5000.0
    step = 2 * math.asin(10.0 / (2 * radius))  # chord 10 m
    angle = step * np.arange(21)
    x = radius * (1 - np.cos(angle))
    z = radius * np.sin(angle)
    moment = bending_moment(x, z, model.bend_stiffness, math.pi / 2, math.pi / 2)
    assert moment[1:-1] == pytest.approx(-model.bending_stiffness / radius, rel=1e-5)
    assert moment[0] == 0.0 and moment[-1] == 0.0  # pinned flex joints
    theta, _ = turning_angles(x, z, 0 * x, 0 * x, math.pi / 2, math.pi / 2)
    assert theta[1:-1] == pytest.approx(-step, rel=1e-12)


def test_mass_matrix_is_lumped_plus_normal_added_mass() -> None:
    model = _model(n_elements=10, grading="uniform", length=100.0)
    blocks = node_mass_matrices(model.node_x, model.node_z, model.node_mass, model.added_mass)
    assert blocks[:, 0, 0] == pytest.approx(model.node_mass + model.added_mass, rel=1e-12)
    assert blocks[:, 1, 1] == pytest.approx(model.node_mass, rel=1e-12)  # axial: no added mass
    tilted = node_mass_matrices(
        model.arc_length, model.arc_length, model.node_mass, model.added_mass
    )
    assert np.linalg.eigvalsh(tilted[3]) == pytest.approx(
        [model.node_mass[3], model.node_mass[3] + model.added_mass[3]], rel=1e-12
    )


def test_drag_in_a_uniform_current() -> None:
    """Vertical riser, current U: node drag 1/2 rho Cd D l U^2 with the node's wetted length;
    nodes in air unloaded."""
    model = _model(n_elements=30, grading="uniform")
    z = model.node_z.copy()
    z[-1] += 2.0  # top node 2 m above the water: half of the top element dry
    from tensim.physics.riser import wetted

    model = wetted(model, z)
    n = z.size
    current, zero = np.full(n, 0.8), np.zeros(n)
    fx, fz = hydro_loads(
        model.node_x,
        z,
        zero,
        zero,
        current,
        zero,
        zero,
        zero,
        model.hydro_diameter,
        model.hydro_length,
        1.2,
        1.0,
        0.008,
        RHO,
    )
    expected = 0.5 * RHO * 1.2 * 0.5334 * model.hydro_length * 0.8**2
    assert fx == pytest.approx(expected, rel=1e-12)
    assert np.max(np.abs(fz)) < 1e-9 * fx.max()
    # the top node's shape function t over the wetted part t in [0, 50/52] of the 50 m element
    assert model.hydro_length[-1] == pytest.approx(0.5 * (50.0 / 52.0) ** 2 * 50.0, rel=1e-12)


def test_allocation_free_hydro_loads_match_the_vectorised_ones():
    """hydro_loads_into (scalar morison_point per node) against hydro_loads (morison_force)."""
    from tensim.physics.riser_hydro import hydro_loads, hydro_loads_into

    rng = np.random.default_rng(3)
    n = 12
    x = np.cumsum(rng.normal(0.0, 0.3, n + 1))
    z = np.linspace(-300.0, 0.0, n + 1)
    vx, vz = rng.normal(0, 0.5, n + 1), rng.normal(0, 0.2, n + 1)
    fluid = rng.normal(0, 1.0, (n + 1, 4))
    diameter = np.full(n + 1, 0.5334)
    wet = np.full(n + 1, 25.0)
    wet[-1] = 0.0
    ref_x, ref_z = hydro_loads(
        x,
        z,
        vx,
        vz,
        fluid[:, 0],
        fluid[:, 1],
        fluid[:, 2],
        fluid[:, 3],
        diameter,
        wet,
        1.2,
        1.0,
        0.008,
        1025.0,
    )
    fx, fz = np.zeros(n + 1), np.zeros(n + 1)
    hydro_loads_into(x, z, vx, vz, fluid, diameter, wet, 1.2, 1.0, 0.008, 1025.0, fx, fz)
    np.testing.assert_allclose(fx, ref_x, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(fz, ref_z, rtol=1e-12, atol=1e-9)
