"""The mooring system of a case: line types, fairleads and anchors, one force table per type.

Turns the validated ``mooring`` section into a :class:`~tensim.physics.mooring.MooringSystem`
(docs/theory.md#mooring). The MoorPy tables and pretension spans go through the on-disk cache
of :mod:`tensim.io.cache`, keyed by everything that determines them, the table format and the
MoorPy version included.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np

from tensim.case.mooring_schema import LineTypeSpec, MooringSection
from tensim.case.schema import Case
from tensim.errors import CaseError
from tensim.io.cache import cached_arrays, source_cache_dir
from tensim.physics.mooring import MooringSystem
from tensim.physics.mooring_line import LineSegment, LineType, span_for_tension
from tensim.physics.mooring_table import TABLE_FORMAT, FairleadForceTable, tabulate

LOG = logging.getLogger(__name__)


def _versioned(payload: dict[str, object]) -> dict[str, object]:
    """A cache payload with the table format and the MoorPy version added."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        moorpy_version = version("moorpy")
    except PackageNotFoundError:  # pragma: no cover - MoorPy is a dependency
        moorpy_version = "unknown"
    return {"format": TABLE_FORMAT, "moorpy": moorpy_version, **payload}


def mooring_of_case(case: Case) -> MooringSystem | None:
    """The case's mooring system (None without a ``mooring`` section), tables cached in
    :func:`tensim.io.cache.case_cache_dir` of the case file (or of the working folder when
    the case was not loaded from a file)."""
    if case.mooring is None:
        return None
    env = case.environment
    return build_mooring(
        case.mooring,
        env.water_depth,
        env.water_density,
        env.gravity,
        source_cache_dir(case.source),
    )


def load_or_tabulate(
    line_type: LineType,
    spans: np.ndarray,
    heights: np.ndarray,
    water_density: float,
    gravity: float,
    cache_dir: Path | None,
) -> FairleadForceTable:
    """:func:`tabulate`, through the on-disk cache of ``cache_dir`` (None: no cache)."""
    payload = {
        "kind": "fairlead_force_table",
        "line_type": line_type,
        "spans": np.asarray(spans, dtype=float),
        "heights": np.asarray(heights, dtype=float),
        "water_density": float(water_density),
        "gravity": float(gravity),
    }

    def compute() -> dict[str, np.ndarray]:
        table = tabulate(line_type, spans, heights, water_density, gravity)
        tx, tz, ch, cv = table.spline_arrays()
        return {
            "horizontal": table.horizontal,
            "vertical": table.vertical,
            "knots_x": tx,
            "knots_z": tz,
            "coefficients_h": ch,
            "coefficients_v": cv,
        }

    name = "".join(c if c.isalnum() or c in "-_" else "_" for c in line_type.name)
    arrays = cached_arrays(cache_dir, f"mooring-table-{name}", _versioned(payload), compute)
    names = ("knots_x", "knots_z", "coefficients_h", "coefficients_v")
    splines = tuple(arrays[k] for k in names) if all(k in arrays for k in names) else None
    return FairleadForceTable(
        line_type,
        np.array(spans, dtype=float),  # copies: the table freezes its arrays
        np.array(heights, dtype=float),
        np.array(arrays["horizontal"], dtype=float),
        np.array(arrays["vertical"], dtype=float),
        splines,
    )


def line_type_from_spec(
    name: str, spec: LineTypeSpec, water_density: float, gravity: float
) -> LineType:
    """A :class:`LineType` from a ``LineTypeSpec``; CaseError for a segment that floats."""
    segments = []
    for j, seg in enumerate(spec.segments):
        if seg.submerged_weight is not None:
            weight = seg.submerged_weight
        else:
            assert seg.material_density is not None  # the schema requires one of the two
            if seg.material_density <= water_density:
                raise CaseError(
                    f"mooring.line_types.{name}.segments.{j}.material_density: must exceed the "
                    f"water density {water_density} kg/m3; buoyant segments are not supported "
                    f"(got {seg.material_density} kg/m3)"
                )
            weight = seg.mass_per_length * gravity * (1.0 - water_density / seg.material_density)
        if weight >= seg.mass_per_length * gravity:
            raise CaseError(
                f"mooring.line_types.{name}.segments.{j}.submerged_weight: must be below the "
                f"weight in air {seg.mass_per_length * gravity:.6g} N/m (got {weight} N/m)"
            )
        segments.append(
            LineSegment(
                name=seg.name,
                length=seg.length,
                mass_per_length=seg.mass_per_length,
                submerged_weight=weight,
                axial_stiffness=seg.axial_stiffness,
                mbl=seg.mbl,
                diameter=seg.diameter,
                hydrodynamic_diameter=seg.hydrodynamic_diameter or seg.diameter,
            )
        )
    return LineType(name=name, segments=tuple(segments))


