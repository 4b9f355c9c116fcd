"""The riser's internal fluid after release: a rigid column draining out of the LMRP
(docs/theory.md#mud-column).

State: mud length ``h_m`` [m] above a seawater length ``h_s`` [m] that has entered from the
exit (the column ``h = h_m + h_s`` reaches from the exit at the bottom node, depth ``D``, to
the free level), and the column's velocity ``w`` [m/s, up]. With ``A`` the bore area, ``d``
the bore diameter, ``u_0`` the pipe's velocity at the exit and ``w_r = w - u`` the velocity
relative to the pipe::

    m dw/dt = A [rho_w g D - g (rho_m h_m + rho_w h_s)] - F_wall - F_exit - F_in
    m = A (rho_m h_m + rho_w h_s),   dh/dt = w - u_0
    F_wall = sum over the wetted pipe lengths l_i: f_D/8 rho |w_r,i| w_r,i pi d l_i
    F_exit = -K rho_m w_r,0^2 A / 2      (outflow, w_r,0 < 0: the exit loss holds the column)
    F_in  = rho_w A w_r,0 w              (inflow of sea water at rest, w_r,0 > 0)

The exiting fluid leaves at the column's velocity (no thrust). Wall friction and the exit
loss act on the pipe with the opposite sign. The Darcy factor is constant or from Churchill's
correlation (smooth pipe, all regimes) at ``Re = rho |w_r| d / mu_p``. Frictionless and
without exit loss from a fixed pipe full to the top (``h_0 = L``, ``D = L``) the energy
integral is ``w^2 / 2 = g [(L - h) - h_eq ln(L / h)]``, ``h_eq = rho_w D / rho_m``.
The ``*_raw`` functions take floats only and compile with numba.
"""

from __future__ import annotations

import math

from numba.extending import register_jitable


@register_jitable
def darcy_factor_raw(reynolds, constant):
    """Darcy friction factor [-]: ``constant`` if >= 0, else Churchill (1977), smooth pipe:
    ``8 [(8/Re)^12 + (A + B)^-1.5]^(1/12)``, ``A = (2.457 ln(1 / (7/Re)^0.9))^16``,
    ``B = (37530/Re)^16``; 64/Re laminar, Blasius-like turbulent."""
    if constant >= 0.0:
        return constant
    if reynolds <= 1e-12:
        return 0.0
    a = (2.457 * math.log(1.0 / (7.0 / reynolds) ** 0.9)) ** 16
    b = (37530.0 / reynolds) ** 16
    return 8.0 * ((8.0 / reynolds) ** 12 + (a + b) ** -1.5) ** (1.0 / 12.0)


@register_jitable
def wall_force_raw(w_rel, rho, diameter, length, viscosity, constant):
    """Wall friction on a column length [N] against the relative velocity w_rel [m/s]:
    ``-f_D/8 rho |w_r| w_r pi d l`` (on the column; the pipe takes the opposite)."""
    reynolds = rho * abs(w_rel) * diameter / viscosity
    f = darcy_factor_raw(reynolds, constant)
    return -f / 8.0 * rho * abs(w_rel) * w_rel * math.pi * diameter * length


@register_jitable
def exit_force_raw(w_rel, rho, area, k_exit):
    """Exit-loss force on the column [N, up]: ``K rho w_r^2 A / 2`` for outflow (w_r < 0)."""
    if w_rel >= 0.0:
        return 0.0
    return 0.5 * k_exit * rho * w_rel * w_rel * area


@register_jitable
def inflow_force_raw(w_rel, w, rho_w, area):
    """Momentum of sea water entering at rest [N]: ``-rho_w A w_r w`` for inflow (w_r > 0)."""
    if w_rel <= 0.0:
        return 0.0
    return -rho_w * area * w_rel * w


@register_jitable
def column_mass_raw(area, rho_m, h_m, rho_w, h_s):
    """Mass of the column [kg]: ``A (rho_m h_m + rho_w h_s)``."""
    return area * (rho_m * h_m + rho_w * h_s)


@register_jitable
def column_drive_raw(area, g, rho_w, depth, rho_m, h_m, h_s):
    """Net pressure and gravity force on the column [N, up]:
    ``A [rho_w g D - g (rho_m h_m + rho_w h_s)]`` (free level at atmospheric pressure)."""
    return area * (rho_w * g * depth - g * (rho_m * h_m + rho_w * h_s))


@register_jitable
def column_lengths_raw(h_m, h_s, dh):
    """(mud, sea water) lengths [m] after the column length changes by dh [m]: outflow
    (dh < 0) takes the sea water first, then mud; inflow (dh > 0) adds sea water."""
    if dh >= 0.0:
        return h_m, h_s + dh
    take = min(h_s, -dh)
    h_s -= take
    return max(h_m - (-dh - take), 0.0), h_s


def drain_speed(h, length, depth, rho_m, rho_w, g):
    """Outflow speed [m/s] of the frictionless column from a fixed pipe full to ``length``
    [m] at column length h [m], exit depth ``depth`` [m]: ``w^2/2 = g[(L - h) - h_eq ln(L/h)]``."""
    h_eq = rho_w * depth / rho_m
    value = 2.0 * g * ((length - h) - h_eq * math.log(length / h))
    return math.sqrt(max(value, 0.0))


def first_stop(length, depth, rho_m, rho_w):
    """Column length [m] where the frictionless column first stops (below ``h_eq``):
    root of ``(L - h) = h_eq ln(L/h)`` on (0, h_eq), by bisection."""
    h_eq = rho_w * depth / rho_m
    lo, hi = 1e-9 * length, h_eq
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (length - mid) - h_eq * math.log(length / mid) > 0.0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


@register_jitable
def column_energy_raw(area, g, rho_w, rho_m, z_exit, h_m, h_s, w):
    """Kinetic plus potential energy of the column [J]
    (docs/theory.md#energy-balance-of-the-release):
    ``1/2 m w^2 + g A [rho_w (z_e h_s + h_s^2/2) + rho_m ((z_e + h_s) h_m + h_m^2/2)]``, sea
    water of length h_s [m] above the exit at height z_e [m], mud of length h_m above it."""
    mass = column_mass_raw(area, rho_m, h_m, rho_w, h_s)
    potential = rho_w * (z_exit * h_s + 0.5 * h_s * h_s)
    potential += rho_m * ((z_exit + h_s) * h_m + 0.5 * h_m * h_m)
    return 0.5 * mass * w * w + g * area * potential
