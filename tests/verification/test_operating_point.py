"""Operating-point modes (docs/theory.md#operating-point): 3 cylinders at 6.17 MN."""

from __future__ import annotations

import pytest

import tensim
from tensim.errors import CaseError
from tensim.solver.operating_point import tensioner_from_section

THREE_AT_NOMINAL = [
    "tensioner.n_cylinders=3",
    "tensioner.nominal_tension=6.17 MN",
    "tensioner.operating_point.initial_stroke=null",
]


def _tensioner(cases_dir, mode, extra=()):
    case = tensim.load_case(
        cases_dir / "tensioner_cyclic.yaml",
        [*THREE_AT_NOMINAL, f"tensioner.operating_point.mode={mode}", *extra],
    )
    return tensioner_from_section(case.tensioner, case.source)


def test_mode_stroke_solves_static_stroke(cases_dir):
    tensioner = _tensioner(cases_dir, "stroke")
    assert tensioner.operating_stroke == pytest.approx(-2.981, rel=1e-3)
    assert 3 * tensioner.gas_force(tensioner.operating_stroke) == pytest.approx(6.17e6, rel=1e-12)
    assert tensioner.hp_pressure == 11.2e6


def test_mode_pressure_scales_hp_pressure(cases_dir):
    tensioner = _tensioner(cases_dir, "pressure")
    assert tensioner.operating_stroke == 0.0
    assert tensioner.hp_pressure == pytest.approx(10.165e6, rel=1e-3)
    assert 3 * tensioner.gas_force(0.0) == pytest.approx(6.17e6, rel=1e-12)


def test_failed_cylinder_keeps_intact_operating_point(cases_dir):
    intact = _tensioner(cases_dir, "stroke")
    failed = _tensioner(cases_dir, "stroke", ["tensioner.n_failed=1"])
    assert failed.operating_stroke == intact.operating_stroke
    s0 = intact.operating_stroke
    assert failed.tension(s0, 0.0) == pytest.approx(2 / 3 * intact.tension(s0, 0.0), rel=1e-12)


def test_unreachable_nominal_tension_is_a_case_error(cases_dir):
    with pytest.raises(
        CaseError,
        match=r"tensioner_cyclic.yaml: tensioner.nominal_tension: unreachable .*\(got 9.0000 MN\)",
    ):
        _tensioner(cases_dir, "stroke", ["tensioner.nominal_tension=9 MN"])
