"""Checks of a validated case that need physics (operating point, time step, consistency
across sections), run before any time stepping, so ``tensim validate`` and ``tensim run``
refuse the same cases (exit 1). Every problem found is reported, one line each; the rules
are in ``docs/reliability.md#consistency-rules``.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import TypeVar

from tensim.case.schema import Case
from tensim.errors import CaseError, RunError

LOG = logging.getLogger(__name__)

T = TypeVar("T")


def _collect(problems: list[str], check: Callable[[], T]) -> T | None:
    """Run ``check``; its :class:`CaseError` lines are appended to ``problems``."""
    try:
        return check()
    except CaseError as exc:
        problems.extend(exc.problems)
        return None


def _output_stride(case: Case, source: str) -> None:
    """The stored samples of a prescribed-stroke or platform-only run fit its step."""
    from tensim.model.time_step import fixed_time_step
    from tensim.solver.prescribed import output_stride

    try:
        output_stride(fixed_time_step(case), case.output.dt)
    except RunError as exc:
        raise CaseError(f"{source}: output.dt: {exc}") from None


def check_case(case: Case, source: str) -> None:
    """Raise :class:`CaseError` (one line per problem) for a case that cannot be run."""
    from tensim.model.waves import wave_problems
    from tensim.solver import consistency

    if case.kind == "none":
        hint = " (a mooring-only case is the input of 'tensim mooring')" if case.mooring else ""
        raise CaseError(
            f"{source}: nothing to run: give 'tensioner' + 'stroke' (prescribed stroke), "
            f"'platform' (+ 'waves'), or 'platform' + 'tensioner' + 'riser' (coupled){hint}"
        )
    problems: list[str] = []
    env = case.environment
    wave_problem = wave_problems(case.waves, env.water_depth, env.gravity)
    if wave_problem:
        problems.append(f"{source}: waves: {wave_problem}")
    tensioner = None
    if case.tensioner is not None:
        from tensim.solver.operating_point import tensioner_from_section

        section = case.tensioner
        tensioner = _collect(problems, lambda: tensioner_from_section(section, source))
    if case.kind != "coupled":
        _collect(problems, lambda: _output_stride(case, source))
    if case.kind in ("coupled", "platform"):
        db, found = consistency.load_case_database(case)
        problems += found
        problems += consistency.database_problems(case, db)
        problems += consistency.metacentric_problems(case, db)
        problems += consistency.mooring_seabed_problems(case)
    if case.kind == "coupled" and tensioner is not None:
        from tensim.solver.coupled_model import coupled_riser, time_step_and_stride

        riser = coupled_riser(case, tensioner)
        span = consistency.riser_span_problems(case, tensioner, riser)
        problems += span
        if not span:  # the stable step of a riser that does not fit says nothing useful
            coupled = tensioner
            _collect(problems, lambda: time_step_and_stride(case, riser, coupled))
            problems += consistency.friction_step_problems(case, tensioner, riser)
    if problems:
        raise CaseError(problems)
