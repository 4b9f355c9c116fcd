"""Compiled functions: entries Python calls, helpers only compiled code calls
(docs/theory.md#compiled-kernels).

``numba.njit`` gives every function a CPython entry, a wrapper that unboxes each argument
from Python objects. For the loop's step helpers, which take a subsystem's named tuple of up
to 40 arrays, those entries are most of the code LLVM compiles, though Python never calls
them. :func:`compiled_helper` compiles a function without its entries; a first run of
regular1 then compiles in about half the time, with the same machine code in the loop.

The decorators must stay in the file of the function they decorate: numba's disk cache is
keyed by that file, not by these options.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numba
from numba.core.registry import CPUDispatcher

#: Options of every compiled function: cached on disk, numpy's floating-point error model
#: (a division by zero gives inf or nan, which the loops' checks report).
OPTIONS: dict[str, Any] = {"cache": True, "error_model": "numpy"}
#: A helper's: no CPython entry and no C entry.
HELPER_OPTIONS: dict[str, Any] = {**OPTIONS, "no_cpython_wrapper": True, "no_cfunc_wrapper": True}


class CompiledHelper(CPUDispatcher):
    """A numba dispatcher without a Python entry. Compiled callers call its machine code;
    a call from Python runs the plain Python function (the uncompiled path of the tests),
    never the missing entry."""

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self.py_func(*args, **kwargs)


def compiled_entry(function: Callable[..., Any] | None = None, /, **options: Any) -> Any:
    """``numba.njit`` with :data:`OPTIONS` (``options`` override them), for a function
    Python calls: a loop, or a law that numpy code uses too."""
    decorate = numba.njit(**{**OPTIONS, **options})
    return decorate(function) if function is not None else decorate


def compiled_helper(function: Callable[..., Any] | None = None, /, **options: Any) -> Any:
    """``numba.njit`` with :data:`HELPER_OPTIONS` (``options`` override them), for a
    function only compiled code calls. Use as ``@compiled_helper`` or
    ``@compiled_helper(error_model="python")``."""

    def decorate(python_function: Callable[..., Any]) -> Any:
        dispatcher = numba.njit(**{**HELPER_OPTIONS, **options})(python_function)
        if isinstance(dispatcher, CPUDispatcher):  # not under NUMBA_DISABLE_JIT=1
            dispatcher.__class__ = CompiledHelper  # a subclass adding no slots: same layout
        return dispatcher

    return decorate(function) if function is not None else decorate
