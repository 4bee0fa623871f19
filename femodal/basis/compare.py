"""Pairing the modes of two wheel bases (two designs, two wear states, two meshes) by their shapes.

Shapes are compared at common material points: vertex nodes of basis A that lie inside basis B's
section (and, for worn states, below a radius), where B's shapes are interpolated linearly on its
corner triangles. Only modes of the same nodal-diameter number n can be the same mode; within
each n the pairs are the one-to-one assignment maximising MAC - |f_B / f_A - 1|, kept where the MAC
reaches ``min_mac``. Each pair carries the indices, labels, MAC and the frequency change.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..modes.labels import ModeLabel
from ..modes.ladder import unique_labels
from ..modes.tracking import assign, mac_matrix
from .modal import ModalBasis

__all__ = [
    "ModePairing",
    "common_points",
    "inside_section",
    "interpolate_shapes",
    "pair_bases",
    "inherit_labels",
]


@dataclass(frozen=True)
class ModePairing:
    """Mode ``index_a`` of basis A paired with ``index_b`` of basis B.

    Attributes
    ----------
    index_a, index_b : int
        The modes' indices in A and B.
    label_a, label_b : str
        Their labels.
    n : int
        Their harmonic.
    f_a_hz, f_b_hz : float
        Their frequencies, Hz.
    mac : float
        MAC of their shapes at the common points, dimensionless.
    """

    index_a: int
    index_b: int
    label_a: str
    label_b: str
    n: int
    f_a_hz: float
    f_b_hz: float
    mac: float

    @property
    def df_percent(self) -> float:
        """Frequency change of B against A, percent."""
        return 100.0 * (self.f_b_hz / self.f_a_hz - 1.0)


def _locate(basis: ModalBasis, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Corner triangle holding each point (-1: outside) and the point's barycentric weights."""
    corners = basis.triangles[:, :3]
    xy = basis.nodes[corners]  # (n_el, 3, 2)
    tree = cKDTree(xy.mean(axis=1))
    _, candidates = tree.query(points, k=min(12, len(corners)))
    element = np.full(len(points), -1)
    weights = np.zeros((len(points), 3))
    for p, (point, cand) in enumerate(
        zip(np.asarray(points, dtype=float), np.atleast_2d(candidates))
    ):
        for e in np.atleast_1d(cand):
            a, b, c = xy[e]
            lam = np.linalg.solve(np.column_stack([b - a, c - a]), point - a)
            w = np.array([1 - lam.sum(), lam[0], lam[1]])
            if np.all(w >= -1e-9):
                element[p], weights[p] = e, w
                break
    return element, weights


def inside_section(basis: ModalBasis, points: np.ndarray) -> np.ndarray:
    """Which points lie in the basis's section (on its corner triangles).

    Parameters
    ----------
    basis : ModalBasis
        The basis, with its mesh (m).
    points : numpy.ndarray
        Points (n_points, 2), (r, z) in m.

    Returns
    -------
    numpy.ndarray
        (n_points,) bool (no units).
    """
    return _locate(basis, np.asarray(points, dtype=float))[0] >= 0


def interpolate_shapes(basis: ModalBasis, points: np.ndarray) -> np.ndarray:
    """Shapes of every mode at ``points`` ((r, z) in m, shape (n_points, 2)), linear on the corner
    triangles, shape (n_modes, n_points, 3); NaN at points outside the section.

    Parameters
    ----------
    basis : ModalBasis
        The basis (shapes in kg^-1/2).
    points : numpy.ndarray
        Points (n_points, 2), (r, z) in m.

    Returns
    -------
    numpy.ndarray
        (n_modes, n_points, 3), kg^-1/2; NaN outside the section.
    """
    element, weights = _locate(basis, np.asarray(points, dtype=float))
    out = np.full((basis.n_modes, len(points), 3), np.nan)
    inside = element >= 0
    nodes = basis.triangles[element[inside], :3]  # (n_in, 3)
    out[:, inside, :] = np.einsum("pk,mpkc->mpc", weights[inside], basis.shapes[:, nodes, :])
    return out


