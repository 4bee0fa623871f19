"""15-node quadratic wedges (Nastran CPENTA15 node order) of the revolved section: shape functions
and a consistent mass matrix assembled directly in 3D, with no harmonic weight (the independent
check of the 3D expansion's normalisation and orthogonality).

Reference element: triangle coordinates (xi, eta), L0 = 1 - xi - eta, L1 = xi, L2 = eta, and
zeta in [-1, 1] from the bottom face (nodes 1-3, 7-9) to the top face (4-6, 13-15); nodes 10-12
are the midsides of the edges 1-4, 2-5, 3-6.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

__all__ = ["wedge15_shapes", "wedge15_mass_matrix", "TRIANGLE_POINTS", "TRIANGLE_WEIGHTS"]

_A, _B = 0.059715871789770, 0.470142064105115
_C, _D = 0.797426985353087, 0.101286507323456
TRIANGLE_POINTS = np.array([[1 / 3, 1 / 3], [_A, _B], [_B, _A], [_B, _B], [_C, _D], [_D, _C], [_D, _D]])
"""Dunavant's 7-point rule on the reference triangle, exact to degree 5: points (xi, eta)."""
TRIANGLE_WEIGHTS = np.array([0.225, *[0.132394152788506] * 3, *[0.125939180544827] * 3]) / 2
"""Its weights, summing to the reference area 1/2."""
_TRI, _TRI_W = TRIANGLE_POINTS, TRIANGLE_WEIGHTS
_GAUSS = np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)])
_GAUSS_W = np.array([5 / 9, 8 / 9, 5 / 9])


def wedge15_shapes(xi, eta, zeta) -> tuple[np.ndarray, np.ndarray]:
    """Shape functions (15, n) and their derivatives d/d(xi, eta, zeta) (3, 15, n) at the points."""
    xi, eta, zeta = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (xi, eta, zeta))
    L = np.array([1 - xi - eta, xi, eta])
    dL = np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]])  # dL_i / d(xi, eta)
    N, dN = [], []
    for s in (-1.0, 1.0):  # corners: bottom, then top
        for i in range(3):
            N.append(0.5 * L[i] * (2 * L[i] - 1) * (1 + s * zeta) - 0.5 * L[i] * (1 - zeta**2))
            dN.append([dL[i, a] * (0.5 * (4 * L[i] - 1) * (1 + s * zeta) - 0.5 * (1 - zeta**2)) for a in range(2)]
                      + [0.5 * L[i] * (2 * L[i] - 1) * s + L[i] * zeta])
    edges = ((0, 1), (1, 2), (2, 0))

    def edge(s):
        for a, b in edges:
            N.append(2 * L[a] * L[b] * (1 + s * zeta))
            dN.append([2 * (dL[a, c] * L[b] + L[a] * dL[b, c]) * (1 + s * zeta) for c in range(2)] + [2 * L[a] * L[b] * s])

    edge(-1.0)
    for i in range(3):
        N.append(L[i] * (1 - zeta**2))
        dN.append([dL[i, a] * (1 - zeta**2) for a in range(2)] + [-2 * L[i] * zeta])
    edge(1.0)
    N = np.array(N)
    dN = np.array([[np.broadcast_to(d, xi.shape) for d in node] for node in dN]).transpose(1, 0, 2)
    return N, dN


def wedge15_mass_matrix(points: np.ndarray, cells: np.ndarray, density: np.ndarray) -> tuple[sp.csr_matrix, np.ndarray]:
    """Scalar consistent mass matrix rho int N_i N_j dV of the wedges (n_points, n_points), kg, and
    each cell's volume (m^3) at the quadrature (7-point triangle x 3-point Gauss rule)."""
    xi = np.repeat(_TRI[:, 0], 3)
    eta = np.repeat(_TRI[:, 1], 3)
    zeta = np.tile(_GAUSS, len(_TRI))
    w = np.repeat(_TRI_W, 3) * np.tile(_GAUSS_W, len(_TRI))
    N, dN = wedge15_shapes(xi, eta, zeta)
    X = points[cells]  # (n_c, 15, 3)
    J = np.einsum("anq,cnx->cqax", dN, X)  # (n_c, n_q, 3, 3): d x / d (xi, eta, zeta)
    det = np.linalg.det(J)
    volume = det @ w
    local = np.einsum("q,cq,iq,jq->cij", w, det, N, N) * np.asarray(density)[:, None, None]
    rows = np.repeat(cells, 15, axis=1).ravel()
    cols = np.tile(cells, (1, 15)).ravel()
    M = sp.coo_matrix((local.ravel(), (rows, cols)), shape=(len(points), len(points))).tocsr()
    return M, volume
