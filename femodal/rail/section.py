"""Rail cross-sections on resilient pads, and section properties from the mesh (SI units).

The section lies in the (y, z) plane: y lateral, z vertical (up), the rail axis x along
the track. A pad is an elastic layer under the flat of the foot, fixed at its base; the
user gives its stiffness per unit length of rail (or per pad with the sleeper spacing),
thickness and loss factor, and femodal derives the modulus (:func:`calibrate_pad`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely import distance, points
from shapely.geometry import Polygon, box
from shapely.geometry.polygon import orient
from skfem import FacetBasis, LinearForm

from ..errors import InputError, require_number
from ..fe.mesh import SectionMesh
from ..geometry.section import (
    BoundaryPart,
    Region,
    Section,
    read_outline_csv,
    simplify_outline,
    validate_outline,
    validate_section,
)
from ..materials import Material
from .head import HEAD_60E1, RailHead, head_points
from .pad import (
    PadSpec,
    calibrate_pad,
    check_pad,
    lateral_pad_stiffness_per_length,
    pad_stiffness_per_length,
)
from .properties import SectionProperties, section_properties, warping_properties

__all__ = [
    "RAIL_STEEL",
    "PadSpec",
    "RailSpec",
    "SectionProperties",
    "SHIPPED_RAILS",
    "SHIPPED_HEADS",
    "with_design_head",
    "rail_outline",
    "build_rail_section",
    "section_properties",
    "pad_stiffness_per_length",
    "calibrate_pad",
    "patch_loads",
    "crown_points",
    "warping_properties",
    "lateral_pad_stiffness_per_length",
    "check_pad",
    "check_rail_spec",
]

_RAIL_DIR = Path(__file__).resolve().parent.parent / "meshes" / "rails"
SHIPPED_RAILS = {"60E1": "60E1.csv"}
SHIPPED_HEADS = {"60E1": HEAD_60E1}
"""The design heads of the shipped rails: their outlines' crowns are replaced by them, so that
the SAFE rail and the contact search share one head."""
HEAD_DEPTH_M = 0.03
"""Depth below the top (m) down to which a shipped outline's head is the design head (on the
flanks, below the corner arcs)."""
HEAD_SPACING_M = 5e-4
"""Point spacing of the design head in a rail outline (m; the mesh sizes the elements)."""
OUTLINE_SIMPLIFY_M = 2e-4  # 0.2 mm: section properties within 0.2 % of the full outline
RAIL_STEEL = Material(name="rail_steel", E=2.1e11, nu=0.3, rho=7850.0)
"""Rail steel (EN 13674-1 density 7850 kg/m^3, giving 60.21 kg/m for 60E1)."""


@dataclass(frozen=True, kw_only=True)
class RailSpec:
    """A rail on an optional pad.

    Attributes
    ----------
    outline
        A shipped name (``"60E1"``) or a CSV path of the closed (y, z) outline in metres.
    material
        Rail material; ``loss_factor`` is its hysteretic loss factor.
    pad
        The resilient pad, or None for a free rail.
    response_y_m
        Lateral positions (m, positive y) on the crown where mobilities are computed
        (head centre and 18.5 mm off centre by default).
    load_half_width_m
        Half-width (m) of the crown patch over which each force is spread. A concentrated force
        adds the local (Boussinesq-like, about 1 / (pi G a)) compliance of the head, which the Hertz
        contact spring already holds: with a = 5 mm it lifts the vertical point mobility 9 dB above
        a beam at 1.5 kHz; the default 15 mm gives the rail's own (beam-like) mobility.
    """

    outline: str = "60E1"
    material: Material = RAIL_STEEL
    loss_factor: float = 0.02
    pad: PadSpec | None = None
    response_y_m: tuple[float, ...] = (0.0, 0.0185)
    load_half_width_m: float = 0.015


def check_rail_spec(spec: RailSpec, where: str = "rail") -> RailSpec:
    """``spec`` (and its pad) if plausible, else an InputError naming ``[where] field`` and the
    fix.

    Parameters
    ----------
    spec : RailSpec
        The rail and its pad (SI).
    where : str
        The job table, for the message.

    Returns
    -------
    RailSpec
        ``spec`` itself (SI units unchanged).
    """
    if not 0 <= require_number(spec.loss_factor, f"[{where}] loss_factor") < 1:
        raise InputError(
            f"[{where}] loss_factor = {spec.loss_factor!r} must be >= 0 (a hysteretic loss factor, "
            f"about 0.02)."
        )
    if not 0 < require_number(spec.load_half_width_m, f"[{where}] load_half_width_m") < 0.05:
        raise InputError(
            f"[{where}] load_half_width_m = {spec.load_half_width_m!r} must be a half-width in "
            f"metres "
            f"(about 0.015)."
        )
    for y in spec.response_y_m:
        if not abs(require_number(y, f"[{where}] response_y_m")) < 0.05:
            raise InputError(
                f"[{where}] response_y_m = {list(spec.response_y_m)} must be lateral positions on "
                f"the crown "
                f"in metres (within +-0.05)."
            )
    if spec.pad is not None:
        check_pad(spec.pad)
    return spec


def crown_points(outline: np.ndarray, y_positions) -> np.ndarray:
    """Points of the top of the head at the lateral positions ``y_positions`` (m).

    Parameters
    ----------
    outline : numpy.ndarray
        The rail's outline (n, 2), (y, z) in m.
    y_positions : array_like
        Lateral positions, m.

    Returns
    -------
    numpy.ndarray
        (len(y_positions), 2), (y, z) in m.
    """
    z_top = outline[:, 1].max()
    crown = outline[outline[:, 1] > z_top - 0.01]
    crown = crown[np.argsort(crown[:, 0])]
    out = []
    for y in y_positions:
        if not crown[0, 0] < y < crown[-1, 0]:
            raise InputError(
                f"[rail] response_y_m: y = {y} m is not on the crown ({crown[0, 0]:.4f} .. "
                f"{crown[-1, 0]:.4f} m)."
            )
        out.append([y, float(np.interp(y, crown[:, 0], crown[:, 1]))])
    return np.array(out).reshape(-1, 2)


MIRROR_TOLERANCE_M = 1e-4
"""An outline whose mirror image about y = 0 lies within this distance (m) of it is treated as
symmetric: it is rebuilt from its right half and meshed mirror-symmetrically."""


def mirror_deviation(outline: np.ndarray) -> float:
    """Largest distance (m) of the outline's mirror image about y = 0 from the outline.

    Parameters
    ----------
    outline : numpy.ndarray
        The outline (n, 2), (y, z) in m.

    Returns
    -------
    float
        The deviation, m.
    """
    ring = Polygon(outline).exterior
    return float(np.max(distance(ring, points(outline * np.array([-1.0, 1.0])))))


def rail_outline(name: str, crown_y_m=(0.0,)) -> np.ndarray:
    """The (y, z) outline of a shipped rail (``"60E1"``) or of a CSV file, metres, with vertices
    on the crown at the lateral positions ``crown_y_m`` (m) so that the mesh has nodes there.

    An outline symmetric about y = 0 (within :data:`MIRROR_TOLERANCE_M`) comes back exactly
    symmetric, rebuilt from its right half, with crown vertices at +-y.

    Parameters
    ----------
    name : str
        A shipped rail (``"60E1"``) or a CSV file of (y, z) in m.
    crown_y_m : sequence of float
        Lateral positions of crown vertices, m.

    Returns
    -------
    numpy.ndarray
        (n, 2), (y, z) in m.
    """
    path = _RAIL_DIR / SHIPPED_RAILS[name] if name in SHIPPED_RAILS else Path(name)
    if not path.exists():
        raise InputError(
            f"rail outline '{name}': no such file and not a shipped rail; shipped: "
            f"{sorted(SHIPPED_RAILS)}."
        )
    outline = read_outline_csv(path, half_plane=False)
    if name in SHIPPED_HEADS:
        outline = with_design_head(outline, SHIPPED_HEADS[name])
    where = f"rail outline '{name}'"
    if mirror_deviation(outline) <= MIRROR_TOLERANCE_M:
        return validate_outline(
            _mirrored_outline(outline, crown_y_m), where=where, half_plane=False
        )
    # measured outlines have sub-millimetre point spacing; fewer points give a mesh sized by
    # MeshSpec
    # alone. The ends of the foot's flat underside stay vertices (the pad is attached there).
    y0, y1, z_foot = _foot_flat(outline)
    keep = np.vstack([[[y0, z_foot], [y1, z_foot]], crown_points(outline, crown_y_m)])
    simplified = simplify_outline(outline, OUTLINE_SIMPLIFY_M, keep=keep)
    return validate_outline(np.vstack([simplified, simplified[:1]]), where=where, half_plane=False)


def _mirrored_outline(outline: np.ndarray, crown_y_m) -> np.ndarray:
    """Closed outline made of the simplified right half (y >= 0) and its mirror image."""
    poly = Polygon(outline)
    lo_y, lo_z, hi_y, hi_z = poly.bounds
    half = np.asarray(
        orient(poly.intersection(box(0.0, lo_z - 1.0, hi_y + 1.0, hi_z + 1.0))).exterior.coords
    )[:-1]
    _, y1, z_foot = _foot_flat(outline)
    on_axis = half[np.abs(half[:, 0]) < 1e-12]
    bottom, top = on_axis[np.argmin(on_axis[:, 1])], on_axis[np.argmax(on_axis[:, 1])]
    keep = np.vstack(
        [
            [bottom, top, [y1, z_foot]],
            crown_points(outline, sorted({abs(y) for y in crown_y_m if abs(y) > 0})),
        ]
    )
    half = simplify_outline(half, OUTLINE_SIMPLIFY_M, keep=keep)
    start = int(np.argmin(np.linalg.norm(half - bottom, axis=1)))
    half = np.roll(half, -start, axis=0)  # counter-clockwise from the bottom of the axis
    chain = half[: int(np.argmin(np.linalg.norm(half - top, axis=1))) + 1]
    full = np.vstack([chain, (chain[1:-1] * np.array([-1.0, 1.0]))[::-1]])
    return np.vstack([full, full[:1]])


def with_design_head(
    outline: np.ndarray, head: RailHead, depth_m: float = HEAD_DEPTH_M
) -> np.ndarray:
    """The outline with its head above ``depth_m`` below the top replaced by the design head.

    Parameters
    ----------
    outline : ndarray
        Shape (n, 2): the rail's (y, z) outline, z up, axis at y = 0, m.
    head : RailHead
        The design head.
    depth_m : float
        Where the design head's flanks join the outline, m below the top.

    Returns
    -------
    ndarray
        The outline with the design head, in the same orientation, m.
    """
    top = float(outline[:, 1].max())
    above = outline[:, 1] > top - depth_m
    start = int(np.flatnonzero(~above)[0])
    ring = np.roll(outline, -start, axis=0)  # begins below the cut, so the head is one run
    run = np.flatnonzero(ring[:, 1] > top - depth_m)
    a, b = int(run[0]), int(run[-1])
    crown = head_points(head, depth_m, HEAD_SPACING_M) * np.array([1.0, -1.0]) + [0.0, top]
    if ring[a - 1, 0] > 0:  # the ring reaches the head on the +y flank
        crown = crown[::-1]
    return np.vstack([ring[:a], crown, ring[b + 1 :]])


def _foot_flat(outline: np.ndarray) -> tuple[float, float, float]:
    """(y_min, y_max, z) of the flat underside of the foot."""
    z_foot = outline[:, 1].min()
    flat = outline[np.abs(outline[:, 1] - z_foot) < 1e-6]
    return float(flat[:, 0].min()), float(flat[:, 0].max()), float(z_foot)


def build_rail_section(spec: RailSpec, pad_material: Material | None = None) -> Section:
    """Section of the rail (region ``rail``) and, with a pad, the layer under its foot (region
    ``pad``).

    Boundary parts: ``pad_base`` (fixed), ``foot`` (underside of a free rail), ``head`` (top).
    The contact point is the top of the head at the first response position.

    Parameters
    ----------
    spec : RailSpec
        The rail and pad (SI).
    pad_material : Material, optional
        The pad's material (Pa, kg/m^3), once calibrated.

    Returns
    -------
    Section
        The (y, z) section in m, with its regions, parts and contact point.
    """
    outline = rail_outline(spec.outline, spec.response_y_m)
    y0, y1, z_foot = _foot_flat(outline)
    z_top = outline[:, 1].max()
    materials = {spec.material.name: spec.material}
    regions = [Region(name="rail", outline=outline, material=spec.material.name)]
    crown = outline[outline[:, 1] > z_top - 0.01]
    parts = [
        BoundaryPart(name="head", points=crown[np.argsort(crown[:, 0])]),
        BoundaryPart(name="foot", points=np.array([[y0, z_foot], [y1, z_foot]])),
    ]
    if spec.pad is not None:
        t = spec.pad.thickness_m
        if not (0 < t < 0.1):
            raise InputError(f"pad.thickness_m = {t!r} must be a thickness in metres (e.g. 0.01).")
        material = pad_material or Material(name="pad", E=1e7, nu=spec.pad.nu, rho=spec.pad.rho)
        materials[material.name] = material
        box = np.array([[y0, z_foot - t], [y1, z_foot - t], [y1, z_foot], [y0, z_foot]])
        regions.append(Region(name="pad", outline=box, material=material.name))
        parts.append(
            BoundaryPart(name="pad_base", points=np.array([[y0, z_foot - t], [y1, z_foot - t]]))
        )
    y_top, z_crown = crown_points(outline, spec.response_y_m[:1])[0]
    section = Section(
        regions=tuple(regions),
        materials=materials,
        parts=tuple(parts),
        contact_point=(float(y_top), float(z_crown)),
        refine_parts=("head",),
        axisymmetric=False,
        mirrored=mirror_deviation(outline) < 1e-9,
    )
    return validate_section(section)


def patch_loads(ops, section_mesh: SectionMesh, y_m: float, half_width_m: float) -> "np.ndarray":
    """Load matrix (n_free_dofs, 3): unit forces in x, y, z spread uniformly over the crown patch
    |y - y_m| <= half_width_m (metres) of the boundary part ``head`` (consistent nodal loads).

    Parameters
    ----------
    ops : WaveguideOperators
        The operators (their free DOFs).
    section_mesh : SectionMesh
        The mesh, m.
    y_m : float
        Centre of the patch, m.
    half_width_m : float
        Half-width of the patch, m.

    Returns
    -------
    numpy.ndarray
        (n_free_dofs, 3) consistent nodal loads of unit total force, N.
    """
    facets = section_mesh.boundaries["head"]
    basis = FacetBasis(section_mesh.mesh, ops.basis.elem, facets=facets, intorder=12)
    columns = []
    for component in range(3):
        form = LinearForm(lambda v, w, c=component: (np.abs(w.x[0] - y_m) <= half_width_m) * v[c])
        columns.append(form.assemble(basis))
    L = np.column_stack(columns)
    # the patch length on the facets (quadrature of the indicator)
    width = np.array([col.sum() for col in L.T])
    if np.any(width <= 0):
        raise InputError(
            f"load patch at y = {y_m} m with half-width {half_width_m} m covers no crown facet."
        )
    return (L / width)[ops.free]
