"""Mode shapes at any boundary point (femodal.basis.boundary): nodal values at nodes, rigid fields
exact between nodes, convergence under mesh refinement, and points off the boundary refused."""

import dataclasses

import numpy as np
import pytest

import femodal as fm
from femodal.basis.boundary import boundary_edges, boundary_psi, locate_on_boundary
from femodal.errors import InputError


def test_at_the_contact_node_the_shapes_are_the_nodal_ones(example_basis):
    b = example_basis
    psi = boundary_psi(b, b.nodes[b.contact_node])
    np.testing.assert_allclose(psi, b.contact_psi, atol=1e-12 * np.abs(b.contact_psi).max())
    edge = boundary_edges(b.triangles)[10]
    for node in edge:  # translations at any boundary node are its nodal amplitudes
        np.testing.assert_allclose(
            boundary_psi(b, b.nodes[node])[:, :3], b.shapes[:, node, :], atol=1e-12
        )


def test_a_rigid_field_is_exact_between_nodes(example_basis):
    """u_r = t_r + b (z - z0), u_z = t_z - b (r - r0), u_theta = t_t - b_r (z - z0) + b_z (r - r0):
    linear fields, which quadratic edges and the rigid fit reproduce exactly at any edge point."""
    b = example_basis
    r, z = b.nodes[:, 0], b.nodes[:, 1]
    t_r, t_z, t_t, beta_t, beta_r, beta_z = 1e-3, -2e-3, 5e-4, 0.01, -0.02, 0.03
    shape = np.column_stack([t_r + beta_t * z, t_t - beta_r * z + beta_z * r, t_z - beta_t * r])
    rigid = dataclasses.replace(b, shapes=np.repeat(shape[None], b.n_modes, axis=0))
    a, c, m = boundary_edges(b.triangles)[25]
    for t in (0.13, 0.5, 0.77):
        p = (1 - t) * b.nodes[a] + t * b.nodes[c]
        psi = boundary_psi(rigid, p)[0]
        expected = [
            t_r + beta_t * p[1],
            t_t - beta_r * p[1] + beta_z * p[0],
            t_z - beta_t * p[0],
            beta_r,
            beta_t,
            beta_z,
        ]
        np.testing.assert_allclose(psi, expected, rtol=1e-9, atol=1e-12)


def test_shapes_between_nodes_converge_with_the_mesh(example_section):
    """At a fixed point of the tread profile 10 mm field-side of the tape circle (projected on each
    mesh's boundary, within its chord error), the (2,0) mode's axial amplitude changes less at
    each halving of the tread mesh size, and by under 1 % at the last."""
    tread = next(p.points for p in example_section.parts if p.name == "tread")
    order = np.argsort(tread[:, 1])
    point = (float(np.interp(0.01, tread[order, 1], tread[order, 0])), 0.01)
    values = []
    for size in (0.01, 0.005, 0.0025):
        mesh = fm.mesh_section(example_section, fm.MeshSpec(size_m=0.024, tread_size_m=size))
        basis = fm.solve_modal_basis(example_section, mesh, f_max_hz=1500.0, n_max=3)
        values.append(abs(boundary_psi(basis, point, tolerance_m=2e-5)[basis.index("(2,0)"), 2]))
    d = np.abs(np.diff(values))
    assert d[1] < d[0] and d[1] < 0.01 * values[-1]


def test_a_point_off_the_boundary_is_refused(example_basis):
    with pytest.raises(InputError, match="meshed boundary"):
        locate_on_boundary(example_basis, (0.30, 0.0))


@pytest.mark.parametrize("shift", [-0.005, 0.0, 0.003, 0.0065])
def test_contact_points_from_the_profiles_lie_on_the_meshed_boundary(example_basis, shift):
    """The example wheel is meshed from S1002 (tape circle at z = 0, r = 0.46 m); the contact
    search on the same file finds points on that mesh's boundary, tread and flange: within the
    tread's 20 um simplification plus the straight edges' chord error."""
    from femodal.basis.boundary import CHORD_SHARE
    from femodal.rom.wheelrail import contact_at, example_contact_job, placed_pair
    from femodal.rom.wheelrail.loads import fe_point
    from femodal.wheel.design import TREAD_SIMPLIFY_M

    pair = placed_pair(example_contact_job())
    for p in contact_at(pair, shift).closed("right"):
        where = locate_on_boundary(
            example_basis, fe_point(p), tolerance_m=1.25 * TREAD_SIMPLIFY_M, chord_share=CHORD_SHARE
        )
        assert where.distance_m < 1e-4
