"""Named inputs of the IMEX loop, one tuple per subsystem, built from a :class:`CoupledModel`.

numba compiles named tuples field by field, so the loop reads ``riser.axial_stiffness``
instead of the 40th positional argument. ``State`` is everything the loop needs to resume
(it is advanced in place), ``Work`` scratch arrays, ``Outputs`` samples, statistics, events
and per-step series.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from tensim.model.time_step import onset_substeps
from tensim.physics.riser_stress import (
    lame_stresses,
    second_moment,
    steel_area,
    wall_tension_from_effective,
)
from tensim.solver import coupled_kernel as reference
from tensim.solver import imex_kernel as kernel
from tensim.solver.coupled_model import CoupledModel, cylinder_arguments
from tensim.solver.cylinders import hydraulic
from tensim.solver.imex_bending import lateral_bending_bands
from tensim.solver.radiation_modal import modal_step
from tensim.solver.stick_slip import friction_arguments, gas_arguments

MAX_STICK_EVENTS = 20000
MAX_STOP_EVENTS = 1000


class Window(NamedTuple):
    dt: float  # [s]
    n_steps: int
    stride: int  # output sample every ``stride`` steps
    i_stats: int  # first step of the statistics window
    i_energy: int  # first step of the whole-cycle energy window
    i_half: int  # first step of the second half of the statistics window
    sample0: int = 0  # output sample held in row 0 of the sample buffers (streamed runs)
    onset_substeps: int = 1  # riser sub-steps of a step in which a cylinder sticks


class Platform(NamedTuple):
    inv: np.ndarray  # (M + A_inf)^-1
    stiffness: np.ndarray
    fconst: np.ndarray
    blin: np.ndarray
    bquad: np.ndarray
    pos: np.ndarray
    area: np.ndarray
    cd: np.ndarray
    mask: np.ndarray
    rho: float
    phi: np.ndarray  # radiation zero-order-hold transition over the step
    gamma: np.ndarray
    cr: np.ndarray
    block_start: np.ndarray
    block_in: np.ndarray
    block_out: np.ndarray
    exc: np.ndarray  # excitation on the load grid (half the platform model's dt)
    ufl: np.ndarray  # hull-drag fluid velocity on the same grid
    half_dt: float
    connection: np.ndarray  # (3,) body frame [m]
    d: np.ndarray  # (2,) heading vector of the riser plane
    # the same ZOH step in real modal coordinates, sparse rows (radiation_modal.modal_step)
    rad_ptr: np.ndarray
    rad_col: np.ndarray
    rad_val: np.ndarray
    rad_gamma: np.ndarray
    rad_c: np.ndarray
    ufl_row0: float  # half-step grid row of ``ufl[0]`` (0: a whole-run table)


class Mooring(NamedTuple):
    has: bool
    fairleads: np.ndarray
    anchors: np.ndarray
    type_index: np.ndarray
    knots_x: np.ndarray
    knots_z: np.ndarray
    coef_h: np.ndarray
    coef_v: np.ndarray
    bounds: np.ndarray


class Riser(NamedTuple):
    rest_length: np.ndarray
    axial_stiffness: np.ndarray  # EA per element [N]
    axial_spring: np.ndarray  # EA / l0 per element [N/m]
    axial_damping: np.ndarray
    bend_stiffness: np.ndarray
    bend_damping: np.ndarray
    added_mass: np.ndarray
    node_mass: np.ndarray
    node_weight: np.ndarray
    diameter: np.ndarray
    wet_length: np.ndarray
    cd: float
    ca: float
    cdax: float
    rho: float
    fluid: np.ndarray  # (n_load, N+1, 4) kinematics on the load grid
    load_dt: float
    probe_node: np.ndarray  # (k,) lower node of each probe
    probe_weight: np.ndarray  # (k,) linear weight of the node above
    wall_offset: np.ndarray  # (n_elements,) p_i A_i - p_e A_e at rest [N]
    hoop: np.ndarray  # (n_elements, 2) Lame hoop stress, outer and inner fibre [Pa]
    radial: np.ndarray  # (n_elements, 2) Lame radial stress, outer and inner fibre [Pa]
    fibre: np.ndarray  # (3,) 1/A_s [1/m2], (D_o/2)/I and (D_i/2)/I [1/m3]
    fluid_row0: float  # load-grid row of ``fluid[0]`` (0: a whole-run table)
    bend_band: np.ndarray  # (N+1, 3) bands of the lateral bending operator K_b [N/m]
    bend_damping_band: np.ndarray  # (N+1, 3) bands of C_b [N s/m]
    mass_coupling: np.ndarray  # (N,) lateral higher-order mass coupling per element [kg]


class Tensioner(NamedTuple):
    gas: np.ndarray  # Ar, Ap, VA0, PA0, VB0, PB0, k
    linear: bool
    f_lin: float
    k_lin: float
    s_lin: float
    n_active: float
    fs: float
    fc: float
    vl: float
    kv: float
    av: float
    stribeck: bool
    viscous: bool
    pressure: bool
    limit: float
    es_k: float
    es_c: float
    travel: float
    s_ref: float
    rd_ref: float
    cyl_x: np.ndarray
    cyl_y: np.ndarray
    active: np.ndarray
    rd_ref_cyl: np.ndarray


class State(NamedTuple):
    x: np.ndarray
    v: np.ndarray
    zr: np.ndarray
    rx: np.ndarray
    rz: np.ndarray
    vx: np.ndarray
    vz: np.ndarray
    s_cyl: np.ndarray
    rate_cyl: np.ndarray
    stuck_cyl: np.ndarray
    fric_cyl: np.ndarray
    hyd_cyl: np.ndarray
    tens_cyl: np.ndarray
    scalar: np.ndarray  # named slots of :mod:`tensim.solver.imex_kernel`


class Work(NamedTuple):
    fx: np.ndarray
    fz: np.ndarray
    gx: np.ndarray
    gz: np.ndarray
    hx: np.ndarray
    hz: np.ndarray
    mx: np.ndarray
    mz: np.ndarray
    vx_old: np.ndarray
    vz_old: np.ndarray
    theta: np.ndarray
    theta_rate: np.ndarray
    theta_out: np.ndarray  # turning angles of the state at t (the loads take mid-step ones)
    theta_rate_out: np.ndarray
    tangent_x: np.ndarray
    tangent_z: np.ndarray
    length: np.ndarray
    tension: np.ndarray
    rhs_x: np.ndarray
    rhs_z: np.ndarray
    dvx: np.ndarray
    dvz: np.ndarray
    unit_x: np.ndarray
    unit_z: np.ndarray
    thomas: np.ndarray
    kin: np.ndarray
    fexc: np.ndarray
    uhull: np.ndarray
    f_moor: np.ndarray
    moor_t: np.ndarray
    spline: np.ndarray
    f_hull: np.ndarray
    f_rad: np.ndarray
    zwork: np.ndarray
    v_old: np.ndarray
    vconn_cyl: np.ndarray
    prev_rate: np.ndarray
    prev_stuck: np.ndarray
    zero: np.ndarray
    ring: np.ndarray  # (3 n_cyl,) scratch of the ring's Moreau step
    f_total: np.ndarray  # (6,) platform load
    rx_save: np.ndarray  # the riser's positions at the start of the step (a redone step)
    rz_save: np.ndarray
    cyl_save: np.ndarray  # (6, n_cyl): the cylinders' rate, stuck, friction, stroke, and the
    # step's previous rate and stuck flag
    sub_ends: np.ndarray  # (4,) end tensions of the two previous sub-states of a redone step


#: The outputs the reference kernel fills too (all but the per-step series).
REFERENCE_OUTPUTS = (
    "platform",
    "scalars",
    "mooring",
    "tension",
    "moment",
    "cylinder",
    "stats",
    "events",
    "stops",
)


class Outputs(NamedTuple):
    platform: np.ndarray
    scalars: np.ndarray
    mooring: np.ndarray
    tension: np.ndarray
    moment: np.ndarray
    cylinder: np.ndarray
    stats: np.ndarray
    events: np.ndarray
    stops: np.ndarray
    series_tension: np.ndarray
    series_stroke: np.ndarray
    probe_tension: np.ndarray
    probe_moment: np.ndarray


def window(model: CoupledModel) -> Window:
    """Step counts of the statistics and energy windows (whole wave cycles for energy)."""
    i_stats = int(math.ceil(model.transient / model.dt - 1e-9))
    i_half = (i_stats + model.n_steps) // 2
    i_energy = i_stats
    period = model.cycle_period
    if math.isfinite(period):
        span = (model.n_steps - i_stats) * model.dt
        cycles = max(1, math.floor(span / period + 1e-9))
        i_energy = max(model.n_steps - int(round(cycles * period / model.dt)), i_stats)
    return Window(
        model.dt,
        model.n_steps,
        model.stride,
        i_stats,
        i_energy,
        i_half,
        onset_substeps=onset_substeps(model.dt),
    )


def _discretized(model: CoupledModel, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The radiation ZOH step (Phi, Gamma) over ``dt`` [s] through the case's cache."""
    from tensim.model.cached import cached_case_arrays

    radiation = model.platform.radiation

    def compute() -> dict[str, np.ndarray]:
        phi, gamma = radiation.discretized(dt)
        return {"phi": phi, "gamma": gamma}

    payload = {"kind": "radiation_zoh", "a": radiation.a, "b": radiation.b, "dt": dt}
    arrays = cached_case_arrays(model.case.source, "radiation-zoh", payload, compute)
    return arrays["phi"], arrays["gamma"]


