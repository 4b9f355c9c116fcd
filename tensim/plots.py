"""Plots drawn from result files only (DESIGN rule 10): ``tensim plot``
(docs/user-guide.md#command-line).

Kinds: ``hysteresis`` (tension vs stroke, paper Fig. 5; vs relative displacement for coupled
results, Figs 11c/16c), ``friction`` (friction parts vs stroke rate, Fig. 3; Stribeck part
and stroke rate vs time, Fig. 4; tension-loss ratios vs time, Fig. 7), ``timeseries`` (any
channels vs time, Fig. 6, 9-16), ``spectrum`` (wave elevation spectrum against the target),
``sweep`` (summary columns against each other), ``rainflow`` (cycle-range histograms of
the tension and of the fatigue stress, ``docs/fatigue.md#rainflow``), ``exceedance`` (peak
exceedance probability with the fitted distribution and the 3-hour most probable maximum,
``docs/fatigue.md#extremes``), ``disconnect`` (a disconnect sweep's clearance, stroke and
minimum tension against the phase, with the worst point's time histories;
:mod:`tensim.plots_disconnect`).

Time window: ``hysteresis`` draws the statistics window by default (``t >= output.transient``
of the stored case, where the summary statistics are taken); ``start`` / ``end`` [s]
(``--from`` / ``--to``) set it for ``hysteresis``, ``timeseries`` and ``friction``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from tensim.errors import CaseError
from tensim.io.atomic import atomic_path
from tensim.result import Result

MN = 1e6


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _label(result: Result) -> str:
    model = result.summary.get("model", "")
    return f"{result.name} ({model})" if model else result.name


def _need(result: Result, names: list[str], kind: str) -> None:
    missing = [n for n in names if n not in result]
    if missing:
        raise CaseError(
            f"{result.name}: --kind {kind} needs channel(s) {', '.join(missing)}, which this "
            f"result does not have (it has: {', '.join(sorted(result.channels))})"
        )


def _hysteresis(plt: Any, results: list[Result]) -> Any:
    fig, ax = plt.subplots(figsize=(7, 5))
    for result in results:
        x_name = "relative_displacement" if "relative_displacement" in result else "stroke"
        _need(result, [x_name, "tension"], "hysteresis")
        ax.plot(result[x_name], result["tension"] / MN, lw=1.2, label=_label(result))
    x_name = "relative_displacement" if "relative_displacement" in results[0] else "stroke"
    ax.set_xlabel(f"{x_name.replace('_', ' ')} [m]")
    ax.set_ylabel("tension [MN]")
    ax.set_title("Tension against " + x_name.replace("_", " "))
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def _friction(plt: Any, results: list[Result]) -> Any:
    result = results[0]
    parts = ["friction_stribeck", "friction_viscous", "friction_pressure"]
    _need(result, ["stroke_rate", "tension", *parts], "friction")
    fig, axes = plt.subplots(3, 1, figsize=(8, 10))
    v = result["stroke_rate"]
    order = np.argsort(v)
    for name in parts:
        axes[0].plot(v[order], result[name][order] / 1e3, label=name.replace("friction_", ""))
    total = result[parts[0]] + result[parts[1]] + result[parts[2]]
    axes[0].plot(v[order], total[order] / 1e3, "k", lw=1.5, label="total")
    axes[0].set_xlabel("stroke rate [m/s]")
    axes[0].set_ylabel("friction [kN]")
    axes[0].set_title("Friction parts against stroke rate (paper Fig. 3)")
    t = result.time
    axes[1].plot(t, result["friction_stribeck"] / 1e3, label="Stribeck friction [kN]")
    twin = axes[1].twinx()
    twin.plot(t, v, "C1", lw=0.8, label="stroke rate [m/s]")
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("Stribeck friction [kN]")
    twin.set_ylabel("stroke rate [m/s]")
    axes[1].set_title("Stribeck friction and stroke rate (paper Fig. 4)")
    tension = np.where(result["tension"] != 0, result["tension"], np.nan)
    for name in parts:
        axes[2].plot(t, 100 * np.abs(result[name]) / tension, label=name.replace("friction_", ""))
    axes[2].plot(t, 100 * np.abs(total) / tension, "k", lw=1.2, label="total")
    axes[2].set_xlabel("time [s]")
    axes[2].set_ylabel("|friction| / tension [%]")
    axes[2].set_title("Tension-loss ratios (paper Fig. 7)")
    axes[0].legend(loc="upper left", fontsize=8)
    axes[2].legend(loc="upper right", fontsize=8, framealpha=0.9, ncol=4)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig


def _timeseries(plt: Any, results: list[Result], channels: list[str]) -> Any:
    names = channels or ["tension", "stroke"]
    for result in results:
        _need(result, names, "timeseries")
    fig, axes = plt.subplots(len(names), 1, figsize=(9, 2.6 * len(names)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, names, strict=True):
        for result in results:
            data = result[name]
            scale, unit = (MN, "MN") if result.units(name) == "N" else (1.0, result.units(name))
            ax.plot(result.time, data / scale, lw=0.9, label=_label(result))
        ax.set_ylabel(f"{name.replace('_', ' ')} [{unit}]")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    if len(results) > 1:
        axes[0].legend()
    fig.tight_layout()
    return fig


def _spectrum(plt: Any, results: list[Result]) -> Any:
    result = results[0]
    _need(result, ["wave_elevation"], "spectrum")
    from tensim.post.spectrum import (
        has_spectrum,
        is_regular,
        regular_line,
        target_spectrum,
        welch_spectrum,
    )

    transient = float(result.summary.get("transient", 0.0) or 0.0)
    keep = result.time >= transient
    dt = float(result.time[1] - result.time[0])
    f_est, s_est = welch_spectrum(result["wave_elevation"][keep], dt)
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot(f_est, s_est, lw=1.0, label="estimated from wave_elevation (Welch)")
    waves = result.metadata.get("waves") or {}  # tensim.model.waves.wave_metadata
    if has_spectrum(waves):
        f = np.linspace(0.005, 0.6, 600)
        ax.plot(f, target_spectrum(waves, f), "k--", lw=1.2, label="target spectrum (truncated)")
    elif is_regular(waves):
        f_line, variance = regular_line(waves)
        ax.axvline(
            f_line, color="k", ls="--", lw=1.0, label=f"regular wave, a^2/2 = {variance:.2f} m2"
        )
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("spectral density [m2/Hz]")
    ax.set_xlim(0, 0.5)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig


def _sweep(plt: Any, summary: Path, x: str | None, y: str | None) -> Any:
    from tensim.io.summary import read_summary

    if not x or not y:
        raise CaseError("--kind sweep needs --x COLUMN and --y COLUMN")
    rows = [r for r in read_summary(summary) if r.get("status", "ok") == "ok"]
    if not rows:
        raise CaseError(f"{summary}: no successful rows to plot")
    for col in (x, y):
        if col not in rows[0]:
            raise CaseError(f"{summary}: no column {col!r} (columns: {', '.join(rows[0])})")
    xs = np.array([float(r[x]) for r in rows])
    ys = np.array([float(r[y]) for r in rows])
    order = np.argsort(xs)
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot(xs[order], ys[order], "o-")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.grid(True, alpha=0.3)
    return fig


def statistics_start(result: Result) -> float:
    """``output.transient`` [s] of the case stored with ``result`` (0 when unknown)."""
    import yaml

    transient = result.summary.get("transient")
    if transient is None:
        text = result.metadata.get("case_yaml", "")
        data = yaml.safe_load(text) if text else None
        output = data.get("output") if isinstance(data, dict) else None
        transient = output.get("transient", 0.0) if isinstance(output, dict) else 0.0
    try:
        return float(transient or 0.0)
    except (TypeError, ValueError):
        return 0.0


def time_window(result: Result, start: float | None, end: float | None) -> Result:
    """``result`` restricted to ``start <= t <= end`` [s] (None: open on that side)."""
    if start is None and end is None:
        return result
    low = -np.inf if start is None else start
    high = np.inf if end is None else end
    keep = (result.time >= low - 1e-9) & (result.time <= high + 1e-9)
    if np.count_nonzero(keep) < 2:
        raise CaseError(
            f"{result.name}: --from {start} --to {end}: fewer than two samples in the window "
            f"(the record covers {result.time[0]:g}-{result.time[-1]:g} s)"
        )
    channels = {name: data[keep] for name, data in result.channels.items()}
    return Result(
        result.name, result.time[keep], channels, result.summary, result.metadata, result.static
    )


def draw_cycle_histograms(
    plt: Any,
    panels: dict[str, dict[str, tuple[np.ndarray, np.ndarray]]] | Any,
    units: dict[str, tuple[float, str]] | Any,
) -> Any:
    """One panel per quantity of ``panels[quantity][label] = (edges, counts)``, cycle counts
    against cycle range (``units[quantity] = (scale, unit label)``); returns the figure."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 3.2 * len(panels)), squeeze=False)
    for ax, (quantity, by_label) in zip(axes[:, 0], panels.items(), strict=True):
        scale, unit = units[quantity]
        for label, (edges, counts) in by_label.items():
            ax.stairs(counts, edges / scale, label=label, lw=1.4)
        ax.set_yscale("symlog", linthresh=1.0)
        ax.set_xlabel(f"{quantity}: rainflow cycle range [{unit}]")
        ax.set_ylabel("cycles")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def draw_exceedance(
    plt: Any,
    records: dict[str, tuple[np.ndarray, np.ndarray]],
    duration: float,
    method: str,
    name: str,
    scale: float,
    unit: str,
) -> Any:
    """Exceedance probability of the peaks above the mean of each ``records[label] =
    (time, signal)``, the fitted distribution and the most probable maximum over
    ``duration`` [s]; returns the figure."""
    from tensim.post.extremes import fit_peaks, mean_upcrossing_peaks, most_probable_maximum

    fig, ax = plt.subplots(figsize=(7, 5))
    for i, (label, (time, signal)) in enumerate(records.items()):
        peaks, mean, _ = mean_upcrossing_peaks(time, signal)
        if peaks.size == 0:
            continue
        ordered = np.sort(peaks)
        empirical = 1.0 - np.arange(1, ordered.size + 1) / (ordered.size + 1)
        colour = f"C{i}"
        ax.semilogy((mean + ordered) / scale, empirical, ".", ms=3, color=colour, label=label)
        fit = fit_peaks(peaks, method)
        mpm = most_probable_maximum(time, signal, duration, method)
        if fit.method != "sample_max":
            x = np.linspace(0.0, max(ordered[-1], mpm.value - mean) * 1.05, 300)
            ax.semilogy(
                (mean + x) / scale,
                1.0 - fit.cdf(x),
                "-",
                color=colour,
                label=f"{label}: {fit.method} fit (KS {fit.ks:.3f})",
            )
        ax.axvline(
            mpm.value / scale,
            color=colour,
            ls="--",
            lw=0.9,
            label=f"{label}: MPM {duration / 3600:g} h = {mpm.value / scale:.4g} {unit}",
        )
    ax.set_xlabel(f"{name} peak [{unit}]")
    ax.set_ylabel("exceedance probability of a peak")
    ax.set_ylim(bottom=1e-4)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def _record(result: Result, name: str) -> tuple[np.ndarray, np.ndarray, str]:
    """(time, values, where) of a channel: per-step series if present, else output samples."""
    if name in result.series:
        return result.series["time"], result.series[name], "every step"
    _need(result, [name], "exceedance/rainflow")
    keep = result.time >= float(result.summary.get("transient", 0.0) or 0.0) - 1e-9
    return result.time[keep], result[name][keep], "output samples"


