"""Mode shapes at any point of the section's boundary (tread, flange), not only at mesh nodes.

The boundary of the P2 section mesh is a chain of straight quadratic edges (vertices a, b and
midside node m). A point on an edge at parameter t in [0, 1] (x = (1 - t) x_a + t x_b) takes the
edge's own shape functions, N_a = (1 - t)(1 - 2t), N_m = 4 t (1 - t), N_b = t (2t - 1), for the
three translations (U_r, U_theta, U_z); the rotations come from the rigid-section least-squares
fit of :mod:`femodal.fe.contact_point` centred on the point (the ``"fit"`` method; nodes within the
fit
radius). At a node this is the nodal shape exactly, and a rigid-body field is reproduced
exactly anywhere on the edge. Shapes are the basis's: kg^-1/2, and kg^-1/2 m^-1 for rotations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..fe.contact_point import DEFAULT_FIT_RADIUS_M, fit_rows
from .modal import ModalBasis

__all__ = [
    "BoundaryPoint",
    "locate_on_boundary",
    "boundary_edges",
    "boundary_psi",
    "ON_BOUNDARY_M",
    "CHORD_SHARE",
]

ON_BOUNDARY_M = 1e-6
"""A point farther than this (1 um) from every boundary edge is not on the meshed boundary."""
CHORD_SHARE = 0.25
"""A point of the curved profile lies within the chord error of the mesh's straight edges, the
sagitta h^2 / 8R = h theta / 8 of an edge of length h turning by theta = h / R to its neighbours:
allowed up to this share of h theta (twice the sagitta)."""

# scikit-fem P2 triangles: vertices 0, 1, 2; midsides 3, 4, 5
_EDGES = ((0, 1, 3), (1, 2, 4), (0, 2, 5))


def boundary_edges(triangles: np.ndarray) -> np.ndarray:
    """Boundary edges (a, b, midside) of a P2 triangle mesh (edges used by one triangle), shape (n,
    3).

    Parameters
    ----------
    triangles : numpy.ndarray
        Node indices of the P2 triangles (n_elements, 6).

    Returns
    -------
    numpy.ndarray
        (n, 3) node indices (no units): each boundary edge's ends a, b and its midside node.
    """
    edges = np.vstack([triangles[:, list(e)] for e in _EDGES])
    key = np.sort(edges[:, :2], axis=1)
    _, first, count = np.unique(key, axis=0, return_index=True, return_counts=True)
    return edges[first[count == 1]]


def _turning(edges: np.ndarray, nodes: np.ndarray, k: int) -> float:
    """Largest angle (rad) between boundary edge k and the boundary edges sharing its vertices."""
    a, b = edges[k, 0], edges[k, 1]
    direction = nodes[b] - nodes[a]
    angles = [0.0]
    for j in np.flatnonzero(np.isin(edges[:, 0], (a, b)) | np.isin(edges[:, 1], (a, b))):
        if j == k:
            continue
        other = nodes[edges[j, 1]] - nodes[edges[j, 0]]
        cos = abs(direction @ other) / (np.hypot(*direction) * np.hypot(*other))
        angles.append(float(np.arccos(min(cos, 1.0))))
    return max(angles)


@dataclass(frozen=True)
class BoundaryPoint:
    """Where a point lies on the meshed boundary.

    Attributes
    ----------
    edge : tuple of 3 int
        The edge's node indices: ends a, b and the midside node.
    t : float
        The edge parameter, 0 at a and 1 at b (dimensionless).
    distance_m : float
        The distance of the point from the edge, m.
    """

    edge: tuple[int, int, int]
    t: float
    distance_m: float


def locate_on_boundary(
    basis: ModalBasis, point_rz, tolerance_m: float = ON_BOUNDARY_M, chord_share: float = 0.0
) -> BoundaryPoint:
    """The boundary edge nearest to ``point_rz`` = (r, z) in metres; an InputError when it is
    farther than ``tolerance_m`` and than ``chord_share`` times the edge's length times its turning
    angle to the neighbouring edges (a point of the curved profile the mesh was made from:
    :data:`CHORD_SHARE`).

    Parameters
    ----------
    basis : ModalBasis
        The basis, with its mesh (m).
    point_rz : sequence of 2 float
        The point (r, z), m.
    tolerance_m : float
        Distance within which any point is on the boundary, m.
    chord_share : float
        Share of an edge's length times its turning angle within which a point of the curved
        profile is accepted (dimensionless).

    Returns
    -------
    BoundaryPoint
        The nearest edge, the parameter on it and the distance (m).
    """
    p = np.asarray(point_rz, dtype=float)
    edges = boundary_edges(basis.triangles)
    a, b = basis.nodes[edges[:, 0]], basis.nodes[edges[:, 1]]
    d = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.einsum("ij,ij->i", d, d), 0.0, 1.0)
    dist = np.hypot(*(a + t[:, None] * d - p).T)
    k = int(np.argmin(dist))
    if dist[k] > max(
        tolerance_m, chord_share * float(np.hypot(*d[k])) * _turning(edges, basis.nodes, k)
    ):
        raise InputError(
            f"point (r, z) = ({p[0]:.6f}, {p[1]:.6f}) m is {1e6 * dist[k]:.1f} um from the meshed "
            f"boundary "
            f"(tolerance {1e6 * tolerance_m:g} um): is the contact profile the one "
            f"the wheel was meshed with?"
        )
    return BoundaryPoint(
        edge=tuple(int(v) for v in edges[k]), t=float(t[k]), distance_m=float(dist[k])
    )


def boundary_psi(
    basis: ModalBasis,
    point_rz,
    fit_radius_m: float = DEFAULT_FIT_RADIUS_M,
    tolerance_m: float = ON_BOUNDARY_M,
    chord_share: float = 0.0,
) -> np.ndarray:
    """Cylindrical 6-DOF shapes (u_r, u_theta, u_z, beta_r, beta_theta, beta_z) of every mode at a
    boundary point (projected on its edge), shape (n_modes, 6), as ``basis.contact_psi`` is at the
    contact node; tolerances as in :func:`locate_on_boundary`.

    Parameters
    ----------
    basis : ModalBasis
        The basis (shapes in kg^-1/2).
    point_rz : sequence of 2 float
        The point (r, z), m.
    fit_radius_m : float
        Radius of the rotation fit round the point, m.
    tolerance_m, chord_share : float
        As in :func:`locate_on_boundary` (m, dimensionless).

    Returns
    -------
    numpy.ndarray
        (n_modes, 6): translations in kg^-1/2, rotations in kg^-1/2 m^-1.
    """
    if basis.rotation_method != "fit":
        raise InputError(
            f"the basis's contact rotations use '{basis.rotation_method}'; boundary points use the "
            f"rigid-section fit: solve the basis with rotation_method = 'fit'."
        )
    where = locate_on_boundary(basis, point_rz, tolerance_m, chord_share)
    a, b, m = where.edge
    t = where.t
    weights = {a: (1 - t) * (1 - 2 * t), b: t * (2 * t - 1), m: 4 * t * (1 - t)}
    U = sum(w * basis.shapes[:, node, :] for node, w in weights.items())  # (n_modes, 3)
    a_xy, b_xy = basis.nodes[a], basis.nodes[b]
    near, (p1, p2) = fit_rows(basis.nodes, (1 - t) * a_xy + t * b_xy, fit_radius_m)
    S = basis.shapes[:, near, :]
    beta_t = np.hstack([S[:, :, 0], S[:, :, 2]]) @ p1[2]
    beta_r, beta_z = S[:, :, 1] @ p2[1], S[:, :, 1] @ p2[2]
    return np.column_stack([U, beta_r, beta_t, beta_z])
