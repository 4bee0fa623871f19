"""What the FE solve measures on each mode for the reading of it (SI units; docs/guide/labels.md):
kinetic and strain energy by region and by wheel part (hub, web, rim), the kinetic share of each
displacement component and the motion at the contact node, the rim's rigid-body motion and the
axial displacement along the section's radial mid-line. :func:`measure_mode` gathers them as plain
data (:class:`ModeMeasures`), so that :mod:`femodal.modes` labels the modes without the operators.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
import scipy.sparse as sp

from ..geometry.section import Section
from .assemble import HarmonicOperators
from .regions import (
    RIM_DEPTH_SHARE,
    SOFT_LAYER_RATIO,
    WHEEL_PARTS,
    contact_region,
    radial_midline,
    rim_nodes,
    soft_regions,
    wheel_parts,
)

__all__ = [
    "ModeMeasures",
    "MeasureProbes",
    "measure_mode",
    "measure_probes",
    "component_shares",
    "SOFT_LAYER_RATIO",
    "RIM_DEPTH_SHARE",
    "WHEEL_PARTS",
    "soft_regions",
    "stiff_parts_mass",
    "energy_shares",
    "region_energy_shares",
    "contact_region",
    "wheel_parts",
    "part_energy_shares",
    "rim_nodes",
    "rim_motion",
    "radial_midline",
]


def stiff_parts_mass(ops: HarmonicOperators, soft: tuple[str, ...]) -> sp.csr_matrix:
    """Mass matrix of the regions not named in ``soft``: the wheel body's families use it.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators.
    soft : tuple of str
        The soft-layer regions.

    Returns
    -------
    scipy.sparse.csr_matrix
        The stiff parts' mass, kg per radian.
    """
    return sum(
        (M for name, (*_, M) in ops.regions.items() if name not in soft),
        start=sp.csr_matrix(ops.M.shape),
    ).tocsr()


def energy_shares(operators, vector: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Kinetic and strain energy share of each operator group for one mode vector.

    Parameters
    ----------
    operators : iterable of tuple
        (K0, K1, K2, M) of each group (N/m, kg).
    vector : numpy.ndarray
        The mode's amplitude vector, kg^-1/2.
    n : int
        The harmonic.

    Returns
    -------
    tuple of numpy.ndarray
        Kinetic and strain shares of each group, dimensionless, each summing to 1 (strain shares
        zero for a rigid-body mode).
    """
    kinetic = np.array([vector @ (M @ vector) for _, _, _, M in operators])
    strain = np.array(
        [
            vector @ (K0 @ vector) + n * (vector @ (K1 @ vector)) + n * n * (vector @ (K2 @ vector))
            for K0, K1, K2, _ in operators
        ]
    )
    return (
        kinetic / kinetic.sum(),
        strain / strain.sum() if strain.sum() > 0 else np.zeros_like(strain),
    )


