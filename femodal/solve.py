"""From a meshed section to a classified, mass-normalised :class:`ModalBasis`."""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass
from typing import Callable, Mapping, NamedTuple, Sequence

import numpy as np
import scipy.sparse.linalg as sla
from scipy.spatial import cKDTree

from .assemble import Boundary, HarmonicOperators, assemble_operators, group_operators
from .basis import ModalBasis
from .classify import (EVIDENCE, classify_mode, contact_region, family_rule_for, fill_ladder, follow_families_down, radial_midline,
                       rim_motion, rim_nodes, soft_regions, stiff_parts_mass, unique_labels, wheel_parts)
from .contact import DEFAULT_FIT_RADIUS_M, TYPE_I, RotationMethod, cylindrical_to_contact, observation_operator
from .eigen import solve_harmonic
from .errors import InputError
from .geometry import Section
from .labels import ModeLabel
from .mesh import SectionMesh
from .tracking import mac_matrix

__all__ = ["solve_modal_basis", "solve_wheel", "SolveOptions", "check_damping", "default_damping", "DEFAULT_DAMPING",
           "type_mask", "MAX_HARMONIC", "FAMILIES", "check_solve_options"]

log = logging.getLogger(__name__)

MAX_HARMONIC = 50
"""Highest n_max accepted without ``allow_high_harmonics``: 51 solves already take minutes, and
wheel squeal lives below n = 12 or so."""

FAMILIES = ("axial", "radial", "circumferential", "layer", "centre", "rigid")

DEFAULT_DAMPING = {"axial": 1e-4, "radial": 1e-4, "circumferential": 1e-4, "layer": 0.05, "centre": 1e-4, "rigid": 0.0}
"""Viscous damping ratios of n >= 2 modes by family: the order of magnitude of measured
solid wheels, whose axial n >= 2 modes have zeta near 1e-4; soft-layer modes get
zeta = eta / 2 for a rubber loss factor eta of about 0.1."""
LOW_HARMONIC_DAMPING = 1e-3
"""n = 0 and n = 1 modes couple to the axle and are more damped; their default zeta."""


def default_damping(n: int, family: str) -> float:
    """Default viscous damping ratio of a mode of harmonic ``n`` and ``family``."""
    if family in ("rigid", "layer"):  # the rubber's own loss, whatever n
        return DEFAULT_DAMPING[family]
    return LOW_HARMONIC_DAMPING if n <= 1 else DEFAULT_DAMPING[family]


@dataclass(frozen=True, kw_only=True)
class SolveOptions:
    """Eigen-solution options of a wheel basis.

    Attributes
    ----------
    f_max_hz
        Frequency limit, Hz.
    n_max
        Highest harmonic (nodal diameters), at most :data:`MAX_HARMONIC` unless
        ``allow_high_harmonics``.
    boundary
        ``"clamped"`` (hub bore fixed) or ``"free"``.
    rotation_method, fit_radius_m
        Contact-point rotations: rigid-section ``"fit"`` over ``fit_radius_m`` (m), or nodal ``"curl"``.
    family_rule
        ``"auto"``, ``"energy"`` or ``"contact"`` (:mod:`femodal.classify`).
    allow_high_harmonics
        Accept n_max above :data:`MAX_HARMONIC`.
    """

    f_max_hz: float = 10000.0
    n_max: int = 12
    boundary: str = "clamped"
    rotation_method: str = "fit"
    fit_radius_m: float = DEFAULT_FIT_RADIUS_M
    family_rule: str = "auto"
    allow_high_harmonics: bool = False


def check_solve_options(o: SolveOptions, where: str = "solve") -> SolveOptions:
    """``o`` if every field is valid, else an InputError naming ``[where] field`` and the fix."""
    if isinstance(o.n_max, bool) or not isinstance(o.n_max, int):
        raise InputError(f"[{where}] n_max = {o.n_max!r} must be a whole number (the highest nodal-diameter number).")
    if o.n_max < 0:
        raise InputError(f"[{where}] n_max = {o.n_max} must be >= 0.")
    if o.n_max > MAX_HARMONIC and not o.allow_high_harmonics:
        raise InputError(f"[{where}] n_max = {o.n_max} is above {MAX_HARMONIC} (hours of solving); lower it, or set "
                         f"allow_high_harmonics = true to run it anyway.")
    if not o.f_max_hz > 0:
        raise InputError(f"[{where}] f_max_hz = {o.f_max_hz!r} must be a positive frequency in Hz.")
    if o.boundary not in ("clamped", "free"):
        raise InputError(f"[{where}] boundary = {o.boundary!r} must be 'clamped' or 'free'.")
    if o.rotation_method not in ("fit", "curl"):
        raise InputError(f"[{where}] rotation_method = {o.rotation_method!r} must be 'fit' or 'curl'.")
    if not 0 < o.fit_radius_m < 1:
        raise InputError(f"[{where}] fit_radius_m = {o.fit_radius_m!r} must be a positive length in metres (about 0.02).")
    if o.family_rule not in ("auto", "energy", "contact"):
        raise InputError(f"[{where}] family_rule = {o.family_rule!r} must be 'auto', 'energy' or 'contact'.")
    return o


