"""Node and element tables of a meshed section for its basis (SI units): the six nodes of each P2
triangle, each element's material constants, and the nodes of each boundary part."""

from __future__ import annotations

import numpy as np

from ..geometry.section import Section
from .assemble import HarmonicOperators
from .mesh import SectionMesh

__all__ = ["p2_triangles", "element_properties", "boundary_nodes", "node_sets"]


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
