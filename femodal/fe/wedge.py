"""Quadratic wedges of the revolved section: shape functions and a mass matrix assembled directly
in 3D, with no harmonic weight (the independent check of the 3D expansion's normalisation and
orthogonality, and the mass matrix of the EXUDYN body).

Reference element: triangle coordinates (xi, eta), L0 = 1 - xi - eta, L1 = xi, L2 = eta, and
zeta in [-1, 1] from the bottom face to the top face (increasing angle).

- 15 nodes (Nastran CPENTA15 order): bottom corners 1-3, top corners 4-6, bottom edge midsides 7-9
  (1-2, 2-3, 3-1), circumferential midsides 10-12 (1-4, 2-5, 3-6), top edge midsides 13-15.
- 18 nodes (the tensor product of the 6-node triangle and the 3-node line): the bottom triangle
  (3 corners, then the midsides 1-2, 2-3, 3-1), the same six at the middle, then at the top.

Quadrature: the 7-point triangle rule, exact for the r-weighted products of quadratics, times a
3-point rule in zeta: ``"gauss"`` (consistent mass) or ``"lobatto"`` (Gauss-Lobatto at the node
rows, Simpson's weights). With Lobatto the 18-node mass matrix couples only nodes of one angle
row, each row carrying the section's r-weighted mass matrix; discrete harmonics then stay exactly
orthogonal, while the consistent matrix adds the circumferential interpolation error of the
quadratic line, which falls like (2 pi / n_theta)^4 (docs/theory/roms.md#expansion).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

__all__ = [
    "triangle6_shapes",
    "wedge15_shapes",
    "wedge18_shapes",
    "wedge_mass_matrix",
    "TRIANGLE_POINTS",
    "TRIANGLE_WEIGHTS",
    "LINE_RULES",
]

_A, _B = 0.059715871789770, 0.470142064105115
_C, _D = 0.797426985353087, 0.101286507323456
TRIANGLE_POINTS = np.array(
    [[1 / 3, 1 / 3], [_A, _B], [_B, _A], [_B, _B], [_C, _D], [_D, _C], [_D, _D]]
)
"""Dunavant's 7-point rule on the reference triangle, exact to degree 5: points (xi, eta)."""
TRIANGLE_WEIGHTS = np.array([0.225, *[0.132394152788506] * 3, *[0.125939180544827] * 3]) / 2
"""Its weights, summing to the reference area 1/2."""
LINE_RULES = {
    "gauss": (np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)]), np.array([5 / 9, 8 / 9, 5 / 9])),
    "lobatto": (np.array([-1.0, 0.0, 1.0]), np.array([1 / 3, 4 / 3, 1 / 3])),
}
"""3-point rules on [-1, 1] in zeta: points and weights."""
_EDGES = ((0, 1), (1, 2), (2, 0))
_DL = np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]])  # dL_i / d(xi, eta)


def _stack(N: list, dN: list, shape) -> tuple[np.ndarray, np.ndarray]:
    return (
        np.array(N),
        np.array([[np.broadcast_to(d, shape) for d in node] for node in dN]).transpose(1, 0, 2),
    )


def _points(xi, eta, zeta):
    xi, eta, zeta = (np.atleast_1d(np.asarray(v, dtype=float)) for v in (xi, eta, zeta))
    return xi, eta, zeta, np.array([1 - xi - eta, xi, eta])


def wedge15_shapes(xi, eta, zeta) -> tuple[np.ndarray, np.ndarray]:
    """The 15-node wedge's shape functions and their derivatives at the points.

    Parameters
    ----------
    xi, eta, zeta : numpy.ndarray
        Reference coordinates (n,): the triangle's (xi, eta), zeta in [-1, 1] (dimensionless).

    Returns
    -------
    tuple of numpy.ndarray
        N (15, n) and dN/d(xi, eta, zeta) (3, 15, n), dimensionless, in Nastran CPENTA15 order.
    """
    xi, eta, zeta, L = _points(xi, eta, zeta)
    N, dN = [], []
    for s in (-1.0, 1.0):  # corners: bottom, then top
        for i in range(3):
            N.append(0.5 * L[i] * (2 * L[i] - 1) * (1 + s * zeta) - 0.5 * L[i] * (1 - zeta**2))
            dN.append(
                [
                    _DL[i, a] * (0.5 * (4 * L[i] - 1) * (1 + s * zeta) - 0.5 * (1 - zeta**2))
                    for a in range(2)
                ]
                + [0.5 * L[i] * (2 * L[i] - 1) * s + L[i] * zeta]
            )

    def edge(s):
        for a, b in _EDGES:
            N.append(2 * L[a] * L[b] * (1 + s * zeta))
            dN.append(
                [2 * (_DL[a, c] * L[b] + L[a] * _DL[b, c]) * (1 + s * zeta) for c in range(2)]
                + [2 * L[a] * L[b] * s]
            )

    edge(-1.0)
    for i in range(3):
        N.append(L[i] * (1 - zeta**2))
        dN.append([_DL[i, a] * (1 - zeta**2) for a in range(2)] + [-2 * L[i] * zeta])
    edge(1.0)
    return _stack(N, dN, xi.shape)


