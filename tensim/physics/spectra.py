"""Wave spectra: Pierson-Moskowitz and JONSWAP (DNV-RP-C205 Sec. 3.5.5), SI units.

One-sided variance density in frequency ``f`` [Hz], ``S(f)`` [m^2/Hz]:

    S_PM(f) = 5/16 Hs^2 fp^4 f^-5 exp(-5/4 (fp/f)^4)
    S_J(f)  = A_gamma S_PM(f) gamma^exp(-(f - fp)^2 / (2 sigma^2 fp^2)),
              sigma = 0.07 for f <= fp, 0.09 for f > fp

with ``fp = 1/Tp``. ``A_gamma`` is computed by quadrature so that the *untruncated* spectrum
has ``m0 = Hs^2/16`` exactly (DNV's ``1 - 0.287 ln(gamma)`` is only an approximation of it).
Spectral moments ``m_n = int f^n S(f) df``; ``Tz = sqrt(m0/m2)``, ``T1 = m0/m1``. The periods
``tp``, ``tz``, ``t1`` a user gives refer to the untruncated spectrum
(docs/theory.md#irregular-seas); the band ``f_min``-``f_max`` is what a synthesis keeps, and
:meth:`WaveSpectrum.moment` with ``truncated=True`` gives the moments of that band.

For PM the untruncated moments are analytic (``m_n = Hs^2 fp^n Gamma(1 - n/4) (5/4)^(n/4)
/ 16``), so ``Tz = Tp / (5 pi / 4)^(1/4)`` and ``T1 = Tp / ((5/4)^(1/4) Gamma(3/4))``; over a band
they are incomplete gamma functions, which the code uses for PM (no quadrature, and no
``scipy.integrate`` to import in a PM run); JONSWAP takes adaptive quadrature.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Literal

import numpy as np

SpectrumKind = Literal["pm", "jonswap"]

#: JONSWAP peak-width parameters below and above the peak (DNV-RP-C205 Eq. 3.5.5.1).
SIGMA_BELOW = 0.07
SIGMA_ABOVE = 0.09
#: Range of the peak-enhancement factor accepted here (gamma = 1 is PM).
GAMMA_MIN = 1.0
GAMMA_MAX = 20.0
#: Default band of a synthesis [Hz] (docs/theory.md#irregular-seas).
F_MIN_DEFAULT = 0.02
F_MAX_DEFAULT = 0.5

_QUAD_TOL = 1e-13


def _shape(x: np.ndarray | float, gamma: float) -> np.ndarray:
    """Un-normalised dimensionless shape ``s(x)``, ``x = f/fp``: ``S = Hs^2/fp * A s(x)``."""
    x = np.asarray(x, dtype=float)
    out = np.zeros_like(x)
    pos = x > 0.0
    xp = x[pos]
    pm = 5.0 / 16.0 * xp**-5 * np.exp(-1.25 * xp**-4)
    if gamma != 1.0:
        sigma = np.where(xp <= 1.0, SIGMA_BELOW, SIGMA_ABOVE)
        pm = pm * gamma ** np.exp(-((xp - 1.0) ** 2) / (2.0 * sigma**2))
    out[pos] = pm
    return out


def _shape_integral(order: int, gamma: float, lower: float, upper: float) -> float:
    """``int_lower^upper x^order s(x) dx``: closed form for PM (:func:`_pm_shape_integral`),
    else adaptive quadrature split at the peak x = 1."""
    if gamma == 1.0 and order < 4:
        return _pm_shape_integral(order, lower, upper)

    def integrand(x: float) -> float:
        return float(x**order * _shape(x, gamma))

    from scipy import integrate  # imported where used: keeps case loading light

    total = 0.0
    edges = [lower, *[e for e in (0.5, 1.0, 1.5, 3.0) if lower < e < upper], upper]
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        value, _ = integrate.quad(integrand, a, b, epsabs=0.0, epsrel=_QUAD_TOL, limit=200)
        total += value
    return total


def _pm_shape_integral(order: int, lower: float, upper: float) -> float:
    """``int_lower^upper x^n s(x) dx`` of the PM shape ``s = 5/16 x^-5 exp(-5/4 x^-4)`` for
    ``n < 4`` in closed form.

    With ``y = 5/4 x^-4`` it is ``5/64 (5/4)^((n-4)/4) int y^(a-1) e^-y dy``, ``a = 1 - n/4``,
    over ``y`` from ``5/4 upper^-4`` to ``5/4 lower^-4``: the regularised incomplete gamma
    function ``P(a, y)`` times ``Gamma(a)``.
    """
    from scipy.special import gamma as gamma_function
    from scipy.special import gammainc

    a = 1.0 - order / 4.0
    y_high = math.inf if lower <= 0.0 else 1.25 * lower**-4
    y_low = 0.0 if math.isinf(upper) else 1.25 * upper**-4
    p_high = 1.0 if math.isinf(y_high) else float(gammainc(a, y_high))
    span = p_high - float(gammainc(a, y_low))
    return 5.0 / 64.0 * 1.25 ** ((order - 4) / 4.0) * float(gamma_function(a)) * span


@lru_cache(maxsize=256)
def _normalisation(gamma: float) -> float:
    """``A_gamma`` such that ``int S df = Hs^2/16`` for the untruncated spectrum."""
    if gamma == 1.0:
        return 1.0
    return (1.0 / 16.0) / _shape_integral(0, gamma, 0.0, math.inf)


@lru_cache(maxsize=256)
def _untruncated_ratios(gamma: float) -> tuple[float, float]:
    """``(Tz/Tp, T1/Tp)`` of the untruncated shape with this gamma."""
    m0 = _shape_integral(0, gamma, 0.0, math.inf)
    m1 = _shape_integral(1, gamma, 0.0, math.inf)
    m2 = _shape_integral(2, gamma, 0.0, math.inf)
    return math.sqrt(m0 / m2), m0 / m1


def dnv_gamma(tp: float, hs: float) -> float:
    """DNV-RP-C205 Eq. 3.5.5.5 default JONSWAP gamma from ``phi = Tp / sqrt(Hs)`` [s/m^0.5].

    ``gamma = 5`` for phi <= 3.6, ``exp(5.75 - 1.15 phi)`` for 3.6 < phi < 5, 1 for phi >= 5.
    """
    if hs <= 0.0:
        return 1.0
    phi = tp / math.sqrt(hs)
    if phi <= 3.6:
        return 5.0
    if phi >= 5.0:
        return 1.0
    return math.exp(5.75 - 1.15 * phi)


@dataclass(frozen=True)
class WaveSpectrum:
    """A PM or JONSWAP spectrum and the band a synthesis keeps.

    Attributes: ``kind``; ``hs`` significant wave height [m] (4 sqrt(m0) untruncated);
    ``tp`` peak period [s]; ``gamma`` peak enhancement [-] (1 for PM); ``f_min``, ``f_max``
    band [Hz].
    """

    kind: SpectrumKind
    hs: float
    tp: float
    gamma: float = 1.0
    f_min: float = F_MIN_DEFAULT
    f_max: float = F_MAX_DEFAULT
    normalisation: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if self.hs < 0.0 or not self.tp > 0.0:
            raise ValueError(f"need hs >= 0 and tp > 0 (got hs={self.hs} m, tp={self.tp} s)")
        if not GAMMA_MIN <= self.gamma <= GAMMA_MAX:
            raise ValueError(f"gamma must be in [{GAMMA_MIN}, {GAMMA_MAX}] (got {self.gamma})")
        if self.kind == "pm" and self.gamma != 1.0:
            raise ValueError(f"a PM spectrum has gamma = 1 (got {self.gamma})")
        if not 0.0 < self.f_min < self.f_max:
            raise ValueError(f"need 0 < f_min < f_max (got {self.f_min}, {self.f_max} Hz)")
        object.__setattr__(self, "normalisation", _normalisation(float(self.gamma)))

    @property
    def fp(self) -> float:
        """Peak frequency [Hz]."""
        return 1.0 / self.tp

    def density(self, f: np.ndarray | float, truncated: bool = False) -> np.ndarray:
        """``S(f)`` [m^2/Hz] at frequencies ``f`` [Hz]; zero outside the band if ``truncated``."""
        f = np.asarray(f, dtype=float)
        s = self.hs**2 * self.tp * self.normalisation * _shape(f * self.tp, self.gamma)
        if truncated:
            s = np.where((f >= self.f_min) & (f <= self.f_max), s, 0.0)
        return s

    def moment(self, order: int, truncated: bool = False) -> float:
        """Spectral moment ``m_n = int f^n S(f) df`` [m^2 Hz^n] (over the band if truncated)."""
        lower, upper = (self.f_min * self.tp, self.f_max * self.tp) if truncated else (0, math.inf)
        scale = self.hs**2 * self.normalisation * self.fp**order
        return scale * _shape_integral(order, self.gamma, float(lower), float(upper))

    def significant_height(self, truncated: bool = False) -> float:
        """``Hm0 = 4 sqrt(m0)`` [m]."""
        return 4.0 * math.sqrt(self.moment(0, truncated))

    def tz(self, truncated: bool = False) -> float:
        """Mean zero-up-crossing period ``sqrt(m0/m2)`` [s]."""
        return math.sqrt(self.moment(0, truncated) / self.moment(2, truncated))

    def t1(self, truncated: bool = False) -> float:
        """Mean period ``m0/m1`` [s]."""
        return self.moment(0, truncated) / self.moment(1, truncated)


def peak_period(
    kind: SpectrumKind,
    hs: float,
    *,
    tp: float | None = None,
    tz: float | None = None,
    t1: float | None = None,
    gamma: float | None = None,
) -> tuple[float, float]:
    """``(Tp, gamma)`` from exactly one of ``tp``, ``tz``, ``t1`` of the untruncated spectrum.

    ``gamma`` None for JONSWAP means the DNV rule :func:`dnv_gamma`, which depends on Tp;
    with ``tz`` or ``t1`` given the pair is solved together (Brent's method on Tp).
    """
    given = {name: v for name, v in (("tp", tp), ("tz", tz), ("t1", t1)) if v is not None}
    if len(given) != 1:
        raise ValueError(f"give exactly one of tp, tz, t1 (got {sorted(given) or 'none'})")
    name, period = next(iter(given.items()))
    if kind == "pm":
        if gamma not in (None, 1.0):
            raise ValueError(f"a PM spectrum has gamma = 1 (got {gamma})")
        fixed_gamma: float | None = 1.0
    else:
        fixed_gamma = gamma
    if name == "tp":
        return period, fixed_gamma if fixed_gamma is not None else dnv_gamma(period, hs)
    index = 0 if name == "tz" else 1
    if fixed_gamma is not None:
        return period / _untruncated_ratios(float(fixed_gamma))[index], fixed_gamma

    def mismatch(tp_try: float) -> float:
        return tp_try * _untruncated_ratios(dnv_gamma(tp_try, hs))[index] - period

    # Tz/Tp and T1/Tp lie in (0.7, 0.9) for 1 <= gamma <= 5, so Tp is inside this bracket.
    from scipy import optimize

    tp_found = optimize.brentq(mismatch, period, 1.6 * period, xtol=1e-14, rtol=1e-14)
    return tp_found, dnv_gamma(tp_found, hs)


def make_spectrum(
    kind: SpectrumKind,
    hs: float,
    *,
    tp: float | None = None,
    tz: float | None = None,
    t1: float | None = None,
    gamma: float | None = None,
    f_min: float = F_MIN_DEFAULT,
    f_max: float = F_MAX_DEFAULT,
) -> WaveSpectrum:
    """A :class:`WaveSpectrum` from ``hs`` [m] and one period [s] (see :func:`peak_period`)."""
    tp_value, gamma_value = peak_period(kind, hs, tp=tp, tz=tz, t1=t1, gamma=gamma)
    return WaveSpectrum(kind, hs, tp_value, gamma_value, f_min, f_max)


def spectrum_from_parameters(parameters: Mapping[str, Any]) -> WaveSpectrum:
    """The spectrum of an irregular sea described by plain numbers.

    ``parameters``: ``kind`` (``pm`` or ``jonswap``), ``hs`` [m], one of ``tp`` / ``tz`` /
    ``t1`` [s] (the others absent or None), optional ``gamma``, ``f_min``, ``f_max`` [Hz]:
    the keys of a ``waves`` case section, or of the ``"waves"`` metadata of a result.
    Raises ValueError for any other kind.
    """
    kind = parameters.get("kind")
    if kind not in ("pm", "jonswap") or parameters.get("hs") is None:
        raise ValueError(f"waves of kind {kind!r} have no spectrum (need pm or jonswap)")
    return make_spectrum(
        kind,
        float(parameters["hs"]),
        tp=parameters.get("tp"),
        tz=parameters.get("tz"),
        t1=parameters.get("t1"),
        gamma=parameters.get("gamma"),
        f_min=float(parameters.get("f_min", F_MIN_DEFAULT)),
        f_max=float(parameters.get("f_max", F_MAX_DEFAULT)),
    )
