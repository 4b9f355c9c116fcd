"""Extreme statistics of irregular-sea responses (see ``docs/fatigue.md#extremes``).

- **Peaks**: the maxima between successive mean up-crossings, measured from the mean
  (one per zero-up-crossing period); the record's up-crossing rate is
  ``nu = (up-crossings) / span``.
- **Most probable maximum** (MPM) over a duration ``T`` (default 3 h): with
  ``N = T nu`` peaks, the value exceeded once in N peaks, ``F(x_mpm) = 1 - 1/N``, ``F``
  fitted to the peaks: 3-parameter Weibull by maximum likelihood (default;
  ``F = 1 - exp(-((x - c)/b)^k)``), 2-parameter Weibull (``c = 0``), Rayleigh
  (``F = 1 - exp(-x^2 / (2 s^2))``, ``s^2 = sum x^2 / 2n``: MPM ``s sqrt(2 ln N)``), or a
  generalised Pareto over a threshold ``u`` (``F = 1 - zeta (1 + xi (x - u)/sigma)^(-1/xi)``,
  ``zeta`` the fraction of peaks above u). Fit quality: the Kolmogorov-Smirnov distance
  between the fitted and the empirical distribution of the fitted peaks.
- **Minimum** (slack tension): the same on ``-x``: ``mean - MPM(-x)``.
- **Across seeds**: a Gumbel fit (maximum likelihood) of the seed maxima, mode and the
  90 % value ``mu - beta ln(-ln 0.9)``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

THREE_HOURS = 3.0 * 3600.0  # [s]
METHODS = ("weibull3", "weibull2", "rayleigh", "gpd")
#: The record's own extreme, no fit: for deterministic records (regular waves, a
#: prescribed stroke), whose peaks are not a sample of a stationary random process.
SAMPLE_MAX = "sample_max"
#: Fewer peaks, or a peak spread below this fraction of their mean (regular waves): no fit,
#: the MPM is the largest peak of the record (method ``sample_max``).
MIN_PEAKS = 20
MIN_SPREAD = 1e-3
GPD_THRESHOLD_QUANTILE = 0.7  # [-] of the peaks


@dataclass(frozen=True)
class PeakFit:
    """A distribution fitted to peak heights (above the mean, signal units).

    ``parameters``: weibull ``shape``, ``scale``, ``loc``; rayleigh ``sigma``; gpd ``xi``,
    ``sigma``, ``threshold``, ``zeta``; sample_max ``largest``. ``ks``: the
    Kolmogorov-Smirnov distance of the fit on the fitted peaks [-].
    """

    method: str
    parameters: dict[str, float] = field(default_factory=dict)
    n_peaks: int = 0
    ks: float = math.nan

    def cdf(self, x: np.ndarray) -> np.ndarray:
        """``F(x)`` of peak heights (``1 - F`` is the exceedance probability)."""
        x = np.asarray(x, dtype=float)
        p = self.parameters
        if self.method in ("weibull3", "weibull2"):
            y = np.maximum(x - p["loc"], 0.0) / p["scale"]
            return 1.0 - np.exp(-(y ** p["shape"]))
        if self.method == "rayleigh":
            return 1.0 - np.exp(-0.5 * (x / p["sigma"]) ** 2)
        if self.method == "gpd":
            y = np.maximum(x - p["threshold"], 0.0)
            if abs(p["xi"]) < 1e-9:
                tail = np.exp(-y / p["sigma"])
            else:
                tail = np.maximum(1.0 + p["xi"] * y / p["sigma"], 0.0) ** (-1.0 / p["xi"])
            return np.where(x > p["threshold"], 1.0 - p["zeta"] * tail, np.nan)
        return (x >= p["largest"]).astype(float)

    def quantile(self, probability: float) -> float:
        """``x`` with ``F(x) = probability``."""
        p = self.parameters
        q = 1.0 - probability
        if self.method in ("weibull3", "weibull2"):
            return p["loc"] + p["scale"] * (-math.log(q)) ** (1.0 / p["shape"])
        if self.method == "rayleigh":
            return p["sigma"] * math.sqrt(-2.0 * math.log(q))
        if self.method == "gpd":
            ratio = q / p["zeta"]
            if abs(p["xi"]) < 1e-9:
                return p["threshold"] - p["sigma"] * math.log(ratio)
            return p["threshold"] + p["sigma"] / p["xi"] * (ratio ** (-p["xi"]) - 1.0)
        return p["largest"]


@dataclass(frozen=True)
class Extreme:
    """The most probable extreme of a record over ``duration`` [s].

    ``value``: the MPM in signal units (absolute, not from the mean); ``mean``: the record's
    mean; ``n_peaks_design``: N = duration x up-crossing rate; ``upcrossing_rate`` [Hz].
    """

    value: float
    mean: float
    duration: float
    n_peaks_design: float
    upcrossing_rate: float
    fit: PeakFit


def mean_upcrossing_peaks(time: np.ndarray, signal: np.ndarray) -> tuple[np.ndarray, float, float]:
    """(peaks above the mean, mean, up-crossing rate [Hz]) of a uniformly sampled record.

    A peak is the maximum between two successive mean up-crossings (incomplete intervals at
    the ends are dropped)."""
    x = np.asarray(signal, dtype=float)
    mean = float(np.mean(x))
    above = x > mean
    up = np.flatnonzero(~above[:-1] & above[1:]) + 1
    span = float(time[-1] - time[0])
    rate = len(up) / span if span > 0 else math.nan
    if up.size < 2:
        return np.zeros(0), mean, rate
    peaks = np.maximum.reduceat(x, up)[:-1] - mean
    return peaks, mean, rate


def _ks(fit: PeakFit, sample: np.ndarray) -> float:
    """Kolmogorov-Smirnov distance; for ``gpd`` on the exceedances' conditional law."""
    x = np.sort(sample)
    f = fit.cdf(x)
    if fit.method == "gpd":
        zeta = fit.parameters["zeta"]
        f = (f - (1.0 - zeta)) / zeta
    n = x.size
    i = np.arange(1, n + 1)
    return float(max(np.max(i / n - f), np.max(f - (i - 1) / n)))


