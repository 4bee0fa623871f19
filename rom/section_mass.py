"""The revolved section's mass (SI units): its mass matrix per radian by the 7-point rule, and the
body's mass, centre of mass and inertia tensor by Pappus."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from femodal.basis.modal import ModalBasis
from femodal.errors import InputError
from femodal.fe.wedge import TRIANGLE_POINTS, TRIANGLE_WEIGHTS, triangle6_shapes

# the 7-point rule is exact to degree 5, which P2 x P2 x r is
_Q, _W = TRIANGLE_POINTS, TRIANGLE_WEIGHTS

__all__ = ["section_mass_matrix", "section_inertia"]


def _section_quadrature(basis: ModalBasis) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """At the 7-point rule of every triangle: twice its area (the map's Jacobian), the radius and z
    of the points (n_e, n_q), and each triangle's density."""
    if basis.element_properties is None:
        raise InputError(
            "the basis has no element densities (written before femodal stored them): solve it "
            "again "
            "with femodal wheel."
        )
    x = basis.nodes[basis.triangles[:, :3]]  # (n_e, 3, 2)
    jac = np.abs(
        (x[:, 1, 0] - x[:, 0, 0]) * (x[:, 2, 1] - x[:, 0, 1])
        - (x[:, 2, 0] - x[:, 0, 0]) * (x[:, 1, 1] - x[:, 0, 1])
    )
    lam = np.array([1 - _Q[:, 0] - _Q[:, 1], _Q[:, 0], _Q[:, 1]])  # (3, n_q) barycentric
    r, z = (np.einsum("ek,kq->eq", x[:, :, c], lam) for c in (0, 1))
    return jac, r, z, basis.element_properties[:, 2]


def section_mass_matrix(basis: ModalBasis) -> sp.csr_matrix:
    """Mass matrix per radian of the section, integral of rho N_i N_j r dA, for the stacked
    components (U_r of every node, then U_theta, then U_z), shape (3 n_nodes, 3 n_nodes), kg.

    Parameters
    ----------
    basis : ModalBasis
        The basis, with its mesh (m) and element densities (kg/m^3).

    Returns
    -------
    scipy.sparse.csr_matrix
        (3 n_nodes, 3 n_nodes), kg per radian.
    """
    jac, r_q, _, rho = _section_quadrature(basis)
    tri, n_nodes = basis.triangles, len(basis.nodes)
    N, _ = triangle6_shapes(_Q[:, 0], _Q[:, 1])  # (6, n_q)
    local = np.einsum("q,eq,iq,jq->eij", _W, r_q, N, N) * (rho * jac)[:, None, None]
    rows = np.repeat(tri, 6, axis=1).ravel()
    cols = np.tile(tri, (1, 6)).ravel()
    Ms = sp.coo_matrix((local.ravel(), (rows, cols)), shape=(n_nodes, n_nodes)).tocsr()
    return sp.block_diag([Ms, Ms, Ms]).tocsr()


def _weight(n: int) -> float:
    return 2 * np.pi if n == 0 else np.pi


def section_inertia(basis: ModalBasis) -> dict:
    """Mass (kg), centre of mass (3,) and inertia tensor about it (3, 3) of the revolved body by
    Pappus: exact integrals of rho r^a z^b over the section's (straight-sided) triangles.

    Parameters
    ----------
    basis : ModalBasis
        The basis, with its mesh (m) and densities (kg/m^3).

    Returns
    -------
    dict
        ``mass_kg``, ``centre_of_mass_m`` (3,) and ``inertia_kg_m2`` (3, 3).
    """
    jac, r, z, rho = _section_quadrature(basis)

    def integral(f):  # 2 pi * sum over triangles of rho * f dA (degree <= 5 exact)
        return 2 * np.pi * np.sum(rho * jac * np.einsum("q,eq->e", _W, f))

    mass = integral(r)
    zc = integral(r * z) / mass
    axial = integral(r**3)
    transverse = integral(0.5 * r**3 + r * (z - zc) ** 2)
    return {
        "mass_kg": mass,
        "centre_of_mass_m": np.array([0.0, 0.0, zc]),
        "inertia_kg_m2": np.diag([transverse, transverse, axial]),
    }
