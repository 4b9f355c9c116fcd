"""Release of a (nearly) rigid riser through the coupled code (docs/theory.md#emergency-disconnect),
against closed forms independent of the code.

V2: riser EA x 100 on an adiabatic tensioner (LP gas, friction, end stops, drag and damping
off, no valve): 3 cylinders, PA0 = 9.768 MPa, VA0 = 11.47 m3 (T0 = 6 MN, K0 = 150 kN/m), a
stroke limit of 18 m; riser, ring and LMRP weigh W = 5 MN. With the rise u = s0 - s the
tension is T(u) = T0 (1 + a u)^-gamma, a = K0 / (gamma T0): equilibrium where T = W
(7.79 m), largest rise where int_0^u (T - W) du = 0 (16.42 m).

V3: the same riser with a fixed orifice (valve area constant) and a huge HP volume (the gas
pressure p_g nearly constant): the steady stroke rate is
v_t = (C_d A_v / A_r) sqrt(2 dp / rho_o), dp = p_g - W_cyl / A_r (LP gas and friction off).

The platform is free (calm sea): the tension change moves it by centimetres; the rise is the
stroke change, which is what the gas law sees.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from coupled_runs import CASES

import tensim

T_RELEASE = 5.0
RHO_S, RHO_W, G = 7850.0, 1025.0, 9.80665
OUTER, INNER, LENGTH = 0.5334, 0.508, 1500.0
AR = math.pi / 4 * (0.560**2 - 0.230**2)  # rod annulus area, paper Table 1
T0, W, GAMMA = 6.0e6, 5.0e6, 1.4

RIGID = [
    "waves.kind=none",
    "tensioner.model=nonlinear",  # gas only: no friction
    "tensioner.operating_point={mode: pressure}",
    "tensioner.nominal_tension=6 MN",
    "tensioner.lp_gas={volume: 1000, pressure: 1}",  # LP gas off
    "tensioner.cylinder.stroke_limit=18",
    "tensioner.platform_connection=[0.0, 0.0, 22.0]",  # the ring below the deck at -18 m
    "riser.youngs_modulus=2.07e13",  # EA x 100
    "riser.damping_ratio=0",
    "riser.drag_coefficient=0",
    "riser.axial_drag_coefficient=0",
    "mud={model: column, darcy_factor: 0, exit_loss: 0}",  # sea water inside, frictionless
    "output.dt=0.1",  # 4 solver steps of 25 ms (the bending is implicit: its EI x 100 sets no step)
    "output.transient=0",
]


RING_MASS = 30.0e3  # riser.top_mass (tension ring, in air)


def _lmrp_weight() -> float:
    """Submerged weight [N] of the LMRP that makes riser steel, tension ring and LMRP weigh
    W (the ring in air, the steel in water)."""
    steel = (RHO_S - RHO_W) * math.pi / 4 * (OUTER**2 - INNER**2) * G * LENGTH
    return W - steel - RING_MASS * G


def _run(duration: float, *extra: str) -> tensim.Result:
    lmrp = f"{{mass: 50 t, submerged_weight: {_lmrp_weight()}, drag_area: 0}}"
    overrides = [
        *RIGID,
        f"solver.duration={duration}",
        f"disconnect={{time: {T_RELEASE}, lmrp: {lmrp}}}",
        *extra,
    ]
    return tensim.run(tensim.load_case(CASES / "regular2.yaml", overrides=overrides))


def _closed_form() -> tuple[float, float]:
    """(equilibrium rise, largest rise) [m] of T(u) = T0 (1 + a u)^-gamma against W."""
    a = 150.0e3 / (GAMMA * T0)
    equilibrium = ((T0 / W) ** (1 / GAMMA) - 1) / a

    def work(u: float) -> float:  # int_0^u (T - W) du
        return T0 / (a * (1 - GAMMA)) * ((1 + a * u) ** (1 - GAMMA) - 1) - W * u

    lo, hi = equilibrium, 40.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if work(mid) > 0 else (lo, mid)
    return equilibrium, 0.5 * (lo + hi)


def test_v2_closed_form_numbers() -> None:
    equilibrium, largest = _closed_form()
    assert equilibrium == pytest.approx(7.79, abs=0.005)
    assert largest == pytest.approx(16.42, abs=0.005)
    assert T0 / (3 * AR) == pytest.approx(9.768e6, rel=1e-3)
    assert GAMMA * T0 * AR / 11.47 == pytest.approx(150.0e3, rel=1e-3)


def test_v2_rigid_riser_on_the_adiabatic_tensioner() -> None:
    result = _run(T_RELEASE + 30.0, "tensioner.hp_gas={volume: 11.47, pressure: 9.768 MPa}")
    equilibrium, largest = _closed_form()
    stroke = result.channels["stroke"]
    time = result.time
    s0 = float(stroke[np.argmin(np.abs(time - T_RELEASE))])
    rise = s0 - stroke[time > T_RELEASE]
    peak = float(rise.max())
    # the first swing: largest rise, then back through the equilibrium (undamped, so the
    # mean of a full swing is near it; the closed form is the static point)
    print(f"V2 largest rise {peak:.4f} m (closed form {largest:.4f} m)")
    assert peak == pytest.approx(largest, rel=0.005)
    tension = result.channels["tension"][time > T_RELEASE]
    # equilibrium: the rise where the tensioner's force equals W, from the run's own T(u)
    order = np.argsort(rise)
    u_eq = float(np.interp(W, tension[order][::-1], rise[order][::-1]))
    print(f"V2 equilibrium rise {u_eq:.4f} m (closed form {equilibrium:.4f} m)")
    assert u_eq == pytest.approx(equilibrium, rel=0.005)


def test_v3_terminal_rise_speed_through_a_fixed_orifice() -> None:
    area, cd, rho = 0.005, 0.6, 850.0
    result = _run(
        T_RELEASE + 6.0,
        "tensioner.hp_gas={volume: 1.0e5, pressure: 9.768 MPa}",
        f"tensioner.anti_recoil={{open_area: {area}, min_area: {area}, "
        f"discharge_coefficient: {cd}, trigger: none, oil_density: {rho}}}",
    )
    p_gas = T0 / (3 * AR)  # pressure mode: the gas pressure giving T0 at s0 (LP off)
    dp = p_gas - W / 3 / AR
    expected = cd * area / AR * math.sqrt(2 * dp / rho)
    time = result.time
    rate = result.channels["stroke_rate"]
    keep = (time > T_RELEASE + 3.0) & (time < T_RELEASE + 6.0)
    measured = float(np.mean(-rate[keep]))
    print(f"V3 terminal speed {measured:.5f} m/s (closed form {expected:.5f} m/s)")
    assert np.ptp(rate[keep]) < 0.01 * expected  # steady
    assert measured == pytest.approx(expected, rel=0.01)
