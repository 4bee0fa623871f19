"""Waveguide finite-element operators (SAFE / 2.5D FE) of a prismatic section.

Waves exp(i(w t - kappa x)) along the rail axis x; section unknowns (U~_x, U_y, U_z) with
U~_x = i U_x, so that K(kappa) = K0 + kappa K1 + kappa^2 K2 is complex symmetric (complex only
through the loss factors) and left and right eigenvectors coincide.

K0, K2 and M do not couple the axial unknowns (a) with the in-plane ones (p); K1 couples only
them. With w = (kappa U~_a, U_p) the quadratic problem is therefore linear in lambda = kappa^2
and of the model's own size (not twice it):

    (A + lambda B) w = 0,   A = K0 - w^2 M + K1_pa,   B = K2 + K1_ap,

one eigenvalue per pair of waves +-kappa. The waves of smallest |kappa| come from a shift-invert
Arnoldi iteration on A^-1 B (one sparse LU of A per frequency); every wave of a Ritz-reduced
model comes from one small dense eigen solution. The positive-going wave has Im kappa < 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Mapping

import numpy as np
import scipy.sparse as sp
from skfem import Basis, ElementTriP2, ElementVector

from ..errors import InputError
from ..fe.forms import plane_mass_form, waveguide_stiffness_forms
from ..fe.mesh import SectionMesh
from ..materials import Material, lame_parameters

__all__ = ["WaveguideOperators", "assemble_waveguide"]


@dataclass(frozen=True, kw_only=True)
class WaveguideOperators:
    """K0, K1, K2 (N/m per m of rail, complex with losses) and M (kg/m) of a section.

    Attributes
    ----------
    basis
        scikit-fem basis of the (U~_x, U_y, U_z) field on the (y, z) section mesh.
    K0, K1, K2, M
        Sparse matrices restricted to the free degrees of freedom.
    free
        Free degree-of-freedom indices into the full basis.
    component_dofs
        Full-basis indices of U~_x, U_y, U_z, each in mesh node order.
    regions
        Region name -> element indices (for labelling).
    """

    basis: Basis
    K0: sp.csr_matrix
    K1: sp.csr_matrix
    K2: sp.csr_matrix
    M: sp.csr_matrix
    free: np.ndarray
    component_dofs: tuple[np.ndarray, np.ndarray, np.ndarray]

    @property
    def n_dofs(self) -> int:
        """Number of free degrees of freedom."""
        return len(self.free)

    @cached_property
    def axial_mask(self) -> np.ndarray:
        """True for the free DOFs that are axial (U~_x) components, shape (n_dofs,)."""
        return np.isin(self.free, self.component_dofs[0])

    @cached_property
    def K1_split(self) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """K1's (in-plane rows, axial columns) and (axial rows, in-plane columns) parts."""
        a = sp.diags(self.axial_mask.astype(float))
        p = sp.diags((~self.axial_mask).astype(float))
        return (p @ self.K1 @ a).tocsr(), (a @ self.K1 @ p).tocsr()

    def pencil(self, omega: float) -> tuple[sp.csc_matrix, sp.csc_matrix]:
        """A and B of the lambda = kappa^2 problem (A + lambda B) w = 0 at ``omega`` (rad/s)."""
        lower, upper = self.K1_split
        return (self.K0 - omega**2 * self.M + lower).tocsc(), (self.K2 + upper).tocsc()

    def to_full(self, shapes: np.ndarray) -> np.ndarray:
        """Free-DOF vectors (n_dofs, k) -> full-basis vectors (N, k), fixed DOFs zero."""
        full = np.zeros((self.basis.N,) + shapes.shape[1:], dtype=shapes.dtype)
        full[self.free] = shapes
        return full

    def dof(self, node: int, component: int) -> int:
        """Position in the free-DOF vector of ``component`` (0 x, 1 y, 2 z) at mesh ``node``."""
        full = self.component_dofs[component][node]
        pos = np.searchsorted(self.free, full)
        if pos >= len(self.free) or self.free[pos] != full:
            raise InputError(f"node {node} component {component} is a fixed degree of freedom.")
        return int(pos)


def assemble_waveguide(
    section_mesh: SectionMesh,
    materials: Mapping[str, Material],
    loss_factors: Mapping[str, float],
    fixed_part: str | None = "pad_base",
) -> WaveguideOperators:
    """Assemble the waveguide operators region by region.

    Parameters
    ----------
    section_mesh
        Meshed (y, z) section, metres.
    materials
        Material key -> material (Pa, kg/m^3).
    loss_factors
        Material key -> hysteretic loss factor eta (modulus E (1 + i eta)).
    fixed_part
        Boundary part whose displacements are fixed (the pad base); None for a free rail.

    Returns
    -------
    WaveguideOperators
        K0, K1, K2 (N/m per m, complex with the losses) and M (kg per m) on the free DOFs.
    """
    mesh = section_mesh.mesh
    element = ElementVector(ElementTriP2(), 3)
    full = Basis(mesh, element, intorder=4)
    N = full.N
    mats = [sp.csr_matrix((N, N), dtype=complex) for _ in range(3)]
    M = sp.csr_matrix((N, N))
    for region, elements in section_mesh.regions.items():
        key = section_mesh.region_materials[region]
        material = materials[key]
        basis = Basis(mesh, element, intorder=4, elements=elements)
        lam, mu = lame_parameters(material)
        scale = 1.0 + 1j * loss_factors.get(key, 0.0)
        for i, form in enumerate(waveguide_stiffness_forms(lam, mu)):
            mats[i] = mats[i] + scale * form.assemble(basis)
        if material.rho > 0:
            M = M + plane_mass_form(material.rho).assemble(basis)
    if fixed_part is not None and fixed_part in section_mesh.boundaries:
        fixed = np.unique(full.get_dofs(section_mesh.boundaries[fixed_part]).flatten())
    elif fixed_part is not None and fixed_part != "pad_base":
        raise InputError(
            f"fixed part '{fixed_part}' is not a boundary of the mesh "
            f"({sorted(section_mesh.boundaries)})."
        )
    else:
        fixed = np.array([], dtype=np.int64)
    free = np.setdiff1d(np.arange(N), fixed)
    sub = lambda A: A[free][:, free].tocsr()
    return WaveguideOperators(
        basis=full,
        K0=sub(mats[0]),
        K1=sub(mats[1]),
        K2=sub(mats[2]),
        M=sub(M),
        free=free,
        component_dofs=tuple(np.asarray(d) for d in full.split_indices()),
    )
