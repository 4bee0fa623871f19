"""Rail cross-sections on resilient pads, and section properties from the mesh (SI units).

The section lies in the (y, z) plane: y lateral, z vertical (up), the rail axis x along
the track. A pad is an elastic layer under the flat of the foot, fixed at its base; the
user gives its stiffness per unit length of rail (or per pad with the sleeper spacing),
thickness and loss factor, and femodal derives the modulus (:func:`calibrate_pad`).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse.linalg as sla
from skfem import Basis, BilinearForm, ElementTriP2, LinearForm, MeshTri1, condense, solve

from ..errors import InputError
from ..geometry import BoundaryPart, Region, Section, read_outline_csv, simplify_outline, validate_outline, validate_section
from ..materials import Material
from ..mesh import SectionMesh

__all__ = [
    "RAIL_STEEL", "PadSpec", "RailSpec", "SectionProperties", "SHIPPED_RAILS", "rail_outline", "build_rail_section",
    "section_properties", "pad_stiffness_per_length", "calibrate_pad", "patch_loads", "crown_points", "warping_properties",
    "lateral_pad_stiffness_per_length", "check_pad", "check_rail_spec",
]

_RAIL_DIR = Path(__file__).resolve().parent.parent / "meshes" / "rails"
SHIPPED_RAILS = {"60E1": "60E1.csv"}
OUTLINE_SIMPLIFY_M = 2e-4  # 0.2 mm: section properties within 0.2 % of the full outline
RAIL_STEEL = Material(name="rail_steel", E=2.1e11, nu=0.3, rho=7850.0)
"""Rail steel (EN 13674-1 density 7850 kg/m^3, giving 60.21 kg/m for 60E1)."""


@dataclass(frozen=True, kw_only=True)
class PadSpec:
    """A resilient pad as an elastic layer under the foot.

    Attributes
    ----------
    stiffness_n_per_m2
        Vertical stiffness per unit length of rail, N/m per m. Alternatively give
        ``stiffness_per_pad_n_per_m`` and ``spacing_m``.
    thickness_m
        Layer thickness, m.
    loss_factor
        Hysteretic loss factor eta of the pad modulus E (1 + i eta).
    nu
        Poisson's ratio of the pad material (ignored when a lateral stiffness is given).
    rho
        Density in kg/m^3 (0: massless).
    lateral_stiffness_n_per_m2, lateral_stiffness_per_pad_n_per_m
        Optional lateral (shear) stiffness per length, or per pad with ``spacing_m``: the layer's
        Poisson's ratio is then chosen so that the FE layer has both stiffnesses (an isotropic
        layer needs lateral < about half the vertical).
    """

    stiffness_n_per_m2: float | None = None
    stiffness_per_pad_n_per_m: float | None = None
    spacing_m: float | None = None
    thickness_m: float = 0.01
    loss_factor: float = 0.25
    nu: float = 0.45
    rho: float = 0.0
    lateral_stiffness_n_per_m2: float | None = None
    lateral_stiffness_per_pad_n_per_m: float | None = None

    @property
    def stiffness_per_length(self) -> float:
        """Vertical stiffness per unit length, N/m^2."""
        return pad_stiffness_per_length(self)


def pad_stiffness_per_length(pad: PadSpec) -> float:
    """Support stiffness per unit length (N/m^2) from either form of :class:`PadSpec`."""
    if pad.stiffness_n_per_m2 is not None:
        if pad.stiffness_per_pad_n_per_m is not None:
            raise InputError("pad: give stiffness_n_per_m2 or stiffness_per_pad_n_per_m with spacing_m, not both.")
        value = pad.stiffness_n_per_m2
    elif pad.stiffness_per_pad_n_per_m is not None and pad.spacing_m:
        value = pad.stiffness_per_pad_n_per_m / pad.spacing_m
    else:
        raise InputError("pad: give stiffness_n_per_m2 (N/m per m of rail) or stiffness_per_pad_n_per_m and spacing_m.")
    if not value > 0:
        raise InputError(f"pad stiffness {value!r} N/m^2 must be positive.")
    return float(value)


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


def _number(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise InputError(f"{name} = {value!r} must be a number (SI units).")
    return float(value)


def check_pad(pad: PadSpec, where: str = "pad") -> PadSpec:
    """``pad`` if its values are plausible, else an InputError naming ``[where] field`` and the fix."""
    for key, value in dataclasses.asdict(pad).items():
        if value is not None:
            _number(value, f"[{where}] {key}")
    if not 0 <= pad.loss_factor < 2:
        raise InputError(f"[{where}] loss_factor = {pad.loss_factor!r} must be >= 0 (a hysteretic loss factor, about 0.25).")
    if not 0 < pad.thickness_m < 0.1:
        raise InputError(f"[{where}] thickness_m = {pad.thickness_m!r} must be a positive thickness in metres (about 0.01).")
    if pad.spacing_m is not None and not 0.1 <= pad.spacing_m <= 2.0:
        raise InputError(f"[{where}] spacing_m = {pad.spacing_m!r} must be a sleeper spacing in metres (about 0.6).")
    if not pad.rho >= 0:
        raise InputError(f"[{where}] rho = {pad.rho!r} must be a density >= 0 in kg/m^3 (0: massless).")
    if not -1 < pad.nu < 0.5:
        raise InputError(f"[{where}] nu = {pad.nu!r} must satisfy -1 < nu < 0.5.")
    pad_stiffness_per_length(pad)
    return pad


def check_rail_spec(spec: RailSpec, where: str = "rail") -> RailSpec:
    """``spec`` (and its pad) if plausible, else an InputError naming ``[where] field`` and the fix."""
    if not 0 <= _number(spec.loss_factor, f"[{where}] loss_factor") < 1:
        raise InputError(f"[{where}] loss_factor = {spec.loss_factor!r} must be >= 0 (a hysteretic loss factor, about 0.02).")
    if not 0 < _number(spec.load_half_width_m, f"[{where}] load_half_width_m") < 0.05:
        raise InputError(f"[{where}] load_half_width_m = {spec.load_half_width_m!r} must be a half-width in metres "
                         f"(about 0.015).")
    for y in spec.response_y_m:
        if not abs(_number(y, f"[{where}] response_y_m")) < 0.05:
            raise InputError(f"[{where}] response_y_m = {list(spec.response_y_m)} must be lateral positions on the crown "
                             f"in metres (within +-0.05).")
    if spec.pad is not None:
        check_pad(spec.pad)
    return spec


@dataclass(frozen=True, kw_only=True)
class SectionProperties:
    """Beam properties of a meshed rail section (SI units).

    Attributes
    ----------
    area_m2
        Cross-section area.
    centroid_m
        (y, z) of the centroid.
    I_yy_m4
        Second moment about the horizontal centroidal axis (vertical bending).
    I_zz_m4
        Second moment about the vertical centroidal axis (lateral bending).
    polar_m4
        I_yy + I_zz.
    torsion_constant_m4
        Saint-Venant torsion constant J (Prandtl stress function).
    mass_per_length_kg_m
        rho * area.
    shear_centre_m
        (y, z) of the shear centre (from the Saint-Venant warping function).
    warping_constant_m6
        Warping constant Gamma = integral of the warping function about the shear centre, squared.
    """

    area_m2: float
    centroid_m: tuple[float, float]
    I_yy_m4: float
    I_zz_m4: float
    polar_m4: float
    torsion_constant_m4: float
    mass_per_length_kg_m: float
    shear_centre_m: tuple[float, float] = (0.0, 0.0)
    warping_constant_m6: float = 0.0


def crown_points(outline: np.ndarray, y_positions) -> np.ndarray:
    """Points of the top of the head at the lateral positions ``y_positions`` (m)."""
    z_top = outline[:, 1].max()
    crown = outline[outline[:, 1] > z_top - 0.01]
    crown = crown[np.argsort(crown[:, 0])]
    out = []
    for y in y_positions:
        if not crown[0, 0] < y < crown[-1, 0]:
            raise InputError(f"response point y = {y} m is not on the crown ({crown[0, 0]:.4f} .. {crown[-1, 0]:.4f} m).")
        out.append([y, float(np.interp(y, crown[:, 0], crown[:, 1]))])
    return np.array(out).reshape(-1, 2)


MIRROR_TOLERANCE_M = 1e-4
"""An outline whose mirror image about y = 0 lies within this distance (m) of it is treated as
symmetric: it is rebuilt from its right half and meshed mirror-symmetrically."""


def mirror_deviation(outline: np.ndarray) -> float:
    """Largest distance (m) of the outline's mirror image about y = 0 from the outline."""
    from shapely import distance, points
    from shapely.geometry import Polygon

    ring = Polygon(outline).exterior
    return float(np.max(distance(ring, points(outline * np.array([-1.0, 1.0])))))


