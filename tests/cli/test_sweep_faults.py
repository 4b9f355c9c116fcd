"""Faults in a distributed sweep (docs/reliability.md#sweep-faults).

- A Dask worker killed (SIGKILL) in the middle of a point: no finished row or file is
  lost, the point is rescheduled on another worker (or recorded ``failed`` with the reason)
  and the sweep completes, every row present, every file complete.
- The client killed (SIGKILL of its whole process group, LocalCluster included) and the
  same command run again: it resumes, re-running only the points without complete outputs,
  and under ``--quiet`` prints nothing (distributed's own INFO logging silenced too).

Points are the prescribed-stroke case at 1000 s (its loop about 1 s, the point with its
set-up and file 1.5-2 s), long enough to be caught mid-run on a fast host: at 200 s a point
took under the 0.7 s the worker test waits before its kill, and no point was caught.
"""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from tensim.io.hdf5 import is_complete, read_result
from tensim.sweep import grid_points, run_sweep

DURATION = 1000.0  # [s] simulated per point
LONG = [f"solver.duration={DURATION:g}", "output.transient=10", "output.dt=0.1"]


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


def _no_torn_files(out: Path, rows: list[dict[str, str]]) -> None:
    """Every row marked ok has its complete file; any other result file is incomplete."""
    ok = {r["case"] for r in rows if r["status"] == "ok"}
    for name in ok:
        assert is_complete(out / f"{name}.h5"), name
    for path in out.glob("*.h5"):
        assert path.stem in ok or not is_complete(path), path


def _kill_a_busy_worker(client, pids: dict[str, int], timeout: float = 90.0) -> tuple[str, str]:
    """SIGKILL the process of a worker that has been running a point for 0.7 s."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        busy = {w: keys for w, keys in client.processing().items() if keys and w in pids}
        for worker, keys in busy.items():
            key = keys[0]
            time.sleep(0.7)
            if key in client.processing().get(worker, ()):
                os.kill(pids[worker], signal.SIGKILL)
                return worker, key
        time.sleep(0.02)
    raise AssertionError("no point was seen running on a worker")


def test_killed_worker_is_rescheduled_and_nothing_is_lost(tmp_path, cases_dir):
    distributed = pytest.importorskip("dask.distributed")
    case = cases_dir / "tensioner_cyclic.yaml"
    points = grid_points("tensioner_cyclic", [("stroke.period", "6,8,10,12")])
    out = tmp_path / "sweep"
    with (
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        pids = client.run(os.getpid)  # while the workers are idle
        box: dict = {}

        def sweep() -> None:
            try:
                box["report"] = run_sweep(case, points, out, LONG, 2, cluster.scheduler_address)
            except BaseException as error:  # surfaced below
                box["error"] = error

        thread = threading.Thread(target=sweep)
        thread.start()
        _, key = _kill_a_busy_worker(client, pids)
        thread.join(timeout=180)
        assert not thread.is_alive() and "error" not in box, box.get("error")
        story = cluster.scheduler.story(key)
    report = box["report"]
    rows = _rows(out / "summary.csv")
    assert [r["stroke.period"] for r in rows] == ["6", "8", "10", "12"]
    assert len(report.rows) == 4 and report.ran == 4
    rescheduled = sum(1 for entry in story if entry[2] == "processing")
    print(f"killed point {key}: sent to a worker {rescheduled} times; rows {report.failed} failed")
    for row in rows:
        assert row["status"] == "ok" or "KilledWorker" in row["error"], row
    assert rescheduled >= 2  # the killed point was rescheduled, not silently dropped
    _no_torn_files(out, rows)
    assert not list(out.glob("*.tmp"))
    # every file holds the whole run, not a part of one
    for row in rows:
        result = read_result(out / f"{row['case']}.h5")
        assert result.time[-1] == pytest.approx(DURATION)
        assert result.time.size == round(DURATION / 0.1) + 1


def test_killed_client_resumes_quietly(tmp_path, cases_dir):
    pytest.importorskip("dask.distributed")
    out = tmp_path / "sweep"
    command = [
        sys.executable,
        "-m",
        "tensim.cli",
        "sweep",
        str(cases_dir / "tensioner_cyclic.yaml"),
        "--param",
        "stroke.period",
        "--values",
        "5:10:1",
        "--local-cluster",
        "--workers",
        "2",
        "--out",
        str(out),
        "--quiet",
    ]
    for item in LONG:
        command += ["--set", item]
    proc = subprocess.Popen(
        command,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if (out / "summary.csv").exists() and len(_rows(out / "summary.csv")) >= 2:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # the client, its scheduler and its workers
    proc.wait(timeout=60)
    finished = _rows(out / "summary.csv")
    assert 2 <= len(finished) < 6, "the sweep finished before it could be killed"
    _no_torn_files(out, finished)
    stamps = {p: p.stat().st_mtime_ns for p in out.glob("*.h5") if is_complete(p)}
    rerun = subprocess.run(
        command, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=300
    )
    assert rerun.returncode == 0, rerun.stderr
    assert rerun.stdout == "" and rerun.stderr == "", rerun.stderr  # --quiet: nothing at all
    rows = _rows(out / "summary.csv")
    assert len(rows) == 6 and all(r["status"] == "ok" for r in rows)
    _no_torn_files(out, rows)
    for path, stamp in stamps.items():  # finished points were not re-run
        assert path.stat().st_mtime_ns == stamp


def test_shutdown_heartbeat_filter_drops_only_that_record():
    """The filter installed in a local cluster's workers at shutdown drops distributed's
    heartbeat-failure record and lets every other record through, errors included."""
    import logging

    from tensim.sweep import _ShutdownHeartbeat

    def record(msg: str, level: int = logging.ERROR) -> logging.LogRecord:
        return logging.LogRecord("distributed.worker", level, __file__, 1, msg, None, None)

    keep = _ShutdownHeartbeat().filter
    assert not keep(record("Failed to communicate with scheduler during heartbeat."))
    assert keep(record("Unexpected exception during heartbeat. Closing worker."))
    assert keep(record("Compute Failed"))
