"""tensim: coupled platform / riser-tensioner / riser / mooring simulation in waves."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

from tensim._version import __version__

# LLVM optimisation level of the compiled kernels, read by numba at its import: level 1
# compiles a first run about 20 % faster than numba's default 3 and the kernels run as fast,
# with bit-identical results (docs/validation.md#performance); a NUMBA_OPT already set wins.
os.environ.setdefault("NUMBA_OPT", "1")
# Nor is LLVM's loop vectoriser worth its compile time here: without it a first run compiles
# 9-13 % faster, the loop runs as fast (within 2 %) and the results are bit-identical (the
# kernels' loops are short, and carry dependencies or reductions it may not reorder).
os.environ.setdefault("NUMBA_LOOP_VECTORIZE", "0")

if TYPE_CHECKING:
    from tensim.case.schema import Case
    from tensim.result import Result


def load_case(path: Any, overrides: Any = None) -> Case:
    """Load and validate a case file (see :func:`tensim.case.load.load_case`)."""
    from tensim.case.load import load_case as _load

    return _load(path, overrides)


def run(case: Case) -> Result:
    """Run a validated case and return its :class:`~tensim.result.Result`."""
    from tensim.api import run_case

    return run_case(case)


def open_result(path: Any) -> Result:
    """Read a result HDF5 file written by tensim."""
    from tensim.io.hdf5 import read_result

    return read_result(path)


__all__ = ["__version__", "load_case", "open_result", "run"]
