"""Riser-only time loop with a driven top node (docs/validation.md#riser-and-moordyn).

The riser of :mod:`tensim.physics.riser` alone, in still water, from its static state under
the top tension ``top_tension`` [N]. The top node is

- moved **horizontally** as prescribed: ``X(t) = x_static + A r(t) sin(2 pi t / T)`` with
  the smooth ramp ``r`` of :func:`tensim.physics.waves.ramp_factor`;
- held **vertically** either by a linear spring to a fixed point (``vertical="spring"``:
  force ``top_tension - k (z - z_static)`` upward, the tensioner's linear stiffness ``k``
  [N/m] with the static tension as preload; the node carries its own mass, the tension
  ring included) or fixed at its static height (``vertical="fixed"``).

The step is the coupled solver's (:mod:`tensim.solver.coupled_kernel`): symplectic Euler,
loads at ``t_k`` from the state at ``t_k`` (axial, bending, stiffness-proportional Rayleigh
damping evaluated explicitly, submerged weight, Morison drag and added mass on the relative
velocity), interior nodes ``v += dt M^-1 f``, ``r += dt v``; the top node horizontally
to ``X(t_{k+1})`` with the velocity of that step, and vertically ``w += dt f_z / m``,
``z += dt w`` (spring) or held. The step is ``TIME_STEP_SAFETY`` times
:func:`tensim.physics.riser_statics.stable_time_step`, as in the coupled solver.

The node mass matrices ``m I + m_a (I - t t^T)`` (normal added mass) are evaluated each
step with the current node tangents ``t``. The coupled kernel keeps those of the static
shape (``frozen_mass=True`` reproduces it): as the riser tilts (about 0.05 rad at the top
for 5 m at 10 s) the normal added-mass force then keeps acting horizontally, and its axial
share is lost; against MoorDyn (which updates them) that under-reads the bottom-tension
range by about 3 % with the spring top, against 0.5 % with the update.

Outputs every step: top tension (elastic tension of the top element), bottom tension (of
the bottom element) [N] and top angle (of the top element from the vertical, positive
towards +x) [rad]. The same loop runs uncompiled (``driven_kernel.py_func``) for tests.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numba import njit

from tensim.model.time_step import SAFETY as TIME_STEP_SAFETY
from tensim.physics.riser import RiserModel, internal_forces_into
from tensim.physics.riser_hydro import hydro_loads_into, node_mass_matrices
from tensim.physics.riser_statics import riser_statics, stable_time_step

VERTICAL = 0.5 * math.pi  # axis angle of the wellhead and platform axes [rad]
CHANNELS = ("top_tension", "bottom_tension", "top_angle")  # columns of the output


@dataclass(frozen=True)
class TopMotion:
    """Prescribed horizontal top motion: amplitude [m], period [s], ramp duration [s]."""

    amplitude: float = 5.0
    period: float = 10.0
    ramp: float = 20.0

    def offset(self, t: np.ndarray | float) -> np.ndarray:
        """Horizontal displacement of the top node from its static position [m]."""
        t = np.asarray(t, dtype=float)
        return self.amplitude * _ramp_array(t, self.ramp) * np.sin(2.0 * math.pi * t / self.period)

    def velocity(self, t: np.ndarray | float) -> np.ndarray:
        """Time derivative of :meth:`offset` [m/s] (ramp derivative included)."""
        t = np.asarray(t, dtype=float)
        omega = 2.0 * math.pi / self.period
        ramp = _ramp_array(t, self.ramp)
        if self.ramp > 0.0:
            s = np.clip(t / self.ramp, 0.0, 1.0)
            ramp_rate = 30.0 * s**2 * (1.0 - s) ** 2 / self.ramp
        else:
            ramp_rate = np.zeros_like(t)
        return self.amplitude * (ramp * omega * np.cos(omega * t) + ramp_rate * np.sin(omega * t))


def _ramp_array(t: np.ndarray, duration: float) -> np.ndarray:
    """``10 s^3 - 15 s^4 + 6 s^5``, ``s = t / duration`` clipped to [0, 1] (as ramp_factor)."""
    if duration <= 0.0:
        return np.ones_like(t)
    s = np.clip(t / duration, 0.0, 1.0)
    return s**3 * (10.0 - 15.0 * s + 6.0 * s**2)


@njit(cache=True)
def _ramp(t: float, duration: float) -> float:
    """Scalar :func:`_ramp_array` (compiled)."""
    if duration <= 0.0:
        return 1.0
    s = min(max(t / duration, 0.0), 1.0)
    return s**3 * (10.0 - 15.0 * s + 6.0 * s**2)


@dataclass(frozen=True)
class DrivenRiser:
    """A riser at its static state, ready for :func:`run_driven` (SI units).

    ``x``, ``z`` [m] (N+1,) static node positions; ``tension`` [N] (N,) static element
    tensions; ``top_tension`` [N] vertical force on the top node at rest (the spring's
    preload); ``top_stiffness`` [N/m]; ``vertical``: ``"spring"`` or ``"fixed"``; ``dt`` [s].
    """

    model: RiserModel
    x: np.ndarray
    z: np.ndarray
    tension: np.ndarray
    top_tension: float
    top_stiffness: float
    vertical: Literal["spring", "fixed"]
    dt: float


@dataclass(frozen=True)
class DrivenResult:
    """Time series of a driven run: ``time`` [s] (n,), ``channels`` (n, 3) in CHANNELS order.

    ``wall_time`` [s]: the compiled loop alone; ``x``, ``z`` [m]: the final node positions.
    """

    time: np.ndarray
    channels: np.ndarray
    wall_time: float
    x: np.ndarray
    z: np.ndarray

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[:, CHANNELS.index(name)]


def driven_riser(
    model: RiserModel,
    top_tension: float,
    top_stiffness: float = 0.0,
    vertical: Literal["spring", "fixed"] = "spring",
    dt: float | None = None,
) -> DrivenRiser:
    """Statics of ``model`` under ``top_tension`` [N] and the loop's time step [s].

    ``top_stiffness`` [N/m] is the vertical spring on the top node (``vertical="spring"``);
    ``dt`` defaults to ``TIME_STEP_SAFETY * stable_time_step(model)`` and a larger one is
    refused (ValueError, with the limit).
    """
    if vertical not in ("spring", "fixed"):
        raise ValueError(f"vertical must be 'spring' or 'fixed' (got {vertical!r})")
    limit = TIME_STEP_SAFETY * stable_time_step(model)
    if dt is None:
        dt = limit
    elif not 0.0 < dt <= limit:
        raise ValueError(f"dt must be in (0, {limit:.5g}] s for this riser mesh (got {dt} s)")
    x, z, tension = riser_statics(model, top_tension, 0.0)
    return DrivenRiser(model, x, z, tension, top_tension, top_stiffness, vertical, dt)


def run_driven(
    setup: DrivenRiser,
    motion: TopMotion,
    duration: float,
    frozen_mass: bool = False,
    compiled: bool = True,
) -> DrivenResult:
    """Run the driven loop for ``duration`` [s] from the static state (module docstring).

    ``frozen_mass``: the node mass matrices of the static shape throughout, as the coupled
    kernel has them (default: updated each step with the current node tangents).
    ``compiled=False`` runs the same loop as plain Python (slow; for tests).
    """
    model = setup.model
    n_steps = int(round(duration / setup.dt))
    out = np.empty((n_steps + 1, len(CHANNELS)))
    mass = node_mass_matrices(setup.x, setup.z, model.node_mass, model.added_mass)
    inv_mass = np.linalg.inv(mass)
    rx, rz = setup.x.copy(), setup.z.copy()
    kernel = driven_kernel if compiled else driven_kernel.py_func
    started = time.perf_counter()
    kernel(
        n_steps, setup.dt, rx, rz, model.rest_length, model.axial_stiffness,
        model.axial_damping, model.bend_stiffness, model.bend_damping, frozen_mass, inv_mass,
        model.node_mass, model.added_mass, model.node_weight, model.hydro_diameter,
        model.hydro_length,
        model.drag_coefficient, model.added_mass_coefficient, model.axial_drag_coefficient,
        model.water_density, setup.vertical == "spring", setup.top_stiffness,
        setup.top_tension, motion.amplitude, 2.0 * math.pi / motion.period, motion.ramp, out,
    )  # fmt: skip
    wall = time.perf_counter() - started
    return DrivenResult(setup.dt * np.arange(n_steps + 1), out, wall, rx, rz)


@njit(cache=True)
def _observe(rx, rz, rest_length, ea, row):
    """Top tension, bottom tension [N] and top angle [rad] of the state into ``row``."""
    top = rx.size - 1
    dx0, dz0 = rx[1] - rx[0], rz[1] - rz[0]
    row[1] = ea[0] * (math.sqrt(dx0 * dx0 + dz0 * dz0) - rest_length[0]) / rest_length[0]
    dxt, dzt = rx[top] - rx[top - 1], rz[top] - rz[top - 1]
    lt = math.sqrt(dxt * dxt + dzt * dzt)
    row[0] = ea[top - 1] * (lt - rest_length[top - 1]) / rest_length[top - 1]
    row[2] = math.atan2(dxt, dzt)


@njit(cache=True)
def _element_directions(rx, rz, ux, uz):
    """Unit vector of each element into ``ux``, ``uz`` (N,)."""
    for j in range(ux.size):
        dx, dz = rx[j + 1] - rx[j], rz[j + 1] - rz[j]
        length = math.sqrt(dx * dx + dz * dz)
        ux[j], uz[j] = dx / length, dz / length


@njit(cache=True)
def _acceleration(gx, gz, tx, tz, mass, added):
    """``M^-1 g`` for ``M = m I + m_a (I - t t^T)`` (:func:`node_mass_matrices`), [m/s2].

    ``(tx, tz)`` is the node tangent up to its norm (the sum of the adjacent element unit
    vectors); ``M^-1 = (I - t t^T) / (m + m_a) + t t^T / m``.
    """
    norm = math.sqrt(tx * tx + tz * tz)
    tx, tz = tx / norm, tz / norm
    along = (gx * tx + gz * tz) * (1.0 / mass - 1.0 / (mass + added))
    return gx / (mass + added) + along * tx, gz / (mass + added) + along * tz


@njit(cache=True)
def driven_kernel(
    n_steps,
    dt,
    rx,
    rz,
    rest_length,
    ea,
    axial_damping,
    bend_stiffness,
    bend_damping,
    frozen_mass,
    inv_mass,
    node_mass,
    added_mass,
    node_weight,
    diameter,
    wet_length,
    cd,
    ca,
    cd_axial,
    rho,
    spring,
    top_stiffness,
    top_tension,
    amplitude,
    omega,
    ramp,
    out,
):
    """The driven loop (module docstring); advances ``rx``, ``rz`` in place, fills ``out``."""
    nn = rx.size
    top = nn - 1
    vx, vz = np.zeros(nn), np.zeros(nn)
    fx, fz, theta, rate = np.empty(nn), np.empty(nn), np.empty(nn), np.empty(nn)
    ux, uz = np.empty(nn - 1), np.empty(nn - 1)
    still = np.zeros((nn, 4))
    x_static, z_static = rx[top], rz[top]
    for step in range(n_steps + 1):
        _observe(rx, rz, rest_length, ea, out[step])
        if step == n_steps:
            break
        internal_forces_into(
            rx,
            rz,
            vx,
            vz,
            rest_length,
            ea,
            axial_damping,
            bend_stiffness,
            bend_damping,
            VERTICAL,
            VERTICAL,
            fx,
            fz,
            theta,
            rate,
        )
        hydro_loads_into(rx, rz, vx, vz, still, diameter, wet_length, cd, ca, cd_axial, rho, fx, fz)
        if not frozen_mass:
            _element_directions(rx, rz, ux, uz)
        for i in range(1, top):
            gx = fx[i]
            gz = fz[i] - node_weight[i]
            if frozen_mass:
                ax = inv_mass[i, 0, 0] * gx + inv_mass[i, 0, 1] * gz
                az = inv_mass[i, 1, 0] * gx + inv_mass[i, 1, 1] * gz
            else:
                ax, az = _acceleration(
                    gx, gz, ux[i - 1] + ux[i], uz[i - 1] + uz[i], node_mass[i], added_mass[i]
                )
            vx[i] += dt * ax
            vz[i] += dt * az
            rx[i] += dt * vx[i]
            rz[i] += dt * vz[i]
        t_next = (step + 1) * dt
        new_x = x_static + amplitude * _ramp(t_next, ramp) * math.sin(omega * t_next)
        vx[top] = (new_x - rx[top]) / dt
        rx[top] = new_x
        if spring:
            lift = top_tension - top_stiffness * (rz[top] - z_static)
            gz = fz[top] - node_weight[top] + lift
            vz[top] += dt * gz / node_mass[top]
            rz[top] += dt * vz[top]


# --- the same line in MoorDyn v2 (reference for the benchmark of docs/validation.md)---------


def moordyn_input(setup: DrivenRiser, dt: float, scheme: str = "RK2") -> str:
    """MoorDyn v2 input file text for the riser of ``setup`` (one line, 3-D, in the x-z plane).

    Anchor (fixed point) at the wellhead, fairlead a coupled point at the static top. The
    line type: ``Diam`` = the riser's outer diameter (MoorDyn's buoyancy, drag and added
    mass diameter; tensim buoys the same outer volume, the contents being in the mass),
    ``Mass/m`` = steel + contents [kg/m], ``EA`` [N], ``BA = beta EA`` [N s] (MoorDyn's
    internal damping acts on the strain rate: the stiffness-proportional dashpot
    ``beta EA / l0`` on each element's stretching rate), ``EI`` [N m2], ``Cd``, ``Ca``,
    ``CdAx`` (on the perimeter, as tensim's skin friction) and ``CaAx = 0`` (tensim has no
    axial added mass). Options: gravity and water density of the model, ``dtM = dt`` [s],
    the time scheme ``scheme``, no output files. Requires a uniform mesh without modules.
    """
    model = setup.model
    uniform = (
        np.ptp(model.rest_length) <= 1e-9 * model.rest_length[0]
        and np.ptp(model.mass_per_length) == 0.0
        and np.ptp(model.hydro_diameter) == 0.0
    )
    if not uniform:
        raise ValueError("the MoorDyn line needs a uniform riser (grading: uniform, no modules)")
    if model.flex_lower != 0.0 or model.flex_upper != 0.0:
        raise ValueError("MoorDyn line ends are pinned: the flex joints must be pinned (0)")
    top = setup.x.size - 1
    return "\n".join(
        [
            "--------------------- MoorDyn Input File ------------------------------------",
            "tensim riser (bench/riser_driven.py)",
            "---------------------- LINE TYPES ----------------------------------------------",
            "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx",
            "(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)",
            f"riser {model.outer_diameter!r} {float(model.mass_per_length[0])!r} "
            f"{float(model.axial_stiffness[0])!r} "
            f"{model.rayleigh_beta * float(model.axial_stiffness[0])!r} "
            f"{model.bending_stiffness!r} {model.drag_coefficient!r} "
            f"{model.added_mass_coefficient!r} {model.axial_drag_coefficient!r} 0.0",
            "---------------------- POINTS --------------------------------------------------",
            "ID Attachment X Y Z Mass Volume CdA Ca",
            "(#) (word/ID) (m) (m) (m) (kg) (m^3) (m^2) (-)",
            f"1 Fixed {float(setup.x[0])!r} 0.0 {float(setup.z[0])!r} 0 0 0 0",
            f"2 Coupled {float(setup.x[top])!r} 0.0 {float(setup.z[top])!r} 0 0 0 0",
            "---------------------- LINES ---------------------------------------------------",
            "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs",
            "(#) (name) (ID) (ID) (m) (-) (-)",
            f"1 riser 1 2 {float(model.arc_length[-1])!r} {model.n_elements} -",
            "---------------------- OPTIONS -------------------------------------------------",
            "0 writeLog",
            f"{scheme} tScheme",
            f"{dt!r} dtM",
            f"{model.gravity!r} g",
            f"{model.water_density!r} rho",
            f"{-float(setup.z[0])!r} WtrDpth",
            "1e9 dtOut",
            "1 disableOutput",
            "---------------------- OUTPUTS -------------------------------------------------",
            "---------------------- need this line ------------------------------------------",
            "",
        ]
    )


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Send the process's standard output (MoorDyn's C++ banner and log) to /dev/null."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1)
        try:
            yield
        finally:
            os.dup2(saved, 1)
            os.close(saved)


def run_moordyn(
    setup: DrivenRiser,
    motion: TopMotion,
    duration: float,
    dt: float | None = None,
    scheme: str = "RK2",
) -> tuple[DrivenResult, float]:
    """The driven run of :func:`run_driven` with the line in MoorDyn v2 (``moordyn`` package).

    One MoorDyn step of ``dt`` [s] (default ``setup.dt``) per coupling call. The fairlead
    (coupled point) moves horizontally from ``X(t_k)`` to ``X(t_{k+1})`` over the step
    (velocity ``(X_{k+1} - X_k) / dt``, as tensim's top node); vertically it is held, or
    (``spring``) is the top node's vertical degree of freedom integrated here with MoorDyn's
    fairlead force ``f_z`` (the line end node's tension, half-segment weight and loads):
    ``z_{k+1} = z_k + dt w_k``, ``w_{k+1} = w_k + dt (lift(z_{k+1}) + f_z - m_ring g) / m``
    with ``m`` the ring mass plus MoorDyn's end-node mass (tensim's top node mass). The
    initial state is MoorDyn's own static solution with the fairlead at tensim's static top.
    Observables are computed from the node positions as in tensim. Returns the result
    (``wall_time``: the whole loop) and the time spent inside ``moordyn.Step`` [s].
    """
    import tempfile
    from pathlib import Path

    import moordyn

    model = setup.model
    dt = setup.dt if dt is None else dt
    n_steps = int(round(duration / dt))
    top = setup.x.size - 1
    x_static, z_static = float(setup.x[top]), float(setup.z[top])
    times = dt * np.arange(n_steps + 1)
    x_top = x_static + motion.offset(times)
    out = np.empty((n_steps + 1, len(CHANNELS)))
    ea, l0 = float(model.axial_stiffness[0]), float(model.rest_length[0])
    ring_weight = model.top_mass * model.gravity
    with tempfile.TemporaryDirectory(prefix="tensim-moordyn-") as folder:
        path = Path(folder) / "riser.txt"
        path.write_text(moordyn_input(setup, dt, scheme))
        with _quiet_stdout():
            system = moordyn.Create(str(path))
            status = moordyn.Init(system, [x_static, 0.0, z_static], [0.0, 0.0, 0.0])
        try:
            if status != 0:
                raise RuntimeError(f"MoorDyn initialisation failed (error code {status})")
            line = moordyn.GetLine(system, 1)
            point = moordyn.GetPoint(system, 2)
            mass = model.top_mass + moordyn.GetPointM(point)[2][2]
            node = moordyn.GetLineNodePos

            def observe(row: np.ndarray) -> None:
                a, b = node(line, top - 1), node(line, top)
                c, d = node(line, 0), node(line, 1)
                row[0] = ea * (math.dist(a, b) - l0) / l0
                row[1] = ea * (math.dist(c, d) - l0) / l0
                row[2] = math.atan2(b[0] - a[0], b[2] - a[2])

            observe(out[0])
            z, w = z_static, 0.0
            spring = setup.vertical == "spring"
            in_step = 0.0
            started = time.perf_counter()
            for k in range(n_steps):
                u = (x_top[k + 1] - x_top[k]) / dt
                begin = time.perf_counter()
                force = moordyn.Step(system, [x_top[k], 0.0, z], [u, 0.0, w], times[k], dt)
                in_step += time.perf_counter() - begin
                if spring:
                    z += dt * w
                    lift = setup.top_tension - setup.top_stiffness * (z - z_static)
                    w += dt * (lift + force[2] - ring_weight) / mass
                observe(out[k + 1])
            wall = time.perf_counter() - started
            x_end = np.array([node(line, i)[0] for i in range(top + 1)])
            z_end = np.array([node(line, i)[2] for i in range(top + 1)])
        finally:
            moordyn.Close(system)
    return DrivenResult(times, out, wall, x_end, z_end), in_step
