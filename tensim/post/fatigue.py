"""Riser fatigue from per-step records: stress around the wall, rainflow, Miner damage.

Theory and conventions: ``docs/fatigue.md``. Inputs are a :class:`~tensim.result.Result`
whose ``series`` holds the solver's per-step records over the statistics window
(``time`` [s], ``tension`` [N], ``probe_effective_tension`` [N] and
``probe_bending_moment`` [N m], both (n, k) at the k fatigue locations) and whose ``static``
holds ``probe_z`` (k,) [m, static depth, negative below the mean water level]; and a
:class:`FatigueParameters` of plain numbers built by the caller (this module never reads
the case schema).

Per location and point ``theta_j = 2 pi j / n_points`` (``docs/fatigue.md#stress``):

- wall tension ``N = T_e + p_i A_i - p_e A_e``, ``p_e = rho_w g max(-z, 0)``,
  ``p_i = rho_i g max(z_i - z, 0)`` (internal column open at ``z_i``, default the mean
  water level), from :mod:`tensim.physics.riser_stress`;
- fibre stress ``sigma = SCF (N / A_s + M cos(theta) D_o / (2 I))``, ``M`` the **signed**
  moment;
- rainflow counting (ASTM E1049-85, the ``rainflow`` package) of the turning points, half
  cycles counted 0.5 (``docs/fatigue.md#rainflow``);
- Miner damage over the window ``D = sum n_i / N(S_i)`` on the S-N curve
  (:mod:`tensim.post.sn_curve`), scaled to one hour ``D_h = D 3600 / T_w`` with ``T_w`` the
  record's span; life ``1 / (D_h 8766 DFF)`` years (a year is 365.25 days), worst point
  reported (``docs/fatigue.md#damage``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import rainflow

from tensim.physics import riser_stress
from tensim.post.sn_curve import SNCurve, miner_damage, thickness_factor
from tensim.result import Result

HOUR = 3600.0  # [s]
YEAR = 365.25 * 86400.0  # [s]
#: Bins of the stored cycle-range histograms (equal width from 0 to the largest range).
HISTOGRAM_BINS = 40


@dataclass(frozen=True)
class FatigueLocation:
    """A fatigue location: ``name`` (summary column suffix) and ``elevation`` [m] above the
    wellhead along the unstretched riser."""

    name: str
    elevation: float


@dataclass(frozen=True)
class FatigueParameters:
    """Plain numbers for the fatigue post-processing (SI units).

    ``outer_diameter``, ``inner_diameter``, ``wall_thickness`` [m]; ``internal_fluid_density``
    and ``water_density`` [kg/m3]; ``gravity`` [m/s2]; ``scf`` stress concentration factor
    [-]; ``thickness_correction`` applies ``(t / 25 mm)^k``; ``design_factor`` (DFF) divides
    the life; ``n_points`` points around the circumference; ``internal_level`` [m] free
    level of the internal fluid column (0: the mean water level).
    """

    curve: SNCurve
    locations: tuple[FatigueLocation, ...]
    outer_diameter: float
    inner_diameter: float
    wall_thickness: float
    internal_fluid_density: float
    water_density: float
    gravity: float
    scf: float = 1.0
    thickness_correction: bool = True
    design_factor: float = 1.0
    n_points: int = 8
    internal_level: float = 0.0

    @property
    def thickness_factor(self) -> float:
        """``(t / t_ref)^k`` of the wall (1 when the correction is off or t <= 25 mm)."""
        if not self.thickness_correction:
            return 1.0
        return thickness_factor(self.wall_thickness, self.curve.k)


class FatigueOutput(NamedTuple):
    """What :func:`fatigue_summary` adds to a result.

    ``summary``: columns for the summary row; ``series``: per-step arrays on
    ``result.series["time"]`` (``fatigue_stress_<name>``, (n, n_points) [Pa]); ``static``:
    time-independent arrays (``theta``, cycle-range histograms, per-point damage).
    """

    summary: dict[str, Any]
    series: dict[str, np.ndarray]
    static: dict[str, np.ndarray]


def probe_weights(arc_length: np.ndarray, elevation: float) -> tuple[int, float]:
    """``(i, w)`` so that a nodal quantity at ``elevation`` [m] is ``(1 - w) f[i] + w f[i+1]``.

    ``arc_length`` (N+1,) [m]: the nodes' unstretched distance from the wellhead, increasing.
    Raises ValueError when ``elevation`` lies outside ``[arc[0], arc[-1]]``.
    """
    arc = np.asarray(arc_length, dtype=float)
    if arc.ndim != 1 or arc.size < 2 or np.any(np.diff(arc) <= 0):
        raise ValueError("arc_length must be a strictly increasing 1-D array of >= 2 nodes")
    if not arc[0] <= elevation <= arc[-1]:
        raise ValueError(
            f"elevation must be within the riser, {arc[0]:g} to {arc[-1]:g} m above the "
            f"wellhead (got {elevation:g} m)"
        )
    i = int(np.searchsorted(arc, elevation, side="right")) - 1
    i = min(max(i, 0), arc.size - 2)
    return i, float((elevation - arc[i]) / (arc[i + 1] - arc[i]))


def circumference_angles(n_points: int) -> np.ndarray:
    """``theta_j = 2 pi j / n`` [rad], j = 0 .. n-1 (0: the tension side of a positive moment)."""
    return 2.0 * math.pi * np.arange(n_points) / n_points


def wall_tension(effective_tension: np.ndarray, z: float, params: FatigueParameters) -> np.ndarray:
    """Wall tension [N] at static depth ``z`` [m]: ``T_e + p_i A_i - p_e A_e`` (hydrostatic)."""
    p_e = params.water_density * params.gravity * max(-z, 0.0)
    p_i = params.internal_fluid_density * params.gravity * max(params.internal_level - z, 0.0)
    wall = riser_stress.wall_tension_from_effective(
        np.asarray(effective_tension, dtype=float),  # type: ignore[arg-type]
        p_i,
        p_e,
        params.inner_diameter,
        params.outer_diameter,
    )
    return np.asarray(wall)


def fibre_stresses(wall: np.ndarray, moment: np.ndarray, params: FatigueParameters) -> np.ndarray:
    """Stress [Pa], (n, n_points): ``SCF (N / A_s + M cos(theta) D_o / (2 I))``, signed M."""
    area = riser_stress.steel_area(params.outer_diameter, params.inner_diameter)
    inertia = riser_stress.second_moment(params.outer_diameter, params.inner_diameter)
    wall = np.asarray(wall, dtype=float)
    moment = np.asarray(moment, dtype=float)
    angles = circumference_angles(params.n_points)
    # filled column by column, no copies: a 3-hour record's stresses are 30 MB per location
    out = np.empty((np.broadcast(wall, moment).size, angles.size))
    for j, theta in enumerate(angles):
        out[:, j] = riser_stress.fibre_stress(
            wall,  # type: ignore[arg-type]
            moment,  # type: ignore[arg-type]
            float(theta),
            area,
            inertia,
            params.outer_diameter,
        )
    out *= params.scf
    return out


def turning_points(signal: np.ndarray) -> np.ndarray:
    """The signal's reversals (first and last samples kept, repeated values merged)."""
    x = np.asarray(signal, dtype=float)
    if x.size < 3:
        return x.copy()
    keep = np.concatenate([[True], np.diff(x) != 0.0])
    x = x[keep]
    if x.size < 3:
        return x
    slope = np.sign(np.diff(x))
    reversal = slope[1:] != slope[:-1]
    return np.concatenate([[x[0]], x[1:-1][reversal], [x[-1]]])


