"""Emergency-disconnect runs (docs/theory.md#emergency-disconnect): the connected coupled run
to the release, then the released riser with the LMRP, valve and mud column.

The connected part is :func:`tensim.solver.imex_kernel.run_imex`, unchanged, on a resumable
state; :class:`ConnectedState` is that state at ``disconnect.settle_time`` (or the release
time), which a phase study copies so that every phase branches from one steady state. From
the release :func:`tensim.solver.release_kernel.run_release` advances the same state with the
released model (docs/theory.md#lmrp-release), on a short step while the release transient
lasts (docs/theory.md#release-time-step).
"""

from __future__ import annotations

import copy
import math
import time as wallclock
from typing import Any, NamedTuple

import numpy as np

from tensim.case.schema import Case
from tensim.errors import RunError
from tensim.physics.lmrp import lmrp_properties
from tensim.physics.tensioner import hp_pressure_raw
from tensim.result import Result
from tensim.solver import coupled_kernel as kernel
from tensim.solver import imex_inputs as inputs
from tensim.solver import imex_kernel
from tensim.solver import release_kernel as rk
from tensim.solver.connected_cache import ConnectedState, Store, cached_connected
from tensim.solver.coupled_model import CoupledModel, build_coupled_model


class Release(NamedTuple):
    """Inputs of the released phase (SI); ``caps`` (n,) is scratch of the valve's cap."""

    t_release: float
    ramp: float
    sub: int  # sub-steps per outer step while resolving the release
    i_fine_end: int
    lmrp_weight: float
    lmrp_cd: float
    lmrp_area: float
    contact_k: float
    contact_c: float
    safe_clearance: float
    rho_w: float
    g: float
    has_valve: bool
    open_area: float
    min_area: float
    cd: float
    lag: float
    closing_time: float
    trigger: int  # 0 none, 1 command, 2 stroke rate
    threshold: float
    rho_oil: float
    k_line: float
    line_area: float
    p_floor: float
    column: bool
    rho_mud: float
    bore_area: float
    bore_diameter: float
    viscosity: float
    darcy: float  # < 0: Churchill
    k_exit: float
    collapse_pressure: float
    caps: np.ndarray
    x_old: np.ndarray  # (nodes,) scratch: positions before a step (energy balance)
    z_old: np.ndarray


def collapse_pressure(outer: float, inner: float, youngs: float, yield_strength: float) -> float:
    """Elastic-plastic collapse pressure [Pa] (API RP 1111 / 2RD form):
    ``P_y P_e / sqrt(P_y^2 + P_e^2)``, ``P_e = 2 E (t/D)^3 / (1 - nu^2)``, ``P_y = 2 s_y t/D``,
    nu = 0.3."""
    t_over_d = 0.5 * (outer - inner) / outer
    p_e = 2.0 * youngs * t_over_d**3 / (1.0 - 0.3**2)
    p_y = 2.0 * yield_strength * t_over_d
    return p_y * p_e / math.sqrt(p_y**2 + p_e**2)


def released_riser(model: CoupledModel, rs: inputs.Riser, column: bool) -> tuple[inputs.Riser, Any]:
    """The riser inputs after release: steel-only axial mass and weight when the contents are
    a column (the contents' mass and their weight in excess of the displaced sea water
    removed), the LMRP's mass and added mass on node 0. Returns (riser, contents per node)."""
    case = model.case
    assert case.disconnect is not None and case.riser is not None
    r = model.riser
    env = case.environment
    bore = math.pi / 4.0 * r.inner_diameter**2
    lumped = np.zeros(r.rest_length.size + 1)
    lumped[:-1] += 0.5 * r.rest_length
    lumped[1:] += 0.5 * r.rest_length
    contents = r.internal_fluid_density * bore * lumped
    mass = rs.node_mass.copy()
    weight = rs.node_weight.copy()
    if column:
        mass -= contents
        weight -= contents * env.gravity - env.water_density * bore * env.gravity * rs.wet_length
    lm = case.disconnect.lmrp
    added, _ = lmrp_properties(
        lm.mass, lm.volume, lm.added_mass, lm.submerged_weight, env.water_density, env.gravity
    )
    mass[0] += lm.mass + added
    return rs._replace(node_mass=mass, node_weight=weight), contents


