"""Parametric and sea-state sweeps (docs/user-guide.md#sweeps): local process pool or Dask.

A sweep is a list of *points*, each a set of ``key.path=value`` overrides of one case.
Every point is validated before any run (the case file read once, each point checked under
it: its caches are the case file's); the same function :func:`run_point` runs in a local
process pool or on Dask workers, returns its result to the client, and the client writes
every file (one HDF5 per point, then ``summary.csv`` rewritten atomically after each batch
of points that finished together). Re-running skips points whose complete outputs exist; a
point that fails at run time is recorded as ``failed`` and the others go on. A forked pool's
workers inherit a warm-up done once in the client (:func:`warm_up`).

Faults (``docs/reliability.md#sweep-faults``): on Dask, a worker that dies in the middle of
a point loses nothing the client has written; the scheduler reschedules the point on
another worker, and a point whose workers keep dying (``KilledWorker``), or any other
error that escapes :func:`run_point`, becomes a ``failed`` row with the reason while the
others complete. A killed client leaves complete files and rows only (atomic writes), and
the same command resumes.

When the rows carry fatigue damage, ``fatigue_totals.csv`` holds the weighted total per
location (weights normalised to sum 1; ``docs/fatigue.md#scatter-diagram``).
"""

from __future__ import annotations

import atexit
import contextlib
import csv
import gc
import itertools
import logging
import math
import multiprocessing
import os
import re
import threading
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from tensim.errors import CaseError, RunError

LOG = logging.getLogger(__name__)

#: Environment that pins numba and BLAS to one thread per worker (docs/validation.md#performance).
SINGLE_THREAD_ENV = {
    "NUMBA_NUM_THREADS": "1",
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
}


@dataclass(frozen=True)
class Point:
    """One sweep point: its name (file stem), swept values and extra summary columns."""

    name: str
    values: dict[str, Any]
    extra: dict[str, Any] = field(default_factory=dict)

    def overrides(self) -> list[str]:
        """``--set`` strings of the swept values (YAML flow, so types survive)."""
        return [f"{key}={_yaml_scalar(value)}" for key, value in self.values.items()]


def _yaml_scalar(value: Any) -> str:
    return yaml.safe_dump(value, default_flow_style=True).strip().removesuffix("...").strip()


def parse_values(spec: str, key: str) -> list[Any]:
    """``start:stop:step`` (inclusive, floats) or a comma list (each item YAML-parsed)."""
    text = spec.strip()
    if not text:
        raise CaseError(f"--param {key}: empty value list")
    if ":" in text and "," not in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise CaseError(f"--values {spec!r} for {key}: expected start:stop:step")
        try:
            start, stop, step = (float(p) for p in parts)
        except ValueError:
            raise CaseError(
                f"--values {spec!r} for {key}: start:stop:step must be numbers"
            ) from None
        if step <= 0 or stop < start or not all(map(math.isfinite, (start, stop, step))):
            raise CaseError(
                f"--values {spec!r} for {key}: need step > 0 and stop >= start "
                f"(got start {start}, stop {stop}, step {step})"
            )
        count = int(math.floor((stop - start) / step + 1e-9)) + 1
        return [_tidy(start + i * step) for i in range(count)]
    items = [item.strip() for item in text.split(",")]
    if any(not item for item in items):
        raise CaseError(f"--values {spec!r} for {key}: empty item in the list")
    try:
        return [yaml.safe_load(item) for item in items]
    except yaml.YAMLError:
        raise CaseError(f"--values {spec!r} for {key}: an item is not valid YAML") from None


def _tidy(value: float) -> float | int:
    rounded = round(value, 10)
    return int(rounded) if rounded.is_integer() else rounded


def _point_name(case_name: str, values: dict[str, Any]) -> str:
    parts = [case_name]
    for key, value in values.items():
        parts.append(f"{key}={value}")
    name = "__".join(parts)
    return re.sub(r"[^A-Za-z0-9_.=\-]+", "-", name)