def platform_inputs(model: CoupledModel, dt: float | None = None) -> Platform:
    """Platform arrays; the radiation step is discretised over ``dt`` [s] (default: the
    model's step; a step change at an event re-derives it here)."""
    p = model.platform
    phi, gamma = _discretized(model, model.dt if dt is None else dt)
    # the modal coordinates are those of the model's own step, whatever ``dt``
    own_phi = phi if dt is None or dt == model.dt else _discretized(model, model.dt)[0]
    blocks = p.radiation.blocks
    rad_ptr, rad_col, rad_val, rad_gamma, rad_c = modal_step(
        phi, gamma, p.radiation.c, blocks, basis_phi=own_phi
    )
    drag = p.drag
    return Platform(
        np.linalg.inv(p.inertia),
        p.stiffness,
        model.platform_constant_force,
        p.linear_damping,
        p.quadratic_damping,
        drag.positions,
        drag.areas,
        drag.cd,
        drag.speed_mask,
        float(p.rho),
        np.ascontiguousarray(phi),
        np.ascontiguousarray(gamma),
        np.ascontiguousarray(p.radiation.c),
        np.concatenate([[0], np.cumsum([b[2] for b in blocks])]).astype(np.int64),
        np.array([b[1] for b in blocks], dtype=np.int64),
        np.array([b[0] for b in blocks], dtype=np.int64),
        p.wave_load(),
        p.fluid_velocity,
        p.dt / 2.0,
        np.asarray(model.connection, dtype=float),
        np.asarray(model.heading_vector, dtype=float),
        rad_ptr,
        rad_col,
        rad_val,
        rad_gamma,
        rad_c,
        0.0,
    )