def rainflow_cycles(signal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(ranges, counts) of the rainflow cycles of ``signal`` (ASTM E1049-85, ``rainflow``
    package; half cycles count 0.5). Ranges in the signal's units."""
    cycles = list(rainflow.extract_cycles(turning_points(signal)))
    if not cycles:
        return np.zeros(0), np.zeros(0)
    table = np.asarray([(c[0], c[2]) for c in cycles], dtype=float)
    return table[:, 0], table[:, 1]


def cycle_histogram(
    ranges: np.ndarray, counts: np.ndarray, bins: int = HISTOGRAM_BINS
) -> tuple[np.ndarray, np.ndarray]:
    """(edges (bins+1,), counts (bins,)) of a cycle-range histogram, equal bins from 0."""
    top = float(np.max(ranges)) if np.size(ranges) else 1.0
    edges = np.linspace(0.0, top if top > 0 else 1.0, bins + 1)
    hist, _ = np.histogram(ranges, bins=edges, weights=counts)
    return edges, hist.astype(float)


def life_years(damage_per_hour: float, design_factor: float = 1.0) -> float:
    """Fatigue life [years] ``1 / (D_h (YEAR / HOUR) DFF)``; inf for no damage."""
    if damage_per_hour <= 0.0:
        return math.inf
    return 1.0 / (damage_per_hour * (YEAR / HOUR) * design_factor)


def point_damage(stress: np.ndarray, params: FatigueParameters) -> np.ndarray:
    """Miner damage over the record at each point, (n_points,), of stress (n, n_points) [Pa]."""
    factor = params.thickness_factor
    out = np.zeros(stress.shape[1])
    for j in range(stress.shape[1]):
        ranges, counts = rainflow_cycles(stress[:, j])
        out[j] = miner_damage(ranges, counts, params.curve, factor)
    return out


def _record_span(time: np.ndarray) -> float:
    if time.size < 2:
        raise ValueError("the per-step series needs at least 2 samples for fatigue")
    return float(time[-1] - time[0])


def fatigue_summary(result: Result, params: FatigueParameters) -> FatigueOutput:
    """Fatigue damage at every location of ``params`` from ``result.series``.

    Summary columns per location ``<name>``: ``fatigue_damage_per_hour_<name>`` (worst
    point), ``fatigue_life_years_<name>`` (divided by the design factor),
    ``fatigue_worst_theta_<name>`` [rad], ``fatigue_stress_range_max_<name>`` [Pa]; and
    ``fatigue_window`` [s], ``fatigue_sn_curve``. Raises ValueError when a needed series
    entry is missing or has the wrong shape.
    """
    series = result.series
    needed = ("time", "tension", "probe_effective_tension", "probe_bending_moment")
    missing = [name for name in needed if name not in series]
    if missing or "probe_z" not in result.static:
        if "probe_z" not in result.static:
            missing.append("static probe_z")
        raise ValueError(
            f"{result.name}: fatigue needs series {', '.join(needed)} and static probe_z "
            f"(missing: {', '.join(missing)})"
        )
    time = np.asarray(series["time"], dtype=float)
    window = _record_span(time)
    tension = np.asarray(series["probe_effective_tension"], dtype=float)
    moment = np.asarray(series["probe_bending_moment"], dtype=float)
    z = np.asarray(result.static["probe_z"], dtype=float)
    k = len(params.locations)
    if tension.shape != (time.size, k) or moment.shape != (time.size, k) or z.shape != (k,):
        raise ValueError(
            f"{result.name}: probe arrays must be ({time.size}, {k}) and probe_z ({k},) "
            f"(got {tension.shape}, {moment.shape}, {z.shape})"
        )
    recorded = result.static.get("probe_elevation")
    expected = np.array([location.elevation for location in params.locations])
    if recorded is not None and (
        np.shape(recorded) != expected.shape or not np.allclose(recorded, expected, atol=1e-6)
    ):
        raise ValueError(
            f"{result.name}: probe_elevation {np.asarray(recorded).tolist()} m does not match "
            f"the fatigue locations {expected.tolist()} m"
        )
    summary: dict[str, Any] = {
        "fatigue_window": window,
        "fatigue_sn_curve": params.curve.name,
        "fatigue_design_factor": params.design_factor,
    }
    out_series: dict[str, np.ndarray] = {}
    static: dict[str, np.ndarray] = {"theta": circumference_angles(params.n_points)}
    for i, location in enumerate(params.locations):
        stress = fibre_stresses(
            wall_tension(tension[:, i], float(z[i]), params), moment[:, i], params
        )
        damage = point_damage(stress, params) * (HOUR / window)
        worst = int(np.argmax(damage))
        ranges, counts = rainflow_cycles(stress[:, worst])
        edges, hist = cycle_histogram(ranges, counts)
        name = location.name
        summary[f"fatigue_damage_per_hour_{name}"] = float(damage[worst])
        summary[f"fatigue_life_years_{name}"] = life_years(
            float(damage[worst]), params.design_factor
        )
        summary[f"fatigue_worst_theta_{name}"] = float(static["theta"][worst])
        summary[f"fatigue_stress_range_max_{name}"] = float(np.max(ranges)) if ranges.size else 0.0
        out_series[f"fatigue_stress_{name}"] = stress
        static[f"fatigue_damage_{name}"] = damage
        static[f"stress_cycles_{name}"] = hist
        static[f"stress_cycle_range_{name}"] = edges
    ranges, counts = rainflow_cycles(np.asarray(series["tension"], dtype=float))
    edges, hist = cycle_histogram(ranges, counts)
    static["tension_cycles"] = hist
    static["tension_cycle_range"] = edges
    return FatigueOutput(summary, out_series, static)


def apply_fatigue(result: Result, params: FatigueParameters) -> Result:
    """Add :func:`fatigue_summary` to ``result`` in place (summary, series, static)."""
    output = fatigue_summary(result, params)
    result.summary.update(output.summary)
    result.series.update(output.series)
    result.static.update(output.static)
    return result


def weighted_totals(
    rows: Sequence[Mapping[str, Any]], location_names: Iterable[str] | None = None
) -> list[dict[str, Any]]:
    """Weighted total damage per hour and life per location over sweep rows.

    Each row's ``weight`` (the fraction of time in its sea state; normalised here to sum 1)
    multiplies its ``fatigue_damage_per_hour_<name>``: ``D_h = sum w_i D_h,i / sum w_i``.
    Life = ``1 / (D_h 8766)`` years, divided by the rows' common design factor when they
    give ``fatigue_design_factor``. A location whose damage is missing or NaN in any row
    (a failed point) gets NaN totals with ``complete`` False.
    """
    prefix = "fatigue_damage_per_hour_"
    names = list(location_names or [])
    if not names:
        for row in rows:
            names += [
                k[len(prefix) :]
                for k in row
                if k.startswith(prefix) and k[len(prefix) :] not in names
            ]
    weights = np.array([_float(row.get("weight", 1.0)) for row in rows])
    if (
        weights.size == 0
        or not np.all(np.isfinite(weights))
        or np.any(weights < 0)
        or weights.sum() <= 0
    ):
        raise ValueError(
            f"sweep weights must be finite, >= 0 and not all 0 (got {weights.tolist()})"
        )
    weights = weights / weights.sum()
    dff = [_float(row.get("fatigue_design_factor", 1.0)) for row in rows]
    totals = []
    for name in names:
        damage = np.array([_float(row.get(prefix + name, math.nan)) for row in rows])
        complete = bool(np.all(np.isfinite(damage)))
        total = float(np.sum(weights * damage)) if complete else math.nan
        life = life_years(total, max(dff)) if complete else math.nan
        totals.append(
            {
                "location": name,
                "damage_per_hour": total,
                "life_years": life,
                "points": len(rows),
                "complete": complete,
            }
        )
    return totals


def _float(value: Any) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan
