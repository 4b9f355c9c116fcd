"""The ``fatigue`` and ``extremes`` case sections: defaults, units, one-line errors."""

from __future__ import annotations

import numpy as np
import pytest

from tensim.case.load import load_case
from tensim.errors import CaseError
from tensim.solver.coupled_model import probe_nodes
from tensim.solver.postprocess import fatigue_parameters, sn_curve

TOP = "fatigue.locations=[{name: riser_top, elevation: 1490}]"


def test_defaults_and_parameters(cases_dir):
    case = load_case(cases_dir / "regular1.yaml", [TOP, "extremes.duration=1 h"])
    assert case.fatigue is not None
    assert case.fatigue.sn_curve == "D" and case.fatigue.environment == "seawater_cp"
    assert case.extremes.duration == 3600.0 and case.extremes.method == "weibull3"
    params = fatigue_parameters(case)
    assert params is not None
    assert params.wall_thickness == pytest.approx(0.0127, rel=1e-12)
    assert params.thickness_factor == 1.0  # 12.7 mm < 25 mm
    assert (params.n_points, params.scf, params.design_factor) == (8, 1.0, 1.0)
    assert params.curve.log_a1 == 11.764
    elevations = [loc.elevation for loc in case.fatigue.locations]
    node, weight = probe_nodes(np.array([0.0, 1000.0, 1500.0]), np.array(elevations))
    assert node.tolist() == [1] and weight.tolist() == pytest.approx([0.98])


def test_user_curve(cases_dir):
    case = load_case(
        cases_dir / "regular1.yaml",
        [TOP, "fatigue.sn_curve={m: 3, log_a: 12.0, m2: 5, log_a2: 15.0, switch_cycles: 1e7}"],
    )
    assert case.fatigue is not None
    curve = sn_curve(case.fatigue)
    assert (curve.m1, curve.log_a1, curve.m2, curve.log_a2, curve.switch_cycles) == (
        3.0,
        12.0,
        5.0,
        15.0,
        1e7,
    )


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (
            ["fatigue.locations=[{name: top, elevation: 1600}]"],
            r"fatigue.locations.0.elevation: must be within the riser, 0 to 1500 m above the "
            r"wellhead \(got 1600 m\)",
        ),
        (
            [TOP, "fatigue.n_points=4"],
            r"fatigue.n_points: Input should be greater than or equal to 8 \(got 4\)",
        ),
        ([TOP, "fatigue.sn_curve=Z"], r"fatigue.sn_curve.*Input should be 'B1'.*\(got 'Z'\)"),
        (
            [TOP, "fatigue.environment=sea"],
            r"fatigue.environment: Input should be 'air', 'seawater_cp' or 'free_corrosion' "
            r"\(got 'sea'\)",
        ),
        (
            [TOP, "fatigue.scf=0.5"],
            r"fatigue.scf: Input should be greater than or equal to 1 \(got 0.5\)",
        ),
        (
            [TOP, "fatigue.design_factor=0"],
            r"fatigue.design_factor: .*greater than or equal to 1 \(got 0\)",
        ),
        (["fatigue.locations=[]"], r"fatigue.locations: List should have at least 1 item"),
        (
            ["fatigue.locations=[{name: a, elevation: 1}, {name: a, elevation: 2}]"],
            r"fatigue: locations: names must be unique \(got a twice\)",
        ),
        (
            ["fatigue.locations=[{name: 1a, elevation: 1}]"],
            r"fatigue.locations.0.name: String should match pattern",
        ),
        (
            [TOP, "fatigue.sn_curve={m: 3, log_a: 12, m2: 5}"],
            r"a second slope needs both m2 and log_a2 \(got m2=5.0, log_a2=None\)",
        ),
        ([TOP, "fatigue.colour=red"], r"fatigue.colour: unknown key"),
        (
            ["extremes.method=gumbel"],
            r"extremes.method: Input should be 'weibull3', 'weibull2', 'rayleigh' or 'gpd' "
            r"\(got 'gumbel'\)",
        ),
        (["extremes.duration=-1"], r"extremes.duration: Input should be greater than 0 \(got -1"),
    ],
)
def test_bad_fatigue_input_one_line(cases_dir, overrides, message):
    with pytest.raises(CaseError, match=message) as error:
        load_case(cases_dir / "regular1.yaml", overrides)
    assert len(error.value.problems) == 1


def test_fatigue_needs_a_riser(cases_dir):
    with pytest.raises(CaseError, match="fatigue: needs a 'riser' section"):
        load_case(cases_dir / "tensioner_cyclic.yaml", [TOP])


@pytest.mark.parametrize(
    ("case_file", "overrides", "expected"),
    [
        ("regular1.yaml", [], "sample_max"),  # regular waves: deterministic
        ("irregular.yaml", [], "weibull3"),  # PM sea: peaks fitted (the case default)
        ("irregular.yaml", ["extremes.method=rayleigh"], "rayleigh"),
    ],
)
def test_extremes_fitted_in_random_seas_only(cases_dir, case_file, overrides, expected):
    """A regular-wave record's extremes are its own (no distribution extrapolated from
    periodic peaks); an irregular sea's are fitted by the case's method. The record is a
    narrow-band random signal, the same for both, so only the method differs."""
    from tensim.result import Result
    from tensim.solver.postprocess import postprocess

    case = load_case(cases_dir / case_file, overrides)
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 4000.0, 0.1)
    f = rng.uniform(0.09, 0.11, 60)
    x = sum(
        np.cos(2 * np.pi * fi * t + p) for fi, p in zip(f, rng.uniform(0, 6.3, 60), strict=True)
    )
    tension = 6.0e6 + 1.0e4 * x
    result = Result(name="r", time=t[::10], series={"time": t, "tension": tension})
    s = postprocess(result, case).summary
    assert s["extreme_method"] == expected
    if expected == "sample_max":
        assert s["tension_mpm"] == tension.max() and s["tension_mpm_min"] == tension.min()
    else:  # a 3-hour MPM from a 4000 s record lies beyond the record's maximum
        assert s["tension_mpm"] > tension.max()
