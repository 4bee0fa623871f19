"""The wetted surface of an axisymmetric body: straight panels on its generating curve.

A panel is a straight piece of the section's boundary in the (r, z) half-plane; revolved, it is
a conical ring. Each carries one pressure and one normal velocity (its midpoint's), and its
normal points out of the body into the air. The surface also keeps CHIEF points, rings inside
the body where the exterior pressure field must vanish (docs/theory/sound.md#chief).

A wheel basis's surface is its section's boundary less the hub bore, where the axle sits; the
axle is either a rigid cylinder baffle (the default) or absent (:class:`AxleBaffle`). A wheelset
basis's surface is its whole boundary off the axis r = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from ..deprecation import moved_names
from ..errors import InputError

__all__ = [
    "AcousticSurface",
    "AxleBaffle",
    "NO_AXLE",
    "RIGID_AXLE",
    "polyline_surface",
    "refine_surface",
    "wetted_surface",
]

EDGES = ((0, 1, 3), (1, 2, 4), (0, 2, 5))  # corner, corner, midside of a quadratic triangle


@dataclass(frozen=True)
class AcousticSurface:
    """Panels of a generating curve, with what links them to the structure.

    Attributes
    ----------
    start, end
        Panel end points (r, z), shape (P, 2) each, m.
    normal
        Unit normals out of the body, shape (P, 2).
    chief
        CHIEF points (r, z) inside the body, shape (C, 2), m.
    edge_nodes
        The structure's nodes (corner, midside, corner) of the quadratic FE edge the panel lies
        on, shape (P, 3); -1 where the panel does not move (an axle baffle) or the surface has
        no structure.
    span
        Where the panel's start and end lie on its edge, from the first corner (0) to the
        second (1), shape (P, 2): its displacement is the edge's quadratic interpolation at the
        mean.
    """

    start: np.ndarray
    end: np.ndarray
    normal: np.ndarray
    chief: np.ndarray
    edge_nodes: np.ndarray
    span: np.ndarray

    @property
    def n_panels(self) -> int:
        """Number of panels."""
        return len(self.start)

    @property
    def midpoint(self) -> np.ndarray:
        """Panel midpoints (r, z), shape (P, 2), m."""
        return 0.5 * (self.start + self.end)

    @property
    def length(self) -> np.ndarray:
        """Panel lengths, shape (P,), m."""
        return np.linalg.norm(self.end - self.start, axis=1)

    @property
    def ring_area(self) -> np.ndarray:
        """∫ r ds of each panel, shape (P,), m^2 (the revolved area over 2π)."""
        return self.length * 0.5 * (self.start[:, 0] + self.end[:, 0])

    @property
    def rigid(self) -> np.ndarray:
        """Panels that do not move, shape (P,), bool."""
        return self.edge_nodes[:, 0] < 0

    @property
    def area_m2(self) -> float:
        """Area of the revolved surface, m^2 (rigid panels included)."""
        return float(2.0 * np.pi * self.ring_area.sum())

    @property
    def r_max_m(self) -> float:
        """Largest radius of the surface, m."""
        return float(max(self.start[:, 0].max(), self.end[:, 0].max()))

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Which points (r, z) lie inside the body (a ray towards +r crosses the panels an odd
        number of times), shape (T,), bool.

        Parameters
        ----------
        points
            Points (r, z), shape (T, 2), m.

        Returns
        -------
        numpy.ndarray
            True inside.
        """
        r, z = np.asarray(points, float).T[:, :, None]
        (r0, z0), (r1, z1) = self.start.T[:, None, :], self.end.T[:, None, :]
        straddles = (z0 > z) != (z1 > z)
        with np.errstate(divide="ignore", invalid="ignore"):
            crossing = r0 + (z - z0) * (r1 - r0) / (z1 - z0)
        return (np.sum(straddles & (crossing > r), axis=1) % 2) == 1

    def displacement(self, shapes: np.ndarray) -> np.ndarray:
        """Displacement (U_r, U_theta, U_z) at every panel's midpoint for section shapes at the
        nodes, interpolated quadratically along the FE edge.

        Parameters
        ----------
        shapes
            Shape (modes, n_nodes, 3).

        Returns
        -------
        numpy.ndarray
            Shape (modes, P, 3), the shapes' units (zero on rigid panels).
        """
        live = ~self.rigid
        weights = quadratic_weights(self.span[live].mean(axis=1))  # (live, 3)
        out = np.zeros((len(shapes), self.n_panels, 3))
        out[:, live] = np.einsum("mpkc,pk->mpc", shapes[:, self.edge_nodes[live]], weights)
        return out

    def normal_displacement(self, shapes: np.ndarray) -> np.ndarray:
        """Normal displacement of every panel for section shapes (U_r, U_theta, U_z) at nodes.

        Parameters
        ----------
        shapes
            Shape (modes, n_nodes, 3).

        Returns
        -------
        numpy.ndarray
            Shape (modes, P), the shapes' units (zero on rigid panels).
        """
        u = self.displacement(shapes)
        return u[..., 0] * self.normal[:, 0] + u[..., 2] * self.normal[:, 1]


