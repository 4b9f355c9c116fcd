"""Sweep start-up (docs/user-guide.md#sweeps): the points read the case file once and give
the loader's own case dictionaries, are checked under the case file (caches beside it,
messages naming the point), the workers' warm-up keeps the client forkable, finished points
come in batches (one summary rewrite per batch), and a worker runs a point without checking
it a second time."""

from __future__ import annotations

import subprocess
import sys
from concurrent.futures import Future
from pathlib import Path

import pytest

import tensim.case.load as loader
from tensim import sweep
from tensim.errors import CaseError
from tensim.io.summary import read_summary

SHORT = ["solver.duration=20", "output.transient=5"]


def test_points_read_the_case_once_and_match_the_loader(cases_dir, monkeypatch):
    case = cases_dir / "tensioner_cyclic.yaml"
    points = sweep.grid_points(
        "tensioner_cyclic", [("stroke.period", "6,8"), ("stroke.amplitude", "1,2")]
    )
    reads: list[Path] = []
    read_yaml = loader.read_yaml

    def counted(path: Path) -> dict:
        reads.append(path)
        return read_yaml(path)

    monkeypatch.setattr(loader, "read_yaml", counted)
    payloads = sweep.validate_points(case, points, SHORT)
    files = len(reads)
    monkeypatch.setattr(loader, "read_yaml", read_yaml)
    assert files == len(set(reads))  # each file of the extends chain once, not once per point
    for point, payload in zip(points, payloads, strict=True):
        expected = loader.load_case(case, [*SHORT, *point.overrides(), f"name={point.name}"])
        assert payload == expected.model_dump(mode="json")


def test_invalid_points_are_named_in_the_messages(cases_dir):
    case = cases_dir / "tensioner_cyclic.yaml"
    points = sweep.grid_points("tensioner_cyclic", [("stroke.period", "10,-1,-2")])
    with pytest.raises(CaseError) as caught:
        sweep.validate_points(case, points, SHORT)
    problems = caught.value.problems
    assert len(problems) == 2
    assert problems[0].startswith(f"{case} [stroke.period=-1]: stroke.period")
    assert problems[1].startswith(f"{case} [stroke.period=-2]: stroke.period")


def test_point_caches_are_beside_the_case_file(tmp_path, cases_dir, monkeypatch):
    """As for ``tensim run`` (docs/user-guide.md#caches), not in the working folder."""
    monkeypatch.delenv("TENSIM_CACHE", raising=False)
    monkeypatch.delenv("TENSIM_NO_CACHE", raising=False)
    folder, elsewhere = tmp_path / "case", tmp_path / "cwd"
    folder.mkdir()
    elsewhere.mkdir()
    (folder / "c.yaml").write_text(f"extends: {(cases_dir / 'regular1.yaml').resolve()}\n")
    monkeypatch.chdir(elsewhere)
    points = sweep.grid_points("c", [("waves.period", "8,9")])
    sweep.validate_points(Path("../case/c.yaml"), points, SHORT)
    assert list((folder / ".tensim-cache").glob("riser-statics-*.npz"))  # the riser's shape
    assert not (elsewhere / ".tensim-cache").exists()


def test_a_worker_runs_the_point_under_its_case_file_without_a_second_check(cases_dir, monkeypatch):
    import tensim.api

    case = cases_dir / "tensioner_cyclic.yaml"
    (payload,) = sweep.validate_points(
        case, sweep.grid_points("t", [("stroke.period", "8")]), SHORT
    )
    seen = {}
    run_case = tensim.api.run_case

    def spy(point, progress=None, sink=None, check=True):
        seen.update(source=point.source, check=check)
        return run_case(point, progress, sink, check)

    monkeypatch.setattr(tensim.api, "run_case", spy)
    row, data = sweep.run_point(payload, str(case.resolve()))
    assert seen == {"source": str(case.resolve()), "check": False}
    assert row["status"] == "ok" and row["case"] == "t__stroke.period=8"
    assert data is not None and data[:8] == b"\x89HDF\r\n\x1a\n"  # an HDF5 file


@pytest.mark.parametrize(
    ("case_file", "param", "fits"),
    [("regular1.yaml", "waves.period", False), ("irregular.yaml", "waves.seed", True)],
)
def test_warm_up_leaves_the_client_forkable(cases_dir, case_file, param, fits):
    """Warmed in the client, the workers are still forked (they inherit the warm-up); the
    extremes fit's scipy.optimize is imported for an irregular sea only."""
    script = (
        "import threading\n"
        "from pathlib import Path\n"
        "from tensim import sweep\n"
        f"case = Path({str(cases_dir / case_file)!r})\n"
        f"points = sweep.grid_points('r', [({param!r}, '9')])\n"
        f"(payload,) = sweep.validate_points(case, points, {SHORT!r})\n"
        "sweep.warm_up(payload)\n"
        "import sys\n"
        "print(sweep.start_method(), threading.active_count(), 'scipy.optimize' in sys.modules)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True, timeout=300
    )
    method = "fork" if sys.platform.startswith("linux") else sweep.start_method()
    assert done.stdout.split() == [method, "1", str(fits)]


def test_points_finished_together_come_as_one_batch():
    futures = [Future() for _ in range(3)]
    futures[0].set_result(0)
    futures[2].set_result(2)
    batches = sweep._finished(futures)
    assert sorted(f.result() for f in next(batches)) == [0, 2]
    futures[1].set_result(1)
    assert [f.result() for f in next(batches)] == [1]
    assert next(batches, None) is None


def test_summary_is_rewritten_once_per_batch(tmp_path, cases_dir, monkeypatch):
    import tensim.io.summary

    case = cases_dir / "tensioner_cyclic.yaml"
    points = sweep.grid_points("t", [("stroke.period", "6,8,10")])

    def fake(workers, scheduler, local_cluster):
        def submit(payloads, source):
            rows = [({"case": p["name"], "status": "ok"}, None) for p in payloads]
            yield [(2, rows[2]), (0, rows[0])]
            yield [(1, rows[1])]

        return submit

    writes = []
    write_summary = tensim.io.summary.write_summary

    def counted(rows, path):
        writes.append([row["case"] for row in rows])
        return write_summary(rows, path)

    monkeypatch.setattr(sweep, "executor", fake)
    monkeypatch.setattr(tensim.io.summary, "write_summary", counted)
    progress = []
    report = sweep.run_sweep(
        case, points, tmp_path, SHORT, progress=lambda *done: progress.append(done)
    )
    names = [p.name for p in points]
    assert writes == [[names[0], names[2]], names]  # rows in point order, one write per batch
    assert progress == [(2, 0, 3), (3, 0, 3)]
    assert [row["case"] for row in read_summary(tmp_path / "summary.csv")] == names
    assert report.ran == 3 and report.failed == 0


def test_quick_exit_freezes_the_collector_at_exit():
    """The command line's sweep process skips its final collections (quick_exit)."""
    script = (
        "import atexit, gc\n"
        "atexit.register(lambda: print(gc.get_freeze_count() > 0))\n"  # runs after the freeze
        "from tensim import sweep\n"
        "sweep.quick_exit()\n"
        "print(gc.get_freeze_count() > 0)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, check=True, timeout=120
    )
    assert done.stdout.split() == ["False", "True"]
