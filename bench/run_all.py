"""Benchmarks (``make bench``): the figures of docs/validation.md#performance, measured in one run,
never a test gate.

Each item prints one line: what was measured, the figure, and its target. Run from the
repository root with the venv's python; numba caches are warmed before timing.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CASES = REPO / "cases"


def bench_prescribed_stroke() -> str:
    import tensim

    case = tensim.load_case(CASES / "tensioner_cyclic.yaml", ["solver.duration=1000"])
    tensim.run(case)
    result = tensim.run(case)
    steps = round(case.solver.duration / case.solver.dt)
    return (
        f"prescribed stroke: {steps / result.summary['wall_time'] / 1e6:.2f} M steps/s, "
        f"{result.summary['realtime_factor']:.0f}x real time at dt = {case.solver.dt} s"
    )


def bench_regular1_solver() -> str:
    import tensim

    case = tensim.load_case(CASES / "regular1.yaml")
    warm = ["solver.duration=10", "output.transient=0", "waves.kind=none"]  # calm: no warning
    tensim.run(tensim.load_case(CASES / "regular1.yaml", warm))
    factors = [tensim.run(case).summary["realtime_factor"] for _ in range(2)]
    return (
        f"regular1 solver time loop: {max(factors):.0f}x real time (1000 s at dt = "
        f"{case.solver.dt} s, one core, JIT warm; target >= 1000x)"
    )


def bench_regular1_process() -> str:
    with tempfile.TemporaryDirectory() as out:
        command = [
            sys.executable,
            "-m",
            "tensim.cli",
            "run",
            str(CASES / "regular1.yaml"),
            "--out",
            out,
            "--quiet",
        ]
        subprocess.run(command, check=True, stdin=subprocess.DEVNULL)  # warm every cache
        best = float("inf")
        for _ in range(2):
            started = time.perf_counter()
            subprocess.run(command, check=True, stdin=subprocess.DEVNULL)
            best = min(best, time.perf_counter() - started)
    return (
        f"regular1 whole `tensim run` process: {best:.2f} s for 1000 s simulated, "
        f"{1000 / best:.0f}x real time (target >= 400x, under 2.5 s)"
    )


def bench_sweep_scaling() -> str:
    values = "8:13:1"
    timings = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as out:
            command = [
                sys.executable,
                "-m",
                "tensim.cli",
                "sweep",
                str(CASES / "regular1.yaml"),
                "--param",
                "waves.period",
                "--values",
                values,
                "--workers",
                str(workers),
                "--out",
                out,
                "--quiet",
            ]
            started = time.perf_counter()
            subprocess.run(command, check=True, stdin=subprocess.DEVNULL)
            timings[workers] = time.perf_counter() - started
    rate = {w: 6 / t * 60 for w, t in timings.items()}
    return (
        f"sweep of 6 regular1 points (1000 s each): {rate[1]:.1f} points/min with 1 worker, "
        f"{rate[2]:.1f} with 2: speed-up {timings[1] / timings[2]:.2f}x (target >= 1.7x)"
    )


def bench_memory_three_hours() -> str:
    code = (
        "import resource, tensim; "
        f"c = tensim.load_case(r'{CASES / 'irregular.yaml'}', "
        "['solver.duration=10800', 'output.transient=1000']); r = tensim.run(c); "
        "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, "
        "r.summary['realtime_factor'])"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        check=True,
        capture_output=True,
        text=True,
        stdin=subprocess.DEVNULL,
    )
    peak_kib, factor = out.stdout.split()[-2:]
    return (
        f"3-hour irregular run at 0.1 s output: peak memory {int(peak_kib) / 1024:.0f} MiB "
        f"(target < 1024 MiB), {float(factor):.0f}x real time"
    )


def bench_riser_moordyn() -> list[str]:
    sys.path.insert(0, str(REPO / "bench"))
    from bench_riser_moordyn import bench_riser_moordyn as run

    return run("spring")


def main() -> int:
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    print(
        f"tensim benchmarks on {os.cpu_count()} cores; "
        f"user time so far {resource.getrusage(resource.RUSAGE_SELF).ru_utime:.1f} s",
        flush=True,
    )
    for bench in (
        bench_prescribed_stroke,
        bench_regular1_solver,
        bench_regular1_process,
        bench_sweep_scaling,
        bench_memory_three_hours,
    ):
        try:
            print(bench(), flush=True)
        except Exception as exc:  # a benchmark that fails is reported, never fatal
            print(f"{bench.__name__}: failed ({type(exc).__name__}: {exc})", flush=True)
    for line in bench_riser_moordyn():
        print(line, flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
