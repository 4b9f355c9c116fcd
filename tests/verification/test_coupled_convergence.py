"""Convergence of the coupled regular-waves-1 run, and the imex default against the reference.

See ``docs/theory.md#coupled-integrator`` and
``docs/validation.md#stick-slip-and-convergence``. Runs: regular1 (hysteretic), 300 s with the
statistics over 200-300 s (steady: ``transient_drift`` below 1e-3 in every run, asserted).

- step: the imex default (``solver.dt: auto``, 20 ms) against half its step (10 ms);
- mesh: 120 against 60 graded elements (4.5 m against 9 m at the top; both at the automatic
  20 ms: the bending is implicit, so the step does not follow the shortest element);
- scheme: the imex default against the reference ``symplectic_euler`` at its own automatic
  step (2.33 ms), itself shown converged by halving that step.
Tolerance 0.5 % throughout.
"""

from __future__ import annotations

import pytest
from coupled_runs import CASES, SHORT, coupled_run

import tensim
from tensim.errors import CaseError

TOLERANCE = 0.005  # < 0.5 %
REFERENCE = "solver.integrator=symplectic_euler"

RUNS = {
    "imex": SHORT,
    "imex_half_dt": (*SHORT, "solver.dt=0.01"),
    "imex_double_elements": (*SHORT, "riser.n_elements=120"),
    "reference": (*SHORT, REFERENCE),
    "reference_half_dt": (*SHORT, REFERENCE, "solver.dt=0.0011627906976744186"),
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


MESH_XFAIL = {
    "riser_bending_moment_max": (
        "the largest bending moment sits 8-9 m below the pinned upper flex joint, where the "
        "curvature varies on the bending boundary layer sqrt(EI/T) = 4.9 m; the 9 m nodes "
        "miss its peak: +5.5 % from 60 to 120 elements (28508 -> 30082 N m; 240: 30492, 480: "
        "30982, 960: 31016). A refined top zone converges it at the 20 ms step (bending "
        "implicit), but then the top-angle range shows the error of the 36 m middle elements "
        "that the 9 m top element cancels at 60 and 120; converging both takes some 250-300 "
        "elements, below 1000x real time (docs/validation.md#stick-slip-and-convergence)"
    ),
}


@pytest.mark.parametrize("name", list(RUNS))
def test_window_is_steady(name):
    assert coupled_run("regular1", *RUNS[name]).summary["transient_drift"] < 1e-3


def test_automatic_steps():
    assert coupled_run("regular1", *RUNS["imex"]).summary["solver_dt"] == pytest.approx(0.02)
    step = coupled_run("regular1", *RUNS["reference"]).summary["solver_dt"]
    assert step == pytest.approx(0.1 / 43)  # 90 % of the axial limit 2.64 ms, on the 0.1 s grid


def test_reference_scheme_refuses_a_step_above_its_limit():
    """The reference's stability rule refuses 2 ms for 120 elements and names the limit."""
    case = tensim.load_case(
        CASES / "regular1.yaml",
        overrides=[*SHORT, REFERENCE, "solver.dt=0.002", "riser.n_elements=120"],
    )
    with pytest.raises(CaseError, match=r"solver\.dt: must be <= 0\.0011\d* s .*120 elements"):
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


@pytest.mark.parametrize("quantity", ALL)
def test_reference_is_converged_in_its_step(quantity, record_property):
    _check("reference_half_dt", "reference", quantity, record_property)


@pytest.mark.parametrize("quantity", ALL)
def test_imex_default_agrees_with_the_reference(quantity, record_property):
    _check("imex", "reference", quantity, record_property)


@pytest.mark.parametrize("quantity", ALL)
def test_halving_the_imex_step(quantity, record_property):
    _check("imex_half_dt", "imex", quantity, record_property)


@pytest.mark.parametrize(
    "quantity",
    [
        pytest.param(q, marks=pytest.mark.xfail(strict=True, reason=MESH_XFAIL[q]))
        if q in MESH_XFAIL
        else q
        for q in ALL
    ],
)
def test_doubling_elements(quantity, record_property):
    _check("imex_double_elements", "imex", quantity, record_property)
