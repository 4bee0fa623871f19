"""Meshing sections with gmsh (quadratic triangles) and reading them into scikit-fem.

The mesh goes through one path: gmsh writes a ``.msh`` file (MSH 4.1, physical
groups for the regions and the named boundary parts), and :func:`read_msh` builds
the scikit-fem mesh from it with meshio. scikit-fem's meshio reader does not parse
second-order facet tags, so :func:`read_msh` matches the 3-node boundary lines to
mesh facets by their end vertices.
"""

from __future__ import annotations

import logging
import os
import signal
import tempfile
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import meshio
import numpy as np
from scipy.spatial import cKDTree
from skfem import MeshTri2

from ..errors import FileFormatError, MeshError
from ..files import default_permissions
from ..geometry.section import DEFAULT_PART, Section, segment_part_names
from .mesh_spec import MAX_NODES, MeshSpec, check_mesh_size, estimated_nodes

__all__ = [
    "MeshSpec",
    "SectionMesh",
    "mesh_section",
    "read_msh",
    "estimated_nodes",
    "check_mesh_size",
    "MAX_NODES",
]

logger = logging.getLogger(__name__)
INTERFACE_PART = "interface"


@dataclass(frozen=True, kw_only=True)
class SectionMesh:
    """A quadratic triangle mesh of a section with its region and boundary tags.

    Attributes
    ----------
    mesh
        scikit-fem ``MeshTri2``; coordinates (r, z) in m.
    regions
        Region name -> element indices.
    boundaries
        Boundary part name -> facet indices (``faces`` for untagged outer facets).
    region_materials
        Region name -> material key.
    """

    mesh: MeshTri2
    regions: Mapping[str, np.ndarray]
    boundaries: Mapping[str, np.ndarray]
    region_materials: Mapping[str, str]

    @property
    def nodes(self) -> np.ndarray:
        """All node coordinates (vertices and edge midpoints), shape (n_nodes, 2), (r, z) in m."""
        return self.mesh.doflocs.T


def _add_regions(gmsh, section: Section) -> dict[str, list[int]]:
    surfaces = []
    for region in section.regions:
        pts = [gmsh.model.occ.addPoint(r, z, 0.0) for r, z in region.outline]
        lines = [gmsh.model.occ.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
        loop = gmsh.model.occ.addCurveLoop(lines)
        surfaces.append(gmsh.model.occ.addPlaneSurface([loop]))
    tools = []
    if section.contact_point is not None:
        tools.append((0, gmsh.model.occ.addPoint(*section.contact_point, 0.0)))
    # cut along y = 0; the right halves are meshed as mirror images of the left
    if section.mirrored:
        z = np.concatenate([np.asarray(r.outline)[:, 1] for r in section.regions])
        ends = [gmsh.model.occ.addPoint(0.0, v, 0.0) for v in (z.min() - 1.0, z.max() + 1.0)]
        tools.append((1, gmsh.model.occ.addLine(*ends)))
    if len(surfaces) > 1 or tools:
        _, out_map = gmsh.model.occ.fragment([(2, s) for s in surfaces], tools)
        gmsh.model.occ.synchronize()
        mapping = {
            r.name: [tag for dim, tag in out_map[i] if dim == 2]
            for i, r in enumerate(section.regions)
        }
    else:
        gmsh.model.occ.synchronize()
        mapping = {section.regions[0].name: surfaces}
    if section.mirrored:
        loose = [
            (1, t)
            for _, t in gmsh.model.getEntities(1)
            if len(gmsh.model.getAdjacencies(1, t)[0]) == 0
        ]
        gmsh.model.occ.remove(loose, recursive=True)
        gmsh.model.occ.synchronize()
        _mirror_surfaces(gmsh, [t for tags in mapping.values() for t in tags])
    return mapping


def _mirror_surfaces(gmsh, surfaces: list[int]) -> None:
    """Mesh each surface right of y = 0 as the mirror image of its partner on the left."""
    centre = {t: np.asarray(gmsh.model.occ.getCenterOfMass(2, t))[:2] for t in surfaces}
    left = [t for t in surfaces if centre[t][0] < 0]
    mirror = [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    for right in (t for t in surfaces if centre[t][0] > 0):
        target = centre[right] * np.array([-1.0, 1.0])
        partner = min(left, key=lambda t: np.linalg.norm(centre[t] - target))
        if np.linalg.norm(centre[partner] - target) > 1e-6 * (1.0 + np.linalg.norm(target)):
            raise MeshError("section.mirrored: the section is not symmetric about y = 0.")
        gmsh.model.mesh.setPeriodic(2, [right], [partner], mirror)


def _curve_points(gmsh, tag: int) -> np.ndarray:
    lo, hi = gmsh.model.getParametrizationBounds(1, tag)
    t = np.linspace(lo[0], hi[0], 3)
    return np.asarray(gmsh.model.getValue(1, tag, t)).reshape(-1, 3)[:, :2]


def _tag_curves(gmsh, section: Section) -> dict[str, list[int]]:
    """Boundary part name -> gmsh curve tags (interfaces between regions tagged separately)."""
    groups: dict[str, list[int]] = {}
    tol = 1e-7 * max(1.0, float(np.abs(section.regions[0].outline).max()))
    for _, tag in gmsh.model.getEntities(1):
        up, _ = gmsh.model.getAdjacencies(1, tag)
        xyz = _curve_points(gmsh, tag)
        if len(up) > 1:
            name = INTERFACE_PART
        else:
            name = segment_part_names(section, xyz[:1], xyz[2:], tol)[0]
        groups.setdefault(name, []).append(tag)
    return groups


def _initialize_gmsh(gmsh) -> None:
    """Start gmsh, keeping Python's SIGINT and SIGTERM handlers: gmsh's C++ start-up installs its
    own, after which SIGTERM would kill the process without cleaning up staged output."""
    main = threading.current_thread() is threading.main_thread()
    saved = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)} if main else {}
    # held back while gmsh's handlers are in place: a signal in that window is delivered to
    # Python's handler once it is back, instead of killing the process uncleaned
    old = signal.pthread_sigmask(signal.SIG_BLOCK, set(saved)) if main else None
    try:
        gmsh.initialize(interruptible=False)
        for sig, handler in saved.items():
            if handler is not None:
                signal.signal(sig, handler)
    finally:
        if old is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, old)