@dataclass(frozen=True)
class AxleBaffle:
    """What fills a wheel's hub bore in the radiation model.

    Attributes
    ----------
    present
        True: a rigid cylinder of the bore's radius runs from the hub to ``inboard_m`` and
        ``outboard_m`` (z of its flat ends, m; z > 0 towards the field side) and takes part in
        the scattering; False: no axle, the bore is open and its (clamped) surface is wetted.
    inboard_m, outboard_m
        Axial positions of the cylinder's end caps, m (the track centre and the axle end).
    """

    present: bool = True
    inboard_m: float = -0.75
    outboard_m: float = 0.25


RIGID_AXLE = AxleBaffle()
NO_AXLE = AxleBaffle(present=False)


def polyline_surface(
    points: np.ndarray, chief: np.ndarray, panels_per_segment: int = 1
) -> AcousticSurface:
    """A surface from its generating curve, walked with the body on the left in (r, z).

    Parameters
    ----------
    points
        Curve points (r, z), shape (N, 2), m; for a closed body from the axis to the axis:
        from the bottom pole up the outside.
    chief
        CHIEF points inside the body, shape (C, 2), m.
    panels_per_segment
        Panels each segment is split into.

    Returns
    -------
    AcousticSurface
        Panels given by their geometry only (no structure: velocities are given per panel).
    """
    points = np.asarray(points, float)
    start, end = points[:-1], points[1:]
    tangent = end - start
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    surface = AcousticSurface(
        start=start,
        end=end,
        normal=normal,
        chief=np.asarray(chief, float).reshape(-1, 2),
        edge_nodes=np.full((len(start), 3), -1),
        span=np.tile([0.0, 1.0], (len(start), 1)),
    )
    outside = ~surface.contains(surface.chief)
    if outside.any():
        raise InputError(
            f"sound CHIEF point {surface.chief[outside][0].tolist()} lies outside the body: its "
            "equation would be false there; give points inside the generating curve."
        )
    return refine_surface(surface, panels_per_segment)


def quadratic_weights(t: np.ndarray) -> np.ndarray:
    """Quadratic edge shape functions (corner, midside, corner) at t in [0, 1], shape (..., 3).

    Parameters
    ----------
    t : numpy.ndarray
        Edge parameters, dimensionless.

    Returns
    -------
    numpy.ndarray
        (..., 3) weights, dimensionless.
    """
    t = np.asarray(t, float)[..., None]
    return np.concatenate([2 * (t - 0.5) * (t - 1), 4 * t * (1 - t), 2 * t * (t - 0.5)], -1)


def refine_surface(surface: AcousticSurface, pieces: int | np.ndarray) -> AcousticSurface:
    """Each panel split into ``pieces`` equal panels (an int, or one count per panel).

    Parameters
    ----------
    surface : AcousticSurface
        The surface, m.
    pieces : int or numpy.ndarray
        Panels each panel becomes.

    Returns
    -------
    AcousticSurface
        The refined surface (m); displacements interpolate linearly along the old panels.
    """
    pieces = np.broadcast_to(np.asarray(pieces, int), (surface.n_panels,))
    if np.all(pieces == 1):
        return surface
    owner = np.repeat(np.arange(surface.n_panels), pieces)
    local = np.concatenate([np.arange(c) for c in pieces])
    t = np.column_stack([local, local + 1]) / pieces[owner, None]
    d = surface.end - surface.start
    s0, s1 = surface.span[owner, :1], surface.span[owner, 1:]
    return AcousticSurface(
        start=surface.start[owner] + t[:, :1] * d[owner],
        end=surface.start[owner] + t[:, 1:] * d[owner],
        normal=surface.normal[owner],
        chief=surface.chief,
        edge_nodes=surface.edge_nodes[owner],
        span=s0 + t * (s1 - s0),
    )


