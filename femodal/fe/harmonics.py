"""One harmonic of the wheel: its eigenproblem, each mode's measurements and contact shape, and
the static flexibility its modes leave out (docs/theory/harmonic-fe.md).

The harmonics are independent of each other: :func:`solve_one_harmonic` solves harmonic n from a
:class:`HarmonicContext` (the operators and the measurement probes) and nothing else, so that
they may run in any order or at the same time. The solve names no mode: the labels are read
afterwards from the measurements, in one pass over every harmonic (:mod:`femodal.modes.reading`).
"""

from __future__ import annotations

import logging
from typing import Callable, NamedTuple, Sequence

import numpy as np
from scipy.spatial import cKDTree

from ..errors import InputError
from ..geometry.section import Section
from .assemble import Boundary, HarmonicOperators, assemble_operators, group_operators
from .contact_point import TYPE_I, RotationMethod, cylindrical_to_contact, observation_operator
from .eigen import solve_harmonic
from .measures import (
    MeasureProbes,
    ModeMeasures,
    contact_region,
    measure_mode,
    measure_probes,
    soft_regions,
    wheel_parts,
)
from .mesh import SectionMesh
from .nodes import boundary_nodes, element_properties, node_sets, p2_triangles
from .workers import default_workers, map_harmonics, resolve_workers

__all__ = [
    "solve_harmonics",
    "map_harmonics",
    "contact_node",
    "default_workers",
    "resolve_workers",
    "element_properties",
    "boundary_nodes",
    "node_sets",
    "HarmonicContext",
    "HarmonicModes",
    "Mode",
    "harmonic_context",
    "solve_one_harmonic",
    "type_mask",
    "p2_triangles",
]

log = logging.getLogger(__name__)


class Mode(NamedTuple):
    """One mode of one harmonic.

    Attributes
    ----------
    f_hz : float
        Frequency, Hz.
    n : int
        The harmonic.
    cls : ModeClass or None
        Its class, None until the modes are read (:func:`femodal.modes.reading.read_modes`).
    psi : numpy.ndarray
        Contact shape (6,), kg^-1/2 (rotations kg^-1/2 m^-1).
    shape : numpy.ndarray
        The section shape (n_nodes, 3), kg^-1/2.
    measures : ModeMeasures or None
        What its reading takes (:class:`~femodal.fe.measures.ModeMeasures`).
    """

    f_hz: float
    n: int
    cls: object
    psi: np.ndarray
    shape: np.ndarray
    measures: ModeMeasures | None = None


class HarmonicContext(NamedTuple):
    """What every harmonic's solve reads, built once by :func:`harmonic_context`.

    Attributes
    ----------
    ops : HarmonicOperators
        The section's operators (SI).
    node : int
        The contact point's mesh node.
    probes : MeasureProbes
        The measurement probes (:func:`~femodal.fe.measures.measure_probes`).
    soft : tuple of str
        The soft-layer regions.
    centre : tuple of str
        The stiff regions that do not carry the contact point (resilient wheels only).
    rotation_method : {"fit", "curl"}
        How rotations at the contact point are found.
    fit_radius_m : float
        Radius of the rotation fit, m.
    """

    ops: HarmonicOperators
    node: int
    probes: MeasureProbes
    soft: tuple
    centre: tuple
    rotation_method: RotationMethod
    fit_radius_m: float


class HarmonicModes(NamedTuple):
    """Harmonic n's modes in frequency order and its residual flexibility at the contact.

    Attributes
    ----------
    n : int
        The harmonic.
    modes : list of Mode
        Its modes, in frequency order (Hz).
    residual : numpy.ndarray
        The static flexibility (6, 6) at the contact its modes leave out, m/N (zero for a free
        wheel).
    """

    n: int
    modes: list
    residual: np.ndarray


def harmonic_context(
    section: Section,
    section_mesh: SectionMesh,
    *,
    boundary: Boundary,
    rotation_method: RotationMethod,
    fit_radius_m: float,
) -> HarmonicContext:
    """Assemble the operators and the measurement probes of a section.

    Parameters
    ----------
    section, section_mesh : Section, SectionMesh
        The section (m) and its mesh.
    boundary : {"clamped", "free"}
        Hub bore fixed, or a free wheel.
    rotation_method : str
        How rotations at the contact point are found.
    fit_radius_m : float
        Radius of the rotation fit, m.

    Returns
    -------
    HarmonicContext
        Everything :func:`solve_one_harmonic` needs.
    """
    ops = assemble_operators(section_mesh, section.materials, boundary=boundary)
    soft = soft_regions(section)
    centre = tuple(
        name for name in ops.regions if name not in soft and name != contact_region(section)
    )
    triangles = p2_triangles(ops)
    parts = group_operators(
        section_mesh,
        section.materials,
        wheel_parts(section_mesh.nodes, triangles, section.contact_point),
    )
    node = contact_node(section, section_mesh)
    return HarmonicContext(
        ops=ops,
        node=node,
        probes=measure_probes(ops, section, section_mesh.nodes, triangles, node, parts, soft),
        soft=soft,
        centre=centre if soft else (),
        rotation_method=rotation_method,
        fit_radius_m=fit_radius_m,
    )