def rail_outline(name: str, crown_y_m=(0.0,)) -> np.ndarray:
    """The (y, z) outline of a shipped rail (``"60E1"``) or of a CSV file, metres, with vertices
    on the crown at the lateral positions ``crown_y_m`` (m) so that the mesh has nodes there.

    An outline symmetric about y = 0 (within :data:`MIRROR_TOLERANCE_M`) comes back exactly
    symmetric, rebuilt from its right half, with crown vertices at +-y."""
    path = _RAIL_DIR / SHIPPED_RAILS[name] if name in SHIPPED_RAILS else Path(name)
    if not path.exists():
        raise InputError(f"rail outline '{name}': no such file and not a shipped rail; shipped: {sorted(SHIPPED_RAILS)}.")
    outline = read_outline_csv(path, half_plane=False)
    where = f"rail outline '{name}'"
    if mirror_deviation(outline) <= MIRROR_TOLERANCE_M:
        return validate_outline(_mirrored_outline(outline, crown_y_m), where=where, half_plane=False)
    # measured outlines have sub-millimetre point spacing; fewer points give a mesh sized by MeshSpec
    # alone. The ends of the foot's flat underside stay vertices (the pad is attached there).
    y0, y1, z_foot = _foot_flat(outline)
    keep = np.vstack([[[y0, z_foot], [y1, z_foot]], crown_points(outline, crown_y_m)])
    simplified = simplify_outline(outline, OUTLINE_SIMPLIFY_M, keep=keep)
    return validate_outline(np.vstack([simplified, simplified[:1]]), where=where, half_plane=False)


