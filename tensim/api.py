"""Python API behind the CLI: run a case, write its outputs (docs/user-guide.md#outputs)."""

from __future__ import annotations

import logging
import math
import time as wallclock
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from tensim._version import __version__
from tensim.case.schema import Case
from tensim.errors import CaseError, RunError
from tensim.result import Result

LOG = logging.getLogger(__name__)


def resolved_yaml(case: Case) -> str:
    """The validated case (SI values) as YAML, stored with every result."""
    return yaml.safe_dump(case.model_dump(mode="json"), sort_keys=False)


def _solver_for(case: Case) -> Any:
    kind = case.kind
    if kind == "prescribed_stroke":
        from tensim.solver.prescribed import run_prescribed_stroke

        return run_prescribed_stroke
    if kind == "coupled" and case.disconnect is not None:  # docs/theory.md#emergency-disconnect
        import functools

        from tensim.io.state_cache import locked_arrays
        from tensim.solver.disconnect import run_disconnect

        return functools.partial(run_disconnect, store=locked_arrays)
    if kind == "coupled":
        from tensim.solver.coupled import run_coupled

        return run_coupled
    if kind == "platform":
        from tensim.solver.platform import run_platform

        return run_platform
    raise CaseError(
        f"{case.name}: nothing to run: give 'tensioner' + 'stroke' (prescribed stroke), "
        "'platform' (+ 'waves') for a free-floating platform, or 'platform' + 'tensioner' + "
        "'riser' for a coupled run"
    )


def run_case(case: Case, progress: Any = None, sink: Any = None, check: bool = True) -> Result:
    """Run a validated case. Raises :class:`RunError` (with ``partial``) when it fails.

    ``progress(simulated, duration, wall)`` [s] is called during a coupled run (between
    chunks); ``sink(time, channels)`` receives a coupled run's samples chunk by chunk
    (the Result then holds its summary and metadata only). ``check=False`` skips the
    consistency checks (:func:`tensim.solver.checks.check_case`) of a case already checked,
    e.g. a sweep point checked by the client before any run."""
    from tensim.model.waves import wave_metadata

    if check:
        from tensim.solver.checks import check_case

        check_case(case, case.source)
    solver = _solver_for(case)
    started = wallclock.perf_counter()
    if case.kind == "coupled":
        streaming = {"sink": sink} if sink is not None else {}
        result: Result = solver(case, progress=progress, **streaming)
    else:
        result = solver(case)
    result.metadata.setdefault("wall_time", wallclock.perf_counter() - started)
    if result.series:  # fatigue and extremes from the per-step series (docs/fatigue.md)
        from tensim.solver.postprocess import postprocess

        postprocess(result, case)
    result.metadata["case_yaml"] = resolved_yaml(case)
    result.metadata["tensim_version"] = __version__
    result.metadata.setdefault("seed", case.waves.seed if case.waves is not None else -1)
    result.metadata.setdefault("waves", wave_metadata(case.waves))
    result.metadata.setdefault("complete", True)
    _riser_elevations(case, result)
    return result


def _riser_elevations(case: Case, result: Result) -> None:
    """``static/riser_node_elevation`` [m] (unstretched arc length above the wellhead) beside
    the solver's ``riser_node_z``: the ``node`` coordinate of the riser channels."""
    if case.riser is None or "riser_node_z" not in result.static:
        return
    from tensim.physics.riser import element_lengths

    riser = case.riser
    lengths = element_lengths(riser.length, riser.n_elements, riser.grading)
    result.static.setdefault("riser_node_elevation", np.concatenate([[0.0], np.cumsum(lengths)]))


def default_out_dir(case: Case) -> Path:
    """``results/<case name>/`` (docs/user-guide.md#command-line)."""
    return Path("results") / case.name


def failed_summary(case: Case, error: BaseException) -> dict[str, Any]:
    """A summary row for a run that failed: status ``failed`` and the one-line error."""
    from tensim.post.stats import summary_defaults

    row = summary_defaults()
    model = case.tensioner.model if case.tensioner is not None else ""
    row.update(case=case.name, model=model, status="failed", error=str(error).splitlines()[0])
    row["simulated_time"] = getattr(error, "time", None) or math.nan
    return row


#: Coupled runs with more output samples than this stream their channels to the file
#: chunk by chunk instead of holding them (a 3-hour run at 0.1 s has 108,001).
STREAM_SAMPLES = 20_000


def _stream_writer(case: Case, path: Path) -> Any:
    """A :class:`tensim.io.hdf5_stream.StreamWriter` for a long coupled run, else None."""
    samples = case.solver.duration / case.output.dt + 1
    if case.kind != "coupled" or case.disconnect is not None or samples <= STREAM_SAMPLES:
        return None  # a disconnect run keeps its samples in memory (its release is short)
    from tensim.io.hdf5_stream import StreamWriter

    return StreamWriter(path, case.name)


def run_and_write(
    case: Case, out_dir: Path | None = None, progress: Any = None
) -> tuple[Result | None, list[Path]]:
    """Run ``case`` and write ``<out>/<name>.h5`` and ``<out>/summary.csv``.

    On a run failure the partial result (if any) is written marked incomplete, the summary
    row says ``failed``, and the :class:`RunError` is raised again after writing.
    """
    from tensim.io.hdf5 import write_result
    from tensim.io.summary import write_summary

    out = out_dir if out_dir is not None else default_out_dir(case)
    h5_path = out / f"{case.name}.h5"
    csv_path = out / "summary.csv"
    stream = _stream_writer(case, h5_path)
    try:
        result = run_case(case, progress, sink=stream)
    except RunError as error:
        partial = error.partial
        if partial is not None:
            partial.metadata["case_yaml"] = resolved_yaml(case)
            partial.metadata["complete"] = False
            if stream is not None:
                stream.close(partial)
            else:
                write_result(partial, h5_path)
        elif stream is not None:
            stream.discard()
        write_summary([failed_summary(case, error)], csv_path)
        raise
    except BaseException:
        if stream is not None:
            stream.discard()
        raise
    if stream is not None:
        stream.close(result)
    else:
        write_result(result, h5_path)
    write_summary([result.summary], csv_path)
    return result, [h5_path, csv_path]
