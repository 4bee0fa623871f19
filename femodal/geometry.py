"""Cross-sections of solids of revolution in the (r, z) half-plane (metres).

A :class:`Section` is a set of material :class:`Region` outlines that tile the
cross-section, named :class:`BoundaryPart` chains on its outer boundary (hub bore,
tread, flange, ...) and the nominal contact point. Boundary facets that lie on no
named part belong to ``"faces"``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.validation import explain_validity

from .errors import InputError
from .materials import Material, validate_material

__all__ = [
    "scale_section",
    "hub_bore_part",
    "Region",
    "BoundaryPart",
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
MAX_PLAUSIBLE_SIZE_M = 5.0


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


def outline_polygon(outline: np.ndarray) -> Polygon:
    """A shapely polygon of an (n, 2) outline in (r, z)."""
    return Polygon(np.asarray(outline, dtype=float))


def validate_outline(points, where: str = "outline", half_plane: bool = True) -> np.ndarray:
    """Check and normalise a closed outline of (r, z) points in metres.

    The outline may repeat its first point at the end; a small gap between the last
    and first points (at most five typical segment lengths) is closed, a larger one
    is an error. Consecutive duplicate points are dropped.

    Parameters
    ----------
    points
        Array-like of shape (n_points, 2), columns (r, z) in metres.
    where
        Name of the field, used in error messages.
    half_plane
        True for sections of solids of revolution (r >= 0 required); False for prismatic
        sections in the (y, z) plane (rails).

    Returns
    -------
    numpy.ndarray
        Shape (n, 2), m, counter-clockwise in the (r, z) plane, first point not repeated.
    """
    try:
        pts = np.asarray(points, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(
            f"{where}: points must be numbers, a list of [r, z] pairs in metres."
        ) from exc
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise InputError(
            f"{where}: expected a list of [r, z] pairs (shape (n, 2)), got shape {pts.shape}."
        )
    if not np.all(np.isfinite(pts)):
        raise InputError(f"{where}: contains non-finite coordinates (NaN or inf).")
    size = float(np.abs(pts).max()) if pts.size else 0.0
    if size > MAX_PLAUSIBLE_SIZE_M:
        raise InputError(
            f"{where}: coordinates up to {size:g} look like millimetres; femodal uses metres "
            f"(divide by 1000)."
        )
    if half_plane and np.any(pts[:, 0] < 0):
        i = int(np.argmin(pts[:, 0]))
        raise InputError(
            f"{where}: point {i} has r = {pts[i, 0]:g} m < 0; the section lies in the half-plane r "
            f">= 0 "
            f"(first column is the radius)."
        )
    keep = np.ones(len(pts), dtype=bool)
    keep[1:] = np.any(np.abs(np.diff(pts, axis=0)) > 1e-12, axis=1)
    pts = pts[keep]
    explicitly_closed = len(pts) >= 2 and np.allclose(pts[0], pts[-1], atol=1e-12)
    if explicitly_closed:
        pts = pts[:-1]
    if len(pts) < 3:
        raise InputError(f"{where}: needs at least 3 distinct points, got {len(pts)}.")
    segment = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    gap = float(np.linalg.norm(pts[-1] - pts[0]))
    if (
        not explicitly_closed
        and gap > 5 * float(np.median(segment))
        and gap > 1e-3 * float(np.ptp(pts, axis=0).max())
    ):
        raise InputError(
            f"{where}: the outline is open: its last point {pts[-1].tolist()} is {gap:.4g} m from "
            f"its "
            f"first point {pts[0].tolist()}; give a closed outline (repeat the first point at the "
            f"end)."
        )
    poly = Polygon(pts)
    if not poly.is_valid:
        raise InputError(
            f"{where}: the outline is self-intersecting or otherwise invalid "
            f"({explain_validity(poly)}); "
            f"fix the point order so that edges do not cross."
        )
    perimeter = poly.length
    if poly.area <= 1e-6 * perimeter**2:
        raise InputError(
            f"{where}: degenerate region (area {poly.area:.3g} m^2 for a perimeter of "
            f"{perimeter:.3g} m); "
            f"the outline must enclose a finite area."
        )
    if not shapely.is_ccw(poly.exterior):
        pts = pts[::-1]
    return pts


def validate_section(section: Section) -> Section:
    """Check a section as a whole; return it unchanged or raise :class:`InputError`."""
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


def read_outline_csv(path: str | Path, half_plane: bool = True) -> np.ndarray:
    """Read an outline from a CSV file with two coordinate columns in metres.

    A header line is allowed; columns are (r, z) for ``half_plane`` sections, (y, z) otherwise.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    half_plane : bool
        True for a section of a solid of revolution (r >= 0), False for a prismatic section.

    Returns
    -------
    ndarray
        The checked outline (:func:`validate_outline`), shape (n, 2), m.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(f"outline file '{path}': cannot be read ({exc.strerror}).") from exc
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        cells = [c.strip() for c in line.replace(";", ",").split(",") if c.strip()]
        if not cells:
            continue
        try:
            rows.append([float(c) for c in cells[:2]])
        except ValueError:
            if rows:
                raise InputError(
                    f"outline file '{path}', line {number}: '{line}' is not two numbers r, z."
                ) from None
            continue  # header
    return validate_outline(rows, where=f"outline file '{path}'", half_plane=half_plane)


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
    """Part name of each boundary segment a[i]-b[i] (shape (n, 2) each, metres)."""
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


def simplify_outline(
    outline: np.ndarray, tolerance_m: float, keep: np.ndarray | None = None
) -> np.ndarray:
    """Drop outline points that lie within ``tolerance_m`` (m) of the simplified outline.

    ``keep`` (shape (k, 2)) are points of the original outline that must remain vertices
    (e.g. where a pad meets the foot); each is put back into the simplified edge nearest to it.
    """
    simplified = np.asarray(Polygon(outline).simplify(tolerance_m).exterior.coords)[:-1]
    for point in np.atleast_2d(keep) if keep is not None else []:
        if np.min(np.linalg.norm(simplified - point, axis=1)) < 1e-12:
            continue
        a, b = simplified, np.roll(simplified, -1, axis=0)
        d = shapely.distance(shapely.linestrings(np.stack([a, b], axis=1)), Point(point))
        i = int(np.argmin(d))
        simplified = np.insert(simplified, i + 1, point, axis=0)
    return simplified


def scale_section(section: Section, factor: float) -> Section:
    """The section with every coordinate multiplied by ``factor`` (geometric similarity: the
    natural frequencies of a scaled solid scale by 1 / factor)."""
    if not factor > 0:
        raise InputError(f"scale factor {factor} must be positive.")
    regions = tuple(replace(r, outline=np.asarray(r.outline) * factor) for r in section.regions)
    parts = tuple(replace(p, points=np.asarray(p.points) * factor) for p in section.parts)
    contact = (
        None if section.contact_point is None else tuple(factor * v for v in section.contact_point)
    )
    return replace(section, regions=regions, parts=parts, contact_point=contact)