def _weibull2(y: np.ndarray) -> tuple[float, float, float]:
    """Maximum-likelihood (shape, scale, log-likelihood) of a 2-parameter Weibull, y > 0.

    Shape from ``sum y^k ln y / sum y^k - 1/k - mean(ln y) = 0``, scale
    ``(mean y^k)^(1/k)``."""
    from scipy import optimize

    norm = float(np.max(y))
    u = y / norm
    log_u = np.log(u)
    mean_log = float(np.mean(log_u))

    def equation(k: float) -> float:
        w = u**k
        return float(np.sum(w * log_u) / np.sum(w)) - 1.0 / k - mean_log

    shape = optimize.brentq(equation, 0.05, 200.0, xtol=1e-12)
    scale_u = float(np.mean(u**shape)) ** (1.0 / shape)
    n = y.size
    loglik = (
        n * math.log(shape)
        - n * math.log(scale_u * norm)
        + (shape - 1.0) * float(np.sum(log_u - math.log(scale_u)))
        - n
    )
    return shape, scale_u * norm, loglik


def _weibull3(x: np.ndarray) -> dict[str, float]:
    """3-parameter Weibull by maximum likelihood: the 2-parameter fit profiled over the
    location ``c < min(x)`` (coarse grid, then a bounded refinement)."""
    from scipy import optimize

    low, span = float(np.min(x)), float(np.ptp(x))

    def negative(c: float) -> float:
        return -_weibull2(x - c)[2]

    grid = low - span * np.geomspace(1e-4, 3.0, 40)
    values = [negative(c) for c in grid]
    best = int(np.argmin(values))
    lo = grid[min(best + 1, grid.size - 1)]
    hi = grid[max(best - 1, 0)]
    found = optimize.minimize_scalar(
        negative, bounds=(lo, hi), method="bounded", options={"xatol": 1e-9 * span}
    )
    c = float(found.x) if found.fun <= values[best] else float(grid[best])
    shape, scale, _ = _weibull2(x - c)
    return {"shape": shape, "scale": scale, "loc": c}


def _gpd(x: np.ndarray, quantile: float) -> tuple[dict[str, float], np.ndarray]:
    from scipy import stats

    threshold = float(np.quantile(x, quantile))
    excess = x[x > threshold] - threshold
    xi, _, sigma = stats.genpareto.fit(excess, floc=0.0)
    zeta = excess.size / x.size
    return {"xi": float(xi), "sigma": float(sigma), "threshold": threshold, "zeta": zeta}, x[
        x > threshold
    ]


def fit_peaks(peaks: np.ndarray, method: str = "weibull3") -> PeakFit:
    """Fit a distribution to peak heights; ``sample_max`` when asked or when they cannot be
    fitted."""
    if method not in (*METHODS, SAMPLE_MAX):
        raise ValueError(
            f"extreme method must be one of {', '.join((*METHODS, SAMPLE_MAX))} (got {method!r})"
        )
    x = np.asarray(peaks, dtype=float)
    too_few = x.size < MIN_PEAKS or np.std(x) < MIN_SPREAD * abs(float(np.mean(x)))
    if method == SAMPLE_MAX or too_few:
        largest = float(np.max(x)) if x.size else math.nan
        return PeakFit("sample_max", {"largest": largest}, int(x.size), math.nan)
    sample = x
    if method == "weibull3":
        parameters = _weibull3(x)
    elif method == "weibull2":
        shape, scale, _ = _weibull2(x)
        parameters = {"shape": shape, "scale": scale, "loc": 0.0}
    elif method == "rayleigh":
        parameters = {"sigma": math.sqrt(float(np.sum(x * x)) / (2.0 * x.size))}
    else:
        parameters, sample = _gpd(x, GPD_THRESHOLD_QUANTILE)
    fit = PeakFit(method, parameters, int(x.size))
    return PeakFit(method, parameters, int(x.size), _ks(fit, sample))