def _mirrored_outline(outline: np.ndarray, crown_y_m) -> np.ndarray:
    """Closed outline made of the simplified right half (y >= 0) and its mirror image."""
    from shapely.geometry import Polygon, box
    from shapely.geometry.polygon import orient

    poly = Polygon(outline)
    lo_y, lo_z, hi_y, hi_z = poly.bounds
    half = np.asarray(orient(poly.intersection(box(0.0, lo_z - 1.0, hi_y + 1.0, hi_z + 1.0))).exterior.coords)[:-1]
    _, y1, z_foot = _foot_flat(outline)
    on_axis = half[np.abs(half[:, 0]) < 1e-12]
    bottom, top = on_axis[np.argmin(on_axis[:, 1])], on_axis[np.argmax(on_axis[:, 1])]
    keep = np.vstack([[bottom, top, [y1, z_foot]], crown_points(outline, sorted({abs(y) for y in crown_y_m if abs(y) > 0}))])
    half = simplify_outline(half, OUTLINE_SIMPLIFY_M, keep=keep)
    start = int(np.argmin(np.linalg.norm(half - bottom, axis=1)))
    half = np.roll(half, -start, axis=0)  # counter-clockwise from the bottom of the axis
    chain = half[: int(np.argmin(np.linalg.norm(half - top, axis=1))) + 1]
    full = np.vstack([chain, (chain[1:-1] * np.array([-1.0, 1.0]))[::-1]])
    return np.vstack([full, full[:1]])


