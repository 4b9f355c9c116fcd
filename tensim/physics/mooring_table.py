"""Tabulated fairlead force of a line type, interpolated by bicubic splines.

For one :class:`~tensim.physics.mooring_line.LineType` the horizontal force ``H`` and the
vertical force ``V`` [N] at the fairlead are solved with MoorPy on a rectangular grid of
horizontal span ``X`` [m] and fairlead height above the anchor ``Z`` [m], then interpolated
by interpolating tensor-product cubic B-splines (scipy ``RectBivariateSpline``, kx = ky = 3,
s = 0): value, first and second derivatives are continuous, so the restoring stiffness is
continuous too. Outside the grid nothing is extrapolated: :meth:`FairleadForceTable.contains`
tells the caller, which raises an error naming the platform offset.

For the compiled time loop the spline is available as plain arrays (knots, coefficients)
and :func:`bicubic` evaluates it with its first derivatives under ``numba.njit`` (de Boor's
recursion, Piegl & Tiller, *The NURBS Book*, algorithms A2.1-A2.3).

Tables of a case are built once and cached on disk by :func:`tensim.model.mooring.line_table`
(:mod:`tensim.io.cache`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tensim.jit import compiled_entry, compiled_helper
from tensim.physics.mooring_line import LineType, MoorPyLine

LOG = logging.getLogger(__name__)

#: Bumped whenever the table contents or the cache layout change (part of the cache key).
TABLE_FORMAT = 2  # 2: the spline knots and coefficients are stored too
_DEGREE = 3


@dataclass(frozen=True, eq=False)
class FairleadForceTable:
    """Fairlead forces of one line type on a (span, height) grid, with their splines.

    Attributes:
        line_type: the line design tabulated.
        spans: horizontal spans ``X`` [m], increasing, shape ``(n_x,)``.
        heights: fairlead heights above the anchor ``Z`` [m], increasing, ``(n_z,)``.
        horizontal: ``H(X, Z)`` [N], shape ``(n_x, n_z)``.
        vertical: ``V(X, Z)`` [N] (downward on the fairlead), shape ``(n_x, n_z)``.
    """

    line_type: LineType
    spans: np.ndarray
    heights: np.ndarray
    horizontal: np.ndarray
    vertical: np.ndarray
    #: (knots_x, knots_z, coefficients_H, coefficients_V) of the interpolating splines, when
    #: known (a cached table); otherwise fitted with scipy on first use.
    coefficients: tuple[np.ndarray, ...] | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        for array in (self.spans, self.heights, self.horizontal, self.vertical):
            array.flags.writeable = False  # parameters are immutable (DESIGN rule 3)

    @property
    def span_range(self) -> tuple[float, float]:
        """Tabulated span interval [m]."""
        return float(self.spans[0]), float(self.spans[-1])

    @property
    def height_range(self) -> tuple[float, float]:
        """Tabulated height interval [m]."""
        return float(self.heights[0]), float(self.heights[-1])

    def contains(self, span: np.ndarray, height: np.ndarray) -> np.ndarray:
        """Boolean mask: the points lie inside the tabulated rectangle."""
        x0, x1 = self.span_range
        z0, z1 = self.height_range
        return (span >= x0) & (span <= x1) & (height >= z0) & (height <= z1)

    def _points(self, span: np.ndarray, height: np.ndarray) -> tuple[np.ndarray, ...]:
        """(H, dH/dX, dH/dZ, V, dV/dX, dV/dZ) at the points, by :func:`bicubic`."""
        span = np.asarray(span, dtype=float)
        height = np.asarray(height, dtype=float)
        shape = np.broadcast(span, height).shape
        tx, tz, ch, cv = self.spline_arrays()
        values = _bicubic_points(
            tx,
            tz,
            ch,
            cv,
            np.broadcast_to(span, shape).ravel(),
            np.broadcast_to(height, shape).ravel(),
        )
        return tuple(v.reshape(shape) for v in values)

    def evaluate(self, span: np.ndarray, height: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Interpolated ``(H, V)`` [N] at points inside the table (not checked here)."""
        h, _, _, v, _, _ = self._points(span, height)
        return h, v

    def derivatives(
        self, span: np.ndarray, height: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(dH/dX, dH/dZ, dV/dX, dV/dZ)`` [N/m] from the splines."""
        _, h_x, h_z, _, v_x, v_z = self._points(span, height)
        return h_x, h_z, v_x, v_z

    def spline_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(knots_x, knots_z, coefficients_H, coefficients_V)`` for :func:`bicubic`.

        Coefficients are flattened FITPACK order: index ``i * (len(knots_z) - 4) + j``.
        """
        if self.coefficients is None:
            h_spline, v_spline = (
                _spline(self.spans, self.heights, values)
                for values in (self.horizontal, self.vertical)
            )
            tx, tz = h_spline.get_knots()
            arrays = (
                np.ascontiguousarray(tx, dtype=np.float64),
                np.ascontiguousarray(tz, dtype=np.float64),
                np.ascontiguousarray(h_spline.get_coeffs(), dtype=np.float64),
                np.ascontiguousarray(v_spline.get_coeffs(), dtype=np.float64),
            )
            object.__setattr__(self, "coefficients", arrays)
        tx, tz, ch, cv = self.coefficients  # type: ignore[misc]
        return tx, tz, ch, cv


def tabulate(
    line_type: LineType,
    spans: np.ndarray,
    heights: np.ndarray,
    water_density: float,
    gravity: float,
) -> FairleadForceTable:
    """Solve the line with MoorPy at every grid point (sweeping spans with warm starts)."""
    spans = np.array(spans, dtype=float)  # copies: the table freezes its arrays
    heights = np.array(heights, dtype=float)
    solver = MoorPyLine(line_type, water_density, gravity, float(heights[-1]))
    horizontal = np.empty((spans.size, heights.size))
    vertical = np.empty_like(horizontal)
    for j, height in enumerate(heights):
        for i, span in enumerate(spans):
            result = solver.solve(float(span), float(height), warm_start=i > 0)
            horizontal[i, j] = result.horizontal
            vertical[i, j] = result.vertical
    LOG.info(
        "line type %s: tabulated %d x %d MoorPy solutions (span %.1f-%.1f m, height %.1f-%.1f m)",
        line_type.name,
        spans.size,
        heights.size,
        spans[0],
        spans[-1],
        heights[0],
        heights[-1],
    )
    return FairleadForceTable(line_type, spans, heights, horizontal, vertical)


@compiled_helper
def _span(knots: np.ndarray, x: float) -> int:
    """Knot span ``l`` with ``knots[l] <= x < knots[l+1]`` (the last span closed)."""
    n_coef = knots.size - _DEGREE - 1
    if x >= knots[n_coef]:
        return n_coef - 1
    low = _DEGREE
    high = n_coef
    while high - low > 1:
        mid = (low + high) // 2
        if x < knots[mid]:
            high = mid
        else:
            low = mid
    return low


@compiled_helper
def _cubic_basis_into(
    knots: np.ndarray,
    x: float,
    ndu: np.ndarray,
    left: np.ndarray,
    right: np.ndarray,
    values: np.ndarray,
    slopes: np.ndarray,
) -> int:
    """:func:`_cubic_basis` written into work arrays (``ndu`` (4, 4), the others (4,)).

    Returns the knot span ``l``; ``values`` and ``slopes`` hold ``N_{l-3..l}`` and their
    derivatives at x (no allocation, for the time loop).
    """
    span = _span(knots, x)
    ndu[0, 0] = 1.0
    for j in range(1, _DEGREE + 1):
        left[j] = x - knots[span + 1 - j]
        right[j] = knots[span + j] - x
        saved = 0.0
        for r in range(j):
            ndu[j, r] = right[r + 1] + left[j - r]
            temp = ndu[r, j - 1] / ndu[j, r]
            ndu[r, j] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        ndu[j, j] = saved
    for r in range(_DEGREE + 1):
        values[r] = ndu[r, _DEGREE]
        slope = 0.0
        if r >= 1:
            slope += ndu[r - 1, _DEGREE - 1] / ndu[_DEGREE, r - 1]
        if r <= _DEGREE - 1:
            slope -= ndu[r, _DEGREE - 1] / ndu[_DEGREE, r]
        slopes[r] = _DEGREE * slope
    return span


@compiled_helper
def _cubic_values(knots: np.ndarray, x: float) -> tuple[int, float, float, float, float]:
    """Knot span ``l`` and ``N_{l-3..l}(x)``: the values of :func:`_cubic_basis_into`
    (the same operations, unrolled on scalars, without the slopes; for the time loop)."""
    s = _span(knots, x)
    l1, l2, l3 = x - knots[s], x - knots[s - 1], x - knots[s - 2]
    r1, r2, r3 = knots[s + 1] - x, knots[s + 2] - x, knots[s + 3] - x
    temp = 1.0 / (r1 + l1)
    n0, n1 = r1 * temp, l1 * temp
    temp = n0 / (r1 + l2)
    m0, saved = r1 * temp, l2 * temp
    temp = n1 / (r2 + l1)
    m1, m2 = saved + r2 * temp, l1 * temp
    temp = m0 / (r1 + l3)
    p0, saved = r1 * temp, l3 * temp
    temp = m1 / (r2 + l2)
    p1, saved = saved + r2 * temp, l2 * temp
    temp = m2 / (r3 + l1)
    p2, p3 = saved + r3 * temp, l1 * temp
    return s, p0, p1, p2, p3


@compiled_helper
def _cubic_basis(knots: np.ndarray, x: float) -> tuple[int, np.ndarray, np.ndarray]:
    """Knot span ``l`` and the 4 non-zero cubic B-splines ``N_{l-3..l}`` and derivatives at x.

    ``knots[l] <= x < knots[l+1]`` (the last span is closed on the right).
    """
    values = np.empty(_DEGREE + 1)
    slopes = np.empty(_DEGREE + 1)
    span = _cubic_basis_into(
        knots,
        x,
        np.empty((_DEGREE + 1, _DEGREE + 1)),
        np.empty(_DEGREE + 1),
        np.empty(_DEGREE + 1),
        values,
        slopes,
    )
    return span, values, slopes


@compiled_helper
def bicubic_pair_into(
    knots_x: np.ndarray,
    knots_z: np.ndarray,
    coefficients_a: np.ndarray,
    coefficients_b: np.ndarray,
    x: float,
    z: float,
    work: np.ndarray,
) -> tuple[float, float]:
    """Values of two splines on the same knots at (x, z), sharing one basis evaluation.

    ``work`` (9, 4): kept for the callers' signature (the basis is evaluated on scalars by
    :func:`_cubic_values`); no allocation.
    """
    n_z = knots_z.size - _DEGREE - 1
    span_x, nx0, nx1, nx2, nx3 = _cubic_values(knots_x, x)
    span_z, nz0, nz1, nz2, nz3 = _cubic_values(knots_z, z)
    value_a = 0.0
    value_b = 0.0
    for a in range(_DEGREE + 1):
        na = nx0 if a == 0 else (nx1 if a == 1 else (nx2 if a == 2 else nx3))
        row = (span_x - _DEGREE + a) * n_z + span_z - _DEGREE
        for b in range(_DEGREE + 1):
            nb = nz0 if b == 0 else (nz1 if b == 1 else (nz2 if b == 2 else nz3))
            weight = na * nb
            value_a += coefficients_a[row + b] * weight
            value_b += coefficients_b[row + b] * weight
    return value_a, value_b


@compiled_helper
def bicubic(
    knots_x: np.ndarray, knots_z: np.ndarray, coefficients: np.ndarray, x: float, z: float
) -> tuple[float, float, float]:
    """Tensor-product cubic B-spline ``f(x, z)`` and ``(df/dx, df/dz)`` (FITPACK layout).

    ``f = sum_a sum_b c[(lx-3+a) * n_z + (lz-3+b)] N_a(x) M_b(z)``, ``n_z = len(knots_z) - 4``.
    """
    n_z = knots_z.size - _DEGREE - 1
    span_x, nx, dnx = _cubic_basis(knots_x, x)
    span_z, nz, dnz = _cubic_basis(knots_z, z)
    value = 0.0
    d_x = 0.0
    d_z = 0.0
    for a in range(_DEGREE + 1):
        row = (span_x - _DEGREE + a) * n_z + span_z - _DEGREE
        for b in range(_DEGREE + 1):
            c = coefficients[row + b]
            value += c * nx[a] * nz[b]
            d_x += c * dnx[a] * nz[b]
            d_z += c * nx[a] * dnz[b]
    return value, d_x, d_z


@compiled_entry
def _bicubic_points(knots_x, knots_z, coef_h, coef_v, xs, zs):
    """:func:`bicubic` of both splines at each point: six arrays (H, dH/dX, dH/dZ, V, ...)."""
    out = np.empty((6, xs.size))
    for k in range(xs.size):
        out[0, k], out[1, k], out[2, k] = bicubic(knots_x, knots_z, coef_h, xs[k], zs[k])
        out[3, k], out[4, k], out[5, k] = bicubic(knots_x, knots_z, coef_v, xs[k], zs[k])
    return out[0], out[1], out[2], out[3], out[4], out[5]


def _spline(spans: np.ndarray, heights: np.ndarray, values: np.ndarray) -> Any:
    """Interpolating bicubic spline of ``values`` on the grid (scipy imported when needed:
    the time loop uses the numba path and never pays for scipy.interpolate)."""
    from scipy.interpolate import RectBivariateSpline

    return RectBivariateSpline(spans, heights, values, kx=_DEGREE, ky=_DEGREE, s=0)