def _boundary_edges(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edges of quadratic triangles that belong to one triangle: (corner, mid, corner) rows and
    the opposite corner of each (which side the body is on)."""
    edges = np.vstack([triangles[:, [a, m, b]] for a, b, m in EDGES])
    opposite = np.concatenate([triangles[:, 3 - a - b] for a, b, _ in EDGES])
    key = np.sort(edges[:, [0, 2]], axis=1)
    _, first, counts = np.unique(key, axis=0, return_index=True, return_counts=True)
    lone = first[counts == 1]
    return edges[lone], opposite[lone]


def _chief_points(nodes: np.ndarray, triangles: np.ndarray, count: int) -> np.ndarray:
    """Triangle centroids spread over the section (farthest-point order), the deepest first."""
    centroid = nodes[triangles[:, :3]].mean(axis=1)
    boundary = shapely.MultiPoint(nodes[np.unique(_boundary_edges(triangles)[0])])
    depth = shapely.distance(shapely.points(centroid), boundary)
    candidates = centroid[depth >= 0.5 * depth.max()] if len(centroid) > count else centroid
    chosen = [int(np.argmax(depth[depth >= 0.5 * depth.max()]))] if len(centroid) > count else [0]
    gap = np.linalg.norm(candidates - candidates[chosen[0]], axis=1)
    while len(chosen) < min(count, len(candidates)):
        chosen.append(int(np.argmax(gap)))
        gap = np.minimum(gap, np.linalg.norm(candidates - candidates[chosen[-1]], axis=1))
    return candidates[chosen]


def _baffle(bore: np.ndarray, axle: AxleBaffle, count: int) -> tuple[list, np.ndarray]:
    """The rigid axle's two generating curves (end cap and cylinder each side of the hub, the
    body on their left) and its CHIEF points."""
    r_b = float(bore[:, 0].mean())
    z0, z1 = float(bore[:, 1].min()), float(bore[:, 1].max())
    if not axle.inboard_m < z0 or not axle.outboard_m > z1:
        raise InputError(
            f"sound axle: the baffle's ends ({axle.inboard_m}, {axle.outboard_m}) m must lie "
            f"either side of the hub ({z0:.4f} .. {z1:.4f} m); move inboard_m below and "
            "outboard_m above it."
        )
    curves = (
        [(0.0, axle.inboard_m), (r_b, axle.inboard_m), (r_b, z0)],
        [(r_b, z1), (r_b, axle.outboard_m), (0.0, axle.outboard_m)],
    )
    rng = np.random.default_rng(0)
    z = np.linspace(axle.inboard_m, axle.outboard_m, count + 2)[1:-1]
    chief = np.column_stack([r_b * rng.uniform(0.2, 0.8, count), z])
    return [np.array(c) for c in curves], chief


def wetted_surface(
    basis, panel_m: float, axle: AxleBaffle = RIGID_AXLE, chief_count: int = 24
) -> AcousticSurface:
    """The wetted surface of a wheel or wheelset basis, in panels no longer than ``panel_m``.

    Parameters
    ----------
    basis
        A :class:`~femodal.basis.modal.ModalBasis` (its mesh and its node set ``hub_bore``).
    panel_m
        Longest panel, m (a sixth of the shortest wavelength keeps σ within about 1 %).
    axle
        What fills a wheel's hub bore (ignored for a wheelset, whose axle is in the mesh).
    chief_count
        CHIEF points in the section (and as many again along a rigid axle).

    Returns
    -------
    AcousticSurface
        Panels on the FE boundary edges (one per quadratic edge, split to ``panel_m``; their
        ends on the edge's quadratic curve).
    """
    if not panel_m > 0:
        raise InputError(f"sound panel size: {panel_m} m must be > 0.")
    nodes, triangles = basis.nodes, basis.triangles
    edges, opposite = _boundary_edges(triangles)
    on_axis = np.all(nodes[edges][..., 0] < 1e-9, axis=1)
    bore = np.zeros(len(nodes), bool)
    if "hub_bore" in basis.node_set_names:
        bore[basis.node_set("hub_bore")] = True
    in_bore = np.all(bore[edges], axis=1)
    keep = ~on_axis & ~(in_bore & axle.present)
    if not keep.any():
        raise InputError("sound basis: the basis has no wetted surface (no boundary edges).")
    edges, opposite = edges[keep], opposite[keep]
    corner = nodes[edges]  # (E, 3, 2): corner, mid, corner
    length = np.linalg.norm(corner[:, 2] - corner[:, 0], axis=1)
    pieces = np.maximum(1, np.ceil(length / panel_m)).astype(int)
    owner = np.repeat(np.arange(len(edges)), pieces)
    local = np.concatenate([np.arange(c) for c in pieces])
    span = np.column_stack([local, local + 1]) / pieces[owner, None]
    start = np.einsum("pk,pkd->pd", quadratic_weights(span[:, 0]), corner[owner])
    end = np.einsum("pk,pkd->pd", quadratic_weights(span[:, 1]), corner[owner])
    tangent = end - start
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    inside = nodes[opposite[owner]] - start
    normal[np.einsum("ij,ij->i", inside, normal) > 0] *= -1.0
    edge_nodes = edges[owner]
    chief = _chief_points(nodes, triangles, chief_count)
    if axle.present and bore.any():
        curves, axle_chief = _baffle(nodes[bore], axle, chief_count)
        for curve in curves:
            baffle = polyline_surface(curve, np.empty((0, 2)))
            baffle = refine_surface(baffle, np.ceil(baffle.length / panel_m))
            start = np.vstack([start, baffle.start])
            end = np.vstack([end, baffle.end])
            normal = np.vstack([normal, baffle.normal])
            edge_nodes = np.vstack([edge_nodes, baffle.edge_nodes])
            span = np.vstack([span, baffle.span])
        chief = np.vstack([chief, axle_chief])
    return AcousticSurface(
        start=start, end=end, normal=normal, chief=chief, edge_nodes=edge_nodes, span=span
    )


# the resampling of the surface for a frequency moved to femodal.sound.resample in 0.2
__getattr__ = moved_names(
    __name__,
    ("resampled_surface", "surface_at", "GEOMETRY_PANEL_M", "RIGID_PANEL_M", "CORNER_DEG"),
    "femodal.sound.resample",
)
