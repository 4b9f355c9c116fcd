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
