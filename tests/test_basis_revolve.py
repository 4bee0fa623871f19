"""Revolving the section and its modes to 3D."""

import numpy as np
import pytest

from femodal.basis.revolve import (
    boundary_nodes,
    member_displacements,
    member_list,
    mode_displacement,
    revolved_points,
    revolved_wedge18,
    revolved_wedges,
    ring_angles,
    ring_surface,
)
from femodal.errors import InputError


def test_points_lie_on_their_circles(example_basis):
    theta = np.linspace(0, 2 * np.pi, 7, endpoint=False)
    p = revolved_points(example_basis.nodes, theta).reshape(7, -1, 3)
    np.testing.assert_allclose(
        np.hypot(p[..., 0], p[..., 1]), np.broadcast_to(example_basis.nodes[:, 0], p.shape[:2])
    )


def test_displacement_at_theta_zero_is_the_basis_shape(example_basis):
    b = example_basis
    i = b.index("(4,0)")
    u = mode_displacement(b, i, [0.0], "S")  # x = r, y = theta, z = axle at theta = 0
    U = b.shapes[i]
    np.testing.assert_allclose(u[:, 0], U[:, 0])
    np.testing.assert_allclose(u[:, 1], 0.0, atol=1e-15)
    np.testing.assert_allclose(u[:, 2], U[:, 2])
    a = mode_displacement(b, i, [np.pi / 8], "A")  # A member = S turned by pi / (2 n)
    np.testing.assert_allclose(np.hypot(a[:, 0], a[:, 1]), np.abs(U[:, 0]), atol=1e-12)


def test_torsional_n0_mode_is_circumferential_everywhere(example_basis):
    b = example_basis
    i = b.index("(0,c)")
    theta = np.array([0.0, 1.0, 2.5])
    u = mode_displacement(b, i, theta, "S").reshape(3, -1, 3)
    radial = u[..., 0] * np.cos(theta)[:, None] + u[..., 1] * np.sin(theta)[:, None]
    assert np.abs(radial).max() < 1e-3 * np.abs(u).max()
    with pytest.raises(InputError, match="no A member"):
        mode_displacement(b, i, theta, "A")


def test_members_and_boundary(example_basis):
    members = member_list(example_basis)
    assert len(members) == int(np.sum(example_basis.multiplicity))
    nodes = boundary_nodes(example_basis.triangles)
    assert example_basis.contact_node in nodes
    assert len(boundary_nodes(example_basis.triangles, 10)) == 10


def test_wedges_close_the_ring(example_basis):
    cells = revolved_wedges(example_basis.triangles, len(example_basis.nodes), 4)
    assert cells.shape == (4 * len(example_basis.triangles), 6)
    assert cells.max() < 4 * len(example_basis.nodes)


def test_one_angle_row_of_all_members_is_each_modes_displacement(example_basis):
    """member_displacements (one row, every member: what the EXUDYN export streams) equals
    mode_displacement column by column, at an angle where every cos / sin is non-trivial."""
    b = example_basis
    members = member_list(b)[:25]
    row = member_displacements(b, members, 0.7)
    assert row.shape == (len(b.nodes), 3, len(members))
    for k, (i, m) in enumerate(members):
        np.testing.assert_array_equal(row[:, :, k], mode_displacement(b, i, [0.7], m))


def test_18_node_ring_numbering(example_basis):
    """Node rho * n_nodes + j is section node j at theta_rho = pi rho / n_theta; wedge (e, k) sits
    on rows 2k, 2k + 1, 2k + 2 (the last sector closes on row 0)."""
    b, n_theta = example_basis, 5
    n = len(b.nodes)
    points, cells = revolved_wedge18(b.nodes, b.triangles, n_theta)
    assert points.shape == (2 * n_theta * n, 3) and cells.shape == (n_theta * len(b.triangles), 18)
    theta = ring_angles(n_theta)
    np.testing.assert_allclose(theta[1], np.pi / n_theta)
    rho, j = np.divmod(np.arange(len(points)), n)
    np.testing.assert_allclose(points[:, 0], b.nodes[j, 0] * np.cos(theta[rho]), atol=1e-15)
    np.testing.assert_allclose(points[:, 2], b.nodes[j, 1])
    rows = cells // n
    last = np.arange(len(cells)) >= (n_theta - 1) * len(b.triangles)
    np.testing.assert_array_equal(rows[:, 6:12], rows[:, :6] + 1)
    np.testing.assert_array_equal(rows[~last, 12:], rows[~last, :6] + 2)
    assert np.all(rows[last, 12:] == 0)
    with pytest.raises(InputError, match="at least 3"):
        revolved_wedge18(b.nodes, b.triangles, 2)


def test_ring_surface_is_closed_and_faces_out(example_basis):
    """The EXUDYN body's drawing surface: watertight, consistently wound, outward (positive
    enclosed volume close to the curved ring's)."""
    import trimesh

    from femodal.fe.wedge import wedge_mass_matrix

    b = example_basis
    points, cells = revolved_wedge18(b.nodes, b.triangles, 16)
    surface = trimesh.Trimesh(points, ring_surface(b.nodes, b.triangles, 16), process=True)
    assert surface.is_watertight and surface.is_winding_consistent
    _, volume = wedge_mass_matrix(points, cells, 1.0)
    assert surface.volume == pytest.approx(volume.sum(), rel=0.02)  # flat facets on a 32-row ring