def most_probable_maximum(
    time: np.ndarray, signal: np.ndarray, duration: float = THREE_HOURS, method: str = "weibull3"
) -> Extreme:
    """MPM of ``signal`` over ``duration`` [s]: ``mean + F^-1(1 - 1/N)``, N = duration nu."""
    peaks, mean, rate = mean_upcrossing_peaks(time, signal)
    fit = fit_peaks(peaks, method)
    n = duration * rate
    if fit.method == "sample_max" or not n > 1.0:
        return Extreme(mean + fit.quantile(1.0), mean, duration, n, rate, fit)
    return Extreme(mean + fit.quantile(1.0 - 1.0 / n), mean, duration, n, rate, fit)


def most_probable_minimum(
    time: np.ndarray, signal: np.ndarray, duration: float = THREE_HOURS, method: str = "weibull3"
) -> Extreme:
    """Most probable minimum: ``-MPM(-signal)`` (troughs below the mean)."""
    flipped = most_probable_maximum(time, -np.asarray(signal, dtype=float), duration, method)
    return Extreme(
        -flipped.value,
        -flipped.mean,
        duration,
        flipped.n_peaks_design,
        flipped.upcrossing_rate,
        flipped.fit,
    )


def gumbel_fit(maxima: np.ndarray) -> tuple[float, float]:
    """(mode mu, scale beta) of a Gumbel distribution fitted to seed maxima by maximum
    likelihood: ``beta = mean(x) - sum x e^(-x/beta) / sum e^(-x/beta)``,
    ``mu = -beta ln(mean e^(-x/beta))``."""
    from scipy import optimize

    x = np.asarray(maxima, dtype=float)
    if x.size < 2 or np.ptp(x) == 0:
        raise ValueError(f"a Gumbel fit needs >= 2 different maxima (got {x.tolist()})")
    centre = float(np.mean(x))
    y = x - centre
    spread = float(np.std(y))

    def equation(beta: float) -> float:
        w = np.exp(-(y - y.min()) / beta)
        return beta - float(np.mean(y)) + float(np.sum(y * w) / np.sum(w))

    beta = optimize.brentq(equation, 1e-3 * spread, 100.0 * spread, xtol=1e-14 * spread)
    mu = -beta * (math.log(float(np.mean(np.exp(-(y - y.min()) / beta)))) - y.min() / beta)
    return centre + mu, beta


def gumbel_quantile(mode: float, beta: float, probability: float) -> float:
    """``mu - beta ln(-ln p)``."""
    return mode - beta * math.log(-math.log(probability))


def seed_maxima(maxima: np.ndarray) -> dict[str, float]:
    """Gumbel mode and 90 % value of seed maxima, and their coefficient of variation."""
    mode, beta = gumbel_fit(maxima)
    x = np.asarray(maxima, dtype=float)
    return {
        "mode": mode,
        "beta": beta,
        "p90": gumbel_quantile(mode, beta, 0.9),
        "cov": float(np.std(x, ddof=1) / abs(np.mean(x))),
        "seeds": float(x.size),
    }


def extremes_summary(
    series: Mapping[str, np.ndarray], duration: float = THREE_HOURS, method: str = "weibull3"
) -> dict[str, Any]:
    """Summary columns of the per-step series: ``tension_mpm``, ``tension_mpm_min`` (slack
    side), ``stroke_mpm``, ``stroke_mpm_min`` and, for each ``fatigue_stress_<name>``, the
    largest MPM over the points ``riser_stress_mpm_<name>`` [Pa]; with the method, the KS
    distance of each fit (``<column>_ks``), ``extreme_duration`` [s]."""
    time = np.asarray(series["time"], dtype=float)
    out: dict[str, Any] = {"extreme_duration": duration}
    fits = []
    for name in ("tension", "stroke"):
        if name not in series:
            continue
        high = most_probable_maximum(time, series[name], duration, method)
        low = most_probable_minimum(time, series[name], duration, method)
        out[f"{name}_mpm"], out[f"{name}_mpm_ks"] = high.value, high.fit.ks
        out[f"{name}_mpm_min"], out[f"{name}_mpm_min_ks"] = low.value, low.fit.ks
        fits.append(high.fit.method)
    for key, stress in series.items():
        if key.startswith("fatigue_stress_"):
            extremes = [
                most_probable_maximum(time, column, duration, method) for column in stress.T
            ]
            worst = max(extremes, key=lambda e: e.value)
            suffix = key[len("fatigue_stress_") :]
            out[f"riser_stress_mpm_{suffix}"] = worst.value
            out[f"riser_stress_mpm_{suffix}_ks"] = worst.fit.ks
    out["extreme_method"] = fits[0] if fits else method
    return out