def component_shares(
    ops: HarmonicOperators, vector: np.ndarray, node: int, mass=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Energy and contact shares of the displacement components of a mode vector.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators.
    vector : numpy.ndarray
        The mode's amplitude vector, kg^-1/2.
    node : int
        The contact node.
    mass : scipy.sparse matrix, optional
        The mass the kinetic energy is weighed with (kg), default the section's.

    Returns
    -------
    tuple of 3 numpy.ndarray
        The kinetic-energy share of (U_r, U_theta, U_z) (dimensionless, sum 1), their amplitudes at
        ``node`` (kg^-1/2), and the squared shares of those (dimensionless; zeros where the node
        stands still).
    """
    Mv = (ops.M if mass is None else mass) @ vector
    energy = np.array([vector[d] @ Mv[d] for d in ops.component_dofs])
    at_node = np.array([vector[d[node]] for d in ops.component_dofs])
    squared = at_node**2
    contact = squared / squared.sum() if squared.sum() > 0 else np.zeros(3)
    return energy / energy.sum(), at_node, contact


def region_energy_shares(
    ops: HarmonicOperators, vector: np.ndarray, n: int
) -> tuple[np.ndarray, np.ndarray]:
    """Kinetic and strain energy share of each region of ``ops.regions`` for one mode vector.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators, with each region's.
    vector : numpy.ndarray
        The mode's amplitude vector, kg^-1/2.
    n : int
        The harmonic.

    Returns
    -------
    tuple of numpy.ndarray
        Kinetic and strain shares per region, dimensionless (:func:`energy_shares`).
    """
    return energy_shares(ops.regions.values(), vector, n)


def part_energy_shares(parts: dict, vector: np.ndarray, n: int) -> tuple[float, ...]:
    """Kinetic shares of hub, web, rim, then their strain shares.

    Parameters
    ----------
    parts : dict
        Part name -> (K0, K1, K2, M) (N/m, kg), from :func:`wheel_parts` grouped by
        :func:`~femodal.fe.assemble.group_operators`.
    vector : numpy.ndarray
        The mode's amplitude vector, kg^-1/2.
    n : int
        The harmonic.

    Returns
    -------
    tuple of 6 float
        Dimensionless shares (zeros for a part not present).
    """
    present = [k for k, name in enumerate(WHEEL_PARTS) if name in parts]
    kinetic, strain = np.zeros(len(WHEEL_PARTS)), np.zeros(len(WHEEL_PARTS))
    kinetic[present], strain[present] = energy_shares(
        [parts[WHEEL_PARTS[k]] for k in present], vector, n
    )
    return (*kinetic, *strain)


def rim_motion(
    vector: np.ndarray, dofs: Sequence[np.ndarray], coords: np.ndarray, weights: np.ndarray
) -> tuple[float, ...]:
    """Rigid-body fit of the rim's cross-section, mass-weighted.

    Rotation is the rim's rocking in the section plane (out of plane, as in the (n,m) modes); the
    circumferential share includes the rim's twist in u_theta. The in-plane fit is
    u_r = a_r - phi dz, u_z = a_z + phi dr; the circumferential one
    u_theta = a_theta + c_r dr + c_z dz, with dr, dz from the rim's centre of mass.

    Parameters
    ----------
    vector : numpy.ndarray
        The mode's amplitude vector, kg^-1/2.
    dofs : sequence of 3 numpy.ndarray
        The rim nodes' (u_r, u_theta, u_z) indices into ``vector``.
    coords : numpy.ndarray
        Their (r, z), m.
    weights : numpy.ndarray
        Their lumped masses, kg.

    Returns
    -------
    tuple of 5 float
        The share of the rim's motion the fit explains, then the fit's radial, circumferential,
        axial and rotation shares; dimensionless.
    """
    u_r, u_t, u_z = (vector[d] for d in dofs)
    w = weights / weights.sum()
    dr, dz = (coords - w @ coords).T
    one, zero = np.ones_like(dr), np.zeros_like(dr)
    sw = np.sqrt(w)
    in_plane = np.block(
        [[one[:, None], zero[:, None], -dz[:, None]], [zero[:, None], one[:, None], dr[:, None]]]
    )
    a_r, a_z, phi = np.linalg.lstsq(
        in_plane * np.tile(sw, 2)[:, None], np.concatenate([u_r, u_z]) * np.tile(sw, 2), rcond=None
    )[0]
    a_t, c_r, c_z = np.linalg.lstsq(
        np.stack([one, dr, dz], axis=1) * sw[:, None], u_t * sw, rcond=None
    )[0]
    parts = np.array(
        [a_r**2, a_t**2 + w @ (c_r * dr + c_z * dz) ** 2, a_z**2, phi**2 * (w @ (dr**2 + dz**2))]
    )
    total = w @ (u_r**2 + u_t**2 + u_z**2)
    if total == 0:
        return (0.0, 0.0, 0.0, 0.0, 0.0)
    return (float(min(parts.sum() / total, 1.0)), *(float(x) for x in parts / parts.sum()))


@dataclass(frozen=True, kw_only=True)
class ModeMeasures:
    """What the solve measured on one mode, for its classification (plain data, no operators).

    Attributes
    ----------
    region_names : tuple of str
        The section's regions, in the operators' order (empty: one region, not split).
    region_kinetic, region_strain : tuple of float
        Kinetic and strain energy share of each region (dimensionless; each sums to 1, strain
        zeros for a rigid-body mode).
    energy_share : tuple of float
        Kinetic-energy share of (U_r, U_theta, U_z) of the stiff parts, dimensionless.
    at_contact : tuple of float
        The mode's (u_r, u_theta, u_z) at the contact node, kg^-1/2.
    contact_share : tuple of float
        Squared shares of ``at_contact``, dimensionless (zeros where the node stands still).
    midline_uz : numpy.ndarray
        Axial displacement along the radial mid-line from the bore to the flange tip, kg^-1/2.
    peak : float
        The mode's largest displacement component anywhere, kg^-1/2.
    rim_fit : tuple of float or None
        :func:`rim_motion` of the rim (explained share; radial, circumferential, axial and
        rotation shares), dimensionless; None where the section has no rim probe.
    part_shares : tuple of float
        Kinetic shares of hub, web and rim, then their strain shares (NaN without parts).
    torsional : bool
        The mode came from the torsional subproblem (n = 0, U_theta alone).
    """

    region_names: tuple[str, ...]
    region_kinetic: tuple[float, ...]
    region_strain: tuple[float, ...]
    energy_share: tuple[float, float, float]
    at_contact: tuple[float, float, float]
    contact_share: tuple[float, float, float]
    midline_uz: np.ndarray
    peak: float
    rim_fit: tuple[float, ...] | None
    part_shares: tuple[float, ...]
    torsional: bool = False


@dataclass(frozen=True)
class MeasureProbes:
    """The section's probes for :func:`measure_mode`, built once by :func:`measure_probes`.

    Attributes
    ----------
    node : int
        The contact point's mesh node.
    midline : callable
        Vector (n_dofs,) to the axial displacement along the radial mid-line, kg^-1/2.
    rim : callable
        Vector to its :func:`rim_motion` (dimensionless shares).
    stiff_mass : scipy.sparse.csr_matrix or None
        Mass of the stiff regions (kg), None where every region counts.
    parts : dict
        Hub, web and rim operators (:func:`wheel_parts`), SI.
    """

    node: int
    midline: Callable[[np.ndarray], np.ndarray]
    rim: Callable[[np.ndarray], tuple[float, ...]]
    stiff_mass: sp.csr_matrix | None
    parts: dict


def measure_probes(
    ops: HarmonicOperators,
    section: Section,
    nodes: np.ndarray,
    triangles: np.ndarray,
    node: int,
    parts: dict,
    soft: tuple[str, ...],
) -> MeasureProbes:
    """The probes of a section's modes.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators (SI).
    section : Section
        The section, m.
    nodes : numpy.ndarray
        Mesh nodes (n_nodes, 2), m.
    triangles : numpy.ndarray
        Six node indices per element.
    node : int
        The contact point's mesh node.
    parts : dict
        Hub, web and rim operators (SI), from :func:`wheel_parts` grouped by the assembly.
    soft : tuple of str
        Soft-layer regions (:func:`soft_regions`); their mass is left out of ``energy_share``.

    Returns
    -------
    MeasureProbes
        What :func:`measure_mode` reads with.
    """
    probes = ops.probe_basis.probes(radial_midline(section).T)
    uz = ops.component_dofs[2]
    rim = rim_nodes(nodes, section.contact_point)
    dofs = [d[rim] for d in ops.component_dofs]
    weights = ops.M.diagonal()[dofs[0]]
    return MeasureProbes(
        node=node,
        midline=lambda vector: probes @ vector[uz],
        rim=lambda vector: rim_motion(vector, dofs, nodes[rim], weights),
        stiff_mass=stiff_parts_mass(ops, soft) if soft else None,
        parts=parts,
    )


def measure_mode(
    ops: HarmonicOperators,
    probes: MeasureProbes,
    vector: np.ndarray,
    n: int,
    torsional: bool = False,
) -> ModeMeasures:
    """Measure one mode of harmonic ``n`` for its classification.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators (SI).
    probes : MeasureProbes
        The section's probes (:func:`measure_probes`).
    vector : numpy.ndarray
        The mode's amplitude vector (n_dofs,), kg^-1/2.
    n : int
        The harmonic.
    torsional : bool
        The mode came from the torsional subproblem.

    Returns
    -------
    ModeMeasures
        Energies, contact motion, rim fit and mid-line profile (SI).
    """
    names = tuple(ops.regions)
    kinetic, strain = region_energy_shares(ops, vector, n) if names else ((), ())
    energy_share, at_contact, contact_share = component_shares(
        ops, vector, probes.node, probes.stiff_mass
    )
    return ModeMeasures(
        region_names=names,
        region_kinetic=tuple(float(k) for k in kinetic),
        region_strain=tuple(float(s) for s in strain),
        energy_share=tuple(float(e) for e in energy_share),
        at_contact=tuple(float(a) for a in at_contact),
        contact_share=tuple(float(c) for c in contact_share),
        midline_uz=probes.midline(vector),
        peak=float(np.abs(vector).max()),
        rim_fit=probes.rim(vector),
        part_shares=part_energy_shares(probes.parts, vector, n) if probes.parts else (np.nan,) * 6,
        torsional=torsional,
    )
