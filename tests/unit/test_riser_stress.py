"""Wall stresses against textbook closed forms (Timoshenko, thick-walled cylinders)."""

import math

import pytest

from tensim.physics.riser_stress import (
    fibre_stress,
    lame_stresses,
    second_moment,
    steel_area,
    von_mises,
    wall_tension_from_effective,
)

D_O, D_I = 0.5334, 0.508


def test_section_of_table_4():
    # the steel area of the paper's Table 4 section
    assert steel_area(D_O, D_I) == pytest.approx(0.020775, rel=2e-5)
    assert second_moment(D_O, D_I) == pytest.approx(math.pi / 64 * (D_O**4 - D_I**4))


def test_lame_boundary_values():
    # radial stress equals minus the pressure on each face; hoop at the bore under
    # internal pressure only is p (b^2 + a^2) / (b^2 - a^2)
    p_i, p_e = 20e6, 15e6
    _, radial_in = lame_stresses(p_i, p_e, D_I, D_O, D_I / 2)
    _, radial_out = lame_stresses(p_i, p_e, D_I, D_O, D_O / 2)
    assert radial_in == pytest.approx(-p_i, rel=1e-12)
    assert radial_out == pytest.approx(-p_e, rel=1e-12)
    hoop, _ = lame_stresses(p_i, 0.0, D_I, D_O, D_I / 2)
    a2, b2 = (D_I / 2) ** 2, (D_O / 2) ** 2
    assert hoop == pytest.approx(p_i * (b2 + a2) / (b2 - a2), rel=1e-12)


def test_equal_pressures_are_hydrostatic():
    hoop, radial = lame_stresses(10e6, 10e6, D_I, D_O, 0.26)
    assert hoop == pytest.approx(-10e6) and radial == pytest.approx(-10e6)
    assert von_mises(-10e6, hoop, radial) == pytest.approx(0.0, abs=1e-3)


def test_fibre_stress_signed_and_wall_tension():
    area, inertia = steel_area(D_O, D_I), second_moment(D_O, D_I)
    up = fibre_stress(1e6, 2e5, 0.0, area, inertia, D_O)
    down = fibre_stress(1e6, 2e5, math.pi, area, inertia, D_O)
    assert up - down == pytest.approx(2 * 2e5 * D_O / 2 / inertia, rel=1e-12)
    # wall = effective + p_i A_i - p_e A_e; seawater inside and out at one depth: the
    # difference is the pressure on the steel area
    p = 1025 * 9.80665 * 750.0
    wall = wall_tension_from_effective(2e6, p, p, D_I, D_O)
    assert wall == pytest.approx(2e6 - p * area, rel=1e-12)


def _hand_von_mises(tension, moment, z, rho_in, rho_w, g=9.80665):
    """Largest von Mises stress written out: thick wall (Lame) + axial + bending, checked
    at the four points where it can peak (outer and inner fibre, theta = 0 and 180 deg).

    Von Mises in the invariant form sqrt(s1^2 + s2^2 + s3^2 - s1 s2 - s2 s3 - s3 s1)."""
    depth = -z
    p_i, p_e = rho_in * g * depth, rho_w * g * depth
    a, b = D_I / 2, D_O / 2
    a_steel = math.pi * (b**2 - a**2)
    inertia = math.pi / 4 * (b**4 - a**4)
    wall = tension + p_i * math.pi * a**2 - p_e * math.pi * b**2  # Sparks
    candidates = []
    for r in (a, b):
        lame_c = (p_i * a**2 - p_e * b**2) / (b**2 - a**2)
        lame_d = (p_i - p_e) * a**2 * b**2 / (b**2 - a**2)
        hoop, radial = lame_c + lame_d / r**2, lame_c - lame_d / r**2
        for sign in (1.0, -1.0):
            axial = wall / a_steel + sign * moment * r / inertia
            s1, s2, s3 = axial, hoop, radial
            candidates.append(math.sqrt(s1**2 + s2**2 + s3**2 - s1 * s2 - s2 * s3 - s3 * s1))
    return max(candidates)


@pytest.mark.parametrize(
    ("tension", "moment", "z", "rho_in"),
    [
        (6.0e6, -1.5e5, -20.0, 1025.0),  # near the top: tension and bending dominate
        (1.2e6, 2.0e5, -1450.0, 1500.0),  # near the wellhead, 1.5 sg mud: hoop matters
    ],
    ids=["top-node", "wellhead-node-mud"],
)
def test_section_stress_against_hand_calculation(tension, moment, z, rho_in):
    from numba import njit

    from tensim.physics.riser_stress import ALLOWABLE_FRACTION, riser_section_stress

    hand = _hand_von_mises(tension, moment, z, rho_in, 1025.0)
    args = (tension, moment, z, rho_in, 1025.0, 9.80665, D_O, D_I, 16, 552e6)
    stress, utilisation = riser_section_stress(*args, ALLOWABLE_FRACTION["drilling"])
    assert stress == pytest.approx(hand, rel=1e-3)  # brief: within 0.1 %
    assert utilisation == pytest.approx(hand / (0.4 * 552e6), rel=1e-3)
    compiled = njit(lambda *a: riser_section_stress(*a))
    assert compiled(*args, 0.67) == pytest.approx((stress, stress / (0.67 * 552e6)), rel=1e-12)


def test_section_stress_in_air_is_axial_plus_bending():
    # above the surface no pressure: the peak is N/A + M (D_o/2)/I at the outer fibre
    from tensim.physics.riser_stress import riser_section_stress

    area, inertia = steel_area(D_O, D_I), second_moment(D_O, D_I)
    stress, _ = riser_section_stress(5e6, 3e5, 5.0, 1025.0, 1025.0, 9.8, D_O, D_I, 8, 5e8, 0.4)
    assert stress == pytest.approx(5e6 / area + 3e5 * D_O / 2 / inertia, rel=1e-12)


@pytest.mark.parametrize(
    ("axial", "bending", "p_in", "p_out"),
    [(95e6, 40e6, 0.0, 0.0), (60e6, -80e6, 22e6, 15e6), (-30e6, 10e6, 5e6, 14e6)],
)
def test_closed_form_maximum_matches_a_dense_search(axial, bending, p_in, p_out):
    """The closed-form maximum around the circumference against a search over 3600 angles
    of the von Mises stress written out (to the grid's resolution: cos(dtheta/2) ~ 4e-7)."""
    from tensim.physics.riser_stress import fibre_von_mises_squared

    for radius in (D_I / 2, D_O / 2):
        hoop, radial = lame_stresses(p_in, p_out, D_I, D_O, radius)
        theta = [2 * math.pi * k / 3600 for k in range(3600)]
        dense = max(von_mises(axial + bending * math.cos(t), hoop, radial) for t in theta)
        closed = math.sqrt(fibre_von_mises_squared(axial, bending, hoop, radial))
        assert closed == pytest.approx(dense, rel=1e-9)
