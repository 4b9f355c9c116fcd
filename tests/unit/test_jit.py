"""Compiled entries and helpers (docs/theory.md#compiled-kernels).

A helper has no Python entry: a call from Python runs its plain Python function, which is
right for the tests' uncompiled path but would silently make a compiled run slow. So a
compiled run, statics included, must make no call from Python into a helper.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numba
import pytest

import tensim
from tensim.jit import CompiledHelper, compiled_helper
from tensim.physics.riser import _wrap


@pytest.fixture
def python_calls(monkeypatch):
    """Names of the helpers called from Python while the fixture is active."""
    calls: list[str] = []
    plain = CompiledHelper.__call__

    def counting(self, *args, **kwargs):
        calls.append(self.py_func.__qualname__)
        return plain(self, *args, **kwargs)

    monkeypatch.setattr(CompiledHelper, "__call__", counting)
    monkeypatch.setenv("TENSIM_NO_CACHE", "1")  # the statics too, not their cached arrays
    return calls


@pytest.mark.parametrize(
    ("case", "overrides"),
    [
        ("regular1.yaml", []),
        ("regular1.yaml", ["solver.integrator=symplectic_euler"]),
        ("platform_decay.yaml", []),
    ],
)
def test_a_compiled_run_calls_no_helper_from_python(cases_dir, python_calls, case, overrides):
    overrides = [*overrides, "solver.duration=2"]
    if case.startswith("regular"):
        overrides += ["output.transient=0", "solver.ramp=1"]
    tensim.run(tensim.load_case(cases_dir / case, overrides))
    assert python_calls == []


def test_a_helper_runs_compiled_in_compiled_code_and_plain_from_python():
    @compiled_helper(cache=False)
    def integer_square(k):
        return k * k

    @numba.njit(cache=False)
    def caller(k):
        return integer_square(k)

    big = 2**40
    assert integer_square(big) == 2**80  # Python's integers: plain Python ran
    assert caller(big) == (2**80) % 2**64  # int64 arithmetic wraps: machine code ran
    assert _wrap(7.0) == pytest.approx(7.0 - 2 * math.pi)


def test_the_kernels_import_with_numba_disabled():
    """Under ``NUMBA_DISABLE_JIT=1`` (debugging) numba returns plain functions, and the
    kernels must still import and run as Python."""
    code = "from tensim.physics.riser import _wrap; print(type(_wrap).__name__, _wrap(7.0))"
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    done = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=False
    )
    assert done.returncode == 0, done.stderr
    name, value = done.stdout.split()
    assert name == "function"
    assert float(value) == pytest.approx(7.0 - 2 * math.pi)
