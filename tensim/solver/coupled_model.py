"""Assembly of the coupled platform / tensioner / riser / mooring system
(docs/theory.md#coupled-integrator).

:func:`build_coupled_model` turns a validated case into a :class:`CoupledModel`: plain
arrays for the compiled time loop (:mod:`tensim.solver.coupled_kernel`), built once, from
the force models of each part:

- platform: Cummins equation arrays of :func:`tensim.solver.platform.build_platform_model`
  (mass + A_inf, hydrostatics, state-space radiation, excitation and hull-drag fluid
  velocities sampled on the *load grid*), with the weight-buoyancy balance but without the
  platform-only stand-in ``vertical_load``: here the mooring and the tensioner act for real;
- mooring: :func:`tensim.physics.mooring.build_mooring` tables (numba arrays);
- riser: :func:`tensim.model.riser.build_riser` in the wave plane, with Morison fluid
  kinematics at the static node positions on the load grid (waves + current);
- tensioner: :func:`tensim.solver.operating_point.tensioner_from_section`.

Static equilibrium first: the riser under the tensioner's static force, the platform under
hydrostatics, mooring and the tensioner's reaction, iterated to a common state. The stroke
is ``s = s0 + (rd - rd_ref)`` with ``rd = z_connection - z_riser_top`` the relative
displacement (docs/theory.md#conventions) and ``rd_ref`` its value in the intact static state.

Wave loads are sampled every ``LOAD_DT`` and interpolated linearly in the loop (wave energy
lies below 0.5 Hz: 20 samples per period at 0.5 Hz).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace

import numpy as np

from tensim.case.schema import Case
from tensim.errors import CaseError
from tensim.model.mooring import mooring_of_case
from tensim.model.platform import PlatformModel, build_platform_model
from tensim.model.riser import build_riser
from tensim.model.time_step import coupled_time_step
from tensim.model.waves import build_wave_field
from tensim.physics.current import current_velocity
from tensim.physics.mooring import MooringSystem
from tensim.physics.riser import RiserModel, wetted
from tensim.physics.riser_hydro import load_quadrature
from tensim.physics.riser_statics import riser_statics
from tensim.physics.tensioner import Tensioner
from tensim.physics.waves import WaveField, ramp_factor
from tensim.physics.waves_tables import plane_kinematics
from tensim.solver.operating_point import tensioner_from_section

LOG = logging.getLogger(__name__)

#: Sampling interval of wave loads and kinematics [s] (interpolated linearly in the loop).
LOAD_DT = 0.1
#: Static iterations between platform and riser (the coupling is weak: 3-4 suffice).
STATIC_ITERATIONS = 8
#: Whole-run kinematics tables (riser nodes and hull strips, single precision) above this
#: size [bytes] are tabulated per block of the run instead (:func:`kinematics_block`).
KINEMATICS_TABLE_LIMIT = 100e6


@dataclass(frozen=True)
class CoupledModel:
    """Everything the coupled time loop needs (SI units, global frame, z up).

    Time grid: ``n_steps`` steps of ``dt`` [s]; load grid: ``load_dt`` [s] from t = 0.
    Riser coordinates are in the vertical plane of the wave heading: ``x`` along
    ``heading_vector`` (2,) from the wellhead, which is below the platform origin.
    """

    case: Case
    dt: float
    n_steps: int
    stride: int
    transient: float
    cycle_period: float
    load_dt: float
    tensioner: Tensioner
    riser: RiserModel
    mooring: MooringSystem | None
    platform: PlatformModel
    waves: WaveField
    heading_vector: np.ndarray
    connection: np.ndarray  # (3,) body frame [m]: the moonpool centre at tension-ring level
    cylinders: np.ndarray  # (n_cylinders, 2) body-frame x, y of each cylinder [m]
    platform_offset: np.ndarray  # (6,) static platform offset
    riser_x: np.ndarray  # (N+1,) static node positions
    riser_z: np.ndarray
    static_tension: float  # tensioner force in the static state [N]
    static_stroke: float  # [m]
    reference_relative_displacement: float  # rd_ref [m]: intact static state, stroke s0
    static_relative_displacement: float  # [m] in this case's static state
    riser_fluid: np.ndarray  # (n_load, N+1, 4): u, w, du/dt, dw/dt at the nodes
    wave_elevation: np.ndarray  # (n_load,) at the platform origin, ramp applied
    platform_constant_force: np.ndarray  # (6,) buoyancy - weight (no stand-in load)
    probes: tuple[np.ndarray, np.ndarray]  # riser probes: (lower node, weight of the upper)
    probe_elevation: np.ndarray  # (k,) [m] above the wellhead, unstretched
    #: True: ``riser_fluid`` and the platform's ``fluid_velocity`` are empty and the loop
    #: takes them per block of time from :func:`kinematics_block` (long runs).
    kinematics_blocked: bool = False

    @property
    def duration(self) -> float:
        """Simulated time [s]."""
        return self.n_steps * self.dt


def _heading_vector(case: Case) -> np.ndarray:
    heading = math.radians(case.waves.heading_deg) if case.waves is not None else 0.0
    return np.array([math.cos(heading), math.sin(heading)])


def cylinder_positions(connection: np.ndarray, radius: float, n: int) -> np.ndarray:
    """Body-frame (x, y) [m] of ``n`` cylinders on a circle of ``radius`` around the
    connection point, the first at azimuth 0 (``tensioner.cylinder_radius``)."""
    azimuth = 2.0 * math.pi * np.arange(n) / n
    return np.column_stack(
        [connection[0] + radius * np.cos(azimuth), connection[1] + radius * np.sin(azimuth)]
    )


def connection_height(offset: np.ndarray, connection: np.ndarray) -> float:
    """Global z [m] of a body point under the small-angle platform offset (6,)."""
    x, y, z = connection
    return float(offset[2] + offset[3] * y - offset[4] * x + z)


def connection_horizontal(offset: np.ndarray, connection: np.ndarray, d: np.ndarray) -> float:
    """Position [m] of a body point along the riser plane's horizontal axis ``d``."""
    x, y, z = connection
    gx = offset[0] + offset[4] * z - offset[5] * y + x
    gy = offset[1] + offset[5] * x - offset[3] * z + y
    return float(d[0] * gx + d[1] * gy)


