"""Compiled (numba) RK4 kernels of the platform's Cummins equation.

The same equations as :func:`tensim.solver.platform.simulate_numpy` (see that module; the
excitation array passed in is :meth:`PlatformModel.wave_load`, first order plus the ramped
mean drift load), with
the radiation memory either as the state-space model or as the convolution of K(t) sampled
at half steps: at the stage time ``t_s = t_n + c dt`` (c = 0, 1/2, 1)

    mu(t_s) = dt sum_k w_k K(t_s - t_k) v_k  +  (c dt / 2) [K(c dt) v_n + K(0) v_s]

(trapezoidal rule over the accepted steps ``t_k <= t_n`` within the memory, then over the
partial step with the stage velocity ``v_s``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tensim.jit import compiled_entry, compiled_helper

if TYPE_CHECKING:
    from tensim.model.platform import PlatformModel


@compiled_helper
def _loads(x, v, fexc, ufl, stiffness, fconst, blin, bquad, pos, area, cd, mask, rho):
    """Sum of the non-radiation loads (6,) at one instant (:func:`_loads_into`; one
    allocation: the result)."""
    f = np.empty(6)
    _loads_into(x, v, fexc, ufl, stiffness, fconst, blin, bquad, pos, area, cd, mask, rho, f)
    return f


@compiled_helper
def _loads_into(x, v, fexc, ufl, stiffness, fconst, blin, bquad, pos, area, cd, mask, rho, f):
    """Sum of the non-radiation loads (6,) at one instant, written into ``f``.

    ``fexc + fconst - C x - B1 v - B2 |v| v`` plus the Morison drag of each hull element
    ``1/2 rho Cd A |u_rel| u_rel`` (per axis, speed from the masked components) with the
    relative velocity ``u_rel = u_fluid - (v_t + w x r)``; written on scalars.
    """
    for i in range(6):
        acc = fexc[i] + fconst[i]
        for j in range(6):
            acc -= stiffness[i, j] * x[j] + blin[i, j] * v[j] + bquad[i, j] * abs(v[j]) * v[j]
        f[i] = acc
    for e in range(pos.shape[0]):
        r0, r1, r2 = pos[e, 0], pos[e, 1], pos[e, 2]
        rel0 = ufl[e, 0] - (v[0] + v[4] * r2 - v[5] * r1)
        rel1 = ufl[e, 1] - (v[1] + v[5] * r0 - v[3] * r2)
        rel2 = ufl[e, 2] - (v[2] + v[3] * r1 - v[4] * r0)
        speed = np.sqrt(
            mask[e, 0] * rel0 * rel0 + mask[e, 1] * rel1 * rel1 + mask[e, 2] * rel2 * rel2
        )
        k = 0.5 * rho * speed
        fe0 = k * cd[e, 0] * area[e, 0] * rel0
        fe1 = k * cd[e, 1] * area[e, 1] * rel1
        fe2 = k * cd[e, 2] * area[e, 2] * rel2
        f[0] += fe0
        f[1] += fe1
        f[2] += fe2
        f[3] += r1 * fe2 - r2 * fe1
        f[4] += r2 * fe0 - r0 * fe2
        f[5] += r0 * fe1 - r1 * fe0


@compiled_entry
def _run_state_space(
    n,
    dt,
    x0,
    inv,
    stiffness,
    fconst,
    blin,
    bquad,
    fexc,
    ufl,
    pos,
    area,
    cd,
    mask,
    rho,
    ar,
    br,
    cr,
):
    nz = ar.shape[0]
    x = x0.copy()
    v = np.zeros(6)
    z = np.zeros(nz)
    out = np.empty((n + 1, 6))
    out[0] = x
    for k in range(n):
        kx = np.empty((4, 6))
        kv = np.empty((4, 6))
        kz = np.empty((4, nz))
        for s in range(4):
            c = 0.0 if s == 0 else (0.5 if s < 3 else 1.0)
            h = 2 * k + (0 if s == 0 else (1 if s < 3 else 2))
            if s == 0:
                xs, vs, zs = x, v, z
            else:
                xs = x + c * dt * kx[s - 1]
                vs = v + c * dt * kv[s - 1]
                zs = z + c * dt * kz[s - 1]
            f = (
                _loads(
                    xs,
                    vs,
                    fexc[h],
                    ufl[h],
                    stiffness,
                    fconst,
                    blin,
                    bquad,
                    pos,
                    area,
                    cd,
                    mask,
                    rho,
                )
                - cr @ zs
            )
            kx[s] = vs
            kv[s] = inv @ f
            kz[s] = ar @ zs + br @ vs
        x = x + dt / 6.0 * (kx[0] + 2.0 * kx[1] + 2.0 * kx[2] + kx[3])
        v = v + dt / 6.0 * (kv[0] + 2.0 * kv[1] + 2.0 * kv[2] + kv[3])
        z = z + dt / 6.0 * (kz[0] + 2.0 * kz[1] + 2.0 * kz[2] + kz[3])
        out[k + 1] = x
    return out


@compiled_helper
def _memory(kernel, history, n, lag_half, dt):
    """Trapezoidal sum over accepted steps: dt sum_k w_k K((n-k) dt + lag) v_k."""
    mu = np.zeros(6)
    nk = kernel.shape[0]
    k_min = max(0, n - (nk - 1 - lag_half) // 2)
    for k in range(k_min, n + 1):
        w = 0.5 if (k == 0 or k == n) else 1.0
        mu += w * (kernel[2 * (n - k) + lag_half] @ history[k])
    return dt * mu


@compiled_entry
def _run_convolution(
    n,
    dt,
    x0,
    inv,
    stiffness,
    fconst,
    blin,
    bquad,
    fexc,
    ufl,
    pos,
    area,
    cd,
    mask,
    rho,
    kernel,
):
    x = x0.copy()
    v = np.zeros(6)
    history = np.zeros((n + 1, 6))
    out = np.empty((n + 1, 6))
    out[0] = x
    for k in range(n):
        kx = np.empty((4, 6))
        kv = np.empty((4, 6))
        base_half = _memory(kernel, history, k, 1, dt)
        base_full = _memory(kernel, history, k, 2, dt)
        base_zero = _memory(kernel, history, k, 0, dt)
        for s in range(4):
            c = 0.0 if s == 0 else (0.5 if s < 3 else 1.0)
            h = 2 * k + (0 if s == 0 else (1 if s < 3 else 2))
            if s == 0:
                xs, vs = x, v
                mu = base_zero
            else:
                xs = x + c * dt * kx[s - 1]
                vs = v + c * dt * kv[s - 1]
                lag = 1 if s < 3 else 2
                base = base_half if s < 3 else base_full
                mu = base + 0.5 * c * dt * (kernel[lag] @ v + kernel[0] @ vs)
            f = (
                _loads(
                    xs,
                    vs,
                    fexc[h],
                    ufl[h],
                    stiffness,
                    fconst,
                    blin,
                    bquad,
                    pos,
                    area,
                    cd,
                    mask,
                    rho,
                )
                - mu
            )
            kx[s] = vs
            kv[s] = inv @ f
        x = x + dt / 6.0 * (kx[0] + 2.0 * kx[1] + 2.0 * kx[2] + kx[3])
        v = v + dt / 6.0 * (kv[0] + 2.0 * kv[1] + 2.0 * kv[2] + kv[3])
        history[k + 1] = v
        out[k + 1] = x
    return out


def _common(model: PlatformModel) -> tuple:
    d = model.drag
    return (
        model.n_steps,
        model.dt,
        model.initial_offset.astype(float),
        np.linalg.inv(model.inertia),
        model.stiffness,
        model.constant_force,
        model.linear_damping,
        model.quadratic_damping,
        np.ascontiguousarray(model.wave_load()),
        np.ascontiguousarray(model.fluid_velocity),
        d.positions.astype(float),
        d.areas.astype(float),
        d.cd.astype(float),
        d.speed_mask.astype(float),
        model.rho,
    )


def simulate_state_space(model: PlatformModel) -> np.ndarray:
    """Displacements (n+1, 6), state-space radiation."""
    ss = model.radiation
    return _run_state_space(*_common(model), ss.a, ss.b, ss.c)


def simulate_convolution(model: PlatformModel) -> np.ndarray:
    """Displacements (n+1, 6), radiation by convolution of K(t) (half-step samples)."""
    if model.kernel.shape[0] < 3:
        raise ValueError("the model was built without K(t) samples (radiation.method)")
    return _run_convolution(*_common(model), np.ascontiguousarray(model.kernel))
