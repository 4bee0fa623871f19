"""Quadratic wedges (femodal.fe.wedge): shape functions and the 3D mass matrix on a revolved
ring."""

import numpy as np
import pytest

from femodal.basis.revolve import revolved_wedge15, revolved_wedge18
from femodal.fe.wedge import wedge15_shapes, wedge18_shapes, wedge_mass_matrix

NODES = {
    15: (
        np.array([0, 1, 0, 0, 1, 0, 0.5, 0.5, 0, 0, 1, 0, 0.5, 0.5, 0]),
        np.array([0, 0, 1, 0, 0, 1, 0, 0.5, 0.5, 0, 0, 1, 0, 0.5, 0.5]),
        np.array([-1, -1, -1, 1, 1, 1, -1, -1, -1, 0, 0, 0, 1, 1, 1.0]),
    ),
    18: (
        np.tile([0, 1, 0, 0.5, 0.5, 0], 3),
        np.tile([0, 0, 1, 0, 0.5, 0.5], 3),
        np.repeat([-1.0, 0.0, 1.0], 6),
    ),
}


@pytest.mark.parametrize("k, shapes", [(15, wedge15_shapes), (18, wedge18_shapes)])
def test_shapes_are_nodal_and_sum_to_one_and_their_derivatives_match_differences(k, shapes):
    N, _ = shapes(*NODES[k])
    np.testing.assert_allclose(N, np.eye(k), atol=1e-14)
    rng = np.random.default_rng(1)
    xi, eta = rng.uniform(0, 0.5, 9), rng.uniform(0, 0.5, 9)
    zeta = rng.uniform(-1, 1, 9)
    N, dN = shapes(xi, eta, zeta)
    np.testing.assert_allclose(N.sum(axis=0), 1.0, atol=1e-14)
    h = 1e-6
    for a, step in enumerate(np.eye(3) * h):
        plus, minus = (
            shapes(xi + step[0], eta + step[1], zeta + step[2])[0],
            shapes(xi - step[0], eta - step[1], zeta - step[2])[0],
        )
        np.testing.assert_allclose(dN[a], (plus - minus) / (2 * h), atol=1e-8)


@pytest.mark.parametrize("cells_of", ["wedge15", "wedge18"])
@pytest.mark.parametrize("rule", ["gauss", "lobatto"])
def test_ring_mass_converges_to_the_tubes_mass(cells_of, rule):
    """A rectangular section r in [0.3, 0.4], z in [0, 0.1] revolved: the mass matrix sums to
    rho pi (r_o^2 - r_i^2) h, to the arc's O(N^-4) error; Lobatto's couples no two angle rows of
    the 18-node ring."""
    corners = np.array([[0.3, 0.0], [0.4, 0.0], [0.4, 0.1], [0.3, 0.1]])
    nodes = np.vstack(
        [corners, (corners + np.roll(corners, -1, axis=0)) / 2, corners[[0, 2]].mean(axis=0)]
    )
    # P2: vertices, then edge midsides 01, 12, 20
    triangles = np.array([[0, 1, 2, 4, 5, 8], [0, 2, 3, 8, 6, 7]])
    exact = 7850.0 * np.pi * (0.4**2 - 0.3**2) * 0.1
    errors = []
    for n_theta in (12, 24):
        if cells_of == "wedge15":
            points, cells, _ = revolved_wedge15(nodes, triangles, n_theta)
        else:
            points, cells = revolved_wedge18(nodes, triangles, n_theta)
        M, volume = wedge_mass_matrix(points, cells, 7850.0, rule=rule, chunk=97)
        assert np.all(volume > 0)
        np.testing.assert_allclose(M.toarray(), M.toarray().T, atol=1e-12 * abs(M).max())
        errors.append(abs(M.sum() / exact - 1))
        if cells_of == "wedge18" and rule == "lobatto":
            coo = M.tocoo()
            assert np.all(coo.row // len(nodes) == coo.col // len(nodes))
    assert errors[0] < 2e-3 and errors[0] / errors[1] > 12  # (24 / 12)^4 = 16