def release_inputs(
    model: CoupledModel, rs_rel: inputs.Riser, t_release: float, i_release: int, n_cyl: int
) -> Release:
    """The :class:`Release` tuple of a case at release step ``i_release``."""
    case = model.case
    dc, mud, env = case.disconnect, case.mud, case.environment
    assert dc is not None and case.tensioner is not None and case.riser is not None
    r = model.riser
    column = mud is None or mud.model == "column"
    steel = r.steel_area * case.riser.density
    impedance = math.sqrt(float(r.axial_stiffness[0]) * steel)
    top_mass = float(rs_rel.node_mass[-1])
    rule = top_mass / (5.0 * impedance)
    if dc.ramp > 0.0:
        rule = min(rule, dc.ramp / 5.0)
    sub = max(1, math.ceil(model.dt / rule - 1e-9))
    wave = math.sqrt(float(r.axial_stiffness[0]) / steel)
    resolved = (
        dc.resolved_time if dc.resolved_time is not None else 3.0 * case.riser.length / wave + 1.0
    )
    i_fine_end = i_release + math.ceil(resolved / model.dt - 1e-9)
    lm = dc.lmrp
    _, weight = lmrp_properties(
        lm.mass, lm.volume, lm.added_mass, lm.submerged_weight, env.water_density, env.gravity
    )
    valve = case.tensioner.anti_recoil
    trigger = {"none": 0, "command": 1, "stroke_rate": 2}[valve.trigger] if valve else 0
    line = valve.line_loss if valve is not None else None
    return Release(
        t_release,
        dc.ramp,
        sub,
        i_fine_end,
        weight,
        lm.drag_coefficient,
        lm.drag_area,
        dc.contact_stiffness,
        dc.contact_damping,
        dc.safe_clearance,
        env.water_density,
        env.gravity,
        valve is not None,
        valve.open_area if valve else 1.0,
        valve.min_area if valve else 1.0,
        valve.discharge_coefficient if valve else 1.0,
        valve.lag if valve else 0.0,
        valve.closing_time if valve else 0.0,
        trigger,
        valve.threshold if valve and valve.threshold is not None else math.inf,
        valve.oil_density if valve else 850.0,
        line.loss_coefficient if line else 0.0,
        line.area if line else 1.0,
        valve.cavitation_pressure if valve else 0.0,
        column,
        r.internal_fluid_density,
        math.pi / 4.0 * r.inner_diameter**2,
        r.inner_diameter,
        mud.viscosity if mud is not None else 0.03,
        mud.darcy_factor if mud is not None and mud.darcy_factor is not None else -1.0,
        mud.exit_loss if mud is not None else 1.0,
        collapse_pressure(
            r.outer_diameter, r.inner_diameter, case.riser.youngs_modulus, dc.riser_yield_strength
        ),
        np.zeros(n_cyl),
        np.zeros(r.rest_length.size + 1),
        np.zeros(r.rest_length.size + 1),
    )


def _release_scalars(rel: Release, st: inputs.State, rs_contents: np.ndarray) -> np.ndarray:
    """Initial release scalars: latched height, column at the pipe's velocity, extremes."""
    rsc = np.zeros(rk.N_RELEASE_SCALARS)
    rsc[rk.Z_LATCH] = st.rz[0]
    h0 = float(st.rz[-1] - st.rz[0])
    rsc[rk.H_MUD] = rsc[rk.H_MUD0] = h0
    rsc[rk.W_COL] = float(np.sum(rs_contents * st.vz) / np.sum(rs_contents))
    rsc[rk.T_TRIGGER] = rel.t_release if rel.trigger == 1 else math.inf
    rsc[rk.AREA] = rel.open_area
    for slot in (
        rk.CLEAR_MIN,
        rk.CLEAR_MIN_SAFE,
        rk.T_SAFE,
        rk.STROKE_MIN,
        rk.TEN_MIN,
        rk.P_MIN,
        rk.T_STOP,
    ):
        rsc[slot] = math.inf
    rsc[rk.TEN_MIN_ELEM] = -1.0
    rsc[rk.STROKE_RELEASE] = st.scalar[imex_kernel.STROKE]
    return rsc


def connection_heave(model: CoupledModel, platform: np.ndarray) -> np.ndarray:
    """Heave of the tensioner connection point [m] from sampled platform motions (n, 6)."""
    cx, cy, cz = model.connection
    return platform[:, 2] + platform[:, 3] * cy - platform[:, 4] * cx + cz


