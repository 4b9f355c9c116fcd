"""``tensim hydro CASE``: the Capytaine database of the case's hull, saved as NetCDF.

Output: ``platform.hydro_database`` when it names a ``.nc`` file (relative to the case
file), else ``<case folder>/<case name>.nc``. Progress is logged per frequency.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np

from tensim.case.load import load_case
from tensim.errors import CaseError
from tensim.io.hydro_db import save_database
from tensim.model.platform import hull_geometry
from tensim.physics.bem import BemSettings, run_bem
from tensim.physics.hull_hydrostatics import exact_hydrostatics

LOG = logging.getLogger(__name__)


def run_hydro(case_path: Path, overrides: list[str]) -> Path:
    """Run the BEM for ``case_path``'s ``platform.hull`` and write the database; its path."""
    case_path = Path(case_path)
    case = load_case(case_path, overrides)
    if case.platform is None or case.platform.hull is None:
        raise CaseError(f"{case_path}: platform.hull: required by 'tensim hydro'")
    hull = case.platform.hull
    geom = hull_geometry(hull)
    target = case.platform.hydro_database
    if target is not None and not target.endswith(".nc"):
        raise CaseError(
            f"{case_path}: platform.hydro_database: 'tensim hydro' writes NetCDF (.nc), "
            f"got {target}"
        )
    out = Path(target) if target else case_path.resolve().parent / f"{case.name}.nc"
    env = case.environment
    settings = BemSettings(
        omega=np.array(hull.bem.omega()),
        heading=np.sort(np.mod(np.radians(hull.bem.headings_deg), 2 * math.pi)),
        panel_size=hull.mesh.panel_size,
        lid=hull.mesh.lid,
        rho=env.water_density,
        g=env.gravity,
        water_depth=env.water_depth,
    )
    exact = exact_hydrostatics(geom)
    LOG.info(
        "hull: displacement %.0f m3 (%.0f t), waterplane %.1f m2",
        exact.volume,
        exact.volume * env.water_density / 1e3,
        exact.waterplane_area,
    )

    def progress(done: int, total: int) -> None:
        LOG.info("tensim hydro: frequency %d of %d", done, total)

    db = run_bem(geom, settings, progress)
    path = save_database(db, out)
    LOG.info("tensim hydro: wrote %s", path)
    return path
