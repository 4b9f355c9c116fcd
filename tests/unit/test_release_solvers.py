"""The released riser's implicit solves: the free-bottom axial solve (momentum balance) and
the ring's Moreau step with the valve (closed form)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.physics.riser import axial_forces_into
from tensim.solver.imex_axial import implicit_axial_solve
from tensim.solver.imex_bending import lateral_bending_bands
from tensim.solver.stick_slip import RingValve, ring_step


def _chain(n: int = 12) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(3)
    z = np.linspace(-120.0, 0.0, n + 1) * 1.001
    x = rng.normal(0.0, 0.3, n + 1)
    vx, vz = rng.normal(0, 0.2, n + 1), rng.normal(0, 0.5, n + 1)
    rest = np.full(n, 10.0)
    ea = np.full(n, 8.0e9)
    damping = np.full(n, 1.0e5)
    arrays = {"x": x, "z": z, "vx": vx, "vz": vz, "rest": rest, "ea": ea, "c": damping}
    fx, fz = np.zeros(n + 1), np.zeros(n + 1)
    tx, tz, length, tension = (np.zeros(n) for _ in range(4))
    axial_forces_into(x, z, vx, vz, rest, ea, damping, fx, fz, tx, tz, length, tension)
    arrays.update(fx=fx, fz=fz, tx=tx, tz=tz, length=length, tension=tension)
    arrays["mass"] = np.full(n + 1, 2000.0)
    arrays["mass"][0] = 1.5e5
    arrays["added"] = np.full(n + 1, 300.0)
    return arrays


def _solve(a: dict[str, np.ndarray], free: bool, h: float = 0.01) -> tuple:
    n1 = a["x"].size
    rhs_x, rhs_z = h * a["fx"].copy(), h * (a["fz"] - 1e4)
    dvx, dvz, ux, uz = (np.zeros(n1) for _ in range(4))
    work = np.zeros((n1, 15))
    args = (h, a["vx"], a["vz"], a["tx"], a["tz"], a["length"], a["tension"])
    rest = (a["ea"] / a["rest"], a["c"], a["mass"], a["added"], rhs_x, rhs_z, 0.01, 0.02)
    out = (dvx, dvz, ux, uz, work)
    bending = lateral_bending_bands(a["rest"], np.full(n1, 3.0e7))
    coupling = np.minimum(a["mass"][:-1], a["mass"][1:]) / 6.0
    w = implicit_axial_solve(*args, *rest, *out, free, bending, 0.01 * bending, coupling, h)
    return w, dvx, dvz, uz, rhs_z, ux


def test_free_bottom_vertical_momentum_balance() -> None:
    """Sum over nodes of the vertical inertia terms equals the vertical impulse on the right
    side: the element springs and dashpots are internal (a conservation law)."""
    a = _chain()
    h = 0.01
    w, dvx, dvz, uz, rhs_z, ux = _solve(a, True, h)
    tx = np.zeros_like(a["x"])
    tz = np.zeros_like(a["x"])
    tx[:-1] += a["tx"]
    tx[1:] += a["tx"]
    tz[:-1] += a["tz"]
    tz[1:] += a["tz"]
    norm2 = tx * tx + tz * tz
    m, ma = a["mass"], a["added"]
    inertia = m * dvz + ma * (-tx * tz / norm2 * dvx + (1 - tz * tz / norm2) * dvz)
    assert dvz[0] != 0.0
    assert inertia.sum() == pytest.approx(rhs_z.sum(), rel=1e-9)
    unit = m * uz + ma * (-tx * tz / norm2 * ux + (1 - tz * tz / norm2) * uz)  # unit ring load
    assert unit.sum() == pytest.approx(1.0, rel=1e-9)
    assert w == uz[-1]


LAW = (4.0e4, 2.0e4, 0.05, 65818.0, 1.0, True, True, True)


def test_valve_off_is_the_ring_step() -> None:
    v_conn = np.array([0.3, 0.3, 0.3])
    active = np.ones(3, dtype=np.bool_)
    out_a = [np.zeros(3), np.zeros(3), np.zeros(3, dtype=np.bool_)]
    out_b = [np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3, dtype=np.bool_)]
    for v_free in (2.5, 0.31, -1.0):
        u_a = ring_step(
            3e4, 0.005, v_free, v_conn, 0.0, np.zeros(3), active, *LAW, *out_a, np.zeros(9)
        )
        u_b = ring_step(
            3e4,
            0.005,
            v_free,
            v_conn,
            0.0,
            np.zeros(3),
            active,
            *LAW,
            out_b[0],
            out_b[2],
            out_b[3],
            np.zeros(9),
            RingValve(0.0, np.full(3, np.inf), out_b[1]),
        )
        assert u_b == pytest.approx(u_a, rel=1e-12, abs=1e-12)
        np.testing.assert_allclose(out_b[0], out_a[0], rtol=1e-12)


def test_valve_only_closed_form() -> None:
    """No friction: m (u - v_free)/dt = n c v|v| with v = v_conn - u, a quadratic."""
    law = (0.0, 0.0, 0.05, 0.0, 1.0, False, False, False)
    mass, dt, c, n = 3e4, 0.005, 4.0e5, 3
    v_conn = np.zeros(n)
    active = np.ones(n, dtype=np.bool_)
    fric, valve, rate, stuck = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n, dtype=np.bool_)
    v_free = 4.0  # riser rising: stroke rate v = -u < 0
    u = ring_step(
        mass,
        dt,
        v_free,
        v_conn,
        0.0,
        np.zeros(n),
        active,
        *law,
        fric,
        rate,
        stuck,
        np.zeros(3 * n),
        RingValve(c, np.full(n, np.inf), valve),
    )
    # m/dt (u - v_free) = -n c u^2  ->  n c u^2 + m/dt u - m/dt v_free = 0
    a, b = n * c, mass / dt
    expected = (-b + math.sqrt(b * b + 4 * a * b * v_free)) / (2 * a)
    assert u == pytest.approx(expected, rel=1e-10)
    assert valve.sum() == pytest.approx(-n * c * expected**2, rel=1e-10)
    cap = np.full(n, 1.0e4)  # cavitation floor: the valve force is capped
    u = ring_step(
        mass, dt, v_free, v_conn, 0.0, np.zeros(n), active, *law, fric, rate, stuck,
        np.zeros(3 * n), RingValve(c, cap, valve),
    )  # fmt: skip
    assert u == pytest.approx(v_free - dt * n * 1.0e4 / mass, rel=1e-10)
