"""Time-step rules of the integrators (``solver.dt: auto`` and the check of a given dt).

See ``docs/theory.md#time-step-rule``. Each integrator takes its step from the model only,
never from ``output.dt``:

- ``symplectic_euler`` (reference): 90 % of the explicit limits of the riser's highest
  axial mode ``2 / omega_max`` (the axial dashpots are implicit) and of its highest bending
  mode with the bending dashpots explicit;
- ``imex`` (default): the axial part and the bending springs' tangent are implicit and
  unconditionally stable, so the step is the accuracy step ``IMEX_ACCURACY_STEP`` (period
  error of the first axial mode ``(omega H)^2 / 12``: 0.06 % at 25 ms) whatever the mesh,
  unless the explicit end stop on the tension ring is stiffer (90 % of its limit).

An automatic step is rounded down to ``SAMPLE_GRID / k`` (k whole), so that the usual
output intervals (multiples of 0.1 s) fall on steps. Prescribed-stroke and platform-only
runs take fixed defaults.
"""

from __future__ import annotations

import math

import numpy as np

from tensim.case.schema import Case
from tensim.errors import CaseError
from tensim.physics.riser import RiserModel, lateral_mass_floor
from tensim.physics.riser_statics import stable_time_step
from tensim.physics.tensioner import Tensioner

#: Safety factor on every explicit stability limit.
SAFETY = 0.9
#: Accuracy step of the IMEX integrator [s].
IMEX_ACCURACY_STEP = 0.025
#: Longest riser sub-step of an imex step in which a cylinder sticks [s]: such a step is
#: redone in sub-steps (docs/theory.md#stick-onset-sub-steps).
ONSET_SUBSTEP = 1.0e-3
#: Automatic steps divide this interval [s].
SAMPLE_GRID = 0.1
#: Automatic step of prescribed-stroke runs [s] (exact kinematics; sets the sampling).
PRESCRIBED_STEP = 1.0e-3
#: Automatic step of platform-only runs (RK4 on the Cummins equation) [s].
PLATFORM_STEP = 0.05


def onset_substeps(dt: float) -> int:
    """Riser sub-steps of an imex step ``dt`` [s] in which a cylinder sticks: the fewest
    whose length is at most ``ONSET_SUBSTEP``."""
    return max(1, math.ceil(dt / ONSET_SUBSTEP - 1e-9))


def on_grid(limit: float) -> float:
    """Largest ``SAMPLE_GRID / k`` (k = 1, 2, ...) not above ``limit`` [s]."""
    return SAMPLE_GRID / math.ceil(SAMPLE_GRID / limit - 1e-9)


def imex_limits(riser: RiserModel, tensioner: Tensioner) -> dict[str, float]:
    """Explicit limits [s] of the IMEX step: the ring's end stop (``2 / omega``, 90 %)."""
    ring_mass = float(riser.node_mass[-1])
    end_stop = 2.0 / math.sqrt(tensioner.n_active * tensioner.end_stop_stiffness / ring_mass)
    return {"end stop": SAFETY * end_stop}


#: Margin of the imex step's implicit bending operator over the vertical riser's ``K_b``
#: (:mod:`tensim.solver.imex_bending`) [-]: the explicit remainder is stable while every
#: element's inclination alpha from the vertical keeps ``sin(alpha) <= BENDING_MARGIN``.
BENDING_MARGIN = 0.25


def imex_inclination_limit(riser: RiserModel, h: float) -> float:
    """Largest inclination of the riser from the vertical [rad] at which the imex step ``h``
    [s] is stable for this mesh: the explicit remainder of the implicit bending needs the
    mass ``M + (H^2/4) (m - sin(alpha)) K_b`` positive (docs/theory.md#coupled-integrator),
    so ``sin(alpha) < m + 4 / (H^2 omega_b^2)`` with ``omega_b`` the highest bending frequency
    (:func:`element_omega_bound`; the dashpots' smaller part is left out). 90 deg (any
    inclination) for coarse meshes, about ``asin(m)`` = 14.5 deg for 1 m elements at 25 ms."""
    omega, _ = element_omega_bound(
        riser.rest_length, riser.bend_stiffness, riser.bend_damping, lateral_mass_floor(riser)
    )
    if omega <= 0.0:
        return 0.5 * math.pi
    return math.asin(min(1.0, BENDING_MARGIN + 4.0 / (h * h * omega * omega)))


