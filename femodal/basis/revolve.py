"""Revolving the axisymmetric section and its mode shapes into 3D, SI units (metres).

The S member of an n-harmonic mode is u_r = U_r cos n theta, u_theta = U_theta sin n theta,
u_z = U_z cos n theta; the A member is the S member turned by pi / (2 n) (sin for the type-I
components, -cos for u_theta). An n = 0 mode is the same at every angle (torsional modes carry
only U_theta). Cartesian axes: x = r cos theta, y = r sin theta, z = axle.
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .modal import ModalBasis

__all__ = [
    "revolved_points",
    "mode_displacement",
    "member_displacements",
    "boundary_nodes",
    "revolved_wedges",
    "member_list",
    "revolved_wedge15",
    "revolved_wedge18",
    "ring_angles",
    "ring_surface",
    "min_angles",
    "default_angles",
]


def min_angles(n_max: int) -> int:
    """Fewest angles of a revolved ring that resolve harmonics up to ``n_max``: 2 n_max + 1.

    Parameters
    ----------
    n_max : int
        Highest harmonic.

    Returns
    -------
    int
        Angles round the ring (no units).
    """
    return 2 * int(n_max) + 1


def default_angles(n_max: int) -> int:
    """Default angles of a revolved 3D ring: 2 n_max + 4, a little above :func:`min_angles`
    (28 for n_max = 12), at least 16.

    Parameters
    ----------
    n_max : int
        Highest harmonic.

    Returns
    -------
    int
        Angles round the ring (no units).
    """
    return max(16, 2 * int(n_max) + 4)


def revolved_points(nodes: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Points (len(theta) * len(nodes), 3) in metres: every section node (r, z) at every angle.

    Parameters
    ----------
    nodes : numpy.ndarray
        Section nodes (n_nodes, 2), (r, z) in m.
    theta : numpy.ndarray
        Angles, rad.

    Returns
    -------
    numpy.ndarray
        (x, y, z) in m, angle by angle (node ``k * n_nodes + j`` is node j at theta[k]).
    """
    r, z = nodes[:, 0][None], nodes[:, 1][None]
    t = np.asarray(theta, dtype=float)[:, None]
    return np.stack(
        [r * np.cos(t), r * np.sin(t), np.broadcast_to(z, (len(t), len(nodes)))], axis=-1
    ).reshape(-1, 3)


def member_displacements(
    basis: ModalBasis, members: list[tuple[int, str]], theta: float, nodes: np.ndarray | None = None
) -> np.ndarray:
    """Cartesian displacements (n_nodes, 3, len(members)) of the ``members`` ((mode, ``"S"`` or
    ``"A"``) pairs) at the section ``nodes`` (indices, default all) turned to the angle ``theta``
    (rad); kg^-1/2 (mass-normalised). One angle row of the expanded shapes, to stream them.

    Parameters
    ----------
    basis : ModalBasis
        The basis (kg^-1/2).
    members : list of tuple
        (mode index, ``"S"`` or ``"A"``) pairs.
    theta : float
        The angle, rad.
    nodes : numpy.ndarray, optional
        Section node indices.

    Returns
    -------
    numpy.ndarray
        (n_nodes, 3, len(members)), kg^-1/2.
    """
    for i, m in members:
        if m not in ("S", "A"):
            raise InputError(f"member '{m}' must be 'S' or 'A'.")
        if m == "A" and basis.n[i] == 0:
            raise InputError(f"mode {basis.label[i]} has n = 0 and no A member.")
    index = np.array([i for i, _ in members], dtype=int)
    # (n_members, n_nodes, 3)
    U = basis.shapes[index] if nodes is None else basis.shapes[index][:, nodes]
    nt = basis.n[index] * float(theta)
    anti = np.array([m == "A" for _, m in members])
    # n = 0: one family (axial-radial with U_theta = 0, or torsional with only U_theta), the same at
    # every angle
    c = np.where(basis.n[index] == 0, 1.0, np.where(anti, np.sin(nt), np.cos(nt)))
    s = np.where(basis.n[index] == 0, 1.0, np.where(anti, -np.cos(nt), np.sin(nt)))
    ur, ut, uz = U[:, :, 0].T * c, U[:, :, 1].T * s, U[:, :, 2].T * c
    return np.stack(
        [ur * np.cos(theta) - ut * np.sin(theta), ur * np.sin(theta) + ut * np.cos(theta), uz],
        axis=1,
    )


def mode_displacement(
    basis: ModalBasis,
    mode: int,
    theta: np.ndarray,
    member: str = "S",
    nodes: np.ndarray | None = None,
) -> np.ndarray:
    """Cartesian displacement (len(theta) * n_nodes, 3) of one member (``"S"`` or ``"A"``) of
    mode ``mode`` at the section ``nodes`` (indices, default all) revolved to angles ``theta``
    (rad);
    kg^-1/2 (mass-normalised), positions in metres.

    Parameters
    ----------
    basis : ModalBasis
        The basis (kg^-1/2).
    mode : int
        The mode's index.
    theta : numpy.ndarray
        Angles, rad.
    member : {"S", "A"}
        Which member of an n >= 1 pair.
    nodes : numpy.ndarray, optional
        Section node indices.

    Returns
    -------
    numpy.ndarray
        (len(theta) * n_nodes, 3), kg^-1/2.
    """
    return np.vstack(
        [
            member_displacements(basis, [(mode, member)], t, nodes)[:, :, 0]
            for t in np.atleast_1d(np.asarray(theta, dtype=float))
        ]
    )


