"""Invariants of the tensioner force law (docs/theory.md#tensioner)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tensim.physics.tensioner import Tensioner, cylinder_areas

AP, AR = cylinder_areas(0.56, 0.23)
TABLE_1 = Tensioner(
    piston_area=AP,
    rod_annulus_area=AR,
    hp_volume=9.38,
    hp_pressure=11.2e6,
    lp_volume=2.25,
    lp_pressure=0.1e6,
    gas_exponent=1.4,
    pressure_drop=2e5,
    coulomb_ratio=0.5,
    stribeck_velocity=0.05,
    viscous_coefficient=65818.0,
    viscous_exponent=1.0,
    stroke_limit=7.62,
    end_stop_stiffness=5e7,
    end_stop_damping=1e6,
    end_stop_travel=0.5,
)
STROKES = np.linspace(-7.0, 7.0, 57)
RATES = np.linspace(-3.0, 3.0, 61)


def test_areas_and_mid_stroke_values():
    assert AR == pytest.approx(0.2047533, rel=3e-7)  # 7 digits, docs/theory.md#gas-law-and-areas
    assert AP == pytest.approx(0.2463009, rel=3e-7)
    assert TABLE_1.gas_force(0.0) == pytest.approx(2.268607e6, rel=1e-6)
    assert TABLE_1.gas_stiffness(0.0) == pytest.approx(73.856e3, rel=1e-5)
    assert TABLE_1.static_friction == pytest.approx(40950.7, rel=3e-6)
    assert TABLE_1.coulomb_friction == pytest.approx(20475.3, rel=3e-6)


def test_stiffness_is_the_derivative_of_the_gas_force():
    h = 1e-4
    numeric = (TABLE_1.gas_force(STROKES + h) - TABLE_1.gas_force(STROKES - h)) / (2 * h)
    np.testing.assert_allclose(TABLE_1.gas_stiffness(STROKES), numeric, rtol=1e-7)


def test_hysteretic_above_nonlinear_on_down_stroke_below_on_up_stroke():
    s, v = np.meshgrid(STROKES, RATES[RATES != 0])
    hysteretic = TABLE_1.cylinder_force(s, v)
    nonlinear = replace(TABLE_1, model="nonlinear").cylinder_force(s, v)
    assert np.all(hysteretic[v > 0] > nonlinear[v > 0])
    assert np.all(hysteretic[v < 0] < nonlinear[v < 0])


def test_stribeck_decreases_from_static_to_coulomb():
    v = np.linspace(1e-9, 1.0, 2001)
    stribeck, _, _ = TABLE_1.friction_parts(v)
    assert stribeck[0] == pytest.approx(TABLE_1.static_friction, rel=1e-6)
    assert stribeck[-1] == pytest.approx(TABLE_1.coulomb_friction, rel=1e-6)
    assert np.all(np.diff(stribeck) < 0)
    neg, _, _ = TABLE_1.friction_parts(-v)
    np.testing.assert_array_equal(neg, -stribeck)


def test_cylinders_scale_exactly_and_failed_cylinders_carry_nothing():
    s, v = STROKES, np.full_like(STROKES, 0.3)
    one = TABLE_1.tension(s, v)
    three = replace(TABLE_1, n_cylinders=3).tension(s, v)
    np.testing.assert_array_equal(three, 3 * one)
    failed = replace(TABLE_1, n_cylinders=3, n_failed=1).tension(s, v)
    np.testing.assert_array_equal(failed, 2 * one)


@pytest.mark.parametrize("part", ["stribeck", "viscous", "pressure"])
def test_switching_a_friction_part_off_removes_exactly_that_part(part):
    s, v = np.meshgrid(STROKES, RATES)
    names = ("stribeck", "viscous", "pressure")
    parts = dict(zip(names, TABLE_1.friction_parts(v), strict=True))
    without = replace(TABLE_1, **{part: False})
    np.testing.assert_allclose(
        TABLE_1.cylinder_force(s, v) - without.cylinder_force(s, v), parts[part], atol=1e-6
    )


def test_linear_model_is_the_tangent_at_the_operating_point():
    linear = replace(TABLE_1, model="linear", operating_stroke=-2.0)
    s0 = -2.0
    assert linear.cylinder_force(s0, 0.4) == pytest.approx(TABLE_1.gas_force(s0), rel=1e-12)
    slope = (linear.cylinder_force(1.0, 0.0) - linear.cylinder_force(-1.0, 0.0)) / 2.0
    assert slope == pytest.approx(TABLE_1.gas_stiffness(s0), rel=1e-12)


def test_end_stop_acts_only_beyond_the_limit_and_only_pushes():
    s = np.array([0.0, 7.0, 7.62, 7.72, -7.72, 7.72])
    v = np.array([0.0, 1.0, 1.0, 0.0, 0.0, -10.0])
    force = TABLE_1.end_stop_force(s, v)
    assert force[:3].tolist() == [0.0, 0.0, 0.0]
    assert force[3] == pytest.approx(5e7 * 0.1)
    assert force[4] == pytest.approx(-5e7 * 0.1)
    assert force[5] == 0.0  # separating faster than the spring pushes: no pull


def test_raw_functions_compile_with_numba():
    numba = pytest.importorskip("numba")
    from tensim.physics import tensioner as module

    compiled = numba.njit(module.hydraulic_force_raw)
    args = (AR, AP, 9.38, 11.2e6, 2.25, 0.1e6, 1.4)
    assert compiled(-2.5, *args) == pytest.approx(float(TABLE_1.gas_force(-2.5)), rel=1e-14)
