"""NetCDF storage of a :class:`~tensim.physics.hydro.HydroDatabase` (xarray, h5netcdf engine).

Complex excitation is stored as two real variables (``excitation_re``, ``excitation_im``) so
the file is plain netCDF4, readable without tensim; every variable carries ``units`` and
``long_name`` attributes, and the file states the convention ``Re{X exp(+i w t)}``. Files
are written atomically (temporary file, then rename). ``mass_matrix`` and ``mean_drift`` are
optional variables: written when the database has them, None on loading a file without them
(files written before ``mean_drift`` existed load unchanged).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from tensim.errors import CaseError
from tensim.io.atomic import atomic_path
from tensim.physics.base import DOF_NAMES
from tensim.physics.hydro import HydroDatabase

FORMAT_VERSION = 1

_ATTRS: dict[str, tuple[str, str]] = {
    "omega": ("rad/s", "wave angular frequency"),
    "heading": ("rad", "wave heading, 0 = towards +x"),
    "added_mass": ("kg, kg m, kg m2", "added mass A(w) about the body origin"),
    "radiation_damping": ("N s/m, N s, N m s", "radiation damping B(w)"),
    "added_mass_infinite": ("kg, kg m, kg m2", "infinite-frequency added mass"),
    "excitation_re": ("N/m, N m/m", "wave excitation per unit amplitude, real part"),
    "excitation_im": ("N/m, N m/m", "wave excitation per unit amplitude, imaginary part"),
    "hydrostatic_stiffness": ("N/m, N, N m", "buoyancy restoring matrix (weight excluded)"),
    "centre_of_buoyancy": ("m", "centre of buoyancy, body frame"),
    "mass_matrix": ("kg, kg m, kg m2", "rigid-body mass matrix about the origin"),
    "mean_drift": ("N/m2, N m/m2", "mean wave drift force per unit wave amplitude squared"),
}

#: Variables a file may lack.
_OPTIONAL = ("mass_matrix", "mean_drift")


def save_database(db: HydroDatabase, path: Path) -> Path:
    """Write ``db`` to ``path`` (NetCDF4 via h5netcdf), atomically; returns the path."""
    import xarray as xr

    dofs = list(DOF_NAMES)
    data = {
        "added_mass": (("omega", "influenced_dof", "radiating_dof"), db.added_mass),
        "radiation_damping": (("omega", "influenced_dof", "radiating_dof"), db.radiation_damping),
        "added_mass_infinite": (("influenced_dof", "radiating_dof"), db.added_mass_infinite),
        "excitation_re": (("omega", "heading", "influenced_dof"), db.excitation.real),
        "excitation_im": (("omega", "heading", "influenced_dof"), db.excitation.imag),
        "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), db.hydrostatic_stiffness),
        "centre_of_buoyancy": (("xyz",), db.centre_of_buoyancy),
    }
    if db.mass_matrix is not None:
        data["mass_matrix"] = (("influenced_dof", "radiating_dof"), db.mass_matrix)
    if db.mean_drift is not None:
        data["mean_drift"] = (("omega", "heading", "influenced_dof"), db.mean_drift)
    ds = xr.Dataset(
        data,
        coords={
            "omega": db.omega,
            "heading": db.heading,
            "influenced_dof": dofs,
            "radiating_dof": dofs,
            "xyz": ["x", "y", "z"],
        },
        attrs={
            "tensim_hydro_format": FORMAT_VERSION,
            "convention": "complex amplitudes Re{X exp(+i omega t)}; excitation referred to "
            "the incident wave elevation at the body origin",
            "volume": db.volume,
            "rho": db.rho,
            "g": db.g,
            "water_depth": db.water_depth if math.isfinite(db.water_depth) else -1.0,
            "source": db.source,
        },
    )
    for name, (units, long_name) in _ATTRS.items():
        if name in ds:
            ds[name].attrs.update(units=units, long_name=long_name)
    path = Path(path)
    with atomic_path(path) as tmp:
        ds.to_netcdf(tmp, engine="h5netcdf")
    return path


def load_database(path: Path) -> HydroDatabase:
    """Read a database written by :func:`save_database`; bad files raise :class:`CaseError`.

    NetCDF-4 is HDF5: the variables are read with h5py directly (xarray's import alone costs
    0.35 s on every run).
    """
    path = Path(path)
    if not path.is_file():
        raise CaseError(f"{path}: hydrodynamic database not found")
    try:
        ds = _read_netcdf4(path)
    except (OSError, ValueError, KeyError) as exc:
        raise CaseError(f"{path}: not a readable NetCDF file ({exc})") from None
    if ds.attrs.get("tensim_hydro_format") != FORMAT_VERSION:
        raise CaseError(f"{path}: not a tensim hydrodynamic database (format {FORMAT_VERSION})")
    missing = [n for n in _ATTRS if n not in ds and n not in _OPTIONAL]
    if missing:
        raise CaseError(f"{path}: missing variables {missing}")
    depth = float(ds.attrs["water_depth"])
    try:
        return HydroDatabase(
            omega=ds["omega"].values.astype(float),
            added_mass=ds["added_mass"].values.astype(float),
            radiation_damping=ds["radiation_damping"].values.astype(float),
            added_mass_infinite=ds["added_mass_infinite"].values.astype(float),
            heading=ds["heading"].values.astype(float),
            excitation=ds["excitation_re"].values + 1j * ds["excitation_im"].values,
            hydrostatic_stiffness=ds["hydrostatic_stiffness"].values.astype(float),
            volume=float(ds.attrs["volume"]),
            centre_of_buoyancy=ds["centre_of_buoyancy"].values.astype(float),
            rho=float(ds.attrs["rho"]),
            g=float(ds.attrs["g"]),
            water_depth=math.inf if depth < 0 else depth,
            source=str(path),
            mass_matrix=_optional(ds, "mass_matrix"),
            mean_drift=_optional(ds, "mean_drift"),
        )
    except CaseError as exc:
        raise CaseError([f"{path}: {p}" for p in exc.problems]) from None


def _optional(ds: _Dataset, name: str) -> np.ndarray | None:
    """The float array of the optional variable ``name``, None when the file lacks it."""
    return ds[name].values.astype(float) if name in ds else None


class _Variable:
    """The ``.values`` of one NetCDF variable (the part of xarray's API used here)."""

    def __init__(self, values: np.ndarray) -> None:
        self.values = values


class _Dataset(dict):
    """Variables by name plus ``attrs``, read from a NetCDF-4/HDF5 file."""

    attrs: dict


def _read_netcdf4(path: Path) -> _Dataset:
    import h5py

    ds = _Dataset()
    with h5py.File(path, "r") as f:
        ds.attrs = {k: _attr(v) for k, v in f.attrs.items()}
        for name, item in f.items():
            if isinstance(item, h5py.Dataset):
                ds[name] = _Variable(np.asarray(item[()]))
    return ds


def _attr(value: object) -> object:
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.size == 1:
        return value.item()
    return value


def load_any(path: Path, rho: float, g: float, water_depth: float = math.inf) -> HydroDatabase:
    """A NetCDF database (``.nc``) or a WAMIT one given by its ``.1`` file."""
    from tensim.io.wamit import read_wamit

    path = Path(path)
    if path.suffix == ".nc":
        return load_database(path)
    if path.suffix == ".1":
        return read_wamit(path, rho, g, water_depth=water_depth)
    raise CaseError(
        f"platform.hydro_database: expected a .nc file or a WAMIT .1 file (got {path.name})"
    )


__all__ = ["save_database", "load_database", "load_any", "np"]
