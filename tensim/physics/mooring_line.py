"""Quasi-static multi-segment mooring line, solved with MoorPy (docs/theory.md#taut-leg-lines).

A line runs from an anchor on a flat, frictionless seabed to a fairlead ``span`` [m] away
horizontally and ``height`` [m] above the anchor. Each segment is an elastic catenary
(Irvine's extensible catenary; MoorPy's ``Catenary.catenary``), the segments joined by
massless connection points whose positions MoorPy's ``System.solveEquilibrium`` finds.
The line lies on the seabed wherever its catenary would reach below it.

The result at the fairlead is the horizontal force ``H`` [N] (towards the anchor) and the
vertical force ``V`` [N] (downwards) the line pulls the fairlead with. Along a frictionless
seabed ``H`` is constant, and the vertical force at the top of a segment is
``V_fair - sum(w_j L_j)`` over the segments above it, so segment tensions and anchor uplift
follow from ``(H, V)`` alone (:func:`segment_top_tensions`, :func:`anchor_uplift`).

MoorPy is imported only when a line is solved (it imports matplotlib).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from tensim.errors import RunError

LOG = logging.getLogger(__name__)

#: Position tolerance of MoorPy's equilibrium of the connection points [m]. With polyester
#: EA/L = 1.5e5 N/m a residual of 1e-6 m is a force error of 0.15 N (1e-7 of 1.5 MN).
POSITION_TOLERANCE = 1.0e-6
#: Iteration limit of MoorPy's equilibrium solve.
MAX_ITERATIONS = 2000
#: Seabed depth below the fairlead's highest tabulated point used inside MoorPy [m]. The
#: seabed is at the anchor; the water surface plays no role (the line is fully submerged).
_SURFACE_CLEARANCE = 100.0


@dataclass(frozen=True)
class LineSegment:
    """One homogeneous segment of a mooring line.

    Attributes:
        name: label, e.g. ``polyester``.
        length: unstretched length [m].
        mass_per_length: mass per unit length in air [kg/m].
        submerged_weight: weight in water per unit length, ``w`` [N/m] (> 0).
        axial_stiffness: ``EA`` [N].
        mbl: minimum breaking load [N] (for utilisation).
        diameter: nominal diameter [m] (informational).
        hydrodynamic_diameter: diameter for drag [m] (not used by the quasi-static model).
    """

    name: str
    length: float
    mass_per_length: float
    submerged_weight: float
    axial_stiffness: float
    mbl: float
    diameter: float
    hydrodynamic_diameter: float

    def volume_diameter(self, water_density: float, gravity: float) -> float:
        """Volume-equivalent diameter ``d_vol`` [m]: ``w = (m - rho pi d_vol^2 / 4) g``."""
        displaced = self.mass_per_length - self.submerged_weight / gravity
        return math.sqrt(4.0 * displaced / (water_density * math.pi))


@dataclass(frozen=True)
class LineType:
    """A mooring line design: segments listed from the anchor to the fairlead."""

    name: str
    segments: tuple[LineSegment, ...]

    @property
    def total_length(self) -> float:
        """Unstretched length [m]."""
        return sum(s.length for s in self.segments)

    @property
    def weight_in_water(self) -> float:
        """Total submerged weight ``sum(w_i L_i)`` [N]."""
        return sum(s.submerged_weight * s.length for s in self.segments)


@dataclass(frozen=True)
class FairleadForce:
    """Line force on the fairlead: ``horizontal`` [N] towards the anchor, ``vertical`` [N] down."""

    horizontal: float
    vertical: float

    @property
    def tension(self) -> float:
        """Fairlead tension ``sqrt(H^2 + V^2)`` [N]."""
        return math.hypot(self.horizontal, self.vertical)


def anchor_uplift(line_type: LineType, vertical: np.ndarray | float) -> np.ndarray:
    """Vertical anchor load ``max(V_fair - sum(w_i L_i), 0)`` [N] (frictionless seabed)."""
    return np.maximum(np.asarray(vertical, dtype=float) - line_type.weight_in_water, 0.0)


def segment_top_tensions(
    line_type: LineType, horizontal: np.ndarray | float, vertical: np.ndarray | float
) -> np.ndarray:
    """Tension at the top of each segment [N], shape ``(..., n_segments)``, anchor first.

    ``T_i = sqrt(H^2 + max(V_fair - W_above_i, 0)^2)`` with ``W_above_i`` the submerged weight
    of the segments above segment ``i`` (exact for a frictionless seabed).
    """
    h = np.asarray(horizontal, dtype=float)[..., None]
    v = np.asarray(vertical, dtype=float)[..., None]
    weights = np.array([s.submerged_weight * s.length for s in line_type.segments])
    above = np.concatenate([np.cumsum(weights[::-1])[::-1][1:], [0.0]])
    return np.hypot(h, np.maximum(v - above, 0.0))


class MoorPyLine:
    """One line type as a MoorPy system, re-solved at successive end positions.

    Successive solves start from the previous connection-point positions, which keeps a
    table sweep fast and robust. Not thread-safe; used only while building tables.
    """

    def __init__(
        self, line_type: LineType, water_density: float, gravity: float, max_height: float
    ) -> None:
        import moorpy

        self.line_type = line_type
        self.seabed_depth = max_height + _SURFACE_CLEARANCE
        system: Any = moorpy.System(depth=self.seabed_depth, rho=water_density, g=gravity)
        n = len(line_type.segments)
        system.addPoint(1, np.array([0.0, 0.0, -self.seabed_depth]))
        for i, segment in enumerate(line_type.segments):
            kind = 1 if i == n - 1 else 0
            system.addPoint(kind, np.zeros(3))
            props = {
                "name": segment.name,
                "m": segment.mass_per_length,
                "w": segment.submerged_weight,
                "d_vol": segment.volume_diameter(water_density, gravity),
                "EA": segment.axial_stiffness,
                "MBL": segment.mbl,
                "d_nom": segment.diameter,
                "material": segment.name,
                "Cd": 0.0,
                "CdAx": 0.0,
                "Ca": 0.0,
                "CaAx": 0.0,
            }
            system.addLine(segment.length, props, nSegs=20, pointA=i + 1, pointB=i + 2)
        self._system = system
        self._initialised = False
        self._warm = False

    def _place_points(self, span: float, height: float, straight: bool) -> None:
        anchor = np.array([0.0, 0.0, -self.seabed_depth])
        fairlead = anchor + np.array([span, 0.0, height])
        points = self._system.pointList
        points[-1].setPosition(fairlead)
        if straight:
            cumulative = np.cumsum([s.length for s in self.line_type.segments])
            for point, length in zip(points[1:-1], cumulative[:-1], strict=True):
                point.setPosition(anchor + (fairlead - anchor) * length / cumulative[-1])

    def solve(self, span: float, height: float, warm_start: bool = True) -> FairleadForce:
        """Fairlead force at horizontal ``span`` [m] and ``height`` [m] above the anchor."""
        if not (span > 0.0 and 0.0 < height < self.seabed_depth):
            raise RunError(
                f"mooring line type {self.line_type.name!r}: cannot solve at span {span:.3f} m, "
                f"height {height:.3f} m (need span > 0 and 0 < height < {self.seabed_depth:.1f} m)"
            )
        from moorpy.helpers import Error as MoorPyFailure

        self._place_points(span, height, straight=not (warm_start and self._warm))
        try:
            if not self._initialised:
                self._system.initialize()
                self._initialised = True
            self._system.solveEquilibrium(tol=POSITION_TOLERANCE, maxIter=MAX_ITERATIONS)
        except (MoorPyFailure, ValueError, FloatingPointError) as exc:
            self._warm = False
            raise RunError(
                f"mooring line type {self.line_type.name!r}: MoorPy found no equilibrium at span "
                f"{span:.3f} m, height {height:.3f} m ({exc})"
            ) from None
        force = np.asarray(self._system.lineList[-1].fB, dtype=float)
        self._warm = True
        return FairleadForce(horizontal=-float(force[0]), vertical=-float(force[2]))


def solve_line(
    line_type: LineType, span: float, height: float, water_density: float, gravity: float
) -> FairleadForce:
    """Fairlead force of one line solved directly with MoorPy (no table).

    Args:
        line_type: the line design.
        span: horizontal anchor-to-fairlead distance [m].
        height: fairlead height above the anchor (on the seabed) [m].
        water_density: [kg/m3]; gravity: [m/s2].
    """
    return MoorPyLine(line_type, water_density, gravity, height).solve(span, height)


def min_fairlead_tension(line_type: LineType, height: float) -> float:
    """Lower bound of the fairlead tension at ``height`` [N]: a vertical hang of the top
    ``height`` metres of the line (the rest on the seabed), stretch neglected."""
    remaining = height
    weight = 0.0
    for segment in reversed(line_type.segments):
        hanging = min(segment.length, remaining)
        weight += segment.submerged_weight * hanging
        remaining -= hanging
        if remaining <= 0.0:
            break
    return weight


def span_for_tension(
    line_type: LineType, height: float, tension: float, water_density: float, gravity: float
) -> float:
    """Horizontal span [m] at which the fairlead tension equals ``tension`` [N].

    The fairlead tension rises monotonically with the span. The root is bracketed between
    half the slack span ``sqrt(L^2 - h^2)`` (line partly on the seabed) and the span of the
    straight chord of the line stretched uniformly at ``tension`` with the smallest EA of its
    segments (longer than the line can be at that tension), then found with Brent's method
    to 1e-6 m. Raises ``ValueError`` naming the reachable tension when ``tension`` is below
    what the line can have at this height.
    """
    from scipy.optimize import brentq

    solver = MoorPyLine(line_type, water_density, gravity, height)
    length = line_type.total_length
    floor = min_fairlead_tension(line_type, height)
    if tension <= floor:
        raise ValueError(
            f"pretension {tension:.6g} N is unreachable: line type {line_type.name!r} hanging "
            f"{height:.1f} m has at least {floor:.6g} N at the fairlead"
        )
    slack = math.sqrt(max(length**2 - height**2, 0.0))
    span_low = max(0.5 * slack, 1.0e-3 * height)
    low_tension = solver.solve(span_low, height).tension
    if low_tension >= tension:
        raise ValueError(
            f"pretension {tension:.6g} N is unreachable: line type {line_type.name!r} has "
            f"{low_tension:.6g} N at the fairlead already with {span_low:.1f} m span "
            f"(height {height:.1f} m)"
        )
    ea_min = min(s.axial_stiffness for s in line_type.segments)
    chord = length * (1.0 + tension / ea_min)
    if chord <= height:
        raise ValueError(
            f"pretension {tension:.6g} N is unreachable: line type {line_type.name!r} of "
            f"{length:.1f} m cannot reach a fairlead {height:.1f} m above its anchor"
        )
    span_high = math.sqrt(chord**2 - height**2)

    def excess(span: float) -> float:
        return solver.solve(span, height).tension - tension

    span = float(brentq(excess, span_low, span_high, xtol=1.0e-6, rtol=1.0e-12, maxiter=200))
    LOG.info(
        "line type %s: %.6g N fairlead tension at span %.4f m (height %.2f m)",
        line_type.name,
        tension,
        span,
        height,
    )
    return span