def coupled_riser(case: Case, tensioner: Tensioner) -> RiserModel:
    """The riser of a coupled case, its damping set at the first axial mode with the
    tensioner's gas stiffness at the operating point."""
    assert case.riser is not None
    env = case.environment
    stiffness = tensioner.n_active * float(tensioner.gas_stiffness(tensioner.operating_stroke))
    return build_riser(case.riser, env.water_depth, env.water_density, env.gravity, stiffness)


def _cycle_period(case: Case) -> float:
    waves = case.waves
    if waves is None or waves.kind == "none":
        return math.nan
    if waves.kind in ("airy", "stokes2"):
        assert waves.period is not None
        return waves.period
    from tensim.model.waves import spectrum_of

    return float(spectrum_of(waves).tz())


def time_step_and_stride(case: Case, riser: RiserModel, tensioner: Tensioner) -> tuple[float, int]:
    """The coupled step [s] (``tensim.model.time_step``) and the output stride in steps."""
    dt = coupled_time_step(case, riser, tensioner)
    stride = max(1, int(round(case.output.dt / dt)))
    if abs(stride * dt - case.output.dt) > 1e-9 * case.output.dt:
        raise CaseError(
            f"{case.source}: output.dt: must be a whole multiple of the solver step "
            f"{dt:.6g} s (got {case.output.dt} s)"
        )
    return dt, stride


def _riser_fluid(
    case: Case,
    field_: WaveField,
    x: np.ndarray,
    z: np.ndarray,
    d: np.ndarray,
    n_load: int,
    load_dt: float,
    row0: int = 0,
) -> np.ndarray:
    """(n_load, N+1, 4) fluid u, w [m/s] and du/dt, dw/dt [m/s2] seen by the static riser
    nodes on the load grid ``(row0 + k) load_dt``: each node's shape-weighted mean over its
    wetted tributary (:func:`load_quadrature`; zero for a node with none)."""
    px, pz, node, point, weight = load_quadrature(x, z)
    at_points = _point_fluid(case, field_, px, pz, d, n_load, load_dt, row0)
    out = np.zeros((n_load, x.size, 4), dtype=np.float32)  # 7 digits: ample for kinematics
    for i, p, w in zip(node, point, weight, strict=True):
        out[:, i, :] += np.float32(w) * at_points[:, p, :]
    return out


