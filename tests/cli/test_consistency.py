"""Cases that validate section by section but do not fit together are refused at validate
time (exit 1, one line per problem naming the fields and values, no traceback, nothing run).

The rules are in docs/reliability.md#consistency-rules. References are computed here from
the shipped geometry: the riser top window (s0 + limit, s0 + 3 limit] about the static gap,
the HP gas law at +stroke_limit, the Stribeck slope, the hull's metacentric height.
"""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from typer.testing import CliRunner

from tensim.case.load import load_case
from tensim.cli import app
from tensim.errors import CaseError
from tensim.solver.checks import check_case

RUNNER = CliRunner()


def validate(cases_dir, case: str, *overrides: str):
    args = ["validate", str(cases_dir / case)]
    for item in overrides:
        args += ["--set", item]
    return RUNNER.invoke(app, args)


def refuse(cases_dir, case: str, *overrides: str) -> list[str]:
    """The error lines of a case that must be refused (exit 1, no traceback)."""
    result = validate(cases_dir, case, *overrides)
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert all(line.startswith("error: ") for line in lines), lines
    return lines


def problems_of(cases_dir, case: str, *overrides: str) -> str:
    loaded = load_case(cases_dir / case, list(overrides))
    with pytest.raises(CaseError) as info:
        check_case(loaded, loaded.source)
    return str(info.value)


# (id, case, overrides, regex every refusal must match, through the API)
REFUSED = [
    (
        "shallow-water-depth",
        "regular1.yaml",
        ["environment.water_depth=100"],
        r"environment\.water_depth: 100 m, but the mooring's anchors are laid out on the "
        r"seabed at mooring\.anchor_depth 1500 m(.|\n)*riser\.length: the riser does not span "
        r"environment\.water_depth(.|\n)*water_depth 100 m",
    ),
    (
        "missing-database",
        "regular1.yaml",
        ["platform.hydro_database=missing.nc"],
        r"platform\.hydro_database: file not found \(got 'missing\.nc'",
    ),
    (
        "riser-too-short",
        "regular1.yaml",
        ["riser.length=10", "fatigue=null"],
        r"riser\.length: the riser does not span(.|\n)*length 10 m(.|\n)*1497\.99 m below",
    ),
    (
        "riser-too-long",
        "regular1.yaml",
        ["riser.length=1502"],
        r"riser\.length(.|\n)*4\.31 m below the connection(.|\n)*\(4\.64, 19\.88\] m",
    ),
    (
        "hp-pressure-over-rating",
        "regular1.yaml",
        ["tensioner.hp_gas.pressure=200 MPa"],
        r"tensioner\.hp_gas\.pressure: the HP gas pressure reaches 258\.01 MPa at stroke "
        r"\+7\.62 m \(200\.00 MPa at mid-stroke\), above tensioner\.max_working_pressure "
        r"34\.47 MPa",
    ),
    (
        "rating-settable",
        "regular1.yaml",
        ["tensioner.max_working_pressure=14 MPa"],
        r"tensioner\.hp_gas\.pressure: the HP gas pressure reaches 14\.45 MPa",
    ),
    (
        "pressure-mode-over-rating",
        "tensioner_cyclic.yaml",
        [
            "tensioner.operating_point={mode: pressure}",
            "tensioner.nominal_tension=100 MN",
        ],
        r"tensioner\.nominal_tension: 100\.0000 MN on 1 cylinder\(s\) needs the HP gas "
        r"pressure at 488\.51 MPa at mid-stroke",
    ),
    (
        "nominal-tension-unused",
        "regular1.yaml",
        ["tensioner.operating_point={mode: initial_stroke, initial_stroke: 0.0}"],
        r"tensioner: nominal_tension is not used with operating_point\.mode 'initial_stroke'",
    ),
    (
        "friction-step-not-unique",
        "regular1.yaml",
        ["riser.top_mass=0"],
        r"riser\.top_mass: the tensioner friction step has no unique solution(.|\n)*"
        r"1\.031e\+06 N s/m",
    ),
    (
        "negative-gm",
        "platform_regular.yaml",
        ["platform.mass.centre_of_gravity=[0, 0, 5]"],
        r"platform\.mass\.centre_of_gravity: negative metacentric height in roll: "
        r"GM_T = -2\.0\d\d m",
    ),
    (
        "deep-water-database-in-shallow-calm-water",
        "platform_decay.yaml",
        ["environment.water_depth=300"],
        r"platform\.hydro_database: computed for infinite depth, but the database's longest "
        r"period \(40\.0 s(.|\n)*1249 m",
    ),
    (
        "deep-water-database-under-a-long-sea",
        "platform_regular.yaml",
        ["waves.period=25", "environment.water_depth=400"],
        r"platform\.hydro_database: computed for infinite depth, but the regular wave "
        r"\(25\.0 s, deep-water wavelength 975 m\)",
    ),
    (
        "mooring-cannot-reach",
        "mooring/hysy981.yaml",
        ["environment.water_depth=3000", "mooring.anchor_depth=null"],
        r"mooring\.line_types\.wire_polyester_wire: 2124\.7 m of line cannot reach the seabed "
        r"2985 m below",
    ),
]