def mesh_section(
    section: Section, spec: MeshSpec = MeshSpec(), path: str | Path | None = None
) -> SectionMesh:
    """Mesh a section with quadratic (6-node) triangles.

    Parameters
    ----------
    section
        A validated section (m).
    spec
        Element sizes, m.
    path
        Where to keep the ``.msh`` file; a temporary file is used (and removed) if None.

    Returns
    -------
    SectionMesh
        Nodes in (r, z), m, with region and boundary-part tags.
    """
    import gmsh  # lazy: gmsh loads only when this runs (start-up time)

    spec.check()
    check_mesh_size(section, spec)
    own_session = not gmsh.isInitialized()
    if own_session:
        _initialize_gmsh(gmsh)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("section")
        region_surfaces = _add_regions(gmsh, section)
        curve_groups = _tag_curves(gmsh, section)
        for name, surfs in region_surfaces.items():
            gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, surfs), name)
        for name, curves in curve_groups.items():
            gmsh.model.setPhysicalName(1, gmsh.model.addPhysicalGroup(1, curves), name)
        refined = [c for name in section.refine_parts for c in curve_groups.get(name, [])]
        gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
        gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
        gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
        gmsh.option.setNumber("Mesh.MeshSizeMax", spec.size_m)
        if refined:
            dist = gmsh.model.mesh.field.add("Distance")
            gmsh.model.mesh.field.setNumbers(dist, "CurvesList", refined)
            gmsh.model.mesh.field.setNumber(dist, "Sampling", 200)
            thr = gmsh.model.mesh.field.add("Threshold")
            gmsh.model.mesh.field.setNumber(thr, "InField", dist)
            gmsh.model.mesh.field.setNumber(thr, "SizeMin", spec.tread_size_m)
            gmsh.model.mesh.field.setNumber(thr, "SizeMax", spec.size_m)
            gmsh.model.mesh.field.setNumber(thr, "DistMin", 0.0)
            gmsh.model.mesh.field.setNumber(thr, "DistMax", spec.tread_band_m)
            gmsh.model.mesh.field.setAsBackgroundMesh(thr)
        gmsh.option.setNumber("Mesh.Algorithm", 6)
        gmsh.option.setNumber("Mesh.ElementOrder", 2)
        gmsh.option.setNumber("Mesh.SecondOrderLinear", 1)
        gmsh.option.setNumber("Mesh.Binary", 0)
        gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
        try:
            gmsh.model.mesh.generate(2)
        except Exception as exc:  # gmsh raises plain Exception
            raise MeshError(f"gmsh could not mesh the section: {exc}") from exc
        materials = {r.name: r.material for r in section.regions}
        result = _section_mesh(_gmsh_mesh(gmsh), materials, "gmsh's mesh of the section")
        if path is not None:
            _write_msh(gmsh, Path(path))
    finally:
        gmsh.model.remove() if gmsh.isInitialized() else None
        if own_session:
            gmsh.finalize()
    return result


