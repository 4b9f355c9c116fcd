"""Benchmarks (``make bench``): the figures of docs/validation.md#performance, measured in one run,
never a test gate.

Each item prints one line: what was measured, the figure, and its target. Run from the
repository root with the venv's python; numba caches are warmed before timing.
"""

from __future__ import annotations

import csv
import os
import platform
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


SCHEMES = {"imex (new)": [], "symplectic_euler (old)": ["solver.integrator=symplectic_euler"]}
#: The old scheme's step on the shipped mesh is 0.143 ms (its explicit bending dashpots), so it
#: runs 200 s of each case (a rate per simulated second, as the new scheme's): 1000 s would
#: take about 2.5 minutes a run, the 3-hour sea about 30.
OLD_SPAN = ["solver.duration=200", "output.transient=100"]
THREE_HOURS = ["solver.duration=10800", "output.transient=1000"]
_PEAK = (
    "import atexit, resource, runpy, sys; "
    "atexit.register(lambda: print('PEAK_KIB', "
    "resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, file=sys.stderr)); "
    "sys.argv = ['tensim', *sys.argv[1:]]; runpy.run_module('tensim.cli', run_name='__main__')"
)


def machine() -> str:
    """CPU model, core count, OS and Python of this machine."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, "
        f"Python {platform.python_version()}"
    )


def _cli_run(case: str, overrides: list[str]) -> tuple[dict[str, str], float, float]:
    """One ``tensim run`` in a fresh process: (summary row, process wall [s], peak RSS [MiB])."""
    with tempfile.TemporaryDirectory() as out:
        command = [sys.executable, "-c", _PEAK, "run", str(CASES / f"{case}.yaml")]
        for item in overrides:
            command += ["--set", item]
        command += ["--out", out, "--quiet"]
        started = time.perf_counter()
        done = subprocess.run(
            command, check=True, capture_output=True, text=True, stdin=subprocess.DEVNULL
        )
        wall = time.perf_counter() - started
        peak = [line for line in done.stderr.splitlines() if line.startswith("PEAK_KIB")]
        with open(Path(out) / "summary.csv", newline="") as stream:
            row = next(csv.DictReader(stream))
    return row, wall, int(peak[-1].split()[1]) / 1024 if peak else float("nan")


def bench_schemes(case: str, overrides: list[str], label: str, repeats: int = 2) -> list[str]:
    """Old and new scheme side by side on one case: real-time factor of the loop, us per
    simulated second, process wall time and peak memory (best of ``repeats`` after a warm
    run that fills the JIT and model caches)."""
    lines = [f"{label}:"]
    for scheme, extra in SCHEMES.items():
        old = bool(extra)
        settings = [*overrides, *extra, *(OLD_SPAN if old else [])]
        if repeats > 1 and not old:
            _cli_run(case, settings)  # warm: JIT cache, model caches
        runs = [_cli_run(case, settings) for _ in range(1 if old else repeats)]
        row, wall, peak = min(runs, key=lambda r: float(r[0]["wall_time"]))
        loop = float(row["wall_time"])
        simulated = float(row["simulated_time"])
        lines.append(
            f"  {scheme:24s} loop {float(row['realtime_factor']):7.0f}x real time, "
            f"{1e6 * loop / simulated:8.0f} us per simulated s, process {wall:7.2f} s, "
            f"peak {peak:5.0f} MiB (dt {float(row['solver_dt']) * 1e3:.3f} ms"
            f"{', 200 s simulated' if old else ''})"
        )
    return lines


def bench_regular1_solver() -> str:
    import tensim

    case = tensim.load_case(CASES / "regular1.yaml")
    warm = ["solver.duration=10", "output.transient=0", "waves.kind=none"]  # calm: no warning
    tensim.run(tensim.load_case(CASES / "regular1.yaml", warm))
    factors = [tensim.run(case).summary["realtime_factor"] for _ in range(2)]
    return (
        f"regular1 solver time loop: {max(factors):.0f}x real time (1000 s, solver.dt "
        f"{case.solver.dt}, one core, JIT warm; target >= 1000x)"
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


def _sweep_seconds(workers: int, values: str = "8:13:1") -> float:
    """Wall time [s] of one ``tensim sweep`` of regular1 over ``waves.period`` (fresh output)."""
    with tempfile.TemporaryDirectory() as out:
        command = [sys.executable, "-m", "tensim.cli", "sweep", str(CASES / "regular1.yaml"),
                   "--param", "waves.period", "--values", values, "--workers", str(workers),
                   "--out", out, "--quiet"]  # fmt: skip
        started = time.perf_counter()
        subprocess.run(command, check=True, stdin=subprocess.DEVNULL)
        return time.perf_counter() - started


def bench_sweep_scaling(repeats: int = 3) -> str:
    """6 regular1 points with 1 and 2 workers, ``repeats`` pairs one after the other (the
    load of a shared machine changes by the minute), after a sweep that fills the JIT and
    model caches (the points' caches are beside the case, shared with ``tensim run``); and
    this machine's ceiling measured in the same run: the same 6 points as separate
    ``tensim run`` processes two at a time against one at a time, and a pure-Python loop."""
    _sweep_seconds(2)  # warm: JIT cache, model caches of the six points
    pairs = [(_sweep_seconds(1), _sweep_seconds(2)) for _ in range(repeats)]
    ratios = ", ".join(f"{one / two:.2f}x" for one, two in pairs)
    best_one, best_two = min(one for one, _ in pairs), min(two for _, two in pairs)
    runs = [
        [sys.executable, "-m", "tensim.cli", "run", str(CASES / "regular1.yaml"), "--quiet",
         "--set", f"waves.period={period}"]
        for period in range(8, 14)
    ]  # fmt: skip
    arithmetic = [[sys.executable, "-c", "s = 0\nfor i in range(40_000_000): s += i"]] * 6
    return (
        f"sweep of 6 regular1 points (1000 s each): best {6 / best_one * 60:.1f} points/min "
        f"with 1 worker, {6 / best_two * 60:.1f} with 2; speed-up of each pair {ratios} "
        f"(target >= 1.7x); this machine's ceiling, measured now: the same 6 points as "
        f"separate `tensim run` processes {_process_speedup(runs):.2f}x, a pure-Python loop "
        f"{_process_speedup(arithmetic):.2f}x"
    )


def _process_speedup(commands: list[list[str]]) -> float:
    """Throughput of ``commands`` two processes at a time over one at a time [-]."""

    def elapsed(parallel: int) -> float:
        with tempfile.TemporaryDirectory() as out:
            started = time.perf_counter()
            pending = list(commands)
            running: list[subprocess.Popen[bytes]] = []
            while pending or running:
                while pending and len(running) < parallel:
                    command = pending.pop()
                    if "run" in command:
                        command = [*command, "--out", str(Path(out) / str(len(pending)))]
                    running.append(subprocess.Popen(command, stdin=subprocess.DEVNULL))
                while all(p.poll() is None for p in running):  # until any one ends
                    time.sleep(0.01)
                running = [p for p in running if p.poll() is None]
            return time.perf_counter() - started

    return elapsed(1) / elapsed(2)


def bench_first_run_compile() -> str:
    """Whole ``tensim run`` of regular1 with an empty numba cache (compiles every kernel)."""
    with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as out:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        command = [sys.executable, "-m", "tensim.cli", "run", str(CASES / "regular1.yaml")]
        command += ["--out", out, "--quiet"]
        started = time.perf_counter()
        subprocess.run(command, check=True, stdin=subprocess.DEVNULL, env=env)
        first = time.perf_counter() - started
        started = time.perf_counter()
        subprocess.run(command, check=True, stdin=subprocess.DEVNULL, env=env)
        warm = time.perf_counter() - started
    return (
        f"regular1 first run with an empty JIT cache: {first:.1f} s, then {warm:.2f} s: "
        f"compile about {first - warm:.1f} s (target < 30 s)"
    )


def bench_riser_moordyn() -> list[str]:
    sys.path.insert(0, str(REPO / "bench"))
    from bench_riser_moordyn import bench_riser_moordyn as run

    return run("spring")


def main() -> int:
    os.environ.setdefault("NUMBA_NUM_THREADS", "1")
    print(f"tensim benchmarks on {machine()}", flush=True)
    comparisons = (
        ("regular1", [], "regular1 (1000 s)"),
        ("irregular", [], "irregular seed 1 (1000 s)"),
        ("irregular", THREE_HOURS, "irregular seed 1, 3 hours (10800 s, output 0.1 s)"),
    )
    if "--quick" in sys.argv:
        comparisons = comparisons[:1]
    for case, overrides, label in comparisons:
        try:
            for line in bench_schemes(case, overrides, label, 1 if overrides else 2):
                print(line, flush=True)
        except Exception as exc:  # a benchmark that fails is reported, never fatal
            print(f"{label}: failed ({type(exc).__name__}: {exc})", flush=True)
    for bench in (
        bench_prescribed_stroke,
        bench_regular1_solver,
        bench_regular1_process,
        bench_first_run_compile,
        bench_sweep_scaling,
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
