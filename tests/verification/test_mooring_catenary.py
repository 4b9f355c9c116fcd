"""Mooring lines against an independent elastic catenary and the check values of
docs/validation.md#mooring.

The reference is written here, not taken from MoorPy: a multi-segment extensible catenary
(Irvine, *Cable Structures*, 1981, Eqs. 2.34-2.35 per segment) on a flat frictionless
seabed, integrated from the fairlead down; a segment whose vertical force would become
negative lies on the seabed from that point on (tension ``H`` there, stretch ``H / EA``).
``(H, V)`` at the fairlead are found by Newton iteration on span and height (scipy fsolve,
residual ~1e-10 m).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

from tensim.physics.mooring_line import (
    LineSegment,
    LineType,
    anchor_uplift,
    solve_line,
    span_for_tension,
)

RHO = 1025.0
G = 9.80665
HEIGHT = 1485.0  # fairlead 15 m below the surface in 1500 m of water


def _segment(name: str, length: float, mass: float, density: float, ea: float) -> LineSegment:
    weight = mass * G * (1.0 - RHO / density)
    return LineSegment(name, length, mass, weight, ea, 1.0e7, 0.14, 0.14)


WIRE_POLYESTER_WIRE = LineType(
    "wpw",
    (
        _segment("lower_wire", 90.0, 97.0, 7850.0, 1.74e9),
        _segment("polyester", 1944.7, 23.0, 1380.0, 3.0e8),
        _segment("upper_wire", 90.0, 97.0, 7850.0, 1.74e9),
    ),
)


def catenary_end(line: LineType, horizontal: float, vertical: float) -> tuple[float, float]:
    """Span and height [m] of the fairlead above the anchor for fairlead forces (H, V) [N]."""
    span = 0.0
    height = 0.0
    v_top = vertical
    grounded = False
    for seg in reversed(line.segments):
        w, length, ea = seg.submerged_weight, seg.length, seg.axial_stiffness
        if grounded:
            span += length * (1.0 + horizontal / ea)
            continue
        v_bottom = v_top - w * length
        hanging = length
        if v_bottom < 0.0:  # touchdown inside this segment
            hanging = v_top / w
            v_bottom = 0.0
            grounded = True
        a, b = v_top / horizontal, v_bottom / horizontal
        span += horizontal / w * (math.asinh(a) - math.asinh(b)) + horizontal * hanging / ea
        height += horizontal / w * (math.hypot(1.0, a) - math.hypot(1.0, b))
        height += (v_top**2 - v_bottom**2) / (2.0 * w * ea)
        span += (length - hanging) * (1.0 + horizontal / ea)
        v_top = v_bottom
    return span, height


def reference_forces(
    line: LineType, span: float, height: float, guess: tuple[float, float]
) -> tuple[float, float]:
    """Fairlead (H, V) [N] of the independent catenary at ``span``, ``height`` [m]."""

    def residual(hv: np.ndarray) -> list[float]:
        x, z = catenary_end(line, float(hv[0]) * 1e6, float(hv[1]) * 1e6)
        return [x - span, z - height]

    solution = fsolve(residual, np.array(guess) / 1e6, xtol=1e-13)
    # converged when span and height are met to 1e-7 m (fsolve's own flag may say it could
    # not improve further once at round-off)
    assert max(abs(r) for r in residual(solution)) < 1e-7
    return float(solution[0]) * 1e6, float(solution[1]) * 1e6


@pytest.mark.parametrize(
    ("span", "tension", "guess"),
    [
        (1531.82, 1.5e6, (1.0e6, 1.1e6)),  # taut: no seabed contact, anchor uplift
        (1450.0, 0.252e6, (0.1e6, 0.23e6)),  # slack: part of the lower wire on the seabed
    ],
)
def test_fairlead_tension_matches_independent_catenary(span, tension, guess):
    h_ref, v_ref = reference_forces(WIRE_POLYESTER_WIRE, span, HEIGHT, guess)
    result = solve_line(WIRE_POLYESTER_WIRE, span, HEIGHT, RHO, G)
    # the brief asks 0.1 %; MoorPy's connection points converge to 1e-6 m (0.15 N), so the
    # two solutions agree far closer: 1e-5 still leaves a factor ~100 of margin
    assert result.tension == pytest.approx(math.hypot(h_ref, v_ref), rel=1e-5)
    assert result.horizontal == pytest.approx(h_ref, rel=1e-5)
    assert result.vertical == pytest.approx(v_ref, rel=1e-5)
    assert result.tension == pytest.approx(tension, rel=5e-3)  # the brief's rounded values
    touches = v_ref < WIRE_POLYESTER_WIRE.weight_in_water
    assert touches == (
        span < 1477.0
    )  # docs/theory.md#taut-leg-lines: lift-off at a span of about 1477 m


def test_moorpy_analytic_case_through_tensim():
    """MoorPy's catenary test case: X = 400 m, Z = 200 m, L = 500 m, EA = 7.51e12 N,
    w = 800 N/m gives HF = 96,643.4 N (as the brief quotes it)."""
    segment = LineSegment("chain", 500.0, 100.0, 800.0, 7.51e12, 1.0e9, 0.1, 0.1)
    line = LineType("moorpy_case", (segment,))
    result = solve_line(line, 400.0, 200.0, RHO, G)
    assert result.horizontal == pytest.approx(96643.4, rel=1e-4)
    h_ref, v_ref = reference_forces(line, 400.0, 200.0, (9e4, 2e5))
    assert result.horizontal == pytest.approx(h_ref, rel=1e-6)
    assert result.vertical == pytest.approx(v_ref, rel=1e-6)


@pytest.mark.parametrize(
    ("tension", "span", "stiffness"),
    [(1.0e6, 1526.3, 56.2e3), (1.5e6, 1531.8, 71.2e3), (2.0e6, 1536.7, 75.8e3)],
)
def test_spec_check_values(hysy981_mooring, tension, span, stiffness):
    """docs/validation.md#mooring (frictionless seabed), quoted to 0.1 m and 0.1 kN/m: half a unit
    of the last digit is the tolerance."""
    solved = span_for_tension(WIRE_POLYESTER_WIRE, HEIGHT, tension, RHO, G)
    assert abs(solved - span) <= 0.05
    table = hysy981_mooring.tables[0]
    dh_dx = float(table.derivatives(np.array(solved), np.array(HEIGHT))[0])
    assert abs(dh_dx - stiffness) <= 0.05e3
    # in-line stiffness by central differences of the independent catenary (+-0.5 m)
    h_plus, _ = reference_forces(WIRE_POLYESTER_WIRE, solved + 0.5, HEIGHT, (0.7 * tension,) * 2)
    h_minus, _ = reference_forces(WIRE_POLYESTER_WIRE, solved - 0.5, HEIGHT, (0.7 * tension,) * 2)
    assert dh_dx == pytest.approx(h_plus - h_minus, rel=2e-3)  # FD truncation ~1e-4


def test_spec_check_values_at_pretension(hysy981_mooring):
    """1.5 MN: H 1009 kN, V 1110 kN, top angle 42.3 deg from vertical, uplift about 850 kN."""
    horizontal, vertical = hysy981_mooring.line_forces(np.zeros(6))
    assert np.allclose(np.hypot(horizontal, vertical), 1.5e6, rtol=1e-5)
    assert abs(horizontal[0] - 1009e3) <= 0.5e3
    assert abs(vertical[0] - 1110e3) <= 0.5e3
    assert abs(math.degrees(math.atan2(horizontal[0], vertical[0])) - 42.3) <= 0.05
    uplift = float(anchor_uplift(hysy981_mooring.line_types[0], vertical[0]))
    assert abs(uplift - 850e3) <= 5e3
    assert np.allclose(hysy981_mooring.anchor_uplift(np.zeros(6)), uplift)


def test_vertical_stiffness_matches_independent_catenary(hysy981_mooring):
    """Per-line dV/dZ of the table against central differences of the reference catenary;
    the platform's heave stiffness is 8 times it (vertical lines' geometry is symmetric)."""
    span = float(
        np.hypot(*(hysy981_mooring.anchors[0, :2] - hysy981_mooring.fairleads_body[0, :2]))
    )
    table = hysy981_mooring.tables[0]
    dv_dz = float(table.derivatives(np.array(span), np.array(HEIGHT))[3])
    _, v_plus = reference_forces(WIRE_POLYESTER_WIRE, span, HEIGHT + 0.5, (1e6, 1.1e6))
    _, v_minus = reference_forces(WIRE_POLYESTER_WIRE, span, HEIGHT - 0.5, (1e6, 1.1e6))
    assert dv_dz == pytest.approx(v_plus - v_minus, rel=2e-3)
    heave = hysy981_mooring.stiffness(np.zeros(6))[2, 2]
    assert heave == pytest.approx(8 * dv_dz, rel=1e-4)
    assert 0.45e6 < heave < 0.7e6  # 0.535 MN/m measured; the estimate "about 0.67" was rough
