"""Command line (docs/user-guide.md#command-line): a thin Typer layer over :mod:`tensim.api`.

Exit codes: 0 success, 1 bad input (nothing was run), 2 a run failed. Every error is one
line per problem on stderr, never a traceback (``--verbose`` adds it for bug reports).
"""

from __future__ import annotations

import os

# tensim's matrices are small (at most a few hundred rows): threaded BLAS only adds overhead,
# and on a busy machine its spinning threads slow a radiation fit from 0.04 s to several
# seconds. Set before numpy is first imported; a user's own setting wins.
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import json  # noqa: E402
import logging  # noqa: E402
import math  # noqa: E402
import sys  # noqa: E402
from collections.abc import Callable  # noqa: E402
from enum import StrEnum  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Annotated, Any, TypeVar  # noqa: E402

import typer  # noqa: E402
from typer.core import TyperGroup  # noqa: E402

from tensim.errors import CaseError, RunError, TensimError  # noqa: E402

LOG = logging.getLogger("tensim")
EXIT_BAD_INPUT = 1
EXIT_RUN_FAILED = 2


def _as_bad_input(exc: Exception) -> None:
    """Give a command-line usage error (a ``UsageError`` of click, or of the click Typer
    vendors) the bad-input exit code."""
    if any(cls.__name__ == "UsageError" for cls in type(exc).__mro__):
        exc.exit_code = EXIT_BAD_INPUT  # type: ignore[attr-defined]


class _BadInputGroup(TyperGroup):
    """Command-line usage errors (unknown option, bad choice, missing argument) exit 1 like
    every bad input: click's default 2 is reserved for failed runs."""

    def make_context(self, *args: Any, **kwargs: Any) -> Any:
        try:
            return super().make_context(*args, **kwargs)
        except Exception as exc:
            _as_bad_input(exc)
            raise

    def invoke(self, ctx: Any) -> Any:
        try:
            return super().invoke(ctx)
        except Exception as exc:
            _as_bad_input(exc)
            raise


app = typer.Typer(
    cls=_BadInputGroup,
    add_completion=False,
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    help="tensim: platform / riser tensioner / riser / mooring simulation in waves.",
)

CaseArg = Annotated[Path, typer.Argument(help="Case file (YAML).")]
SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override a case field: key.path=value (repeatable)."),
]
OutOpt = Annotated[Path | None, typer.Option("--out", help="Output folder.")]
QuietOpt = Annotated[bool, typer.Option("--quiet", help="Only errors.")]
VerboseOpt = Annotated[bool, typer.Option("--verbose", help="Debug logging, tracebacks.")]

T = TypeVar("T")


def _setup_logging(quiet: bool = False, verbose: bool = False) -> None:
    level = logging.DEBUG if verbose else logging.WARNING if quiet else logging.INFO
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", force=True)
    for noisy in ("numba", "matplotlib", "distributed", "h5py", "capytaine", "fsspec"):
        logging.getLogger(noisy).setLevel(max(level, logging.WARNING))


def _fail(code: int, lines: list[str]) -> typer.Exit:
    for line in lines:
        typer.echo(line, err=True)
    return typer.Exit(code)


def guarded(action: Callable[[], T], verbose: bool = False) -> T:
    """Run ``action``, mapping tensim errors to exit codes and one-line messages."""
    try:
        return action()
    except CaseError as exc:
        raise _fail(EXIT_BAD_INPUT, [f"error: {p}" for p in exc.problems]) from None
    except RunError as exc:
        raise _fail(EXIT_RUN_FAILED, [f"run failed: {exc}"]) from None
    except TensimError as exc:
        raise _fail(EXIT_RUN_FAILED, [f"error: {exc}"]) from None
    except KeyboardInterrupt:
        raise _fail(130, ["interrupted"]) from None
    except Exception as exc:
        if verbose:
            import traceback

            traceback.print_exc()
        text = str(exc).splitlines()[0] if str(exc) else ""
        raise _fail(EXIT_RUN_FAILED, [f"internal error: {type(exc).__name__}: {text}"]) from None


