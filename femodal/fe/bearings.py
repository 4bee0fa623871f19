"""Axle-box springs on the journals of a body of revolution (a wheelset on its bearings).

An axle box holds its journal as a ring: it resists the journal's mean axial displacement
(n = 0), and its mean lateral translation and tilt (n = 1); the spin about the axle is free.
Each resistance is a spring on a mean over the journal surface, so its energy is
1/2 k (c . u)^2 with c the averaging vector of that mean, and the harmonic stiffness gains
k c c^T (a 3D energy: the theta integral is in c). With u_r = U_r cos theta, u_theta =
U_theta sin theta, u_z = U_z cos theta (n = 1, S member), the surface mean of u_x is
(U_r - U_theta) / 2, and a tilt phi about y moves u_z = -phi r cos theta, so U_z / r = -phi.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from skfem import FacetBasis, LinearForm

from ..errors import InputError

__all__ = ["BearingSprings", "bearing_stiffness", "surface_mean", "MAX_STIFFNESS"]

MAX_STIFFNESS = 1e12
"""The stiffest axle box accepted, N/m (N m/rad for tilt): some fifty times a journal's own
steel stiffness, E times its length; beyond it the springs swamp the operators (the shifted
stiffness is numerically singular) and add nothing that a stiffer spring could show."""


@dataclass(frozen=True, kw_only=True)
class BearingSprings:
    """The springs of one axle box (per box).

    Parameters
    ----------
    radial_n_per_m : float
        Against the journal's lateral translation (vertical and horizontal alike), N/m.
    axial_n_per_m : float
        Against its translation along the axle, N/m.
    tilting_nm_per_rad : float
        Against its tilt, N m/rad.
    """

    radial_n_per_m: float = 1.2e6
    axial_n_per_m: float = 5.0e6
    tilting_nm_per_rad: float = 0.0

    def check(self, where: str = "bearings") -> "BearingSprings":
        """Check the stiffnesses; returns ``self`` or raises an InputError naming
        ``[where] field``."""
        for name in ("radial_n_per_m", "axial_n_per_m", "tilting_nm_per_rad"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise InputError(
                    f"[{where}] {name} = {value!r} must be a stiffness >= 0 (per axle box)."
                )
            if value > MAX_STIFFNESS:
                raise InputError(
                    f"[{where}] {name} = {value:g} is stiffer than {MAX_STIFFNESS:g} (per axle "
                    "box, SI): give at most that; it already holds the journal as rigidly as "
                    "its own steel."
                )
        return self


def surface_mean(section_mesh, part: str) -> tuple[np.ndarray, float, float]:
    """The averaging vector over the scalar P2 dofs (the nodes) of a boundary part.

    Parameters
    ----------
    section_mesh : SectionMesh
        The meshed section, m.
    part : str
        The boundary part (a bearing seat).

    Returns
    -------
    tuple of (numpy.ndarray, float, float)
        The weights (n_nodes,), summing to 1, whose product with a nodal field is its mean over the
        part's surface of revolution; the part's length (m) and its mean radius (m).
    """
    facets = section_mesh.boundaries.get(part)
    if facets is None or not len(facets):
        raise InputError(
            f"bearing on '{part}': no such boundary part; the section has "
            f"{sorted(section_mesh.boundaries)}."
        )
    from skfem import ElementTriP2

    fb = FacetBasis(section_mesh.mesh, ElementTriP2(), facets=facets)
    weights = LinearForm(lambda v, w: v).assemble(fb)
    radius = LinearForm(lambda v, w: v * w.x[0]).assemble(fb).sum() / weights.sum()
    return weights / weights.sum(), float(weights.sum()), float(radius)


def bearing_stiffness(ops, section_mesh, bearings) -> dict[int, sp.csr_matrix]:
    """The axle boxes' stiffness of each harmonic they act in (n = 0 and 1), 3D, N/m.

    Parameters
    ----------
    ops : HarmonicOperators
        The operators (their degree-of-freedom numbering).
    section_mesh : SectionMesh
        The mesh with the journals' boundary parts.
    bearings : mapping of str to BearingSprings
        Boundary part (a journal) -> the springs of its axle box.

    Returns
    -------
    dict of int to scipy.sparse.csr_matrix
        ``{0: K_axial, 1: K_radial + K_tilt}``, shape (n_dofs, n_dofs).
    """
    N = ops.basis.N
    ur, ut, uz = (np.asarray(d) for d in ops.component_dofs)
    out = {0: sp.csr_matrix((N, N)), 1: sp.csr_matrix((N, N))}
    for part, springs in bearings.items():
        springs.check(f"bearing {part}")
        c, _, radius = surface_mean(section_mesh, part)
        axial = _vector(N, (uz, c))
        lateral = _vector(N, (ur, 0.5 * c), (ut, -0.5 * c))
        tilt = _vector(N, (uz, -c / radius))
        out[0] = out[0] + springs.axial_n_per_m * (axial @ axial.T)
        out[1] = out[1] + springs.radial_n_per_m * (lateral @ lateral.T)
        out[1] = out[1] + springs.tilting_nm_per_rad * (tilt @ tilt.T)
    return {n: k.tocsr() for n, k in out.items()}


def _vector(N: int, *entries) -> sp.csc_matrix:
    rows = np.concatenate([dofs for dofs, _ in entries])
    values = np.concatenate([v for _, v in entries])
    keep = values != 0
    return sp.csc_matrix(
        (values[keep], (rows[keep], np.zeros(keep.sum(), dtype=int))), shape=(N, 1)
    )
