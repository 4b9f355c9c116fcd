"""Case loading: unit strings, extends, overrides, strictness (docs/user-guide.md#case-files)."""

from __future__ import annotations

import pytest

import tensim
from tensim.case.load import apply_overrides, read_yaml
from tensim.case.units import to_si
from tensim.errors import CaseError


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("9380 L", "volume", 9.38),
        ("11.2 MPa", "pressure", 11.2e6),
        ("2 bar", "pressure", 2e5),
        ("560 mm", "length", 0.56),
        ("6.17 MN", "force", 6.17e6),
        ("45 deg", "angle", 0.7853981633974483),
        ("30 t", "mass", 30000.0),
        ("0.05", "velocity", 0.05),
    ],
)
def test_unit_strings_convert_to_si(text, kind, si):
    assert to_si(text, kind) == pytest.approx(si, rel=1e-12)


def test_wrong_kind_and_garbage_are_refused():
    with pytest.raises(ValueError, match="wrong kind: expected length"):
        to_si("3 s", "length")
    with pytest.raises(ValueError, match="not a number with a unit of pressure"):
        to_si("lots", "pressure")


def test_extends_merges_and_child_wins(tmp_path, cases_dir):
    base = tmp_path / "base.yaml"
    base.write_text((cases_dir / "tensioner_cyclic.yaml").read_text())
    child = tmp_path / "child.yaml"
    child.write_text("extends: base.yaml\nname: child\nstroke: {amplitude: 2.0}\n")
    case = tensim.load_case(child)
    assert case.name == "child"
    assert case.stroke.amplitude == 2.0 and case.stroke.period == 10.0
    assert case.tensioner.hp_gas.volume == pytest.approx(9.38)


def test_extends_list_and_cycle(tmp_path):
    (tmp_path / "a.yaml").write_text("extends: b.yaml\n")
    (tmp_path / "b.yaml").write_text("extends: a.yaml\n")
    with pytest.raises(CaseError, match="chain deeper"):
        tensim.load_case(tmp_path / "a.yaml")


def test_overrides_do_not_mutate_and_create_sections():
    data = {"name": "x", "tensioner": {"model": "hysteretic"}}
    out = apply_overrides(data, ["tensioner.model=linear", "stroke.amplitude=2 m"])
    assert data["tensioner"]["model"] == "hysteretic"
    assert out["tensioner"]["model"] == "linear"
    assert out["stroke"] == {"amplitude": "2 m"}


def test_cases_are_frozen(cases_dir):
    case = tensim.load_case(cases_dir / "tensioner_cyclic.yaml")
    with pytest.raises(Exception, match="frozen"):
        case.tensioner.n_cylinders = 4
    assert case.source.endswith("tensioner_cyclic.yaml")


def test_safe_yaml_refuses_object_tags(tmp_path):
    path = tmp_path / "evil.yaml"
    path.write_text("name: !!python/object/apply:os.system ['echo hi']\n")
    with pytest.raises(CaseError, match="unsafe or unknown YAML tag"):
        read_yaml(path)


def test_operating_point_key_only_in_its_mode(cases_dir):
    with pytest.raises(
        CaseError, match="initial_stroke is only allowed with mode 'initial_stroke'"
    ):
        tensim.load_case(
            cases_dir / "tensioner_cyclic.yaml",
            ["tensioner.operating_point.mode=pressure", "tensioner.nominal_tension=2 MN"],
        )
    with pytest.raises(CaseError, match="nominal_tension is required"):
        tensim.load_case(
            cases_dir / "tensioner_cyclic.yaml",
            [
                "tensioner.operating_point.mode=stroke",
                "tensioner.operating_point.initial_stroke=null",
            ],
        )


@pytest.mark.parametrize("name", ["tensioner_cyclic", "regular1", "irregular", "regular2"])
def test_resolved_case_stored_with_results_validates_again(cases_dir, name):
    """The resolved YAML written into every result (SI, every key) is itself a valid case."""
    import yaml

    from tensim.api import resolved_yaml
    from tensim.case.load import validate

    case = tensim.load_case(cases_dir / f"{name}.yaml")
    again = validate(yaml.safe_load(resolved_yaml(case)), "resolved")
    assert again.model_dump() == case.model_dump()


def test_fast_unit_table_agrees_with_pint():
    """The pint-free table of common units gives pint's SI values (to 1e-12)."""
    import math

    from tensim.case.units import COMMON_UNITS, registry

    spelled = {"m2": "m**2", "m3": "m**3", "kg/m3": "kg/m**3", "N/m": "N/m", "t": "tonne"}
    for unit, (factor, kind) in COMMON_UNITS.items():
        quantity = registry().Quantity(2.5, spelled.get(unit, unit))
        reference = (
            quantity.to("radian").magnitude
            if kind == "angle"
            else (quantity.to_base_units().magnitude)
        )
        assert math.isclose(2.5 * factor, reference, rel_tol=1e-12), unit
