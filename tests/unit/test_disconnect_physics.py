"""Laws of the emergency disconnect (valve, mud column, LMRP) against closed forms and an
independent integrator (scipy solve_ivp); numbers of docs/theory.md#emergency-disconnect."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from tensim.physics import lmrp, mud_column, recoil_valve
from tensim.physics.tensioner import cylinder_areas

G = 9.80665
AP, AR = cylinder_areas(0.560, 0.230)


def test_valve_area_schedule() -> None:
    area = recoil_valve.valve_area_raw
    assert area(1.0, 2.0, 0.2, 1.0, 0.05, 0.005) == 0.05
    assert area(2.2, 2.0, 0.2, 1.0, 0.05, 0.005) == 0.05
    assert area(2.7, 2.0, 0.2, 1.0, 0.05, 0.005) == pytest.approx(0.0275)
    assert area(3.3, 2.0, 0.2, 1.0, 0.05, 0.005) == 0.005
    assert area(9.0, math.inf, 0.2, 1.0, 0.05, 0.005) == 0.05  # not triggered
    assert area(2.0001, 2.0, 0.0, 0.0, 0.05, 0.005) == 0.005  # instantaneous


def test_valve_force_is_the_rod_side_pressure_loss() -> None:
    """c v|v| equals -A_r dp(Q = -A_r v): the pull lost on recoil, gained on the way back."""
    rho, cd, area = 850.0, 0.6, 0.005
    c = recoil_valve.valve_coefficient_raw(AR, rho, cd, area, 0.0, 1.0)
    for v in (-2.0, -0.3, 0.4, 1.5):
        dp = recoil_valve.valve_pressure_drop_raw(-AR * v, rho, cd, area)
        force, slope = recoil_valve.valve_force_raw(v, c, math.inf)
        assert force == pytest.approx(-AR * dp, rel=1e-12)
        assert slope == pytest.approx(2 * c * abs(v), rel=1e-12)
    # the slope quoted for A_v = 0.005 m2, C_d = 0.6, 2 m/s: about 1.6e6 N s/m per cylinder
    assert 2 * c * 2.0 == pytest.approx(1.6e6, rel=0.05)
    # line loss adds K rho Q|Q| / (2 A_l^2)
    c_line = recoil_valve.valve_coefficient_raw(AR, rho, cd, area, 2.0, 0.02)
    q = AR * 1.0
    extra = recoil_valve.line_pressure_drop_raw(q, rho, 2.0, 0.02) * AR
    assert (c_line - c) * 1.0 == pytest.approx(extra, rel=1e-12)


def test_valve_cavitation_floor() -> None:
    c = recoil_valve.valve_coefficient_raw(AR, 850.0, 0.6, 0.001, 0.0, 1.0)
    p_gas, floor = 9.0e6, 2.0e3
    cap = AR * (p_gas - floor)
    force, slope = recoil_valve.valve_force_raw(-5.0, c, cap)
    assert force == -cap and slope == 0.0
    dp = recoil_valve.valve_pressure_drop_raw(AR * 5.0, 850.0, 0.6, 0.001)
    assert recoil_valve.rod_side_pressure_raw(p_gas, dp, floor) == floor
    assert recoil_valve.valve_force_raw(5.0, c, cap)[0] == pytest.approx(25.0 * c)


def test_v3_terminal_speed_through_a_fixed_orifice() -> None:
    """A rigid riser (mass M, weight per cylinder W_cyl) pulled up by a constant gas pressure
    through the orifice reaches v_t = (C_d A_v / A_r) sqrt(2 dp / rho_o) (within 1 %)."""
    rho, cd, area = 850.0, 0.6, 0.004
    p_gas, p_b, w_cyl, f_fr = 10.0e6, 0.1e6, 1.6e6, 2.0e4
    mass = 4.0e5
    c = recoil_valve.valve_coefficient_raw(AR, rho, cd, area, 0.0, 1.0)

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        u = y[0]  # rise speed; stroke rate v = -u
        valve, _ = recoil_valve.valve_force_raw(-u, c, math.inf)
        force = p_gas * AR - p_b * AP - w_cyl - f_fr + valve
        return [force / mass]

    sol = solve_ivp(rhs, (0.0, 20.0), [0.0], rtol=1e-10, atol=1e-12)
    dp = p_gas - (w_cyl + p_b * AP + f_fr) / AR
    expected = recoil_valve.terminal_rise_speed(cd, area, AR, dp, rho)
    assert sol.y[0, -1] == pytest.approx(expected, rel=0.01)


def test_v4_closed_form_numbers() -> None:
    length, rho_m, rho_w = 1500.0, 1500.0, 1025.0
    assert G * (1 - rho_w / rho_m) == pytest.approx(3.11, rel=0.01)
    h_eq = rho_w * length / rho_m
    assert h_eq == pytest.approx(1025.0)
    assert mud_column.drain_speed(h_eq, length, length, rho_m, rho_w, G) == pytest.approx(
        40.75, rel=0.01
    )
    stop = mud_column.first_stop(length, length, rho_m, rho_w)
    assert stop == pytest.approx(663.0, rel=0.01)
    assert (length - stop) * math.pi / 4 * 0.508**2 == pytest.approx(169.6, rel=0.01)


def test_v4_column_laws_integrated() -> None:
    """The column laws integrated by solve_ivp (fixed pipe, frictionless) give the closed form:
    fastest outflow and first stop within 1 %."""
    length, rho_m, rho_w, d = 1500.0, 1500.0, 1025.0, 0.508
    area = math.pi / 4 * d * d

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        h, w = y
        drive = mud_column.column_drive_raw(area, G, rho_w, length, rho_m, h, 0.0)
        return [w, drive / (area * rho_m * h)]

    def stop(_t: float, y: np.ndarray) -> float:
        return y[1]

    stop.terminal = True  # type: ignore[attr-defined]
    stop.direction = 1  # type: ignore[attr-defined]
    sol = solve_ivp(rhs, (0.0, 200.0), [length, -1e-9], events=stop, rtol=1e-10, atol=1e-9)
    h_stop = sol.y_events[0][0][0]
    assert h_stop == pytest.approx(mud_column.first_stop(length, length, rho_m, rho_w), rel=0.01)
    assert -sol.y[1].min() == pytest.approx(40.75, rel=0.01)
    h0 = rhs(0.0, np.array([length, 0.0]))[1]
    assert -h0 == pytest.approx(3.11, rel=0.01)


def test_churchill_factor() -> None:
    """Laminar 64/Re exactly; turbulent within 2 % of Colebrook's smooth-pipe root."""
    assert mud_column.darcy_factor_raw(800.0, -1.0) == pytest.approx(64 / 800, rel=1e-3)
    for re in (1e5, 1e6):
        colebrook = brentq(
            lambda f, re=re: 1 / math.sqrt(f) + 2 * math.log10(2.51 / (re * math.sqrt(f))),
            1e-4,
            0.2,
        )
        assert mud_column.darcy_factor_raw(re, -1.0) == pytest.approx(colebrook, rel=0.02)
    assert mud_column.darcy_factor_raw(1e5, 0.02) == 0.02


