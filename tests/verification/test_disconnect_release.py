"""Release checks through the coupled code with parts switched off
(docs/theory.md#emergency-disconnect), against independent closed forms and an independent
integrator (scipy solve_ivp).

V1 release wave: friction (gas-only tensioner), structural damping, drag and the valve off,
the axial mass the steel's (frictionless mud column, no exit loss), calm sea. An LMRP of mass
M suddenly free with net force F0 moves at (F0/Z)(1 - exp(-t/tau)), Z = sqrt(EA m_steel),
tau = M/Z, until the reflection returns at 2L/c; the top node follows
M_t dv/dt = 2 Z v_inc(t - L/c) - Z v - k_t u for L/c < t < 3L/c.
V4 frictionless mud column from a (nearly) fixed riser: an LMRP so heavy that the riser does
not move; the column's fastest outflow and first stop against the energy integral.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from coupled_runs import CASES
from scipy.integrate import solve_ivp

import tensim

T_RELEASE = 5.0
LMRP_MASS = 150.0e3
LMRP_WEIGHT = 1.3e6
RHO_S, RHO_W, G = 7850.0, 1025.0, 9.80665
OUTER, INNER, E = 0.5334, 0.508, 2.07e11

OFF = [
    "waves.kind=none",
    "tensioner.model=nonlinear",
    "tensioner.operating_point={mode: pressure}",
    "tensioner.platform_connection=[0.0, 0.0, 11.0]",  # the ring below the deck at full stroke
    "riser.damping_ratio=0",
    "riser.drag_coefficient=0",
    "riser.axial_drag_coefficient=0",
    "mud={model: column, darcy_factor: 0, exit_loss: 0}",
    "output.dt=0.025",
    "output.transient=0",
]


def _run(*extra: str) -> tensim.Result:
    case = tensim.load_case(CASES / "regular2.yaml", overrides=[*OFF, *extra])
    return tensim.run(case)


@pytest.fixture(scope="module")
def v1() -> tensim.Result:
    return _run(
        "solver.duration=7",
        f"disconnect={{time: {T_RELEASE}, lmrp: {{mass: {LMRP_MASS}, "
        f"submerged_weight: {LMRP_WEIGHT}, drag_area: 0}}}}",
    )


def _bar() -> tuple[float, float, float]:
    """(Z [N s/m], c [m/s], steel mass per length [kg/m])."""
    area = math.pi / 4 * (OUTER**2 - INNER**2)
    m = RHO_S * area
    return math.sqrt(E * area * m), math.sqrt(E * area / m), m


def test_v1_lmrp_velocity_until_the_reflection(v1: tensim.Result) -> None:
    z, c, m = _bar()
    assert z == pytest.approx(8.375e5, rel=1e-3)
    series = v1.series
    t = series["time"] - T_RELEASE
    # F0: the bottom element's effective tension at release minus the bottom node's steel
    # weight (half the bottom element) and the LMRP's submerged weight
    i = int(np.argmin(np.abs(v1.time - T_RELEASE)))
    tension0 = float(v1.channels["riser_effective_tension"][i, 0])
    arc = v1.static["riser_node_z"] - v1.static["riser_node_z"][0]
    half = 0.5 * float(arc[1])
    area = math.pi / 4 * (OUTER**2 - INNER**2)
    f0 = tension0 - (RHO_S - RHO_W) * area * G * half - LMRP_WEIGHT
    mass = LMRP_MASS + m * half
    tau = mass / z
    assert tau == pytest.approx(0.18, rel=0.05)
    length = float(arc[-1])
    keep = (t > 0.0) & (t < 2 * length / c)
    expected = f0 / z * (1 - np.exp(-t[keep] / tau))
    error = np.max(np.abs(series["lmrp_velocity"][keep] - expected)) / (f0 / z)
    print(f"V1 LMRP error {100 * error:.3f} %")
    assert error < 0.02, f"LMRP velocity off by {100 * error:.2f} % of F0/Z"


def test_v1_top_node_equation(v1: tensim.Result) -> None:
    z, c, m = _bar()
    series = v1.series
    t = series["time"] - T_RELEASE
    arc = v1.static["riser_node_z"] - v1.static["riser_node_z"][0]
    length = float(arc[-1])
    lag = length / c
    i = int(np.argmin(np.abs(v1.time - T_RELEASE)))
    area = math.pi / 4 * (OUTER**2 - INNER**2)
    half = 0.5 * float(arc[1])
    tension0 = float(v1.channels["riser_effective_tension"][i, 0])
    f0 = tension0 - (RHO_S - RHO_W) * area * G * half - LMRP_WEIGHT
    tau = (LMRP_MASS + m * half) / z
    top_half = 0.5 * float(arc[-1] - arc[-2])
    m_top = 30.0e3 + m * top_half
    overrides = [*OFF, "disconnect={time: 5, lmrp: {mass: 1, volume: 0}}"]
    case = tensim.load_case(CASES / "regular2.yaml", overrides=overrides)
    from tensim.solver.operating_point import tensioner_from_section

    assert case.tensioner is not None
    ten = tensioner_from_section(case.tensioner, "v1")
    k_t = ten.n_active * float(ten.gas_stiffness(ten.operating_stroke))

    def v_inc(time: float) -> float:
        return f0 / z * (1 - math.exp(-time / tau)) if time > 0 else 0.0

    def rhs(time: float, y: np.ndarray) -> list[float]:
        u, v = y
        return [v, (2 * z * v_inc(time - lag) - z * v - k_t * u) / m_top]

    sol = solve_ivp(
        rhs, (0.0, 3 * lag), [0.0, 0.0], max_step=1e-3, rtol=1e-9, atol=1e-12, dense_output=True
    )
    keep = (t > lag) & (t < 3 * lag)
    ring = series["ring_velocity"][keep] - series["ring_velocity"][0]
    expected = sol.sol(t[keep])[1]
    error = np.max(np.abs(ring - expected)) / np.max(np.abs(expected))
    print(f"V1 top error {100 * error:.3f} %")
    assert error < 0.02, f"top node off by {100 * error:.2f} % of its peak"


def test_v4_mud_column_from_a_fixed_riser() -> None:
    result = _run(
        "riser.internal_fluid_density=1500",
        "solver.duration=75",
        f"disconnect={{time: {T_RELEASE}, lmrp: {{mass: 1.0e12, submerged_weight: 0}}}}",
    )
    z_exit = float(result.static["riser_node_z"][0])
    level = result.channels["mud_level"]
    keep = result.time > T_RELEASE
    h = level[keep] - z_exit
    h0 = h[0]
    depth = -z_exit
    h_eq = RHO_W * depth / 1500.0
    speed = np.abs(np.gradient(h, result.time[keep]))
    fastest = math.sqrt(2 * G * ((h0 - h_eq) - h_eq * math.log(h0 / h_eq)))
    assert speed.max() == pytest.approx(fastest, rel=0.01)
    lo, hi = 1.0, h_eq
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if (h0 - mid) - h_eq * math.log(h0 / mid) > 0 else (mid, hi)
    assert h.min() == pytest.approx(lo, rel=0.01)
    # mud leaves only until the first stop; sea water enters and leaves after it
    assert result.summary["mud_discharged"] == pytest.approx(
        (h0 - lo) * math.pi / 4 * INNER**2, rel=0.01
    )