def phase_release_time(
    time: np.ndarray, heave: np.ndarray, period: float, t_fit: float, phase_deg: float, n: int
) -> float:
    """First time >= ``t_fit`` [s] at which the first harmonic of ``heave`` (fitted by least
    squares over the last ``n`` periods before ``t_fit``) has phase ``phase_deg``
    (0 deg: mean position moving up, ``A sin(w t + phi)``). The fit carries a mean and a
    linear drift, ``c0 + c1 (t - t_fit) + a cos(w t) + b sin(w t)``, so that a slow trend in
    the window (a tension set-down sinks the platform) does not bias the phase."""
    omega = 2.0 * math.pi / period
    keep = (time > t_fit - n * period - 1e-9) & (time <= t_fit + 1e-9)
    t = time[keep]
    basis = np.column_stack([np.ones_like(t), t - t_fit, np.cos(omega * t), np.sin(omega * t)])
    (_, _, a, b), *_ = np.linalg.lstsq(basis, heave[keep], rcond=None)
    phi = math.atan2(a, b)
    now = (omega * t_fit + phi) % (2.0 * math.pi)
    target = math.radians(phase_deg) % (2.0 * math.pi)
    return t_fit + ((target - now) % (2.0 * math.pi)) / omega


def _set_down_pressure(model: CoupledModel, tension: float) -> float:
    """HP pre-charge PA0 [Pa] giving the static tension ``tension`` [N] at the operating
    stroke (the constant ``P V^k`` lowered)."""
    t = model.tensioner
    s0 = model.static_stroke
    per_cylinder = tension / t.n_active
    lp = float(t.lp_pressure_at(s0)) * t.piston_area
    per_precharge = hp_pressure_raw(s0, t.rod_annulus_area, t.hp_volume, 1.0, t.gas_exponent)
    return (per_cylinder + lp) / (t.rod_annulus_area * per_precharge)


def run_connected(
    model: CoupledModel,
    stop_time: float,
    compiled: bool = True,
    connected: ConnectedState | None = None,
) -> ConnectedState:
    """The connected coupled run to ``stop_time`` [s]: from rest, or continuing ``connected``
    (advanced in place). A set-down (docs/theory.md#tension-set-down) lowers the pre-charge
    over its duration ending at the release ``time`` or the ``settle_time``, where that window
    lies in the run, and holds it after; the connected state cached before the window
    (:func:`pre_release_time`) is therefore free of it."""
    case = model.case
    dc = case.disconnect
    assert dc is not None
    win = inputs.window(model)
    pl, mo = inputs.platform_inputs(model), inputs.mooring_inputs(model)
    rs = inputs.riser_inputs(model, model.probes)
    if connected is None:
        ten = inputs.tensioner_inputs(model)
        st = inputs.initial_state(model, ten)
        wk = inputs.workspace(model, ten.cyl_x.size)
        out = inputs.outputs(model, win, model.probes[0].size)
        connected = ConnectedState(0, st, wk, out, ten, 0.0)
    ten, st, wk, out = connected.tensioner, connected.state, connected.work, connected.outputs
    function = imex_kernel.run_imex if compiled else imex_kernel.run_imex.py_func
    i_stop = int(round(stop_time / model.dt))
    down = dc.set_down
    start = dc.time if dc.time is not None else dc.settle_time
    assert start is not None
    i_end = int(round(start / model.dt))  # the set-down ends at the release or settle time
    i_down = i_end + 1 if down is None else int(round((start - down.duration) / model.dt))
    pa0 = _free_precharge(model)
    target = _set_down_pressure(model, down.tension) if down is not None else pa0
    started = wallclock.perf_counter()
    step = connected.step
    chunk = max(1, int(round(20.0 / model.dt)))
    while step < i_stop:
        if step >= i_down:  # set-down: the pre-charge lowered linearly, then held
            stop = min(step + 5, i_stop)
            fraction = min((stop - i_down) / max(i_end - i_down, 1), 1.0)
            ten.gas[3] = pa0 + (target - pa0) * fraction
        else:
            stop = min(step + chunk, i_down, i_stop)
        status, step, detail = function(win, pl, mo, rs, ten, st, wk, out, step, stop)
        if status != kernel.OK:
            raise RunError(
                f"the connected run before the disconnect failed (status {status})",
                time=step * model.dt,
                state=f"stroke {detail:.4f} m",
            )
    connected.step = step
    connected.wall += wallclock.perf_counter() - started
    return connected


def _free_precharge(model: CoupledModel) -> float:
    """HP pre-charge PA0 [Pa] of the case before any set-down."""
    return float(inputs.tensioner_inputs(model).gas[3])


def pre_release_time(case: Case) -> float:
    """End [s] of the connected run that does not depend on the disconnect section: the
    release time or settle time, minus the set-down's duration (with a release ``time`` and
    a ``settle_time``: the settle time)."""
    dc = case.disconnect
    assert dc is not None
    start = dc.time if dc.time is not None else dc.settle_time
    assert start is not None
    before = float(start) - (dc.set_down.duration if dc.set_down is not None else 0.0)
    if dc.time is not None and dc.settle_time is not None:
        return float(dc.settle_time)  # several release times share the state
    return before