def _fairleads(section: MooringSection) -> np.ndarray:
    rows = []
    for line in section.lines:
        if line.fairlead is not None:
            rows.append(line.fairlead)
        else:
            azimuth = math.radians(line.azimuth_deg)
            radius = float(section.fairlead_radius)  # type: ignore[arg-type]
            rows.append(
                (radius * math.cos(azimuth), radius * math.sin(azimuth), section.fairlead_z)
            )
    return np.array(rows, dtype=float)


def _pretension_span(
    line_type: LineType,
    height: float,
    pretension: float,
    water_density: float,
    gravity: float,
    cache_dir: Path | None,
) -> float:
    payload = {
        "kind": "pretension_span",
        "line_type": line_type,
        "height": float(height),
        "pretension": float(pretension),
        "water_density": float(water_density),
        "gravity": float(gravity),
    }

    def compute() -> dict[str, np.ndarray]:
        try:
            span = span_for_tension(line_type, height, pretension, water_density, gravity)
        except ValueError as exc:
            raise CaseError(f"mooring.pretension: {exc}") from None
        return {"span": np.array([span])}

    arrays = cached_arrays(cache_dir, "mooring-span", _versioned(payload), compute)
    return float(arrays["span"][0])


def _anchors(
    section: MooringSection,
    fairleads: np.ndarray,
    line_types: dict[str, LineType],
    water_depth: float,
    water_density: float,
    gravity: float,
    cache_dir: Path | None,
) -> np.ndarray:
    anchors = np.empty((len(section.lines), 3))
    anchors[:, 2] = -water_depth
    spans: dict[tuple[str, float], float] = {}
    for i, line in enumerate(section.lines):
        direction = np.array(
            [math.cos(math.radians(line.azimuth_deg)), math.sin(math.radians(line.azimuth_deg))]
        )
        if line.anchor is not None:
            anchors[i, :2] = line.anchor
        elif section.anchor_radius is not None:
            anchors[i, :2] = section.anchor_radius * direction
        else:
            height = float(fairleads[i, 2] + water_depth)
            key = (line.line_type, height)
            if key not in spans:
                spans[key] = _pretension_span(
                    line_types[line.line_type],
                    height,
                    float(section.pretension),  # type: ignore[arg-type]
                    water_density,
                    gravity,
                    cache_dir,
                )
            anchors[i, :2] = fairleads[i, :2] + spans[key] * direction
        if np.hypot(*(anchors[i, :2] - fairleads[i, :2])) <= 0.0:
            raise CaseError(f"mooring.lines.{i}.anchor: anchor directly below its fairlead")
    return anchors


def build_mooring(
    section: MooringSection,
    water_depth: float,
    water_density: float,
    gravity: float,
    cache_dir: Path | None,
) -> MooringSystem:
    """The mooring system of a case: fairleads, anchors and one table per line type.

    Args:
        section: the validated ``mooring`` case section (SI).
        water_depth: [m]; the anchors lie on the seabed at ``z = -water_depth``.
        water_density: [kg/m3]; gravity: [m/s2].
        cache_dir: folder of the table cache (None: no cache, everything is recomputed).

    Raises CaseError for input that only the environment shows to be wrong (a fairlead
    below the seabed, a segment that floats, an unreachable pretension).
    """
    line_types = {
        name: line_type_from_spec(name, spec, water_density, gravity)
        for name, spec in section.line_types.items()
    }
    fairleads = _fairleads(section)
    for i, z in enumerate(fairleads[:, 2]):
        if not -water_depth < z < 0.0:
            raise CaseError(
                f"mooring.lines.{i}.fairlead: z must lie between the seabed "
                f"(-{water_depth} m) and the surface (got {z} m)"
            )
    anchors = _anchors(
        section, fairleads, line_types, water_depth, water_density, gravity, cache_dir
    )
    used = sorted({line.line_type for line in section.lines})
    type_index = np.array([used.index(line.line_type) for line in section.lines], dtype=np.int64)
    spans = np.hypot(*(anchors[:, :2] - fairleads[:, :2]).T)
    heights = fairleads[:, 2] - anchors[:, 2]
    grid = section.table
    tables = []
    for k, name in enumerate(used):
        mine = type_index == k
        span_grid = np.linspace(
            max(spans[mine].min() - grid.horizontal_margin, 1.0),
            spans[mine].max() + grid.horizontal_margin,
            grid.span_points,
        )
        height_grid = np.linspace(
            max(heights[mine].min() - grid.vertical_margin, 1.0),
            heights[mine].max() + grid.vertical_margin,
            grid.height_points,
        )
        tables.append(
            load_or_tabulate(
                line_types[name], span_grid, height_grid, water_density, gravity, cache_dir
            )
        )
    system = MooringSystem(fairleads, anchors, type_index, tuple(tables))
    LOG.info(
        "mooring: %d lines, spans %.2f-%.2f m, fairlead tensions at zero offset %.4g-%.4g N",
        system.n_lines,
        spans.min(),
        spans.max(),
        system.fairlead_tensions(np.zeros(6)).min(),
        system.fairlead_tensions(np.zeros(6)).max(),
    )
    return system
