"""The Moreau step of a tension ring on several cylinders (tensim.solver.stick_slip.ring_step).

Reference: with every cylinder at the same point it must be the single-contact step
(riser_top_step, verified against the one-degree-of-freedom reference);
with distinct connection velocities its answer must satisfy the inclusion it solves:
the ring's momentum balance, the slip law on every slipping cylinder and the static bound
on every stuck one.
"""

from __future__ import annotations

import numpy as np
import pytest

from tensim.physics.tensioner_friction import slip_friction_raw
from tensim.solver.stick_slip import ring_step, riser_top_step

FS, FC, VL, KV, AV = 40950.66, 20475.33, 0.05, 65818.0, 1.0
BOUND = 2 * FS
MASS, DT = 35000.0, 0.002


def _ring(u0, v_conn, other, hydraulic, active):
    n = v_conn.size
    friction, rate = np.zeros(n), np.zeros(n)
    stuck = np.zeros(n, dtype=np.bool_)
    u = ring_step(
        MASS,
        DT,
        u0,
        v_conn,
        other,
        hydraulic,
        active,
        FS,
        FC,
        VL,
        KV,
        AV,
        True,
        True,
        True,
        friction,
        rate,
        stuck,
        np.zeros(3 * n),
    )
    return u, friction, rate, stuck


def test_coincident_cylinders_reproduce_the_single_contact_step():
    rng = np.random.default_rng(1)
    for _ in range(500):
        u0 = rng.normal(0, 0.3)
        vc = rng.normal(0, 0.3) * rng.choice([1.0, 1e-3, 1e-6])
        other, hyd = rng.normal(-6.0e6, 2e5), 2.05e6 + rng.normal(0, 1e5)
        f1, _, stuck1, u1 = riser_top_step(
            MASS, DT, u0, vc, other, 3 * hyd, 3.0, FS, FC, VL, KV, AV, True, True, True
        )
        u2, friction, _, stuck = _ring(
            u0, np.full(3, vc), other, np.full(3, hyd), np.ones(3, dtype=np.bool_)
        )
        assert u2 == pytest.approx(u1, abs=1e-12)
        assert friction.sum() == pytest.approx(f1, abs=1e-6)
        assert bool(stuck.all()) == stuck1 == bool(stuck.any())


def test_distinct_cylinders_satisfy_the_inclusion():
    rng = np.random.default_rng(2)
    n_stuck = 0
    for _ in range(500):
        u0 = rng.normal(0, 0.2)
        v_conn = u0 + rng.normal(0, 0.02, 3) * rng.choice([1.0, 1e-2])
        other, hyd = rng.normal(-6.0e6, 1e5), 2.05e6 + rng.normal(0, 2e4, 3)
        active = np.ones(3, dtype=np.bool_)
        u, friction, rate, stuck = _ring(u0, v_conn, other, hyd, active)
        v_free = u0 + DT * (other + hyd.sum()) / MASS
        assert MASS * (u - v_free) / DT == pytest.approx(friction.sum(), rel=1e-9, abs=1e-3)
        for k in range(3):
            assert rate[k] == pytest.approx(v_conn[k] - u if not stuck[k] else 0.0, abs=1e-12)
            if stuck[k]:
                n_stuck += 1
                assert abs(v_conn[k] - u) < 1e-12
                assert abs(friction[k]) <= BOUND * (1 + 1e-12)
            else:
                law, _ = slip_friction_raw(rate[k], 1.0, FS, FC, VL, KV, AV, True, True, True)
                assert friction[k] == pytest.approx(law, rel=1e-12)
    assert n_stuck > 50  # the sample covers sticking as well as slipping


def test_failed_cylinders_carry_nothing():
    active = np.array([True, True, False])
    u, friction, rate, stuck = _ring(
        0.1, np.array([0.1, 0.1, 0.1]), -4.2e6, np.array([2.05e6, 2.05e6, 2.05e6]), active
    )
    assert friction[2] == 0.0 and rate[2] == 0.0 and not stuck[2]
    v_free = 0.1 + DT * (-4.2e6 + 4.1e6) / MASS
    assert MASS * (u - v_free) / DT == pytest.approx(friction[:2].sum(), rel=1e-12)
