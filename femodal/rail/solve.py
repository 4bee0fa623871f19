"""The rail model solved over frequency: dispersion, tracked branches, cut-ons, point mobilities.

Every frequency is solved on one reduced model (:mod:`femodal.rail.reduction`), checked against
the full model and enriched where the check fails (:data:`WAVE_RESIDUAL_TOLERANCE`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from scipy.spatial import cKDTree

from ..errors import InputError
from ..fe.harmonics import resolve_workers
from ..fe.mesh import MeshSpec, SectionMesh, mesh_section
from ..frames import axial_rotation
from .branches import Branch, track_branches
from .labels import label_shapes, nodal_shapes
from .operators import WaveguideOperators, assemble_waveguide
from .options import RailSolve, check_rail_solve, sample_frequencies
from .reduction import reduce_waveguide
from .section import (
    RailSpec,
    SectionProperties,
    build_rail_section,
    calibrate_pad,
    crown_points,
    patch_loads,
    section_properties,
)
from .sweep import WAVE_RESIDUAL_TOLERANCE, sweep_waves
from .waves import (
    axial_patterns,
    free_waves,
    section_cut_ons,
)

__all__ = [
    "RailSolve",
    "RailModel",
    "RailResult",
    "RailWaves",
    "RAIL_MESH",
    "build_rail_model",
    "solve_rail",
    "sample_frequencies",
    "propagating_waves",
    "WAVE_RESIDUAL_TOLERANCE",
    "check_rail_solve",
]

RAIL_MESH = MeshSpec(size_m=0.02, tread_size_m=0.005, tread_band_m=0.02)
"""Default rail mesh: 20 mm elements, 5 mm on the crown."""


@dataclass(frozen=True, kw_only=True)
class RailModel:
    """A meshed rail with its (calibrated) materials and waveguide operators.

    Attributes
    ----------
    spec : RailSpec
        The rail and pad (SI).
    section_mesh : SectionMesh
        The mesh, m.
    operators : WaveguideOperators
        K0, K1, K2 (N/m per m) and M (kg/m).
    properties : SectionProperties
        The rail's section properties (m^2, m^4).
    pad_modulus_pa : float or None
        The calibrated pad modulus, Pa (None without a pad).
    points_m : numpy.ndarray
        The response points (P, 2), (y, z) in m.
    point_nodes : numpy.ndarray
        Their mesh nodes.
    rail_nodes : numpy.ndarray
        The rail's nodes (not the pad's).
    outline : numpy.ndarray
        The rail's outline (n, 2), m.
    """

    spec: RailSpec
    section_mesh: SectionMesh
    operators: WaveguideOperators
    properties: SectionProperties
    pad_modulus_pa: float | None
    points_m: np.ndarray
    point_nodes: np.ndarray
    rail_nodes: np.ndarray
    outline: np.ndarray


@dataclass(frozen=True, kw_only=True)
class RailResult:
    """Dispersion, tracked branches, cut-ons and point mobilities of a rail.

    Attributes
    ----------
    f_hz
        Frequencies, shape (n_f,), Hz.
    kappa
        Positive-going wavenumbers per frequency, shape (n_f, n_waves), rad/m (NaN where fewer).
    branches
        Waves tracked across frequency with their labels.
    cut_on_hz, cut_on_labels
        Cut-on frequencies (kappa = 0 section modes) and their wave types.
    points_m
        Response points (y, z), shape (n_points, 2), m.
    mobility
        Point mobility in rail axes (x along the rail, y lateral, z up), shape (n_points, n_f, 3,
        3), m/(s N); cross terms included.
    mobility_contact
        The same rotated by ``contact_angle_deg`` about x (passive rotation of the (y, z) block).
    basis_size
        Columns of the reduced basis the frequencies were solved on.
    enriched_hz
        Frequencies (Hz) whose full-model waves were added to the basis because a reduced wave
        failed the check against the full model (usually none).
    max_wave_residual
        Largest backward error in the full model of a tracked wave (after any enrichment).
    transfer
        Mobility matrix between all response points in one cross-section, rail axes, shape
        (n_f, 3 n_points, 3 n_points), point-major (x, y, z of point 0, then point 1, ...), m/(s N);
        its diagonal blocks are ``mobility``. None where not computed.
    """

    f_hz: np.ndarray
    kappa: np.ndarray
    branches: list[Branch]
    cut_on_hz: np.ndarray
    cut_on_labels: list[str]
    points_m: np.ndarray
    mobility: np.ndarray
    mobility_contact: np.ndarray
    model: RailModel | None = field(repr=False)
    basis_size: int = 0
    enriched_hz: tuple[float, ...] = ()
    max_wave_residual: float = 0.0
    contact_angle_deg: float = 0.0
    transfer: np.ndarray | None = field(default=None, repr=False)


def build_rail_model(spec: RailSpec, mesh: MeshSpec = RAIL_MESH) -> RailModel:
    """Mesh the rail (and pad), calibrate the pad modulus and assemble the waveguide operators.

    Parameters
    ----------
    spec : RailSpec
        The rail and pad (SI).
    mesh : MeshSpec
        Element sizes, m.

    Returns
    -------
    RailModel
        The model, ready to sweep.
    """
    section = build_rail_section(spec)
    section_mesh = mesh_section(section, mesh)
    materials = dict(section.materials)
    losses = {spec.material.name: spec.loss_factor}
    pad_modulus = None
    if spec.pad is not None:
        materials["pad"] = calibrate_pad(section_mesh, spec.pad, materials["pad"])
        losses["pad"] = spec.pad.loss_factor
        pad_modulus = materials["pad"].E
    ops = assemble_waveguide(
        section_mesh, materials, losses, fixed_part="pad_base" if spec.pad else None
    )
    outline = section.regions[0].outline
    points = crown_points(outline, spec.response_y_m)
    distance, nodes = cKDTree(section_mesh.nodes).query(points)
    if np.any(distance > 1e-9):
        raise InputError("response points are not mesh nodes; check rail.response_y_m.")
    elem_nodes = ops.basis.element_dofs[0::3][:, section_mesh.regions["rail"]] // 3
    return RailModel(
        spec=spec,
        section_mesh=section_mesh,
        operators=ops,
        properties=section_properties(section_mesh, spec.material),
        pad_modulus_pa=pad_modulus,
        points_m=points,
        point_nodes=nodes,
        rail_nodes=np.unique(elem_nodes),
        outline=outline,
    )


def solve_rail(
    spec: RailSpec,
    mesh: MeshSpec = RAIL_MESH,
    options: RailSolve = RailSolve(),
    progress: Callable[[int], None] | None = None,
    workers: int | None = None,
) -> RailResult:
    """Dispersion over the frequency range, tracked branches, cut-ons and point mobilities.

    Every frequency is solved on one reduced model
    (:func:`~femodal.rail.reduction.reduce_waveguide`):
    its waves give the dispersion and, all of them with their near field, the point mobilities.
    The full model's waves at :func:`sample_frequencies` span the basis; each frequency's tracked
    waves are checked against the full model (:data:`WAVE_RESIDUAL_TOLERANCE`), and where a check
    fails the full model's waves there join the basis and the frequency is solved again.

    Parameters
    ----------
    spec : RailSpec
        The rail, its pads and the response points (m, Pa).
    mesh : MeshSpec
        Element sizes of the cross-section, m.
    options : RailSolve
        Frequencies (Hz), waves kept and their decay limit (dB/m), contact angle (degrees).
    progress : callable, optional
        Called with the index of each frequency as it is solved, in frequency order.
    workers : int, optional
        Frequencies solved at the same time (threads, each on one BLAS thread: the result is
        the same for any number); default the cores available.

    Returns
    -------
    RailResult
        Waves, dispersion, cut-on frequencies (Hz) and mobilities (m/(s N)).
    """
    s = check_rail_solve(options)
    workers = resolve_workers(workers)  # before any work
    model = build_rail_model(spec, mesh)
    ops = model.operators
    f = np.linspace(s.f_min_hz, s.f_max_hz, s.n_frequencies)
    patches = [
        patch_loads(ops, model.section_mesh, y, spec.load_half_width_m) for y, _ in model.points_m
    ]
    axial_all = np.concatenate([axial_patterns(ops, L) for L in patches])
    loads = np.hstack(patches)
    reduced = reduce_waveguide(ops, loads, sample_frequencies(s), s.n_waves + 4)
    n_points = len(model.point_nodes)
    sweep = sweep_waves(
        ops,
        reduced,
        loads,
        axial_all,
        n_points,
        f,
        n_waves=s.n_waves,
        max_decay_db_per_m=s.max_decay_db_per_m,
        progress=progress,
        workers=workers,
    )
    wavesets, kappa, transfer, reduced, enriched, max_residual = sweep
    labels_of = lambda shapes: label_shapes(ops, shapes, model.rail_nodes, model.outline)
    branches = track_branches(ops, wavesets, labels_of, s.max_decay_db_per_m)
    cut_on, shapes = section_cut_ons(ops, s.f_max_hz)
    cut_labels = labels_of(shapes.astype(complex))
    mobility = np.stack(
        [transfer[:, 3 * p : 3 * p + 3, 3 * p : 3 * p + 3] for p in range(n_points)]
    )
    R = axial_rotation(s.contact_angle_deg)
    rotated = np.einsum("ij,pfjk,lk->pfil", R, mobility, R)
    return RailResult(
        f_hz=f,
        kappa=kappa,
        branches=branches,
        cut_on_hz=cut_on,
        cut_on_labels=cut_labels,
        points_m=model.points_m,
        mobility=mobility,
        mobility_contact=rotated,
        model=model,
        basis_size=reduced.V.shape[1],
        enriched_hz=tuple(enriched),
        max_wave_residual=max_residual,
        contact_angle_deg=s.contact_angle_deg,
        transfer=transfer,
    )


@dataclass(frozen=True, kw_only=True)
class RailWaves:
    """The propagating waves of a rail at one frequency, on the nodes of its outline.

    Attributes
    ----------
    f_hz
        Frequency, Hz.
    kappa
        Wavenumbers, shape (n_waves,), rad/m (positive-going, Im kappa <= 0).
    labels
        Wave types, one per wave.
    outline_yz
        Outline nodes (y, z), shape (n_ring, 2), m.
    shapes
        Displacements (x, y, z) of the outline nodes, shape (n_ring, 3, n_waves), arbitrary scale.
    """

    f_hz: float
    kappa: np.ndarray
    labels: tuple[str, ...]
    outline_yz: np.ndarray
    shapes: np.ndarray


def propagating_waves(model: RailModel, f_hz: float, n_waves: int = 8) -> RailWaves:
    """The waves of ``model`` at ``f_hz`` (Hz) that propagate (|Im kappa| < |Re kappa| / 10).

    Parameters
    ----------
    model : RailModel
        The rail.
    f_hz : float
        Frequency, Hz.
    n_waves : int
        Least-decaying waves looked at.

    Returns
    -------
    RailWaves
        Wavenumbers (rad/m), labels and shapes of the propagating waves.
    """
    if not f_hz > 0:
        raise InputError(f"frequency {f_hz!r} Hz must be positive.")
    ops = model.operators
    waves = free_waves(ops, f_hz, n_waves=n_waves)
    keep = np.abs(waves.kappa.imag) < 0.1 * np.abs(waves.kappa.real)
    if not np.any(keep):
        raise InputError(
            f"no propagating rail wave at {f_hz} Hz; pick a frequency above the first cut-on."
        )
    kappa, shapes = waves.kappa[keep], waves.shapes[:, keep]
    labels = label_shapes(ops, shapes, model.rail_nodes, model.outline)
    yz = ops.basis.mesh.doflocs.T
    ring = np.array([int(np.argmin(np.hypot(*(yz - p).T))) for p in model.outline])
    return RailWaves(
        f_hz=float(f_hz),
        kappa=kappa,
        labels=tuple(labels),
        outline_yz=yz[ring],
        shapes=nodal_shapes(ops, shapes)[ring],
    )
