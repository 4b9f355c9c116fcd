"""Convergence of the coupled regular-waves-1 run, and the imex default against the reference.

See ``docs/theory.md#coupled-integrator`` and
``docs/validation.md#stick-slip-and-convergence``. Runs: regular1 (hysteretic), 300 s with the
statistics over 200-300 s (steady: ``transient_drift`` below 1e-3 in every run, asserted).

- step: the imex default (``solver.dt: auto``, 25 ms) against half its step (12.5 ms);
- mesh: 200 against the shipped 100 graded elements (0.65 m against 1.3 m at the top, 10 m
  against 21 m in the middle; both at the automatic 25 ms: the bending is implicit, so the
  step does not follow the shortest element);
- scheme: the imex default against the reference ``symplectic_euler`` at its own automatic
  step (0.143 ms, set by the explicit bending dashpots of the 1.3 m elements), itself shown
  converged by halving that step.
Tolerance 0.5 % throughout. The reference at half its step (about 95 s) runs with the slow
tests (``make test-all``).
"""

from __future__ import annotations

import math

import pytest
from coupled_runs import CASES, SHORT, coupled_run

import tensim
from tensim.errors import CaseError

TOLERANCE = 0.005  # < 0.5 %
REFERENCE = "solver.integrator=symplectic_euler"

RUNS = {
    "imex": SHORT,
    "imex_half_dt": (*SHORT, "solver.dt=0.0125"),
    "imex_double_elements": (*SHORT, "riser.n_elements=200"),
    "reference": (*SHORT, REFERENCE),
    "reference_half_dt": (*SHORT, REFERENCE, f"solver.dt={0.1 / 1396!r}"),
}


def quantities(name: str) -> dict[str, float]:
    s = coupled_run("regular1", *RUNS[name]).summary
    return {
        "tension_min": float(s["tension_min"]),
        "tension_max": float(s["tension_max"]),
        "tension_range": float(s["tension_range"]),
        "stroke_range": float(s["stroke_range"]),
        "riser_top_angle_range": float(s["riser_top_angle_range"]),
        "riser_bending_moment_max": float(s["riser_bending_moment_max"]),
        "riser_stress_max": float(s["riser_stress_max"]),
        "flex_joint_angle_max": float(s["flex_joint_angle_max"]),
        "top_tension_range": float(s["riser_top_tension_max"] - s["riser_top_tension_min"]),
        "bottom_tension_range": float(
            s["riser_bottom_tension_max"] - s["riser_bottom_tension_min"]
        ),
    }


def change(name: str, reference: str, quantity: str) -> float:
    return quantities(name)[quantity] / quantities(reference)[quantity] - 1


def _check(name, reference, quantity, record_property):
    value = change(name, reference, quantity)
    record_property(f"{name}_vs_{reference}_{quantity}", value)
    print(
        f"{name} vs {reference}: {quantity} {quantities(reference)[quantity]:.6g} -> "
        f"{quantities(name)[quantity]:.6g} ({value:+.3%})"
    )
    assert abs(value) < TOLERANCE


# The reference at half its step takes about 95 s of the suite: with the slow tests.
SLOW_RUNS = ("reference_half_dt",)


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=pytest.mark.slow) if n in SLOW_RUNS else n for n in RUNS]
)
def test_window_is_steady(name):
    assert coupled_run("regular1", *RUNS[name]).summary["transient_drift"] < 1e-3


def test_automatic_steps():
    assert coupled_run("regular1", *RUNS["imex"]).summary["solver_dt"] == pytest.approx(0.025)
    step = coupled_run("regular1", *RUNS["reference"]).summary["solver_dt"]
    assert step == pytest.approx(0.1 / 698)  # 90 % of the bending dashpots' 0.159 ms, on grid
    # the riser's sub-steps of a stick-onset step, the fewest of at most 1 ms: 25 of 1 ms per
    # step of 25 ms, 13 of 0.96 ms per step of 12.5 ms
    assert coupled_run("regular1", *RUNS["imex"]).summary["solver_inner_dt"] == pytest.approx(1e-3)
    half = coupled_run("regular1", *RUNS["imex_half_dt"]).summary["solver_inner_dt"]
    assert half == pytest.approx(0.0125 / 13)
    assert math.isnan(coupled_run("regular1", *RUNS["reference"]).summary["solver_inner_dt"])


def test_reference_scheme_refuses_a_step_above_its_limit():
    """The reference's stability rule refuses 0.2 ms for the shipped mesh and names the
    limit: the explicit bending dashpots of the 1.3 m top elements (0.143 ms), below the
    axial limit (0.33 ms)."""
    case = tensim.load_case(
        CASES / "regular1.yaml", overrides=[*SHORT, REFERENCE, "solver.dt=0.0002"]
    )
    with pytest.raises(
        CaseError, match=r"solver\.dt: must be <= 0\.000143\d* s .*dashpots \(0\.000143 s\)"
    ):
        tensim.run(case)


ALL = (
    "tension_min",
    "tension_max",
    "tension_range",
    "stroke_range",
    "riser_top_angle_range",
    "riser_bending_moment_max",
    "riser_stress_max",
    "flex_joint_angle_max",
    "top_tension_range",
    "bottom_tension_range",
)


@pytest.mark.slow
@pytest.mark.parametrize("quantity", ALL)
def test_reference_is_converged_in_its_step(quantity, record_property):
    _check("reference_half_dt", "reference", quantity, record_property)


@pytest.mark.parametrize("quantity", ALL)
def test_imex_default_agrees_with_the_reference(quantity, record_property):
    _check("imex", "reference", quantity, record_property)


@pytest.mark.parametrize("quantity", ALL)
def test_halving_the_imex_step(quantity, record_property):
    _check("imex_half_dt", "imex", quantity, record_property)


@pytest.mark.parametrize("quantity", ALL)
def test_doubling_elements(quantity, record_property):
    _check("imex_double_elements", "imex", quantity, record_property)
