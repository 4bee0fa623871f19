"""Where on a section things are (SI units, metres): its soft layers and the region that carries the
contact point, the hub, web and rim of a wheel, the rim's nodes and the radial mid-line along
which nodal circles are counted."""

from __future__ import annotations

from typing import Sequence

import numpy as np
from shapely.geometry import LineString

from ..geometry.section import Section, outline_polygon

__all__ = [
    "SOFT_LAYER_RATIO",
    "RIM_DEPTH_SHARE",
    "WHEEL_PARTS",
    "soft_regions",
    "contact_region",
    "wheel_parts",
    "rim_nodes",
    "radial_midline",
]


SOFT_LAYER_RATIO = 0.01


RIM_DEPTH_SHARE = 0.15


WHEEL_PARTS = ("hub", "web", "rim")


def soft_regions(section: Section) -> tuple[str, ...]:
    """Names of the regions whose Young's modulus is below ``SOFT_LAYER_RATIO`` of the stiffest.

    Parameters
    ----------
    section : Section
        The section, with its materials (Pa).

    Returns
    -------
    tuple of str
        The soft layers (rubber of a resilient wheel); empty for a one-material section.
    """
    moduli = {region.name: section.materials[region.material].E for region in section.regions}
    stiffest = max(moduli.values())
    return tuple(name for name, E in moduli.items() if E < SOFT_LAYER_RATIO * stiffest)


def contact_region(section: Section) -> str:
    """Name of the region whose outline carries the contact point.

    Parameters
    ----------
    section : Section
        The section, with its contact point (r, z) in m.

    Returns
    -------
    str
        The region nearest the contact point (the tyre of a resilient wheel).
    """
    from shapely.geometry import Point

    point = Point(section.contact_point)
    return min(
        section.regions, key=lambda region: outline_polygon(region.outline).distance(point)
    ).name


def wheel_parts(
    nodes: np.ndarray, triangles: np.ndarray, contact_point: Sequence[float]
) -> dict[str, np.ndarray]:
    """Element indices of the hub, web and rim by the radius of each triangle's centroid.

    The rim as in :func:`rim_nodes`, the hub within the same share of the bore-to-contact distance
    above the bore, the web between.

    Parameters
    ----------
    nodes : numpy.ndarray
        Mesh nodes (n_nodes, 2), (r, z) in m.
    triangles : numpy.ndarray
        Node indices per element (n_elements, 6).
    contact_point : sequence of float
        The contact point (r, z), m.

    Returns
    -------
    dict of str to numpy.ndarray
        ``hub``, ``web`` and ``rim`` element indices (no units).
    """
    r = nodes[triangles[:, :3], 0].mean(axis=1)
    hub_top, rim_foot = _part_radii(nodes, contact_point)
    return {
        "hub": np.flatnonzero(r <= hub_top),
        "web": np.flatnonzero((r > hub_top) & (r < rim_foot)),
        "rim": np.flatnonzero(r >= rim_foot),
    }


def _part_radii(nodes: np.ndarray, contact_point: Sequence[float]) -> tuple[float, float]:
    """Top of the hub and foot of the rim: ``RIM_DEPTH_SHARE`` of the bore-to-contact distance
    above the bore and below the contact radius."""
    r_contact, r_bore = contact_point[0], nodes[:, 0].min()
    band = RIM_DEPTH_SHARE * (r_contact - r_bore)
    return r_bore + band, r_contact - band


def rim_nodes(nodes: np.ndarray, contact_point: Sequence[float]) -> np.ndarray:
    """Indices of the nodes of the rim.

    The rim is within ``RIM_DEPTH_SHARE`` of the bore-to-contact distance below the contact radius,
    and everything above it (the flange).

    Parameters
    ----------
    nodes : numpy.ndarray
        Mesh nodes (n_nodes, 2), (r, z) in m.
    contact_point : sequence of float
        The contact point (r, z), m.

    Returns
    -------
    numpy.ndarray
        Node indices (no units).
    """
    return np.flatnonzero(nodes[:, 0] >= _part_radii(nodes, contact_point)[1])


def radial_midline(section: Section, n_points: int = 160) -> np.ndarray:
    """Points along the middle of the section from the bore to the flange tip.

    At each radius the section's axial chord nearest to the previous midpoint is taken, so the line
    follows the web of a wheel.

    Parameters
    ----------
    section : Section
        The section, m.
    n_points : int
        Radii sampled.

    Returns
    -------
    numpy.ndarray
        (at most n_points, 2): (r, z) in m.
    """
    poly = outline_polygon(section.regions[0].outline)
    for region in section.regions[1:]:
        poly = poly.union(outline_polygon(region.outline))
    r_min, z_min, r_max, z_max = poly.bounds
    radii = np.linspace(r_min, r_max, n_points + 2)[1:-1]
    points, previous = [], None
    for r in radii:
        chord = poly.intersection(LineString([(r, z_min - 1), (r, z_max + 1)]))
        pieces = getattr(chord, "geoms", [chord])
        mids = [
            0.5 * (g.bounds[1] + g.bounds[3]) for g in pieces if not g.is_empty and g.length > 0
        ]
        if not mids:
            continue
        z = mids[0] if previous is None else min(mids, key=lambda m: abs(m - previous))
        points.append((r, z))
        previous = z
    return np.asarray(points)