def _write_msh(gmsh, path: Path) -> None:
    """Write the mesh to ``path`` whole or not at all (a temporary file beside it, renamed)."""
    fd, tmp = tempfile.mkstemp(suffix=".msh", dir=path.parent)
    os.close(fd)
    try:
        gmsh.write(tmp)
        default_permissions(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def read_msh(path: str | Path, region_materials: Mapping[str, str] | None = None) -> SectionMesh:
    """Read a quadratic-triangle ``.msh`` file written by :func:`mesh_section`.

    Parameters
    ----------
    path
        The ``.msh`` file; its x, y coordinates are (r, z) in m.
    region_materials
        Region name -> material key; defaults to each region being its own material key.

    Returns
    -------
    SectionMesh
        The mesh with its region and boundary-part tags.
    """
    try:
        m = meshio.read(path)
    except Exception as exc:  # meshio raises several types
        raise FileFormatError(
            f"mesh file '{path}': cannot be read as a gmsh mesh ({exc})."
        ) from exc
    return _section_mesh(m, region_materials, f"mesh file '{path}'")


_GMSH_TYPES = {8: "line3", 9: "triangle6"}  # gmsh's element type numbers


def _gmsh_mesh(gmsh) -> meshio.Mesh:
    """The current gmsh model's mesh as :func:`meshio.read` would give it from the ``.msh``
    file: nodes and element blocks in the file's order (entity by entity), physical tags."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = np.empty(int(tags.max()) + 1, dtype=np.int64)
    index[tags.astype(np.int64)] = np.arange(len(tags))
    cells, physical = [], []
    for dim, entity in gmsh.model.getEntities():
        groups = gmsh.model.getPhysicalGroupsForEntity(dim, entity)
        if dim not in (1, 2) or not len(groups):
            continue
        for etype, _, nodes in zip(*gmsh.model.mesh.getElements(dim, entity)):
            if int(etype) in _GMSH_TYPES:
                data = index[nodes.astype(np.int64)].reshape(-1, 6 if dim == 2 else 3)
                cells.append((_GMSH_TYPES[int(etype)], data))
                physical.append(np.full(len(data), groups[0], dtype=np.int64))
    fields = {
        gmsh.model.getPhysicalName(dim, tag): np.array([tag, dim])
        for dim, tag in gmsh.model.getPhysicalGroups()
    }
    return meshio.Mesh(
        coords.reshape(-1, 3), cells, cell_data={"gmsh:physical": physical}, field_data=fields
    )


def _section_mesh(
    m: meshio.Mesh, region_materials: Mapping[str, str] | None, where: str
) -> SectionMesh:
    """The :class:`SectionMesh` of a gmsh mesh read by meshio (``where`` names it in errors)."""
    if "triangle6" not in m.cells_dict:
        raise FileFormatError(f"{where}: holds no 6-node triangles (found {sorted(m.cells_dict)}).")
    names = {int(tag): name for name, (tag, dim) in m.field_data.items()}
    dims = {int(tag): int(dim) for _, (tag, dim) in m.field_data.items()}
    points = np.ascontiguousarray(m.points[:, :2].T)
    triangles = m.cells_dict["triangle6"]
    used = np.unique(triangles)
    renumber = -np.ones(points.shape[1], dtype=np.int64)
    renumber[used] = np.arange(len(used))
    mesh = MeshTri2(points[:, used], renumber[triangles].T)
    regions: dict[str, list[np.ndarray]] = {}
    facets_by_part: dict[str, list[np.ndarray]] = {}
    vertex_pair_to_facet = {tuple(f): i for i, f in enumerate(np.sort(mesh.facets, axis=0).T)}
    vertex_tree = cKDTree(mesh.p.T)
    start = {"triangle6": 0, "line3": 0}
    for block, tags in zip(m.cells, m.cell_data["gmsh:physical"]):
        if block.type not in start:
            continue
        for tag in np.unique(tags):
            name = names.get(int(tag), str(int(tag)))
            sel = np.nonzero(tags == tag)[0]
            if block.type == "triangle6" and dims.get(int(tag), 2) == 2:
                regions.setdefault(name, []).append(start["triangle6"] + sel)
            elif block.type == "line3":
                _, ends = vertex_tree.query(points[:, block.data[sel][:, :2].ravel()].T)
                ends = np.sort(ends.reshape(-1, 2), axis=1)
                try:
                    idx = np.array([vertex_pair_to_facet[tuple(e)] for e in ends], dtype=np.int64)
                except KeyError as exc:
                    raise FileFormatError(
                        f"{where}: boundary line of '{name}' matches no facet."
                    ) from exc
                facets_by_part.setdefault(name, []).append(idx)
        start[block.type] += len(block.data)
    boundaries = {k: np.unique(np.concatenate(v)) for k, v in facets_by_part.items()}
    tagged = (
        np.concatenate(list(boundaries.values())) if boundaries else np.array([], dtype=np.int64)
    )
    rest = np.setdiff1d(mesh.boundary_facets(), tagged)
    if len(rest):
        boundaries[DEFAULT_PART] = np.union1d(
            boundaries.get(DEFAULT_PART, np.array([], dtype=np.int64)), rest
        )
    region_map = {k: np.sort(np.concatenate(v)) for k, v in regions.items()}
    materials = dict(region_materials) if region_materials else {k: k for k in region_map}
    return SectionMesh(
        mesh=mesh, regions=region_map, boundaries=boundaries, region_materials=materials
    )
