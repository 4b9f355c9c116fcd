"""Prescribed-stroke runs of the tensioner alone (paper Sec. 3.2;
docs/theory.md#prescribed-stroke-check-values).

The stroke is ``s(t) = s0 + a sin(2 pi t / T)`` with its exact rate; every solver step is
evaluated (vectorised: the law is memoryless, so no time stepping is needed), statistics
come from every step after ``output.transient``, the channels are sampled every
``output.dt``. Friction uses the exact sign function.
"""

from __future__ import annotations

import logging
import math
import time as wallclock
from typing import Any

import numpy as np

from tensim.case.schema import Case
from tensim.errors import RunError
from tensim.model.time_step import fixed_time_step
from tensim.physics.tensioner import Tensioner
from tensim.post.stats import channel_stats, cyclic_work, summary_defaults
from tensim.result import Result
from tensim.solver.events import end_stop_events
from tensim.solver.operating_point import tensioner_from_section

LOG = logging.getLogger(__name__)


def output_stride(dt: float, output_dt: float) -> int:
    """Solver steps per output sample; output.dt must be a whole multiple of solver.dt."""
    ratio = output_dt / dt
    stride = round(ratio)
    if stride < 1 or abs(ratio - stride) > 1e-6 * ratio:
        raise RunError(f"output.dt ({output_dt} s) must be a whole multiple of solver.dt ({dt} s)")
    return stride


def _channels(tensioner: Tensioner, s: np.ndarray, v: np.ndarray) -> dict[str, np.ndarray]:
    n = tensioner.n_active
    stribeck, viscous, pressure = tensioner.friction_parts(v)
    hydraulic = tensioner.hydraulic_force(s)
    end_stop = tensioner.end_stop_force(s, v)
    return {
        "stroke": s,
        "stroke_rate": v,
        "tension": n * (hydraulic + stribeck + viscous + pressure + end_stop),
        "hydraulic_force": n * hydraulic,
        "friction_stribeck": n * stribeck,
        "friction_viscous": n * viscous,
        "friction_pressure": n * pressure,
        "end_stop_force": n * end_stop,
        "hp_pressure": tensioner.hp_pressure_at(s),
        "lp_pressure": tensioner.lp_pressure_at(s),
    }


def _check_travel(
    case: Case, tensioner: Tensioner, t: np.ndarray, channels: dict[str, np.ndarray], stride: int
) -> None:
    """A stroke past the end stop's travel fails the run; the record up to it is kept."""
    s = channels["stroke"]
    beyond = np.flatnonzero(np.abs(s) > tensioner.travel_limit)
    if beyond.size:
        i = int(beyond[0])
        partial = Result(
            case.name,
            t[:i:stride],
            {name: data[:i:stride] for name, data in channels.items()},
            metadata={"complete": False, "failed_at": float(t[i])},
        )
        raise RunError(
            f"stroke past the end stop's travel (+-{tensioner.travel_limit:.3f} m)",
            time=float(t[i]),
            state=f"stroke {s[i]:.4f} m, tension {channels['tension'][i] / 1e6:.4f} MN",
            partial=partial,
        )


def loss_ratios(channels: dict[str, np.ndarray]) -> dict[str, float]:
    """Maximum over the window of |friction part| / tension (paper Fig. 7), as fractions."""
    tension = np.abs(channels["tension"])
    safe = np.where(tension > 0.0, tension, np.inf)
    total = channels["friction_stribeck"] + channels["friction_viscous"]
    total = total + channels["friction_pressure"]
    return {
        "friction_loss_ratio_max": float(np.max(np.abs(total) / safe)),
        "stribeck_loss_ratio_max": float(np.max(np.abs(channels["friction_stribeck"]) / safe)),
        "viscous_loss_ratio_max": float(np.max(np.abs(channels["friction_viscous"]) / safe)),
        "pressure_loss_ratio_max": float(np.max(np.abs(channels["friction_pressure"]) / safe)),
    }


def run_prescribed_stroke(case: Case) -> Result:
    """Run a ``tensioner`` + ``stroke`` case; returns channels, summary and events."""
    assert case.tensioner is not None and case.stroke is not None
    tensioner = tensioner_from_section(case.tensioner, case.source)
    dt, duration = fixed_time_step(case), case.solver.duration
    stride = output_stride(dt, case.output.dt)
    n_steps = int(round(duration / dt))
    started = wallclock.perf_counter()
    t = dt * np.arange(n_steps + 1)
    omega = 2.0 * math.pi / case.stroke.period
    s = tensioner.operating_stroke + case.stroke.amplitude * np.sin(omega * t)
    v = case.stroke.amplitude * omega * np.cos(omega * t)
    channels = _channels(tensioner, s, v)
    _check_travel(case, tensioner, t, channels, stride)
    wall = wallclock.perf_counter() - started

    window = t >= case.output.transient - 1e-9 * dt
    summary = summary_defaults()
    summary.update(case=case.name, model=tensioner.model)
    summary.update(channel_stats("tension", channels["tension"][window]))
    summary.update(channel_stats("stroke", s[window]))
    summary.update(loss_ratios({k: c[window] for k, c in channels.items()}))
    summary["energy_per_cycle"] = cyclic_work(
        t[window], channels["tension"][window], v[window], case.stroke.period
    )
    events = end_stop_events(t, s, channels["end_stop_force"], tensioner.stroke_limit)
    summary["stroke_limit_events"] = len(events)
    summary["simulated_time"] = duration
    summary["wall_time"] = wall
    summary["realtime_factor"] = duration / wall if wall > 0 else math.inf
    metadata: dict[str, Any] = {
        "complete": True,
        "wall_time": wall,
        "operating_stroke": tensioner.operating_stroke,
        "hp_pressure_initial": tensioner.hp_pressure,
        "events": [(e.time, e.stroke, e.force) for e in events],
    }
    LOG.info(
        "prescribed stroke: tension %.6f-%.6f MN",
        summary["tension_min"] / 1e6,
        summary["tension_max"] / 1e6,
    )
    sampled = {name: data[::stride] for name, data in channels.items()}
    return Result(case.name, t[::stride], sampled, summary, metadata)
