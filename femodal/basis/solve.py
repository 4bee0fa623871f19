"""From a meshed section to a classified, mass-normalised :class:`ModalBasis`."""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass
from typing import Callable, Literal, Mapping

import numpy as np

from ..errors import InputError
from ..fe.assemble import Boundary
from ..fe.contact_point import DEFAULT_FIT_RADIUS_M, RotationMethod
from ..fe.harmonics import (
    boundary_nodes,
    default_workers,
    element_properties,
    harmonic_context,
    node_sets,
    p2_triangles,
    solve_harmonics,
    type_mask,
)
from ..fe.mesh import SectionMesh
from ..geometry.section import Section
from ..limits import require_band
from ..modes.classify import EVIDENCE, family_rule_for
from ..modes.labels import ModeLabel
from ..modes.ladder import unique_labels
from ..modes.reading import read_modes
from .modal import ModalBasis

__all__ = [
    "solve_modal_basis",
    "solve_wheel",
    "SolveOptions",
    "check_damping",
    "default_damping",
    "DEFAULT_DAMPING",
    "type_mask",
    "MAX_HARMONIC",
    "FAMILIES",
    "check_solve_options",
    "solve_harmonics",
    "default_workers",
]

log = logging.getLogger(__name__)

MAX_HARMONIC = 50
"""Highest n_max accepted without ``allow_high_harmonics``: 51 solves already take minutes, and
wheel squeal lives below n = 12 or so."""

FAMILIES = ("axial", "radial", "circumferential", "layer", "centre", "rigid")

DEFAULT_DAMPING = {
    "axial": 1e-4,
    "radial": 1e-4,
    "circumferential": 1e-4,
    "layer": 0.05,
    "centre": 1e-4,
    "rigid": 0.0,
}
"""Viscous damping ratios of n >= 2 modes by family: the order of magnitude of measured
solid wheels, whose axial n >= 2 modes have zeta near 1e-4; soft-layer modes get
zeta = eta / 2 for a rubber loss factor eta of about 0.1."""
LOW_HARMONIC_DAMPING = 1e-3
"""n = 0 and n = 1 modes couple to the axle and are more damped; their default zeta."""


