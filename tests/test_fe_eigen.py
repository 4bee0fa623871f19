import numpy as np
import pytest
import scipy.linalg

import femodal as fm
from femodal.fe.assemble import assemble_operators
from femodal.fe.eigen import solve_harmonic


@pytest.fixture(scope="module")
def coarse(example_section):
    mesh = fm.mesh_section(example_section, fm.MeshSpec(size_m=0.03, tread_size_m=0.015))
    return example_section, mesh


def test_free_section_has_exactly_the_six_rigid_body_modes(coarse):
    section, mesh = coarse
    ops = assemble_operators(mesh, section.materials, boundary="free")
    zero = {
        n: [int(np.sum(b.f_hz == 0.0)) for b in solve_harmonic(ops, n, 2000.0)] for n in range(4)
    }
    # n = 0: axial translation + rotation about the axis; n = 1: lateral translation + rocking
    # (each of these counts twice in 3D); none for n >= 2
    assert zero == {0: [1, 1], 1: [2], 2: [0], 3: [0]}


def test_clamped_section_has_no_rigid_body_modes(coarse):
    section, mesh = coarse
    ops = assemble_operators(mesh, section.materials, boundary="clamped")
    for n in (0, 1):
        for block in solve_harmonic(ops, n, 2000.0):
            assert np.all(block.f_hz > 50.0)


@pytest.mark.parametrize("n", [0, 2, 5])
@pytest.mark.slow  # dense reference solution: run by .ci/run's second step and `pytest -m slow`
def test_lanczos_misses_no_mode_below_the_limit(coarse, n):
    """Same modes as a dense generalised eigen solution of the same matrices (n = 0: both
    families)."""
    section, mesh = coarse
    ops = assemble_operators(mesh, section.materials, boundary="clamped")
    f_max = 8000.0
    free = ops.free_dofs
    K = ops.stiffness(n)[free][:, free].toarray()
    M = ops.mass(n)[free][:, free].toarray()
    # the full driver: LAPACK's subset-by-value driver loses accuracy on these badly scaled matrices
    dense = np.sqrt(scipy.linalg.eigh(K, M, eigvals_only=True)) / 2 / np.pi
    dense = dense[dense <= f_max]
    sparse = np.sort(np.concatenate([b.f_hz for b in solve_harmonic(ops, n, f_max)]))
    # rtol 1e-6: the dense solve's own rounding (condition ~1e7 times machine epsilon) reaches 5e-8
    np.testing.assert_allclose(sparse, dense, rtol=1e-6)


def test_modes_are_mass_orthonormal(coarse):
    section, mesh = coarse
    ops = assemble_operators(mesh, section.materials)
    (block,) = solve_harmonic(ops, 3, 6000.0)
    V = block.vectors
    np.testing.assert_allclose(V.T @ ops.mass(3) @ V, np.eye(V.shape[1]), atol=1e-8)
    K = V.T @ ops.stiffness(3) @ V
    np.testing.assert_allclose(K, np.diag((2 * np.pi * block.f_hz) ** 2), atol=1e-6 * K.max())
