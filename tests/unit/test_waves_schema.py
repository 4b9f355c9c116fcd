"""The ``waves`` case section: invalid input is a CaseError naming the field and value."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from tensim.case import waves_schema
from tensim.case.load import load_case, validate
from tensim.case.waves_schema import WavesSection
from tensim.errors import CaseError
from tensim.model.waves import steepness_problem, wave_problems
from tensim.physics import spectra


def check(waves: dict) -> WavesSection:
    case = validate({"name": "x", "waves": waves}, "x.yaml")
    assert case.waves is not None
    return case.waves


@pytest.mark.parametrize(
    ("waves", "message"),
    [
        (
            {"kind": "airy", "amplitude": -1.0, "period": 10},
            r"x\.yaml: waves\.amplitude: must be >= 0 m \(got -1\.0 m\)",
        ),
        ({"kind": "pm", "hs": -2.0, "tz": 8}, r"waves\.hs: must be >= 0 m \(got -2\.0 m\)"),
        (
            {"kind": "stokes2", "amplitude": 5, "period": 0},
            r"waves\.period: must be > 0 s \(got 0\.0 s\)",
        ),
        ({"kind": "pm", "hs": 5, "tz": -10}, r"waves\.tz: must be > 0 s \(got -10\.0 s\)"),
        (
            {"kind": "pm", "hs": 5, "tz": 10, "tp": 14},
            r"waves: give exactly one of tp, tz, t1 \(got tp = 14\.0 s, tz = 10\.0 s\)",
        ),
        ({"kind": "jonswap", "hs": 5}, r"give exactly one of tp, tz, t1 \(got none\)"),
        (
            {"kind": "jonswap", "hs": 5, "tp": 10, "gamma": 0.9},
            r"waves\.gamma: must be in \[1, 20\] \(got 0\.9\)",
        ),
        ({"kind": "pm", "hs": 5, "tp": 10, "gamma": 2}, r"gamma applies to kind 'jonswap' only"),
        ({"kind": "airy", "period": 10}, r"a regular wave \(kind 'airy'\) needs amplitude"),
        ({"kind": "stokes2"}, r"needs amplitude and period"),
        ({"kind": "pm", "tz": 10}, r"an irregular sea \(kind 'pm'\) needs hs \[m\]"),
        ({"kind": "airy", "amplitude": 1, "period": 10, "hs": 3}, r"hs apply to irregular seas"),
        ({"kind": "pm", "hs": 3, "tz": 8, "amplitude": 1}, r"amplitude apply to regular waves"),
        (
            {"kind": "pm", "hs": 3, "tz": 8, "f_min": 0.4, "f_max": 0.3},
            r"f_min must be < f_max \(got f_min = 0\.4 Hz, f_max = 0\.3 Hz\)",
        ),
        (
            {"kind": "pm", "hs": 3, "tz": 8, "f_max": 0.0},
            r"waves\.f_max: must be in \(0, 2\] Hz \(got 0\.0 Hz\)",
        ),
        ({"kind": "pm", "hs": 3, "tz": 8, "seed": -1}, r"waves\.seed: must be >= 0 \(got -1\)"),
        ({"kind": "pm", "hs": 3, "tz": 8, "hight": 1}, r"waves\.hight: unknown key"),
    ],
)
def test_invalid_waves_are_case_errors(waves: dict, message: str) -> None:
    with pytest.raises(CaseError, match=message):
        check(waves)


def test_valid_sections_with_units_and_the_off_switch() -> None:
    waves = check({"kind": "stokes2", "amplitude": "500 cm", "period": "10 s"})
    assert waves.amplitude == pytest.approx(5.0)
    sea = check({"kind": "jonswap", "hs": 5, "t1": 9.0, "tz": None, "f_max": "0.6 Hz"})
    assert sea.t1 == 9.0 and sea.gamma is None and sea.f_max == pytest.approx(0.6)
    assert check({"kind": "none", "amplitude": 5, "hs": 3}).kind == "none"


def test_too_steep_regular_wave() -> None:
    # the section validates; the breaking check needs the dispersion relation (model layer)
    waves = check({"kind": "stokes2", "amplitude": 5, "period": 4})
    problem = wave_problems(waves, 1500.0, 9.80665)
    assert problem is not None
    assert re.match(
        r"regular wave too steep: H/L = 0\.40\d+ .* exceeds the breaking limit H/L <= 0\.142",
        problem,
    )


def test_gamma_range_is_the_spectrum_model_range() -> None:
    assert (waves_schema.GAMMA_MIN, waves_schema.GAMMA_MAX) == (
        spectra.GAMMA_MIN,
        spectra.GAMMA_MAX,
    )


def test_finite_depth_breaking_limit() -> None:
    # T = 10 s in 10 m: L = 92.36 m, kh = 0.68, Miche's limit 0.142 tanh(kh) = 0.0840, so
    # H = 8 m (H/L = 0.087; 0.051 in deep water) is fine in deep water but breaks here.
    waves = WavesSection(kind="airy", amplitude=4.0, period=10.0)
    assert steepness_problem(waves, math.inf, 9.80665) is None
    problem = steepness_problem(waves, 10.0, 9.80665)
    assert problem is not None
    assert (
        "depth 10 m" in problem
        and "H/L = 0.0866" in problem
        and "0.142 tanh(kh) = 0.0840" in problem
    )


def test_load_case_reports_file_and_field(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("name: bad\nwaves: {kind: pm, hs: 5, tz: 10, t1: 9}\n")
    with pytest.raises(CaseError, match=r"bad\.yaml: waves: give exactly one of tp, tz, t1"):
        load_case(path)