def mooring_inputs(model: CoupledModel) -> Mooring:
    if model.mooring is None:
        return Mooring(
            False,
            np.zeros((0, 3)),
            np.zeros((0, 3)),
            np.zeros(0, dtype=np.int64),
            np.zeros((1, 4)),
            np.zeros((1, 4)),
            np.zeros((1, 1)),
            np.zeros((1, 1)),
            np.zeros((1, 4)),
        )
    return Mooring(True, *model.mooring.kernel_arrays())


def riser_inputs(model: CoupledModel, probes: tuple[np.ndarray, np.ndarray]) -> Riser:
    r = model.riser
    return Riser(
        r.rest_length,
        r.axial_stiffness,
        r.axial_stiffness / r.rest_length,
        r.axial_damping,
        r.bend_stiffness,
        r.bend_damping,
        r.added_mass,
        r.node_mass,
        r.node_weight,
        r.hydro_diameter,
        r.hydro_length,
        float(r.drag_coefficient),
        float(r.added_mass_coefficient),
        float(r.axial_drag_coefficient),
        float(model.platform.rho),
        model.riser_fluid,
        float(model.load_dt),
        probes[0].astype(np.int64),
        probes[1].astype(float),
        *section_stress_inputs(model),
        0.0,
        lateral_bending_bands(r.rest_length, r.bend_stiffness),
        lateral_bending_bands(r.rest_length, r.bend_damping),
        r.mass_coupling,
    )


