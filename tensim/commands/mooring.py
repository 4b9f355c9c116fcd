"""``tensim mooring CASE``: restoring curve, line utilisation and stiffness of the mooring.

Writes into the output folder (default ``results/<case name>/``):

- ``mooring_curve.csv``: columns ``surge`` [m], ``force_x`` [N] (mooring force on the
  platform in surge), ``tension_1`` ... ``tension_N`` [N] (fairlead tensions), for surge
  offsets with heave, roll, pitch, sway and yaw held at zero;
- ``mooring_properties.csv``: ``quantity,value,units`` rows with the linearised stiffness
  at zero offset, the vertical load, the anchor radius and uplift, the pretension;
- ``mooring_curve.png``: the restoring curve and the line utilisation (tension / MBL).

Every file is written atomically (temporary file, then rename).
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np

from tensim.case.load import load_case
from tensim.errors import CaseError, RunError
from tensim.io.atomic import write_bytes_atomic, write_text_atomic
from tensim.io.cache import case_cache_dir
from tensim.model.mooring import build_mooring
from tensim.physics.base import DOF_NAMES
from tensim.physics.mooring import MooringSystem

#: Points of the restoring curve, and the fraction of the table's horizontal margin spanned.
CURVE_POINTS = 81
CURVE_FRACTION = 0.8


def _write_csv(path: Path, header: list[str], rows: list[list[object]]) -> None:
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    write_text_atomic(path, text.getvalue())


def restoring_curve(system: MooringSystem, margin: float) -> dict[str, np.ndarray]:
    """Surge offsets [m], force_x [N], tensions (n, N) [N] and utilisation (n, N) [-]."""
    extent = CURVE_FRACTION * margin
    surge = np.linspace(-extent, extent, CURVE_POINTS)
    force_x = np.empty_like(surge)
    tensions = np.empty((surge.size, system.n_lines))
    utilisation = np.empty_like(tensions)
    for i, offset in enumerate(surge):
        x = np.array([offset, 0.0, 0.0, 0.0, 0.0, 0.0])
        force_x[i] = system.static_force(x)[0]
        tensions[i] = system.fairlead_tensions(x)
        utilisation[i] = system.utilisation(x)
    return {"surge": surge, "force_x": force_x, "tensions": tensions, "utilisation": utilisation}


def mooring_properties(system: MooringSystem) -> list[list[object]]:
    """``[quantity, value, units]`` rows at zero offset."""
    zero = np.zeros(6)
    stiffness = system.stiffness(zero)
    load = system.static_force(zero)
    tensions = system.fairlead_tensions(zero)
    radii = np.hypot(system.anchors[:, 0], system.anchors[:, 1])
    units = ("N/m", "N/m", "N/m", "N m/rad", "N m/rad", "N m/rad")
    rows: list[list[object]] = [
        [f"stiffness_{n}", f"{stiffness[j, j]:.6g}", u]
        for j, (n, u) in enumerate(zip(DOF_NAMES, units, strict=True))
    ]
    rows += [
        ["stiffness_surge_pitch", f"{stiffness[0, 4]:.6g}", "N/rad"],
        ["vertical_load", f"{-load[2]:.6g}", "N"],
        ["fairlead_tension_mean", f"{tensions.mean():.6g}", "N"],
        ["anchor_radius_mean", f"{radii.mean():.6g}", "m"],
        ["anchor_uplift_mean", f"{system.anchor_uplift(zero).mean():.6g}", "N"],
        ["utilisation_max", f"{system.utilisation(zero).max():.6g}", "-"],
    ]
    return rows


def _plot(path: Path, curve: dict[str, np.ndarray], case_name: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (ax_force, ax_use) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    ax_force.plot(curve["surge"], curve["force_x"] / 1e3, color="k")
    ax_force.set_xlabel("surge offset [m]")
    ax_force.set_ylabel("mooring force in surge [kN]")
    ax_force.set_title(f"{case_name}: restoring curve")
    ax_force.grid(True, alpha=0.4)
    for i in range(curve["utilisation"].shape[1]):
        style = "-" if 2 * i < curve["utilisation"].shape[1] else "--"  # mirror lines overlap
        ax_use.plot(curve["surge"], curve["utilisation"][:, i], style, label=f"line {i + 1}")
    ax_use.set_xlabel("surge offset [m]")
    ax_use.set_ylabel("line utilisation, tension / MBL [-]")
    ax_use.set_title("line utilisation (largest over segments)")
    ax_use.grid(True, alpha=0.4)
    ax_use.legend(fontsize="small", ncol=2)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=120)
    plt.close(figure)
    write_bytes_atomic(path, buffer.getvalue())


def write_mooring_curve(case_path: Path, out_dir: Path | None, overrides: list[str]) -> list[Path]:
    """Tabulate a case's mooring and write its curve, properties and plot; the paths written.

    Raises CaseError for bad input (including a case without a ``mooring`` section) and
    RunError when the line solution or the writing fails.
    """
    case_path = Path(case_path)
    case = load_case(case_path, overrides)
    if case.mooring is None:
        raise CaseError(f"{case_path}: mooring: section is missing (nothing to tabulate)")
    env = case.environment
    system = build_mooring(
        case.mooring,
        env.water_depth,
        env.water_density,
        env.gravity,
        case_cache_dir(case_path),
    )
    curve = restoring_curve(system, case.mooring.table.horizontal_margin)
    if not all(math.isfinite(v) for v in curve["force_x"]):
        raise RunError("mooring: the restoring curve has non-finite forces")
    folder = Path(out_dir) if out_dir is not None else Path("results") / case.name
    header = ["surge", "force_x", *[f"tension_{i + 1}" for i in range(system.n_lines)]]
    rows: list[list[object]] = [
        [f"{s:.6g}", f"{f:.8g}", *[f"{t:.8g}" for t in tensions]]
        for s, f, tensions in zip(curve["surge"], curve["force_x"], curve["tensions"], strict=True)
    ]
    paths = [folder / "mooring_curve.csv", folder / "mooring_properties.csv"]
    paths.append(folder / "mooring_curve.png")
    try:
        _write_csv(paths[0], header, rows)
        _write_csv(paths[1], ["quantity", "value", "units"], mooring_properties(system))
        _plot(paths[2], curve, case.name)
    except OSError as exc:
        raise RunError(f"mooring: cannot write {exc.filename or folder} ({exc.strerror})") from None
    return paths
