"""Cross-sections of solids of revolution in the (r, z) half-plane (metres).

A :class:`Section` is a set of material :class:`Region` outlines that tile the
cross-section, named :class:`BoundaryPart` chains on its outer boundary (hub bore,
tread, flange, ...) and the nominal contact point. Boundary facets that lie on no
named part belong to ``"faces"``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, Point

from ..errors import InputError
from ..materials import Material, validate_material
from .outlines import (
    outline_polygon,
    read_outline_csv,
    simplify_outline,
    validate_outline,
)

__all__ = [
    "scale_section",
    "hub_bore_part",
    "Region",
    "BoundaryPart",
    "outline_chain",
    "Section",
    "DEFAULT_PART",
    "validate_outline",
    "validate_section",
    "read_outline_csv",
    "section_area",
    "section_mass",
    "outline_polygon",
    "rectangle_section",
    "simplify_outline",
]

DEFAULT_PART = "faces"


@dataclass(frozen=True, kw_only=True)
class Region:
    """A material region of a section.

    Attributes
    ----------
    name
        Region name (becomes a physical group of the mesh).
    outline
        Closed outline, shape (n_points, 2), columns (r, z) in metres; the first point
        is not repeated at the end.
    material
        Key into :attr:`Section.materials` (SI material constants: Pa, kg/m^3).
    """

    name: str
    outline: np.ndarray
    material: str


@dataclass(frozen=True, kw_only=True)
class BoundaryPart:
    """A named chain of outer-boundary points of a section.

    Attributes
    ----------
    name : str
        Part name (``tread``, ``flange``, ``hub_bore``, ...): a tag of the mesh's facets.
    points : ndarray
        Shape (n_points, 2), (r, z) in metres, along the outline.
    """

    name: str
    points: np.ndarray


@dataclass(frozen=True, kw_only=True)
class Section:
    """A validated cross-section, ready to mesh.

    Attributes
    ----------
    regions
        Material regions; together they tile the section without overlap.
    materials
        Material for every region's ``material`` key.
    parts
        Named boundary chains; facets on none of them are ``"faces"``.
    contact_point
        Nominal contact point (r, z) in metres, on the outer boundary.
    refine_parts
        Names of the parts along which the mesh is refined (the tread and flange).
    axisymmetric
        True for (r, z) sections of solids of revolution, False for prismatic (y, z) sections.
    mirrored
        The section is symmetric about its first coordinate's zero (y = 0): the mesh is made
        mirror-symmetric too, so that symmetric and antisymmetric responses do not mix.
    """

    regions: tuple[Region, ...]
    materials: Mapping[str, Material]
    parts: tuple[BoundaryPart, ...] = ()
    contact_point: tuple[float, float] | None = None
    refine_parts: tuple[str, ...] = field(default=("tread", "flange"))
    axisymmetric: bool = True
    mirrored: bool = False

    def part(self, name: str) -> BoundaryPart:
        """The boundary part called ``name``."""
        for p in self.parts:
            if p.name == name:
                return p
        known = [p.name for p in self.parts] + [DEFAULT_PART]
        raise InputError(f"boundary part '{name}' does not exist; known parts: {known}.")


def validate_section(section: Section) -> Section:
    """Check a section as a whole; return it unchanged or raise :class:`InputError`.

    Parameters
    ----------
    section : Section
        The section (m): regions, parts, materials and the contact point.

    Returns
    -------
    Section
        ``section`` itself, valid (SI units unchanged).
    """
    if not section.regions:
        raise InputError("section: needs at least one region.")
    names = [r.name for r in section.regions]
    if len(set(names)) != len(names):
        raise InputError(f"section: region names must be unique, got {names}.")
    polys = []
    for region in section.regions:
        # stored outlines are closed implicitly
        closed = np.vstack([region.outline, region.outline[:1]])
        validate_outline(closed, where=f"region '{region.name}'", half_plane=section.axisymmetric)
        if region.material not in section.materials:
            raise InputError(
                f"region '{region.name}': material '{region.material}' is not defined; "
                f"defined materials: {sorted(section.materials)}."
            )
        polys.append(outline_polygon(region.outline))
    for key, material in section.materials.items():
        validate_material(
            material, where=f"material '{key}'", massless_allowed=not section.axisymmetric
        )
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            overlap = polys[i].intersection(polys[j]).area
            if overlap > 1e-9 * min(polys[i].area, polys[j].area) + 1e-14:
                raise InputError(
                    f"regions '{names[i]}' and '{names[j]}' overlap by {overlap:.3g} m^2; "
                    f"regions must only share their boundaries."
                )
    union = shapely.union_all([p.buffer(1e-9) for p in polys])
    if union.geom_type != "Polygon":
        raise InputError(
            f"section: regions {names} do not form one connected body; make them share boundaries."
        )
    if section.contact_point is not None:
        distance = union.exterior.distance(Point(section.contact_point))
        if distance > 1e-6:
            raise InputError(
                f"section: contact point {tuple(section.contact_point)} is {distance:.3g} m from "
                f"the outer "
                f"boundary; put it on the tread."
            )
    return section


def hub_bore_part(regions: Sequence[Region], tol_m: float = 1e-9) -> BoundaryPart | None:
    """The hub bore of a section given as outlines: its points at the smallest radius.

    Parameters
    ----------
    regions : sequence of Region
        The section's regions, (r, z) outlines in metres.
    tol_m : float
        Points within this distance of the smallest radius belong to the bore, m.

    Returns
    -------
    BoundaryPart or None
        Part ``hub_bore`` with the bore's points sorted by z, or None where fewer than two
        points lie at the smallest radius (no straight bore).
    """
    outline = np.vstack([r.outline for r in regions])
    bore = outline[np.abs(outline[:, 0] - outline[:, 0].min()) < tol_m]
    if len(bore) < 2:
        return None
    return BoundaryPart(name="hub_bore", points=bore[np.argsort(bore[:, 1])])


def outline_chain(outline: np.ndarray, start, end) -> np.ndarray:
    """The points of a closed outline from the point nearest ``start`` to the one nearest
    ``end``, the shorter way round: a boundary part given by its two ends (e.g. the tread from
    the flange root to the field-side face).

    Parameters
    ----------
    outline : ndarray
        Closed (r, z) outline, shape (n, 2), m (last point may repeat the first).
    start, end : sequence of 2 float
        The part's ends, (r, z) in m; each is moved to the nearest outline point.

    Returns
    -------
    ndarray
        The chain, shape (k, 2), m, from ``start`` to ``end``.
    """
    ring = np.asarray(outline, dtype=float)
    if np.allclose(ring[0], ring[-1]):
        ring = ring[:-1]
    i, j = (int(np.argmin(np.hypot(*(ring - np.asarray(p, float)).T))) for p in (start, end))
    if i == j:
        raise InputError(f"a part from {list(start)} to {list(end)} has both ends at one point.")
    n = len(ring)
    forward = ring[(i + np.arange((j - i) % n + 1)) % n]
    backward = ring[(i - np.arange((i - j) % n + 1)) % n]

    def length(chain):
        return float(np.hypot(*np.diff(chain, axis=0).T).sum())

    return forward if length(forward) <= length(backward) else backward


def section_area(section: Section) -> float:
    """Cross-section area of a section.

    Parameters
    ----------
    section : Section
        The section, lengths in m.

    Returns
    -------
    float
        The area of all regions, m^2.
    """
    return float(sum(outline_polygon(r.outline).area for r in section.regions))


def section_mass(section: Section) -> float:
    """Mass of the solid of revolution of a section (Pappus): rho 2 pi times the integral of r dA.

    Parameters
    ----------
    section : Section
        The section, lengths in m, densities in kg/m^3.

    Returns
    -------
    float
        The mass, kg.
    """
    total = 0.0
    for region in section.regions:
        poly = outline_polygon(region.outline)
        total += section.materials[region.material].rho * 2 * np.pi * poly.area * poly.centroid.x
    return float(total)


def segment_part_names(section: Section, a: np.ndarray, b: np.ndarray, tol: float) -> np.ndarray:
    """Part name of each boundary segment a[i]-b[i] (shape (n, 2) each, metres).

    Parameters
    ----------
    section : Section
        The section with its named boundary parts, m.
    a, b : numpy.ndarray
        The segments' ends (n, 2), m.
    tol : float
        Distance within which a segment lies on a part, m.

    Returns
    -------
    numpy.ndarray
        The part name of each segment (``faces`` where none), str.
    """
    mids = 0.5 * (a + b)
    names = np.full(len(mids), DEFAULT_PART, dtype=object)
    best = np.full(len(mids), np.inf)
    for part in section.parts:
        line = LineString(part.points)
        d = np.maximum(
            shapely.distance(shapely.points(mids), line),
            np.maximum(
                shapely.distance(shapely.points(a), line), shapely.distance(shapely.points(b), line)
            ),
        )
        hit = (d < tol) & (d < best)
        names[hit] = part.name
        best[hit] = d[hit]
    return names


def rectangle_section(
    r_inner_m: float, r_outer_m: float, z_min_m: float, z_max_m: float, material: Material
) -> Section:
    """A rectangular section (annular plate, disc, thick cylinder); lengths in metres.

    The inner edge r = ``r_inner_m`` is the part ``hub_bore`` (clamped by default), the
    outer edge is ``tread`` and the contact point is its middle.

    Parameters
    ----------
    r_inner_m, r_outer_m : float
        Inner and outer radius, m.
    z_min_m, z_max_m : float
        Axial extent, m.
    material : Material
        Its material (Pa, kg/m^3).

    Returns
    -------
    Section
        One region, with parts ``hub_bore``, ``tread`` and ``faces``; lengths in m.
    """
    outline = np.array(
        [[r_inner_m, z_min_m], [r_outer_m, z_min_m], [r_outer_m, z_max_m], [r_inner_m, z_max_m]]
    )
    outline = validate_outline(np.vstack([outline, outline[:1]]), where="rectangle")
    parts = (
        BoundaryPart(
            name="hub_bore", points=np.array([[r_inner_m, z_min_m], [r_inner_m, z_max_m]])
        ),
        BoundaryPart(name="tread", points=np.array([[r_outer_m, z_min_m], [r_outer_m, z_max_m]])),
    )
    section = Section(
        regions=(Region(name="section", outline=outline, material=material.name),),
        materials={material.name: material},
        parts=parts,
        contact_point=(float(r_outer_m), 0.5 * (z_min_m + z_max_m)),
        refine_parts=(),
    )
    return validate_section(section)


def scale_section(section: Section, factor: float) -> Section:
    """The section with every coordinate multiplied by ``factor`` (geometric similarity: the
    natural frequencies of a scaled solid scale by 1 / factor).

    Parameters
    ----------
    section : Section
        The section, m.
    factor : float
        The scale, dimensionless.

    Returns
    -------
    Section
        The scaled section, m (materials unchanged).
    """
    if not factor > 0:
        raise InputError(f"scale factor {factor} must be positive.")
    regions = tuple(replace(r, outline=np.asarray(r.outline) * factor) for r in section.regions)
    parts = tuple(replace(p, points=np.asarray(p.points) * factor) for p in section.parts)
    contact = (
        None if section.contact_point is None else tuple(factor * v for v in section.contact_point)
    )
    return replace(section, regions=regions, parts=parts, contact_point=contact)