@pytest.mark.parametrize(
    ("case", "overrides", "pattern"), [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED]
)
def test_inconsistent_case_is_refused_at_validate_time(cases_dir, case, overrides, pattern):
    lines = refuse(cases_dir, case, *overrides)
    if case.startswith("mooring/"):
        from tensim.solver.consistency import mooring_seabed_problems

        loaded = load_case(cases_dir / case, overrides)
        with pytest.raises(CaseError, match=pattern):
            raise CaseError(mooring_seabed_problems(loaded))
        return
    if "nominal_tension is not used" in pattern:  # a schema error: refused on loading
        with pytest.raises(CaseError, match=pattern):
            load_case(cases_dir / case, overrides)
        return
    with pytest.raises(CaseError, match=pattern):
        check_case(load_case(cases_dir / case, overrides), case)
    if case == "regular1.yaml" and "riser.length" in pattern:
        # the time-step rule of a riser that does not fit is not reported on top
        assert not any("solver.dt" in line for line in lines), lines


def test_shipped_geometry_window(cases_dir):
    """The riser length window is the stroke range: lengths inside it validate."""
    for length in (1490, 1500):
        assert validate(cases_dir, "regular1.yaml", f"riser.length={length}").exit_code == 0
    assert validate(cases_dir, "regular1.yaml", "riser.length=1480").exit_code == 1


def test_finite_depth_database_only_at_its_depth(cases_dir, tmp_path):
    from tensim.io.hydro_db import load_database, save_database

    db = load_database(cases_dir / "hydro" / "hysy981.nc")
    path = save_database(replace(db, water_depth=1000.0), tmp_path / "finite.nc")
    at = [f"platform.hydro_database={path}"]
    ok = validate(cases_dir, "platform_regular.yaml", *at, "environment.water_depth=1000")
    assert ok.exit_code == 0, ok.output
    with pytest.raises(CaseError, match=r"computed for a water depth of 1000 m, but "):
        check_case(load_case(cases_dir / "platform_regular.yaml", at), "platform_regular")


def test_metacentric_heights_of_the_shipped_hull(cases_dir):
    """GM_T = BM_T + KB - KG from the waterplane written out (independent of the database's
    hydrostatic matrix): four 15 x 15 m columns (3 m corner radius) at x = +-35 m,
    y = +-29.28 m; KB from the database's centre of buoyancy; CoG at the waterline."""
    from tensim.model.platform import load_platform_database
    from tensim.physics.hull_mass import MassProperties
    from tensim.solver.consistency import metacentric_heights

    case = load_case(cases_dir / "platform_regular.yaml")
    db = load_platform_database(case.platform, 1025.0, 9.80665, 1500.0)
    props = MassProperties.from_radii(47963467.0, [0.0, 0.0, 0.0], [32.0, 34.0, 36.0])
    gm_t, gm_l = metacentric_heights(db, props)
    r = 3.0
    corner = (1 - math.pi / 4) * r**2  # square corner minus quarter circle (a spandrel)
    corner_arm = 7.5 - (10 - 3 * math.pi) * r / (12 - 3 * math.pi)  # its centroid's arm
    area = 15.0 * 15.0 - 4 * corner  # one column's waterplane
    own = 15.0**4 / 12.0 - 4 * corner * corner_arm**2
    i_t = 4 * (own + area * 29.28**2)
    z_b = float(db.centre_of_buoyancy[2])
    assert gm_t == pytest.approx(i_t / db.volume + z_b, rel=0.02)  # corner-inertia estimate
    assert gm_t == pytest.approx(2.79, abs=0.01) and gm_l == pytest.approx(9.41, abs=0.01)