def _load(case: Path, overrides: list[str] | None) -> Any:
    from tensim.case.load import load_case

    return load_case(case, overrides or [])


#: Wall time [s] after which a coupled run shows its progress on a terminal.
PROGRESS_AFTER = 2.0


def _progress_printer() -> Any:
    """A progress line on the terminal (stderr) for coupled runs longer than a few seconds:
    simulated time, real-time factor, time left."""
    import time

    started = time.perf_counter()

    def show(simulated: float, duration: float, wall: float) -> None:
        if time.perf_counter() - started < PROGRESS_AFTER or wall <= 0 or simulated <= 0:
            return
        factor = simulated / wall
        left = (duration - simulated) / factor
        sys.stderr.write(
            f"\r  t = {simulated:.0f} / {duration:.0f} s, {factor:.0f}x real time, "
            f"{left:.0f} s left   "
        )
        if simulated >= duration:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return show


@app.command()
def run(
    case: CaseArg,
    out: OutOpt = None,
    overrides: SetOpt = None,
    quiet: QuietOpt = False,
    verbose: VerboseOpt = False,
) -> None:
    """Run a case; write <out>/<case>.h5 and <out>/summary.csv."""
    _setup_logging(quiet, verbose)

    def action() -> None:
        from tensim.api import run_and_write

        validated = _load(case, overrides)
        progress = _progress_printer() if not quiet and sys.stderr.isatty() else None
        result, paths = run_and_write(validated, out, progress)
        assert result is not None
        if not quiet:
            typer.echo(final_line(validated.name, validated.kind, result.summary))
            for path in paths:
                typer.echo(f"wrote {path}")

    guarded(action, verbose)


def _value(summary: dict[str, Any], key: str, scale: float = 1.0) -> float:
    try:
        return float(summary.get(key, math.nan)) / scale
    except (TypeError, ValueError):
        return math.nan


def final_line(name: str, kind: str, summary: dict[str, Any]) -> str:
    """The one-line result of ``tensim run``, fitting what the run computed."""
    speed = f"{_value(summary, 'realtime_factor'):.0f}x real time"
    tension = (
        f"tension {_value(summary, 'tension_min', 1e6):.4f}-"
        f"{_value(summary, 'tension_max', 1e6):.4f} MN"
    )
    if kind == "platform":
        heave = f"heave {_value(summary, 'heave_min'):.3f} to {_value(summary, 'heave_max'):.3f} m"
        surge = f"surge {_value(summary, 'surge_min'):.3f} to {_value(summary, 'surge_max'):.3f} m"
        pitch = (
            f"pitch {math.degrees(_value(summary, 'pitch_min')):.3f} to "
            f"{math.degrees(_value(summary, 'pitch_max')):.3f} deg"
        )
        return f"{name}: platform alone: {heave}, {surge}, {pitch}, {speed}"
    if kind == "prescribed_stroke":
        energy = _value(summary, "energy_per_cycle", 1e6)
        return (
            f"{name}: prescribed stroke {_value(summary, 'stroke_min'):.3f} to "
            f"{_value(summary, 'stroke_max'):.3f} m: {tension}, friction energy "
            f"{energy:.4f} MJ per cycle, {speed}"
        )
    return (
        f"{name}: {tension}, stroke {_value(summary, 'stroke_min'):.3f} to "
        f"{_value(summary, 'stroke_max'):.3f} m, {speed}"
    )


@app.command()
def validate(case: CaseArg, overrides: SetOpt = None) -> None:
    """Check a case without running it."""
    _setup_logging(quiet=True)

    def action() -> None:
        from tensim.solver.checks import check_case

        validated = _load(case, overrides)
        if validated.kind == "none" and validated.mooring is not None:
            from tensim.solver.consistency import mooring_seabed_problems

            problems = mooring_seabed_problems(validated)
            if problems:
                raise CaseError(problems)
            typer.echo(
                f"{case}: ok (mooring case '{validated.name}': the input of 'tensim mooring'; "
                "nothing for 'tensim run')"
            )
            return
        check_case(validated, str(case))
        typer.echo(f"{case}: ok ({validated.kind} case '{validated.name}')")

    guarded(action)


