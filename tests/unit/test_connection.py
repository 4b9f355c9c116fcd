"""Unit tests of the implicit (Moreau-type) tensioner connection step
(docs/theory.md#stick-slip-and-the-moreau-step)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tensim.physics.tensioner_friction import slip_friction_raw
from tensim.solver.stick_slip import (
    connection_is_monotone,
    friction_arguments,
    friction_step,
    riser_top_step,
    stick_onset_tension,
)

MASS = 3.0e4  # [kg] riser-top node
DT = 1.0e-3  # [s]


def test_slip_friction_matches_the_tensioner_law(paper_tensioner) -> None:
    """The kernel's slip branch is the tensioner's friction law (Eq. 5) times n."""
    args = friction_arguments(paper_tensioner)
    for v in (-0.7, -0.03, -1e-6, 1e-6, 0.01, 0.05, 0.4):
        force, _ = slip_friction_raw(v, *args)
        expected = paper_tensioner.n_active * sum(
            float(p) for p in paper_tensioner.friction_parts(v)
        )
        assert force == pytest.approx(expected, rel=1e-13)


def test_slip_friction_slope_is_the_derivative(paper_tensioner) -> None:
    args = friction_arguments(paper_tensioner)
    for v in (1e-4, 0.02, 0.3):
        h = 1e-4 * v
        _, slope = slip_friction_raw(v, *args)
        numeric = (slip_friction_raw(v + h, *args)[0] - slip_friction_raw(v - h, *args)[0]) / (
            2 * h
        )
        assert slope == pytest.approx(numeric, rel=1e-6)  # central FD: O(h^2) = 1e-8


def test_stick_inside_the_static_bound(paper_tensioner) -> None:
    """|F*| <= n (Fs + Fs): the stroke rate is held at zero by exactly F* = m v_free / dt."""
    bound = 2 * paper_tensioner.n_active * paper_tensioner.static_friction
    for v_free in (0.0, 1e-4, -2e-4, 0.999 * bound * DT / MASS):
        friction, v, stuck = friction_step(v_free, MASS, DT, *friction_arguments(paper_tensioner))
        assert stuck
        assert v == 0.0
        assert friction == pytest.approx(MASS * v_free / DT, rel=1e-14, abs=1e-9)


@pytest.mark.parametrize("v_free", [0.0082, 0.02, 0.3, -0.0085, -1.5])
def test_slip_solves_the_implicit_equation(paper_tensioner, v_free: float) -> None:
    """Outside the bound: ``m v / dt + n F_fr(v) = m v_free / dt`` with sgn v = sgn v_free."""
    args = friction_arguments(paper_tensioner)
    friction, v, stuck = friction_step(v_free, MASS, DT, *args)
    assert not stuck
    assert np.sign(v) == np.sign(v_free)
    assert abs(v) < abs(v_free)
    assert friction == pytest.approx(slip_friction_raw(v, *args)[0], rel=1e-14)
    residual = MASS * v / DT + friction - MASS * v_free / DT
    assert abs(residual) < 1e-8 * MASS * abs(v_free) / DT


def test_slip_is_odd_in_the_free_rate(paper_tensioner) -> None:
    args = friction_arguments(paper_tensioner)
    up = friction_step(0.05, MASS, DT, *args)
    down = friction_step(-0.05, MASS, DT, *args)
    assert down[0] == -up[0]
    assert down[1] == -up[1]


def test_gas_only_model_never_sticks(paper_tensioner) -> None:
    """Nonlinear model: no friction, the step is the explicit update v = v_free."""
    args = friction_arguments(replace(paper_tensioner, model="nonlinear"))
    for v_free in (0.0, 1e-9, -0.3):
        friction, v, stuck = friction_step(v_free, MASS, DT, *args)
        assert not stuck
        assert friction == 0.0
        assert v == v_free


def test_riser_top_step_momentum_balance(paper_tensioner) -> None:
    """m (u_new - u_old) / dt = other + hydraulic + friction; v = platform - riser velocity."""
    args = friction_arguments(paper_tensioner)
    for u_old, up, other in ((0.1, 0.12, -1e4), (0.0, 0.5, 3e5), (-0.2, 0.3, -6e6)):
        hydraulic = 6.17e6
        friction, v, _, u_new = riser_top_step(MASS, DT, u_old, up, other, hydraulic, *args)
        assert MASS * (u_new - u_old) / DT == pytest.approx(
            other + hydraulic + friction, rel=1e-10, abs=1e-6
        )
        assert v == pytest.approx(up - u_new, abs=1e-15)


def test_stick_onset_tension_is_the_one_sided_limit(paper_tensioner) -> None:
    """n F_hyd + B sgn v: the slip tension's limit as v -> 0 from that side."""
    args = friction_arguments(paper_tensioner)
    bound = 2 * paper_tensioner.n_active * paper_tensioner.static_friction
    hydraulic = 6.2e6
    for sign in (1.0, -1.0):
        near = hydraulic + slip_friction_raw(sign * 1e-12, *args)[0]
        assert stick_onset_tension(hydraulic, sign * 0.01, bound) == pytest.approx(near, rel=1e-12)


def test_monotonicity_condition(paper_tensioner) -> None:
    """m/dt > n ((Fs - Fc)/vl - kv): true at 30 t and 1 ms, false for a tiny mass."""
    assert connection_is_monotone(paper_tensioner, MASS, DT)
    assert not connection_is_monotone(paper_tensioner, 100.0, 1e-3)
    assert connection_is_monotone(replace(paper_tensioner, model="nonlinear"), 1.0, 1.0)
