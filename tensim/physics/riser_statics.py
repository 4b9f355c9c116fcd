"""Riser static equilibrium, linearisation, natural modes and the explicit time-step limit.

All on :class:`tensim.physics.riser.RiserModel` (SI units). Degrees of freedom are
interleaved, ``q = (x_0, z_0, x_1, z_1, ..., x_N, z_N)``; node 0 (wellhead) is fixed,
node N (tension ring) is held horizontally by the platform and loaded vertically by the
tensioner.

- Statics (:func:`riser_statics`): Newton's method on the free degrees of freedom with the
  tangent stiffness from central differences of ``internal_forces``, coloured so that one
  pair of evaluations perturbs every fifth node (a node's forces depend on its neighbours
  up to two away), with a backtracking line search; converged to a residual below
  ``1e-9`` of the top tension and a last step below ``1e-9`` of the riser length.
- Linearisation (:func:`linearise`): ``K = -dF/dq`` and ``C = -dF/dv`` about a state; the
  weights are constant, the top force is a constant vertical (dead) load.
- Modes (:func:`riser_modes`): ``K phi = w^2 M phi`` on the free degrees of freedom with the
  lumped + normal added mass matrices and an optional tensioner spring on the top node's
  vertical degree of freedom.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tensim.physics.riser import (
    RiserModel,
    element_tension,
    internal_forces,
    lateral_mass_floor,
)
from tensim.physics.riser_hydro import node_mass_matrices

VERTICAL = math.pi / 2.0  # axis angle of a vertical wellhead / platform axis [rad]
_STENCIL = 5  # nodes between simultaneously perturbed nodes (forces reach two neighbours)
_FD_STEP = 1e-5  # [m] or [m/s]: central-difference step (forces are smooth on this scale)


def _forces(model: RiserModel, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Interleaved internal forces [N] for interleaved positions and velocities."""
    fx, fz = internal_forces(
        q[0::2],
        q[1::2],
        v[0::2],
        v[1::2],
        model.rest_length,
        model.axial_stiffness,
        model.axial_damping,
        model.bend_stiffness,
        model.bend_damping,
        VERTICAL,
        VERTICAL,
    )
    out = np.empty(q.size)
    out[0::2], out[1::2] = fx, fz
    return out


def _jacobian(model: RiserModel, q: np.ndarray, v: np.ndarray, wrt_velocity: bool) -> np.ndarray:
    """``-dF/dq`` (or ``-dF/dv``) by coloured central differences, dense (2(N+1))^2."""
    n_nodes = q.size // 2
    jac = np.zeros((q.size, q.size))
    for colour in range(_STENCIL):
        nodes = np.arange(colour, n_nodes, _STENCIL)
        for dof in (0, 1):
            delta = np.zeros(q.size)
            delta[2 * nodes + dof] = _FD_STEP
            if wrt_velocity:
                plus, minus = _forces(model, q, v + delta), _forces(model, q, v - delta)
            else:
                plus, minus = _forces(model, q + delta, v), _forces(model, q - delta, v)
            change = -(plus - minus) / (2.0 * _FD_STEP)
            for node in nodes.tolist():
                lo, hi = 2 * max(node - 2, 0), 2 * min(node + 3, n_nodes)
                jac[lo:hi, 2 * node + dof] = change[lo:hi]
    return jac