def _point_fluid(
    case: Case,
    field_: WaveField,
    x: np.ndarray,
    z: np.ndarray,
    d: np.ndarray,
    n_load: int,
    load_dt: float,
    row0: int,
) -> np.ndarray:
    """(n_load, P, 4) fluid u, w [m/s], du/dt, dw/dt [m/s2] at points ``(x d, z)`` [m] in the
    wave plane (waves, ramped, and current) on the load grid; zero above the mean surface."""
    points = np.column_stack([x * d[0], x * d[1], z])
    wet = z <= 0.0  # points above the mean level are in air (zero), whatever the waves
    out = np.zeros((n_load, x.size, 4), dtype=np.float32)
    out[:, wet] = plane_kinematics(
        field_, load_dt * row0, load_dt, n_load, points[wet], d, np.float32
    )
    current = case.environment.current
    if current is not None:
        flow = current_velocity(
            np.minimum(z, 0.0),
            current.surface_speed,
            math.radians(current.heading_deg),
            current.exponent,
            case.environment.water_depth,
        )
        out[..., 0] += flow[:, 0] * d[0] + flow[:, 1] * d[1]
    out[:, ~wet, :] = 0.0  # points in air
    return out


def _cached_riser_fluid(
    case: Case,
    field_: WaveField,
    x: np.ndarray,
    z: np.ndarray,
    d: np.ndarray,
    n_load: int,
    load_dt: float,
) -> np.ndarray:
    """:func:`_riser_fluid` through the case's cache (tensim.model.cached)."""
    from tensim.model.cached import cached_case_arrays

    env = case.environment
    current = env.current.model_dump(mode="json") if env.current is not None else None
    payload = {
        "kind": "riser_fluid",
        "field": field_,
        "x": x,
        "z": z,
        "d": d,
        "n_load": n_load,
        "load_dt": load_dt,
        "current": current,
        "water_depth": env.water_depth,
    }

    def compute() -> dict[str, np.ndarray]:
        return {"fluid": _riser_fluid(case, field_, x, z, d, n_load, load_dt)}

    return cached_case_arrays(case.source, "riser-fluid", payload, compute)["fluid"]


def _drag_strip_count(case: Case) -> int:
    """Number of hull-drag strips of the case's platform (for the table-size rule)."""
    from tensim.model.platform import _drag_elements

    assert case.platform is not None
    return int(_drag_elements(case.platform).size)


def kinematics_block(
    model: CoupledModel, t_start: float, t_stop: float
) -> tuple[int, np.ndarray, int, np.ndarray]:
    """Kinematics tables covering ``[t_start, t_stop]`` [s] for a blocked model:
    (first riser load-grid row, riser fluid (n, N+1, 4), first hull half-step row, hull
    fluid velocity (m, n_strips, 3) in single precision), rows as the whole-run tables."""
    from tensim.model.platform import hull_fluid_block

    r0 = max(int(math.floor(t_start / model.load_dt)) - 1, 0)
    r1 = int(math.ceil(t_stop / model.load_dt)) + 2
    riser = _riser_fluid(
        model.case, model.waves, model.riser_x, model.riser_z, model.heading_vector,
        r1 - r0, model.load_dt, r0,
    )  # fmt: skip
    half = model.platform.dt / 2.0
    h0 = max(int(math.floor(t_start / half)) - 1, 0)
    h1 = int(math.ceil(t_stop / half)) + 2
    hull = hull_fluid_block(model.platform, model.waves, h0, h1 - h0)
    return r0, riser, h0, hull


