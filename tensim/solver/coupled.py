"""Coupled runs
(docs/theory.md#coupled-integrator): statics, the compiled loop, channels and summary.

``run_coupled(case)`` builds the :class:`~tensim.solver.coupled_model.CoupledModel`, runs
:func:`~tensim.solver.coupled_kernel.run_kernel` and returns a :class:`Result` whose
summary holds the statistics of every step after ``output.transient`` (tension, stroke,
relative displacement, riser top and bottom tension, flex-joint angles, mooring tension),
the stick-slip events and the energy per cycle; envelopes along the riser (bending moment,
von Mises stress) are taken on the output samples.
"""

from __future__ import annotations

import logging
import math
import time as wallclock
from collections.abc import Callable
from typing import Any

import numpy as np

from tensim.case.schema import Case
from tensim.errors import RunError
from tensim.model.time_step import imex_inclination_limit, onset_substeps
from tensim.physics.riser_stress import ALLOWABLE_FRACTION, fibre_von_mises_squared
from tensim.post.stats import summary_defaults
from tensim.result import Result
from tensim.solver import coupled_kernel as kernel
from tensim.solver.coupled_model import CoupledModel, build_coupled_model, kinematics_block

LOG = logging.getLogger(__name__)

#: Simulated time per chunk of the imex loop [s] (progress and interruption points).
CHUNK_TIME = 20.0
#: Simulated time per kinematics table of a long run [s] (``kinematics_blocked``).
BLOCK_TIME = 800.0
#: Output samples per block of the riser envelopes (bounded memory on long runs).
ENVELOPE_ROWS = 4096
#: Status of a run stopped by Ctrl-C.
INTERRUPTED = 99
Progress = Callable[[float, float, float], None]
#: ``emit(buffers, first, count)``: output samples handed over per chunk (streamed runs).
Emit = Callable[[dict[str, np.ndarray], int, int], None]
#: ``sink(time, channels)``: receives the output samples of a streamed run per chunk.
Sink = Callable[[np.ndarray, dict[str, np.ndarray]], None]
#: The sample buffers of the loop (the others are statistics, events and series).
REFERENCE_SAMPLES = ("platform", "scalars", "mooring", "tension", "moment", "cylinder")

#: Regular waves: the two halves of the statistics window must agree within this
#: (docs/theory.md#statistics).
TRANSIENT_TOLERANCE = 0.01


def _arguments(model: CoupledModel, buffers: dict[str, np.ndarray]) -> tuple[Any, ...]:
    """Positional arguments of the reference kernel, from the imex loop's named inputs."""
    from tensim.solver import imex_inputs as inputs

    win = inputs.window(model)
    pl = inputs.platform_inputs(model)
    mo = inputs.mooring_inputs(model)
    rs = inputs.riser_inputs(model, model.probes)
    if model.kinematics_blocked:  # the reference kernel reads whole-run tables
        _, fluid, _, ufl = kinematics_block(model, 0.0, model.duration)
        pl, rs = pl._replace(ufl=ufl), rs._replace(fluid=fluid)
    ten = inputs.tensioner_inputs(model)
    return (
        win.n_steps,
        win.dt,
        win.stride,
        win.i_stats,
        win.i_energy,
        win.i_half,
        *pl[:16],  # inv .. block_out
        pl.exc,
        pl.ufl,
        pl.half_dt,
        model.platform_offset.copy(),
        pl.connection,
        pl.d,
        *mo,
        rs.rest_length,
        rs.axial_stiffness,
        rs.axial_damping,
        rs.bend_stiffness,
        rs.bend_damping,
        rs.added_mass,
        rs.node_mass,
        rs.mass_coupling,
        rs.node_weight,
        rs.diameter,
        rs.wet_length,
        rs.cd,
        rs.ca,
        rs.cdax,
        rs.fluid,
        rs.load_dt,
        model.riser_x.copy(),
        model.riser_z.copy(),
        *ten[:20],  # gas .. rd_ref
        ten.cyl_x,
        ten.cyl_y,
        ten.active,
        ten.rd_ref_cyl,
        np.full(ten.cyl_x.size, model.static_stroke),
        buffers["platform"],
        buffers["scalars"],
        buffers["mooring"],
        buffers["tension"],
        buffers["moment"],
        buffers["cylinder"],
        buffers["stats"],
        buffers["events"],
        buffers["stops"],
    )