def linearise(
    model: RiserModel, x: np.ndarray, z: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stiffness ``K = -dF/dq`` [N/m], damping ``C = -dF/dv`` [N s/m] and mass ``M`` [kg].

    Interleaved (2(N+1))^2 matrices about the state (x, z) at rest; ``M`` holds the node mass
    matrices (lumped + normal added mass) and the lateral coupling of each element.
    """
    q = _interleave(x, z)
    v = np.zeros_like(q)
    stiffness = _jacobian(model, q, v, wrt_velocity=False)
    damping = _jacobian(model, q, v, wrt_velocity=True)
    blocks = node_mass_matrices(x, z, model.node_mass, model.added_mass)
    import scipy.linalg  # imported where used: start-up (docs/validation.md#performance)

    mass = scipy.linalg.block_diag(*blocks)
    for j, b in enumerate(model.mass_coupling):  # lateral coupling (docs/theory.md#lateral-mass)
        a, c = 2 * j, 2 * j + 2
        mass[a, a] -= b
        mass[c, c] -= b
        mass[a, c] += b
        mass[c, a] += b
    return stiffness, damping, mass


def _interleave(x: np.ndarray, z: np.ndarray) -> np.ndarray:
    q = np.empty(2 * x.size)
    q[0::2], q[1::2] = x, z
    return q


def _static_guess(model: RiserModel, top_tension: float, top_x_offset: float) -> np.ndarray:
    """Vertical stretched shape (tension from the weights above) with a linear offset."""
    above = np.cumsum(model.node_weight[::-1])[::-1]  # weight of nodes i..N
    tension = top_tension - above[1:]
    if np.any(tension <= 0.0):
        raise ValueError(
            f"riser statics: top tension {top_tension / 1e6:.4f} MN does not hold the "
            f"submerged weight {model.total_submerged_weight / 1e6:.4f} MN (the riser would "
            "be in compression)"
        )
    stretched = model.rest_length * (1.0 + tension / model.axial_stiffness)
    z = model.node_z[0] + np.concatenate([[0.0], np.cumsum(stretched)])
    x = model.node_x[0] + top_x_offset * model.arc_length / model.arc_length[-1]
    return _interleave(x, z)


def _residual(model: RiserModel, q: np.ndarray, top_tension: float) -> np.ndarray:
    residual = _forces(model, q, np.zeros_like(q))
    residual[1::2] -= model.node_weight
    residual[-1] += top_tension
    return residual


def riser_statics(
    model: RiserModel, top_tension: float, top_x_offset: float = 0.0, max_iterations: int = 50
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Static shape under a vertical top force, the top node offset horizontally.

    top_tension [N]: vertical force on the top node (it carries the ring's weight);
    top_x_offset [m]: the top node's horizontal position relative to the wellhead.
    Returns node x, z [m] (N+1,) and the effective tension of each element [N] (N,).
    Raises ValueError when the top tension cannot hold the riser or Newton fails.
    """
    q = _static_guess(model, top_tension, top_x_offset)
    free = np.ones(q.size, dtype=bool)
    free[[0, 1, q.size - 2]] = False  # wellhead x, z; top x
    scale_length = float(model.arc_length[-1])
    # force tolerance: 1e-9 of the top tension, or the rounding of the stiffest element's
    # spring force at the riser's coordinates where that is larger (short elements of a
    # stiffened riser; for the shipped 1.3 m steel elements it is 4.4e-3 N, below 6e-3 N)
    spring = float(np.max(model.axial_stiffness / model.rest_length))
    tolerance = max(1e-9 * abs(top_tension), 4.0 * np.finfo(float).eps * spring * scale_length)
    residual = _residual(model, q, top_tension)
    for _ in range(max_iterations):
        stiffness = _jacobian(model, q, np.zeros_like(q), wrt_velocity=False)
        step = np.linalg.solve(stiffness[np.ix_(free, free)], residual[free])
        norm = np.max(np.abs(residual[free]))
        factor = 1.0
        while True:
            trial = q.copy()
            trial[free] += factor * step
            trial_residual = _residual(model, trial, top_tension)
            if np.max(np.abs(trial_residual[free])) < norm or factor < 1e-3:
                break
            factor *= 0.5
        q, residual = trial, trial_residual
        if (
            np.max(np.abs(residual[free])) < tolerance
            and factor * np.max(np.abs(step)) < 1e-9 * scale_length
        ):
            x, z = q[0::2].copy(), q[1::2].copy()
            zero = np.zeros_like(x)
            tension = element_tension(
                x, z, zero, zero, model.rest_length, model.axial_stiffness, model.axial_damping
            )
            return x, z, tension
    raise ValueError(
        f"riser statics did not converge in {max_iterations} Newton iterations (residual "
        f"{np.max(np.abs(residual[free])):.3e} N, top tension {top_tension:.6e} N)"
    )


@dataclass(frozen=True)
class RiserModes:
    """Natural modes about a static state, ascending.

    ``omega`` [rad/s] (m,); ``shapes`` (2(N+1), m) interleaved, zero at the fixed degrees
    of freedom, mass-normalised; ``damping_ratio`` [-] ``phi^T C phi / (2 w phi^T M phi)``;
    ``axial_fraction`` [-]: share of the modal kinetic energy in the vertical degrees of
    freedom (near 1: axial mode; near 0: lateral).
    """

    omega: np.ndarray
    shapes: np.ndarray
    damping_ratio: np.ndarray
    axial_fraction: np.ndarray

    def first(self, axial: bool) -> int:
        """Index of the lowest axial (``axial_fraction > 0.5``) or lateral mode."""
        mask = self.axial_fraction > 0.5 if axial else self.axial_fraction <= 0.5
        return int(np.flatnonzero(mask)[0])


def riser_modes(
    model: RiserModel, x: np.ndarray, z: np.ndarray, top_stiffness: float = 0.0
) -> RiserModes:
    """Modes of the riser linearised about (x, z), wellhead fixed, top held horizontally.

    top_stiffness [N/m]: the tensioner's linear stiffness on the top node's vertical
    degree of freedom (``n gas_stiffness(s0)``; 0: constant top tension).
    """
    stiffness, damping, mass = linearise(model, x, z)
    stiffness[-1, -1] += top_stiffness
    free = np.ones(stiffness.shape[0], dtype=bool)
    free[[0, 1, stiffness.shape[0] - 2]] = False
    k_ff = stiffness[np.ix_(free, free)]
    k_ff = 0.5 * (k_ff + k_ff.T)  # conservative forces: symmetric up to the FD error
    m_ff = mass[np.ix_(free, free)]
    import scipy.linalg

    omega2, vectors = scipy.linalg.eigh(k_ff, m_ff)
    shapes = np.zeros((stiffness.shape[0], omega2.size))
    shapes[free] = vectors
    omega = np.sqrt(np.maximum(omega2, 0.0))
    modal_damping = np.einsum("im,ij,jm->m", shapes, damping, shapes)
    modal_mass = np.einsum("im,ij,jm->m", shapes, mass, shapes)
    vertical = np.einsum("im,ij,jm->m", shapes[1::2], mass[1::2, 1::2], shapes[1::2])
    return RiserModes(
        omega=omega,
        shapes=shapes,
        damping_ratio=modal_damping / (2.0 * omega * modal_mass),
        axial_fraction=vertical / modal_mass,
    )


def highest_frequency_bound(model: RiserModel) -> float:
    """Upper bound on the highest natural frequency [rad/s] (Gershgorin, row sums of M^-1 K).

    Axial rows: ``2 (k_{i-1} + k_i) / m_i`` with ``k_j = EA / l0_j`` (exact for a uniform
    chain's highest mode as N grows). Bending rows add, for each rotational spring ``k_b``
    at nodes i-1, i, i+1, ``2 k_b (1/l_a + 1/l_b)^2 / m_i`` (``l_a``, ``l_b`` the lengths
    beside the spring), over the lateral mass's lower bound
    (:func:`tensim.physics.riser.lateral_mass_floor`). The geometric stiffness ``T / l`` is
    left out: it is ``T / EA`` (about 0.15 %) of the axial term and acts on the other
    (lateral) rows.
    """
    axial = model.axial_stiffness / model.rest_length
    rows = np.zeros(model.node_mass.size)
    rows[:-1] += 2.0 * axial
    rows[1:] += 2.0 * axial
    inverse = 1.0 / model.rest_length
    lever = np.zeros(model.node_mass.size)
    lever[:-1] += inverse
    lever[1:] += inverse
    bending = 2.0 * model.bend_stiffness * lever**2
    lateral = bending.copy()
    lateral[:-1] += bending[1:]
    lateral[1:] += bending[:-1]
    rows = rows / model.node_mass + lateral / lateral_mass_floor(model)
    return float(np.sqrt(np.max(rows)))


def stable_time_step(model: RiserModel, implicit_damping: bool = False) -> float:
    """Largest stable fixed step [s] of central difference / symplectic Euler for the riser.

    Undamped: ``dt < 2 / w_max``. With the stiffness-proportional damping
    (``zeta(w) = beta w / 2``) the limit is ``dt < (2 / w) (sqrt(1 + zeta^2) - zeta)`` at
    ``w = w_max`` (damping evaluated explicitly; the bound decreases with w, so the highest
    mode governs); ``implicit_damping``: the dashpots are solved implicitly and only the
    undamped limit remains. ``w_max`` is :func:`highest_frequency_bound`, so the step is on
    the safe side of the model's true limit. With the default 1 % at the first axial mode
    the highest modes are overdamped (zeta about 2 for 9 m elements), which cuts the
    explicit step about fivefold: treat the dashpots implicitly in a fast loop.
    """
    omega = highest_frequency_bound(model)
    if implicit_damping:
        return 2.0 / omega
    zeta = 0.5 * model.rayleigh_beta * omega
    return 2.0 / omega * (math.sqrt(1.0 + zeta * zeta) - zeta)
