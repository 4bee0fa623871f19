"""One harmonic of the wheel: its eigenproblem, each mode's measurements and contact shape, and
the static flexibility its modes leave out (docs/theory/harmonic-fe.md).

The harmonics are independent of each other: :func:`solve_one_harmonic` solves harmonic n from a
:class:`HarmonicContext` (the operators and the measurement probes) and nothing else, so that
they may run in any order or at the same time. The solve names no mode: the labels are read
afterwards from the measurements, in one pass over every harmonic (:mod:`femodal.modes.reading`).
"""

from __future__ import annotations

import logging
import os
import sys
from concurrent.futures import ThreadPoolExecutor
from typing import Callable, NamedTuple, Sequence, TypeVar

import numpy as np
from scipy.spatial import cKDTree
from threadpoolctl import threadpool_limits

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

T = TypeVar("T")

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


def p2_triangles(ops: HarmonicOperators) -> np.ndarray:
    """Six node indices per element in scikit-fem order.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators.

    Returns
    -------
    numpy.ndarray
        (n_elements, 6) int: 3 vertices, then the midpoints of edges 0-1, 1-2, 2-0 (no units).
    """
    return (ops.basis.element_dofs[0::3] // 3).T.copy()


def default_workers() -> int:
    """The cores this process may use, or 1 inside a dask worker.

    A study runs one task per thread; more threads per task would oversubscribe the cores.

    Returns
    -------
    int
        Threads, a count (no units).
    """
    distributed = sys.modules.get("distributed")  # a dask worker has it loaded; importing costs 1 s
    if distributed is not None:
        try:
            distributed.get_worker()
            return 1
        except ValueError:  # loaded, but not running inside a worker
            pass
    if hasattr(os, "sched_getaffinity"):
        return max(1, len(os.sched_getaffinity(0)))
    return max(1, os.cpu_count() or 1)


def resolve_workers(workers: int | None) -> int:
    """``workers`` as a count of threads.

    Parameters
    ----------
    workers : int or None
        Threads asked for; None for :func:`default_workers`.

    Returns
    -------
    int
        At least 1 (no units); an InputError otherwise.
    """
    workers = default_workers() if workers is None else int(workers)
    if workers < 1:
        raise InputError(f"workers = {workers} must be at least 1.")
    return workers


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


def map_harmonics(
    solve: Callable[[int], T],
    n_max: int,
    *,
    workers: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> list[T]:
    """``solve(n)`` for n = 0..n_max, ``workers`` at a time in threads, each on one BLAS thread
    (so that the result does not depend on ``workers``), in n order.

    Parameters
    ----------
    solve : callable
        One harmonic's solve.
    n_max : int
        Highest harmonic.
    workers : int, optional
        Threads; default :func:`default_workers`.
    progress : callable, optional
        Called with each harmonic as it completes, in n order.

    Returns
    -------
    list
        ``solve(n)`` at index n.
    """
    workers = resolve_workers(workers)
    done = []
    with threadpool_limits(1), ThreadPoolExecutor(max_workers=min(workers, n_max + 1)) as pool:
        for n, result in enumerate(pool.map(solve, range(n_max + 1))):
            done.append(result)
            if progress is not None:
                progress(n)
    return done


def element_properties(section: Section, section_mesh: SectionMesh) -> np.ndarray:
    """(E, nu, rho) of every triangle.

    Parameters
    ----------
    section : Section
        The section, with its materials.
    section_mesh : SectionMesh
        Its mesh.

    Returns
    -------
    numpy.ndarray
        (n_elements, 3): Young's modulus (Pa), Poisson's ratio (dimensionless), density (kg/m^3).
    """
    props = np.zeros((section_mesh.mesh.t.shape[1], 3))
    for region, elements in section_mesh.regions.items():
        m = section.materials[section_mesh.region_materials[region]]
        props[elements] = (m.E, m.nu, m.rho)
    return props


def boundary_nodes(
    ops: HarmonicOperators, section_mesh: SectionMesh, part: str = "hub_bore"
) -> np.ndarray:
    """Indices of the nodes (vertices and edge midpoints) on a boundary part.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators.
    section_mesh : SectionMesh
        Its mesh.
    part : str
        The boundary part (the hub bore by default).

    Returns
    -------
    numpy.ndarray
        Node indices (no units); empty where the mesh has no such part.
    """
    if part not in section_mesh.boundaries:
        return np.zeros(0, dtype=np.int64)
    dofs = np.unique(ops.basis.get_dofs(section_mesh.boundaries[part]).flatten())
    return np.flatnonzero(np.isin(ops.component_dofs[0], dofs)).astype(np.int64)


def node_sets(ops: HarmonicOperators, section_mesh: SectionMesh) -> dict:
    """The nodes on each boundary part, for the basis file.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators.
    section_mesh : SectionMesh
        Its mesh.

    Returns
    -------
    dict
        ``node_set_names`` (the boundary parts, sorted) and ``node_sets`` (n_parts, n_nodes) bool
        (no units).
    """
    names = tuple(sorted(section_mesh.boundaries))
    sets = np.zeros((len(names), len(section_mesh.nodes)), dtype=bool)
    for k, part in enumerate(names):
        sets[k, boundary_nodes(ops, section_mesh, part)] = True
    return {"node_set_names": names, "node_sets": sets}