def _rainflow(plt: Any, results: list[Result]) -> Any:
    from tensim.post.fatigue import cycle_histogram, rainflow_cycles

    panels: dict[str, dict[str, tuple[np.ndarray, np.ndarray]]] = {"tension": {}}
    units = {"tension": (MN, "MN")}
    for result in results:
        label = _label(result)
        if "tension_cycles" in result.static:
            edges, counts = result.static["tension_cycle_range"], result.static["tension_cycles"]
        else:
            time, tension, where = _record(result, "tension")
            edges, counts = cycle_histogram(*rainflow_cycles(tension))
            label += f" ({where})"
        panels["tension"][label] = (edges, counts)
        for key in sorted(result.static):
            if key.startswith("stress_cycles_"):
                location = key.removeprefix("stress_cycles_")
                quantity = f"stress at {location} (worst point)"
                units[quantity] = (1e6, "MPa")
                panels.setdefault(quantity, {})[_label(result)] = (
                    result.static[f"stress_cycle_range_{location}"],
                    result.static[key],
                )
    return draw_cycle_histograms(plt, panels, units)


def _exceedance(plt: Any, results: list[Result], channels: list[str]) -> Any:
    from tensim.post.extremes import THREE_HOURS

    name = channels[0] if channels else "tension"
    records = {}
    for result in results:
        time, values, where = _record(result, name)
        records[f"{_label(result)} ({where})"] = (time, values)
    units = results[0].units(name) if name in results[0] else "N"
    scale, unit = (MN, "MN") if units == "N" else (1.0, units)
    method = str(results[0].summary.get("extreme_method", "weibull3"))
    if method == "sample_max":
        method = "weibull3"
    duration = float(results[0].summary.get("extreme_duration", THREE_HOURS))
    return draw_exceedance(plt, records, duration, method, name, scale, unit)


