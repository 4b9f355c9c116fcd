"""The platform of a case: every array of its equation of motion (docs/theory.md#platform).

:func:`build_platform_model` reads the hydrodynamic database (:mod:`tensim.io.hydro_db`), sets
the mass properties so the hull floats at its draft, samples the wave excitation and the
fluid velocity at the hull's drag members on the half-step grid, and fits the radiation
state-space model; the result is a :class:`PlatformModel` of plain arrays that the platform
and coupled time loops read (:mod:`tensim.solver.platform`).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import numpy.typing as npt

from tensim.case.platform_schema import HullSection, PlatformSection
from tensim.case.schema import Case
from tensim.errors import CaseError
from tensim.io.hydro_db import load_any
from tensim.model.time_step import fixed_time_step
from tensim.model.waves import build_wave_field
from tensim.physics.drift import MeanDrift, mean_drift_force
from tensim.physics.excitation import excitation_series
from tensim.physics.hull import HullGeometry
from tensim.physics.hull_drag import DragElements, hull_drag_elements
from tensim.physics.hull_mass import MassProperties, balanced_mass
from tensim.physics.hydro import HydroDatabase
from tensim.physics.radiation import RadiationStateSpace, fit_state_space, impulse_response
from tensim.physics.waves import WaveField
from tensim.physics.waves_tables import sampled_kinematics

LOG = logging.getLogger(__name__)

#: K(t) for the convolution path is sampled at this fraction of the solver step.
KERNEL_SAMPLES_PER_STEP = 2


def hull_geometry(hull: HullSection) -> HullGeometry:
    """The :class:`HullGeometry` of a case's ``platform.hull`` section."""
    length, width, corner = hull.columns.plan()
    p = hull.pontoons
    return HullGeometry(
        draft=hull.draft,
        pontoon_length=p.length,
        pontoon_width=p.width,
        pontoon_height=p.height,
        pontoon_spacing=p.spacing,
        pontoon_end_radius=p.end_radius,
        column_length=length,
        column_width=width,
        column_corner_radius=corner,
        column_spacing_x=hull.columns.spacing_x,
    )


@dataclass(frozen=True)
class PlatformModel:
    """Arrays of the platform's equation of motion (module docstring), SI, about the origin.

    ``excitation`` (2n+1, 6) and ``fluid_velocity`` (2n+1, n_drag, 3) are sampled at
    ``t0 + k dt / 2`` (ramp included) for a run of ``n_steps`` steps of ``dt`` [s]; the
    fluid velocity holds the components the drag law reads (zeros in the others).
    ``kernel`` (nk, 6, 6) is K(t) at ``k dt / 2`` over the radiation memory (convolution).
    ``mean_drift`` (6,) [N, N m]: the constant mean drift load (zeros unless
    ``platform.mean_drift``), applied under the wave ramp of ``ramp_duration`` [s]; it is not
    part of ``excitation`` (first order only): :meth:`wave_load` is their sum.
    """

    mass_matrix: np.ndarray
    added_mass_infinite: np.ndarray
    stiffness: np.ndarray
    mass: float
    buoyancy: float
    static_vertical_load: float
    radiation: RadiationStateSpace
    radiation_method: str
    kernel: np.ndarray
    linear_damping: np.ndarray
    quadratic_damping: np.ndarray
    drag: DragElements
    dt: float
    n_steps: int
    t0: float
    excitation: np.ndarray
    fluid_velocity: np.ndarray
    rho: float
    initial_offset: np.ndarray
    database: HydroDatabase = field(repr=False)
    mean_drift: np.ndarray = field(default_factory=lambda: np.zeros(6))
    ramp_duration: float = 0.0

    @property
    def drift(self) -> MeanDrift:
        """The mean drift load as a ``BodyForce`` (:class:`~tensim.physics.drift.MeanDrift`)."""
        return MeanDrift(self.mean_drift, self.ramp_duration)

    def wave_load(self) -> np.ndarray:
        """``excitation`` plus ``r(t) F_drift`` (2n+1, 6) [N, N m] on the same half-step grid.

        The excitation array itself when there is no drift load (no copy).
        """
        if not np.any(self.mean_drift):
            return self.excitation
        n = self.excitation.shape[0]
        return self.excitation + self.drift.series(self.t0, self.dt / 2, n)

    @property
    def inertia(self) -> np.ndarray:
        """``M + A_inf`` (6, 6)."""
        return self.mass_matrix + self.added_mass_infinite

    @property
    def constant_force(self) -> np.ndarray:
        """Weight - buoyancy balance plus the static load: (6,), zero for a balanced body."""
        f = np.zeros(6)
        f[2] = self.buoyancy - self.mass * self.database.g - self.static_vertical_load
        return f


