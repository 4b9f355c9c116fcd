"""Semi-submersible hull: geometry and panel mesh.

The hull is two parallel pontoons along x (plan: a rectangle whose four corners are rounded
with ``pontoon_end_radius``; ``width / 2`` gives semicircular ends) and four columns standing
on the pontoon centrelines (plan: a rectangle with rounded corners, or a circle). Body frame:
origin at the centre of the waterplane on the mean free surface, x along the pontoons, z up.

The panel mesh covers the wetted surface of the quadrant ``x >= 0, y >= 0`` only; the full
hull follows by reflection about the planes ``x = 0`` and ``y = 0`` (the BEM exploits this,
:mod:`tensim.physics.bem`). A lid (the interior waterplane of each column, at z = 0) removes
irregular frequencies. Column outlines are polygons rescaled so their area equals the exact
area of the outline (a 32-gon circle otherwise loses 0.64 % of its waterplane area).

Hydrostatics of the hull and of a mesh: :mod:`tensim.physics.hull_hydrostatics`; mass
properties: :mod:`tensim.physics.hull_mass`. All lengths in m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tensim.errors import CaseError

#: Smallest gap [m] between a column and the pontoon side for the O-grid of the pontoon top.
MIN_COLLAR_GAP = 0.05


@dataclass(frozen=True)
class HullGeometry:
    """Dimensions of a twin-pontoon, four-column semi-submersible [m].

    ``pontoon_spacing`` is the distance between the pontoon centrelines (y = +-spacing/2);
    columns stand at x = +-column_spacing_x/2 on those centrelines. ``column_length`` (x)
    and ``column_width`` (y) are the outer plan dimensions; a circular column has both equal
    to its diameter and ``column_corner_radius`` equal to its radius.
    """

    draft: float
    pontoon_length: float
    pontoon_width: float
    pontoon_height: float
    pontoon_spacing: float
    pontoon_end_radius: float
    column_length: float
    column_width: float
    column_corner_radius: float
    column_spacing_x: float

    def __post_init__(self) -> None:
        problems = self.problems()
        if problems:
            raise CaseError([f"platform.hull: {p}" for p in problems])

    def problems(self) -> list[str]:
        """Geometric inconsistencies, one message each (empty when the hull is valid)."""
        out = []
        if self.draft <= self.pontoon_height:
            out.append(
                f"draft must exceed the pontoon height (got {self.draft} m <= "
                f"{self.pontoon_height} m): the columns must pierce the surface"
            )
        if self.pontoon_spacing <= self.pontoon_width:
            out.append(
                f"pontoon_spacing must exceed the pontoon width (got {self.pontoon_spacing} m "
                f"<= {self.pontoon_width} m)"
            )
        if not 0.0 <= self.pontoon_end_radius <= self.pontoon_width / 2:
            out.append(
                f"pontoon end_radius must lie in [0, width/2 = {self.pontoon_width / 2} m] "
                f"(got {self.pontoon_end_radius} m)"
            )
        half_r = 0.5 * min(self.column_length, self.column_width)
        if not 0.0 <= self.column_corner_radius <= half_r + 1e-12:
            out.append(
                f"column corner_radius must lie in [0, {half_r} m] "
                f"(got {self.column_corner_radius} m)"
            )
        if self.column_width / 2 + MIN_COLLAR_GAP > self.pontoon_width / 2:
            out.append(
                f"columns ({self.column_width} m wide) must fit on the pontoons "
                f"({self.pontoon_width} m wide)"
            )
        x_end = self.pontoon_length / 2 - self.pontoon_end_radius
        xc = self.column_spacing_x / 2
        if xc - self.column_length / 2 - MIN_COLLAR_GAP < 0 or (
            xc + self.column_length / 2 + MIN_COLLAR_GAP > x_end
        ):
            out.append(
                f"columns at x = +-{xc} m ({self.column_length} m long) must stand on the "
                f"straight part of the pontoons (|x| <= {x_end} m) without touching x = 0"
            )
        return out

    @property
    def column_centre(self) -> tuple[float, float]:
        """Centre (x, y) of the column in the quadrant x, y >= 0 [m]."""
        return self.column_spacing_x / 2, self.pontoon_spacing / 2

    @property
    def column_area(self) -> float:
        """Plan area of one column [m2]: rectangle minus the corner cut-outs."""
        rc = self.column_corner_radius
        return self.column_length * self.column_width - (4.0 - math.pi) * rc * rc

    @property
    def pontoon_plan_area(self) -> float:
        """Plan area of one pontoon [m2]."""
        re = self.pontoon_end_radius
        return self.pontoon_length * self.pontoon_width - (4.0 - math.pi) * re * re


def rounded_rectangle_radius(
    phi: np.ndarray, half_x: float, half_y: float, rc: float
) -> np.ndarray:
    """Distance from the centre to a rounded rectangle along the ray at angle ``phi`` [m].

    Half-sizes ``half_x``, ``half_y`` and corner radius ``rc`` [m]; a circle is
    ``half_x = half_y = rc``.
    """
    c, s = np.abs(np.cos(phi)), np.abs(np.sin(phi))
    with np.errstate(divide="ignore"):
        t_side_x = np.where(c > 1e-15, half_x / np.maximum(c, 1e-300), np.inf)
        t_side_y = np.where(s > 1e-15, half_y / np.maximum(s, 1e-300), np.inf)
    t = np.minimum(t_side_x, t_side_y)
    # corner arc centred at (half_x - rc, half_y - rc): larger root of |t u - k| = rc
    kx, ky = half_x - rc, half_y - rc
    px, py = t * c, t * s
    in_corner = (px > kx + 1e-12) & (py > ky + 1e-12)
    b = c * kx + s * ky
    disc = np.maximum(b * b - (kx * kx + ky * ky - rc * rc), 0.0)
    return np.where(in_corner, b + np.sqrt(disc), t)


# ----------------------------------------------------------------------------------------
# panel mesh
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class QuarterMesh:
    """Panels of the quadrant x, y >= 0: vertices (n, 3) [m] and faces (3 or 4 indices)."""

    vertices: np.ndarray
    faces: list[list[int]] = field(default_factory=list)
    lid_vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    lid_faces: list[list[int]] = field(default_factory=list)

    @property
    def n_panels(self) -> int:
        """Number of hull panels in the quadrant (the lid excluded)."""
        return len(self.faces)


class _MeshBuilder:
    """Accumulates panels; each added patch is oriented along a given outward direction."""

    def __init__(self) -> None:
        self.vertices: list[np.ndarray] = []
        self.faces: list[list[int]] = []
        self._n = 0

    def add_grid(self, points: np.ndarray, outward: np.ndarray | None = None) -> None:
        """Add a structured grid ``points`` (nu, nv, 3) as quads (degenerate ones as triangles).

        ``outward`` (nu-1, nv-1, 3) or (3,): a direction the face normals must agree with.
        """
        nu, nv = points.shape[:2]
        base = self._n
        self.vertices.append(points.reshape(-1, 3))
        self._n += nu * nv
        idx = base + np.arange(nu * nv).reshape(nu, nv)
        flat = points.reshape(-1, 3)
        for i in range(nu - 1):
            for j in range(nv - 1):
                quad = [idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]]
                face = _drop_repeated(quad, flat, base)
                if len(face) < 3:
                    continue
                ref = outward if outward is None or outward.ndim == 1 else outward[i, j]
                self.faces.append(_oriented(face, flat, base, ref))

    def add_triangles(self, points: np.ndarray, tris: list[list[int]], outward: np.ndarray) -> None:
        """Add triangles over ``points`` (n, 3), oriented along ``outward`` (3,)."""
        base = self._n
        self.vertices.append(points)
        self._n += len(points)
        for tri in tris:
            self.faces.append(_oriented([base + k for k in tri], points, base, outward))

    def result(self) -> tuple[np.ndarray, list[list[int]]]:
        return np.concatenate(self.vertices), self.faces


def _drop_repeated(face: list[int], flat: np.ndarray, base: int) -> list[int]:
    out: list[int] = []
    for k in face:
        if not any(np.allclose(flat[k - base], flat[m - base], atol=1e-9) for m in out):
            out.append(int(k))
    return out


def _oriented(
    face: list[int], flat: np.ndarray, base: int, outward: np.ndarray | None
) -> list[int]:
    if outward is None:
        return face
    p = flat[np.asarray(face) - base]
    normal = (
        np.cross(p[2] - p[0], p[-1] - p[1])
        if len(face) == 4
        else np.cross(p[1] - p[0], p[2] - p[0])
    )
    return face if float(normal @ outward) >= 0.0 else face[::-1]


def _divisions(length: float, panel_size: float, minimum: int = 1) -> int:
    return max(minimum, int(math.ceil(length / panel_size - 1e-9)))


def _collar(geom: HullGeometry) -> tuple[float, float]:
    """Half-sizes (x, y) of the rectangle around a column meshed as an O-grid [m]."""
    xc, _ = geom.column_centre
    x_end = geom.pontoon_length / 2 - geom.pontoon_end_radius
    half_y = geom.pontoon_width / 2
    half_x = min(half_y, xc, x_end - xc)
    return half_x, half_y


def _collar_boundary(geom: HullGeometry, panel_size: float) -> np.ndarray:
    """Points (P, 2) on the collar rectangle, counter-clockwise, relative to the column centre."""
    hx, hy = _collar(geom)
    nx, ny = _divisions(2 * hx, panel_size, 4), _divisions(2 * hy, panel_size, 4)
    ys = np.linspace(-hy, hy, ny + 1)
    xs = np.linspace(hx, -hx, nx + 1)
    right = np.column_stack([np.full(ny, hx), ys[:-1]])
    top = np.column_stack([xs[:-1], np.full(nx, hy)])
    left = np.column_stack([np.full(ny, -hx), ys[::-1][:-1]])
    bottom = np.column_stack([xs[::-1][:-1], np.full(nx, -hy)])
    return np.concatenate([right, top, left, bottom])


def column_outline(geom: HullGeometry, panel_size: float) -> np.ndarray:
    """Column outline points (P, 2) relative to its centre, on the rays of the collar points.

    Radii are scaled so the polygon's area equals :attr:`HullGeometry.column_area`.
    """
    outer = _collar_boundary(geom, panel_size)
    phi = np.arctan2(outer[:, 1], outer[:, 0])
    r = rounded_rectangle_radius(
        phi, geom.column_length / 2, geom.column_width / 2, geom.column_corner_radius
    )
    pts = np.column_stack([r * np.cos(phi), r * np.sin(phi)])
    x, y = pts[:, 0], pts[:, 1]
    area = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    return pts * math.sqrt(geom.column_area / area)


def _pontoon_end_outline(geom: HullGeometry, panel_size: float) -> np.ndarray:
    """Plan points (K, 2) of the pontoon end, from (x_end, yc - w/2) to (x_end, yc + w/2)."""
    w, re = geom.pontoon_width, geom.pontoon_end_radius
    yc = geom.pontoon_spacing / 2
    x_end = geom.pontoon_length / 2 - re
    pts: list[np.ndarray] = []
    if re > 0:
        n_arc = _divisions(0.5 * math.pi * re, panel_size, 3)
        psi = np.linspace(-0.5 * math.pi, 0.0, n_arc + 1)
        pts.append(np.column_stack([x_end + re * np.cos(psi), yc - w / 2 + re + re * np.sin(psi)]))
    flat = w - 2 * re
    if flat > 1e-9:
        n_flat = _divisions(flat, panel_size)
        ys = np.linspace(yc - w / 2 + re, yc + w / 2 - re, n_flat + 1)
        pts.append(np.column_stack([np.full_like(ys, x_end + re), ys]))
    if re > 0:
        psi = np.linspace(0.0, 0.5 * math.pi, n_arc + 1)
        pts.append(np.column_stack([x_end + re * np.cos(psi), yc + w / 2 - re + re * np.sin(psi)]))
    out = np.concatenate(pts)
    keep = np.ones(len(out), dtype=bool)
    keep[1:] = np.linalg.norm(np.diff(out, axis=0), axis=1) > 1e-9
    out = out[keep]
    if re == 0.0:  # flat end: start and finish at the square corners
        out = np.concatenate([[[x_end, yc - w / 2]], out, [[x_end, yc + w / 2]]])
        keep = np.ones(len(out), dtype=bool)
        keep[1:] = np.linalg.norm(np.diff(out, axis=0), axis=1) > 1e-9
        out = out[keep]
    return out


def _extrude(plan: np.ndarray, z0: float, z1: float, nz: int) -> np.ndarray:
    zs = np.linspace(z0, z1, nz + 1)
    return np.stack(
        [np.column_stack([plan, np.full(len(plan), z)]) for z in zs], axis=1
    )  # (P, nz+1, 3)


def _pontoon_panels(builder: _MeshBuilder, geom: HullGeometry, panel_size: float) -> None:
    """Bottom, sides, end wall and end caps of the pontoon in the quadrant."""
    w, h, draft = geom.pontoon_width, geom.pontoon_height, geom.draft
    yc = geom.pontoon_spacing / 2
    z_bot, z_top = -draft, -draft + h
    x_end = geom.pontoon_length / 2 - geom.pontoon_end_radius
    nx = _divisions(x_end, panel_size)
    ny = _divisions(w, panel_size, 4)
    nz = _divisions(h, panel_size, 2)
    xs = np.linspace(0.0, x_end, nx + 1)
    ys = np.linspace(yc - w / 2, yc + w / 2, ny + 1)
    zs = np.linspace(z_bot, z_top, nz + 1)
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    builder.add_grid(np.stack([gx, gy, np.full_like(gx, z_bot)], -1), np.array([0.0, 0, -1]))
    for y, sign in ((yc - w / 2, -1.0), (yc + w / 2, 1.0)):
        gx, gz = np.meshgrid(xs, zs, indexing="ij")
        builder.add_grid(np.stack([gx, np.full_like(gx, y), gz], -1), np.array([0, sign, 0.0]))
    end = _pontoon_end_outline(geom, panel_size)
    wall = _extrude(end, z_bot, z_top, nz)
    centre = np.array([x_end, yc])
    radial = end - centre
    mid = 0.5 * (radial[1:] + radial[:-1])
    outward = np.repeat(np.column_stack([mid, np.zeros(len(mid))])[:, None, :], nz, axis=1)
    builder.add_grid(wall, outward)
    # end caps: strips between the line x = x_end and the end outline
    n_strip = _divisions(geom.pontoon_end_radius, panel_size)
    s = np.linspace(0.0, 1.0, n_strip + 1)
    foot = np.column_stack([np.full(len(end), x_end), end[:, 1]])
    cap = foot[:, None, :] + s[None, :, None] * (end - foot)[:, None, :]
    if geom.pontoon_end_radius > 0:
        for z, sign in ((z_bot, -1.0), (z_top, 1.0)):
            pts = np.concatenate([cap, np.full(cap.shape[:2] + (1,), z)], axis=-1)
            builder.add_grid(pts, np.array([0.0, 0.0, sign]))
    _pontoon_top_panels(builder, geom, panel_size, xs, ys, z_top)


def _pontoon_top_panels(
    builder: _MeshBuilder,
    geom: HullGeometry,
    panel_size: float,
    xs: np.ndarray,
    ys: np.ndarray,
    z_top: float,
) -> None:
    """Top of the pontoon around the column: two rectangles and an O-grid collar."""
    xc, yc = geom.column_centre
    hx, _ = _collar(geom)
    up = np.array([0.0, 0.0, 1.0])
    x_end = geom.pontoon_length / 2 - geom.pontoon_end_radius
    for x0, x1 in ((0.0, xc - hx), (xc + hx, x_end)):
        if x1 - x0 < 1e-9:
            continue
        gx, gy = np.meshgrid(
            np.linspace(x0, x1, _divisions(x1 - x0, panel_size) + 1), ys, indexing="ij"
        )
        builder.add_grid(np.stack([gx, gy, np.full_like(gx, z_top)], -1), up)
    outer = _collar_boundary(geom, panel_size)
    inner = column_outline(geom, panel_size)
    n_rad = _divisions(float(np.max(np.linalg.norm(outer - inner, axis=1))), panel_size)
    s = np.linspace(0.0, 1.0, n_rad + 1)
    ring = inner[:, None, :] + s[None, :, None] * (outer - inner)[:, None, :]
    ring = np.concatenate([ring, ring[:1]], axis=0) + np.array([xc, yc])
    pts = np.concatenate([ring, np.full(ring.shape[:2] + (1,), z_top)], axis=-1)
    builder.add_grid(pts, up)


def _column_panels(builder: _MeshBuilder, geom: HullGeometry, panel_size: float) -> np.ndarray:
    """Column wall from the pontoon top to the waterline; returns the outline (P, 2) [m]."""
    xc, yc = geom.column_centre
    outline = column_outline(geom, panel_size)
    closed = np.concatenate([outline, outline[:1]]) + np.array([xc, yc])
    z_top = -geom.draft + geom.pontoon_height
    nz = _divisions(-z_top, panel_size, 2)
    wall = _extrude(closed, z_top, 0.0, nz)
    mid = 0.5 * (closed[1:] + closed[:-1]) - np.array([xc, yc])
    outward = np.repeat(np.column_stack([mid, np.zeros(len(mid))])[:, None, :], nz, axis=1)
    builder.add_grid(wall, outward)
    return outline


def _column_lid(
    geom: HullGeometry, panel_size: float, outline: np.ndarray
) -> tuple[np.ndarray, list[list[int]]]:
    """Interior waterplane of the column at z = 0: rings of quads and a central fan."""
    xc, yc = geom.column_centre
    n_ring = _divisions(float(np.mean(np.linalg.norm(outline, axis=1))), panel_size, 2)
    builder = _MeshBuilder()
    s = np.linspace(1.0, 1.0 / n_ring, n_ring)
    closed = np.concatenate([outline, outline[:1]])
    rings = s[None, :, None] * closed[:, None, :] + np.array([xc, yc])
    down = np.array([0.0, 0.0, -1.0])
    builder.add_grid(np.concatenate([rings, np.zeros(rings.shape[:2] + (1,))], -1), down)
    inner = np.column_stack([outline / n_ring + np.array([xc, yc]), np.zeros(len(outline))])
    pts = np.concatenate([inner, [[xc, yc, 0.0]]])
    n = len(outline)
    tris = [[n, k, (k + 1) % n] for k in range(n)]
    builder.add_triangles(pts, tris, down)
    return builder.result()


def build_quarter_mesh(geom: HullGeometry, panel_size: float, lid: bool = True) -> QuarterMesh:
    """Panel mesh of the wetted hull in the quadrant x, y >= 0, with the column lid.

    ``panel_size`` [m] is the target panel edge length. Normals point out of the hull into
    the water (lid normals point down, into the hull's interior free surface).
    """
    if panel_size <= 0:
        raise CaseError(f"platform.hull.mesh.panel_size: must be > 0 (got {panel_size} m)")
    builder = _MeshBuilder()
    _pontoon_panels(builder, geom, panel_size)
    outline = _column_panels(builder, geom, panel_size)
    vertices, faces = builder.result()
    if lid:
        lid_vertices, lid_faces = _column_lid(geom, panel_size, outline)
    else:
        lid_vertices, lid_faces = np.zeros((0, 3)), []
    return QuarterMesh(vertices, faces, lid_vertices, lid_faces)


def mirror_to_full(
    vertices: np.ndarray, faces: list[list[int]]
) -> tuple[np.ndarray, list[list[int]]]:
    """The full mesh from a quadrant mesh: reflections about x = 0 and y = 0 (orientation kept)."""
    all_v, all_f = [vertices], [list(f) for f in faces]
    n = len(vertices)
    for k, (sx, sy) in enumerate(((-1, 1), (1, -1), (-1, -1)), start=1):
        all_v.append(vertices * np.array([sx, sy, 1.0]))
        flip = sx * sy < 0
        all_f.extend([[i + k * n for i in (f[::-1] if flip else f)] for f in faces])
    return np.concatenate(all_v), all_f