def triangle6_shapes(xi, eta) -> tuple[np.ndarray, np.ndarray]:
    """The 6-node triangle's shape functions and their derivatives at the points.

    Parameters
    ----------
    xi, eta : numpy.ndarray
        Reference coordinates (n,), dimensionless.

    Returns
    -------
    tuple of numpy.ndarray
        N (6, n), vertices then the midsides of 0-1, 1-2, 2-0 (scikit-fem's P2 order), and
        dN/d(xi, eta) (2, 6, n); dimensionless.
    """
    xi, eta, _, L = _points(xi, eta, 0.0)
    N = [L[i] * (2 * L[i] - 1) for i in range(3)] + [4 * L[a] * L[b] for a, b in _EDGES]
    dN = [[_DL[i, c] * (4 * L[i] - 1) for c in range(2)] for i in range(3)]
    dN += [[4 * (_DL[a, c] * L[b] + L[a] * _DL[b, c]) for c in range(2)] for a, b in _EDGES]
    return _stack(N, dN, xi.shape)


def wedge18_shapes(xi, eta, zeta) -> tuple[np.ndarray, np.ndarray]:
    """The 18-node wedge's shape functions and their derivatives at the points.

    Parameters
    ----------
    xi, eta, zeta : numpy.ndarray
        Reference coordinates (n,), dimensionless.

    Returns
    -------
    tuple of numpy.ndarray
        N (18, n) and dN/d(xi, eta, zeta) (3, 18, n), dimensionless: the 6-node triangle times
        the 3-node line.
    """
    xi, eta, zeta, _ = _points(xi, eta, zeta)
    T, dT = triangle6_shapes(xi, eta)
    line = [
        (zeta * (zeta - 1) / 2, zeta - 0.5),
        (1 - zeta**2, -2 * zeta),
        (zeta * (zeta + 1) / 2, zeta + 0.5),
    ]
    N = np.concatenate([T * l for l, _ in line])
    dN = np.concatenate([np.concatenate([dT * l, (T * dl)[None]]) for l, dl in line], axis=1)
    return N, dN


def wedge_mass_matrix(
    points: np.ndarray,
    cells: np.ndarray,
    density: np.ndarray,
    rule: str = "lobatto",
    chunk: int = 4096,
) -> tuple[sp.csr_matrix, np.ndarray]:
    """Scalar mass matrix rho int N_i N_j dV of 15- or 18-node wedges.

    The 7-point triangle rule times the 3-point ``rule`` in zeta (module docstring), assembled
    ``chunk`` cells at a time; exact zeros (Lobatto's uncoupled rows) are dropped.

    Parameters
    ----------
    points : numpy.ndarray
        Node coordinates (n_points, 3), m.
    cells : numpy.ndarray
        Node indices (n_cells, 15 or 18).
    density : numpy.ndarray
        Each cell's density, kg/m^3.
    rule : {"lobatto", "gauss"}
        The rule in zeta.
    chunk : int
        Cells per batch.

    Returns
    -------
    tuple of (scipy.sparse.csr_matrix, numpy.ndarray)
        The mass matrix (n_points, n_points) in kg, and each cell's volume in m^3.
    """
    shapes = {15: wedge15_shapes, 18: wedge18_shapes}[cells.shape[1]]
    line, line_w = LINE_RULES[rule]
    xi = np.repeat(TRIANGLE_POINTS[:, 0], 3)
    eta = np.repeat(TRIANGLE_POINTS[:, 1], 3)
    w = np.repeat(TRIANGLE_WEIGHTS, 3) * np.tile(line_w, len(TRIANGLE_POINTS))
    N, dN = shapes(xi, eta, np.tile(line, len(TRIANGLE_POINTS)))
    k = cells.shape[1]
    M = sp.csr_matrix((len(points), len(points)))
    volume = np.empty(len(cells))
    density = np.broadcast_to(np.asarray(density, dtype=float), (len(cells),))
    for start in range(0, len(cells), chunk):
        c = cells[start : start + chunk]
        J = np.einsum("anq,cnx->cqax", dN, points[c])  # (n_c, n_q, 3, 3): d x / d (xi, eta, zeta)
        det = np.linalg.det(J)
        volume[start : start + len(c)] = det @ w
        local = (
            np.einsum("q,cq,iq,jq->cij", w, det, N, N) * density[start : start + len(c), None, None]
        )
        part = sp.coo_matrix(
            (local.ravel(), (np.repeat(c, k, axis=1).ravel(), np.tile(c, (1, k)).ravel())),
            shape=M.shape,
        )
        M = M + part.tocsr()
    M.eliminate_zeros()
    return M, volume