def load_platform_database(
    platform: PlatformSection, rho: float, g: float, water_depth: float
) -> HydroDatabase:
    """The database named by ``platform.hydro_database`` (NetCDF or WAMIT)."""
    if platform.hydro_database is None:
        raise CaseError("platform.hydro_database: required for a run (run 'tensim hydro' first)")
    db = load_any(Path(platform.hydro_database), rho, g, water_depth)
    if abs(db.rho / rho - 1) > 1e-3 or abs(db.g / g - 1) > 1e-3:
        LOG.warning(
            "%s: computed for rho = %g, g = %g; the case has rho = %g, g = %g",
            db.source,
            db.rho,
            db.g,
            rho,
            g,
        )
    return db


def mass_properties(
    platform: PlatformSection, db: HydroDatabase, external_vertical_load: float
) -> MassProperties:
    """Mass properties from ``platform.mass`` or the database's mass matrix, balance checked."""
    buoyancy = db.rho * db.g * db.volume
    spec = platform.mass
    if spec is None:
        if db.mass_matrix is None:
            raise CaseError(
                "platform.mass: required (the hydrodynamic database has no mass matrix)"
            )
        props = MassProperties.from_matrix(db.mass_matrix, f"{db.source}: mass matrix")
        balanced_mass(buoyancy, external_vertical_load, db.g, props.mass)
        return props
    if spec.matrix is not None:
        props = MassProperties.from_matrix(np.array(spec.matrix), "platform.mass.matrix")
        balanced_mass(buoyancy, external_vertical_load, db.g, props.mass)
        return props
    assert spec.radii_of_gyration is not None
    mass = balanced_mass(buoyancy, external_vertical_load, db.g, spec.mass)
    return MassProperties.from_radii(
        mass, np.array(spec.centre_of_gravity), np.array(spec.radii_of_gyration)
    )


def build_platform_model(
    case: Case,
    external_vertical_load: float | None = None,
    database: HydroDatabase | None = None,
    fluid_velocity: bool = True,
) -> PlatformModel:
    """All arrays of the platform's equation of motion for ``case`` (see :class:`PlatformModel`).

    ``external_vertical_load`` [N, downward]: static load of riser tensioner and mooring at
    the operating point (None: ``platform.vertical_load``). ``database``: an already loaded
    database (otherwise ``platform.hydro_database`` is read). ``fluid_velocity`` False:
    the hull-drag fluid velocities are left empty (0 samples) for a caller that tabulates
    them per block of time (:func:`hull_fluid_block`).
    """
    platform = case.platform
    if platform is None:
        raise CaseError("platform: section required")
    env = case.environment
    load = platform.vertical_load if external_vertical_load is None else external_vertical_load
    db = database or load_platform_database(
        platform, env.water_density, env.gravity, env.water_depth
    )
    props = mass_properties(platform, db, load)
    solver = case.solver
    dt = fixed_time_step(case)
    n_steps = int(round(solver.duration / dt))
    field_ = build_wave_field(
        case.waves, env.water_depth, env.gravity, solver.duration, solver.ramp, env.water_density
    )
    n_half = 2 * n_steps + 1
    excitation = excitation_series(db, field_.components, field_.ramp_duration, 0.0, dt / 2, n_half)
    drift = _mean_drift(case, db, field_)
    drag = _drag_elements(platform)
    if fluid_velocity:
        fluid = _cached_fluid_velocity(case.source, field_, drag, dt / 2, n_half)
    else:
        fluid = np.zeros((0, drag.size, 3))
    rad = platform.radiation
    ss = _cached_state_space(case.source, db, rad.memory, rad.fit_tolerance)
    t_kernel = np.arange(0.0, rad.memory + 1e-9, dt / KERNEL_SAMPLES_PER_STEP)
    kernel = impulse_response(db, t_kernel) if rad.method == "convolution" else np.zeros((1, 6, 6))
    return PlatformModel(
        mass_matrix=props.matrix(),
        added_mass_infinite=db.added_mass_infinite,
        stiffness=db.hydrostatic_stiffness + props.weight_stiffness(db.g),
        mass=props.mass,
        buoyancy=db.rho * db.g * db.volume,
        static_vertical_load=load,
        radiation=ss,
        radiation_method=rad.method,
        kernel=kernel,
        linear_damping=_matrix(platform.drag.linear_damping),
        quadratic_damping=_matrix(platform.drag.quadratic_damping),
        drag=drag,
        dt=dt,
        n_steps=n_steps,
        t0=0.0,
        excitation=excitation,
        fluid_velocity=fluid,
        rho=env.water_density,
        initial_offset=np.array(platform.initial_offset, dtype=float),
        database=db,
        mean_drift=drift,
        ramp_duration=field_.ramp_duration,
    )