@app.command()
def schema() -> None:
    """Print the JSON schema of case files."""
    from tensim.case.schema import Case

    typer.echo(json.dumps(Case.model_json_schema(), indent=2))


class PlotKind(StrEnum):
    hysteresis = "hysteresis"
    timeseries = "timeseries"
    spectrum = "spectrum"
    friction = "friction"
    sweep = "sweep"
    rainflow = "rainflow"
    exceedance = "exceedance"
    disconnect = "disconnect"


class PlotFormat(StrEnum):
    png = "png"
    svg = "svg"
    pdf = "pdf"


@app.command()
def plot(
    result: Annotated[Path, typer.Argument(help="Result HDF5 file (or summary CSV for sweep).")],
    kind: Annotated[PlotKind, typer.Option("--kind")] = PlotKind.hysteresis,
    channels: Annotated[list[str] | None, typer.Option("--channels")] = None,
    compare: Annotated[Path | None, typer.Option("--compare", help="Overlay a result.")] = None,
    x: Annotated[str | None, typer.Option("--x", help="Sweep plot x column.")] = None,
    y: Annotated[str | None, typer.Option("--y", help="Sweep plot y column.")] = None,
    fmt: Annotated[PlotFormat, typer.Option("--format")] = PlotFormat.png,
    out: Annotated[Path | None, typer.Option("--out", help="Output file.")] = None,
    start: Annotated[
        float | None,
        typer.Option("--from", help="Start of the time window [s] (hysteresis: output.transient)."),
    ] = None,
    end: Annotated[float | None, typer.Option("--to", help="End of the time window [s].")] = None,
) -> None:
    """Draw hysteresis loops, time series, spectra, friction curves, sweep results, rainflow
    cycle histograms, peak exceedance or a disconnect phase study."""
    _setup_logging(quiet=True)

    def action() -> None:
        from tensim.plots import make_plot

        path = make_plot(
            result, kind.value, channels or [], compare, x, y, fmt.value, out, start, end
        )
        typer.echo(f"wrote {path}")

    guarded(action)


@app.command()
def report(
    out: Annotated[Path, typer.Option("--out", help="Output folder.")] = Path("results/validation"),
    quick: Annotated[bool, typer.Option("--quick", help="Short runs (for tests).")] = False,
    cases: Annotated[Path | None, typer.Option("--cases", help="Shipped cases folder.")] = None,
    verbose: VerboseOpt = False,
) -> None:
    """Validation report against the paper: report.html and report.md with figures."""
    _setup_logging(verbose=verbose)

    def action() -> None:
        from tensim.commands.report import run_report

        for path in run_report(out, quick=quick, cases=cases):
            typer.echo(f"wrote {path}")

    guarded(action, verbose)


@app.command()
def hydro(case: CaseArg, overrides: SetOpt = None, verbose: VerboseOpt = False) -> None:
    """Compute the BEM hydrodynamic database (Capytaine) of the case's hull."""
    _setup_logging(verbose=verbose)

    def action() -> None:
        from tensim.commands.hydro import run_hydro

        path = run_hydro(case, overrides or [])
        typer.echo(f"wrote {path}")

    guarded(action, verbose)


@app.command()
def mooring(case: CaseArg, out: OutOpt = None, overrides: SetOpt = None) -> None:
    """Mooring restoring curve: mooring_curve.csv and a plot."""
    _setup_logging()

    def action() -> None:
        from tensim.commands.mooring import write_mooring_curve

        for path in write_mooring_curve(case, out, overrides or []):
            typer.echo(f"wrote {path}")

    guarded(action)