def _foot_flat(outline: np.ndarray) -> tuple[float, float, float]:
    """(y_min, y_max, z) of the flat underside of the foot."""
    z_foot = outline[:, 1].min()
    flat = outline[np.abs(outline[:, 1] - z_foot) < 1e-6]
    return float(flat[:, 0].min()), float(flat[:, 0].max()), float(z_foot)


def build_rail_section(spec: RailSpec, pad_material: Material | None = None) -> Section:
    """Section of the rail (region ``rail``) and, with a pad, the layer under its foot (region ``pad``).

    Boundary parts: ``pad_base`` (fixed), ``foot`` (underside of a free rail), ``head`` (top).
    The contact point is the top of the head at the first response position.
    """
    outline = rail_outline(spec.outline, spec.response_y_m)
    y0, y1, z_foot = _foot_flat(outline)
    z_top = outline[:, 1].max()
    materials = {spec.material.name: spec.material}
    regions = [Region(name="rail", outline=outline, material=spec.material.name)]
    crown = outline[outline[:, 1] > z_top - 0.01]
    parts = [BoundaryPart(name="head", points=crown[np.argsort(crown[:, 0])]),
             BoundaryPart(name="foot", points=np.array([[y0, z_foot], [y1, z_foot]]))]
    if spec.pad is not None:
        t = spec.pad.thickness_m
        if not (0 < t < 0.1):
            raise InputError(f"pad.thickness_m = {t!r} must be a thickness in metres (e.g. 0.01).")
        material = pad_material or Material(name="pad", E=1e7, nu=spec.pad.nu, rho=spec.pad.rho)
        materials[material.name] = material
        box = np.array([[y0, z_foot - t], [y1, z_foot - t], [y1, z_foot], [y0, z_foot]])
        regions.append(Region(name="pad", outline=box, material=material.name))
        parts.append(BoundaryPart(name="pad_base", points=np.array([[y0, z_foot - t], [y1, z_foot - t]])))
    y_top, z_crown = crown_points(outline, spec.response_y_m[:1])[0]
    section = Section(regions=tuple(regions), materials=materials, parts=tuple(parts), contact_point=(float(y_top), float(z_crown)),
                      refine_parts=("head",), axisymmetric=False, mirrored=mirror_deviation(outline) < 1e-9)
    return validate_section(section)


def section_properties(section_mesh: SectionMesh, material: Material, region: str = "rail") -> SectionProperties:
    """Area, centroid, second moments and torsion constant of one region of a meshed section."""
    mesh = section_mesh.mesh
    elements = section_mesh.regions[region]
    basis = Basis(mesh, ElementTriP2(), elements=elements, intorder=4)

    def integral(f) -> float:
        return float(LinearForm(lambda v, w: f(w.x[0], w.x[1]) * v).assemble(basis).sum())

    area = integral(lambda y, z: 1.0 + 0 * y)
    yc, zc = integral(lambda y, z: y) / area, integral(lambda y, z: z) / area
    I_yy = integral(lambda y, z: (z - zc) ** 2)
    I_zz = integral(lambda y, z: (y - yc) ** 2)
    J = _torsion_constant(section_mesh, elements)
    shear_centre, gamma, _ = warping_properties(section_mesh, region)
    return SectionProperties(area_m2=area, centroid_m=(yc, zc), I_yy_m4=I_yy, I_zz_m4=I_zz, polar_m4=I_yy + I_zz,
                             torsion_constant_m4=J, mass_per_length_kg_m=material.rho * area, shear_centre_m=shear_centre,
                             warping_constant_m6=gamma)


