"""One imex step of a vertical chain pinned at the bottom and held laterally at the top by a
constant vertical pull on its top node, shared by the closed-form tests of the implicit
bending (``test_imex_bending.py``) and of the lateral mass (``test_lateral_mass.py``)."""

from __future__ import annotations

import numpy as np

from tensim.solver.imex_axial import implicit_axial_solve


def advance(h, x, z, vx, vz, element, spring, mass, rhs_x, rhs_z, pull, bands, coupling, work):
    """Solve the step ``h`` [s] and move the chain in place (trapezoidal positions).

    ``element``: the (tangent x, tangent z, length, tension) arrays (N,) of
    :func:`tensim.physics.riser.axial_forces_into` at the start of the step; ``spring``
    EA/l0 (N,) [N/m]; ``mass`` (N+1,) [kg]; ``rhs_x``, ``rhs_z`` (N+1,) ``h`` times the
    explicit forces [N s]; ``pull`` [N] on the top node; ``bands`` (K_b, C_b) bands (N+1, 3);
    ``coupling`` (N,) [kg] the lateral mass coupling; ``work`` (N+1, 15) scratch.
    """
    n1 = x.size
    dvx, dvz, ux, uz = (np.zeros(n1) for _ in range(4))
    rhs_z[-1] += h * pull
    implicit_axial_solve(
        h, vx, vz, *element, spring, np.zeros(n1 - 1), mass, np.zeros(n1), rhs_x, rhs_z,
        0.0, 0.0, dvx, dvz, ux, uz, work, False, *bands, coupling, h,
    )  # fmt: skip
    x += h * (vx + 0.5 * dvx)
    z[1:] += h * (vz[1:] + 0.5 * dvz[1:])
    vx += dvx
    vz += dvz
