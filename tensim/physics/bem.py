"""Capytaine runs: the hydrodynamic database of a hull mesh (docs/theory.md#hydrodynamic-database).

The quadrant mesh of :mod:`tensim.physics.hull` is given to Capytaine as a mesh with two
reflection symmetries (planes y = 0 and x = 0), so each frequency solves four problems of a
quarter of the panels. Capytaine's complex amplitudes use ``exp(-i w t)``; they are
conjugated into tensim's ``exp(+i w t)`` (:mod:`tensim.physics.hydro`). Tested with
Capytaine 3.0. Capytaine is imported only when a run is made.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from tensim.physics.hull import HullGeometry, build_quarter_mesh, mirror_to_full
from tensim.physics.hull_hydrostatics import mesh_hydrostatics
from tensim.physics.hydro import HydroDatabase

LOG = logging.getLogger(__name__)

_CAPYTAINE_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")

#: Depth-to-wavelength ratio above which the deep-water Green function is used (the
#: deep-water dispersion relation is then exact to 0.2 %: tanh(2 pi 0.5) = 0.996).
DEEP_WATER_RATIO = 0.5


@dataclass(frozen=True)
class BemSettings:
    """Frequency grid [rad/s], headings [rad], panel size [m], lid, water properties."""

    omega: np.ndarray
    heading: np.ndarray
    panel_size: float
    lid: bool = True
    rho: float = 1025.0
    g: float = 9.80665
    water_depth: float = math.inf


def _capytaine_body(geom: HullGeometry, settings: BemSettings):
    import capytaine as cpt

    quarter = build_quarter_mesh(geom, settings.panel_size, lid=settings.lid)
    mesh = cpt.ReflectionSymmetricMesh(
        cpt.ReflectionSymmetricMesh(cpt.Mesh(quarter.vertices, quarter.faces), plane="xOz"),
        plane="yOz",
    )
    lid_mesh = None
    if settings.lid:
        lid_quarter = cpt.Mesh(quarter.lid_vertices, quarter.lid_faces)
        lid_mesh = cpt.ReflectionSymmetricMesh(
            cpt.ReflectionSymmetricMesh(lid_quarter, plane="xOz"), plane="yOz"
        )
    dofs = cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0))
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh, dofs=dofs, name="hull")
    return body, quarter


def bem_depth(settings: BemSettings) -> float:
    """Water depth given to Capytaine: ``inf`` when deep for the longest wave [m]."""
    if not math.isfinite(settings.water_depth):
        return math.inf
    longest = 2 * np.pi * settings.g / float(np.min(settings.omega)) ** 2
    return math.inf if settings.water_depth > DEEP_WATER_RATIO * longest else settings.water_depth


def run_bem(
    geom: HullGeometry,
    settings: BemSettings,
    progress: Callable[[int, int], None] | None = None,
) -> HydroDatabase:
    """Radiation and diffraction of the hull for every frequency and heading.

    Returns the dimensional database with the infinite-frequency added mass (Capytaine's
    ``omega = inf`` radiation problems) and the mesh hydrostatics (buoyancy only).
    ``progress(done, total)`` is called after each frequency.
    """
    import capytaine as cpt
    import xarray as xr

    body, quarter = _capytaine_body(geom, settings)
    depth = bem_depth(settings)
    LOG.info(
        "BEM: %d hull + %d lid panels per quadrant, %d frequencies, %d headings, depth %s m",
        quarter.n_panels,
        len(quarter.lid_faces),
        settings.omega.size,
        settings.heading.size,
        depth,
    )
    solver = cpt.BEMSolver()
    omega = np.sort(np.asarray(settings.omega, dtype=float))
    coords = {"rho": settings.rho, "g": settings.g, "water_depth": depth}
    start = time.perf_counter()
    parts = []
    for k, w in enumerate(omega):
        problem = xr.Dataset(
            coords={
                "omega": [w],
                "wave_direction": list(settings.heading),
                "radiating_dof": list(body.dofs),
                **coords,
            }
        )
        parts.append(solver.fill_dataset(problem, body, hydrostatics=False, progress_bar=False))
        if progress is not None:
            progress(k + 1, omega.size)
        LOG.debug("BEM: period %.2f s done (%.1f s)", 2 * np.pi / w, time.perf_counter() - start)
    ds = xr.concat(parts, dim="omega")
    inf_problem = xr.Dataset(
        coords={
            "omega": [np.inf],
            "radiating_dof": list(body.dofs),
            **coords,
        }
    )
    ds_inf = solver.fill_dataset(inf_problem, body, hydrostatics=False, progress_bar=False)
    LOG.info("BEM: done in %.1f s", time.perf_counter() - start)
    return _database(ds, ds_inf, quarter, settings, depth)


def _database(ds, ds_inf, quarter, settings: BemSettings, depth: float) -> HydroDatabase:
    order = {"influenced_dof": list(_CAPYTAINE_DOFS), "radiating_dof": list(_CAPYTAINE_DOFS)}
    added = ds["added_mass"].sel(**order).transpose("omega", "influenced_dof", "radiating_dof")
    damping = (
        ds["radiation_damping"].sel(**order).transpose("omega", "influenced_dof", "radiating_dof")
    )
    a_inf = (
        ds_inf["added_mass"].sel(**order).isel(omega=0).transpose("influenced_dof", "radiating_dof")
    )
    exc = (
        ds["excitation_force"]
        .sel(influenced_dof=list(_CAPYTAINE_DOFS))
        .transpose("omega", "wave_direction", "influenced_dof")
    )
    heading = np.asarray(ds["wave_direction"].values, dtype=float)
    vertices, faces = mirror_to_full(quarter.vertices, quarter.faces)
    hydrostatics = mesh_hydrostatics(vertices, faces)
    return HydroDatabase(
        omega=np.asarray(ds["omega"].values, dtype=float),
        added_mass=np.asarray(added.values, dtype=float),
        radiation_damping=np.asarray(damping.values, dtype=float),
        added_mass_infinite=np.asarray(a_inf.values, dtype=float),
        heading=heading,
        excitation=np.conj(np.asarray(exc.values, dtype=complex)),  # exp(-iwt) -> exp(+iwt)
        hydrostatic_stiffness=hydrostatics.stiffness(settings.rho, settings.g),
        volume=hydrostatics.volume,
        centre_of_buoyancy=hydrostatics.centre_of_buoyancy,
        rho=settings.rho,
        g=settings.g,
        water_depth=depth,
        source=f"capytaine {_capytaine_version()}, {quarter.n_panels * 4} panels",
    )


def _capytaine_version() -> str:
    import capytaine

    return str(capytaine.__version__)


__all__ = ["BemSettings", "run_bem", "bem_depth"]
