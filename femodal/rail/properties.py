"""Section properties of a meshed rail: area, centroid, second moments, shear centre, warping and
torsion constants (Saint-Venant warping function; m, m^2, m^4, m^6).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from skfem import Basis, BilinearForm, ElementTriP2, LinearForm, MeshTri1, condense, solve

from ..fe.mesh import SectionMesh
from ..materials import Material

__all__ = ["SectionProperties", "section_properties", "warping_properties"]


@dataclass(frozen=True, kw_only=True)
class SectionProperties:
    """Beam properties of a meshed rail section (SI units).

    Attributes
    ----------
    area_m2
        Cross-section area.
    centroid_m
        (y, z) of the centroid.
    I_yy_m4
        Second moment about the horizontal centroidal axis (vertical bending).
    I_zz_m4
        Second moment about the vertical centroidal axis (lateral bending).
    polar_m4
        I_yy + I_zz.
    torsion_constant_m4
        Saint-Venant torsion constant J (Prandtl stress function).
    mass_per_length_kg_m
        rho * area.
    shear_centre_m
        (y, z) of the shear centre (from the Saint-Venant warping function).
    warping_constant_m6
        Warping constant Gamma = integral of the warping function about the shear centre, squared.
    """

    area_m2: float
    centroid_m: tuple[float, float]
    I_yy_m4: float
    I_zz_m4: float
    polar_m4: float
    torsion_constant_m4: float
    mass_per_length_kg_m: float
    shear_centre_m: tuple[float, float] = (0.0, 0.0)
    warping_constant_m6: float = 0.0


def section_properties(
    section_mesh: SectionMesh, material: Material, region: str = "rail"
) -> SectionProperties:
    """Area, centroid, second moments and torsion constant of one region of a meshed section.

    Parameters
    ----------
    section_mesh : SectionMesh
        The meshed section, m.
    material : Material
        The region's material (Pa, kg/m^3).
    region : str
        The region (the rail).

    Returns
    -------
    SectionProperties
        Area (m^2), centroid (m), second moments and torsion constant (m^4).
    """
    mesh = section_mesh.mesh
    elements = section_mesh.regions[region]
    basis = Basis(mesh, ElementTriP2(), elements=elements, intorder=4)

    def integral(f) -> float:
        return float(LinearForm(lambda v, w: f(w.x[0], w.x[1]) * v).assemble(basis).sum())

    area = integral(lambda y, z: 1.0 + 0 * y)
    yc, zc = integral(lambda y, z: y) / area, integral(lambda y, z: z) / area
    I_yy = integral(lambda y, z: (z - zc) ** 2)
    I_zz = integral(lambda y, z: (y - yc) ** 2)
    J = _torsion_constant(section_mesh, elements)
    shear_centre, gamma, _ = warping_properties(section_mesh, region)
    return SectionProperties(
        area_m2=area,
        centroid_m=(yc, zc),
        I_yy_m4=I_yy,
        I_zz_m4=I_zz,
        polar_m4=I_yy + I_zz,
        torsion_constant_m4=J,
        mass_per_length_kg_m=material.rho * area,
        shear_centre_m=shear_centre,
        warping_constant_m6=gamma,
    )


def warping_properties(
    section_mesh: SectionMesh, region: str = "rail"
) -> tuple[tuple[float, float], float, float]:
    """Shear centre (y, z) in metres, warping constant Gamma (m^6) and the torsion constant J (m^4)
    of one region, from the Saint-Venant warping function.

    About the centroid C, laplace(w) = 0 with dw/dn = z n_y - y n_z (weakly: the right-hand side
    is the integral of z dv/dy - y dv/dz). About a pole P, w_P = w - z_P y + y_P z; the shear
    centre is the pole whose w_P is orthogonal to y and z (a 2 x 2 system; no symmetry assumed).
    Gamma = int (w_S - mean)^2; J = I_p - int (z dw/dy - y dw/dz), an independent check of the
    Prandtl value of :func:`section_properties`.

    Parameters
    ----------
    section_mesh : SectionMesh
        The meshed section, m.
    region : str
        The region (the rail).

    Returns
    -------
    tuple
        Shear centre (y, z) in m, Gamma in m^6 and J in m^4.
    """
    mesh = section_mesh.mesh
    elements = section_mesh.regions[region]
    sub = MeshTri1(mesh.p, np.ascontiguousarray(mesh.t[:, elements])).remove_unused_nodes()
    basis = Basis(sub, ElementTriP2(), intorder=4)
    M = BilinearForm(lambda u, v, w: u * v).assemble(basis)
    ones = np.ones(basis.N)
    area = ones @ M @ ones
    yc = basis.project(lambda x: x[0]) @ M @ ones / area
    zc = basis.project(lambda x: x[1]) @ M @ ones / area
    A = BilinearForm(lambda u, v, w: u.grad[0] * v.grad[0] + u.grad[1] * v.grad[1]).assemble(basis)
    b = LinearForm(lambda v, w: (w.x[1] - zc) * v.grad[0] - (w.x[0] - yc) * v.grad[1]).assemble(
        basis
    )
    pinned = np.array([0])  # the Neumann problem fixes w up to a constant
    w_c = solve(*condense(A, b, D=pinned))
    Y = basis.project(lambda x: x[0] - yc)
    Z = basis.project(lambda x: x[1] - zc)
    J = float(Y @ M @ Y + Z @ M @ Z - w_c @ b)
    w_c = w_c - (ones @ M @ w_c) / area
    I_yy_num, I_zz_num, I_yz = Z @ M @ Z, Y @ M @ Y, Y @ M @ Z
    # orthogonality of w_S = w_c - z_S Y + y_S Z to Y and Z
    lhs = np.array([[I_yz, -I_zz_num], [I_yy_num, -I_yz]])
    rhs = -np.array([Y @ M @ w_c, Z @ M @ w_c])
    y_s, z_s = np.linalg.solve(lhs, rhs)
    w_s = w_c - z_s * Y + y_s * Z
    w_s = w_s - (ones @ M @ w_s) / area
    return (float(yc + y_s), float(zc + z_s)), float(w_s @ M @ w_s), J


def _torsion_constant(section_mesh: SectionMesh, elements: np.ndarray) -> float:
    """J = 2 * integral of phi, with laplace(phi) = -2 inside and phi = 0 on the region's
    boundary."""
    mesh = section_mesh.mesh
    sub = MeshTri1(mesh.p, np.ascontiguousarray(mesh.t[:, elements])).remove_unused_nodes()
    basis = Basis(sub, ElementTriP2(), intorder=4)
    A = BilinearForm(lambda u, v, w: u.grad[0] * v.grad[0] + u.grad[1] * v.grad[1]).assemble(basis)
    b = LinearForm(lambda v, w: 2.0 * v).assemble(basis)
    phi = solve(*condense(A, b, D=basis.get_dofs()))
    return float(b @ phi)  # b @ phi = 2 * integral of phi
