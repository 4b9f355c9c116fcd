"""Exception hierarchy of tensim.

Every error a user can cause is a :class:`TensimError`; the CLI maps them to exit codes
(docs/user-guide.md#exit-codes): :class:`CaseError` -> 1 (bad input, nothing was run),
:class:`RunError` -> 2 (a run failed at run time).
"""

from __future__ import annotations

from typing import Any


class TensimError(Exception):
    """Base class of all errors tensim raises on purpose."""


class CaseError(TensimError, ValueError):
    """Invalid case input. ``problems`` holds one line per problem (file: field: message)."""

    def __init__(self, problems: str | list[str]) -> None:
        self.problems = [problems] if isinstance(problems, str) else list(problems)
        super().__init__("\n".join(self.problems))


class RunError(TensimError, RuntimeError):
    """A run failed at run time (divergence, gas volume through zero, stroke past the end stop).

    ``time`` is the simulated time of the failure [s], ``state`` a short description of the
    state at that time, ``partial`` the result up to the failure (or None).
    """

    def __init__(
        self, message: str, time: float | None = None, state: str = "", partial: Any = None
    ) -> None:
        self.time = time
        self.state = state
        self.partial = partial  # a Result up to the failure, written marked incomplete
        text = message
        if time is not None:
            text = f"t = {time:.4f} s: {text}"
        if state:
            text = f"{text} ({state})"
        super().__init__(text)
