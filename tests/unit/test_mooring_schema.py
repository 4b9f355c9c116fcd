"""Bad mooring input is a CaseError naming the field and the value."""

from __future__ import annotations

import copy

import pytest

from tensim.case.load import case_dict, validate
from tensim.errors import CaseError
from tensim.model.mooring import build_mooring


@pytest.fixture(scope="module")
def base(cases_dir):
    return case_dict(cases_dir / "mooring" / "hysy981.yaml")


def _segment(data, index):
    return data["mooring"]["line_types"]["wire_polyester_wire"]["segments"][index]


def _with(base, change):
    data = copy.deepcopy(base)
    change(data)
    return data


def test_shipped_case_is_valid(base):
    case = validate(base, "hysy981.yaml")
    assert case.mooring is not None
    assert len(case.mooring.lines) == 8
    polyester = case.mooring.line_types["wire_polyester_wire"].segments[1]
    assert polyester.length == pytest.approx(1944.7)
    assert polyester.diameter == pytest.approx(0.175)  # "175 mm" converted to SI
    assert case.mooring.pretension == pytest.approx(1.5e6)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            lambda d: _segment(d, 1).update(length=-5.0),
            r"mooring\.line_types\.wire_polyester_wire\.segments\.1\.length: .*greater than 0.*-5",
        ),
        (
            lambda d: _segment(d, 0).update(axial_stiffness=0.0),
            r"segments\.0\.axial_stiffness: .*greater than 0.*got 0",
        ),
        (
            lambda d: _segment(d, 2).update(mbl="-3 MN"),
            r"segments\.2\.mbl: .*greater than 0.*-3 MN",
        ),
        (
            lambda d: _segment(d, 1).update(submerged_weight=58.0),
            r"segments\.1: .*exactly one of submerged_weight .* or material_density",
        ),
        (
            lambda d: _segment(d, 1).update(material_density=None),
            r"segments\.1: .*exactly one of .*got neither",
        ),
        (
            lambda d: (
                _segment(d, 1).pop("material_density"),
                _segment(d, 1).update(submerged_weight=300.0),
            ),
            r"segments\.1\.submerged_weight: must be below the weight in air .*got 300",
        ),
        (
            lambda d: _segment(d, 1).update(mass_per_length="23 kg"),
            r"segments\.1\.mass_per_length: .*mass_per_length.*23 kg",
        ),
        (
            lambda d: d["mooring"]["lines"][3].update(line_type="chain_poly"),
            r"mooring: .*lines\.3\.line_type: unknown line type \(got 'chain_poly'; "
            r"defined: wire_polyester_wire\)",
        ),
        (
            lambda d: d["mooring"].update(anchor_radius=1578.8),
            r"pretension or anchor_radius, not both .*1500000.*1578\.8",
        ),
        (lambda d: d["mooring"].pop("pretension"), r"have no anchor: give pretension"),
        (
            lambda d: d["mooring"].update(pretension="12 MN"),
            r"pretension: must be below the smallest MBL .*1e\+07 N \(got 1\.2e\+07 N\)",
        ),
        (
            lambda d: d["mooring"].update(fairlead_z=5.0),
            r"fairlead_z: must be below the surface, < 0 \(got 5\.0 m\)",
        ),
        (
            lambda d: d["mooring"]["lines"][0].update(azimuth=22.5),
            r"mooring\.lines\.0\.azimuth: unknown key",
        ),
        (
            lambda d: d["mooring"]["table"].update(span_points=3),
            r"mooring\.table\.span_points: .*greater than or equal to 8",
        ),
    ],
)
def test_bad_input_names_field_and_value(base, change, message):
    with pytest.raises(CaseError, match=message):
        validate(_with(base, change), "hysy981.yaml")


def test_unreachable_pretension_is_a_case_error(base):
    # a 2124.7 m line hanging 1485 m cannot have less than the weight of its hanging part
    case = validate(_with(base, lambda d: d["mooring"].update(pretension=0.1e6)), "x.yaml")
    env = case.environment
    with pytest.raises(CaseError, match=r"mooring\.pretension: pretension 100000 N is unreach"):
        build_mooring(case.mooring, env.water_depth, env.water_density, env.gravity, None)


def test_environment_dependent_checks_at_build(base):
    floating = _with(base, lambda d: _segment(d, 1).update(material_density=1000.0))
    case = validate(floating, "x.yaml")
    env = case.environment
    with pytest.raises(
        CaseError,
        match=r"segments\.1\.material_density: must exceed the water "
        r"density 1025\.0 kg/m3.*got 1000\.0",
    ):
        build_mooring(case.mooring, env.water_depth, env.water_density, env.gravity, None)
    deep = _with(base, lambda d: d["mooring"].update(fairlead_z=-1600.0))
    case = validate(deep, "x.yaml")
    with pytest.raises(
        CaseError,
        match=r"mooring\.lines\.0\.fairlead: z must lie between the "
        r"seabed \(-1500\.0 m\) .*got -1600\.0 m",
    ):
        build_mooring(case.mooring, env.water_depth, env.water_density, env.gravity, None)