def probe_nodes(arc_length: np.ndarray, elevation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(lower node, weight of the node above) [-] of each elevation [m] along the unstretched
    riser (``arc_length`` of the nodes from the wellhead): linear interpolation
    (:func:`tensim.post.fatigue.probe_weights`)."""
    from tensim.post.fatigue import probe_weights

    pairs = [probe_weights(arc_length, float(e)) for e in np.asarray(elevation, dtype=float)]
    node = np.array([p[0] for p in pairs], dtype=np.int64)
    weight = np.array([p[1] for p in pairs], dtype=float)
    return node, weight


def _probe_elevations(case: Case) -> np.ndarray:
    """Elevations [m] of the riser probes: the fatigue locations of the case, if any."""
    if case.fatigue is None:
        return np.zeros(0)
    return np.array([location.elevation for location in case.fatigue.locations], dtype=float)


def _mooring(case: Case) -> MooringSystem | None:
    return mooring_of_case(case)


def _failed_state(
    riser: RiserModel,
    tensioner: Tensioner,
    top_x: float,
    z_connection: float,
    reference: tuple[float, float],
) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Riser shape and tension with ``n_active`` cylinders on the intact stroke law.

    The stroke follows ``s = s_ref + rd - rd_ref`` with (rd_ref, s_ref) of the intact static
    state; the fixed point ``T = n_active F_gas(s(T))`` is damped by halving.
    Returns (x, z, tension, stroke).
    """
    rd_ref, s_ref = reference
    tension = tensioner.n_active * float(tensioner.hydraulic_force(s_ref))
    for _ in range(60):
        x, z, _ = riser_statics(riser, tension, top_x)
        stroke = s_ref + (z_connection - float(z[-1])) - rd_ref
        new = tensioner.n_active * float(tensioner.hydraulic_force(stroke))
        if abs(new - tension) < 1e-10 * abs(tension):
            return x, z, new, stroke
        tension = 0.5 * (tension + new)
    raise CaseError(
        f"tensioner.n_failed: no static equilibrium with {tensioner.n_active} "
        "cylinders (the stroke law does not converge)"
    )


def cached_riser_statics(
    source: str, riser: RiserModel, tension: float, top_x: float
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`riser_statics` (x, z) [m] through the case's cache (tensim.model.cached)."""
    from tensim.model.cached import cached_case_arrays

    def compute() -> dict[str, np.ndarray]:
        x, z, _ = riser_statics(riser, tension, top_x)
        return {"x": x, "z": z}

    payload = {"kind": "riser_statics", "riser": riser, "tension": tension, "top_x": top_x}
    arrays = cached_case_arrays(source, "riser-statics", payload, compute)
    return arrays["x"], arrays["z"]


def _static_state(
    platform: PlatformModel,
    constant: np.ndarray,
    mooring: MooringSystem | None,
    riser: RiserModel,
    tensioner: Tensioner,
    intact_tension: float,
    connection: np.ndarray,
    d: np.ndarray,
    source: str = "",
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float, tuple[float, float]]:
    """Static equilibrium: (platform offset, riser x, z, tension, stroke, (rd_ref, s_ref)).

    Intact: the tension is ``n F_gas(s0)`` by definition of the operating point, so the
    platform's equilibrium does not depend on the riser (whose horizontal top force vanishes
    with the top above the wellhead) and each is solved once; that state defines the stroke
    law's reference. With failed cylinders the remaining ones follow the intact stroke law,
    iterated with the platform (their tension acts at the connection centre here).
    """
    tension = intact_tension
    offset = _platform_equilibrium(platform, constant, mooring, tension, connection, np.zeros(6))
    top_x = connection_horizontal(offset, connection, d)
    x, z = cached_riser_statics(source, riser, float(tension), float(top_x))
    reference = (connection_height(offset, connection) - float(z[-1]), tensioner.operating_stroke)
    stroke = tensioner.operating_stroke
    if tensioner.n_failed:
        for _ in range(STATIC_ITERATIONS):
            x, z, tension, stroke = _failed_state(
                riser,
                tensioner,
                connection_horizontal(offset, connection, d),
                connection_height(offset, connection),
                reference,
            )
            previous = offset.copy()
            offset = _platform_equilibrium(platform, constant, mooring, tension, connection, offset)
            if np.max(np.abs(offset - previous)) < 1e-8:
                break
    return offset, x, z, tension, stroke, reference


def _coupled_platform(case: Case, n_load: int, vertical_load: float) -> tuple[PlatformModel, bool]:
    """The platform model on the load grid (``LOAD_DT``) and whether the kinematics tables
    of ``n_load`` samples exceed ``KINEMATICS_TABLE_LIMIT`` (then computed in blocks).
    ``vertical_load`` [N]: the riser's and the mooring's static pull-down."""
    assert case.riser is not None
    # the platform model samples its loads at half its dt: 2 LOAD_DT puts them on the load grid
    load_case = case.model_copy(
        update={"solver": case.solver.model_copy(update={"dt": 2.0 * LOAD_DT})}
    )
    strips = _drag_strip_count(case)
    blocked = n_load * (4 * 4 * (case.riser.n_elements + 1) + 2 * 3 * 4 * strips) > (
        KINEMATICS_TABLE_LIMIT
    )
    platform = build_platform_model(
        load_case, external_vertical_load=vertical_load, fluid_velocity=not blocked
    )
    # hull-drag fluid velocities in single precision: a 3-hour record at 140 strips is
    # 360 MB in double (memory target of docs/validation.md#performance)
    platform = replace(platform, fluid_velocity=platform.fluid_velocity.astype(np.float32))
    return platform, blocked


def build_coupled_model(case: Case) -> CoupledModel:
    """All arrays of a coupled run, at static equilibrium (module docstring)."""
    assert case.platform is not None and case.tensioner is not None and case.riser is not None
    env = case.environment
    tensioner = tensioner_from_section(case.tensioner, case.source)
    riser = coupled_riser(case, tensioner)
    dt, stride = time_step_and_stride(case, riser, tensioner)
    mooring = _mooring(case)
    connection = np.array(case.tensioner.platform_connection, dtype=float)
    d = _heading_vector(case)

    intact_tension = tensioner.n_cylinders * float(
        tensioner.hydraulic_force(tensioner.operating_stroke)
    )
    mooring_down = -float(mooring.static_force()[2]) if mooring is not None else 0.0
    n_load = int(math.ceil(case.solver.duration / LOAD_DT)) + 2
    platform, blocked = _coupled_platform(case, n_load, intact_tension + mooring_down)
    constant = np.zeros(6)
    constant[2] = platform.buoyancy - platform.mass * platform.database.g

    offset, x, z, tension, stroke, reference = _static_state(
        platform, constant, mooring, riser, tensioner, intact_tension, connection, d, case.source
    )
    rd = connection_height(offset, connection) - float(z[-1])
    riser = wetted(riser, z)
    LOG.info(
        "statics: tension %.4f MN, stroke %.4f m, relative displacement %.4f m, heave %.4f m",
        tension / 1e6,
        stroke,
        rd,
        offset[2],
    )
    solver = case.solver
    n_steps = int(round(solver.duration / dt))
    field_ = build_wave_field(
        case.waves, env.water_depth, env.gravity, solver.duration, solver.ramp, env.water_density
    )
    if blocked:
        fluid = np.zeros((0, x.size, 4), dtype=np.float32)
    else:
        fluid = _cached_riser_fluid(case, field_, x, z, d, n_load, LOAD_DT)
    eta = field_.elevation(0.0, LOAD_DT, n_load, np.zeros(1), np.zeros(1))[:, 0]
    eta = eta * np.asarray(ramp_factor(LOAD_DT * np.arange(n_load), field_.ramp_duration))
    return CoupledModel(
        case=case,
        dt=dt,
        n_steps=n_steps,
        stride=stride,
        transient=case.output.transient,
        cycle_period=_cycle_period(case),
        load_dt=LOAD_DT,
        tensioner=tensioner,
        riser=riser,
        mooring=mooring,
        platform=platform,
        waves=field_,
        heading_vector=d,
        connection=connection,
        cylinders=cylinder_positions(
            connection, case.tensioner.cylinder_radius, tensioner.n_cylinders
        ),
        platform_offset=offset,
        riser_x=x,
        riser_z=z,
        static_tension=tension,
        static_stroke=stroke,
        reference_relative_displacement=reference[0],
        static_relative_displacement=rd,
        riser_fluid=fluid,
        wave_elevation=eta,
        platform_constant_force=constant,
        probes=probe_nodes(riser.arc_length, _probe_elevations(case)),
        probe_elevation=_probe_elevations(case),
        kinematics_blocked=blocked,
    )


def _platform_equilibrium(
    platform: PlatformModel,
    constant: np.ndarray,
    mooring: MooringSystem | None,
    tension: float,
    connection: np.ndarray,
    x0: np.ndarray,
) -> np.ndarray:
    """Platform offset (6,) under hydrostatics, mooring and the tensioner's reaction."""
    from tensim.solver.statics import solve_platform_equilibrium

    reaction = np.zeros(6)
    reaction[2] = -tension
    reaction[3] = -tension * connection[1]
    reaction[4] = tension * connection[0]
    models = [mooring] if mooring is not None else []
    weight = np.zeros(6)
    buoyancy = constant.copy()
    return solve_platform_equilibrium(platform.stiffness, buoyancy, weight, models, reaction, x0)


def cylinder_arguments(model: CoupledModel) -> tuple[np.ndarray, ...]:
    """(x, y, active, rd_ref, s_start) per cylinder for the kernel.

    Cylinder k's stroke is ``s_ref + (z_conn_k - z_top) - rd_ref_k`` with ``rd_ref_k`` its
    relative displacement in the intact static state (all strokes s0 there); the failed
    cylinders (the last ``n_failed``) carry no load.
    """
    tensioner = model.tensioner
    xy = model.cylinders
    offset = model.platform_offset
    cz = model.connection[2]
    heights = offset[2] + offset[3] * xy[:, 1] - offset[4] * xy[:, 0] + cz
    centre = offset[2] + offset[3] * model.connection[1] - offset[4] * model.connection[0] + cz
    rd_ref = model.reference_relative_displacement + (heights - centre)
    active = np.arange(tensioner.n_cylinders) < tensioner.n_active
    start = np.full(tensioner.n_cylinders, model.static_stroke)
    return (np.ascontiguousarray(xy[:, 0]), np.ascontiguousarray(xy[:, 1]), active, rd_ref, start)
