"""Profile of the coupled step and of the start-up (``python bench/profile_step.py``).

Per part of the imex step (docs/theory.md#coupled-integrator): each compiled step helper is
called ``REPEAT`` times on the state of a running regular1 case (the state is restored
between calls where the helper advances it; the cost of the restore is measured alone and
subtracted), then the whole loop is timed and compared with the sum of the parts. The
reference scheme (``symplectic_euler``) is timed as a whole per step. The start-up part
times the stages of ``tensim run`` outside the loop. A benchmark, never a test.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

REPO = Path(__file__).resolve().parents[1]
REPEAT = 1000
TRIALS = 9
STATES = 10
_loop = njit(_nrt=False)


@njit(_nrt=False)
def _restore(st, saved):
    for k in range(6):
        st.x[k] = saved.x[k]
        st.v[k] = saved.v[k]
    for k in range(st.zr.size):
        st.zr[k] = saved.zr[k]
    for i in range(st.rx.size):
        st.rx[i] = saved.rx[i]
        st.rz[i] = saved.rz[i]
        st.vx[i] = saved.vx[i]
        st.vz[i] = saved.vz[i]
    for k in range(st.s_cyl.size):
        st.s_cyl[k] = saved.s_cyl[k]
        st.rate_cyl[k] = saved.rate_cyl[k]
        st.stuck_cyl[k] = saved.stuck_cyl[k]
        st.fric_cyl[k] = saved.fric_cyl[k]
    for k in range(st.scalar.size):
        st.scalar[k] = saved.scalar[k]


def _parts():
    """Compiled loops, one per part, each returning nothing (timed from Python)."""
    from tensim.physics.mooring import mooring_force_into
    from tensim.physics.riser import axial_forces_into, bending_forces_into
    from tensim.physics.riser_hydro import hydro_loads_into
    from tensim.solver import imex_kernel as k
    from tensim.solver.coupled_platform import platform_step
    from tensim.solver.imex_axial import implicit_axial_solve
    from tensim.solver.imex_riser import ring_update, slow_riser_loads
    from tensim.solver.loop_statistics import accumulate_statistics, end_tension_extremes
    from tensim.solver.loop_tables import interp_2d, interp_3d, modal_radiation_step
    from tensim.solver.platform_kernel import _loads_into

    njit = _loop  # as the loop itself: no reference counting (tensim/solver/imex_kernel.py)

    @njit
    def restore(n, st, saved):
        for _ in range(n):
            _restore(st, saved)

    @njit
    def axial(n, rs, st, wk):
        for _ in range(n):
            axial_forces_into(
                st.rx, st.rz, st.vx, st.vz, rs.rest_length, rs.axial_stiffness,
                rs.axial_damping, wk.fx, wk.fz, wk.tangent_x, wk.tangent_z, wk.length,
                wk.tension,
            )  # fmt: skip

    @njit
    def bending(n, rs, st, wk):
        for _ in range(n):
            bending_forces_into(
                wk.mx, wk.mz, st.vx, st.vz, rs.bend_stiffness, rs.bend_damping,
                0.5 * math.pi, 0.5 * math.pi, wk.gx, wk.gz, wk.theta, wk.theta_rate,
            )  # fmt: skip

    @njit
    def kinematics(n, rs, wk, t):
        for i in range(n):
            interp_3d(rs.fluid, (t + 1e-6 * i) / rs.load_dt, wk.kin)

    @njit
    def morison(n, rs, st, wk):
        for _ in range(n):
            hydro_loads_into(
                wk.mx, wk.mz, st.vx, st.vz, wk.kin, rs.diameter, rs.wet_length, rs.cd,
                rs.ca, rs.cdax, rs.rho, wk.gx, wk.gz,
            )  # fmt: skip

    @njit
    def slow(n, rs, st, wk, t, h):
        for _ in range(n):
            slow_riser_loads(rs, st, wk, t, h, 0.5 * math.pi)

    @njit
    def mooring(n, mo, st, wk):
        for _ in range(n):
            mooring_force_into(
                st.x, mo.fairleads, mo.anchors, mo.type_index, mo.knots_x, mo.knots_z,
                mo.coef_h, mo.coef_v, mo.bounds, wk.f_moor, wk.moor_t, wk.spline,
            )  # fmt: skip

    @njit
    def hull(n, pl, st, wk, t):
        for _ in range(n):
            hh = t / pl.half_dt
            interp_2d(pl.exc, hh, wk.fexc)
            interp_3d(pl.ufl, hh, wk.uhull)
            _loads_into(
                st.x, st.v, wk.fexc, wk.uhull, pl.stiffness, pl.fconst, pl.blin, pl.bquad,
                pl.pos, pl.area, pl.cd, pl.mask, pl.rho, wk.f_total,
            )  # fmt: skip

    @njit
    def radiation(n, pl, st, saved, wk, f):
        for _ in range(n):
            _restore(st, saved)
            modal_radiation_step(pl, st.zr, wk.zwork, st.v, f)

    @njit
    def platform(n, pl, mo, ten, st, saved, wk, t, h, tension):
        for _ in range(n):
            _restore(st, saved)
            platform_step(pl, mo, ten, st, wk, t, h, tension, 0.0)

    @njit
    def axial_solve(n, rs, st, wk, h):
        for _ in range(n):
            implicit_axial_solve(
                h, st.vx, st.vz, wk.tangent_x, wk.tangent_z, wk.length, wk.tension,
                rs.axial_spring, rs.axial_damping, rs.node_mass, rs.added_mass, wk.rhs_x,
                wk.rhs_z, 0.0, 0.0, wk.dvx, wk.dvz, wk.unit_x, wk.unit_z, wk.thomas, False,
                rs.bend_band, rs.bend_damping_band, rs.mass_coupling, h,
            )  # fmt: skip

    @njit
    def ring(n, rs, ten, st, saved, wk, h):
        for _ in range(n):
            _restore(st, saved)
            ring_update(st, wk, rs, ten, h, 0.0, 0.0, False, None, h)

    @njit
    def tensioner(n, step, win, pl, ten, st, saved, wk, out):
        for _ in range(n):
            _restore(st, saved)
            k._tensioner_state(step, win, pl, ten, st, wk, out, 0.0, False)

    @njit
    def statistics(n, step, win, rs, ten, st, wk, out):
        for _ in range(n):
            end_tension_extremes(out.stats, st.scalar, k.END_HISTORY, 6e6, 5e6, True)
            accumulate_statistics(
                out.stats, True, 6e6, -3.0, 6.3, wk.moor_t, 0.01, 0.01, 0.01,
                st.stuck_cyl, ten.active, ten.n_active,
            )  # fmt: skip
            k.state_turning_angles(st, wk, 0.5 * math.pi)
            k._stress_envelope(out.stats, rs, wk, 1.0)
            k._series(0, st, wk, rs, out)
            k._energy(out.stats, st, wk, rs, h=0.02)
            k._end_stop_events(out.stats, st, ten, out, 1.0)

    @njit
    def sample(n, st, wk, rs, ten, out):
        for _ in range(n):
            k.write_sample(0, st, wk, rs, ten, out, 6.3, 0.0, 0.0, 5e6)

    return locals()


def _time(function, *args) -> float:
    """Seconds per call of a compiled loop ``function(n, *args)``: best of ``TRIALS``
    (the least disturbed by other processes)."""
    function(10, *args)
    best = math.inf
    for _ in range(TRIALS):
        started = time.perf_counter()
        function(REPEAT, *args)
        best = min(best, (time.perf_counter() - started) / REPEAT)
    return best


def _part_times(p, step, win, pl, mo, rs, ten, st, wk, out, h) -> list[tuple[str, float]]:
    """Seconds per call of each part on the current state (restored between calls)."""
    saved = st._replace(**{name: getattr(st, name).copy() for name in st._fields})
    t = step * h
    restore = _time(p["restore"], st, saved)
    f = np.zeros(6)
    rows = [
        ("axial forces (state at t_n)", _time(p["axial"], rs, st, wk)),
        (
            "implicit solve (axial + bending, block-pentadiagonal, 2 rhs)",
            _time(p["axial_solve"], rs, st, wk, h),
        ),
        ("bending springs + dashpots", _time(p["bending"], rs, st, wk)),
        ("wave kinematics interpolation", _time(p["kinematics"], rs, wk, t)),
        ("Morison loads", _time(p["morison"], rs, st, wk)),
        ("mooring (8 lines, bicubic tables)", _time(p["mooring"], mo, st, wk)),
        ("hull loads (excitation, drag strips)", _time(p["hull"], pl, st, wk, t)),
        ("radiation ZOH step", _time(p["radiation"], pl, st, saved, wk, f) - restore),
    ]
    platform = _time(p["platform"], pl, mo, ten, st, saved, wk, t, h, 6.17e6) - restore
    rows.append(("platform step (all of the above 3 + Euler)", platform))
    ring = _time(p["ring"], rs, ten, st, saved, wk, h) - restore
    rows.append(("ring update (axial solve + Moreau step)", ring))
    tens = _time(p["tensioner"], step, win, pl, ten, st, saved, wk, out) - restore
    rows.append(("tensioner state (strokes, gas, events)", tens))
    stats = _time(p["statistics"], 0, win, rs, ten, st, wk, out)
    rows.append(("statistics, stress envelopes, energy, series", stats))
    sample = _time(p["sample"], st, wk, rs, ten, out) / win.stride
    rows.append((f"output sample (1 in {win.stride} steps)", sample))
    slow = _time(p["slow"], rs, st, wk, t, h)
    rows.append(("slow riser loads (bending+kinematics+Morison)", slow))
    _restore(st, saved)
    return rows


def profile_step(case_path: Path, overrides: list[str]) -> list[tuple[str, float]]:
    """(part, microseconds per step) of the imex step on ``case_path``."""
    import tensim
    from tensim.solver import imex_inputs as inputs
    from tensim.solver import imex_kernel
    from tensim.solver.coupled_model import build_coupled_model

    case = tensim.load_case(case_path, overrides)
    model = build_coupled_model(case)
    win = inputs.window(model)
    ten = inputs.tensioner_inputs(model)
    pl, mo = inputs.platform_inputs(model), inputs.mooring_inputs(model)
    rs = inputs.riser_inputs(model, model.probes)
    st, wk = inputs.initial_state(model, ten), inputs.workspace(model, ten.cyl_x.size)
    out = inputs.outputs(model, win, model.probes[0].size)
    # a state in the waves: run to 300 s
    n_warm = int(300.0 / model.dt)
    imex_kernel.run_imex(win, pl, mo, rs, ten, st, wk, out, 0, n_warm)
    n_run = int(200.0 / model.dt)
    chunk = 50
    whole = 0.0  # the sum over chunks of 1 s of the best of 5 runs of each chunk
    saved_run = st._replace(**{name: getattr(st, name).copy() for name in st._fields})
    for start in range(n_warm, n_warm + n_run, chunk):
        best = math.inf
        for _ in range(5):
            _restore(st, saved_run)
            started = time.perf_counter()
            imex_kernel.run_imex(win, pl, mo, rs, ten, st, wk, out, start, start + chunk)
            best = min(best, time.perf_counter() - started)
        whole += best / n_run
        saved_run = st._replace(**{name: getattr(st, name).copy() for name in st._fields})
    p = _parts()
    h = model.dt
    totals: dict[str, float] = {}
    step = n_warm + n_run
    for _ in range(STATES):  # parts averaged over states 1 s apart (stick and slip)
        imex_kernel.run_imex(win, pl, mo, rs, ten, st, wk, out, step, step + 50)
        step += 50
        imex_kernel._observe(step, win, pl, mo, rs, ten, st, wk, out)
        for name, value in _part_times(p, step, win, pl, mo, rs, ten, st, wk, out, h):
            totals[name] = totals.get(name, 0.0) + value / STATES
    rows = [*totals.items(), ("whole step (run_imex)", whole)]
    return [(name, 1e6 * value) for name, value in rows]


def profile_reference(case_path: Path, overrides: list[str]) -> float:
    """Microseconds per step of the reference kernel (symplectic_euler)."""
    import tensim

    reference = [*overrides, "solver.integrator=symplectic_euler"]
    warm = tensim.load_case(case_path, [*reference, "solver.duration=2", "output.transient=0"])
    tensim.run(warm)
    case = tensim.load_case(case_path, [*reference, "solver.duration=100", "output.transient=50"])
    result = tensim.run(case)
    return 1e6 * result.summary["wall_time"] / (100.0 / result.summary["solver_dt"])


def main() -> int:
    case = REPO / "cases" / "regular1.yaml"
    rows = profile_step(case, [])
    from tensim.model.time_step import IMEX_ACCURACY_STEP

    print(f"imex step on {case.name} (us per step of {1e3 * IMEX_ACCURACY_STEP:g} ms):")
    for name, us in rows:
        print(f"  {name:48s} {us:8.2f}")
    if "--reference" in sys.argv:
        print(f"reference step (symplectic_euler): {profile_reference(case, []):.2f} us")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
