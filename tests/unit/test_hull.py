"""Hull mesh, hydrostatics and mass properties (tensim.physics.hull)."""

from __future__ import annotations

import numpy as np
import pytest

from tensim.errors import CaseError
from tensim.physics.hull import HullGeometry, build_quarter_mesh, mirror_to_full
from tensim.physics.hull_hydrostatics import exact_hydrostatics, mesh_hydrostatics, panel_geometry
from tensim.physics.hull_mass import MassProperties, balanced_mass


def test_exact_hydrostatics_of_mss_semisub(mss_hull_parameters):
    """WAMIT's semisub: volume 50,710 m3 (.out), waterplane 973.14 m2 (.hst C33)."""
    h = exact_hydrostatics(HullGeometry(**mss_hull_parameters))
    assert h.volume == pytest.approx(50712.0, rel=2e-4)
    assert h.waterplane_area == pytest.approx(973.1387, rel=1e-5)


@pytest.mark.parametrize("shape", ["circular", "rounded_square"])
def test_mesh_hydrostatics_converge_to_exact(shape, mss_hull_parameters):
    params = dict(mss_hull_parameters)
    if shape == "rounded_square":
        params.update(
            column_length=16.0, column_width=15.0, column_corner_radius=3.0, pontoon_end_radius=0.0
        )
    geom = HullGeometry(**params)
    exact = exact_hydrostatics(geom)
    q = build_quarter_mesh(geom, 2.0)
    v, f = mirror_to_full(q.vertices, q.faces)
    mesh = mesh_hydrostatics(v, f)
    # area-preserving outlines: waterplane exact; volume and S22 to O(h^2) of the arcs
    assert mesh.waterplane_area == pytest.approx(exact.waterplane_area, rel=1e-9)
    assert mesh.volume == pytest.approx(exact.volume, rel=2e-3)
    assert mesh.centre_of_buoyancy[2] == pytest.approx(exact.centre_of_buoyancy[2], rel=2e-3)
    assert mesh.waterplane_inertia[1] == pytest.approx(exact.waterplane_inertia[1], rel=2e-3)
    # closed with the waterplane: sum n dA over the wetted hull = (0, 0, -S)
    _, normals, areas = panel_geometry(v, f)
    total = (normals * areas[:, None]).sum(axis=0)
    assert np.allclose(total, [0.0, 0.0, -exact.waterplane_area], atol=1e-6 * exact.volume)


def test_lid_covers_the_column_waterplanes_with_normals_down(mss_hull_parameters):
    geom = HullGeometry(**mss_hull_parameters)
    q = build_quarter_mesh(geom, 3.0)
    _, normals, areas = panel_geometry(q.lid_vertices, q.lid_faces)
    assert np.all(normals[:, 2] < -0.999)
    assert areas.sum() == pytest.approx(geom.column_area, rel=1e-9)
    assert np.allclose(q.lid_vertices[:, 2], 0.0)


def test_column_wider_than_pontoon_is_a_case_error(mss_hull_parameters):
    params = dict(
        mss_hull_parameters, column_width=19.0, column_length=19.0, column_corner_radius=9.5
    )
    with pytest.raises(CaseError, match="must fit on the pontoons"):
        HullGeometry(**params)


def test_mass_matrix_round_trip_and_parallel_axis():
    props = MassProperties.from_radii(5.0e7, np.array([1.0, -2.0, 3.0]), np.array([30.0, 32, 35]))
    back = MassProperties.from_matrix(props.matrix())
    assert back.mass == pytest.approx(props.mass)
    assert np.allclose(back.centre_of_gravity, props.centre_of_gravity)
    assert np.allclose(back.inertia_cog, props.inertia_cog, rtol=1e-12)
    # I_origin,xx = m (kx^2 + yg^2 + zg^2)
    assert props.matrix()[3, 3] == pytest.approx(5.0e7 * (900 + 4 + 9))


def test_mass_matrix_of_wamit_frc_gives_zg(reference_data):
    from tensim.io.wamit import read_wamit_frc

    matrix, xcg = read_wamit_frc(reference_data / "mss-semisub" / "semisub.frc")
    props = MassProperties.from_matrix(matrix)
    assert props.centre_of_gravity[2] == pytest.approx(xcg[2])


def test_balanced_mass():
    rho_g_v = 5.0e8
    assert balanced_mass(rho_g_v, 1.0e7, 9.80665, None) == pytest.approx(4.9e8 / 9.80665)
    with pytest.raises(CaseError, match="does not balance buoyancy"):
        balanced_mass(rho_g_v, 1.0e7, 9.80665, 5.0e8 / 9.80665)
