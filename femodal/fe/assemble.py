"""Assembly of the harmonic operators of a meshed section with scikit-fem."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Literal, Mapping

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
from skfem import Basis, ElementTriP2, ElementVector, MeshTri1

from ..errors import InputError
from ..materials import Material, lame_parameters
from .forms import harmonic_element_matrices
from .mesh import SectionMesh

if TYPE_CHECKING:
    from .bearings import BearingSprings

__all__ = [
    "HarmonicOperators",
    "assemble_operators",
    "harmonic_weight",
    "Boundary",
    "group_operators",
]

Boundary = Literal["clamped", "free"]
COMPONENTS = ("r", "theta", "z")
AXIS_TOLERANCE_M = 1e-9
"""Nodes closer than this to r = 0 (m) lie on the axis."""


def harmonic_weight(n: int) -> float:
    """Integral over theta of cos^2(n theta): 2 pi for n = 0, pi for n >= 1.

    This is the one place where the 2D-to-3D normalisation lives: matrices scaled by
    it give 3D energies, so U^T M U = 1 means a 3D modal mass of 1 kg for each member
    of an n >= 1 pair (docs/theory/harmonic-fe.md#formulation).

    Parameters
    ----------
    n : int
        The harmonic (nodal diameters).

    Returns
    -------
    float
        The weight, rad.
    """
    if n < 0:
        raise InputError(f"harmonic n = {n} must be >= 0.")
    return 2 * np.pi if n == 0 else np.pi


def null_space_map(G: np.ndarray, rtol: float = 1e-10) -> sp.csr_matrix:
    """A sparse N with G N = 0 whose columns span the null space of ``G`` (a few dense rows):
    one unknown per independent row is eliminated (pivoted QR picks them) and written in terms
    of the unknowns the rows touch; rows that vanish (below ``rtol`` of the largest entry) are
    dropped.

    Parameters
    ----------
    G : ndarray
        Constraint rows, shape (n_rows, n).

    Returns
    -------
    scipy.sparse.csr_matrix
        Shape (n, n - rank): the identity on the kept unknowns, each eliminated one a
        combination of the kept unknowns its rows touch.
    """
    G = np.atleast_2d(np.asarray(G, dtype=float))
    n = G.shape[1]
    scale = np.abs(G).max(initial=0.0)
    G = G[np.abs(G).max(axis=1) > rtol * scale] if scale > 0 else G[:0]
    if not len(G):
        return sp.identity(n, format="csr")
    support = np.flatnonzero(np.abs(G).max(axis=0) > 0)
    _, r, order = la.qr(G[:, support], mode="economic", pivoting=True)
    rank = int(np.sum(np.abs(np.diag(r)) > rtol * np.abs(r[0, 0])))
    pivots = support[order[:rank]]
    kept = np.setdiff1d(np.arange(n), pivots)
    column = np.full(n, -1)
    column[kept] = np.arange(len(kept))
    others = np.setdiff1d(support, pivots)
    # u_pivots = -(G_p^+ G_o) u_others (least squares: G may have more rows than its rank)
    C = -np.linalg.lstsq(G[:, pivots], G[:, others], rcond=None)[0]  # (rank, n_others)
    rows = np.concatenate([kept, np.repeat(pivots, len(others))])
    cols = np.concatenate([column[kept], np.tile(column[others], rank)])
    values = np.concatenate([np.ones(len(kept)), C.ravel()])
    return sp.csr_matrix((values, (rows, cols)), shape=(n, len(kept)))


@dataclass(frozen=True, kw_only=True)
class HarmonicOperators:
    """Per-radian operators K(n) = K0 + n K1 + n^2 K2 and M of a section.

    Attributes
    ----------
    basis
        scikit-fem basis of the 3-component quadratic field (U_r, U_theta, U_z).
    K0, K1, K2, M
        Sparse matrices, shape (n_dofs, n_dofs); N/m (per radian) and kg.
    component_dofs
        Degree-of-freedom indices of U_r, U_theta, U_z, each shape (n_nodes,), ordered as
        the mesh nodes (``mesh.doflocs``).
    fixed_dofs
        Degrees of freedom held at zero by the boundary condition.
    boundary
        ``"clamped"`` (hub bore fixed) or ``"free"``.
    """

    basis: Basis
    K0: sp.csr_matrix
    K1: sp.csr_matrix
    K2: sp.csr_matrix
    M: sp.csr_matrix
    component_dofs: tuple[np.ndarray, np.ndarray, np.ndarray]
    fixed_dofs: np.ndarray
    boundary: str
    regions: Mapping[str, tuple[sp.csr_matrix, ...]] = field(default_factory=dict)
    """Each region's own (K0, K1, K2, M), for energies by region."""
    springs: Mapping[int, sp.csr_matrix] = field(default_factory=dict)
    """Stiffness of supports by harmonic (3D, N/m; axle boxes: :mod:`femodal.fe.bearings`), added to
    :meth:`stiffness`."""
    axis_nodes: np.ndarray = field(default_factory=lambda: np.array([], dtype=np.int64))
    """Nodes on the axis r = 0 (a solid of revolution that reaches it: shafts, wheelsets), which
    carry the regularity conditions of :meth:`constraint`."""
    linear_constraints: Mapping[int, np.ndarray] = field(default_factory=dict)
    """Rows G of linear constraints G u = 0 by harmonic, each shape (n_rows, n_dofs) (a
    journal's mean motion held: :mod:`femodal.wheelset.journals`), applied by :meth:`constraint`."""

    def constraint(self, n: int, within: np.ndarray | None = None) -> sp.csr_matrix:
        """The displacements allowed in harmonic ``n``: u = T q (docs/theory/harmonic-fe.md#axis).

        Besides the boundary condition's fixed degrees of freedom, nodes on the axis must move
        independently of theta. With u_r = U_r cos n theta and u_theta = U_theta sin n theta:
        n = 0 holds U_r = U_theta = 0 (U_z free); n = 1 holds U_z = 0 and ties U_theta = -U_r
        (the axis point translates by U_r along theta = 0); n >= 2 holds all three. Constraints by
        elimination and a transformation, not penalties.

        Parameters
        ----------
        n : int
            Harmonic.
        within : ndarray, optional
            Degrees of freedom to choose from (a subproblem's); default all.

        Returns
        -------
        scipy.sparse.csr_matrix
            Shape (n_dofs, n_kept); each column a kept degree of freedom, with ``-1`` on the tied
            U_theta of an axis node for n = 1.
        """
        ur, ut, uz = (np.asarray(d)[self.axis_nodes] for d in self.component_dofs)
        on_axis = {0: (ur, ut), 1: (ut, uz)}.get(n, (ur, ut, uz))
        held = np.union1d(self.fixed_dofs, np.concatenate([np.asarray(a) for a in on_axis]))
        pool = np.arange(self.basis.N) if within is None else np.asarray(within)
        keep = np.setdiff1d(pool, held)
        rows, cols = [keep], [np.arange(len(keep))]
        values = [np.ones(len(keep))]
        if n == 1:
            column = {int(d): k for k, d in enumerate(keep)}
            tied = [(int(t), column[int(r)]) for r, t in zip(ur, ut) if int(r) in column]
            if tied:
                t_dofs, t_cols = np.array(tied).T
                rows, cols, values = (
                    rows + [t_dofs],
                    cols + [t_cols],
                    values + [-np.ones(len(tied))],
                )
        T = sp.csr_matrix(
            (np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
            shape=(self.basis.N, len(keep)),
        )
        if n in self.linear_constraints:
            G = np.asarray(self.linear_constraints[n])
            T = (T @ null_space_map((T.T @ G.T).T)).tocsr()  # G T N = 0
        return T

    def constrained(self, n: int) -> bool:
        """Whether harmonic ``n`` is solved through :meth:`constraint` (axis nodes or linear
        constraints), rather than on the free degrees of freedom alone."""
        return bool(len(self.axis_nodes)) or n in self.linear_constraints

    @cached_property
    def probe_basis(self) -> Basis:
        """A scalar P2 basis on the straight-sided twin mesh, for point evaluation.

        femodal meshes have straight edges (midside nodes at edge midpoints), so the
        twin's degrees of freedom are the mesh nodes, in the order of ``component_dofs``;
        scikit-fem finds points only in first-order meshes.
        """
        mesh = self.basis.mesh
        twin = Basis(MeshTri1(mesh.p, mesh.t), ElementTriP2())
        if not np.allclose(twin.doflocs, mesh.doflocs, atol=1e-12):
            raise InputError(
                "the mesh has curved (non-straight) quadratic edges; point evaluation needs "
                "straight edges."
            )
        return twin

    def stiffness(self, n: int) -> sp.csr_matrix:
        """3D stiffness of harmonic n (weighted by :func:`harmonic_weight`), N/m."""
        K = harmonic_weight(n) * (self.K0 + n * self.K1 + (n * n) * self.K2)
        return (K + self.springs[n]).tocsr() if n in self.springs else K.tocsr()

    def mass(self, n: int) -> sp.csr_matrix:
        """3D mass of harmonic n (weighted by :func:`harmonic_weight`), kg."""
        return (harmonic_weight(n) * self.M).tocsr()

    def section_shape(self, vector: np.ndarray) -> np.ndarray:
        """A vector over all degrees of freedom as the section amplitudes (U_r, U_theta, U_z) of
        each node, shape (n_nodes, 3)."""
        return np.stack([vector[np.asarray(d)] for d in self.component_dofs], axis=1)

    @property
    def free_dofs(self) -> np.ndarray:
        """Degrees of freedom not fixed by the boundary condition."""
        return np.setdiff1d(np.arange(self.basis.N), self.fixed_dofs)


def assemble_operators(
    section_mesh: SectionMesh,
    materials: Mapping[str, Material],
    boundary: Boundary = "clamped",
    clamped_part: str = "hub_bore",
    bearings: Mapping[str, "BearingSprings"] | None = None,
) -> HarmonicOperators:
    """Assemble K0, K1, K2 and M region by region.

    Parameters
    ----------
    section_mesh
        The meshed section (metres).
    materials
        Material key -> material (Pa, kg/m^3).
    boundary
        ``"clamped"``: all displacements fixed on ``clamped_part``; ``"free"``: none fixed.
    clamped_part
        Boundary part that is clamped.
    bearings
        Boundary part (a journal) -> the springs of its axle box (:mod:`femodal.fe.bearings`).

    Returns
    -------
    HarmonicOperators
        K0, K1, K2 (N/m per radian) and M (kg per radian) of the whole section and of each region,
        with the fixed DOFs and the bearing springs.
    """
    mesh = section_mesh.mesh
    element = ElementVector(ElementTriP2(), 3)
    full = Basis(mesh, element, intorder=4)
    N = full.N
    K0 = sp.csr_matrix((N, N))
    K1, K2, M = K0.copy(), K0.copy(), K0.copy()
    parts = {}
    for region, elements in section_mesh.regions.items():
        parts[region] = _element_operators(
            mesh, element, materials[section_mesh.region_materials[region]], elements
        )
        K0, K1, K2, M = (a + b for a, b in zip((K0, K1, K2, M), parts[region]))
    dofs = tuple(np.asarray(d) for d in full.split_indices())
    if boundary == "clamped":
        if clamped_part not in section_mesh.boundaries:
            raise InputError(
                f"boundary = 'clamped' needs the boundary part '{clamped_part}'; the mesh has "
                f"{sorted(section_mesh.boundaries)}. Name the hub bore or use boundary = 'free'."
            )
        fixed = np.unique(full.get_dofs(section_mesh.boundaries[clamped_part]).flatten())
    elif boundary == "free":
        fixed = np.array([], dtype=np.int64)
    else:
        raise InputError(f"boundary = '{boundary}' is not known; use 'clamped' or 'free'.")
    ops = HarmonicOperators(
        basis=full,
        K0=K0.tocsr(),
        K1=K1.tocsr(),
        K2=K2.tocsr(),
        M=M.tocsr(),
        component_dofs=dofs,
        fixed_dofs=fixed,
        boundary=boundary,
        regions=parts,
        axis_nodes=np.flatnonzero(np.abs(section_mesh.nodes[:, 0]) <= AXIS_TOLERANCE_M),
    )
    if not bearings:
        return ops
    from .bearings import bearing_stiffness

    return dataclasses.replace(ops, springs=bearing_stiffness(ops, section_mesh, bearings))


def group_operators(
    section_mesh: SectionMesh, materials: Mapping[str, Material], groups: Mapping[str, np.ndarray]
) -> dict[str, tuple[sp.csr_matrix, ...]]:
    """(K0, K1, K2, M) of each group of elements, each element with its region's material.

    Parameters
    ----------
    section_mesh : SectionMesh
        The meshed section, m.
    materials : mapping of str to Material
        Material key -> material (Pa, kg/m^3).
    groups : mapping of str to numpy.ndarray
        Group name -> element indices (e.g. the hub, web and rim of
        :func:`~femodal.fe.measures.wheel_parts`).

    Returns
    -------
    dict of str to tuple of scipy.sparse.csr_matrix
        Each group's (K0, K1, K2, M) per radian (N/m and kg), in the DOF numbering of
        :func:`assemble_operators`.
    """
    mesh = section_mesh.mesh
    element = ElementVector(ElementTriP2(), 3)
    out = {}
    for name, elements in groups.items():
        total = None
        for region, in_region in section_mesh.regions.items():
            chosen = np.intersect1d(in_region, elements)
            if not len(chosen):
                continue
            mats = _element_operators(
                mesh, element, materials[section_mesh.region_materials[region]], chosen
            )
            total = mats if total is None else tuple(a + b for a, b in zip(total, mats))
        if total is not None:
            out[name] = total
    return out


def _element_operators(
    mesh, element, material: Material, elements: np.ndarray
) -> tuple[sp.csr_matrix, ...]:
    """(K0, K1, K2, M) of the ``elements`` of one material, on the whole mesh's DOF numbering."""
    lam, mu = lame_parameters(material)
    basis = Basis(mesh, element, intorder=4, elements=elements)
    local = harmonic_element_matrices(basis, lam, mu, material.rho)
    nb, nel = basis.Nbfun, basis.nelems
    rows = np.broadcast_to(basis.element_dofs[:, None, :], (nb, nb, nel)).ravel()
    cols = np.broadcast_to(basis.element_dofs[None, :, :], (nb, nb, nel)).ravel()
    shape = (basis.N, basis.N)
    return tuple(sp.coo_matrix((a.ravel(), (rows, cols)), shape=shape).tocsr() for a in local)