def _buffers(model: CoupledModel) -> dict[str, np.ndarray]:
    """Output buffers of the reference kernel (the imex outputs without the series)."""
    from tensim.solver import imex_inputs as inputs

    out = inputs.outputs(model, inputs.window(model), 0)
    buffers = {name: getattr(out, name) for name in inputs.REFERENCE_OUTPUTS}
    buffers["stats"] = buffers["stats"][: len(kernel.STATS)].copy()
    return buffers


def simulate(
    model: CoupledModel,
    compiled: bool = True,
    progress: Progress | None = None,
    emit: Emit | None = None,
) -> tuple[dict[str, np.ndarray], int, int, float, float]:
    """Run the loop of the case's integrator; returns (buffers, status, steps done, detail,
    wall time [s]). ``progress(simulated, duration, wall)`` [s] is called between chunks
    (imex). ``emit(buffers, first, count)``: the samples are handed over after each chunk
    (rows 0 .. count-1 hold samples first .. first+count-1) and the sample buffers hold one
    chunk only (imex; the reference scheme emits everything at the end)."""
    if model.case.solver.integrator == "imex":
        return simulate_imex(model, compiled, progress, emit)
    buffers = _buffers(model)
    arguments = _arguments(model, buffers)
    function = kernel.run_kernel if compiled else kernel.run_kernel.py_func
    started = wallclock.perf_counter()
    status, steps, detail = function(*arguments)
    wall = wallclock.perf_counter() - started
    if emit is not None:
        emit(buffers, 0, int(steps) // model.stride + 1)
    return buffers, int(status), int(steps), float(detail), wall


def simulate_imex(
    model: CoupledModel,
    compiled: bool = True,
    progress: Progress | None = None,
    emit: Emit | None = None,
) -> tuple[dict[str, np.ndarray], int, int, float, float]:
    """The imex loop in chunks of ``CHUNK_TIME`` simulated seconds over a resumable state.

    Ctrl-C between or inside a chunk stops the run cleanly: the status is ``INTERRUPTED``
    and the buffers hold everything up to the last finished chunk.
    """
    from tensim.solver import imex_inputs as inputs
    from tensim.solver import imex_kernel

    win = inputs.window(model)
    probes = model.probes
    ten = inputs.tensioner_inputs(model)
    chunk = max(1, int(round(CHUNK_TIME / model.dt)))
    rows = chunk // model.stride + 2 if emit is not None else None
    args: tuple[Any, ...] = (
        win,
        inputs.platform_inputs(model),
        inputs.mooring_inputs(model),
        inputs.riser_inputs(model, probes),
        ten,
        inputs.initial_state(model, ten),
        inputs.workspace(model, ten.cyl_x.size),
        inputs.outputs(model, win, probes[0].size, rows),
    )
    function = imex_kernel.run_imex if compiled else imex_kernel.run_imex.py_func
    step, status, detail = 0, kernel.OK, 0.0
    if compiled:  # load the compiled loop from numba's cache before the clock starts
        function(*args, 0, 0)
    started = wallclock.perf_counter()
    outside = 0.0  # kinematics tables and streamed samples: not the time loop's
    try:
        while step < model.n_steps and status == kernel.OK:
            stop = min(step + chunk, model.n_steps)
            mark = wallclock.perf_counter()
            if model.kinematics_blocked and not _covered(model, args, step, stop):
                args = _without_tables(args)  # free the old block before the next is built
                args = _with_block(model, args, step, stop)
            outside += wallclock.perf_counter() - mark
            status, step, detail = function(*args, step, stop)
            mark = wallclock.perf_counter()
            if emit is not None:
                args = _emit_samples(model, args, step, emit)
            outside += wallclock.perf_counter() - mark
            if progress is not None:
                progress(step * model.dt, model.duration, wallclock.perf_counter() - started)
    except KeyboardInterrupt:
        status = INTERRUPTED
    wall = wallclock.perf_counter() - started - outside
    out = args[-1]
    buffers = dict(out._asdict())
    buffers["outside_wall"] = np.array([outside])
    buffers["moment_max"] = np.array([out.stats[imex_kernel.STAT_MOMENT_MAX]])
    slots = [
        imex_kernel.STAT_STRESS_SQUARED_MAX,
        imex_kernel.STAT_STRESS_ELEMENT,
        imex_kernel.STAT_STRESS_TIME,
    ]
    buffers["stress_max"] = out.stats[slots].copy()
    buffers["stats"] = out.stats[: len(kernel.STATS)]
    return buffers, int(status), int(step), float(detail), wall


def _emit_samples(model: CoupledModel, args: tuple[Any, ...], step: int, emit: Emit) -> tuple:
    """Hand the samples written so far (states up to ``step - 1``, or ``step`` at the end
    of the run) to ``emit`` and move the sample buffers on to the next ones."""
    win, out = args[0], args[-1]
    last = step if step >= model.n_steps else step - 1
    end = last // model.stride + 1
    count = end - win.sample0
    if count > 0:
        emit(dict(out._asdict()), win.sample0, count)
        for name in REFERENCE_SAMPLES:
            getattr(out, name).fill(np.nan)
    return (win._replace(sample0=end), *args[1:])


def _covered(model: CoupledModel, args: tuple[Any, ...], start: int, stop: int) -> bool:
    """True if the loop's kinematics tables cover steps ``start .. stop`` (the last observed
    state at ``stop`` included), with a row either side for the interpolation."""
    pl, rs = args[1], args[3]
    t_start, t_stop = start * model.dt, (stop + 1) * model.dt
    return rs.fluid.shape[0] > 0 and (
        (rs.fluid_row0 + 1) * model.load_dt <= t_start
        and (rs.fluid_row0 + rs.fluid.shape[0] - 3) * model.load_dt >= t_stop
        and (pl.ufl_row0 + 1) * pl.half_dt <= t_start
        and (pl.ufl_row0 + pl.ufl.shape[0] - 3) * pl.half_dt >= t_stop
    )


def _without_tables(args: tuple[Any, ...]) -> tuple[Any, ...]:
    """The loop's inputs with empty kinematics tables (no rows; not views of the old ones,
    which are freed)."""
    win, pl, mo, rs, *rest = args
    pl = pl._replace(ufl=np.zeros((0, *pl.ufl.shape[1:]), dtype=pl.ufl.dtype))
    rs = rs._replace(fluid=np.zeros((0, *rs.fluid.shape[1:]), dtype=rs.fluid.dtype))
    return (win, pl, mo, rs, *rest)


def _with_block(model: CoupledModel, args: tuple[Any, ...], start: int, stop: int) -> tuple:
    """The loop's inputs with kinematics tables over ``BLOCK_TIME`` from step ``start``
    (at least to ``stop``, see :func:`_covered`) for a model with ``kinematics_blocked``
    (the longer the block, the less its chirp-z sums cost per sample:
    docs/theory.md#hydrodynamic-loads)."""
    win, pl, mo, rs, *rest = args
    t_start, t_stop = start * model.dt, (stop + 1) * model.dt
    end = min(max(t_stop, t_start + BLOCK_TIME), model.duration + model.dt)
    r0, fluid, h0, ufl = kinematics_block(model, t_start, end)
    pl = pl._replace(ufl=ufl, ufl_row0=float(h0))
    rs = rs._replace(fluid=fluid, fluid_row0=float(r0))
    return (win, pl, mo, rs, *rest)


_FAILURES = {
    INTERRUPTED: "interrupted (Ctrl-C)",
    kernel.NOT_FINITE: "the solution diverged (not a finite number)",
    kernel.GAS_VOLUME: "a tensioner gas volume reached zero",
    kernel.END_STOP_TRAVEL: "stroke past the end stop's travel",
}


def _failure(model: CoupledModel, status: int, steps: int, detail: float) -> str:
    if status == kernel.MOORING_TABLE:
        return f"mooring line {int(detail) + 1} left its fairlead-force table"
    text = _FAILURES.get(status, f"kernel status {status}")
    if status == kernel.END_STOP_TRAVEL:
        text += f" (+-{model.tensioner.travel_limit:.3f} m)"
    return text


def _channels(
    model: CoupledModel, buffers: dict[str, np.ndarray], n_out: int, first: int = 0
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Time [s] and channels of ``n_out`` samples from buffer row 0 (sample ``first``)."""
    time = model.dt * model.stride * (first + np.arange(n_out))
    channels: dict[str, np.ndarray] = {}
    scalars = buffers["scalars"][:n_out]
    for i, name in enumerate(kernel.SCALARS):
        channels[name] = scalars[:, i]
    tensioner = model.tensioner
    channels["hp_pressure"] = tensioner.hp_pressure_at(channels["stroke"])
    channels["lp_pressure"] = tensioner.lp_pressure_at(channels["stroke"])
    for i, name in enumerate(("surge", "sway", "heave", "roll", "pitch", "yaw")):
        channels[name] = buffers["platform"][:n_out, i]
    eta = np.interp(
        time, model.load_dt * np.arange(model.wave_elevation.size), model.wave_elevation
    )
    channels["wave_elevation"] = eta
    for line in range(buffers["mooring"].shape[1]):
        channels[f"mooring_tension_{line + 1}"] = buffers["mooring"][:n_out, line]
    channels["cylinder_stroke"] = buffers["cylinder"][:n_out]  # NaN for failed cylinders
    channels["riser_effective_tension"] = buffers["tension"][:n_out]
    return time, channels


def _riser_envelopes(
    model: CoupledModel, channels: dict[str, np.ndarray], keep: np.ndarray
) -> dict[str, float]:
    """Bending moment [N m] and von Mises stress [Pa] maxima over the kept output samples
    (the reference integrator's envelopes; the same stress law as the every-step one), in
    blocks of rows (bounded memory)."""
    from tensim.solver.imex_inputs import section_stress_inputs

    offset, hoop, radial, fibre = section_stress_inputs(model)
    rows = np.flatnonzero(keep)
    squared_max, moment_max = -math.inf, -math.inf
    for start in range(0, rows.size, ENVELOPE_ROWS):
        block = rows[start : start + ENVELOPE_ROWS]
        moment = np.abs(channels["riser_bending_moment"][block])
        element_moment = np.maximum(moment[:, 1:], moment[:, :-1])
        axial = (channels["riser_effective_tension"][block] + offset) * fibre[0]
        squared = np.maximum(
            fibre_von_mises_squared(axial, element_moment * fibre[1], hoop[:, 0], radial[:, 0]),
            fibre_von_mises_squared(axial, element_moment * fibre[2], hoop[:, 1], radial[:, 1]),
        )
        squared_max = max(squared_max, _finite_max(squared))
        moment_max = max(moment_max, _finite_max(moment))
    return {  # a failed run's samples end in NaN; none finite: NaN
        "riser_stress_max": math.sqrt(squared_max) if squared_max >= 0.0 else math.nan,
        "riser_bending_moment_max": moment_max if moment_max >= 0.0 else math.nan,
    }


def _finite_max(values: np.ndarray) -> float:
    """Largest finite entry of ``values``, -inf if there is none."""
    finite = values[np.isfinite(values)]
    return float(finite.max()) if finite.size else -math.inf


def _stress_summary(model: CoupledModel, stress: np.ndarray) -> dict[str, float]:
    """The every-step von Mises maximum [Pa] (from its square), where and when it occurred,
    and the utilisation against the API RP 16Q allowable (docs/reliability.md#riser-stress)."""
    riser = model.case.riser
    assert riser is not None
    if not np.isfinite(stress[0]) or stress[0] <= 0.0:
        return {}
    peak = math.sqrt(stress[0])
    element = int(stress[1])
    lengths = model.riser.rest_length
    allowable = ALLOWABLE_FRACTION[riser.operating_mode] * riser.yield_stress
    return {
        "riser_stress_max": peak,
        "riser_stress_max_elevation": float(np.sum(lengths[:element]) + 0.5 * lengths[element]),
        "riser_stress_max_time": float(stress[2]),
        "riser_utilisation_max": peak / allowable,
    }


def _summary(
    model: CoupledModel, buffers: dict[str, np.ndarray], wall: float, steps: int
) -> dict[str, Any]:
    st = dict(zip(kernel.STATS, buffers["stats"], strict=True))
    count = max(st["count"], 1.0)
    summary = summary_defaults()
    mean = st["tension_sum"] / count
    summary.update(
        case=model.case.name,
        model=model.tensioner.model,
        tension_min=st["tension_min"],
        tension_max=st["tension_max"],
        tension_mean=mean,
        tension_std=math.sqrt(max(st["tension_sumsq"] / count - mean * mean, 0.0)),
        tension_range=st["tension_max"] - st["tension_min"],
        stroke_min=st["stroke_min"],
        stroke_max=st["stroke_max"],
        stroke_mean=st["stroke_sum"] / count,
        stroke_std=math.sqrt(
            max(st["stroke_sumsq"] / count - (st["stroke_sum"] / count) ** 2, 0.0)
        ),
        stroke_range=st["stroke_max"] - st["stroke_min"],
        relative_displacement_min=st["rd_min"],
        relative_displacement_max=st["rd_max"],
        stroke_limit_events=int(st["end_stop_events"]),
        mooring_tension_max=st["mooring_tension_max"] if model.mooring is not None else math.nan,
        flex_joint_angle_max=max(st["flex_upper_max"], st["flex_lower_max"]),
        simulated_time=steps * model.dt,
        wall_time=wall,
        realtime_factor=steps * model.dt / wall if wall > 0 else math.inf,
    )
    period = model.cycle_period
    energy_time = st["energy_time"]
    if math.isfinite(period) and energy_time > 0:
        summary["energy_per_cycle"] = st["friction_work"] * period / energy_time
        summary["tensioner_net_work_per_cycle"] = st["net_work"] * period / energy_time
    summary.update(
        riser_top_tension_min=st["top_tension_min"],
        riser_top_tension_max=st["top_tension_max"],
        riser_bottom_tension_min=st["bottom_tension_min"],
        riser_bottom_tension_max=st["bottom_tension_max"],
        riser_top_angle_range=st["top_angle_max"] - st["top_angle_min"],
        flex_joint_angle_upper_max=st["flex_upper_max"],
        flex_joint_angle_lower_max=st["flex_lower_max"],
        stuck_fraction=st["stuck_steps"] / count,
        stick_events=int(st["stick_events"]),
        static_tension=model.static_tension,
        static_stroke=model.static_stroke,
        static_relative_displacement=model.static_relative_displacement,
        static_heave=float(model.platform_offset[2]),
        transient=model.transient,
    )
    for name in (
        "work_excitation",
        "work_radiation",
        "work_hull_drag",
        "work_riser_hydro",
        "work_structural_damping",
    ):
        summary[name] = st[name]
    summary["work_friction"] = st["friction_work"]
    summary["energy_window"] = energy_time
    summary["transient_drift"] = _transient_drift(model, st)
    return summary


def _transient_drift(model: CoupledModel, st: dict[str, float]) -> float:
    """Relative change of the tension range between the two halves of the statistics window
    [-] (NaN when the run ended before one of them); a warning above
    ``TRANSIENT_TOLERANCE`` in regular waves (not yet steady)."""
    first = st["first_half_max"] - st["first_half_min"]
    second = st["second_half_max"] - st["second_half_min"]
    if math.isfinite(first) and math.isfinite(second):
        drift = abs(second - first) / max(abs(first), abs(second), 1e-300)
    else:  # the run ended before one of the halves
        drift = math.nan
    waves = model.case.waves
    regular = waves is not None and waves.kind in ("airy", "stokes2")
    if regular and math.isfinite(drift) and drift > TRANSIENT_TOLERANCE:
        LOG.warning(
            "%s: the tension range differs by %.2f %% between the two halves of the statistics "
            "window (tolerance %.0f %%): not yet steady; lengthen solver.duration or "
            "output.transient",
            model.case.name,
            100 * drift,
            100 * TRANSIENT_TOLERANCE,
        )
    return drift


def _series(model: CoupledModel, buffers: dict[str, np.ndarray], steps: int) -> dict[str, Any]:
    """Per-step records of the statistics window (time on the solver's step)."""
    i_stats = int(math.ceil(model.transient / model.dt - 1e-9))
    n = max(steps - i_stats + 1, 0)
    return {
        "time": model.dt * (i_stats + np.arange(n)),
        "tension": buffers["series_tension"][:n],
        "stroke": buffers["series_stroke"][:n],
        "probe_effective_tension": buffers["probe_tension"][:n],
        "probe_bending_moment": buffers["probe_moment"][:n],
    }


class _Streamed:
    """The ``emit`` of a streamed run: each chunk's channels go to ``sink(time, channels)``
    and the riser envelopes are accumulated over the statistics window."""

    def __init__(self, model: CoupledModel, sink: Sink) -> None:
        self.model, self.sink = model, sink
        self.envelopes = {"riser_stress_max": math.nan, "riser_bending_moment_max": math.nan}

    def __call__(self, buffers: dict[str, np.ndarray], first: int, count: int) -> None:
        time, channels = _channels(self.model, buffers, count, first)
        channels["riser_bending_moment"] = buffers["moment"][:count]
        self.sink(time, channels)
        keep = time >= self.model.transient - 1e-9
        if np.any(keep):
            for name, value in _riser_envelopes(self.model, channels, keep).items():
                self.envelopes[name] = float(np.fmax(self.envelopes[name], value))


def run_coupled(case: Case, progress: Progress | None = None, sink: Sink | None = None) -> Result:
    """Run a coupled ``platform`` + ``tensioner`` + ``riser`` (+ ``mooring``) case.

    ``sink(time, channels)``: the output samples are streamed to it chunk by chunk (the
    Result then holds no time series, only its summary and metadata)."""
    model = build_coupled_model(case)
    streamed = _Streamed(model, sink) if sink is not None else None
    buffers, status, steps, detail, wall = simulate(model, progress=progress, emit=streamed)
    n_out = steps // model.stride + 1 if streamed is None else 0
    time, channels = _channels(model, buffers, n_out)
    channels["riser_bending_moment"] = buffers["moment"][:n_out]
    summary = _summary(model, buffers, wall, steps)
    if streamed is None:
        keep = time >= model.transient - 1e-9
        summary.update(_riser_envelopes(model, channels, keep))
    else:
        summary.update(streamed.envelopes)
        channels = {}
    if "moment_max" in buffers:  # every-step envelopes of the imex loop
        summary["riser_bending_moment_max"] = float(buffers["moment_max"][0])
        summary.update(_stress_summary(model, buffers["stress_max"]))
    summary["solver_dt"] = model.dt
    # the riser's sub-steps of a step with a stick onset (docs/theory.md#stick-onset-sub-steps)
    imex = model.case.solver.integrator == "imex"
    summary["solver_inner_dt"] = model.dt / onset_substeps(model.dt) if imex else math.nan
    n_events = int(summary["stick_events"])
    metadata: dict[str, Any] = {
        "complete": status == kernel.OK,
        "wall_time": wall,
        # blocked kinematics tables and streamed samples, beside the loop's wall time [s]
        "tables_and_stream_wall_time": float(buffers.get("outside_wall", [0.0])[0]),
        "stick_events": buffers["events"][: min(n_events, buffers["events"].shape[0])].tolist(),
        "end_stop_events": buffers["stops"][: summary["stroke_limit_events"]].tolist(),
    }
    static = {"riser_node_z": model.riser_z.copy()}
    result = Result(case.name, time, channels, summary, metadata, static)
    if "series_tension" in buffers:
        result.series = _series(model, buffers, steps)
        static["probe_elevation"] = model.probe_elevation.copy()
        node, weight = model.probes
        z = model.riser_z
        static["probe_z"] = (1 - weight) * z[node] + weight * z[np.minimum(node + 1, z.size - 1)]
    if status != kernel.OK:
        t_fail = steps * model.dt

        def last(name: str) -> float:  # last sample (NaN when streamed to a file)
            data = channels.get(name)
            return float(data[-1]) if data is not None and data.size else math.nan

        if status == kernel.MOORING_TABLE:
            state = f"heave {last('heave'):.4f} m, surge {last('surge'):.4f} m"
        else:
            state = (
                f"stroke {detail:.4f} m at the failing step; last sample: heave "
                f"{last('heave'):.4f} m, tension {last('tension') / 1e6:.4f} MN"
            )
        raise RunError(
            _failure(model, status, steps, detail), time=t_fail, state=state, partial=result
        )
    _check_inclination(model, result)
    return result


def _check_inclination(model: CoupledModel, result: Result) -> None:
    """Raise :class:`RunError` (the result kept, marked incomplete) when an imex run's riser
    leaned at a flex joint beyond the inclination to which its implicit bending is stable for
    this mesh and step (:func:`tensim.model.time_step.imex_inclination_limit`): past it the
    finest elements' modes grow and the moments are not to be trusted."""
    if model.case.solver.integrator != "imex":
        return
    limit = imex_inclination_limit(model.riser, model.dt)
    angle = float(result.summary["flex_joint_angle_max"])
    if angle > limit:
        result.metadata["complete"] = False
        raise RunError(
            f"the riser leaned {math.degrees(angle):.1f} deg at a flex joint, beyond the "
            f"{math.degrees(limit):.1f} deg to which the imex step's implicit bending is stable "
            f"with {model.riser.n_elements} elements (shortest "
            f"{model.riser.rest_length.min():.2f} m) at {model.dt:g} s: rerun with fewer or "
            "longer top elements or solver.integrator=symplectic_euler",
            partial=result,
        )
