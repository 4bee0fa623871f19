"""Invariants of the harmonic operators (docs/theory/harmonic-fe.md#formulation)."""

import numpy as np
import pytest

from femodal.fe.assemble import assemble_operators, harmonic_weight
from femodal.geometry.section import section_mass


@pytest.fixture(scope="module")
def ops(example_section, example_mesh):
    return assemble_operators(example_mesh, example_section.materials, boundary="free")


def test_weights():
    assert harmonic_weight(0) == pytest.approx(2 * np.pi)
    assert harmonic_weight(3) == pytest.approx(np.pi)


@pytest.mark.parametrize("name", ["K0", "K1", "K2", "M"])
def test_operators_are_symmetric(ops, name):
    A = getattr(ops, name)
    assert abs(A - A.T).max() <= 1e-12 * abs(A).max()


def test_body_mass_from_the_n0_mass_matrix(ops, example_section):
    # the section is a polygon, integrated exactly by the quadrature: agreement to rounding
    uz = np.zeros(ops.basis.N)
    uz[ops.component_dofs[2]] = 1.0
    assert uz @ ops.mass(0) @ uz == pytest.approx(section_mass(example_section), rel=1e-10)


def _field(ops, ur, ut, uz):
    r, z = ops.basis.mesh.doflocs
    u = np.zeros(ops.basis.N)
    for dofs, f in zip(ops.component_dofs, (ur, ut, uz)):
        u[dofs] = f(r, z)
    return u


RIGID = {
    "axial translation (n=0)": (0, lambda r, z: 0 * r, lambda r, z: 0 * r, lambda r, z: 1 + 0 * r),
    "rotation about the axis (n=0)": (0, lambda r, z: 0 * r, lambda r, z: r, lambda r, z: 0 * r),
    "lateral translation (n=1)": (
        1,
        lambda r, z: 1 + 0 * r,
        lambda r, z: -1 + 0 * r,
        lambda r, z: 0 * r,
    ),
    "rocking (n=1)": (1, lambda r, z: z, lambda r, z: -z, lambda r, z: -r),
}


@pytest.mark.parametrize("case", sorted(RIGID))
def test_rigid_body_fields_have_no_strain_energy(ops, case):
    n, *f = RIGID[case]
    u = _field(ops, *f)
    K = ops.stiffness(n)
    energy = u @ K @ u
    # compare with the energy of a deforming field of the same size
    w = _field(ops, lambda r, z: r * z, lambda r, z: z**2, lambda r, z: r**2)
    assert abs(energy) < 1e-10 * abs(w @ K @ w)


def test_a_rigid_field_of_n1_is_not_rigid_for_n2(ops):
    _, *f = RIGID["lateral translation (n=1)"]
    u = _field(ops, *f)
    assert u @ ops.stiffness(2) @ u > 1e3


def test_the_array_element_matrices_are_the_weak_forms():
    """Femodal assembles K0, K1, K2 and M from array products; they equal scikit-fem's assembly
    of the weak forms (the definition) to rounding, here on a coarse wheel mesh."""
    import scipy.sparse as sp
    from skfem import Basis, ElementTriP2, ElementVector

    import femodal as fm
    from femodal.fe.forms import harmonic_element_matrices, harmonic_stiffness_forms, mass_form
    from femodal.materials import STEEL, lame_parameters

    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    mesh = fm.mesh_section(section, fm.MeshSpec().scaled(2.0)).mesh
    basis = Basis(mesh, ElementVector(ElementTriP2(), 3), intorder=4)
    lam, mu = lame_parameters(STEEL)
    local = harmonic_element_matrices(basis, lam, mu, STEEL.rho)
    nb, nel = basis.Nbfun, basis.nelems
    rows = np.broadcast_to(basis.element_dofs[:, None, :], (nb, nb, nel)).ravel()
    cols = np.broadcast_to(basis.element_dofs[None, :, :], (nb, nb, nel)).ravel()
    for a, form in zip(local, (*harmonic_stiffness_forms(lam, mu), mass_form(STEEL.rho))):
        ours = sp.coo_matrix((a.ravel(), (rows, cols)), shape=(basis.N, basis.N)).tocsr()
        reference = form.assemble(basis)
        assert abs(ours - reference).max() <= 1e-13 * abs(reference).max()


def test_the_null_space_map_spans_the_null_space_of_dependent_dense_rows():
    """G N = 0 to round-off and N has full column rank n - rank(G): four rows of rank three
    (one a sum of two others) on a part of the unknowns, and rows of zeros dropped."""
    from femodal.fe.assemble import null_space_map

    rng = np.random.default_rng(1)
    G = np.zeros((5, 60))
    G[:4, 10:40] = rng.random((4, 30))
    G[3] = G[0] + G[1]
    N = null_space_map(G).toarray()
    assert N.shape == (60, 57)
    assert np.abs(G @ N).max() < 1e-13 * np.abs(G).max()
    assert np.linalg.matrix_rank(N) == 57
    assert null_space_map(np.zeros((2, 5))).shape == (5, 5)