def check_damping(damping: Mapping[str, float], where: str = "damping") -> dict[str, float]:
    """Damping overrides checked: keys are families (:data:`FAMILIES`) or mode labels such as
    ``"(2,0)"``, ``"(3,r)"``, ``"(4,c)"``; values viscous ratios in [0, 1)."""
    out = {}
    for key, value in damping.items():
        if key not in FAMILIES and not ModeLabel.is_label(key):
            raise InputError(f"[{where}] '{key}': not a family ({', '.join(FAMILIES)}) nor a mode label like '(2,0)', "
                             f"'(3,r)' or '(4,c)'.")
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0 <= value < 1):
            raise InputError(f"[{where}] '{key}' = {value!r} must be a viscous damping ratio between 0 and 1.")
        out[key] = float(value)
    return out


def type_mask() -> np.ndarray:
    """Boolean (6, 6) mask of same-type pairs in cylindrical order (u_r, u_t, u_z, b_r, b_t, b_z)."""
    cyl_type_i = cylindrical_to_contact("right").T @ TYPE_I.astype(float) > 0.5
    return np.equal.outer(cyl_type_i, cyl_type_i)


def _contact_node(section: Section, section_mesh: SectionMesh) -> int:
    if section.contact_point is None:
        raise InputError("section has no contact_point; give [section] contact_point = [r, z] in metres.")
    distance, node = cKDTree(section_mesh.nodes).query(section.contact_point)
    if distance > 1e-6:
        raise InputError(f"the contact point {section.contact_point} is not a mesh node (nearest {distance:.3g} m away).")
    return int(node)


def _midline_probe(ops: HarmonicOperators, section: Section) -> Callable[[np.ndarray], np.ndarray]:
    line = radial_midline(section)
    probes = ops.probe_basis.probes(line.T)
    uz = ops.component_dofs[2]
    return lambda vector: probes @ vector[uz]


def _rim_probe(ops: HarmonicOperators, section: Section, nodes: np.ndarray) -> Callable[[np.ndarray], tuple[float, ...]]:
    rim = rim_nodes(nodes, section.contact_point)
    dofs = [d[rim] for d in ops.component_dofs]
    weights = ops.M.diagonal()[dofs[0]]
    return lambda vector: rim_motion(vector, dofs, nodes[rim], weights)


def _shape_columns(rows: Sequence[_Mode], n_dofs: int) -> np.ndarray:
    """The rows' shapes as columns (n_dofs, len(rows)), stacked component by component."""
    return np.array([row.shape.T.ravel() for row in rows]).reshape(len(rows), n_dofs).T


def _follow_families(rows: list[_Mode], M_ordered) -> list[_Mode]:
    """:func:`follow_families_down` on the settled rows, with mass-weighted MAC of their shapes."""
    def mac_with_next(here, above):
        return mac_matrix(*(_shape_columns([rows[i] for i in ids], M_ordered.shape[0]) for ids in (here, above)), M_ordered)

    classes = follow_families_down([row.cls for row in rows], np.array([row.n for row in rows]),
                                   np.array([row.f_hz for row in rows]), mac_with_next)
    return [row._replace(cls=cls) for row, cls in zip(rows, classes)]


def _residual(ops: HarmonicOperators, n: int, O: np.ndarray, psi: np.ndarray, f_hz: np.ndarray) -> np.ndarray:
    """Static flexibility of harmonic n at the contact point not captured by its modes (6, 6), m/N."""
    free = ops.free_dofs
    K = ops.stiffness(n)[free][:, free].tocsc()
    X = sla.splu(K).solve(np.ascontiguousarray(O[:, free].T))
    static = O[:, free] @ X
    omega2 = (2 * np.pi * f_hz) ** 2
    modal = (psi.T / omega2) @ psi
    return (static - modal) * type_mask()


