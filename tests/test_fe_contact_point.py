import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import femodal as fm
from femodal.fe.assemble import assemble_operators
from femodal.fe.contact_point import (
    contact_transform,
    cylindrical_to_contact,
    observation_operator,
)


@settings(deadline=None, max_examples=30)
@given(st.floats(-89, 89))
def test_contact_rotation_is_orthonormal(angle):
    T = contact_transform((0, 0, 0), angle)
    np.testing.assert_allclose(T @ T.T, np.eye(6), atol=1e-12)


@settings(deadline=None, max_examples=30)
@given(st.tuples(*[st.floats(-0.05, 0.05)] * 3), st.tuples(*[st.floats(-1, 1)] * 6))
def test_offset_adds_beta_cross_l(offset, psi):
    moved = contact_transform(offset, 0.0) @ np.asarray(psi)
    u, beta = np.asarray(psi[:3]), np.asarray(psi[3:])
    np.testing.assert_allclose(moved[:3], u + np.cross(beta, offset), atol=1e-12)
    np.testing.assert_allclose(moved[3:], beta)


def test_lateral_offset_changes_only_the_normal_component():
    # docs/theory/mobility.md#contact-point: a lateral offset l2 gives du3 = beta4 l2 and leaves u2
    # unchanged
    psi = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
    moved = contact_transform((0.0, 0.01, 0.0), 0.0) @ psi
    np.testing.assert_allclose(moved[:3], [0.0, 0.0, 0.02])


def test_left_wheel_flips_u1_u2_beta4_beta5():
    R, L = cylindrical_to_contact("right"), cylindrical_to_contact("left")
    np.testing.assert_allclose(np.diag(L @ R.T), [-1, -1, 1, -1, -1, 1])
    assert np.linalg.det(R) == pytest.approx(1.0)


@pytest.fixture(scope="module")
def free_ops(example_section, example_mesh):
    return assemble_operators(example_mesh, example_section.materials, boundary="free")


@pytest.mark.parametrize("method", ["fit", "curl"])
def test_rotations_of_rigid_rocking(free_ops, example_basis, method):
    """N = 1 rocking U_r = z, U_t = -z, U_z = -r has beta_t = beta_r = 1, beta_z = 0
    (docs/theory/harmonic-fe.md#formulation)."""
    r, z = free_ops.basis.mesh.doflocs
    u = np.zeros(free_ops.basis.N)
    for dofs, f in zip(free_ops.component_dofs, (z, -z, -r)):
        u[dofs] = f
    psi = observation_operator(free_ops, example_basis.contact_node, 1, method) @ u
    rc, zc = example_basis.contact_point
    np.testing.assert_allclose(psi, [zc, -zc, -rc, 1.0, 1.0, 0.0], atol=1e-9)


def test_fit_and_curl_agree_on_the_umbrella_mode(example_section, example_mesh):
    """For a mode whose tyre moves almost rigidly, the two rotation definitions agree closely."""
    b_fit = fm.solve_modal_basis(
        example_section, example_mesh, f_max_hz=500.0, n_max=2, rotation_method="fit"
    )
    b_curl = fm.solve_modal_basis(
        example_section, example_mesh, f_max_hz=500.0, n_max=2, rotation_method="curl"
    )
    i = b_fit.index("(2,0)")
    np.testing.assert_allclose(b_fit.contact_psi[i, :3], b_curl.contact_psi[i, :3])
    assert b_fit.contact_psi[i, 4] == pytest.approx(b_curl.contact_psi[i, 4], rel=0.05)