def _mean_drift(case: Case, db: HydroDatabase, field_: WaveField) -> np.ndarray:
    """The constant mean drift load (6,) [N, N m] when ``platform.mean_drift``, else zeros."""
    assert case.platform is not None
    if not case.platform.mean_drift:
        return np.zeros(6)
    if db.mean_drift is None:
        raise CaseError(
            f"{case.source}: platform.mean_drift: true needs mean drift coefficients, but the "
            f"hydrodynamic database {db.source} has none (WAMIT: put the .9 file beside the "
            ".1 file; allowed without them: false)"
        )
    force = mean_drift_force(db, field_.components)
    LOG.info(
        "mean drift load: surge %.4g N, sway %.4g N, heave %.4g N, yaw %.4g N m",
        force[0],
        force[1],
        force[2],
        force[5],
    )
    return force


def _matrix(value: object) -> np.ndarray:
    return np.zeros((6, 6)) if value is None else np.array(value, dtype=float)


def _drag_elements(platform: PlatformSection) -> DragElements:
    d = platform.drag
    if not d.enabled or platform.hull is None:
        if d.enabled:
            LOG.info("platform: no hull section, so no Morison drag members")
        empty = np.zeros((0, 3))
        return DragElements(empty, empty, empty, empty)
    return hull_drag_elements(
        hull_geometry(platform.hull), d.column_cd, d.pontoon_heave_cd, d.strip_length
    )


def _cached_state_space(
    source: str, db: HydroDatabase, memory: float, tolerance: float
) -> RadiationStateSpace:
    """:func:`fit_state_space` through the case's cache (tensim.model.cached)."""
    from tensim.model.cached import cached_case_arrays

    def compute() -> dict[str, np.ndarray]:
        ss = fit_state_space(db, memory=memory, tolerance=tolerance)
        return {"a": ss.a, "b": ss.b, "c": ss.c, "blocks": np.array(ss.blocks, dtype=np.int64)}

    payload = {"kind": "radiation_fit", "database": db, "memory": memory, "tolerance": tolerance}
    arrays = cached_case_arrays(source, "radiation-fit", payload, compute)
    blocks = tuple((int(i), int(j), int(m)) for i, j, m in arrays["blocks"].reshape(-1, 3))
    return RadiationStateSpace(arrays["a"], arrays["b"], arrays["c"], blocks)


def _cached_fluid_velocity(
    source: str, field_: WaveField, drag: DragElements, dt: float, n: int
) -> np.ndarray:
    """:func:`_fluid_velocity` through the case's cache (tensim.model.cached)."""
    from tensim.model.cached import cached_case_arrays

    payload = {"kind": "hull_fluid_velocity", "field": field_, "drag": drag, "dt": dt, "n": n}
    return cached_case_arrays(
        source, "hull-fluid", payload, lambda: {"u": _fluid_velocity(field_, drag, dt, n)}
    )["u"]


def _fluid_velocity(
    field_: WaveField,
    drag: DragElements,
    dt: float,
    n: int,
    row0: int = 0,
    dtype: npt.DTypeLike = np.float64,
) -> np.ndarray:
    """Ramped fluid velocity (n, n_drag, 3) [m/s] of ``dtype`` at the drag strips on
    ``(row0 + k) dt``: the components each strip's drag law reads
    (:attr:`DragElements.used_components`), the others zero."""
    if drag.size == 0 or field_.components.size == 0:
        return np.zeros((n, drag.size, 3), dtype=dtype)
    velocity, _ = sampled_kinematics(
        field_,
        dt * row0,
        dt,
        n,
        drag.positions,
        acceleration=False,
        dtype=dtype,
        needed=drag.used_components,
    )
    return velocity


def hull_fluid_block(model: PlatformModel, field_: WaveField, row0: int, n: int) -> np.ndarray:
    """Rows ``row0 .. row0 + n - 1`` of the hull-drag fluid velocity in the sea ``field_`` on
    the half-step grid (the rows :attr:`PlatformModel.fluid_velocity` holds for a whole
    run) [m/s], in single precision as the coupled model keeps them."""
    return _fluid_velocity(field_, model.drag, model.dt / 2, n, row0, np.float32)