class _Mode(NamedTuple):
    f_hz: float
    n: int
    cls: object
    psi: np.ndarray
    shape: np.ndarray


def solve_wheel(section: Section, section_mesh: SectionMesh, options: SolveOptions = SolveOptions(), *,
                damping: Mapping[str, float] | None = None, progress: Callable[[int], None] | None = None) -> ModalBasis:
    """:func:`solve_modal_basis` with its options as one :class:`SolveOptions` (checked first)."""
    fields = dataclasses.asdict(check_solve_options(options))
    fields.pop("allow_high_harmonics")
    return solve_modal_basis(section, section_mesh, **fields, damping=damping, progress=progress)


def solve_modal_basis(
    section: Section,
    section_mesh: SectionMesh,
    *,
    f_max_hz: float = 10000.0,
    n_max: int = 12,
    boundary: Boundary = "clamped",
    rotation_method: RotationMethod = "fit",
    fit_radius_m: float = DEFAULT_FIT_RADIUS_M,
    damping: Mapping[str, float] | None = None,
    family_rule: str = "auto",
    progress: Callable[[int], None] | None = None,
) -> ModalBasis:
    """Every mode of harmonics 0..n_max below ``f_max_hz``, classified and mass-normalised.

    Parameters
    ----------
    section, section_mesh
        The section (metres) and its mesh.
    f_max_hz
        Frequency limit in Hz.
    n_max
        Highest harmonic (nodal diameters).
    boundary
        ``"clamped"`` (hub bore fixed) or ``"free"``.
    rotation_method, fit_radius_m
        How rotations at the contact point are found (see :func:`observation_operator`); metres.
    family_rule
        ``"energy"``, ``"contact"`` or ``"auto"`` (see :mod:`femodal.classify`).
    damping
        Damping ratio overrides by mode label (e.g. ``{"(2,0)": 5e-4}``) or by family name.
    progress
        Called with each harmonic once it is solved.
    """
    if n_max < 0:
        raise InputError(f"n_max = {n_max} must be >= 0.")
    overrides = check_damping(damping or {})
    ops = assemble_operators(section_mesh, section.materials, boundary=boundary)
    node = _contact_node(section, section_mesh)
    probe = _midline_probe(ops, section)
    rule = family_rule_for(section, family_rule)
    soft = soft_regions(section)
    stiff_mass = stiff_parts_mass(ops, soft) if soft else None
    centre = tuple(name for name in ops.regions if name not in soft and name != contact_region(section)) if soft else ()
    rim = _rim_probe(ops, section, section_mesh.nodes)
    parts = group_operators(section_mesh, section.materials, wheel_parts(section_mesh.nodes, _p2_triangles(ops), section.contact_point))
    comps = ops.component_dofs
    rows, residual = [], np.zeros((6, 6))
    order = np.concatenate(comps)  # shapes stacked component by component, as below
    M_ordered = ops.M[order][:, order]
    previous: tuple[list[int], np.ndarray] = ([], np.zeros((len(order), 0)))
    for n in range(n_max + 1):
        O = observation_operator(ops, node, n, rotation_method, fit_radius_m)
        harmonic_psi, harmonic_f, harmonic = [], [], []
        for block in solve_harmonic(ops, n, f_max_hz):
            for j in range(len(block.f_hz)):
                vec = block.vectors[:, j]
                cls = classify_mode(ops, vec, n, float(block.f_hz[j]), node, probe, torsional=block.subfamily == "torsional",
                                    rule=rule, soft=soft, stiff_mass=stiff_mass, rim=rim, centre=centre,
                                    parts=parts)
                psi = O @ vec
                harmonic.append(_Mode(float(block.f_hz[j]), n, cls, psi, np.stack([vec[c] for c in comps], axis=1)))
                if block.f_hz[j] > 0:
                    harmonic_psi.append(psi)
                    harmonic_f.append(block.f_hz[j])
        vectors = _shape_columns(harmonic, len(order))
        continuity = mac_matrix(vectors, previous[1], M_ordered) if previous[0] and harmonic else None
        settled = fill_ladder(n, [row.f_hz for row in harmonic], [row.cls for row in harmonic], continuity, previous[0])
        rows += [row._replace(cls=cls) for row, cls in zip(harmonic, settled)]
        axial = [j for j, cls in enumerate(settled) if cls.family == "axial"]
        previous = ([settled[j].m for j in axial], vectors[:, axial])
        if boundary == "clamped":
            psi_n = np.array(harmonic_psi).reshape(-1, 6)
            residual += _residual(ops, n, O, psi_n, np.array(harmonic_f))
        log.info("harmonic n = %d: %d modes below %g Hz", n, sum(1 for row in rows if row.n == n), f_max_hz)
        if progress is not None:
            progress(n)
    rows = _follow_families(rows, M_ordered)
    rows.sort(key=lambda row: (row.f_hz, row.n))
    labels = unique_labels([row.cls.label for row in rows])
    unknown = sorted(set(overrides) - set(labels) - set(FAMILIES))
    if unknown:
        raise InputError(f"[damping] {unknown}: no mode below {f_max_hz:g} Hz has this label; labels are {sorted(set(labels))}.")
    zeta = [overrides.get(label, overrides.get(row.cls.family, default_damping(row.n, row.cls.family)))
            for row, label in zip(rows, labels)]
    return ModalBasis(
        element_properties=_element_properties(section, section_mesh),
        interface_nodes=_boundary_nodes(ops, section_mesh),
        **_node_sets(ops, section_mesh),
        f_hz=np.array([r.f_hz for r in rows]),
        n=np.array([r.n for r in rows], dtype=np.int64),
        m=np.array([r.cls.m for r in rows], dtype=np.int64),
        family=tuple(r.cls.family for r in rows),
        label=tuple(labels),
        multiplicity=np.array([1 if r.n == 0 else 2 for r in rows], dtype=np.int64),
        modal_mass_kg=np.ones(len(rows)),
        damping_ratio=np.array(zeta, dtype=float),
        energy_share=np.array([r.cls.energy_share for r in rows]).reshape(-1, 3),
        contact_share=np.array([r.cls.contact_share for r in rows]).reshape(-1, 3),
        label_confidence=np.array([r.cls.confidence for r in rows]),
        label_reason=tuple(r.cls.reason for r in rows),
        region_names=tuple(ops.regions),
        region_kinetic_share=np.array([r.cls.region_kinetic for r in rows]).reshape(len(rows), len(ops.regions)),
        region_strain_share=np.array([r.cls.region_strain for r in rows]).reshape(len(rows), len(ops.regions)),
        evidence_names=EVIDENCE,
        label_evidence=np.array([r.cls.evidence for r in rows]).reshape(len(rows), len(EVIDENCE)),
        shapes=np.array([r.shape for r in rows]).reshape(len(rows), -1, 3),
        nodes=section_mesh.nodes.copy(),
        triangles=_p2_triangles(ops),
        contact_point=np.asarray(section.contact_point, dtype=float),
        contact_node=node,
        contact_psi=np.array([r.psi for r in rows]).reshape(-1, 6),
        residual_flexibility=residual if boundary == "clamped" else None,
        boundary=boundary,
        f_max_hz=float(f_max_hz),
        n_max=int(n_max),
        rotation_method=rotation_method,
    )