def member_list(basis: ModalBasis, f_max_hz: float | None = None) -> list[tuple[int, str]]:
    """(mode index, member) of every 3D mode (up to ``f_max_hz``, Hz, when given): one for n = 0,
    two for n >= 1.

    Parameters
    ----------
    basis : ModalBasis
        The basis (Hz).
    f_max_hz : float, optional
        Only modes below this frequency, Hz.

    Returns
    -------
    list of tuple of (int, str)
        (mode index, ``"S"`` or ``"A"``) in the basis's order.
    """
    return [
        (i, m)
        for i in range(basis.n_modes)
        if f_max_hz is None or basis.f_hz[i] <= f_max_hz
        for m in (("S",) if basis.n[i] == 0 else ("S", "A"))
    ]


def boundary_nodes(triangles: np.ndarray, max_points: int | None = None) -> np.ndarray:
    """Vertex nodes on the section's outline (edges used by one triangle), at most ``max_points``
    picked evenly in node order.

    Parameters
    ----------
    triangles : numpy.ndarray
        Node indices of the triangles (n_elements, 3 or 6).
    max_points : int, optional
        The most nodes kept.

    Returns
    -------
    numpy.ndarray
        Node indices (no units).
    """
    corners = triangles[:, :3]
    edges = np.sort(
        np.concatenate([corners[:, [0, 1]], corners[:, [1, 2]], corners[:, [2, 0]]]), axis=1
    )
    uniq, count = np.unique(edges, axis=0, return_counts=True)
    nodes = np.unique(uniq[count == 1])
    if max_points is not None and len(nodes) > max_points:
        nodes = nodes[np.linspace(0, len(nodes) - 1, max_points).round().astype(int)]
    return nodes


def revolved_wedges(triangles: np.ndarray, n_nodes: int, n_theta: int) -> np.ndarray:
    """Wedge cells (6 nodes) joining the linear corner triangles of consecutive angles of a closed
    ring of ``n_theta`` copies of the section's ``n_nodes`` nodes (VTK wedge order).

    Parameters
    ----------
    triangles : numpy.ndarray
        Node indices (n_elements, 3 or 6); the corners are used.
    n_nodes : int
        Nodes of the section.
    n_theta : int
        Angles round the ring.

    Returns
    -------
    numpy.ndarray
        (n_elements * n_theta, 6) node indices of the revolved points (no units).
    """
    corners = triangles[:, :3]
    k = np.arange(n_theta)[:, None, None]
    lower = corners[None] + k * n_nodes
    upper = corners[None] + ((k + 1) % n_theta) * n_nodes
    return np.concatenate([lower, upper], axis=-1).reshape(-1, 6)