def branch(model: CoupledModel, connected: ConnectedState, t_release: float) -> Result:
    """The disconnect at ``t_release`` [s] from a copy of a connected state: the connected run
    continued to the release step, then the released phase to ``solver.duration``."""
    cs = copy.deepcopy(connected)
    win = inputs.window(model)
    pl, mo = inputs.platform_inputs(model), inputs.mooring_inputs(model)
    rs = inputs.riser_inputs(model, model.probes)
    ten, st, wk, out = cs.tensioner, cs.state, cs.work, cs.outputs
    i_release = max(int(math.ceil(t_release / model.dt - 1e-9)), cs.step)
    if i_release >= model.n_steps:
        raise RunError(
            f"the release at t = {i_release * model.dt:.3f} s (disconnect.phase_deg after "
            f"settle_time, or disconnect.time) is not before solver.duration "
            f"({model.n_steps * model.dt:.3f} s): lengthen solver.duration",
            time=cs.step * model.dt,
        )
    started = wallclock.perf_counter()
    if i_release > cs.step:
        status, _, _ = imex_kernel.run_imex(win, pl, mo, rs, ten, st, wk, out, cs.step, i_release)
        if status != kernel.OK:
            raise RunError("the connected run before the disconnect failed", time=t_release)
    t_release = i_release * model.dt
    column = model.case.mud is None or model.case.mud.model == "column"
    rs_rel, contents = released_riser(model, rs, column)
    rel = release_inputs(model, rs_rel, t_release, i_release, ten.cyl_x.size)
    pl_fine = inputs.platform_inputs(model, model.dt / rel.sub)  # same radiation coordinates
    rsc = _release_scalars(rel, st, contents)
    n_out = model.n_steps // model.stride + 1
    rout = np.full((n_out, len(rk.RELEASE_CHANNELS)), np.nan)
    trace = np.full(((rel.i_fine_end - i_release) * rel.sub + 1, len(rk.TRACE)), np.nan)
    status, steps, detail = rk.run_release(
        win,
        pl_fine,
        pl,
        mo,
        rs_rel,
        ten,
        rel,
        st,
        wk,
        out,
        rsc,
        rout,
        trace,
        i_release,
        model.n_steps,
    )
    wall = cs.wall + wallclock.perf_counter() - started
    result = _result(model, out, rsc, rout, trace, rel, status, steps, detail, wall)
    result.metadata["connected_state_cached"] = connected.cached
    return result


def _result(model, out, rsc, rout, trace, rel, status, steps, detail, wall) -> Result:
    from tensim.solver.coupled import _channels, _summary

    buffers = dict(out._asdict())
    buffers["stats"] = out.stats[: len(kernel.STATS)]
    n_out = steps // model.stride + 1
    time, channels = _channels(model, buffers, n_out)
    channels["riser_bending_moment"] = buffers["moment"][:n_out]
    for i, name in enumerate(rk.RELEASE_CHANNELS):
        channels[name] = rout[:n_out, i]
    summary = _summary(model, buffers, wall, steps)
    summary.update(disconnect_summary(model, rsc, rel))
    n_trace = int(rsc[rk.N_TRACE])
    metadata: dict[str, Any] = {"complete": status == kernel.OK, "wall_time": wall}
    static = {"riser_node_z": model.riser_z.copy()}
    result = Result(model.case.name, time, channels, summary, metadata, static)
    result.series = {name: trace[:n_trace, i] for i, name in enumerate(rk.TRACE)}
    if status != kernel.OK:
        raise RunError(
            f"the released riser failed (kernel status {status})",
            time=steps * model.dt,
            state=f"stroke {detail:.4f} m",
            partial=result,
        )
    return result


def _trigger_time(rsc: np.ndarray, rel: Release) -> float:
    """Time [s] after release at which the valve was triggered (nan: never, or no valve)."""
    t = rsc[rk.T_TRIGGER]
    return float(t - rel.t_release) if rel.has_valve and math.isfinite(t) else math.nan


def _clearance_min(rsc: np.ndarray) -> float:
    """Smallest LMRP clearance [m] once it first reached the safe clearance (it may come
    back down), else after lift-off (nan: never lifted off)."""
    if math.isfinite(rsc[rk.T_SAFE]):
        return float(rsc[rk.CLEAR_MIN_SAFE])
    return float(rsc[rk.CLEAR_MIN]) if rsc[rk.LIFTED] > 0 else math.nan