def grid_points(
    case_name: str, params: Sequence[tuple[str, str]], zipped: bool = False
) -> list[Point]:
    """Points of ``--param KEY --values VALUES`` pairs: their product, or zipped."""
    if not params:
        raise CaseError("sweep: give at least one --param KEY --values VALUES (or --points FILE)")
    keys = [key for key, _ in params]
    if len(set(keys)) != len(keys):
        raise CaseError(f"sweep: a key path is given twice ({', '.join(keys)})")
    lists = [parse_values(spec, key) for key, spec in params]
    if zipped:
        lengths = {len(values) for values in lists}
        if len(lengths) != 1:
            sizes = ", ".join(str(len(values)) for values in lists)
            raise CaseError(f"--zip needs value lists of equal length (got {sizes})")
        combos: Iterator[tuple[Any, ...]] = zip(*lists, strict=True)
    else:
        combos = itertools.product(*lists)
    points = []
    for combo in combos:
        values = dict(zip(keys, combo, strict=True))
        points.append(Point(_point_name(case_name, values), values))
    return points


def csv_points(case_name: str, path: Path) -> list[Point]:
    """Points of a ``--points`` CSV: one column per key path, optional ``weight`` column."""
    if not path.is_file():
        raise CaseError(f"--points {path}: file not found")
    with path.open(newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise CaseError(f"--points {path}: no rows")
    points = []
    for i, row in enumerate(rows, start=2):
        extra: dict[str, Any] = {}
        values: dict[str, Any] = {}
        for key, text in row.items():
            if key is None or text is None or text.strip() == "":
                raise CaseError(f"--points {path}: line {i}: missing value (column {key!r})")
            value = yaml.safe_load(text)
            if key == "weight":
                extra["weight"] = float(value)
            else:
                values[key] = value
        points.append(Point(_point_name(case_name, values), values, extra))
    return points


def _labelled(problems: list[str], source: str, label: str) -> list[str]:
    """``problems`` of a point checked under ``source`` (its case file), each naming the point
    by ``label`` instead (``<case> [key=value, ...]: ...``)."""
    prefix = f"{source}:"
    return [label + line[len(source) :] if line.startswith(prefix) else line for line in problems]


def validate_points(case_path: Path, points: list[Point], overrides: list[str]) -> list[dict]:
    """Validate every point before any run; returns each point's case dictionary.

    The case file (and its ``extends:`` parents) is read once and each point's overrides are
    applied to a copy: the same dictionary as ``case_dict(case_path, [*overrides, *point])``.
    Each point is checked under the case file's name, so its caches are those beside the
    case file (docs/user-guide.md#caches), and its messages name the point.

    Raises one :class:`CaseError` listing every invalid point (exit 1, nothing run).
    """
    from tensim.case.load import apply_overrides, case_dict, validate
    from tensim.solver.checks import check_case

    if not points:
        raise CaseError("sweep: no points")
    names = [p.name for p in points]
    if len(set(names)) != len(names):
        raise CaseError("sweep: two points have the same values (duplicate points)")
    started = time.perf_counter()
    base = case_dict(case_path, overrides)
    source = str(case_path)
    problems: list[str] = []
    dicts = []
    for point in points:
        label = f"{case_path} [{', '.join(point.overrides())}]"
        try:
            data = apply_overrides(base, [*point.overrides(), f"name={point.name}"])
            case = validate(data, source)
            check_case(case, source)
            dicts.append(case.model_dump(mode="json"))
        except CaseError as exc:
            problems.extend(_labelled(exc.problems, source, label))
    if problems:
        raise CaseError(problems)
    LOG.debug("sweep: %d points validated in %.3f s", len(points), time.perf_counter() - started)
    return dicts


def run_point(case_data: dict[str, Any], source: str = "") -> tuple[dict[str, Any], bytes | None]:
    """Run one validated point (in a worker). Returns (summary row, HDF5 file bytes or None).

    ``source`` is the case file the point came from (its caches are beside it; a path that
    does not exist on this worker means the working folder's). The point was checked by the
    client (:func:`validate_points`), so the run does not check it again. The file is built
    here, in the worker, and only written by the client: compression stays off the client's
    core and no shared filesystem is needed.
    """
    from tensim.api import failed_summary, resolved_yaml, run_case
    from tensim.case.load import validate
    from tensim.io.hdf5 import result_bytes

    case = validate(case_data, source or str(case_data.get("name", "point")))
    try:
        result = run_case(case, check=False)
    except RunError as error:
        partial = error.partial
        if partial is None:
            return failed_summary(case, error), None
        partial.metadata["case_yaml"] = resolved_yaml(case)
        partial.metadata["complete"] = False
        return failed_summary(case, error), result_bytes(partial)
    return dict(result.summary), result_bytes(result)


def lost_point(case_data: dict[str, Any], error: BaseException) -> dict[str, Any]:
    """The ``failed`` summary row of a point whose run never returned (worker lost, ...)."""
    from tensim.api import failed_summary
    from tensim.case.load import validate

    case = validate(case_data, str(case_data.get("name", "point")))
    text = str(error).splitlines()[0] if str(error) else "no message"
    return failed_summary(case, RuntimeError(f"{type(error).__name__}: {text}"))


def _outcome(future: Any, payload: dict[str, Any]) -> tuple[dict[str, Any], Any]:
    """``future``'s (row, file bytes), or a ``failed`` row when it raised."""
    try:
        return future.result()
    except Exception as error:  # any error escaping run_point fails this point only
        return lost_point(payload, error), None


def _quiet_distributed() -> None:
    """Keep distributed's own logging at WARNING (INFO with tensim at DEBUG), in this process
    and in the worker processes it spawns (they read ``DASK_LOGGING__DISTRIBUTED``)."""
    verbose = logging.getLogger("tensim").getEffectiveLevel() <= logging.DEBUG
    level = "info" if verbose else "warning"
    os.environ["DASK_LOGGING__DISTRIBUTED"] = level
    logging.getLogger("distributed").setLevel(level.upper())


def start_method() -> str:
    """How the local pool starts its workers: ``fork`` where the platform has it and this
    process runs a single thread (the workers inherit the client's imported modules instead
    of importing them again, most of a worker's start-up; forking a process with other
    threads could copy a held lock), else ``spawn``."""
    single = threading.active_count() == 1
    return "fork" if single and "fork" in multiprocessing.get_all_start_methods() else "spawn"


def _pin_threads() -> None:
    """Worker set-up: one numba/BLAS thread, warnings-only logging."""
    os.environ.update(SINGLE_THREAD_ENV)
    logging.getLogger("tensim").setLevel(logging.WARNING)


class _ShutdownHeartbeat(logging.Filter):
    """Drops a worker's "failed to communicate with scheduler during heartbeat" record: at a
    local cluster's shutdown, a heartbeat in flight while the scheduler closes fails, and
    distributed logs it as an ERROR with a traceback although nothing was lost (a known race
    in distributed's shutdown). Installed only after every result is in."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not str(record.msg).startswith("Failed to communicate with scheduler")


def _mute_shutdown_heartbeat() -> None:
    """Worker-side: install :class:`_ShutdownHeartbeat` on distributed's worker logger."""
    logging.getLogger("distributed.worker").addFilter(_ShutdownHeartbeat())


def warm_up(case_data: dict[str, Any]) -> None:
    """Load what the first run of a process loads besides its own kernels: the modules of a
    run of this kind, numba's CPU target (initialised at the first kernel a process loads,
    about 0.3 s) and, for a coupled run in an irregular sea, ``scipy.optimize`` (the
    extremes fit, about 0.4 s of import; regular waves fit nothing). Called in the client
    before the pool forks its workers, which inherit it: once per sweep instead of once per
    worker (less CPU, and shared memory pages)."""
    from tensim.case.load import validate
    from tensim.case.waves_schema import IRREGULAR_KINDS

    started = time.perf_counter()
    import tensim.api
    import tensim.io.hdf5

    case = validate(case_data, "warm-up")
    if case.kind == "coupled":
        import tensim.solver.coupled
        import tensim.solver.postprocess  # noqa: F401
    if case.kind == "coupled" and case.waves is not None and case.waves.kind in IRREGULAR_KINDS:
        import scipy.optimize  # noqa: F401
    try:
        from numba.core.registry import cpu_target

        cpu_target.target_context.refresh()
    except (ImportError, AttributeError):  # another numba: the first kernel initialises it
        pass
    LOG.debug("sweep: worker warm-up in the client %.3f s", time.perf_counter() - started)


def quick_exit() -> None:
    """Let this process end without its final garbage collections: at exit, the objects
    left (modules, numba's compiler, scipy) are frozen out of the collector, whose last passes
    over them take about 0.3 s after a sweep's warm-up, on the sweep's critical path. Memory
    goes back to the system as at any exit; finalizers not run at exit are not promised by
    Python anyway. For the command line, which ends its process after the sweep."""
    atexit.register(gc.freeze)


@dataclass
class SweepReport:
    """What a sweep did: rows in point order, and counts."""

    rows: list[dict[str, Any]]
    ran: int
    skipped: int
    failed: int


#: A finished point: (its index in the payloads, (summary row, HDF5 bytes or None)).
Outcome = tuple[int, tuple[dict[str, Any], Any]]
#: Runs payloads (case dictionaries of one case file, its path): yields the points that
#: finished together, as one batch (one summary rewrite per batch).
Submit = Callable[[list[dict[str, Any]], str], Iterator[list[Outcome]]]


def _finished(futures: Iterable[Future]) -> Iterator[list[Future]]:
    """Batches of ``futures`` as they finish: every future done by the time one is."""
    pending = set(futures)
    while pending:
        done, pending = wait(pending, return_when=FIRST_COMPLETED)
        yield list(done)


def _process_pool(workers: int) -> Submit:
    def submit(payloads: list[dict[str, Any]], source: str) -> Iterator[list[Outcome]]:
        os.environ.update(SINGLE_THREAD_ENV)  # inherited by the workers
        method = start_method()
        if method == "fork":
            warm_up(payloads[0])
        context = multiprocessing.get_context(method)
        size = min(workers, len(payloads))
        with ProcessPoolExecutor(size, mp_context=context, initializer=_pin_threads) as pool:
            started = time.perf_counter()
            futures = {pool.submit(run_point, p, source): i for i, p in enumerate(payloads)}
            LOG.debug("sweep: %d %s workers in %.3f s", size, method, time.perf_counter() - started)
            for batch in _finished(futures):
                yield [(futures[f], _outcome(f, payloads[futures[f]])) for f in batch]

    return submit


def _dask(scheduler: str | None, workers: int) -> Submit:
    def submit(payloads: list[dict[str, Any]], source: str) -> Iterator[list[Outcome]]:
        _quiet_distributed()
        from dask.distributed import Client, LocalCluster
        from dask.distributed import as_completed as dask_completed

        _quiet_distributed()
        os.environ.update(SINGLE_THREAD_ENV)  # inherited by the workers a LocalCluster starts
        cluster = None
        if scheduler is None:
            cluster = LocalCluster(
                n_workers=min(workers, len(payloads)),
                threads_per_worker=1,
                processes=True,
                host="127.0.0.1",
                dashboard_address=None,
            )
        client = Client(cluster if cluster is not None else scheduler)
        try:
            client.run(_pin_threads)
            futures = [client.submit(run_point, p, source, pure=False) for p in payloads]
            index = {f.key: i for i, f in enumerate(futures)}
            for batch in dask_completed(futures).batches():
                yield [(index[f.key], _outcome(f, payloads[index[f.key]])) for f in batch]
        finally:
            if cluster is not None:  # our own workers: their shutdown race is not news
                with contextlib.suppress(Exception):
                    client.run(_mute_shutdown_heartbeat)
            client.close()
            if cluster is not None:
                cluster.close()

    return submit


def executor(workers: int, scheduler: str | None, local_cluster: bool) -> Submit:
    """The point runner: process pool (default), a Dask scheduler, or a Dask LocalCluster."""
    if scheduler is not None or local_cluster:
        return _dask(scheduler, workers)
    return _process_pool(workers)


def _existing_rows(summary: Path) -> dict[str, dict[str, Any]]:
    if not summary.is_file():
        return {}
    from tensim.io.summary import read_summary

    return {row["case"]: dict(row) for row in read_summary(summary)}


def write_fatigue_totals(rows: list[dict[str, Any]], out_dir: Path) -> Path | None:
    """``out_dir/fatigue_totals.csv``: weighted damage per hour and life per fatigue location
    (:func:`tensim.post.fatigue.weighted_totals`); None when no row has fatigue columns."""
    if not any(key.startswith("fatigue_damage_per_hour_") for row in rows for key in row):
        return None
    from tensim.io.summary import write_rows
    from tensim.post.fatigue import weighted_totals

    return write_rows(weighted_totals(rows), out_dir / "fatigue_totals.csv")


def _resume(
    points: list[Point], out_dir: Path, force: bool
) -> tuple[list[dict[str, Any] | None], list[int]]:
    """Rows of the points whose complete outputs exist (``ok`` row, complete file), and the
    indices of the others (all of them with ``force``)."""
    from tensim.io.hdf5 import is_complete

    previous = {} if force else _existing_rows(out_dir / "summary.csv")
    rows: list[dict[str, Any] | None] = [None] * len(points)
    todo = []
    for i, point in enumerate(points):
        old = previous.get(point.name)
        if (
            old is not None
            and old.get("status") == "ok"
            and is_complete(out_dir / f"{point.name}.h5")
        ):
            rows[i] = old
        else:
            todo.append(i)
    return rows, todo


def run_sweep(
    case_path: Path,
    points: list[Point],
    out_dir: Path,
    overrides: list[str] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    local_cluster: bool = False,
    force: bool = False,
    progress: Callable[[int, int, int], None] | None = None,
) -> SweepReport:
    """Validate all points, run those without complete outputs, write files as they finish:
    each point's HDF5 file, then ``summary.csv`` once per batch of points that finished
    together (so a row is only ever written after its complete file)."""
    from tensim.io.hdf5 import write_bytes
    from tensim.io.summary import write_summary

    payloads = validate_points(case_path, points, overrides or [])
    out_dir.mkdir(parents=True, exist_ok=True)
    rows, todo = _resume(points, out_dir, force)
    skipped = len(points) - len(todo)
    failed = 0
    done = 0

    def flush() -> None:
        finished = [r for r in rows if r is not None]
        write_summary(finished, out_dir / "summary.csv")
        write_fatigue_totals(finished, out_dir)

    if todo:
        submit = executor(workers or os.cpu_count() or 1, scheduler, local_cluster)
        source = str(Path(case_path).resolve())
        for batch in submit([payloads[i] for i in todo], source):
            for j, (row, data) in sorted(batch, key=lambda item: item[0]):
                point = points[todo[j]]
                if data is not None:
                    write_bytes(data, out_dir / f"{point.name}.h5")
                rows[todo[j]] = {**row, **point.values, **point.extra}
                if row.get("status") == "failed":
                    failed += 1
                    LOG.warning("point %s failed: %s", point.name, row.get("error"))
            flush()
            done += len(batch)
            if progress is not None:
                progress(done + skipped, failed, len(points))
    else:
        flush()
    return SweepReport([r for r in rows if r is not None], len(todo), skipped, failed)
