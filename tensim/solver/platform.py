"""The free-floating platform: Cummins equation in the time domain (docs/theory.md#platform).

    (M + A_inf) x'' + mu(t) + C x = F_exc(t) + r(t) F_drift + F_drag(t, x') - B1 x' - B2 |x'| x'
                                    - F_load

``mu`` is the radiation memory (:mod:`tensim.physics.radiation`): a state-space model
``z' = Ar z + Br x'``, ``mu = Cr z`` (default) or the convolution ``int K(t - s) x'(s) ds``;
``C`` = buoyancy restoring + weight terms; ``F_load`` = the constant ``platform.vertical_load``
(downward) standing in for the riser tensioner and mooring of a coupled run; ``F_drift`` the
optional constant mean wave drift load (``platform.mean_drift``, :mod:`tensim.physics.drift`)
under the wave ramp ``r(t)``.

:class:`~tensim.model.platform.PlatformModel` (built by :mod:`tensim.model.platform`) holds
everything the time loop needs as plain arrays so the coupled solver can add its riser,
tensioner and mooring forces in its own kernel. Integration: classic
fixed-step RK4 on ``[x, x', z]``, the excitation and fluid velocities sampled on the half-step
grid. Two implementations of the same equations: a numba kernel (:mod:`.platform_kernel`) and
a plain-numpy loop over ``BodyForce`` models (:func:`simulate_numpy`, for tests).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from tensim.case.schema import Case
from tensim.model.platform import PlatformModel, build_platform_model
from tensim.model.waves import build_wave_field
from tensim.physics.base import DOF_NAMES
from tensim.physics.excitation import SampledForce
from tensim.physics.hull_drag import DragElements, drag_force
from tensim.physics.waves import ramp_factor
from tensim.result import Result
from tensim.solver import platform_kernel as kernel

LOG = logging.getLogger(__name__)

# ----------------------------------------------------------------------------------------
# plain-numpy path: force models summed (DESIGN rule 1)
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LinearRestoring:
    """``-C x`` [N, N m]."""

    stiffness: np.ndarray

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        return -self.stiffness @ x


@dataclass(frozen=True)
class ConstantForce:
    """A constant generalised force (6,) [N, N m]."""

    value: np.ndarray

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        return self.value


@dataclass(frozen=True)
class DampingMatrices:
    """``-B1 v - B2 |v| v`` (elementwise |v|) [N, N m]."""

    linear: np.ndarray
    quadratic: np.ndarray

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        return -self.linear @ v - self.quadratic @ (np.abs(v) * v)


@dataclass(frozen=True)
class HullDrag:
    """Morison drag on the hull with the fluid velocity sampled at ``t0 + k dt``."""

    elements: DragElements
    fluid_velocity: np.ndarray
    t0: float
    dt: float
    rho: float

    def force(self, t: float, x: np.ndarray, v: np.ndarray) -> np.ndarray:
        s = (t - self.t0) / self.dt
        i = int(np.clip(np.floor(s), 0, self.fluid_velocity.shape[0] - 2))
        f = float(np.clip(s - i, 0.0, 1.0))
        u = (1 - f) * self.fluid_velocity[i] + f * self.fluid_velocity[i + 1]
        return drag_force(self.elements, u, v, self.rho)


def force_models(model: PlatformModel) -> list:
    """The platform's loads as ``BodyForce`` models (radiation excepted: it has states)."""
    half = model.dt / 2
    models: list = [
        LinearRestoring(model.stiffness),
        ConstantForce(model.constant_force),
        SampledForce(model.t0, half, model.excitation),
        DampingMatrices(model.linear_damping, model.quadratic_damping),
    ]
    if np.any(model.mean_drift):
        models.append(model.drift)
    if model.drag.size:
        models.append(HullDrag(model.drag, model.fluid_velocity, model.t0, half, model.rho))
    return models


def simulate_numpy(model: PlatformModel, n_steps: int | None = None) -> np.ndarray:
    """Displacements (n+1, 6) at every step, state-space radiation, plain numpy RK4."""
    n = model.n_steps if n_steps is None else n_steps
    models = force_models(model)
    inv = np.linalg.inv(model.inertia)
    ss = model.radiation
    dt = model.dt

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        x, v, z = y[:6], y[6:12], y[12:]
        total = sum(m.force(t, x, v) for m in models) - ss.c @ z
        return np.concatenate([v, inv @ total, ss.a @ z + ss.b @ v])

    y = np.concatenate([model.initial_offset, np.zeros(6), np.zeros(ss.n_states)])
    out = np.empty((n + 1, 6))
    out[0] = y[:6]
    for k in range(n):
        t = model.t0 + k * dt
        k1 = rhs(t, y)
        k2 = rhs(t + dt / 2, y + dt / 2 * k1)
        k3 = rhs(t + dt / 2, y + dt / 2 * k2)
        k4 = rhs(t + dt, y + dt * k3)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out[k + 1] = y[:6]
    return out


# ----------------------------------------------------------------------------------------
# run
# ----------------------------------------------------------------------------------------


def simulate(model: PlatformModel, method: str | None = None) -> np.ndarray:
    """Displacements (n+1, 6) at every step with the compiled kernel of ``method``."""
    method = method or model.radiation_method
    if method == "state_space":
        return kernel.simulate_state_space(model)
    if method == "convolution":
        return kernel.simulate_convolution(model)
    raise ValueError(f"unknown radiation method {method!r}")


def run_platform(case: Case) -> Result:
    """Free-floating run of the platform alone (``platform`` + ``waves``): a :class:`Result`.

    Channels ``surge`` ... ``yaw`` and ``wave_elevation`` (at the origin, ramp included) on
    the ``output.dt`` grid; summary statistics from every solver step after
    ``output.transient``.
    """
    model = build_platform_model(case)
    start = time.perf_counter()
    motion = simulate(model)
    wall = time.perf_counter() - start
    every = max(1, int(round(case.output.dt / model.dt)))
    t_all = model.t0 + model.dt * np.arange(model.n_steps + 1)
    t_out = t_all[::every]
    field_ = build_wave_field(
        case.waves,
        case.environment.water_depth,
        case.environment.gravity,
        case.solver.duration,
        case.solver.ramp,
        case.environment.water_density,
    )
    eta = field_.elevation(0.0, model.dt * every, t_out.size, np.zeros(1), np.zeros(1))[:, 0]
    eta = eta * np.asarray(ramp_factor(t_out, field_.ramp_duration))
    channels = {name: motion[::every, k].copy() for k, name in enumerate(DOF_NAMES)}
    channels["wave_elevation"] = eta
    window = t_all >= case.output.transient
    summary: dict[str, float | str] = {
        "case": case.name,
        "status": "ok",
        "simulated_time": float(case.solver.duration),
        "wall_time": wall,
        "realtime_factor": float(case.solver.duration / wall) if wall > 0 else math.inf,
        "radiation": model.radiation_method,
    }
    for k, name in enumerate(DOF_NAMES):
        summary[f"{name}_min"] = float(motion[window, k].min())
        summary[f"{name}_max"] = float(motion[window, k].max())
    return Result(
        name=case.name,
        time=t_out,
        channels=channels,
        summary=summary,
        metadata={"complete": True, "wall_time": wall},
    )
