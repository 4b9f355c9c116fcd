"""In-process cache of coupled runs shared by the coupled test modules (no files on disk).

Each distinct (case, overrides) pair is run once per pytest process, so the validation,
stick-slip and convergence modules reuse the same regular-waves-1 run.
"""

from __future__ import annotations

from pathlib import Path

import tensim
from tensim.io.paper_reference import (
    paper_reference,
    paper_relative_displacement,
    paper_tension,
)
from tensim.result import Result

CASES = Path(__file__).resolve().parents[1] / "cases"

# Shortened steady regular-wave runs of the verification tests: 300 s, statistics over
# 200-300 s (the regular cases are steady after ~150 s: transient_drift ~ 4e-5, checked).
SHORT = ("solver.duration=300", "output.transient=200")

# Paper values: tensim/data/paper_reference.yaml (Wang & Liu 2018, read from the 800-1000 s
# plots), the one copy shared with `tensim report`.
PAPER_TENSION = paper_tension()
PAPER_RELATIVE_DISPLACEMENT = paper_relative_displacement()
SEEDS = tuple(paper_reference()["coupled"]["seeds"])

_CACHE: dict[tuple[str, tuple[str, ...]], Result] = {}


def coupled_run(case: str, *overrides: str) -> Result:
    """Run ``cases/<case>.yaml`` with ``overrides`` once per process; return the Result."""
    key = (case, tuple(overrides))
    if key not in _CACHE:
        loaded = tensim.load_case(CASES / f"{case}.yaml", overrides=list(overrides))
        _CACHE[key] = tensim.run(loaded)
    return _CACHE[key]


def paper_run(case: str, model: str, seed: int | None = None) -> Result:
    """The full 1000 s paper run (statistics 800-1000 s) of ``case`` with ``model``."""
    overrides = [f"tensioner.model={model}"]
    if seed is not None:
        overrides.append(f"waves.seed={seed}")
    return coupled_run(case, *overrides)


def relative_error(value: float, reference: float) -> float:
    """(value - reference) / |reference|."""
    return (value - reference) / abs(reference)
