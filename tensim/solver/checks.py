"""Checks of a validated case that need physics (operating point, time step), run before
any time stepping, so ``tensim validate`` and ``tensim run`` refuse the same cases (exit 1).
"""

from __future__ import annotations

import logging

from tensim.case.schema import Case
from tensim.errors import CaseError, RunError

LOG = logging.getLogger(__name__)


def check_case(case: Case, source: str) -> None:
    """Raise :class:`CaseError` for a case that validates but cannot be run."""
    if case.kind == "none":
        raise CaseError(
            f"{source}: nothing to run: give 'tensioner' + 'stroke' (prescribed stroke), "
            "'platform' (+ 'waves'), or 'platform' + 'tensioner' + 'riser' (coupled)"
        )
    from tensim.model.waves import wave_problems

    env = case.environment
    problem = wave_problems(case.waves, env.water_depth, env.gravity)
    if problem:
        raise CaseError(f"{source}: waves: {problem}")
    tensioner = None
    if case.tensioner is not None:
        from tensim.solver.operating_point import tensioner_from_section

        tensioner = tensioner_from_section(case.tensioner, source)
    from tensim.solver.prescribed import output_stride

    if case.kind == "coupled" and tensioner is not None:
        from tensim.solver.coupled_model import coupled_riser, time_step_and_stride

        time_step_and_stride(case, coupled_riser(case, tensioner), tensioner)
    else:
        from tensim.model.time_step import fixed_time_step

        try:
            output_stride(fixed_time_step(case), case.output.dt)
        except RunError as exc:
            raise CaseError(f"{source}: output.dt: {exc}") from None
