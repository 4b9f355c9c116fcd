"""Lumped-mass finite-element model of a top-tensioned riser in the wave plane
(docs/theory.md#riser).

Geometry: ``N`` elements, nodes ``0..N`` from the wellhead (node 0, fixed) to the tension
ring (node N), coordinates ``x`` (horizontal, along the wave heading) and ``z`` (up), SI
units. Arrays are per node ``(N+1,)`` or per element ``(N,)``; a 3-D version would add a
``y`` array and a second bending plane.

Internal forces (all in :func:`internal_forces`, compiled with numba):

- **axial**: element ``j`` is a spring on the actual node distance ``l_j`` (large rotations
  exact) carrying the effective tension ``T_j = EA / l0_j [(l_j - l0_j) + beta dl_j/dt]``
  (the strain is taken from the effective tension: the pressure-induced strain, about
  7e-5 at the wellhead, is neglected);
- **bending**: a rotational spring at each interior node, ``M_i = EI / l*_i theta_i``
  with ``theta_i = phi_i - phi_{i-1}`` the turning angle between adjacent elements and
  ``l*_i = (l0_{i-1} + l0_i) / 2`` (curvature ``theta_i / l*_i``; energy
  ``sum 1/2 (EI/l*) theta^2``); flex joints are the same springs between the end
  elements and the wellhead / platform axes, stiffness ``k_lower``, ``k_upper``
  (0: pinned);
- **structural damping**: Rayleigh, stiffness-proportional on the material stiffness
  (``C = beta K``, ``beta = 2 zeta / omega_1`` at the first axial mode): a dashpot
  ``beta EA / l0`` on each element's stretching rate and ``beta EI / l*`` on each turning
  rate.

External loads: submerged weight per node (pipe + contents + modules in air, minus the
displaced water of its wetted part), Morison loads (:mod:`tensim.physics.riser_hydro`) with
the normal added mass kept on the left side; end tangents and flex-joint angles in
:mod:`tensim.physics.riser_angles`. The model of a case's riser section is built by
:func:`tensim.model.riser.build_riser`. Masses are lumped: each node carries half of each adjacent
element (steel + internal fluid, which moves with the pipe, + modules); the top node also
carries the tension ring ``top_mass``. In the lateral direction the integrators add the
higher-order coupling ``mass_coupling`` (:data:`CONSISTENT_SHARE` of the consistent mass,
docs/theory.md#lateral-mass): the average of the lumped and consistent mass matrices, whose
string-wave dispersion error is fourth order in the element length instead of second.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from tensim.jit import compiled_entry, compiled_helper

# Graded mesh (docs/theory.md#lumped-mass-model): element size ``f(s)`` times the middle
# elements', ``f = min(1, a_t + d_t / G_t, a_b + d_b / G_b)`` with ``d`` the distance beyond
# each end's fine zone.
TOP_FINE_ZONE = 15.0  # [m] below the ring: the bending moment's peak, ~3 sqrt(EI/T) down
TOP_FINEST = 1.0 / 16.0  # [-] size of the top elements over the middle ones
TOP_TAPER = 120.0  # [m] G_t: the size grows by the middle size per G_t (~17 % per element)
BOTTOM_FINE_ZONE = 20.0  # [m] above the lower flex joint
BOTTOM_FINEST = 0.25  # [-]
BOTTOM_TAPER = 120.0  # [m]
#: Share of the consistent mass in the lateral mass matrix, ``M = (1 - a) M_lumped + a
#: M_consistent`` [-]: 1/2 cancels the second-order dispersion error of either alone
#: (docs/theory.md#lateral-mass).
CONSISTENT_SHARE = 0.5


@dataclass(frozen=True)
class RiserModel:
    """Parameters of the lumped-mass riser (SI units); arrays per node or per element.

    Node rest positions are along the vertical from the wellhead, unstretched.
    ``bend_stiffness[i]`` [N m/rad] is the rotational spring at node i (``EI / l*`` inside,
    the flex joints at 0 and N); ``axial_damping`` [N s/m] per element and
    ``bend_damping`` [N m s/rad] per node are the Rayleigh dashpots.
    """

    node_x: np.ndarray  # (N+1,) rest x [m]
    node_z: np.ndarray  # (N+1,) rest z [m]
    arc_length: np.ndarray  # (N+1,) unstretched distance from the wellhead [m]
    rest_length: np.ndarray  # (N,) l0 [m]
    axial_stiffness: np.ndarray  # (N,) EA [N]
    bending_stiffness: float  # EI [N m2]
    bend_stiffness: np.ndarray  # (N+1,) rotational springs [N m/rad]
    axial_damping: np.ndarray  # (N,) [N s/m]
    bend_damping: np.ndarray  # (N+1,) [N m s/rad]
    mass_per_length: np.ndarray  # (N,) steel + contents + modules [kg/m]
    node_mass: np.ndarray  # (N+1,) lumped structural + contents (+ ring at the top) [kg]
    added_mass: np.ndarray  # (N+1,) normal added mass, wetted part [kg]
    mass_coupling: np.ndarray  # (N,) lateral coupling b_j of element j's two nodes [kg]
    hydro_diameter: np.ndarray  # (N+1,) Morison diameter (modules where fitted) [m]
    hydro_length: np.ndarray  # (N+1,) wetted length lumped at the node [m]
    node_weight: np.ndarray  # (N+1,) submerged weight, downward positive [N]
    drag_coefficient: float  # Cd normal [-]
    added_mass_coefficient: float  # Ca normal [-]
    axial_drag_coefficient: float  # skin friction on the perimeter [-]
    flex_lower: float  # [N m/rad]
    flex_upper: float  # [N m/rad]
    rayleigh_beta: float  # [s]
    top_mass: float  # [kg]
    inner_diameter: float  # [m]
    outer_diameter: float  # [m]
    water_density: float  # [kg/m3]
    internal_fluid_density: float  # [kg/m3]
    gravity: float  # [m/s2]

    @property
    def n_elements(self) -> int:
        return int(self.rest_length.size)

    @property
    def steel_area(self) -> float:
        """Wall area ``pi/4 (D^2 - d^2)`` [m2]."""
        return math.pi / 4.0 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def total_submerged_weight(self) -> float:
        """Sum of node weights (ring included) [N]."""
        return float(self.node_weight.sum())


def element_lengths(length: float, n_elements: int, grading: str) -> np.ndarray:
    """Unstretched element lengths [m] from the wellhead up, summing to ``length``.

    ``uniform``: equal. ``graded``: element size proportional to ``f(s) = min(1, a_t +
    d_t / G_t, a_b + d_b / G_b)`` (node density ``1 / f``), ``d_t`` the distance below the
    ring beyond ``TOP_FINE_ZONE``, ``d_b`` above the wellhead beyond ``BOTTOM_FINE_ZONE``:
    the finest elements (``a_t`` = ``TOP_FINEST`` of the middle size) in the top zone, where
    the bending moment peaks inside the boundary layer ``sqrt(EI/T)`` below the pinned flex
    joint, sizes growing steadily (neighbours within 20 %) to the middle size, which
    resolves the lateral string waves (docs/theory.md#lumped-mass-model).
    """
    if grading == "uniform":
        return np.full(n_elements, length / n_elements)
    s = np.linspace(0.0, length, 30001)
    from_top = np.maximum(length - s - TOP_FINE_ZONE, 0.0)
    from_bottom = np.maximum(s - BOTTOM_FINE_ZONE, 0.0)
    size = np.minimum(
        1.0,
        np.minimum(TOP_FINEST + from_top / TOP_TAPER, BOTTOM_FINEST + from_bottom / BOTTOM_TAPER),
    )
    density = 1.0 / size
    cumulative = np.concatenate([[0.0], np.cumsum(0.5 * (density[1:] + density[:-1]) * np.diff(s))])
    targets = np.linspace(0.0, cumulative[-1], n_elements + 1)
    nodes = np.interp(targets, cumulative, s)
    nodes[0], nodes[-1] = 0.0, length
    return np.diff(nodes)


def wet_interval(z_a: float, z_b: float, water_level: float) -> tuple[float, float]:
    """Wetted part ``[t0, t1]`` of a straight element from height ``z_a`` (``t = 0``) to
    ``z_b`` (``t = 1``) [m] below ``water_level`` [m]; ``t0 = t1`` when it is dry."""
    if z_a <= water_level and z_b <= water_level:
        return 0.0, 1.0
    if z_a > water_level and z_b > water_level:
        return 0.0, 0.0
    crossing = (water_level - z_a) / (z_b - z_a)
    return (0.0, crossing) if z_a <= water_level else (crossing, 1.0)


def wet_shares(z: np.ndarray, water_level: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Shares of each element's wetted part [-] taken by its lower and upper node, (N,) x 2.

    The linear shape functions ``1 - t`` and ``t`` integrated over the wetted part
    ``[t0, t1]`` (:func:`wet_interval`): ``(t1 - t0) - (t1^2 - t0^2) / 2`` and
    ``(t1^2 - t0^2) / 2`` (docs/theory.md#hydrodynamic-loads); a wholly wet element gives
    1/2 to each node, and the two sum to the wetted fraction.
    """
    lower = np.zeros(z.size - 1)
    upper = np.zeros(z.size - 1)
    for j in range(z.size - 1):
        t0, t1 = wet_interval(float(z[j]), float(z[j + 1]), water_level)
        upper[j] = 0.5 * (t1 * t1 - t0 * t0)
        lower[j] = (t1 - t0) - upper[j]
    return lower, upper


def wetted(
    model: RiserModel,
    z: np.ndarray,
    element_diameter: np.ndarray | None = None,
    water_level: float = 0.0,
) -> RiserModel:
    """The model with weights, added mass and Morison lengths for node heights ``z`` [m].

    Element ``j`` in air weighs ``m_j g l0_j``, half on each node. Its wetted part (of the
    straight element below ``water_level``) is buoyed by ``rho_w g pi/4 D_j^2`` per metre and
    carries the added mass ``Ca rho_w pi/4 D_j^2`` per metre and the Morison loads; these go
    to its two nodes by the linear shape functions (:func:`wet_shares`), so an element that
    pierces the surface loads the node below it more than the dry node above
    (docs/theory.md#hydrodynamic-loads). The top node also weighs the ring, ``top_mass g``.
    """
    lengths = model.rest_length
    if element_diameter is None:
        element_diameter = _element_diameter(model)
    lower, upper = wet_shares(z, water_level)
    displaced = model.water_density * math.pi / 4.0 * element_diameter**2 * lengths
    displaced_at_nodes = _lump_shares(displaced, lower, upper)
    weight = _lump(model.mass_per_length * lengths * model.gravity)
    weight -= displaced_at_nodes * model.gravity
    weight[-1] += model.top_mass * model.gravity
    lateral = model.mass_per_length * lengths + model.added_mass_coefficient * displaced * (
        lower + upper
    )
    return replace(
        model,
        node_weight=weight,
        added_mass=model.added_mass_coefficient * displaced_at_nodes,
        mass_coupling=lateral_mass_coupling(lateral),
        hydro_length=_lump_shares(lengths, lower, upper),
    )


def lateral_mass_coupling(element_mass: np.ndarray) -> np.ndarray:
    """Coupling ``b_j = a m_j / 6`` [kg] of each element's lateral mass ``m_j`` [kg] (N,)
    (steel, contents, modules and the wetted part's normal added mass).

    Element ``j``'s lateral mass matrix ``(1 - a) (m_j / 2) I + a (m_j / 6) [[2, 1], [1, 2]]``
    (``a`` = :data:`CONSISTENT_SHARE`) is the lumped ``(m_j / 2) I`` plus ``b_j [[-1, 1],
    [1, -1]]``: the integrators add ``b_j`` between the two nodes and take it from both
    diagonals, so each node's total (the lumped mass) is unchanged
    (docs/theory.md#lateral-mass).
    """
    return CONSISTENT_SHARE * np.asarray(element_mass, dtype=float) / 6.0


def lateral_mass_floor(model: RiserModel) -> np.ndarray:
    """Lower bound of the lateral mass matrix's eigenvalues row by row [kg], (N+1,)
    (Gershgorin): ``m_i + m_a,i - 2 (b_{i-1} + b_i)``, about 2/3 of the lumped lateral mass
    (the highest mode's). For the explicit stability bounds of the lateral modes."""
    floor = model.node_mass + model.added_mass
    floor[:-1] -= 2.0 * model.mass_coupling
    floor[1:] -= 2.0 * model.mass_coupling
    return floor


def _lump_shares(per_element: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """``lower`` share of each element's quantity to its lower node, ``upper`` to its upper."""
    out = np.zeros(per_element.size + 1)
    out[:-1] += lower * per_element
    out[1:] += upper * per_element
    return out


def _element_diameter(model: RiserModel) -> np.ndarray:
    """Element Morison diameters recovered from the node values (modules where fitted)."""
    d = model.hydro_diameter
    return np.maximum(d[:-1], d[1:]) if d.size > 1 else d


def _lump(per_element: np.ndarray) -> np.ndarray:
    """Half of each element's quantity to each of its two nodes."""
    out = np.zeros(per_element.size + 1)
    out[:-1] += 0.5 * per_element
    out[1:] += 0.5 * per_element
    return out


def _lump_mean(per_element: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Length-weighted mean of a per-element quantity at the nodes."""
    return _lump(per_element * lengths) / _lump(lengths)


def axial_bar_mode(
    ea: float, mass_per_length: float, length: float, top_mass: float, top_stiffness: float
) -> tuple[float, float]:
    """First axial mode of a bar fixed at the bottom: (w [rad/s], riser energy share [-]).

    Top: a mass ``M`` [kg] on a spring ``k_t`` [N/m] to ground. With ``u = sin(b x)``,
    ``b = w sqrt(mu / EA)``: ``EA b cos(b L) = (M w^2 - k_t) sin(b L)``; the first root lies
    in ``b L`` in (0, pi): the first sign change on a grid, then bisection. The share is
    ``EA int u'^2 / (EA int u'^2 + k_t u(L)^2)``, ``int_0^L u'^2 = b^2 (L/2 + sin(2bL)/(4b))``.
    """
    speed = math.sqrt(ea / mass_per_length)

    def residual(bl: float) -> float:
        omega = bl / length * speed
        spring = top_mass * omega**2 - top_stiffness
        return ea * bl / length * math.cos(bl) - spring * math.sin(bl)

    grid = np.linspace(1e-9, math.pi - 1e-9, 2001)
    values = np.array([residual(bl) for bl in grid])
    first = int(np.flatnonzero(np.sign(values[1:]) != np.sign(values[:-1]))[0])
    low, high = float(grid[first]), float(grid[first + 1])
    for _ in range(100):
        mid = 0.5 * (low + high)
        if residual(low) * residual(mid) <= 0.0:
            high = mid
        else:
            low = mid
    bl = 0.5 * (low + high)
    b = bl / length
    bar = ea * b * b * (0.5 * length + math.sin(2.0 * bl) / (4.0 * b))
    return b * speed, bar / (bar + top_stiffness * math.sin(bl) ** 2)


# --- compiled kernels for the time loop ------------------------------------------------


@compiled_helper
def _wrap(angle: float) -> float:
    """Angle wrapped to [-pi, pi) [rad]."""
    while angle >= math.pi:
        angle -= 2.0 * math.pi
    while angle < -math.pi:
        angle += 2.0 * math.pi
    return angle


@compiled_helper
def _turn(cross: float, dot: float) -> float:
    """``atan2(cross, dot)`` [rad]: the angle from one element to the next. For ``|cross| <=
    0.1 dot`` (a turn under 5.7 deg, every interior node of a riser) by the series of
    ``atan(r)``, ``r = cross / dot``, to ``r^15`` (the first term left out, ``r^17 / 17``, is
    below 1e-18 of ``r``), which is several times faster than ``atan2``."""
    if dot > 0.0 and abs(cross) <= 0.1 * dot:
        r = cross / dot
        q = r * r
        series = 1.0 / 13.0 - q / 15.0
        series = 1.0 / 11.0 - q * series
        series = 1.0 / 9.0 - q * series
        series = 1.0 / 7.0 - q * series
        series = 1.0 / 5.0 - q * series
        series = 1.0 / 3.0 - q * series
        return r * (1.0 - q * series)
    return math.atan2(cross, dot)


@compiled_helper
def turning_angles_into(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    bottom_axis: float,
    top_axis: float,
    theta: np.ndarray,
    rate: np.ndarray,
) -> None:
    """:func:`turning_angles` written into ``theta`` and ``rate`` (N+1,) (no allocation).

    Interior nodes: ``theta_i = atan2(d_{i-1} x d_i, d_{i-1} . d_i)`` of the element vectors
    ``d`` (:func:`_turn`), equal to ``phi_i - phi_{i-1}`` wrapped; the ends against the axes.
    """
    n = x.size - 1
    last_dx, last_dz, last_rate = 0.0, 0.0, 0.0
    for j in range(n + 1):
        if j < n:
            dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
            dvx, dvz = vx[j + 1] - vx[j], vz[j + 1] - vz[j]
            phi_rate = (dx * dvz - dz * dvx) / (dx * dx + dz * dz)
        else:
            dx, dz, phi_rate = 0.0, 0.0, 0.0
        if j == 0:
            theta[j] = _wrap(math.atan2(dz, dx) - bottom_axis)
        elif j == n:
            theta[j] = _wrap(top_axis - math.atan2(last_dz, last_dx))
        else:
            theta[j] = _turn(last_dx * dz - last_dz * dx, last_dx * dx + last_dz * dz)
        rate[j] = phi_rate - last_rate
        last_dx, last_dz, last_rate = dx, dz, phi_rate


@compiled_helper
def turning_angles(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    bottom_axis: float,
    top_axis: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Turning angles ``theta_i = phi_i - phi_{i-1}`` [rad] and their rates [rad/s], (N+1,).

    ``phi_j = atan2(dz_j, dx_j)`` is the angle of element j from +x; ``phi_{-1}`` is the
    wellhead axis ``bottom_axis`` and ``phi_N`` the platform axis ``top_axis`` [rad]
    (``pi/2``: vertical), so ``theta_0`` and ``theta_N`` are the flex-joint angles.
    """
    theta = np.empty(x.size)
    rate = np.empty(x.size)
    turning_angles_into(x, z, vx, vz, bottom_axis, top_axis, theta, rate)
    return theta, rate


@compiled_helper
def axial_forces_into(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    rest_length: np.ndarray,
    ea: np.ndarray,
    axial_damping: np.ndarray,
    fx: np.ndarray,
    fz: np.ndarray,
    tangent_x: np.ndarray,
    tangent_z: np.ndarray,
    length: np.ndarray,
    tension: np.ndarray,
) -> None:
    """Axial element forces added into ``fx``, ``fz`` (N+1,) [N].

    ``T_j = EA_j (l_j - l0_j) / l0_j + c_j dl_j/dt`` along the unit tangent ``t_j``:
    ``+T_j t_j`` on node j, ``-T_j t_j`` on node j+1. Leaves each element's tangent,
    length [m] and effective tension [N] in the (N,) work arrays.
    """
    for j in range(x.size - 1):
        dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
        l_j = math.sqrt(dx * dx + dz * dz)
        tx, tz = dx / l_j, dz / l_j
        stretch_rate = (vx[j + 1] - vx[j]) * tx + (vz[j + 1] - vz[j]) * tz
        t_j = axial_tension(ea[j], rest_length[j], axial_damping[j], l_j, stretch_rate)
        tangent_x[j], tangent_z[j], length[j], tension[j] = tx, tz, l_j, t_j
        fx[j] += t_j * tx
        fz[j] += t_j * tz
        fx[j + 1] -= t_j * tx
        fz[j + 1] -= t_j * tz


@compiled_helper
def bending_forces_into(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    bend_stiffness: np.ndarray,
    bend_damping: np.ndarray,
    bottom_axis: float,
    top_axis: float,
    fx: np.ndarray,
    fz: np.ndarray,
    theta: np.ndarray,
    rate: np.ndarray,
) -> None:
    """Bending-spring and bending-dashpot node forces added into ``fx``, ``fz`` (N+1,) [N].

    Moments ``M_i = k_i theta_i + c_i dtheta_i/dt`` (:func:`turning_angles`); with
    ``Q_j = M_{j+1} - M_j`` the generalised force on element angle ``phi_j``
    (``-dU/dphi_j``) and ``dphi_j/dr_{j+1} = (-dz_j, dx_j) / l_j^2 = -dphi_j/dr_j``.
    ``theta``, ``rate`` (N+1,) are left holding the turning angles and their rates.
    """
    turning_angles_into(x, z, vx, vz, bottom_axis, top_axis, theta, rate)
    for j in range(x.size - 1):
        dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
        l2 = dx * dx + dz * dz
        q = (bend_stiffness[j + 1] * theta[j + 1] + bend_damping[j + 1] * rate[j + 1]) - (
            bend_stiffness[j] * theta[j] + bend_damping[j] * rate[j]
        )
        gx, gz = -dz / l2 * q, dx / l2 * q
        fx[j] -= gx
        fz[j] -= gz
        fx[j + 1] += gx
        fz[j + 1] += gz


@compiled_helper
def internal_forces_into(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    rest_length: np.ndarray,
    ea: np.ndarray,
    axial_damping: np.ndarray,
    bend_stiffness: np.ndarray,
    bend_damping: np.ndarray,
    bottom_axis: float,
    top_axis: float,
    fx: np.ndarray,
    fz: np.ndarray,
    theta: np.ndarray,
    rate: np.ndarray,
) -> None:
    """:func:`internal_forces` written into ``fx``, ``fz`` (N+1,); ``theta``, ``rate`` are
    work arrays (N+1,) left holding the turning angles and rates (no allocation)."""
    n = x.size - 1
    for i in range(n + 1):
        fx[i] = 0.0
        fz[i] = 0.0
    work = np.empty((4, n))
    axial_forces_into(
        x, z, vx, vz, rest_length, ea, axial_damping, fx, fz, work[0], work[1], work[2], work[3]
    )
    bending_forces_into(
        x, z, vx, vz, bend_stiffness, bend_damping, bottom_axis, top_axis, fx, fz, theta, rate
    )


@compiled_entry
def internal_forces(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    rest_length: np.ndarray,
    ea: np.ndarray,
    axial_damping: np.ndarray,
    bend_stiffness: np.ndarray,
    bend_damping: np.ndarray,
    bottom_axis: float,
    top_axis: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Node forces [N] from axial springs, bending springs and structural damping, (N+1,) x 2.

    Axial: ``T_j = EA_j (l_j - l0_j) / l0_j + c_j dl_j/dt`` along the unit vector ``t_j``:
    ``+T_j t_j`` on node j, ``-T_j t_j`` on node j+1. Bending: moments
    ``M_i = k_i theta_i + c_i dtheta_i/dt`` (:func:`turning_angles`); with
    ``Q_j = M_{j+1} - M_j`` the generalised force on element angle ``phi_j``
    (``-dU/dphi_j``) and ``dphi_j/dr_{j+1} = (-dz_j, dx_j) / l_j^2 = -dphi_j/dr_j``.
    Positions x, z [m], velocities vx, vz [m/s]; axes [rad] as in :func:`turning_angles`.
    """
    m = x.size
    fx, fz, theta, rate = np.empty(m), np.empty(m), np.empty(m), np.empty(m)
    internal_forces_into(
        x,
        z,
        vx,
        vz,
        rest_length,
        ea,
        axial_damping,
        bend_stiffness,
        bend_damping,
        bottom_axis,
        top_axis,
        fx,
        fz,
        theta,
        rate,
    )
    return fx, fz


@compiled_entry
def element_tension(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    rest_length: np.ndarray,
    ea: np.ndarray,
    axial_damping: np.ndarray,
) -> np.ndarray:
    """Effective tension of each element [N], (N,): :func:`tension_of_element`."""
    n = x.size - 1
    out = np.empty(n)
    for j in range(n):
        out[j] = tension_of_element(x, z, vx, vz, rest_length, ea, axial_damping, j)
    return out


@compiled_helper
def tension_of_element(
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    rest_length: np.ndarray,
    ea: np.ndarray,
    axial_damping: np.ndarray,
    j: int,
) -> float:
    """Effective tension of element ``j`` [N]: ``EA (l - l0)/l0 + c dl/dt``."""
    dx, dz = x[j + 1] - x[j], z[j + 1] - z[j]
    length = math.sqrt(dx * dx + dz * dz)
    rate = ((vx[j + 1] - vx[j]) * dx + (vz[j + 1] - vz[j]) * dz) / length
    return axial_tension(ea[j], rest_length[j], axial_damping[j], length, rate)


@compiled_helper
def axial_tension(
    ea: float, rest_length: float, damping: float, length: float, stretch_rate: float
) -> float:
    """Effective tension of one element [N]: ``EA (l - l0) / l0 + c dl/dt`` (length [m],
    stretch rate [m/s])."""
    return ea * (length - rest_length) / rest_length + damping * stretch_rate


@compiled_helper
def bending_moment(
    x: np.ndarray,
    z: np.ndarray,
    bend_stiffness: np.ndarray,
    bottom_axis: float,
    top_axis: float,
) -> np.ndarray:
    """Elastic bending moment at each node [N m], (N+1,): ``k_i theta_i``.

    Inside: ``EI kappa_i`` with the curvature ``kappa_i = theta_i / l*_i``; at the ends, the
    flex-joint moments (0 when pinned).
    """
    zero = np.zeros(x.size)
    theta, _ = turning_angles(x, z, zero, zero, bottom_axis, top_axis)
    return bend_stiffness * theta


def riser_internal_forces(
    model: RiserModel,
    x: np.ndarray,
    z: np.ndarray,
    vx: np.ndarray,
    vz: np.ndarray,
    bottom_axis: float = math.pi / 2,
    top_axis: float = math.pi / 2,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`internal_forces` with the model's arrays (axes vertical by default)."""
    return internal_forces(
        x,
        z,
        vx,
        vz,
        model.rest_length,
        model.axial_stiffness,
        model.axial_damping,
        model.bend_stiffness,
        model.bend_damping,
        bottom_axis,
        top_axis,
    )