def common_points(
    a: ModalBasis, b: ModalBasis, below_radius_m: float | None = None, max_points: int = 300
) -> np.ndarray:
    """Vertex nodes of A inside B's section (below ``below_radius_m`` when given), at most
    ``max_points``.

    Parameters
    ----------
    a, b : ModalBasis
        The two bases, m.
    below_radius_m : float, optional
        Only points below this radius, m.
    max_points : int
        The most points kept.

    Returns
    -------
    numpy.ndarray
        Points (n, 2), (r, z) in m.
    """
    pts = a.nodes[np.unique(a.triangles[:, :3])]
    if below_radius_m is not None:
        pts = pts[pts[:, 0] < below_radius_m]
    pts = pts[_locate(b, pts)[0] >= 0]
    if len(pts) > max_points:
        pts = pts[np.linspace(0, len(pts) - 1, max_points).round().astype(int)]
    return pts


def _flat(shapes: np.ndarray) -> np.ndarray:
    """(n_modes, n_points, 3) -> columns (n_points * 3, n_modes) for the MAC."""
    return shapes.transpose(1, 2, 0).reshape(-1, shapes.shape[0])


def pair_bases(
    a: ModalBasis,
    b: ModalBasis,
    *,
    points: np.ndarray | None = None,
    points_b: np.ndarray | None = None,
    min_mac: float = 0.5,
) -> list[ModePairing]:
    """Pairs of the modes of A and B (module docstring). ``points`` are A's material points
    (default :func:`common_points`); ``points_b`` the same material points in B (a scaled section),
    default the same coordinates.

    Parameters
    ----------
    a, b : ModalBasis
        The two bases (Hz, kg^-1/2).
    points : numpy.ndarray, optional
        A's material points (n, 2), m.
    points_b : numpy.ndarray, optional
        The same material points in B, m.
    min_mac : float
        Pairs below this MAC are dropped (dimensionless).

    Returns
    -------
    list of ModePairing
        One-to-one pairs of the same harmonic, by MAC.
    """
    pa = common_points(a, b) if points is None else np.asarray(points, dtype=float)
    pb = pa if points_b is None else np.asarray(points_b, dtype=float)
    sa, sb = _flat(interpolate_shapes(a, pa)), _flat(interpolate_shapes(b, pb))
    M = mac_matrix(sa, sb)
    out = []
    for n in np.intersect1d(a.n, b.n):
        rows, cols = np.flatnonzero(a.n == n), np.flatnonzero(b.n == n)
        sub = M[np.ix_(rows, cols)]
        df = np.abs(b.f_hz[cols][None, :] / np.maximum(a.f_hz[rows][:, None], 1e-9) - 1.0)
        for i, j in assign(sub - df):
            if sub[i, j] >= min_mac:
                ia, ib = int(rows[i]), int(cols[j])
                out.append(
                    ModePairing(
                        ia,
                        ib,
                        a.label[ia],
                        b.label[ib],
                        int(n),
                        float(a.f_hz[ia]),
                        float(b.f_hz[ib]),
                        float(sub[i, j]),
                    )
                )
    return sorted(out, key=lambda p: p.f_a_hz)


def inherit_labels(b: ModalBasis, pairs: list[ModePairing]) -> ModalBasis:
    """Basis B with A's labels on its paired modes; unpaired modes keep their own, with a ``#k``
    suffix where a label would repeat.

    Parameters
    ----------
    b : ModalBasis
        Basis B (SI).
    pairs : list of ModePairing
        Its pairs with A (:func:`pair_bases`).

    Returns
    -------
    ModalBasis
        B with the new labels; everything else unchanged (SI).
    """
    label = list(b.label)
    for p in pairs:
        label[p.index_b] = ModeLabel.parse(p.label_a).base()
    return dataclasses.replace(b, label=tuple(unique_labels(label)))