def coupled_time_step(case: Case, riser: RiserModel, tensioner: Tensioner) -> float:
    """The coupled step [s]: the automatic one, or the case's checked against the rule."""
    solver = case.solver
    if solver.integrator == "symplectic_euler":
        limits = {
            "axial": SAFETY * stable_time_step(riser, implicit_damping=True),
            "bending dashpots": SAFETY * explicit_bending_limit(riser),
        }
        rule = (
            f"{SAFETY:.0%} of the explicit limits of the highest axial mode, 2/omega_max "
            f"({limits['axial']:.3g} s; the axial dashpots are implicit), and of the highest "
            f"bending mode with its explicit dashpots ({limits['bending dashpots']:.3g} s); "
            f"{riser.n_elements} elements, shortest {riser.rest_length.min():.2f} m"
        )
    else:
        limits = imex_limits(riser, tensioner)
        rule = (
            f"{SAFETY:.0%} of the explicit limit of the imex step (end stop on the tension "
            f"ring {limits['end stop']:.4g} s; axial and bending implicit)"
        )
    limit = min(limits.values())
    if solver.dt == "auto":
        target = limit if solver.integrator == "symplectic_euler" else IMEX_ACCURACY_STEP
        return on_grid(min(target, limit))
    dt = float(solver.dt)
    if dt > limit:
        raise CaseError(
            f"{case.source}: solver.dt: must be <= {limit:.5g} s for this riser mesh and "
            f"integrator {solver.integrator} ({rule}) (got {dt} s)"
        )
    return dt


def explicit_bending_limit(riser: RiserModel) -> float:
    """Stable step [s] of the highest bending mode with its Rayleigh dashpots explicit (the
    reference scheme): ``(2 / w) (sqrt(1 + zeta^2) - zeta)`` at the bound ``w`` of
    :func:`element_omega_bound` and its damping ratio ``zeta`` (about ``1 / (w zeta)`` when
    overdamped: 0.1 ms for 1.3 m elements, against 0.33 ms for their axial limit)."""
    omega, zeta = element_omega_bound(
        riser.rest_length, riser.bend_stiffness, riser.bend_damping, lateral_mass_floor(riser)
    )
    if omega <= 0.0:
        return math.inf
    return 2.0 / omega * (math.sqrt(1.0 + zeta * zeta) - zeta)


def fixed_time_step(case: Case) -> float:
    """The step [s] of a prescribed-stroke or platform-only run."""
    if case.solver.dt != "auto":
        return float(case.solver.dt)
    return PRESCRIBED_STEP if case.kind == "prescribed_stroke" else PLATFORM_STEP


def element_omega_bound(
    rest_length: np.ndarray,
    bend_stiffness: np.ndarray,
    bend_damping: np.ndarray,
    lateral_mass: np.ndarray,
) -> tuple[float, float]:
    """Upper bound on the highest lateral (bending) frequency [rad/s] and its damping ratio.

    Gershgorin bound of ``M^-1 K_b`` for the rotational springs ``k_i`` on the turning angles
    (``d theta_i / d x`` has entries ``1/l_{i-1}``, ``-(1/l_{i-1} + 1/l_i)``, ``1/l_i`` on
    nodes i-1, i, i+1 for a near-vertical riser) over ``lateral_mass`` [kg] (N+1,), the lower
    bound of each node's lateral mass (:func:`tensim.physics.riser.lateral_mass_floor`).
    The damping ratio is that of the bending dashpots at that frequency.
    """
    n = rest_length.size
    rows = np.zeros(n + 1)
    rows_c = np.zeros(n + 1)
    for i in range(n + 1):
        grad = np.zeros(n + 1)
        if i > 0:
            grad[i - 1] += 1.0 / rest_length[i - 1]
            grad[i] -= 1.0 / rest_length[i - 1]
        if i < n:
            grad[i] -= 1.0 / rest_length[i]
            grad[i + 1] += 1.0 / rest_length[i]
        total = np.abs(grad).sum()
        rows += bend_stiffness[i] * np.abs(grad) * total
        rows_c += bend_damping[i] * np.abs(grad) * total
    lateral = lateral_mass
    interior = slice(1, n)
    omega2 = rows[interior] / lateral[interior]
    i = int(np.argmax(omega2))
    omega = math.sqrt(float(omega2[i]))
    zeta = 0.5 * float(rows_c[interior][i] / lateral[interior][i]) / omega if omega > 0 else 0.0
    return omega, zeta