def _oriented(nodes: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """The P2 triangles ordered so that, revolved with increasing angle, the wedges have positive
    volume: a counter-clockwise triangle in (r, z) would give a negative one."""
    tri = np.asarray(triangles).copy()
    x = nodes[tri[:, :3]]
    ccw = (x[:, 1, 0] - x[:, 0, 0]) * (x[:, 2, 1] - x[:, 0, 1]) - (x[:, 2, 0] - x[:, 0, 0]) * (
        x[:, 1, 1] - x[:, 0, 1]
    ) > 0
    tri[ccw] = tri[ccw][:, [0, 2, 1, 5, 4, 3]]  # swap vertices 1, 2 and edges 01 <-> 02 (12 stays)
    return tri


def _closed(n_theta: int) -> None:
    if n_theta < 3:
        raise InputError(f"n_theta = {n_theta} must be at least 3 for a closed ring.")


def revolved_wedge15(
    nodes: np.ndarray, triangles: np.ndarray, n_theta: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The section revolved into a closed ring of 15-node wedges (Nastran CPENTA15 order).

    Node numbering: node ``k * n_nodes + j`` is section node j at angle theta_k = 2 pi k / n_theta;
    after those, node ``n_theta * n_nodes + k * n_corners + c`` is corner (vertex) node
    ``corners[c]`` at the half angle theta_k + pi / n_theta (the midside nodes of the wedges'
    circumferential edges). Wedge (triangle e, sector k) has its bottom face at theta_k, its top at
    theta_k+1, and nodes: 3 bottom corners, 3 top corners, 3 bottom edge midsides (1-2, 2-3, 3-1),
    3 circumferential midsides (1-4, 2-5, 3-6), 3 top edge midsides; each triangle is ordered so
    that the wedge's volume is positive.

    Parameters
    ----------
    nodes : numpy.ndarray
        Section nodes (n_nodes, 2), (r, z) in m.
    triangles : numpy.ndarray
        P2 triangles (n_elements, 6).
    n_theta : int
        Sectors round the ring.

    Returns
    -------
    tuple of 3 numpy.ndarray
        Points (n_points, 3) in m, cells (n_elements * n_theta, 15), and the corner nodes.
    """
    _closed(n_theta)
    tri = _oriented(nodes, triangles)
    corners = np.unique(tri[:, :3])
    position = np.full(len(nodes), -1)
    position[corners] = np.arange(len(corners))
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    half = theta + np.pi / n_theta
    points = np.vstack([revolved_points(nodes, theta), revolved_points(nodes[corners], half)])
    n_nodes, base = len(nodes), n_theta * len(nodes)
    cells = []
    for k in range(n_theta):
        lo, hi = k * n_nodes, ((k + 1) % n_theta) * n_nodes
        mid = base + k * len(corners)
        v, e = tri[:, :3], tri[:, [3, 4, 5]]  # edges 01, 12, 02 -> Nastran 1-2, 2-3, 3-1
        cells.append(np.column_stack([v + lo, v + hi, e + lo, position[v] + mid, e + hi]))
    return points, np.vstack(cells).astype(np.int64), corners


def ring_angles(n_theta: int) -> np.ndarray:
    """The 2 n_theta angle rows of :func:`revolved_wedge18`: theta_rho = pi rho / n_theta (even rho:
    the wedges' faces, odd rho: their middles), rad.

    Parameters
    ----------
    n_theta : int
        Sectors round the ring.

    Returns
    -------
    numpy.ndarray
        (2 n_theta,) angles, rad.
    """
    return np.pi * np.arange(2 * int(n_theta)) / int(n_theta)


def revolved_wedge18(
    nodes: np.ndarray, triangles: np.ndarray, n_theta: int
) -> tuple[np.ndarray, np.ndarray]:
    """The section revolved into a closed ring of ``n_theta`` sectors of 18-node wedges.

    The wedge is the tensor product of the P2 triangle and a quadratic line
    (:func:`femodal.fe.wedge.wedge18_shapes` order). Node numbering, row by row: node
    ``rho * n_nodes + j`` is section node j at the angle theta_rho = pi rho / n_theta,
    rho = 0 ... 2 n_theta - 1 (:func:`ring_angles`). Wedge (triangle e, sector k) has its bottom
    face on row 2k, its middle on row 2k + 1 and its top on row 2k + 2 (row 0 for the last sector).

    Parameters
    ----------
    nodes : numpy.ndarray
        Section nodes (n_nodes, 2), (r, z) in m.
    triangles : numpy.ndarray
        P2 triangles (n_elements, 6).
    n_theta : int
        Sectors round the ring.

    Returns
    -------
    tuple of 2 numpy.ndarray
        Points (2 n_theta n_nodes, 3) in m and cells (n_elements * n_theta, 18).
    """
    _closed(n_theta)
    tri = _oriented(nodes, triangles)
    n, rows = len(nodes), 2 * int(n_theta)
    cells = [
        np.column_stack([tri + 2 * k * n, tri + (2 * k + 1) * n, tri + ((2 * k + 2) % rows) * n])
        for k in range(n_theta)
    ]
    return revolved_points(nodes, ring_angles(n_theta)), np.vstack(cells).astype(np.int64)


def ring_surface(nodes: np.ndarray, triangles: np.ndarray, n_theta: int) -> np.ndarray:
    """Outer surface of :func:`revolved_wedge18`'s ring as linear triangles (n, 3) of its node
    numbers, four per section boundary edge and angle row, normals pointing out of the solid.

    Parameters
    ----------
    nodes : numpy.ndarray
        Section nodes (n_nodes, 2), (r, z) in m.
    triangles : numpy.ndarray
        P2 triangles (n_elements, 6).
    n_theta : int
        Sectors round the ring.

    Returns
    -------
    numpy.ndarray
        (n, 3) node numbers of the ring's points (no units).
    """
    tri = _oriented(nodes, triangles)
    # vertex, vertex, midside
    edges = np.concatenate([tri[:, [0, 1, 3]], tri[:, [1, 2, 4]], tri[:, [2, 0, 5]]])
    _, inverse, count = np.unique(
        np.sort(edges[:, :2], axis=1), axis=0, return_inverse=True, return_counts=True
    )
    a, b, m = edges[count[inverse.ravel()] == 1].T
    n, rows = len(nodes), 2 * int(n_theta)
    out = []
    for rho in range(rows):
        lo, hi = rho * n, ((rho + 1) % rows) * n
        out += [
            np.column_stack(t)
            for t in (
                (a + lo, m + lo, m + hi),
                (a + lo, m + hi, a + hi),
                (m + lo, b + lo, m + hi),
                (m + hi, b + lo, b + hi),
            )
        ]
    return np.vstack(out)
