"""``tensim plot --kind disconnect`` (docs/user-guide.md#disconnect-phase-study): the
disconnect study of a sweep's ``summary.csv`` and its result files.

Left: the LMRP's smallest clearance once clear, the stroke's minimum (with ``-stroke_limit``)
and the riser's minimum effective tension against the swept disconnect phase (or time), the
worst (lowest) and best (highest) point of each marked. Right: time histories of the worst
point (the smallest clearance; a point whose LMRP never lifts off counts as worst) around
the release: clearance, stroke, tension-ring velocity, valve area. ``--compare`` overlays a
second sweep (the same case without the valve, say), dashed, with its own worst point.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from tensim.errors import CaseError

#: Swept columns tried, in order, when ``--x`` is not given.
X_COLUMNS = ("disconnect.phase_deg", "disconnect.time", "release_time")
PANELS = (
    ("lmrp_clearance_min", "LMRP clearance min [m]", 1.0),
    ("stroke_min", "stroke min [m]", 1.0),
    ("riser_effective_tension_min", "min effective tension [MN]", 1.0e6),
)
HISTORIES = (
    ("lmrp_clearance", "clearance [m]"),
    ("stroke", "stroke [m]"),
    ("ring_velocity", "ring velocity [m/s]"),
    ("valve_area", "valve area [m2]"),
)
#: Window of the time histories around the release [s].
BEFORE, AFTER = 5.0, 60.0


def _float(value: str) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def study_rows(summary: Path, x: str | None) -> tuple[str, list[dict[str, str]]]:
    """(swept column, successful rows sorted by it) of a disconnect sweep summary."""
    from tensim.io.summary import read_summary

    if not summary.is_file():
        raise CaseError(f"{summary}: file not found")
    rows = [r for r in read_summary(summary) if r.get("status", "ok") == "ok"]
    if not rows or "lmrp_clearance_min" not in rows[0]:
        raise CaseError(
            f"{summary}: --kind disconnect needs the summary.csv of a disconnect sweep "
            "(no successful rows with lmrp_clearance_min)"
        )
    column = x or next((c for c in X_COLUMNS if c in rows[0]), None)
    if column is None or column not in rows[0]:
        raise CaseError(f"{summary}: no swept column (give --x; tried {', '.join(X_COLUMNS)})")
    return column, sorted(rows, key=lambda r: _float(r[column]))


def worst_row(rows: list[dict[str, str]]) -> dict[str, str]:
    """The row with the smallest clearance once clear (never lifted off: nan, the worst)."""
    values = [_float(r["lmrp_clearance_min"]) for r in rows]
    keys = [-math.inf if math.isnan(v) else v for v in values]
    return rows[int(np.argmin(keys))]


def _phase_panels(axes: Any, column: str, rows: list, style: str, label: str) -> None:
    xs = np.array([_float(r[column]) for r in rows])
    for ax, (name, title, scale) in zip(axes, PANELS, strict=True):
        ys = np.array([_float(r.get(name, "nan")) for r in rows]) / scale
        (line,) = ax.plot(xs, ys, style, label=label, ms=4)
        if np.isfinite(ys).any():
            lo, hi = int(np.nanargmin(ys)), int(np.nanargmax(ys))
            ax.plot(xs[lo], ys[lo], "v", color=line.get_color(), ms=10)
            ax.plot(xs[hi], ys[hi], "^", color=line.get_color(), ms=10)
            ax.annotate(
                f"worst {xs[lo]:g}",
                (xs[lo], ys[lo]),
                textcoords="offset points",
                xytext=(4, -12),
                fontsize=7,
                color=line.get_color(),
            )
            ax.annotate(
                f"best {xs[hi]:g}",
                (xs[hi], ys[hi]),
                textcoords="offset points",
                xytext=(4, 4),
                fontsize=7,
                color=line.get_color(),
            )
        ax.set_ylabel(title)
        ax.grid(True, alpha=0.3)
    limit = [_float(r["stroke_margin"]) - _float(r["stroke_min"]) for r in rows]
    if limit and math.isfinite(limit[0]):
        axes[1].axhline(-limit[0], color="k", lw=0.8, ls=":")
    axes[2].axhline(0.0, color="k", lw=0.8, ls=":")
    axes[-1].set_xlabel(column)


def _histories(axes: Any, folder: Path, row: dict[str, str], style: str, label: str) -> None:
    from tensim.io.hdf5 import read_result

    path = folder / f"{row['case']}.h5"
    if not path.is_file():
        raise CaseError(f"{path}: the worst point's result file is missing")
    result = read_result(path)
    release = _float(row["release_time"])
    keep = (result.time >= release - BEFORE) & (result.time <= release + AFTER)
    for ax, (name, title) in zip(axes, HISTORIES, strict=True):
        if name in result.channels:
            ax.plot(
                result.time[keep] - release,
                result.channels[name][keep],
                style,
                lw=0.9,
                label=f"{label} worst: {row['case']}",
            )
        ax.set_ylabel(title)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time after release [s]")


def study_text(column: str, rows: list[dict[str, str]], label: str) -> str:
    """A few lines on a study: how many points pass, the worst and best of each panel."""
    status = [r.get("disconnect_status", "") for r in rows]
    failed = sorted({s for s in status if s and s != "pass"})
    lines = [
        f"{label}: {status.count('pass')}/{len(rows)} pass"
        + (f" (failed: {', '.join(failed)})" if failed else "")
    ]
    for name, title, scale in PANELS:
        ys = np.array([_float(r.get(name, "nan")) for r in rows]) / scale
        xs = [r[column] for r in rows]
        if np.isfinite(ys).any():
            lo, hi = int(np.nanargmin(ys)), int(np.nanargmax(ys))
            lines.append(
                f"  {title}: worst {ys[lo]:.3g} at {xs[lo]}, best {ys[hi]:.3g} at {xs[hi]}"
            )
    return "\n".join(lines)


def disconnect_figure(plt: Any, summary: Path, compare: Path | None, x: str | None) -> Any:
    """The study figure (module docstring)."""
    fig, axes = plt.subplots(4, 2, figsize=(12, 10))
    left, right = axes[:3, 0], axes[:, 1]
    axes[3, 0].axis("off")
    sources = [(summary, "-o", summary.parent.name)]
    if compare is not None:
        sources.append((compare, "--s", compare.parent.name))
    texts = []
    for path, style, label in sources:
        column, rows = study_rows(path, x)
        texts.append(study_text(column, rows, label))
        _phase_panels(left, column, rows, style, label)
        _histories(
            right, path.parent, worst_row(rows), style.replace("o", "").replace("s", ""), label
        )
    axes[3, 0].text(
        0.0,
        1.0,
        "\n\n".join(texts),
        va="top",
        family="monospace",
        fontsize=7,
        transform=axes[3, 0].transAxes,
    )
    left[0].legend(fontsize=8)
    right[0].legend(fontsize=7)
    fig.tight_layout()
    return fig
