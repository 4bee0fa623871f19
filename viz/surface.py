"""The wheel as a revolved 3D surface (trimesh) and its mode shapes on it, lengths in metres."""

from __future__ import annotations

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.basis.revolve import mode_displacement, revolved_points
from femodal.errors import InputError

__all__ = ["outline_loops", "revolved_surface", "surface_displacement", "pappus_volume"]

# scikit-fem P2 triangles: 3 vertices, then edges 01, 12, 02
_EDGE_MID = {(0, 1): 3, (1, 2): 4, (0, 2): 5}


def outline_loops(triangles: np.ndarray) -> list[np.ndarray]:
    """Closed boundary loops of a P2 triangulation as node indices (vertices and mid-side nodes),
    each counter-clockwise in (r, z) is not guaranteed: see :func:`revolved_surface`.

    Parameters
    ----------
    triangles : numpy.ndarray
        P2 triangles (n, 6).

    Returns
    -------
    list of numpy.ndarray
        Node indices per loop (no units).
    """
    edges = {}
    for t in triangles:
        for (i, j), m in _EDGE_MID.items():
            key = (min(t[i], t[j]), max(t[i], t[j]))
            edges.setdefault(key, []).append(int(t[m]))
    boundary = {k: v[0] for k, v in edges.items() if len(v) == 1}
    neighbours: dict[int, list[int]] = {}
    for a, b in boundary:
        neighbours.setdefault(a, []).append(b)
        neighbours.setdefault(b, []).append(a)
    loops, seen = [], set()
    for start in sorted(neighbours):
        if start in seen:
            continue
        loop, prev, cur = [start], None, start
        seen.add(start)
        while True:
            nxt = [n for n in neighbours[cur] if n != prev]
            if not nxt:
                raise InputError("the section boundary is not a closed loop.")
            prev, cur = cur, nxt[0]
            loop.append(boundary[(min(prev, cur), max(prev, cur))])
            if cur == start:
                break
            loop.append(cur)
            seen.add(cur)
        loops.append(np.array(loop))
    return loops


def _thin(loop: np.ndarray, max_points: int | None) -> np.ndarray:
    if max_points is None or len(loop) <= max_points:
        return loop
    return loop[np.linspace(0, len(loop), max_points, endpoint=False).astype(int)]


def revolved_surface(basis: ModalBasis, n_theta: int = 64, max_loop_points: int | None = None):
    """The watertight surface of the revolved section (one closed ring per boundary loop).

    Returns ``(trimesh.Trimesh, loops)``: vertices are ordered loop-major, angle-major within a
    loop (``angle * len(loop) + point``), so displacements from :func:`surface_displacement` line
    up.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    n_theta : int
        Angles.
    max_loop_points : int, optional
        Points per loop.

    Returns
    -------
    tuple
        (trimesh.Trimesh in m, loops).
    """
    import trimesh  # lazy: trimesh loads only when this runs (start-up time)

    if n_theta < 3:
        raise InputError(f"n_theta = {n_theta} must be at least 3.")
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    loops = [_thin(l, max_loop_points) for l in outline_loops(basis.triangles)]
    verts, faces, base = [], [], 0
    for loop in loops:
        m = len(loop)
        verts.append(revolved_points(basis.nodes[loop], theta))
        k, j = np.meshgrid(np.arange(n_theta), np.arange(m), indexing="ij")
        a = k * m + j
        b = ((k + 1) % n_theta) * m + j
        c = ((k + 1) % n_theta) * m + (j + 1) % m
        d = k * m + (j + 1) % m
        faces.append(
            base
            + np.concatenate(
                [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
            )
        )
        base += n_theta * m
    mesh = trimesh.Trimesh(np.vstack(verts), np.vstack(faces), process=False)
    if mesh.volume < 0:
        mesh.invert()
    return mesh, loops


def surface_displacement(
    basis: ModalBasis, mode: int, loops: list[np.ndarray], n_theta: int, member: str = "S"
) -> np.ndarray:
    """Mode-shape displacement at the vertices of :func:`revolved_surface`, shape (n_vertices,
    3).

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    mode : int
        The mode.
    loops : list of numpy.ndarray
        The loops.
    n_theta : int
        Angles.
    member : str
        ``S`` or ``A``.

    Returns
    -------
    numpy.ndarray
        (n_vertices, 3), kg^-1/2.
    """
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    return np.vstack([mode_displacement(basis, mode, theta, member, loop) for loop in loops])


def pappus_volume(basis: ModalBasis) -> float:
    """2 pi r_centroid A of the section from its boundary polygon (mid-side nodes included), m^3.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m).

    Returns
    -------
    float
        Volume, m^3.
    """
    total = 0.0
    for loop in outline_loops(basis.triangles):
        r, z = basis.nodes[loop, 0], basis.nodes[loop, 1]
        r1, z1 = np.roll(r, -1), np.roll(z, -1)
        total += np.sum((r + r1) * (r * z1 - r1 * z)) / 6.0  # integral of r dA (Green)
    return float(2 * np.pi * abs(total))