def _read(path: Path) -> Result:
    from tensim.io.hdf5 import read_result

    if not path.is_file():
        raise CaseError(f"{path}: file not found")
    try:
        return read_result(path)
    except (OSError, ValueError) as exc:
        raise CaseError(f"{path}: not a tensim result file ({exc})") from None


#: The figures of result files by ``--kind``: (pyplot, results, channels) -> figure.
_RESULT_FIGURES: dict[str, Callable[[Any, list[Result], list[str]], Any]] = {
    "hysteresis": lambda plt, results, _: _hysteresis(plt, results),
    "friction": lambda plt, results, _: _friction(plt, results),
    "timeseries": _timeseries,
    "spectrum": lambda plt, results, _: _spectrum(plt, results),
    "rainflow": lambda plt, results, _: _rainflow(plt, results),
    "exceedance": _exceedance,
}


def make_plot(
    source: Path,
    kind: str,
    channels: list[str],
    compare: Path | None,
    x: str | None,
    y: str | None,
    fmt: str,
    out: Path | None,
    start: float | None = None,
    end: float | None = None,
) -> Path:
    """Draw one figure from result file(s) and save it; returns the file written.

    ``start`` / ``end`` [s]: the time window (module docstring); ``hysteresis`` defaults to
    the statistics window.
    """
    plt = _pyplot()
    if kind == "disconnect":  # a disconnect sweep's summary (tensim.plots_disconnect)
        from tensim.plots_disconnect import disconnect_figure

        fig = disconnect_figure(plt, source, compare, x)
    elif kind == "sweep":
        if not source.is_file():
            raise CaseError(f"{source}: file not found")
        fig = _sweep(plt, source, x, y)
    else:
        results = [_read(source)] + ([_read(compare)] if compare is not None else [])
        if kind in ("hysteresis", "timeseries", "friction"):
            results = [
                time_window(
                    r,
                    statistics_start(r) if start is None and kind == "hysteresis" else start,
                    end,
                )
                for r in results
            ]
        if kind not in _RESULT_FIGURES:
            raise CaseError(f"--kind {kind}: unknown plot kind")
        fig = _RESULT_FIGURES[kind](plt, results, channels)
    target = out if out is not None else source.with_name(f"{source.stem}_{kind}.{fmt}")
    if target.suffix.lstrip(".") != fmt and out is None:
        target = target.with_suffix(f".{fmt}")
    with atomic_path(target) as tmp:
        fig.savefig(tmp, format=fmt, dpi=120)
    plt.close(fig)
    return target
