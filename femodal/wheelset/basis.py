"""A wheelset's modes as a :class:`~femodal.basis.modal.ModalBasis`: the file, the mobilities, the
ROMs and the exports that take a wheel basis take a wheelset's too.

The basis holds every mode of the free (or axle-box supported) wheelset below the limit,
rigid-body modes included, with its wheelset label (:mod:`femodal.wheelset.modes`) and a family:
the lone wheel's family for a wheel mode (``(2,0)s`` is ``axial`` with m = 0), ``axle`` for axle
modes, ``disc`` for a brake disc's own modes, ``support`` for the wheelset moving on its springs
and ``rigid`` for rigid-body modes.
Its contact point is the right wheel's nominal one; a contact anywhere else (the left wheel's
tread, a flange) is reached by its boundary point (``point_rz``). Its node sets are the
section's boundary parts (``tread_right``, ``flange_left``, ``journal_right``, ...); with
``journals`` it carries the journals' Craig-Bampton ingredients (:mod:`femodal.wheelset.journals`).

Wheelset coordinates: z along the axle towards the right wheel, both wheels seen in one
cylindrical frame. The left wheel is the lone wheel turned half a turn about a radial axis
(its z and theta reversed), so in these coordinates both wheels' contacts map to the contact
frame as a right wheel does (:func:`femodal.fe.contact_point.cylindrical_to_contact` with
``"right"``),
and both turn at the same rate.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..basis.modal import JournalReduction, ModalBasis
from ..basis.solve import DEFAULT_DAMPING, LOW_HARMONIC_DAMPING, default_damping
from ..fe.assemble import HarmonicOperators
from ..fe.contact_point import DEFAULT_FIT_RADIUS_M, observation_operator
from ..fe.eigen import HarmonicModes
from ..fe.harmonics import contact_node, element_properties, node_sets, p2_triangles
from ..fe.measures import component_shares
from ..fe.mesh import SectionMesh
from ..geometry.section import Section
from ..modes.labels import ModeLabel
from .modes import WheelsetMode, mode_columns

__all__ = [
    "wheelset_basis",
    "wheelset_family",
    "is_wheelset_basis",
    "frame_side",
    "nominal_contact_point",
    "SUPPORT_DAMPING",
]

SUPPORT_DAMPING = 0.05
"""Damping ratio of the wheelset's modes on its axle-box springs (the primary suspension's
dampers and the bearings' losses: an order of magnitude, not a measurement)."""


def wheelset_family(mode: WheelsetMode | None) -> tuple[str, int]:
    """Family and nodal circles (-1 where not axial) of a wheelset mode; None: a rigid one.

    Parameters
    ----------
    mode : WheelsetMode or None
        The named mode; None for a rigid-body one.

    Returns
    -------
    tuple of (str, int)
        The family and the nodal circles (a count, no units).
    """
    if mode is None:
        return "rigid", -1
    if mode.carrier == "axle":
        return "axle", -1
    if mode.carrier == "supports":
        return "support", -1
    if mode.carrier.startswith("disc"):
        return "disc", -1
    label = ModeLabel.parse(mode.wheel_label)
    return label.family, label.m


def _damping(n: int, family: str) -> float:
    if family == "support":
        return SUPPORT_DAMPING
    if family in ("axle", "disc"):
        return LOW_HARMONIC_DAMPING
    return default_damping(n, family if family in DEFAULT_DAMPING else "axial")


def _rigid_labels(count: int) -> list[str]:
    return ["rigid" if k == 0 else f"rigid#{k + 1}" for k in range(count)]