def test_column_forces_and_lengths() -> None:
    area = 0.2
    assert mud_column.exit_force_raw(-10.0, 1500.0, area, 1.0) == pytest.approx(
        0.5 * 1500 * 100 * area
    )
    assert mud_column.exit_force_raw(3.0, 1500.0, area, 1.0) == 0.0
    assert mud_column.inflow_force_raw(2.0, 1.0, 1025.0, area) == pytest.approx(-1025 * area * 2)
    wall = mud_column.wall_force_raw(-5.0, 1500.0, 0.508, 10.0, 0.03, 0.02)
    assert wall == pytest.approx(0.02 / 8 * 1500 * 25 * math.pi * 0.508 * 10.0)
    assert mud_column.column_lengths_raw(100.0, 5.0, -8.0) == (97.0, 0.0)
    assert mud_column.column_lengths_raw(100.0, 5.0, 2.0) == (100.0, 7.0)


def test_lmrp_laws() -> None:
    added, weight = lmrp.lmrp_properties(150e3, 19.0, None, None, 1025.0, G)
    assert added == pytest.approx(1025 * 19.0)
    assert weight == pytest.approx((150e3 - 1025 * 19) * G)
    assert lmrp.lmrp_properties(150e3, None, 1e4, 1.2e6, 1025.0, G) == (1e4, 1.2e6)
    assert lmrp.drag_force_raw(2.0, 1025.0, 1.2, 10.0) == pytest.approx(-0.5 * 1025 * 1.2 * 10 * 4)
    assert lmrp.contact_force_raw(0.1, -1.0, 1e8, 1e5) == 0.0
    assert lmrp.contact_force_raw(-0.01, -1.0, 1e8, 1e5) == pytest.approx(1e6 + 1e5)
    assert lmrp.contact_force_raw(-0.001, 5.0, 1e8, 1e5) == 0.0  # never pulls
    assert lmrp.release_factor_raw(1.0, 1.0, 0.1) == 1.0
    assert lmrp.release_factor_raw(1.05, 1.0, 0.1) == pytest.approx(0.5)
    assert lmrp.release_factor_raw(1.0001, 1.0, 0.0) == 0.0
