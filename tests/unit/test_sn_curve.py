"""DNV-RP-C203 S-N curves and Palmgren-Miner damage against closed forms.

References computed here by hand from ``N = 10^(log a) S^-m`` (S in MPa) with the
standard's constants typed into this test (DNV-RP-C203, 2016, Tables 2-1, 2-2, 2-4), never
from the module under test. Tolerances: 1e-12 relative for exact arithmetic identities
(floating point only), 1e-9 for the two-block sum (brief), the standard's 3-4 printed digits
for its rounded columns.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tensim.post.fatigue import HOUR, life_years, rainflow_cycles
from tensim.post.sn_curve import (
    CURVE_NAMES,
    SNCurve,
    dnv_curve,
    miner_damage,
    table_limits,
    thickness_factor,
)

MPA = 1e6


def test_curve_d_check_values():
    """Check values of curve D (air, seawater CP, free corrosion) and k = 0.20
    (docs/fatigue.md#s-n-curves)."""
    air = dnv_curve("D", "air")
    assert (air.m1, air.log_a1, air.m2, air.log_a2, air.k) == (3.0, 12.164, 5.0, 15.606, 0.20)
    assert air.switch_cycles == 1e7
    assert air.switch_stress / MPA == pytest.approx(52.6, abs=0.05)  # printed to 0.1 MPa
    cp = dnv_curve("D", "seawater_cp")
    assert (cp.m1, cp.log_a1, cp.m2, cp.log_a2) == (3.0, 11.764, 5.0, 15.606)
    assert cp.switch_cycles == 1e6
    assert cp.switch_stress / MPA == pytest.approx(83.4, abs=0.05)
    free = dnv_curve("D", "free_corrosion")
    assert (free.m1, free.log_a1, free.two_slope) == (3.0, 11.687, False)


@pytest.mark.parametrize("environment", ["air", "seawater_cp"])
@pytest.mark.parametrize("name", CURVE_NAMES)
def test_transcription_against_printed_fatigue_limit(name, environment):
    """The table's own 'fatigue limit' column (stress range at 1e7 cycles, printed to
    0.01 MPa) recomputed from m and log a: a check that the constants were typed right."""
    curve = dnv_curve(name, environment)
    limit = table_limits()[(environment, name)]
    n = curve.cycles_to_failure(np.array([limit]))[0]
    # 0.01 MPa of ~50 MPa on m = 5: 5 * 0.02 % = 0.1 %; log a to 3 decimals: 0.23 %
    assert n == pytest.approx(1e7, rel=4e-3)
    # the two branches meet at the switch within the 3-decimal rounding of log a
    s = curve.switch_stress / MPA
    upper = 10 ** (curve.log_a2 - curve.m2 * math.log10(s))
    assert upper == pytest.approx(curve.switch_cycles, rel=1e-2)


def test_free_corrosion_is_air_over_three_for_m3():
    """DNV-RP-C203 free-corrosion curves with m = 3 are the air curves' first branch with
    log a lowered by log10(3) = 0.477 (Table 2-4 vs 2-1), to the printed 3 decimals."""
    for name in CURVE_NAMES[2:]:
        air, free = dnv_curve(name, "air"), dnv_curve(name, "free_corrosion")
        assert free.log_a1 == pytest.approx(air.log_a1 - math.log10(3.0), abs=1.5e-3)


def test_unknown_curve_and_environment_messages():
    with pytest.raises(ValueError, match=r"S-N curve must be one of B1, .*W3 \(got 'X'\)"):
        dnv_curve("X", "air")
    with pytest.raises(ValueError, match=r"environment must be one of air, .* \(got 'sea'\)"):
        dnv_curve("D", "sea")


def _sine(n_cycles: int, amplitude: float, samples: int = 40) -> np.ndarray:
    """A sine starting and ending at a trough: exactly n full rainflow cycles of range 2a."""
    phase = np.linspace(0.0, 2 * math.pi * n_cycles, n_cycles * samples + 1)
    return -amplitude * np.cos(phase)


@pytest.mark.parametrize(
    ("range_mpa", "log_a", "m"),
    [(120.0, 11.764, 3.0), (42.2, 15.606, 5.0)],  # above / below the 83.4 MPa switch
    ids=["m3_branch", "m5_branch"],
)
def test_constant_amplitude_sine_damage_is_n_over_N(range_mpa, log_a, m):
    n = 250
    ranges, counts = rainflow_cycles(_sine(n, 0.5 * range_mpa * MPA))
    damage = miner_damage(ranges, counts, dnv_curve("D", "seawater_cp"))
    expected = n / (10**log_a * range_mpa**-m)
    assert damage == pytest.approx(expected, rel=1e-12)


def test_thickness_correction():
    """t = 40 mm on curve D (k = 0.2): S is multiplied by (40/25)^0.2; none below 25 mm."""
    assert thickness_factor(0.0127, 0.2) == 1.0
    assert thickness_factor(0.040, 0.2) == pytest.approx(1.6**0.2, rel=1e-15)
    n = 100
    ranges, counts = rainflow_cycles(_sine(n, 0.5 * 42.2 * MPA))
    factor = thickness_factor(0.040, 0.2)
    damage = miner_damage(ranges, counts, dnv_curve("D", "seawater_cp"), factor)
    expected = n / (10**15.606 * (42.2 * 1.6**0.2) ** -5)
    assert damage == pytest.approx(expected, rel=1e-12)


def test_two_blocks_on_both_slopes():
    """n1 cycles on the m = 3 branch and n2 on m = 5: n1/N1 + n2/N2 to 1e-9."""
    n1, s1, n2, s2 = 1000, 150.0, 20000, 30.0
    # block 2 shares block 1's troughs (mean shifted), so the junction adds no range
    low = _sine(n2, 0.5 * s2 * MPA) - 0.5 * (s1 - s2) * MPA
    signal = np.concatenate([_sine(n1, 0.5 * s1 * MPA), low[1:]])
    ranges, counts = rainflow_cycles(signal)
    damage = miner_damage(ranges, counts, dnv_curve("D", "seawater_cp"))
    expected = n1 / (10**11.764 * s1**-3) + n2 / (10**15.606 * s2**-5)
    assert damage == pytest.approx(expected, rel=1e-9)


def test_closed_form_regular1():
    """Closed form (docs/fatigue.md#damage): 0.877 MN over A_s = 0.020775 m2 is 42.2 MPa;
    at 0.1 Hz on curve D seawater CP: N = 3.02e7, 1.19e-5 per hour, 9.6 years; 0.449 MN
    gives 4.2e-7 per hour; the ratio is (0.877/0.449)^5 = 28.4. Quoted there to 3 digits."""
    area = math.pi / 4 * (0.5334**2 - 0.508**2)
    assert area == pytest.approx(0.020775, abs=5e-7)
    curve = dnv_curve("D", "seawater_cp")
    per_hour = 0.1 * HOUR  # cycles in one hour at 0.1 Hz
    hyst = 0.877e6 / area
    assert hyst / MPA == pytest.approx(42.2, abs=0.05)
    # 42.21 MPa exactly (the quoted 42.2 is rounded, then N to 3 digits): 0.3 % apart
    assert curve.cycles_to_failure(np.array([hyst]))[0] == pytest.approx(3.02e7, rel=5e-3)
    signal = _sine(int(per_hour), 0.5 * hyst)
    d_h = miner_damage(*rainflow_cycles(signal), curve)
    assert d_h == pytest.approx(1.19e-5, rel=5e-3)
    # 1 / (1.196e-5 x 8766 h) = 9.54 years at the exact area; the quoted 9.6 is 1/(1.19e-5 ...)
    assert life_years(d_h) == pytest.approx(1.0 / (d_h * 8766.0), rel=1e-12)
    assert life_years(d_h) == pytest.approx(9.6, abs=0.1)
    nonlinear = miner_damage(*rainflow_cycles(_sine(int(per_hour), 0.5 * 0.449e6 / area)), curve)
    assert nonlinear == pytest.approx(4.2e-7, rel=1e-2)
    assert d_h / nonlinear == pytest.approx((0.877 / 0.449) ** 5, rel=1e-12)
    assert d_h / nonlinear == pytest.approx(28.4, abs=0.05)


def test_the_brief_sine_42_2_mpa_at_0_1_hz():
    """A sine of range 42.2 MPa at 0.1 Hz for an hour on D seawater CP: 1.19e-5 per hour."""
    ranges, counts = rainflow_cycles(_sine(360, 0.5 * 42.2 * MPA))
    damage = miner_damage(ranges, counts, dnv_curve("D", "seawater_cp"))
    assert damage == pytest.approx(360 / (10**15.606 * 42.2**-5), rel=1e-12)
    assert damage == pytest.approx(1.19e-5, rel=5e-3)  # quoted to 3 digits


def test_user_curve_switch_from_intersection():
    """Two slopes without switch_cycles switch where the lines cross."""
    curve = SNCurve("user", 3.0, 11.764, 5.0, 15.606)
    log_s = (15.606 - 11.764) / 2.0
    assert curve.switch_cycles == pytest.approx(10 ** (11.764 - 3 * log_s), rel=1e-12)
    one = SNCurve("user", 3.0, 12.0)
    assert one.cycles_to_failure(np.array([100e6]))[0] == pytest.approx(1e6, rel=1e-12)
    assert not math.isfinite(one.switch_cycles)
