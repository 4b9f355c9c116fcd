"""Quasi-static spread mooring of the platform: 6-DOF force from tabulated lines.

Each line's fairlead force ``(H, V)`` comes from its line type's
:class:`~tensim.physics.mooring_table.FairleadForceTable` (MoorPy solutions, bicubic
spline) at the line's actual horizontal span ``X`` and fairlead height above the anchor
``Z``. For the platform displacement ``x = [surge, sway, heave, roll, pitch, yaw]`` (m,
rad), the fairlead of line ``i`` is at ``p_i = x[:3] + R r_i`` with ``r_i`` its body-frame
position and ``R = Rz(yaw) Ry(pitch) Rx(roll)`` (the exact rotation; Euler angles applied
roll first, about the fixed axes x, y, z in that order, as in most seakeeping codes). With
``d_i = a_i - p_i`` towards the anchor ``a_i``::

    X_i = |d_i,xy|,   Z_i = p_i,z - a_i,z,   u_i = d_i,xy / X_i
    F_i = (H_i u_i, -V_i),           F = sum F_i,   M = sum (R r_i) x F_i

(force in the global frame, moment about the body origin, N and N m). Heave, roll and pitch
therefore change the spans and heights and the lines' vertical stiffness is included.

The same equations compiled with numba (:func:`mooring_force_kernel`) take the plain
arrays of :meth:`MooringSystem.kernel_arrays`, for the coupled solver's time loop. The system
of a case is assembled by :func:`tensim.model.mooring.build_mooring` (docs/theory.md#mooring).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from tensim.errors import RunError
from tensim.jit import compiled_helper
from tensim.physics.mooring_line import LineType, anchor_uplift, segment_top_tensions
from tensim.physics.mooring_table import FairleadForceTable, bicubic_pair_into

LOG = logging.getLogger(__name__)

#: Finite-difference steps of :meth:`MooringSystem.stiffness`: 1 cm and 1e-4 rad, small
#: against the 1-2 m grid spacing and large against round-off (forces ~1e6 N, eps 1e-16).
STIFFNESS_STEP_TRANSLATION = 0.01
STIFFNESS_STEP_ROTATION = 1.0e-4


def rotation_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """``R = Rz(yaw) Ry(pitch) Rx(roll)`` [-]: body-frame vectors to the global frame."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def _format_offset(x: np.ndarray) -> str:
    return (
        f"surge {x[0]:.3f} m, sway {x[1]:.3f} m, heave {x[2]:.3f} m, roll "
        f"{math.degrees(x[3]):.3f} deg, pitch {math.degrees(x[4]):.3f} deg, yaw "
        f"{math.degrees(x[5]):.3f} deg"
    )


