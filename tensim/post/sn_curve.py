"""S-N curves of DNV-RP-C203 and Palmgren-Miner damage (see ``docs/fatigue.md#s-n-curves``).

A curve is ``log10 N = log_a - m log10(S f_t)`` with ``S`` the stress range in MPa, one or
two slopes (``m1, log_a1`` for ``N <= n_switch``, ``m2, log_a2`` above) and the thickness
factor ``f_t = (t / t_ref)^k`` for ``t > t_ref = 25 mm`` (1 below). The standard's
constants live in one data file, ``tensim/data/dnv_rp_c203_sn_curves.csv`` (DNV-RP-C203,
April 2016 edition, Tables 2-1, 2-2 and 2-4). Damage of counted cycles
``D = sum_i n_i / N(S_i)`` (Palmgren-Miner). Stress ranges here are in Pa (SI); the
conversion to MPa happens only where the curve is evaluated.
"""

from __future__ import annotations

import csv
import functools
import io
import math
from dataclasses import dataclass
from importlib import resources

import numpy as np

#: Reference thickness of DNV-RP-C203 (Sec. 2.4.3) [m].
REFERENCE_THICKNESS = 0.025
#: Environments of the data file and the table each comes from.
ENVIRONMENTS = {
    "air": "DNV-RP-C203 (2016) Table 2-1, S-N curves in air",
    "seawater_cp": "DNV-RP-C203 (2016) Table 2-2, seawater with cathodic protection",
    "free_corrosion": "DNV-RP-C203 (2016) Table 2-4, seawater for free corrosion",
}
#: Curve names of the data file, in the standard's order.
CURVE_NAMES = ("B1", "B2", "C", "C1", "C2", "D", "E", "F", "F1", "F3", "G", "W1", "W2", "W3")
MPA = 1.0e6


@dataclass(frozen=True)
class SNCurve:
    """One- or two-slope S-N curve (S in MPa inside ``log_a``).

    ``m1``, ``log_a1``: slope and ``log10`` intercept for ``N <= n_switch``; ``m2``,
    ``log_a2`` (None: one slope) above it. ``n_switch`` None with two slopes: where the two
    lines cross. ``k``: thickness exponent [-]. ``source``: where the constants come from.
    """

    name: str
    m1: float
    log_a1: float
    m2: float | None = None
    log_a2: float | None = None
    n_switch: float | None = None
    k: float = 0.0
    source: str = ""

    @property
    def two_slope(self) -> bool:
        return self.m2 is not None and self.log_a2 is not None

    @property
    def switch_cycles(self) -> float:
        """Cycles at the slope change (inf for one slope)."""
        if not self.two_slope:
            return math.inf
        if self.n_switch is not None:
            return self.n_switch
        assert self.m2 is not None and self.log_a2 is not None
        log_s = (self.log_a2 - self.log_a1) / (self.m2 - self.m1)
        return 10.0 ** (self.log_a1 - self.m1 * log_s)

    @property
    def switch_stress(self) -> float:
        """Stress range at the slope change [Pa] (0 for one slope):
        ``10^((log_a1 - log N_s) / m1)`` MPa."""
        n_s = self.switch_cycles
        if not math.isfinite(n_s):
            return 0.0
        return MPA * 10.0 ** ((self.log_a1 - math.log10(n_s)) / self.m1)

    def cycles_to_failure(
        self, stress_range: np.ndarray, thickness_factor: float = 1.0
    ) -> np.ndarray:
        """``N(S)`` [-] of stress ranges [Pa] (inf for a zero range), thickness factor applied."""
        s = np.asarray(stress_range, dtype=float) * (thickness_factor / MPA)
        with np.errstate(divide="ignore"):
            log_s = np.log10(np.abs(s))
        log_n = self.log_a1 - self.m1 * log_s
        if self.two_slope:
            assert self.m2 is not None and self.log_a2 is not None
            upper = log_n > math.log10(self.switch_cycles)
            log_n = np.where(upper, self.log_a2 - self.m2 * log_s, log_n)
        return np.power(10.0, log_n)


def thickness_factor(thickness: float, k: float) -> float:
    """``(t / t_ref)^k`` for ``t > t_ref`` = 25 mm, else 1 (DNV-RP-C203 Eq. 2.4.3); t in m."""
    return max(thickness / REFERENCE_THICKNESS, 1.0) ** k


def miner_damage(
    ranges: np.ndarray, counts: np.ndarray, curve: SNCurve, factor: float = 1.0
) -> float:
    """Palmgren-Miner damage ``sum n_i / N(S_i)`` of stress ranges [Pa] with counts [-]."""
    ranges = np.asarray(ranges, dtype=float)
    if ranges.size == 0:
        return 0.0
    return float(np.sum(np.asarray(counts, dtype=float) / curve.cycles_to_failure(ranges, factor)))


def _rows() -> list[dict[str, str]]:
    """Rows of the S-N data file (comment lines dropped)."""
    text = resources.files("tensim").joinpath("data/dnv_rp_c203_sn_curves.csv").read_text()
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    return list(csv.DictReader(io.StringIO("\n".join(lines))))


def _number(text: str) -> float | None:
    return float(text) if text else None


@functools.lru_cache(maxsize=1)
def _table() -> dict[tuple[str, str], SNCurve]:
    curves = {}
    for row in _rows():
        env = row["environment"]
        curves[(env, row["curve"])] = SNCurve(
            name=f"{row['curve']} ({env})",
            m1=float(row["m1"]),
            log_a1=float(row["log_a1"]),
            m2=_number(row["m2"]),
            log_a2=_number(row["log_a2"]),
            n_switch=_number(row["n_switch"]),
            k=float(row["k"]),
            source=ENVIRONMENTS[env],
        )
    return curves


def table_limits() -> dict[tuple[str, str], float]:
    """The data file's printed stress range at 1e7 cycles [Pa] per (environment, curve)."""
    return {
        (row["environment"], row["curve"]): float(row["table_limit_mpa"]) * MPA
        for row in _rows()
        if row["table_limit_mpa"]
    }


def dnv_curve(name: str, environment: str) -> SNCurve:
    """The DNV-RP-C203 curve ``name`` (B1 ... W3) in ``environment`` (air, seawater_cp,
    free_corrosion). Raises ValueError naming the allowed values."""
    if environment not in ENVIRONMENTS:
        raise ValueError(
            f"S-N environment must be one of {', '.join(ENVIRONMENTS)} (got {environment!r})"
        )
    key = (environment, name)
    if key not in _table():
        raise ValueError(f"S-N curve must be one of {', '.join(CURVE_NAMES)} (got {name!r})")
    return _table()[key]
