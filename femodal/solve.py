"""From a meshed section to a classified, mass-normalised :class:`ModalBasis`."""

from __future__ import annotations

from typing import Callable, Mapping

import numpy as np
import scipy.sparse.linalg as sla
from scipy.spatial import cKDTree

from .assemble import Boundary, HarmonicOperators, assemble_operators
from .basis import ModalBasis
from .classify import classify_mode, family_rule_for, radial_midline, unique_labels
from .contact import DEFAULT_FIT_RADIUS_M, TYPE_I, RotationMethod, cylindrical_to_contact, observation_operator
from .eigen import solve_harmonic
from .errors import InputError
from .geometry import Section
from .mesh import SectionMesh

__all__ = ["solve_modal_basis", "default_damping", "DEFAULT_DAMPING", "type_mask"]

DEFAULT_DAMPING = {"axial": 1e-4, "radial": 1e-4, "circumferential": 1e-4, "rigid": 0.0}
"""Viscous damping ratios of n >= 2 modes by family: the order of magnitude of measured
solid wheels, whose axial n >= 2 modes have zeta near 1e-4."""
LOW_HARMONIC_DAMPING = 1e-3
"""n = 0 and n = 1 modes couple to the axle and are more damped; their default zeta."""


def default_damping(n: int, family: str) -> float:
    """Default viscous damping ratio of a mode of harmonic ``n`` and ``family``."""
    if family == "rigid":
        return 0.0
    return LOW_HARMONIC_DAMPING if n <= 1 else DEFAULT_DAMPING[family]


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


def _residual(ops: HarmonicOperators, n: int, O: np.ndarray, psi: np.ndarray, f_hz: np.ndarray) -> np.ndarray:
    """Static flexibility of harmonic n at the contact point not captured by its modes (6, 6), m/N."""
    free = ops.free_dofs
    K = ops.stiffness(n)[free][:, free].tocsc()
    X = sla.splu(K).solve(np.ascontiguousarray(O[:, free].T))
    static = O[:, free] @ X
    omega2 = (2 * np.pi * f_hz) ** 2
    modal = (psi.T / omega2) @ psi
    return (static - modal) * type_mask()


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
    ops = assemble_operators(section_mesh, section.materials, boundary=boundary)
    node = _contact_node(section, section_mesh)
    probe = _midline_probe(ops, section)
    rule = family_rule_for(section, family_rule)
    comps = ops.component_dofs
    rows, residual = [], np.zeros((6, 6))
    for n in range(n_max + 1):
        O = observation_operator(ops, node, n, rotation_method, fit_radius_m)
        harmonic_psi, harmonic_f = [], []
        for block in solve_harmonic(ops, n, f_max_hz):
            for j in range(len(block.f_hz)):
                vec = block.vectors[:, j]
                cls = classify_mode(ops, vec, n, float(block.f_hz[j]), node, probe, torsional=block.subfamily == "torsional", rule=rule)
                psi = O @ vec
                rows.append((float(block.f_hz[j]), n, cls, psi, np.stack([vec[c] for c in comps], axis=1)))
                if block.f_hz[j] > 0:
                    harmonic_psi.append(psi)
                    harmonic_f.append(block.f_hz[j])
        if boundary == "clamped":
            psi_n = np.array(harmonic_psi).reshape(-1, 6)
            residual += _residual(ops, n, O, psi_n, np.array(harmonic_f))
        if progress is not None:
            progress(n)
    rows.sort(key=lambda row: (row[0], row[1]))
    labels = unique_labels([row[2].label for row in rows])
    overrides = dict(damping or {})
    zeta = []
    for row, label in zip(rows, labels):
        n, family = row[1], row[2].family
        zeta.append(overrides.get(label, overrides.get(family, default_damping(n, family))))
    return ModalBasis(
        f_hz=np.array([r[0] for r in rows]),
        n=np.array([r[1] for r in rows], dtype=np.int64),
        m=np.array([r[2].m for r in rows], dtype=np.int64),
        family=tuple(r[2].family for r in rows),
        label=tuple(labels),
        multiplicity=np.array([1 if r[1] == 0 else 2 for r in rows], dtype=np.int64),
        modal_mass_kg=np.ones(len(rows)),
        damping_ratio=np.array(zeta, dtype=float),
        energy_share=np.array([r[2].energy_share for r in rows]).reshape(-1, 3),
        contact_share=np.array([r[2].contact_share for r in rows]).reshape(-1, 3),
        shapes=np.array([r[4] for r in rows]).reshape(len(rows), -1, 3),
        nodes=section_mesh.nodes.copy(),
        triangles=_p2_triangles(ops),
        contact_point=np.asarray(section.contact_point, dtype=float),
        contact_node=node,
        contact_psi=np.array([r[3] for r in rows]).reshape(-1, 6),
        residual_flexibility=residual if boundary == "clamped" else None,
        boundary=boundary,
        f_max_hz=float(f_max_hz),
        n_max=int(n_max),
        rotation_method=rotation_method,
    )


def _p2_triangles(ops: HarmonicOperators) -> np.ndarray:
    """Six node indices per element (3 vertices, 3 edge midpoints) in scikit-fem order."""
    return (ops.basis.element_dofs[0::3] // 3).T.copy()
