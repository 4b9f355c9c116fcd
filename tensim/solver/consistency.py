"""Consistency of a validated case across its sections, checked before any run.

Each rule returns one line per problem naming the fields and their values; the rules and
their reasoning are in ``docs/reliability.md#consistency-rules``:

- the riser spans the water depth: wellhead + length + static stretch put its top below
  the tensioner connection by a gap the stroke range can bridge;
- the mooring lies on the seabed of the case's depth (``mooring.anchor_depth`` when stated,
  fairleads above the seabed, lines long enough to reach it);
- the hydrodynamic database exists and was computed for this depth (a finite-depth one at
  the case's depth; an infinite-depth one only where the case's waves are deep-water waves);
- the friction step of the implicit connection has a unique solution for the top node's
  mass and ``solver.dt`` (:func:`tensim.solver.stick_slip.connection_is_monotone`);
- the platform is stable in roll and pitch (metacentric heights GM_T, GM_L > 0).

The tensioner's pressure rating and operating point are checked where the operating point
is solved (:mod:`tensim.solver.operating_point`).
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np

from tensim.case.schema import Case
from tensim.errors import CaseError
from tensim.physics.bem import DEEP_WATER_RATIO
from tensim.physics.hull_mass import MassProperties
from tensim.physics.hydro import HydroDatabase
from tensim.physics.riser import RiserModel
from tensim.physics.tensioner import Tensioner

LOG = logging.getLogger(__name__)

#: A finite-depth database is accepted within this fraction of the case's water depth.
DATABASE_DEPTH_TOLERANCE = 0.005
#: Spectral density, relative to the peak, above which a component counts as a wave of the sea
#: state for the deep-water rule.
SIGNIFICANT_DENSITY = 1e-3
#: WAMIT output files needed beside the ``.1`` file.
WAMIT_SIBLINGS = (".3", ".hst")


def riser_span_problems(case: Case, tensioner: Tensioner, riser: RiserModel) -> list[str]:
    """The riser top must sit below the connection by a gap the stroke range can bridge.

    With the static gap ``rd0 = z_connection - z_top`` and the stroke law
    ``s = s0 + (rd - rd0)``, the gap is smallest at ``s = -stroke_limit``:
    ``rd_min = rd0 - (s0 + stroke_limit)``. Accepted: ``0 < rd_min <= 2 stroke_limit`` (the
    top never rises above the connection, and a full stroke spans what is left).
    """
    from tensim.solver.coupled_model import cached_riser_statics

    assert case.riser is not None and case.tensioner is not None
    env, section = case.environment, case.riser
    source = case.source
    tension = tensioner.n_cylinders * float(tensioner.gas_force(tensioner.operating_stroke))
    z_wellhead = -env.water_depth + section.wellhead_height
    weight = riser.total_submerged_weight
    if tension <= weight:
        return [
            f"{source}: tensioner.nominal_tension: the static tension {tension / 1e6:.4f} MN "
            f"cannot hold the riser's submerged weight {weight / 1e6:.4f} MN"
        ]
    try:
        _, z = cached_riser_statics(source, riser, tension, 0.0)
        stretch = float(z[-1] - riser.node_z[-1])
    except ValueError:  # no converged shape (e.g. a riser far too short): bound the stretch
        stretch = tension * section.length / float(riser.axial_stiffness.min())
    z_top = z_wellhead + section.length + stretch
    z_connection = case.tensioner.platform_connection[2]
    limit, s0 = tensioner.stroke_limit, tensioner.operating_stroke
    gap = z_connection - z_top
    smallest = gap - (s0 + limit)
    if 0.0 < smallest <= 2.0 * limit:
        return []
    where = "above" if gap < 0 else "below"
    return [
        f"{source}: riser.length: the riser does not span environment.water_depth with the "
        f"tensioner's stroke: wellhead at z = {z_wellhead:.2f} m (water_depth "
        f"{env.water_depth:g} m, riser.wellhead_height {section.wellhead_height:g} m) + length "
        f"{section.length:g} m + static stretch {stretch:.3f} m puts the top at "
        f"z = {z_top:.2f} m, {abs(gap):.2f} m {where} the connection "
        f"(tensioner.platform_connection z = {z_connection:g} m); with s0 = {s0:.3f} m and "
        f"stroke_limit {limit:g} m the gap must lie in ({s0 + limit:.2f}, "
        f"{s0 + 3.0 * limit:.2f}] m"
    ]


def mooring_seabed_problems(case: Case) -> list[str]:
    """Anchors on the seabed of ``environment.water_depth``, fairleads above, lines reaching."""
    mooring = case.mooring
    if mooring is None:
        return []
    depth = case.environment.water_depth
    source = case.source
    problems = []
    if mooring.anchor_depth is not None and abs(mooring.anchor_depth - depth) > 1e-6 * depth:
        problems.append(
            f"{source}: environment.water_depth: {depth:g} m, but the mooring's anchors are laid "
            f"out on the seabed at mooring.anchor_depth {mooring.anchor_depth:g} m"
        )
    for i, line in enumerate(mooring.lines):
        z = line.fairlead[2] if line.fairlead is not None else mooring.fairlead_z
        line_type = mooring.line_types.get(line.line_type)
        if z is None or line_type is None:
            continue
        height = depth + z
        length = sum(seg.length for seg in line_type.segments)
        if height <= 0.0:
            problems.append(
                f"{source}: mooring.lines.{i}: the fairlead at z = {z:g} m is not above the "
                f"seabed at environment.water_depth {depth:g} m"
            )
        elif length <= height:
            problems.append(
                f"{source}: mooring.line_types.{line.line_type}: {length:g} m of line cannot "
                f"reach the seabed {height:g} m below the fairlead of line {i + 1} "
                f"(environment.water_depth {depth:g} m)"
            )
    return problems


def database_problems(case: Case, db: HydroDatabase | None) -> list[str]:
    """The database was computed for this depth, or for deep water where the waves are deep."""
    if db is None:
        return []
    depth = case.environment.water_depth
    field = f"{case.source}: platform.hydro_database"
    if math.isfinite(db.water_depth):
        if abs(db.water_depth - depth) > DATABASE_DEPTH_TOLERANCE * depth:
            return [
                f"{field}: computed for a water depth of {db.water_depth:g} m, but "
                f"environment.water_depth is {depth:g} m (tolerance "
                f"{DATABASE_DEPTH_TOLERANCE:.1%}); recompute it with tensim hydro"
            ]
        return []
    period, what = longest_wave(case, db)
    wavelength = case.environment.gravity * period**2 / (2.0 * math.pi)
    if depth >= DEEP_WATER_RATIO * wavelength:
        return []
    return [
        f"{field}: computed for infinite depth, but {what} ({period:.1f} s, deep-water "
        f"wavelength {wavelength:.0f} m) is not a deep-water wave at environment.water_depth "
        f"{depth:g} m (needs a depth of at least {DEEP_WATER_RATIO:g} wavelength = "
        f"{DEEP_WATER_RATIO * wavelength:.0f} m); compute the database at this depth"
    ]


def longest_wave(case: Case, db: HydroDatabase) -> tuple[float, str]:
    """(period [s], description) of the longest wave the deep-water rule must cover.

    Regular waves: their period. A spectrum: the lowest frequency in ``[f_min, f_max]``
    whose density is at least :data:`SIGNIFICANT_DENSITY` of the peak's. Calm water: the
    database's longest period (the radiation problem).
    """
    waves = case.waves
    if waves is None or waves.kind == "none":
        return 2.0 * math.pi / float(np.min(db.omega)), "the database's longest period"
    if waves.kind in ("airy", "stokes2"):
        assert waves.period is not None
        return waves.period, "the regular wave"
    from tensim.model.waves import spectrum_of

    spectrum = spectrum_of(waves)
    f = np.linspace(waves.f_min, waves.f_max, 2001)
    density = np.asarray(spectrum.density(f))
    significant = f[density >= SIGNIFICANT_DENSITY * float(density.max())]
    return 1.0 / float(significant[0]), "the sea state's longest significant component"


def load_case_database(case: Case) -> tuple[HydroDatabase | None, list[str]]:
    """(database, problems): the file named by ``platform.hydro_database`` must exist."""
    from tensim.model.platform import load_platform_database

    platform = case.platform
    if platform is None:
        return None, []
    field = f"{case.source}: platform.hydro_database"
    if platform.hydro_database is None:
        return None, [f"{field}: required for a run (compute one with tensim hydro)"]
    path = Path(platform.hydro_database)
    needed = [path] + [path.with_suffix(ext) for ext in WAMIT_SIBLINGS if path.suffix == ".1"]
    missing = [p for p in needed if not p.is_file()]
    if missing:
        return None, [
            f"{field}: file not found (got {platform.hydro_database!r}; missing "
            f"{', '.join(str(p) for p in missing)})"
        ]
    env = case.environment
    try:
        db = load_platform_database(platform, env.water_density, env.gravity, env.water_depth)
    except CaseError as exc:
        return None, [f"{field}: {p}" for p in exc.problems]
    return db, []


def metacentric_problems(case: Case, db: HydroDatabase | None) -> list[str]:
    """GM_T and GM_L = (C_hydro - m g z_G) / (rho g V) must be positive."""
    platform = case.platform
    if db is None or platform is None:
        return []
    props, field = _mass_properties(case, db)
    if props is None:
        return []
    heights = metacentric_heights(db, props)
    problems = []
    for name, axis, gm in (("roll", "GM_T", heights[0]), ("pitch", "GM_L", heights[1])):
        if gm <= 0.0:
            problems.append(
                f"{case.source}: {field}: negative metacentric height in {name}: {axis} = "
                f"{gm:.3f} m (centre of gravity z = {props.centre_of_gravity[2]:g} m, mass "
                f"{props.mass:.6g} kg, displacement {db.volume:.6g} m3): the platform is unstable"
            )
    return problems


def metacentric_heights(db: HydroDatabase, props: MassProperties) -> tuple[float, float]:
    """(GM_T, GM_L) [m]: ``(C44 - m g z_G) / (rho g V)`` and the same with C55."""
    weight = props.weight_stiffness(db.g)
    displacement = db.rho * db.g * db.volume
    c = db.hydrostatic_stiffness + weight
    return float(c[3, 3] / displacement), float(c[4, 4] / displacement)


def _mass_properties(case: Case, db: HydroDatabase) -> tuple[MassProperties | None, str]:
    """Mass properties for the stability check and the field that sets them.

    A mass left to the balance is taken as the displaced mass ``rho V`` (an upper bound:
    the conservative choice for a centre of gravity above the origin).
    """
    assert case.platform is not None
    spec = case.platform.mass
    if spec is None:
        if db.mass_matrix is None:
            return None, ""
        return MassProperties.from_matrix(db.mass_matrix), "platform.hydro_database"
    if spec.matrix is not None:
        return MassProperties.from_matrix(np.array(spec.matrix)), "platform.mass.matrix"
    assert spec.radii_of_gyration is not None
    mass = spec.mass if spec.mass is not None else db.rho * db.volume
    props = MassProperties.from_radii(
        mass, np.array(spec.centre_of_gravity), np.array(spec.radii_of_gyration)
    )
    return props, "platform.mass.centre_of_gravity"


def friction_step_problems(case: Case, tensioner: Tensioner, riser: RiserModel) -> list[str]:
    """The slip equation of the friction step must have one root (monotone)."""
    from tensim.solver.stick_slip import connection_is_monotone

    assert case.riser is not None
    from tensim.model.time_step import coupled_time_step

    # the top node's own mass bounds the Delassus mass 1/w of the implicit step from below
    mass = float(riser.node_mass[-1])
    try:
        dt = coupled_time_step(case, riser, tensioner)
    except CaseError:  # a refused step is reported by the time-step rule
        return []
    if connection_is_monotone(tensioner, mass, dt):
        return []
    fs, fc = tensioner.static_friction, tensioner.coulomb_friction
    viscous = tensioner.viscous_coefficient if tensioner.viscous else 0.0
    slope = tensioner.n_active * ((fs - fc) / tensioner.stribeck_velocity - viscous)
    return [
        f"{case.source}: riser.top_mass: the tensioner friction step has no unique solution: "
        f"the top node's m/dt = {mass / dt:.4g} N s/m (riser.top_mass {case.riser.top_mass:g} "
        f"kg, top node {mass:.6g} kg in all; solver.dt {dt:g} s) must exceed the Stribeck "
        f"law's steepest fall n ((Fs - Fc)/vl - kv) = {slope:.4g} N s/m (tensioner.friction); "
        "raise riser.top_mass or lower solver.dt"
    ]
