"""Benchmarks (``make bench``): ratios measured in one run, never a test gate.

Each item prints one line: what was measured, the figure, and its target where SPEC
Sec. 12 sets one.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def bench_prescribed_stroke() -> str:
    import tensim

    case = tensim.load_case(REPO / "cases" / "tensioner_cyclic.yaml", ["solver.duration=1000"])
    tensim.run(case)  # warm
    started = time.perf_counter()
    result = tensim.run(case)
    wall = time.perf_counter() - started
    steps = round(case.solver.duration / case.solver.dt)
    return (
        f"prescribed stroke: {steps / wall / 1e6:.2f} M steps/s, "
        f"{result.summary['realtime_factor']:.0f}x real time at dt = {case.solver.dt} s"
    )


def main() -> int:
    sys.path.insert(0, str(REPO / "bench"))
    for bench in (bench_prescribed_stroke,):
        print(bench(), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