@dataclass(frozen=True, eq=False)
class MooringSystem:
    """Spread mooring built once per case; a :class:`~tensim.physics.base.BodyForce`.

    Attributes:
        fairleads_body: ``(n_lines, 3)`` fairlead positions [m], body frame (origin: the
            waterplane centre at the mean surface).
        anchors: ``(n_lines, 3)`` anchor positions [m], global frame, on the seabed.
        type_index: ``(n_lines,)`` index of each line's type in ``tables``.
        tables: one fairlead-force table per line type.
    """

    fairleads_body: np.ndarray
    anchors: np.ndarray
    type_index: np.ndarray
    tables: tuple[FairleadForceTable, ...]

    def __post_init__(self) -> None:
        for array in (self.fairleads_body, self.anchors, self.type_index):
            array.flags.writeable = False  # parameters are immutable (DESIGN rule 3)

    @property
    def n_lines(self) -> int:
        """Number of lines."""
        return int(self.fairleads_body.shape[0])

    @property
    def line_types(self) -> tuple[LineType, ...]:
        """The line type of each line."""
        return tuple(self.tables[k].line_type for k in self.type_index)

    def geometry(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(spans (n,), heights (n,), unit vectors to the anchors (n, 2), arms (n, 3))``.

        ``arms`` are the fairleads relative to the body origin in the global frame, ``R r_i``.
        """
        x = np.asarray(x, dtype=float)
        arms = self.fairleads_body @ rotation_matrix(x[3], x[4], x[5]).T
        fairleads = x[:3] + arms
        towards = self.anchors[:, :2] - fairleads[:, :2]
        spans = np.hypot(towards[:, 0], towards[:, 1])
        heights = fairleads[:, 2] - self.anchors[:, 2]
        return spans, heights, towards / spans[:, None], arms

    def line_forces(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Horizontal and vertical fairlead forces ``(H, V)`` [N], each ``(n_lines,)``.

        Raises RunError naming the line, its span and height and the platform offset when
        a fairlead leaves its table (no extrapolation).
        """
        spans, heights, _, _ = self.geometry(x)
        return self._interpolate(spans, heights, np.asarray(x, dtype=float))

    def _interpolate(
        self, spans: np.ndarray, heights: np.ndarray, x: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        horizontal = np.empty(self.n_lines)
        vertical = np.empty(self.n_lines)
        for k, table in enumerate(self.tables):
            lines = np.flatnonzero(self.type_index == k)
            inside = table.contains(spans[lines], heights[lines])
            if not inside.all():
                i = int(lines[np.flatnonzero(~inside)[0]])
                (x0, x1), (z0, z1) = table.span_range, table.height_range
                raise RunError(
                    f"mooring line {i + 1}: span {spans[i]:.2f} m, fairlead height "
                    f"{heights[i]:.2f} m outside its table (span {x0:.2f}-{x1:.2f} m, height "
                    f"{z0:.2f}-{z1:.2f} m) at platform offset {_format_offset(x)}; widen "
                    "mooring.table.horizontal_margin or vertical_margin",
                    state=_format_offset(x),
                )
            horizontal[lines], vertical[lines] = table.evaluate(spans[lines], heights[lines])
        return horizontal, vertical

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Mooring force and moment on the platform ``[Fx, Fy, Fz, Mx, My, Mz]`` [N, N m].

        Global frame, moment about the body origin; quasi-static (``t`` and ``v`` unused).
        """
        return self.static_force(x)

    def static_force(self, x: np.ndarray | None = None) -> np.ndarray:
        """Quasi-static mooring load at displacement ``x`` (default: zero offset) [N, N m].

        At zero offset ``static_force()[2]`` is the lines' total downward pull, which the
        platform's mass balance must include.
        """
        x = np.zeros(6) if x is None else np.asarray(x, dtype=float)
        spans, heights, units, arms = self.geometry(x)
        horizontal, vertical = self._interpolate(spans, heights, x)
        forces = np.column_stack([horizontal[:, None] * units, -vertical])
        result = np.empty(6)
        result[:3] = forces.sum(axis=0)
        result[3:] = np.cross(arms, forces).sum(axis=0)
        return result

    def fairlead_tensions(self, x: np.ndarray) -> np.ndarray:
        """Fairlead tension of each line ``sqrt(H^2 + V^2)`` [N], ``(n_lines,)``."""
        horizontal, vertical = self.line_forces(x)
        return np.hypot(horizontal, vertical)

    def anchor_uplift(self, x: np.ndarray) -> np.ndarray:
        """Vertical load on each anchor [N] (0 when the line lies on the seabed there)."""
        _, vertical = self.line_forces(x)
        return np.array(
            [anchor_uplift(lt, v) for lt, v in zip(self.line_types, vertical, strict=True)]
        )

    def utilisation(self, x: np.ndarray) -> np.ndarray:
        """Largest ``tension / MBL`` over each line's segments [-], ``(n_lines,)``."""
        horizontal, vertical = self.line_forces(x)
        result = np.empty(self.n_lines)
        for i, line_type in enumerate(self.line_types):
            tensions = segment_top_tensions(line_type, horizontal[i], vertical[i])
            mbl = np.array([s.mbl for s in line_type.segments])
            result[i] = float(np.max(tensions / mbl))
        return result

    def stiffness(self, x: np.ndarray | None = None) -> np.ndarray:
        """Restoring stiffness ``K = -dF/dx`` (6, 6) [N/m, N/rad, N m/m, N m/rad].

        Central differences of :meth:`static_force` (steps
        :data:`STIFFNESS_STEP_TRANSLATION`, :data:`STIFFNESS_STEP_ROTATION`); column ``j`` is
        the load change per unit of DOF ``j`` (Euler-angle rates for the rotations).
        """
        x = np.zeros(6) if x is None else np.asarray(x, dtype=float)
        result = np.empty((6, 6))
        for j in range(6):
            step = STIFFNESS_STEP_TRANSLATION if j < 3 else STIFFNESS_STEP_ROTATION
            dx = np.zeros(6)
            dx[j] = step
            result[:, j] = -(self.static_force(x + dx) - self.static_force(x - dx)) / (2 * step)
        return result

    def kernel_arrays(self) -> tuple[np.ndarray, ...]:
        """Plain arrays for :func:`mooring_force_kernel`, in its argument order.

        ``(fairleads_body (n, 3), anchors (n, 3), type_index (n,) int64, knots_x (k, nx),
        knots_z (k, nz), coefficients_h (k, nc), coefficients_v (k, nc), bounds (k, 4))``;
        ``k`` line types, all tables of one system sharing the grid size; ``bounds`` rows are
        ``[span_min, span_max, height_min, height_max]`` [m].
        """
        parts = [table.spline_arrays() for table in self.tables]
        bounds = np.array([[*t.span_range, *t.height_range] for t in self.tables])
        stacked = [np.ascontiguousarray(np.stack([p[m] for p in parts])) for m in range(4)]
        return (
            np.ascontiguousarray(self.fairleads_body, dtype=np.float64),
            np.ascontiguousarray(self.anchors, dtype=np.float64),
            np.ascontiguousarray(self.type_index, dtype=np.int64),
            stacked[0],
            stacked[1],
            stacked[2],
            stacked[3],
            bounds,
        )

    def check_kernel_status(self, status: int, x: np.ndarray) -> None:
        """Raise the :class:`RunError` of :meth:`line_forces` for a kernel status >= 0."""
        if status >= 0:
            self.line_forces(x)
            raise RunError(f"mooring line {status + 1} left its table at {_format_offset(x)}")


@compiled_helper
def mooring_force_into(
    x: np.ndarray,
    fairleads_body: np.ndarray,
    anchors: np.ndarray,
    type_index: np.ndarray,
    knots_x: np.ndarray,
    knots_z: np.ndarray,
    coefficients_h: np.ndarray,
    coefficients_v: np.ndarray,
    bounds: np.ndarray,
    force: np.ndarray,
    tensions: np.ndarray,
    work: np.ndarray,
) -> int:
    """:func:`mooring_force_kernel` written into ``force`` (6,) and ``tensions`` (n,).

    ``work`` (9, 4) is scratch for the spline basis; no allocation (for the time loop).
    Returns the status (-1, or the index of the first line outside its table).
    """
    cr, sr = math.cos(x[3]), math.sin(x[3])
    cp, sp = math.cos(x[4]), math.sin(x[4])
    cy, sy = math.cos(x[5]), math.sin(x[5])
    r00, r01, r02 = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
    r10, r11, r12 = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
    r20, r21, r22 = -sp, cp * sr, cp * cr
    for j in range(6):
        force[j] = 0.0
    status = -1
    for i in range(fairleads_body.shape[0]):
        k = type_index[i]
        bx, by, bz = fairleads_body[i, 0], fairleads_body[i, 1], fairleads_body[i, 2]
        ax = r00 * bx + r01 * by + r02 * bz
        ay = r10 * bx + r11 * by + r12 * bz
        az = r20 * bx + r21 * by + r22 * bz
        dx = anchors[i, 0] - (x[0] + ax)
        dy = anchors[i, 1] - (x[1] + ay)
        span = math.sqrt(dx * dx + dy * dy)
        height = x[2] + az - anchors[i, 2]
        tensions[i] = 0.0
        if not (bounds[k, 0] <= span <= bounds[k, 1] and bounds[k, 2] <= height <= bounds[k, 3]):
            if status < 0:
                status = i
            continue
        horizontal, vertical = bicubic_pair_into(
            knots_x[k], knots_z[k], coefficients_h[k], coefficients_v[k], span, height, work
        )
        fx = horizontal * dx / span
        fy = horizontal * dy / span
        fz = -vertical
        force[0] += fx
        force[1] += fy
        force[2] += fz
        force[3] += ay * fz - az * fy
        force[4] += az * fx - ax * fz
        force[5] += ax * fy - ay * fx
        tensions[i] = math.sqrt(horizontal * horizontal + vertical * vertical)
    return status


@compiled_helper
def mooring_force_kernel(
    x: np.ndarray,
    fairleads_body: np.ndarray,
    anchors: np.ndarray,
    type_index: np.ndarray,
    knots_x: np.ndarray,
    knots_z: np.ndarray,
    coefficients_h: np.ndarray,
    coefficients_v: np.ndarray,
    bounds: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, int]:
    """Compiled :meth:`MooringSystem.static_force`: ``(force (6,), tensions (n,), status)``.

    ``status`` is -1, or the 0-based index of the first line whose fairlead left its table
    (the force is then incomplete: call :meth:`MooringSystem.check_kernel_status`).
    """
    force = np.zeros(6)
    tensions = np.zeros(fairleads_body.shape[0])
    status = mooring_force_into(
        x,
        fairleads_body,
        anchors,
        type_index,
        knots_x,
        knots_z,
        coefficients_h,
        coefficients_v,
        bounds,
        force,
        tensions,
        np.empty((9, 4)),
    )
    return force, tensions, status