def warping_properties(section_mesh: SectionMesh, region: str = "rail") -> tuple[tuple[float, float], float, float]:
    """Shear centre (y, z) in metres, warping constant Gamma (m^6) and the torsion constant J (m^4)
    of one region, from the Saint-Venant warping function.

    About the centroid C, laplace(w) = 0 with dw/dn = z n_y - y n_z (weakly: the right-hand side
    is the integral of z dv/dy - y dv/dz). About a pole P, w_P = w - z_P y + y_P z; the shear
    centre is the pole whose w_P is orthogonal to y and z (a 2 x 2 system; no symmetry assumed).
    Gamma = int (w_S - mean)^2; J = I_p - int (z dw/dy - y dw/dz), an independent check of the
    Prandtl value of :func:`section_properties`.
    """
    mesh = section_mesh.mesh
    elements = section_mesh.regions[region]
    sub = MeshTri1(mesh.p, np.ascontiguousarray(mesh.t[:, elements])).remove_unused_nodes()
    basis = Basis(sub, ElementTriP2(), intorder=4)
    M = BilinearForm(lambda u, v, w: u * v).assemble(basis)
    ones = np.ones(basis.N)
    area = ones @ M @ ones
    yc = basis.project(lambda x: x[0]) @ M @ ones / area
    zc = basis.project(lambda x: x[1]) @ M @ ones / area
    A = BilinearForm(lambda u, v, w: u.grad[0] * v.grad[0] + u.grad[1] * v.grad[1]).assemble(basis)
    b = LinearForm(lambda v, w: (w.x[1] - zc) * v.grad[0] - (w.x[0] - yc) * v.grad[1]).assemble(basis)
    pinned = np.array([0])  # the Neumann problem fixes w up to a constant
    w_c = solve(*condense(A, b, D=pinned))
    Y = basis.project(lambda x: x[0] - yc)
    Z = basis.project(lambda x: x[1] - zc)
    J = float(Y @ M @ Y + Z @ M @ Z - w_c @ b)
    w_c = w_c - (ones @ M @ w_c) / area
    I_yy_num, I_zz_num, I_yz = Z @ M @ Z, Y @ M @ Y, Y @ M @ Z
    # orthogonality of w_S = w_c - z_S Y + y_S Z to Y and Z
    lhs = np.array([[I_yz, -I_zz_num], [I_yy_num, -I_yz]])
    rhs = -np.array([Y @ M @ w_c, Z @ M @ w_c])
    y_s, z_s = np.linalg.solve(lhs, rhs)
    w_s = w_c - z_s * Y + y_s * Z
    w_s = w_s - (ones @ M @ w_s) / area
    return (float(yc + y_s), float(zc + z_s)), float(w_s @ M @ w_s), J


def _torsion_constant(section_mesh: SectionMesh, elements: np.ndarray) -> float:
    """J = 2 * integral of phi, with laplace(phi) = -2 inside and phi = 0 on the region's boundary."""
    mesh = section_mesh.mesh
    sub = MeshTri1(mesh.p, np.ascontiguousarray(mesh.t[:, elements])).remove_unused_nodes()
    basis = Basis(sub, ElementTriP2(), intorder=4)
    A = BilinearForm(lambda u, v, w: u.grad[0] * v.grad[0] + u.grad[1] * v.grad[1]).assemble(basis)
    b = LinearForm(lambda v, w: 2.0 * v).assemble(basis)
    phi = solve(*condense(A, b, D=basis.get_dofs()))
    return float(b @ phi)  # b @ phi = 2 * integral of phi


def lateral_pad_stiffness_per_length(pad: PadSpec) -> float | None:
    """The optional lateral stiffness per length (N/m^2) of :class:`PadSpec`, or None."""
    if pad.lateral_stiffness_n_per_m2 is not None:
        return float(pad.lateral_stiffness_n_per_m2)
    if pad.lateral_stiffness_per_pad_n_per_m is not None:
        if not pad.spacing_m:
            raise InputError("pad.lateral_stiffness_per_pad_n_per_m needs pad.spacing_m (m).")
        return pad.lateral_stiffness_per_pad_n_per_m / pad.spacing_m
    return None


