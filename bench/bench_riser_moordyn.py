"""Benchmark: tensim's riser against MoorDyn v2 on the same line
(docs/validation.md#riser-and-moordyn).

The 1500 m riser of docs/theory.md#riser (``RiserSection`` defaults, ``grading: uniform``, 60
elements) in still water, water depth 1510 m (every node wet, so neither code's surface
piercing enters), top tension 6.17 MN. Top node driven horizontally by
``X = 5 sin(2 pi t / 10)`` m (2-period ramp); vertically on a linear spring of 3 x 70 kN/m
(the tensioner's linear stiffness) preloaded to the static tension, in both codes (MoorDyn:
the fairlead is a coupled point whose vertical motion is integrated with MoorDyn's fairlead
force, see :func:`riser_driven.run_moordyn` in this folder). 200 s after the ramp;
ranges over the last 100 s.

Printed, one line per figure with its target beside it: wall time of tensim (JIT warm,
best of 3) and of MoorDyn (time inside ``moordyn.Step`` only, best of 2: the Python loop
around it is not charged to MoorDyn), their ratio with MoorDyn at tensim's step and at its
own largest stable step (RK2, its default scheme), and the relative differences of the
top-tension, bottom-tension and top-angle ranges. Exit code 0 always (benchmarks never gate).
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import sys
import time

import numpy as np

RAMP = 20.0  # [s] two periods
AFTER_RAMP = 200.0  # [s] simulated after the ramp
WINDOW = 100.0  # [s] statistics over the last WINDOW seconds
WATER_DEPTH = 1510.0  # [m]
TOP_TENSION = 6.17e6  # [N]
TOP_STIFFNESS = 3 * 70e3  # [N/m]
MOORDYN_LARGEST_DT = 8e-3  # [s] RK2: 8 ms runs, 9 ms diverges in the first second (measured)
REPEATS_TENSIM = 3
REPEATS_MOORDYN = 2


def _ranges(result: object, duration: float) -> dict[str, float]:
    window = result.time >= duration - WINDOW - 1e-9  # type: ignore[attr-defined]
    names = ("top_tension", "bottom_tension", "top_angle")
    return {name: float(np.ptp(result[name][window])) for name in names}  # type: ignore[index]


def _difference(tensim_value: float, moordyn_value: float) -> float:
    return 100.0 * (tensim_value - moordyn_value) / moordyn_value


def bench_riser_moordyn(vertical: str = "spring") -> list[str]:
    """Figures of the riser benchmark (module docstring), one printable line each."""
    from riser_driven import TopMotion, driven_riser, run_driven, run_moordyn

    from tensim.case.riser_schema import RiserSection
    from tensim.model.riser import build_riser

    if importlib.util.find_spec("moordyn") is None:
        return ["riser vs MoorDyn: skipped (the moordyn package is not installed)"]
    section = RiserSection(grading="uniform", n_elements=60)
    model = build_riser(section, WATER_DEPTH, 1025.0, 9.80665, TOP_STIFFNESS)
    setup = driven_riser(model, TOP_TENSION, TOP_STIFFNESS, vertical)  # type: ignore[arg-type]
    motion = TopMotion(amplitude=5.0, period=10.0, ramp=RAMP)
    duration = RAMP + AFTER_RAMP
    run_driven(setup, motion, 1.0)  # JIT warm-up
    tensim = min(
        (run_driven(setup, motion, duration) for _ in range(REPEATS_TENSIM)),
        key=lambda r: r.wall_time,
    )
    same_dt = [run_moordyn(setup, motion, duration) for _ in range(REPEATS_MOORDYN)]
    md_same, md_same_time = min(same_dt, key=lambda r: r[1])
    large = [run_moordyn(setup, motion, duration, MOORDYN_LARGEST_DT) for _ in range(2)]
    md_large, md_large_time = min(large, key=lambda r: r[1])
    ours, theirs = _ranges(tensim, duration), _ranges(md_same, duration)
    theirs_large = _ranges(md_large, duration)
    version = importlib.metadata.version("moordyn")
    lines = [
        f"riser vs MoorDyn {version} ({vertical} top, {section.n_elements} elements, "
        f"{duration:.0f} s simulated, ranges over the last {WINDOW:.0f} s):",
        f"  tensim wall {tensim.wall_time:.3f} s at dt = {setup.dt * 1e3:.3f} ms "
        f"({duration / tensim.wall_time:.0f}x real time)",
        f"  MoorDyn wall {md_same_time:.3f} s at dt = {setup.dt * 1e3:.3f} ms (RK2), "
        f"{md_large_time:.3f} s at its largest stable dt = {MOORDYN_LARGEST_DT * 1e3:.1f} ms",
        f"  speed ratio MoorDyn / tensim: {md_same_time / tensim.wall_time:.2f} at the same dt, "
        f"{md_large_time / tensim.wall_time:.2f} at MoorDyn's largest dt   (target >= 1)",
    ]
    labels = {
        "top_tension": ("top tension range", 1e-3, "kN"),
        "bottom_tension": ("bottom tension range", 1e-3, "kN"),
        "top_angle": ("top angle range", 180.0 / np.pi, "deg"),
    }
    for name, (label, scale, unit) in labels.items():
        lines.append(
            f"  {label}: tensim {ours[name] * scale:.4g} {unit}, MoorDyn "
            f"{theirs[name] * scale:.4g} {unit}: {_difference(ours[name], theirs[name]):+.2f} % "
            f"(at MoorDyn's largest dt {_difference(ours[name], theirs_large[name]):+.2f} %)"
            f"   (target within 2 %)"
        )
    return lines


def main() -> int:
    started = time.perf_counter()
    verticals = sys.argv[1:] or ["spring"]
    for vertical in verticals:
        for line in bench_riser_moordyn(vertical):
            print(line, flush=True)
    print(f"  (benchmark wall {time.perf_counter() - started:.1f} s)", flush=True)
    return 0


if __name__ == "__main__":
    try:
        raise SystemExit(main())
    except Exception as exc:  # a benchmark reports, never gates
        print(f"riser vs MoorDyn: failed: {exc!r}", flush=True)
        raise SystemExit(0) from None