def solve_one_harmonic(ctx: HarmonicContext, n: int, f_max_hz: float) -> HarmonicModes:
    """Every mode of harmonic ``n`` below ``f_max_hz`` (Hz), measured, with its contact shape.

    Parameters
    ----------
    ctx : HarmonicContext
        Operators and probes of the section.
    n : int
        The harmonic (nodal diameters).
    f_max_hz : float
        Frequency limit, Hz.

    Returns
    -------
    HarmonicModes
        The modes (unlabelled, with their measurements) and the residual flexibility at the
        contact point, m/N.
    """
    ops = ctx.ops
    O = observation_operator(ops, ctx.node, n, ctx.rotation_method, ctx.fit_radius_m)
    modes = []
    blocks = solve_harmonic(ops, n, f_max_hz)
    for block in blocks:
        torsional = block.subfamily == "torsional"
        for j in range(len(block.f_hz)):
            vec = block.vectors[:, j]
            measures = measure_mode(ops, ctx.probes, vec, n, torsional=torsional)
            f_hz = float(block.f_hz[j])
            modes.append(Mode(f_hz, n, None, O @ vec, ops.section_shape(vec), measures))
    elastic = [m for m in modes if m.f_hz > 0]
    residual = np.zeros((6, 6))
    if ops.boundary == "clamped":
        psi = np.array([m.psi for m in elastic]).reshape(-1, 6)
        static = [b.static for b in blocks]
        residual = _residual(O, psi, np.array([m.f_hz for m in elastic]), static)
    return HarmonicModes(n=n, modes=modes, residual=residual)


def type_mask() -> np.ndarray:
    """Boolean (6, 6) mask of same-type pairs in cylindrical order.

    Returns
    -------
    numpy.ndarray
        True where both of (u_r, u_t, u_z, b_r, b_t, b_z) are type I (cos n theta) or both type II
        (sin n theta); dimensionless.
    """
    cyl_type_i = cylindrical_to_contact("right").T @ TYPE_I.astype(float) > 0.5
    return np.equal.outer(cyl_type_i, cyl_type_i)


def contact_node(section: Section, section_mesh: SectionMesh) -> int:
    """The mesh node at the section's contact point.

    Parameters
    ----------
    section : Section
        The section, with its contact point (r, z) in m.
    section_mesh : SectionMesh
        Its mesh.

    Returns
    -------
    int
        The node within 1e-6 m of the contact point; an InputError when there is none.
    """
    if section.contact_point is None:
        raise InputError(
            "section has no contact_point; give [section] contact_point = [r, z] in metres."
        )
    distance, node = cKDTree(section_mesh.nodes).query(section.contact_point)
    if distance > 1e-6:
        raise InputError(
            f"the contact point {section.contact_point} is not a mesh node (nearest {distance:.3g} "
            f"m away)."
        )
    return int(node)


def _residual(
    O: np.ndarray, psi: np.ndarray, f_hz: np.ndarray, static_solves: Sequence[Callable]
) -> np.ndarray:
    """Static flexibility of harmonic n at the contact point not captured by its modes (6, 6),
    m/N. ``static_solves`` are the eigen solve's own factorisations of K (one per subproblem,
    which together span the free degrees of freedom): no second factorisation."""
    static = sum(O @ solve(O.T) for solve in static_solves)
    omega2 = (2 * np.pi * f_hz) ** 2
    modal = (psi.T / omega2) @ psi
    return (static - modal) * type_mask()


def solve_harmonics(
    ctx,
    n_max: int,
    f_max_hz: float,
    *,
    workers: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> list[HarmonicModes]:
    """Harmonics 0..n_max, each on its own (:func:`~femodal.fe.harmonics.solve_one_harmonic`),
    ``workers`` at a time in threads (the sparse factorisation and ARPACK release the GIL).

    Every harmonic runs on one BLAS thread whatever ``workers`` is, so that the result does not
    depend on it: the small dense products are faster so too (measured in
    benchmarks/wheel_basis.py).

    Parameters
    ----------
    ctx : HarmonicContext
        Operators and probes of the section.
    n_max : int
        Highest harmonic.
    f_max_hz : float
        Frequency limit, Hz.
    workers : int, optional
        Threads; default :func:`default_workers`.
    progress : callable, optional
        Called with each harmonic as it completes, in n order.

    Returns
    -------
    list of HarmonicModes
        Harmonic n at index n.
    """

    def solved(n: int) -> HarmonicModes:
        harmonic = solve_one_harmonic(ctx, n, f_max_hz)
        log.info("harmonic n = %d: %d modes below %g Hz", n, len(harmonic.modes), f_max_hz)
        return harmonic

    return map_harmonics(solved, n_max, workers=workers, progress=progress)