def calibrate_pad(section_mesh: SectionMesh, pad: PadSpec, trial: Material) -> Material:
    """The pad material whose layer has the vertical (and, if given, lateral) stiffness per length
    of ``pad`` (N/m^2).

    A unit displacement of the layer's top (base fixed, plane strain along the rail as for
    kappa = 0) gives the reaction per unit length; the modulus is linear in it (docs/theory/rail-waveguide.md#formulation: calibrate E_p so that k' = k_pad / d). The lateral-to-vertical ratio depends on
    Poisson's ratio only, which is then found first (root of the FE ratio in nu).
    """
    from scipy.optimize import brentq

    lateral = lateral_pad_stiffness_per_length(pad)
    vertical = pad.stiffness_per_length
    if lateral is not None:
        target = lateral / vertical
        ratio = lambda nu: _layer_reaction(section_mesh, dataclasses.replace(trial, nu=nu), 1) / _layer_reaction(
            section_mesh, dataclasses.replace(trial, nu=nu), 2)
        lo, hi = 0.0, 0.499
        if not ratio(hi) < target < ratio(lo):
            raise InputError(f"pad: lateral/vertical stiffness {target:.3f} is outside what an isotropic layer of this "
                             f"shape gives ({ratio(hi):.3f} .. {ratio(lo):.3f}); lower the lateral stiffness.")
        trial = dataclasses.replace(trial, nu=brentq(lambda nu: ratio(nu) - target, lo, hi, xtol=1e-12))
    return dataclasses.replace(trial, E=trial.E * vertical / _layer_reaction(section_mesh, trial, 2))


def _layer_reaction(section_mesh: SectionMesh, material: Material, component: int) -> float:
    """Reaction per unit length (N/m^2) of the pad layer to a unit top displacement in
    ``component`` (1: lateral y, 2: vertical z), base fixed."""
    from skfem import ElementVector

    from ..forms import waveguide_stiffness_forms
    from ..materials import lame_parameters

    mesh = section_mesh.mesh
    elements = section_mesh.regions["pad"]
    sub = MeshTri1(mesh.p, np.ascontiguousarray(mesh.t[:, elements])).remove_unused_nodes()
    basis = Basis(sub, ElementVector(ElementTriP2(), 3), intorder=4)
    K = waveguide_stiffness_forms(*lame_parameters(material))[0].assemble(basis)
    z = basis.doflocs[1]
    uz = np.asarray(basis.split_indices()[component])
    top, bottom = z.max(), z.min()
    on_top = np.nonzero(np.isclose(z, top, atol=1e-9))[0]
    on_base = np.nonzero(np.isclose(z, bottom, atol=1e-9))[0]
    u = np.zeros(basis.N)
    u[np.intersect1d(on_top, uz)] = 1.0
    prescribed = np.union1d(on_top, on_base)
    free = np.setdiff1d(np.arange(basis.N), prescribed)
    u[free] = sla.spsolve(K[free][:, free].tocsc(), -K[free][:, prescribed] @ u[prescribed])
    return float((K @ u)[np.intersect1d(on_top, uz)].sum())


def patch_loads(ops, section_mesh: SectionMesh, y_m: float, half_width_m: float) -> "np.ndarray":
    """Load matrix (n_free_dofs, 3): unit forces in x, y, z spread uniformly over the crown patch
    |y - y_m| <= half_width_m (metres) of the boundary part ``head`` (consistent nodal loads)."""
    from skfem import FacetBasis

    facets = section_mesh.boundaries["head"]
    basis = FacetBasis(section_mesh.mesh, ops.basis.elem, facets=facets, intorder=12)
    columns = []
    for component in range(3):
        form = LinearForm(lambda v, w, c=component: (np.abs(w.x[0] - y_m) <= half_width_m) * v[c])
        columns.append(form.assemble(basis))
    L = np.column_stack(columns)
    width = np.array([col.sum() for col in L.T])  # the patch length on the facets (quadrature of the indicator)
    if np.any(width <= 0):
        raise InputError(f"load patch at y = {y_m} m with half-width {half_width_m} m covers no crown facet.")
    return (L / width)[ops.free]