def disconnect_summary(model: CoupledModel, rsc: np.ndarray, rel: Release) -> dict[str, Any]:
    """Summary columns of the disconnect and ``disconnect_status`` (first failed criterion)."""
    case = model.case
    assert case.disconnect is not None
    limit = model.tensioner.stroke_limit
    element = int(rsc[rk.TEN_MIN_ELEM])
    arc = model.riser.arc_length
    elevation = 0.5 * (arc[element] + arc[element + 1]) if element >= 0 else math.nan
    mud = (rsc[rk.H_MUD0] - rsc[rk.H_MUD]) * rel.bore_area if rel.column else 0.0
    values: dict[str, Any] = {
        "release_time": rel.t_release,
        "lmrp_clearance_min": _clearance_min(rsc),
        "recontact": int(rsc[rk.N_RECONTACT]),
        "recontact_velocity": rsc[rk.IMPACT_V],
        "time_to_safe_clearance": rsc[rk.T_SAFE],
        "stroke_min": rsc[rk.STROKE_MIN],
        "stroke_margin": rsc[rk.STROKE_MIN] + limit,
        "stroke_travel": rsc[rk.STROKE_RELEASE] - rsc[rk.STROKE_MIN],
        "end_stop_velocity": rsc[rk.STOP_V] if rsc[rk.STOP_HIT] > 0 else math.nan,
        "end_stop_force": rsc[rk.STOP_F] if rsc[rk.STOP_HIT] > 0 else math.nan,
        "riser_effective_tension_min": rsc[rk.TEN_MIN],
        "riser_effective_tension_min_elevation": elevation,
        "riser_effective_tension_min_time": rsc[rk.TEN_MIN_TIME],
        "ring_velocity_max": rsc[rk.RING_V_MAX],
        "ring_acceleration_max": rsc[rk.RING_A_MAX],
        "ring_velocity_max_after_closing": rsc[rk.RING_V_CLOSED] if rel.has_valve else math.nan,
        "valve_trigger_time": _trigger_time(rsc, rel),
        "cylinder_pressure_min": rsc[rk.P_MIN],
        "mud_discharged": mud,
        "collapse_utilisation_max": rsc[rk.COLLAPSE_MAX] if rel.column else math.nan,
        "release_substeps": rel.sub,
    }
    failed = {
        "safe_clearance": not math.isfinite(rsc[rk.T_SAFE]),
        "no_recontact": rsc[rk.N_RECONTACT] > 0,
        "no_compression": rsc[rk.TEN_MIN] < 0.0,
        "stroke_margin": rsc[rk.STOP_HIT] > 0,
        "no_cavitation": rel.has_valve and rsc[rk.P_MIN] <= rel.p_floor * (1 + 1e-9),
        "collapse": rel.column and rsc[rk.COLLAPSE_MAX] >= 1.0,
    }
    status = "pass"
    for name in case.disconnect.criteria:
        if failed[name]:
            status = name
            break
    values["disconnect_status"] = status
    return values


def release_time_of(model: CoupledModel, connected: ConnectedState) -> float:
    """Release time [s] of the case: ``disconnect.time``, or the phase's time after the
    settle time (fitted on the connected samples up to it)."""
    dc = model.case.disconnect
    assert dc is not None
    if dc.time is not None:
        return float(dc.time)
    assert dc.settle_time is not None and dc.phase_deg is not None
    n = (connected.step - 1) // model.stride + 1  # samples observed before the stop step
    time = model.dt * model.stride * np.arange(n)
    heave = connection_heave(model, connected.outputs.platform[:n])
    t_fit = connected.step * model.dt
    period = model.cycle_period
    t_release = phase_release_time(time, heave, period, t_fit, dc.phase_deg, dc.fit_periods)
    if not math.isfinite(t_release):
        raise RunError(
            f"disconnect.phase_deg: no heave harmonic to take a phase from (wave period "
            f"{period} s): give disconnect.time instead",
            time=t_fit,
        )
    return t_release


def run_disconnect(case: Case, progress: Any = None, store: Store | None = None) -> Result:
    """A coupled case with a ``disconnect`` section (module docstring): the connected state
    before any set-down through ``store`` (docs/theory.md#connected-state-cache; None:
    computed), then the set-down, the phase fit and the release."""
    model = build_coupled_model(case)
    dc = case.disconnect
    assert dc is not None
    start = dc.time if dc.time is not None else dc.settle_time
    assert start is not None
    connected = cached_connected(model, pre_release_time(case), run_connected, store)
    connected = run_connected(model, start, connected=connected)
    return branch(model, connected, release_time_of(model, connected))