def section_stress_inputs(
    model: CoupledModel,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per-element pressure terms of the wall stress at the static element mid-heights
    (docs/theory.md#riser-stress): the wall-tension offset ``p_i A_i - p_e A_e`` [N] and the
    Lame hoop and radial stresses [Pa] at the outer and inner fibre, with the internal fluid
    open to the surface; and the section factors ``1/A_s``, ``r_o/I``, ``r_i/I``."""
    r = model.riser
    outer, inner = r.outer_diameter, r.inner_diameter
    depth = np.maximum(-0.5 * (model.riser_z[1:] + model.riser_z[:-1]), 0.0)
    p_in = r.internal_fluid_density * r.gravity * depth
    p_out = r.water_density * r.gravity * depth
    n = depth.size
    offset = np.empty(n)
    hoop, radial = np.empty((n, 2)), np.empty((n, 2))
    for e in range(n):
        offset[e] = wall_tension_from_effective(0.0, p_in[e], p_out[e], inner, outer)
        for j, radius in enumerate((0.5 * outer, 0.5 * inner)):
            hoop[e, j], radial[e, j] = lame_stresses(p_in[e], p_out[e], inner, outer, radius)
    inertia = second_moment(outer, inner)
    fibre = np.array([1.0 / steel_area(outer, inner), 0.5 * outer / inertia, 0.5 * inner / inertia])
    return offset, hoop, radial, fibre


def tensioner_inputs(model: CoupledModel) -> Tensioner:
    t = model.tensioner
    s0 = t.operating_stroke
    n, fs, fc, vl, kv, av, stribeck, viscous, pressure = friction_arguments(t)
    cyl_x, cyl_y, active, rd_ref, _ = cylinder_arguments(model)
    return Tensioner(
        np.array(gas_arguments(t)),
        t.model == "linear",
        float(t.gas_force(s0)),
        float(t.gas_stiffness(s0)),
        float(s0),
        float(n),
        float(fs),
        float(fc),
        float(vl),
        float(kv),
        float(av),
        bool(stribeck),
        bool(viscous),
        bool(pressure),
        float(t.stroke_limit),
        float(t.end_stop_stiffness),
        float(t.end_stop_damping),
        float(t.end_stop_travel),
        float(s0),
        float(model.reference_relative_displacement),
        cyl_x,
        cyl_y,
        active,
        rd_ref,
    )


def initial_state(model: CoupledModel, ten: Tensioner) -> State:
    """The static state: platform offset, riser shape, strokes at the operating point."""
    nn = model.riser_x.size
    n_cyl = ten.cyl_x.size
    s_cyl = np.full(n_cyl, model.static_stroke)
    hyd = np.zeros(n_cyl)
    for k in range(n_cyl):
        if ten.active[k]:
            hyd[k] = hydraulic(ten, s_cyl[k], 0.0)
    scalar = np.zeros(kernel.N_SCALARS)
    x = model.platform_offset.copy()
    cx, cy, cz = model.connection
    z_conn = x[2] + x[3] * cy - x[4] * cx + cz
    scalar[kernel.STROKE] = ten.s_ref + (z_conn - model.riser_z[-1]) - ten.rd_ref
    scalar[kernel.TENSION] = scalar[kernel.HYD_FORCE] = hyd.sum()
    return State(
        x,
        np.zeros(6),
        np.zeros(model.platform.radiation.a.shape[0]),
        model.riser_x.copy(),
        model.riser_z.copy(),
        np.zeros(nn),
        np.zeros(nn),
        s_cyl,
        np.zeros(n_cyl),
        np.zeros(n_cyl, dtype=np.bool_),
        np.zeros(n_cyl),
        hyd.copy(),
        hyd.copy(),
        scalar,
    )


def workspace(model: CoupledModel, n_cyl: int) -> Work:
    nn = model.riser_x.size
    ne = nn - 1
    lines = model.mooring.n_lines if model.mooring is not None else 0
    strips = model.platform.fluid_velocity.shape[1]
    n_rad = model.platform.radiation.a.shape[0]

    def node() -> np.ndarray:
        return np.zeros(nn)

    def element() -> np.ndarray:
        return np.zeros(ne)

    return Work(  # type: ignore[call-arg]
        *(node() for _ in range(14)),
        *(element() for _ in range(4)),
        *(node() for _ in range(6)),
        np.zeros((nn, 15)),
        np.zeros((nn, 4)),
        np.zeros(6),
        np.zeros((strips, 3)),
        np.zeros(6),
        np.zeros(lines),
        np.zeros((9, 4)),
        np.zeros(6),
        np.zeros(6),
        np.zeros(n_rad),
        np.zeros(6),
        np.zeros(n_cyl),
        np.zeros(n_cyl),
        np.zeros(n_cyl, dtype=np.bool_),
        np.zeros(n_cyl),
        np.zeros(3 * n_cyl),
        np.zeros(6),
        node(),
        node(),
        np.zeros((6, n_cyl)),
        np.zeros(4),
    )


def outputs(model: CoupledModel, win: Window, n_probes: int, n_out: int | None = None) -> Outputs:
    """Output buffers; ``n_out`` sample rows (default: every sample of the run)."""
    n_out = model.n_steps // model.stride + 1 if n_out is None else n_out
    nn = model.riser_x.size
    lines = model.mooring.n_lines if model.mooring is not None else 0
    stats = np.zeros(kernel.N_STATS)
    for name in reference.STATS:
        if name.endswith("_min"):
            stats[reference.STAT[name]] = np.inf
        elif name.endswith("_max") and name not in (
            "flex_upper_max",
            "flex_lower_max",
            "mooring_tension_max",
        ):
            stats[reference.STAT[name]] = -np.inf
    n_series = max(model.n_steps - win.i_stats + 1, 0)
    return Outputs(
        np.full((n_out, 6), np.nan),
        np.full((n_out, len(reference.SCALARS)), np.nan),
        np.full((n_out, lines), np.nan),
        np.full((n_out, nn - 1), np.nan),
        np.full((n_out, nn), np.nan),
        np.full((n_out, model.tensioner.n_cylinders), np.nan),
        stats,
        np.zeros((MAX_STICK_EVENTS, 4)),
        np.zeros((MAX_STOP_EVENTS, 3)),
        np.full(n_series, np.nan),
        np.full(n_series, np.nan),
        np.full((n_series, n_probes), np.nan),
        np.full((n_series, n_probes), np.nan),
    )