@app.command()
def sweep(
    case: CaseArg,
    param: Annotated[
        list[str] | None, typer.Option("--param", help="Key path to sweep (repeatable).")
    ] = None,
    values: Annotated[
        list[str] | None,
        typer.Option("--values", help="start:stop:step (inclusive) or a comma list, per --param."),
    ] = None,
    zipped: Annotated[
        bool, typer.Option("--zip", help="Pair the lists instead of crossing.")
    ] = False,
    points: Annotated[
        Path | None, typer.Option("--points", help="CSV: a column per key path, optional weight.")
    ] = None,
    overrides: SetOpt = None,
    workers: Annotated[int | None, typer.Option("--workers", min=1)] = None,
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", help="Dask scheduler address, tcp://HOST:PORT.")
    ] = None,
    local_cluster: Annotated[
        bool, typer.Option("--local-cluster", help="Run on a Dask LocalCluster.")
    ] = False,
    force: Annotated[bool, typer.Option("--force", help="Re-run points that exist.")] = False,
    out: OutOpt = None,
    quiet: QuietOpt = False,
    verbose: VerboseOpt = False,
) -> None:
    """Run a case over a list or range of any parameters, in parallel; resumable."""
    _setup_logging(quiet, verbose)

    def action() -> int:
        from tensim import sweep as sweeping

        sweeping.quick_exit()
        base = _load(case, overrides)
        params = list(param or [])
        specs = list(values or [])
        if points is not None:
            if params:
                raise CaseError("sweep: give either --points or --param/--values, not both")
            point_list = sweeping.csv_points(base.name, points)
        else:
            if len(params) != len(specs):
                raise CaseError(
                    f"sweep: each --param needs one --values (got {len(params)} --param, "
                    f"{len(specs)} --values)"
                )
            point_list = sweeping.grid_points(
                base.name, list(zip(params, specs, strict=True)), zipped
            )
        out_dir = out if out is not None else Path("results") / f"{base.name}_sweep"
        report = sweeping.run_sweep(
            case,
            point_list,
            out_dir,
            list(overrides or []),
            workers,
            scheduler,
            local_cluster,
            force,
            None if quiet else _progress_bar(),
        )
        if not quiet:
            typer.echo(_final_table(report.rows))
            typer.echo(
                f"{len(report.rows)} points: {report.ran} run, {report.skipped} skipped "
                f"(complete), {report.failed} failed; wrote {out_dir / 'summary.csv'}"
            )
        return EXIT_RUN_FAILED if report.failed else 0

    code = guarded(action, verbose)
    if code:
        raise typer.Exit(code)


def _progress_bar() -> Callable[[int, int, int], None] | None:
    if not sys.stderr.isatty():
        return None
    import time

    started = time.monotonic()

    def show(done: int, failed: int, total: int) -> None:
        elapsed = time.monotonic() - started
        left = elapsed / max(done, 1) * (total - done)
        bar = "#" * int(30 * done / total)
        sys.stderr.write(f"\r[{bar:<30}] {done}/{total} done, {failed} failed, {left:5.0f} s left")
        if done == total:
            sys.stderr.write("\n")
        sys.stderr.flush()

    return show


def _number(row: dict[str, Any], key: str, scale: float = 1.0) -> str:
    try:
        return f"{float(row.get(key, 'nan')) / scale:.4f}"
    except (TypeError, ValueError):
        return "-"


def _final_table(rows: list[dict[str, Any]]) -> str:
    width = max([5, *(len(str(row.get("case", ""))) for row in rows)])
    lines = [
        f"{'point':<{width}} {'status':<7} {'tension range [MN]':>19} {'stroke range [m]':>17}"
    ]
    for row in rows:
        lines.append(
            f"{str(row.get('case', '')):<{width}} {str(row.get('status', '')):<7} "
            f"{_number(row, 'tension_range', 1e6):>19} {_number(row, 'stroke_range'):>17}"
        )
    return "\n".join(lines)


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
