"""Case sections of the emergency disconnect: strict validation with clear messages."""

from __future__ import annotations

import pytest
from coupled_runs import CASES

import tensim
from tensim.errors import CaseError

LMRP = "disconnect={time: 100, lmrp: {mass: 150 t, volume: 19}}"


def _load(*overrides: str) -> tensim.Case:
    return tensim.load_case(CASES / "regular2.yaml", overrides=list(overrides))


def test_sections_load_in_si() -> None:
    case = _load(
        "disconnect={time: 100, ramp: 50 ms, lmrp: {mass: 150 t, volume: 19}}",
        "tensioner.anti_recoil={open_area: 0.05, min_area: 0.005, lag: 200 ms}",
        "mud={model: column, darcy_factor: 0.02}",
    )
    assert case.disconnect is not None and case.disconnect.lmrp.mass == 150e3
    assert case.disconnect.ramp == pytest.approx(0.05)
    assert case.tensioner is not None and case.tensioner.anti_recoil is not None
    assert case.tensioner.anti_recoil.lag == pytest.approx(0.2)
    assert case.mud is not None and case.mud.darcy_factor == 0.02
    assert _load().disconnect is None


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (("disconnect={lmrp: {mass: 1.0e5, volume: 1}}",), "exactly one of time"),
        (("disconnect={time: 10, phase_deg: 30, lmrp: {mass: 1.0e5, volume: 1}}",), "exactly one"),
        (("disconnect={phase_deg: 30, lmrp: {mass: 1.0e5, volume: 1}}",), "settle_time"),
        (("disconnect={time: 100, lmrp: {mass: 1.0e5}}",), "volume or submerged_weight"),
        (("disconnect={time: 5000, lmrp: {mass: 1.0e5, volume: 1}}",), "solver.duration"),
        ((LMRP, "tensioner.anti_recoil={open_area: 0.01, min_area: 0.05}"), "min_area"),
        (
            (LMRP, "tensioner.anti_recoil={open_area: 0.05, min_area: 0.01, trigger: stroke_rate}"),
            "threshold",
        ),
        (("tensioner.anti_recoil={open_area: 0.05, min_area: 0.01}",), "only used with"),
        (("mud={model: column}",), "only used with"),
        ((LMRP, "mud={density: 1500}"), "internal_fluid_density"),
        ((LMRP, "mud={darcy_factor: 0.02, plastic_viscosity: 0.03}"), "not both"),
        ((LMRP, "mud={model: frozen}"), "model"),
        (("disconnect={time: 100, lmrp: {mass: 1.0e5, volume: 1}, colour: red}",), "colour"),
    ],
)
def test_bad_input_names_the_field(overrides: tuple[str, ...], message: str) -> None:
    with pytest.raises(CaseError, match=message):
        _load(*overrides)
