"""Mesh sizes of a section and the node count they give, estimated before gmsh starts (SI units,
metres): the bound that refuses a runaway mesh."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..geometry.section import Section, section_area

__all__ = ["MeshSpec", "estimated_nodes", "check_mesh_size", "MAX_NODES"]


@dataclass(frozen=True, kw_only=True)
class MeshSpec:
    """Mesh sizes of a section, m.

    Attributes
    ----------
    size_m
        Global element size, m.
    tread_size_m
        Element size on the refined parts (tread and flange), m.
    tread_band_m
        Distance from the refined parts over which the size grows to ``size_m``, m.
    """

    size_m: float = 0.012
    tread_size_m: float = 0.005
    tread_band_m: float = 0.03

    def check(self, where: str = "mesh") -> "MeshSpec":
        """Check the sizes; returns ``self`` or raises an InputError naming ``[where] field``.

        Parameters
        ----------
        where : str
            The job table the sizes come from, for the message.

        Returns
        -------
        MeshSpec
            ``self``, when every size is a length in metres between 0 and 1.
        """
        for key in ("size_m", "tread_size_m", "tread_band_m"):
            value = getattr(self, key)
            if not (0 < value < 1):
                raise InputError(
                    f"[{where}] {key} = {value!r} must be a positive length in metres, below 1 m."
                )
        return self

    def scaled(self, factor: float) -> "MeshSpec":
        """All sizes multiplied by ``factor`` (for convergence studies)."""
        return MeshSpec(
            size_m=self.size_m * factor,
            tread_size_m=self.tread_size_m * factor,
            tread_band_m=self.tread_band_m,
        )


MAX_NODES = 300_000
"""The most nodes a section mesh may have (about 20 times the example's finest convergence mesh;
beyond it the per-harmonic factorisations need gigabytes and minutes each)."""


def estimated_nodes(section: Section, spec: MeshSpec) -> float:
    """The node count of the quadratic mesh gmsh will make, estimated before meshing.

    An equilateral triangle of edge h covers sqrt(3)/4 h^2; a 6-node mesh has about two nodes
    per triangle, and two per edge length h on the boundary. Over the refined band the size
    grows linearly from ``tread_size_m`` t to ``size_m`` h within ``tread_band_m`` b, which adds
    L b / (t h) triangle areas per unit length L of the refined parts.

    Parameters
    ----------
    section : Section
        The section (m).
    spec : MeshSpec
        Element sizes (m).

    Returns
    -------
    float
        Estimated nodes (within a factor of about three of gmsh's count).
    """
    area = section_area(section)
    refined = sum(_length(p.points) for p in section.parts if p.name in section.refine_parts)
    perimeter = sum(_length(np.vstack([r.outline, r.outline[:1]])) for r in section.regions)
    h, t, b = spec.size_m, min(spec.tread_size_m, spec.size_m), spec.tread_band_m
    interior = 2.0 / (np.sqrt(3) / 4) * (area / h**2 + refined * b / (t * h))
    return interior + 2.0 * perimeter / h  # the boundary's vertices and mid-side nodes


def _length(points: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def check_mesh_size(section: Section, spec: MeshSpec, where: str = "mesh") -> None:
    """Refuse sizes whose mesh would exceed :data:`MAX_NODES`, before gmsh starts (gmsh cannot
    be interrupted while it meshes).

    Parameters
    ----------
    section : Section
        The section (m).
    spec : MeshSpec
        Element sizes (m).
    where : str
        The job table the sizes come from, for the message.
    """
    nodes = estimated_nodes(section, spec)
    if nodes > MAX_NODES:
        raise InputError(
            f"[{where}] size_m = {spec.size_m:g}, tread_size_m = {spec.tread_size_m:g} would "
            f"give about {nodes:.2g} nodes, more than {MAX_NODES:,}; give larger sizes (the "
            "example uses 0.012 and 0.005 m)."
        )