def _element_properties(section: Section, section_mesh: SectionMesh) -> np.ndarray:
    """(E, nu, rho) of every triangle, shape (n_elements, 3), Pa, -, kg/m^3."""
    props = np.zeros((section_mesh.mesh.t.shape[1], 3))
    for region, elements in section_mesh.regions.items():
        m = section.materials[section_mesh.region_materials[region]]
        props[elements] = (m.E, m.nu, m.rho)
    return props


def _boundary_nodes(ops: HarmonicOperators, section_mesh: SectionMesh, part: str = "hub_bore") -> np.ndarray:
    """Indices of the nodes (vertices and edge midpoints) on a boundary part (the hub bore by
    default); empty without one."""
    if part not in section_mesh.boundaries:
        return np.zeros(0, dtype=np.int64)
    dofs = np.unique(ops.basis.get_dofs(section_mesh.boundaries[part]).flatten())
    return np.flatnonzero(np.isin(ops.component_dofs[0], dofs)).astype(np.int64)


def _node_sets(ops: HarmonicOperators, section_mesh: SectionMesh) -> dict:
    """``node_set_names`` (the boundary parts, sorted) and ``node_sets`` (n_parts, n_nodes) bool."""
    names = tuple(sorted(section_mesh.boundaries))
    sets = np.zeros((len(names), len(section_mesh.nodes)), dtype=bool)
    for k, part in enumerate(names):
        sets[k, _boundary_nodes(ops, section_mesh, part)] = True
    return {"node_set_names": names, "node_sets": sets}


def _p2_triangles(ops: HarmonicOperators) -> np.ndarray:
    """Six node indices per element (3 vertices, 3 edge midpoints) in scikit-fem order."""
    return (ops.basis.element_dofs[0::3] // 3).T.copy()
