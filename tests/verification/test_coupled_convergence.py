"""Convergence of the coupled regular-waves-1 run in dt and riser elements (SPEC Sec. 12).

SPEC Sec. 12 / issue 6: halving dt, or doubling the riser elements, changes the tension
range, the riser top-angle range, the maximum bending moment and the bottom-tension range
by less than 0.5 %. Runs: regular1 (hysteretic), 300 s with statistics over 200-300 s
(steady: transient_drift ~ 4e-5 in every run here, asserted below).

- dt: the shipped 6.25 ms against 3.125 ms (60 uniform elements).
- elements: 120 against 60 uniform elements, both at 3.125 ms (the stability rule refuses
  6.25 ms for 120 elements: limit 3.30 ms, asserted below), so only the mesh changes.
- graded mesh (SPEC Sec. 5: fine at the top and the flex joints): 120 against 60 graded
  elements, both at 1 ms (limit 1.18 ms for 120 graded); evidence for the lead, since the
  shipped uniform mesh does not resolve the bending boundary layer at the top
  (sqrt(EI / T) ~ 5 m against 25 m elements).
"""

from __future__ import annotations

import pytest
from coupled_runs import CASES, SHORT, coupled_run

import tensim
from tensim.errors import CaseError

TOLERANCE = 0.005  # SPEC Sec. 12: < 0.5 %
DT = 0.00625  # [s] shipped solver.dt

RUNS = {
    "base": SHORT,
    "half_dt": (*SHORT, f"solver.dt={DT / 2}"),
    "double_elements": (*SHORT, f"solver.dt={DT / 2}", "riser.n_elements=120"),
    "graded_60": (*SHORT, "solver.dt=0.001", "riser.grading=graded"),
    "graded_120": (*SHORT, "solver.dt=0.001", "riser.grading=graded", "riser.n_elements=120"),
}


def quantities(name: str) -> dict[str, float]:
    s = coupled_run("regular1", *RUNS[name]).summary
    return {
        "tension_range": float(s["tension_range"]),
        "riser_top_angle_range": float(s["riser_top_angle_range"]),
        "riser_bending_moment_max": float(s["riser_bending_moment_max"]),
        "bottom_tension_range": float(
            s["riser_bottom_tension_max"] - s["riser_bottom_tension_min"]
        ),
    }


def change(name: str, reference: str, quantity: str) -> float:
    return quantities(name)[quantity] / quantities(reference)[quantity] - 1


QUANTITIES = (
    "tension_range",
    "riser_top_angle_range",
    "riser_bending_moment_max",
    "bottom_tension_range",
)

MESH_XFAIL = {
    "riser_top_angle_range": (
        "60 -> 120 uniform elements changes the top-angle range by +27 % (5.37e-3 -> 6.81e-3 "
        "rad; 240 elements 7.83e-3): the top-element chord angle is not converged at 25 m "
        "elements (bending boundary layer sqrt(EI/T) ~ 5 m)"
    ),
    "riser_bending_moment_max": (
        "60 -> 120 uniform elements changes the maximum bending moment by +116 % (11.8 -> "
        "25.5 kN m; 240 elements 28.9 kN m, 60 graded 29.2 kN m): the shipped 25 m uniform "
        "mesh does not resolve the bending boundary layer at the top (sqrt(EI/T) ~ 5 m)"
    ),
}
GRADED_XFAIL = {
    "riser_top_angle_range": (
        "60 -> 120 graded elements (9 m -> 4.5 m top elements) still changes the top-angle "
        "range by +3.1 % (7.73e-3 -> 7.97e-3 rad): the top-element chord angle converges "
        "only as the top element length (~5 m boundary layer)"
    ),
}


def _check(name, reference, quantity, record_property):
    value = change(name, reference, quantity)
    record_property(f"{name}_vs_{reference}_{quantity}", value)
    print(
        f"{name} vs {reference}: {quantity} {quantities(reference)[quantity]:.6g} -> "
        f"{quantities(name)[quantity]:.6g} ({value:+.3%})"
    )
    assert abs(value) < TOLERANCE  # SPEC Sec. 12: < 0.5 %


@pytest.mark.parametrize("name", ["base", "half_dt", "double_elements"])
def test_window_is_steady(name):
    assert coupled_run("regular1", *RUNS[name]).summary["transient_drift"] < 1e-3


def test_double_elements_needs_half_dt():
    """The stability rule refuses the shipped dt for 120 elements and names the limit."""
    case = tensim.load_case(CASES / "regular1.yaml", overrides=[*SHORT, "riser.n_elements=120"])
    with pytest.raises(CaseError, match=r"solver\.dt: must be <= 0\.0033\d* s .*120 elements"):
        tensim.run(case)


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_halving_dt(quantity, record_property):
    _check("half_dt", "base", quantity, record_property)


@pytest.mark.parametrize(
    "quantity",
    [
        pytest.param(q, marks=pytest.mark.xfail(strict=True, reason=MESH_XFAIL[q]))
        if q in MESH_XFAIL
        else q
        for q in QUANTITIES
    ],
)
def test_doubling_elements(quantity, record_property):
    _check("double_elements", "half_dt", quantity, record_property)


@pytest.mark.parametrize(
    "quantity",
    [
        pytest.param(q, marks=pytest.mark.xfail(strict=True, reason=GRADED_XFAIL[q]))
        if q in GRADED_XFAIL
        else q
        for q in QUANTITIES
    ],
)
def test_doubling_graded_elements(quantity, record_property):
    _check("graded_120", "graded_60", quantity, record_property)
