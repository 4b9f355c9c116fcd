"""Figures of ``tensim report``: the paper's Figs 3-7 and 9-16 recreated from tensim runs.

Each function takes results and a target PNG path, draws with matplotlib (Agg) and returns
the file name. Coupled figures show the statistics window (the paper's 800-1000 s in a full
report). See ``docs/fatigue.md#report``.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from tensim.result import Result

MN = 1e6
MODELS = ("hysteretic", "nonlinear")


def pyplot() -> Any:
    """matplotlib.pyplot on the Agg backend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig: Any, path: Path) -> str:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    pyplot().close(fig)
    return path.name


def _window(result: Result) -> np.ndarray:
    start = float(result.summary.get("transient", 0.0) or 0.0)
    return result.time >= start - 1e-9


def _last_cycle(result: Result, period: float = 10.0) -> np.ndarray:
    return result.time >= result.time[-1] - period


def fig03_friction_velocity(cyclic: Result, path: Path) -> str:
    """Paper Fig. 3: friction parts against the piston velocity (one cylinder)."""
    plt = pyplot()
    keep = _last_cycle(cyclic)
    v = cyclic["stroke_rate"][keep]
    order = np.argsort(v)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    total = np.zeros(v.size)
    for name in ("friction_stribeck", "friction_viscous", "friction_pressure"):
        part = cyclic[name][keep]
        total += part
        ax.plot(v[order], part[order] / 1e3, label=name.removeprefix("friction_"))
    ax.plot(v[order], total[order] / 1e3, "k", lw=1.5, label="total")
    ax.set_xlabel("piston velocity (stroke rate) [m/s]")
    ax.set_ylabel("friction [kN]")
    ax.set_title("Friction against piston velocity (paper Fig. 3)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def _twin_time_plot(
    result: Result, left: tuple[str, float, str], right: tuple[str, str], title: str, path: Path
) -> str:
    """The last 20 s of two channels against time: ``left`` (channel, divisor, axis label)
    on the left axis, ``right`` (channel, axis label) on a twin axis."""
    plt = pyplot()
    keep = _last_cycle(result, 20.0)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(result.time[keep], result[left[0]][keep] / left[1])
    twin = ax.twinx()
    twin.plot(result.time[keep], result[right[0]][keep], "C1", lw=0.9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(left[2])
    twin.set_ylabel(right[1])
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    return _save(fig, path)


def fig04_stribeck_time(cyclic: Result, path: Path) -> str:
    """Paper Fig. 4: Stribeck friction and piston velocity against time."""
    return _twin_time_plot(
        cyclic,
        ("friction_stribeck", 1e3, "Stribeck friction [kN]"),
        ("stroke_rate", "piston velocity [m/s]"),
        "Stribeck friction and piston velocity (paper Fig. 4)",
        path,
    )


def fig05_tension_stroke(cyclic: Mapping[str, Result], path: Path) -> str:
    """Paper Fig. 5: tension against stroke, nonlinear (Curve 1) and hysteretic (Curve 2)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for model, result in cyclic.items():
        keep = _last_cycle(result)
        ax.plot(result["stroke"][keep], result["tension"][keep] / MN, label=model)
    ax.set_xlabel("stroke [m]")
    ax.set_ylabel("tension [MN]")
    ax.set_title("One cylinder, prescribed stroke 5 m at 10 s (paper Fig. 5)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _save(fig, path)


def fig06_tension_time(cyclic: Result, path: Path) -> str:
    """Paper Fig. 6: tension and piston displacement against time (hysteretic)."""
    return _twin_time_plot(
        cyclic,
        ("tension", MN, "tension [MN]"),
        ("stroke", "piston displacement [m]"),
        "Tension and piston displacement, hysteretic (paper Fig. 6)",
        path,
    )


def fig07_loss_ratios(cyclic: Result, path: Path) -> str:
    """Paper Fig. 7: tension loss of each friction part, percent of the tension."""
    plt = pyplot()
    keep = _last_cycle(cyclic, 20.0)
    tension = cyclic["tension"][keep]
    fig, ax = plt.subplots(figsize=(8, 4))
    parts = ("friction_stribeck", "friction_viscous", "friction_pressure")
    total = sum(cyclic[name][keep] for name in parts)
    for name in parts:
        ax.plot(cyclic.time[keep], 100 * np.abs(cyclic[name][keep]) / tension, label=name[9:])
    ax.plot(cyclic.time[keep], 100 * np.abs(total) / tension, "k", label="total")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("|friction| / tension [%]")
    ax.set_title("Tension loss due to friction (paper Fig. 7)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=4)
    return _save(fig, path)


def tension_and(result: Result, other: str, label: str, title: str, path: Path) -> str:
    """Tension and another channel against time, two axes (paper Figs 9, 10, 14, 15)."""
    plt = pyplot()
    keep = _window(result)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(result.time[keep], result["tension"][keep] / MN, lw=0.9, label="tension")
    twin = ax.twinx()
    twin.plot(result.time[keep], result[other][keep], "C1", lw=0.8, label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tension [MN]")
    twin.set_ylabel(label)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    return _save(fig, path)


def model_comparison(results: Mapping[str, Result], title: str, path: Path) -> str:
    """(a) relative displacement, (b) tension against time, (c) tension against relative
    displacement, both tensioner models (paper Figs 11 and 16)."""
    plt = pyplot()
    fig, axes = plt.subplots(3, 1, figsize=(8, 10))
    for model, result in results.items():
        keep = _window(result)
        axes[0].plot(result.time[keep], result["relative_displacement"][keep], lw=0.9, label=model)
        axes[1].plot(result.time[keep], result["tension"][keep] / MN, lw=0.9, label=model)
        axes[2].plot(
            result["relative_displacement"][keep], result["tension"][keep] / MN, lw=0.8, label=model
        )
    axes[0].set_ylabel("relative displacement [m]")
    axes[1].set_ylabel("tension [MN]")
    axes[0].set_xlabel("time [s]")
    axes[1].set_xlabel("time [s]")
    axes[2].set_xlabel("relative displacement [m]")
    axes[2].set_ylabel("tension [MN]")
    for ax, letter in zip(axes, "abc", strict=True):
        ax.set_title(f"({letter}) {title}", fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
    return _save(fig, path)


def fig12_regular_waves(results: Mapping[str, Result], path: Path) -> str:
    """Paper Fig. 12: relative displacement and tension, regular waves 1 and 2 (hysteretic)."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for case, result in results.items():
        keep = _window(result)
        axes[0].plot(result.time[keep], result["relative_displacement"][keep], lw=0.9, label=case)
        axes[1].plot(result.time[keep], result["tension"][keep] / MN, lw=0.9, label=case)
    axes[0].set_ylabel("relative displacement [m]")
    axes[1].set_ylabel("tension [MN]")
    axes[1].set_xlabel("time [s]")
    axes[0].set_title("Regular waves 1 and 2, hysteretic (paper Fig. 12)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return _save(fig, path)


def fig13_spectrum(result: Result, waves: Any, path: Path) -> str:
    """Paper Fig. 13: the Pierson-Moskowitz spectrum, target and estimated."""
    from tensim.post.spectrum import target_spectrum, welch_spectrum

    plt = pyplot()
    dt = float(result.time[1] - result.time[0])
    f_est, s_est = welch_spectrum(result["wave_elevation"], dt)
    f = np.linspace(0.005, 0.5, 500)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(f, target_spectrum(waves, f, truncated=False), "k", label="PM target")
    ax.plot(f_est, s_est, lw=0.9, label="from the simulated wave elevation (Welch)")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("S(f) [m2/Hz]")
    ax.set_xlim(0, 0.5)
    ax.set_title("Pierson-Moskowitz spectrum, Hs 5 m, Tz 10 s (paper Fig. 13)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def cycle_histograms(
    panels: Mapping[str, Mapping[str, tuple[np.ndarray, np.ndarray]]],
    units: Mapping[str, tuple[float, str]],
    path: Path,
) -> str:
    """Rainflow cycle-range histograms (:func:`tensim.plots.draw_cycle_histograms`)."""
    from tensim.plots import draw_cycle_histograms

    return _save(draw_cycle_histograms(pyplot(), panels, units), path)