def default_damping(n: int, family: str) -> float:
    """Default viscous damping ratio of a mode of harmonic ``n`` and ``family``.

    Parameters
    ----------
    n : int
        The harmonic.
    family : str
        The mode's family (:data:`FAMILIES`).

    Returns
    -------
    float
        The viscous damping ratio, dimensionless.
    """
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
        Contact-point rotations: rigid-section ``"fit"`` over ``fit_radius_m`` (m), or nodal
        ``"curl"``.
    family_rule
        ``"auto"``, ``"energy"`` or ``"contact"`` (:mod:`femodal.modes.classify`).
    allow_high_harmonics
        Accept n_max above :data:`MAX_HARMONIC`.
    """

    f_max_hz: float = 10000.0
    n_max: int = 12
    boundary: Boundary = "clamped"
    rotation_method: RotationMethod = "fit"
    fit_radius_m: float = DEFAULT_FIT_RADIUS_M
    family_rule: Literal["auto", "energy", "contact"] = "auto"
    allow_high_harmonics: bool = False


def check_solve_options(o: SolveOptions, where: str = "solve") -> SolveOptions:
    """``o`` if every field is valid, else an InputError naming ``[where] field`` and the fix.

    Parameters
    ----------
    o : SolveOptions
        The options (Hz, m).
    where : str
        The job table they come from, for the message.

    Returns
    -------
    SolveOptions
        ``o`` itself (SI units unchanged).
    """
    if isinstance(o.n_max, bool) or not isinstance(o.n_max, int):
        raise InputError(
            f"[{where}] n_max = {o.n_max!r} must be a whole number (the highest nodal-diameter "
            f"number)."
        )
    if o.n_max < 0:
        raise InputError(f"[{where}] n_max = {o.n_max} must be >= 0.")
    if o.n_max > MAX_HARMONIC and not o.allow_high_harmonics:
        raise InputError(
            f"[{where}] n_max = {o.n_max} is above {MAX_HARMONIC} (hours of solving); lower it, or "
            f"set "
            f"allow_high_harmonics = true to run it anyway."
        )
    if not o.f_max_hz > 0:
        raise InputError(f"[{where}] f_max_hz = {o.f_max_hz!r} must be a positive frequency in Hz.")
    require_band(o.f_max_hz, f"[{where}] f_max_hz")
    if o.boundary not in ("clamped", "free"):
        raise InputError(f"[{where}] boundary = {o.boundary!r} must be 'clamped' or 'free'.")
    if o.rotation_method not in ("fit", "curl"):
        raise InputError(
            f"[{where}] rotation_method = {o.rotation_method!r} must be 'fit' or 'curl'."
        )
    if not 0 < o.fit_radius_m < 1:
        raise InputError(
            f"[{where}] fit_radius_m = {o.fit_radius_m!r} must be a positive length in metres "
            f"(about 0.02)."
        )
    if o.family_rule not in ("auto", "energy", "contact"):
        raise InputError(
            f"[{where}] family_rule = {o.family_rule!r} must be 'auto', 'energy' or 'contact'."
        )
    return o


def check_damping(damping: Mapping[str, float], where: str = "damping") -> dict[str, float]:
    """Damping overrides checked: keys are families (:data:`FAMILIES`) or mode labels such as
    ``"(2,0)"``, ``"(3,r)"``, ``"(4,c)"``; values viscous ratios in [0, 1).

    Parameters
    ----------
    damping : mapping of str to float
        Family or label -> viscous damping ratio (dimensionless).
    where : str
        The job table they come from, for the message.

    Returns
    -------
    dict of str to float
        The overrides, checked (dimensionless).
    """
    out = {}
    for key, value in damping.items():
        if key not in FAMILIES and not ModeLabel.is_label(key):
            raise InputError(
                f"[{where}] '{key}': not a family ({', '.join(FAMILIES)}) nor a mode label like "
                f"'(2,0)', "
                f"'(3,r)' or '(4,c)'."
            )
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not (0 <= value < 1):
            raise InputError(
                f"[{where}] '{key}' = {value!r} must be a viscous damping ratio between 0 and 1."
            )
        out[key] = float(value)
    return out


def solve_wheel(
    section: Section,
    section_mesh: SectionMesh,
    options: SolveOptions = SolveOptions(),
    *,
    damping: Mapping[str, float] | None = None,
    progress: Callable[[int], None] | None = None,
    workers: int | None = None,
) -> ModalBasis:
    """:func:`solve_modal_basis` with its options as one :class:`SolveOptions` (checked first).

    Parameters
    ----------
    section, section_mesh : Section, SectionMesh
        The section (m) and its mesh.
    options : SolveOptions
        Frequency limit (Hz), highest harmonic, boundary and labelling options.
    damping : mapping of str to float, optional
        Damping ratio overrides (dimensionless) by mode label or family.
    progress : callable, optional
        Called with each harmonic once it is solved.
    workers : int, optional
        Harmonics solved at the same time (threads); the result does not depend on it.

    Returns
    -------
    ModalBasis
        Every mode below ``options.f_max_hz`` (Hz), classified and mass-normalised (kg^-1/2).
    """
    fields = dataclasses.asdict(check_solve_options(options))
    fields.pop("allow_high_harmonics")
    return solve_modal_basis(
        section, section_mesh, **fields, damping=damping, progress=progress, workers=workers
    )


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
    workers: int | None = None,
) -> ModalBasis:
    """Every mode of harmonics 0..n_max below ``f_max_hz``, classified and mass-normalised.

    Parameters
    ----------
    section, section_mesh : Section, SectionMesh
        The section (metres) and its mesh.
    f_max_hz : float
        Frequency limit in Hz.
    n_max : int
        Highest harmonic (nodal diameters).
    boundary : {"clamped", "free"}
        ``"clamped"`` (hub bore fixed) or ``"free"``.
    rotation_method, fit_radius_m : str, float
        How rotations at the contact point are found (see :func:`observation_operator`); metres.
    damping : mapping of str to float, optional
        Damping ratio overrides by mode label (e.g. ``{"(2,0)": 5e-4}``) or by family name.
    family_rule : {"auto", "energy", "contact"}
        The family rule (see :mod:`femodal.modes.classify`).
    progress : callable, optional
        Called with each harmonic once it is solved (in n order).
    workers : int, optional
        Harmonics solved at the same time (threads); default :func:`default_workers`. The
        result is the same, bit for bit, for any number.

    Returns
    -------
    ModalBasis
        Modes in frequency order: frequencies (Hz), labels, mass-normalised shapes (kg^-1/2),
        contact shapes and, clamped, the residual flexibility at the contact (m/N).
    """
    if n_max < 0:
        raise InputError(f"n_max = {n_max} must be >= 0.")
    overrides = check_damping(damping or {})
    ctx = harmonic_context(
        section,
        section_mesh,
        boundary=boundary,
        rotation_method=rotation_method,
        fit_radius_m=fit_radius_m,
    )
    rule = family_rule_for(section, family_rule)
    harmonics = solve_harmonics(ctx, n_max, f_max_hz, workers=workers, progress=progress)
    # solve first, then read: the labels come from the finished harmonics' measurements
    rows = read_modes(
        harmonics, _ordered_mass(ctx.ops), rule=rule, soft=ctx.soft, centre=ctx.centre
    )
    rows.sort(key=lambda row: (row.f_hz, row.n))
    labels = unique_labels([row.cls.label for row in rows])
    zeta = _damping_ratios(rows, labels, overrides, f_max_hz)
    residual = sum((h.residual for h in harmonics), np.zeros((6, 6)))
    return _basis(
        section,
        section_mesh,
        ctx,
        rows,
        labels,
        zeta,
        residual_flexibility=residual if boundary == "clamped" else None,
        f_max_hz=f_max_hz,
        n_max=n_max,
        rotation_method=rotation_method,
    )


def _ordered_mass(ops):
    """The mass matrix with the dofs stacked component by component, as the shapes are."""
    order = np.concatenate(ops.component_dofs)
    return ops.M[order][:, order]


def _damping_ratios(rows, labels, overrides: Mapping[str, float], f_max_hz: float) -> list[float]:
    unknown = sorted(set(overrides) - set(labels) - set(FAMILIES))
    if unknown:
        raise InputError(
            f"[damping] {unknown}: no mode below {f_max_hz:g} Hz has this label; labels are "
            f"{sorted(set(labels))}."
        )
    return [
        overrides.get(label, overrides.get(row.cls.family, default_damping(row.n, row.cls.family)))
        for row, label in zip(rows, labels)
    ]


def _basis(section, section_mesh, ctx, rows, labels, zeta, **fields) -> ModalBasis:
    """The :class:`ModalBasis` of the settled, sorted rows."""
    ops, count = ctx.ops, len(rows)

    def stacked(key, width):
        return np.array([key(r) for r in rows]).reshape(count, width)

    return ModalBasis(
        element_properties=element_properties(section, section_mesh),
        interface_nodes=boundary_nodes(ops, section_mesh),
        **node_sets(ops, section_mesh),
        f_hz=np.array([r.f_hz for r in rows]),
        n=np.array([r.n for r in rows], dtype=np.int64),
        m=np.array([r.cls.m for r in rows], dtype=np.int64),
        family=tuple(r.cls.family for r in rows),
        label=tuple(labels),
        multiplicity=np.array([1 if r.n == 0 else 2 for r in rows], dtype=np.int64),
        modal_mass_kg=np.ones(count),
        damping_ratio=np.array(zeta, dtype=float),
        energy_share=stacked(lambda r: r.cls.energy_share, 3),
        contact_share=stacked(lambda r: r.cls.contact_share, 3),
        label_confidence=np.array([r.cls.confidence for r in rows]),
        label_reason=tuple(r.cls.reason for r in rows),
        region_names=tuple(ops.regions),
        region_kinetic_share=stacked(lambda r: r.cls.region_kinetic, len(ops.regions)),
        region_strain_share=stacked(lambda r: r.cls.region_strain, len(ops.regions)),
        evidence_names=EVIDENCE,
        label_evidence=stacked(lambda r: r.cls.evidence, len(EVIDENCE)),
        shapes=np.array([r.shape for r in rows]).reshape(count, -1, 3),
        nodes=section_mesh.nodes.copy(),
        triangles=p2_triangles(ops),
        contact_point=np.asarray(section.contact_point, dtype=float),
        contact_node=ctx.node,
        contact_psi=stacked(lambda r: r.psi, 6),
        boundary=ops.boundary,
        **fields,
    )