def wheelset_basis(
    section: Section,
    section_mesh: SectionMesh,
    ops: HarmonicOperators,
    blocks: Mapping[int, list[HarmonicModes]],
    modes: Sequence[WheelsetMode],
    *,
    f_max_hz: float,
    n_max: int,
    journals: JournalReduction | None = None,
    fit_radius_m: float = DEFAULT_FIT_RADIUS_M,
) -> ModalBasis:
    """The basis of a solved wheelset (module docstring).

    Parameters
    ----------
    section, section_mesh : Section, SectionMesh
        The wheelset's section (m) and mesh.
    ops : HarmonicOperators
        Its operators (free, or with axle-box springs).
    blocks : mapping of int to list of HarmonicModes
        The solved harmonics by n.
    modes : sequence of WheelsetMode
        The elastic modes' names, in the order of :func:`femodal.wheelset.modes.mode_columns`.
    f_max_hz, n_max : float, int
        The band (Hz) and the highest harmonic solved.
    journals : JournalReduction, optional
        The journals' Craig-Bampton ingredients, carried along for the flexible-body export.
    fit_radius_m : float
        Radius of the rotation fit at the contact point, m.

    Returns
    -------
    ModalBasis
        Mass-normalised (kg^-1/2) modes in frequency order, rigid-body modes first.
    """
    columns = mode_columns(blocks, rigid=True)
    n_rigid = len(columns) - len(modes)
    named: list[WheelsetMode | None] = [None] * n_rigid + list(modes)
    node = contact_node(section, section_mesh)
    observe = {n: observation_operator(ops, node, n, "fit", fit_radius_m) for n in blocks}
    rows = _mode_rows(ops, columns, named, node, observe)
    regions = tuple(ops.regions)

    def shares(row, key):
        mode = row["mode"]
        return [0.0] * len(regions) if mode is None else [getattr(mode, key)[r] for r in regions]

    count = len(rows)
    return ModalBasis(
        f_hz=np.array([r["f_hz"] for r in rows]),
        n=np.array([r["n"] for r in rows], dtype=np.int64),
        m=np.array([r["m"] for r in rows], dtype=np.int64),
        family=tuple(r["family"] for r in rows),
        label=tuple(_rigid_labels(n_rigid) + [m.label for m in modes]),
        multiplicity=np.array([1 if r["n"] == 0 else 2 for r in rows], dtype=np.int64),
        modal_mass_kg=np.ones(count),
        damping_ratio=np.array([r["zeta"] for r in rows]),
        energy_share=np.array([r["energy"] for r in rows]).reshape(count, 3),
        contact_share=np.array([r["contact"] for r in rows]).reshape(count, 3),
        shapes=np.array([r["shape"] for r in rows]).reshape(count, -1, 3),
        nodes=section_mesh.nodes.copy(),
        triangles=p2_triangles(ops),
        contact_point=np.asarray(section.contact_point, dtype=float),
        contact_node=node,
        contact_psi=np.array([r["psi"] for r in rows]).reshape(count, 6),
        residual_flexibility=None,
        boundary="free" if not ops.springs else "bearings",
        f_max_hz=float(f_max_hz),
        n_max=int(n_max),
        region_names=regions,
        region_kinetic_share=np.array([shares(r, "kinetic_share") for r in rows]).reshape(
            count, len(regions)
        ),
        region_strain_share=np.array([shares(r, "strain_share") for r in rows]).reshape(
            count, len(regions)
        ),
        element_properties=element_properties(section, section_mesh),
        **node_sets(ops, section_mesh),
        journals=journals,
    )


def _mode_rows(ops: HarmonicOperators, columns, named, node: int, observe) -> list[dict]:
    """Each mode's frequency (Hz), harmonic, family, damping, energy and contact shares, section
    shape and contact shape, from its column of the solved harmonics."""
    rows = []
    for (n, block, j), mode in zip(columns, named):
        vec = block.vectors[:, j]
        energy, _, at_contact = component_shares(ops, vec, node)
        family, m = wheelset_family(mode)
        rows.append(
            dict(
                f_hz=float(block.f_hz[j]),
                n=n,
                m=m,
                family=family,
                zeta=0.0 if mode is None else _damping(n, family),
                energy=energy,
                contact=at_contact,
                shape=ops.section_shape(vec),
                psi=observe[n] @ vec,
                mode=mode,
            )
        )
    return rows


def is_wheelset_basis(basis: ModalBasis) -> bool:
    """Whether ``basis`` is a wheelset's (it has both wheels' treads).

    Parameters
    ----------
    basis : ModalBasis
        A basis (SI).

    Returns
    -------
    bool
        True for a wheelset's basis.
    """
    return {"tread_right", "tread_left"} <= set(basis.node_set_names)


def frame_side(basis: ModalBasis, side: str) -> str:
    """The side whose contact frame the basis's coordinates take: ``"right"`` for a wheelset's
    (both wheels seen as a right wheel sees itself, module docstring), else the wheel's ``side``.

    Parameters
    ----------
    basis : ModalBasis
        A wheel's or a wheelset's basis (SI).
    side : {"right", "left"}
        The wheel in question.

    Returns
    -------
    str
        ``"right"`` or ``"left"``.
    """
    return "right" if is_wheelset_basis(basis) else side


def nominal_contact_point(basis: ModalBasis, wheel: str) -> tuple[float, float]:
    """The nominal contact point (r, z) of a wheelset's ``wheel``, m: the basis's own for the
    right wheel; for the left one the node of its tread nearest the right one's mirror image
    (the same point of a mirrored wheel, or of a worn one near it).

    Parameters
    ----------
    basis : ModalBasis
        A wheelset's basis (m).
    wheel : {"right", "left"}
        The wheel.

    Returns
    -------
    tuple of 2 float
        (r, z), m.
    """
    if wheel == "right":
        return tuple(float(v) for v in basis.contact_point)
    tread = basis.node_set("tread_left")
    mirror = np.array([basis.contact_point[0], -basis.contact_point[1]])
    nearest = tread[np.argmin(np.linalg.norm(basis.nodes[tread] - mirror, axis=1))]
    return tuple(float(v) for v in basis.nodes[nearest])
