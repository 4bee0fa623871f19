"""Weak forms of axisymmetric Fourier-harmonic elasticity (docs/theory/harmonic-fe.md#formulation).

The unknowns are the S-family amplitudes (U_r, U_theta, U_z) of harmonic n on the
(r, z) section; ``w.x[0]`` is r. The strain amplitude is B u = B0 u + n B1 u, so the
stiffness per radian is K(n) = K0 + n K1 + n^2 K2 with the three forms below (the
theta integral, weight w_n, is applied in :mod:`femodal.fe.assemble`).
Strain order: (e_rr, e_tt, e_zz, g_rz, g_rt, g_tz), engineering shears.
"""

from __future__ import annotations

import numpy as np
from skfem import BilinearForm

__all__ = [
    "harmonic_element_matrices",
    "strain_b0",
    "strain_b1",
    "harmonic_stiffness_forms",
    "mass_form",
    "waveguide_strain_b0",
    "waveguide_strain_b1",
    "waveguide_stiffness_forms",
    "plane_mass_form",
]


def strain_b0(u, r):
    """The n-independent part B0 u of the strain amplitude.

    Parameters
    ----------
    u : skfem DiscreteField
        The vector field (u_r, u_theta, u_z) at the quadrature points, m.
    r : numpy.ndarray
        The radius at the quadrature points, m.

    Returns
    -------
    list
        The six strain components (e_rr, e_tt, e_zz, g_rt, g_tz, g_rz), dimensionless.
    """
    (ur_r, ur_z), (ut_r, ut_z), (uz_r, uz_z) = u.grad
    ur, ut, uz = u
    return (ur_r, ur / r, uz_z, ur_z + uz_r, ut_r - ut / r, ut_z)


def strain_b1(u, r):
    """The part B1 u of the strain amplitude that multiplies n (zeros as 0.0).

    Parameters
    ----------
    u : skfem DiscreteField
        The vector field (u_r, u_theta, u_z) at the quadrature points, m.
    r : numpy.ndarray
        The radius at the quadrature points, m.

    Returns
    -------
    list
        The six strain components per unit n, dimensionless.
    """
    ur, ut, uz = u
    return (0.0, ut / r, 0.0, 0.0, -ur / r, -uz / r)


def _energy(a, b, lam, mu):
    """Strain energy product a^T D b of the isotropic D (docs/theory/harmonic-fe.md#formulation)."""
    normal = 2 * mu * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
    shear = mu * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5])
    return lam * (a[0] + a[1] + a[2]) * (b[0] + b[1] + b[2]) + normal + shear


def harmonic_stiffness_forms(
    lam: float, mu: float
) -> tuple[BilinearForm, BilinearForm, BilinearForm]:
    """Forms of K0, K1 and K2 (per radian) for Lamé parameters ``lam``, ``mu`` in Pa.

    Parameters
    ----------
    lam, mu : float
        Lamé parameters, Pa.

    Returns
    -------
    tuple of 3 skfem BilinearForm
        K0, K1 and K2, with K(n) = K0 + n K1 + n^2 K2 (N/m per radian).
    """

    @BilinearForm
    def k0(u, v, w):
        r = w.x[0]
        return _energy(strain_b0(u, r), strain_b0(v, r), lam, mu) * r

    @BilinearForm
    def k1(u, v, w):
        r = w.x[0]
        cross = _energy(strain_b0(u, r), strain_b1(v, r), lam, mu) + _energy(
            strain_b1(u, r), strain_b0(v, r), lam, mu
        )
        return cross * r

    @BilinearForm
    def k2(u, v, w):
        r = w.x[0]
        return _energy(strain_b1(u, r), strain_b1(v, r), lam, mu) * r

    return k0, k1, k2


def mass_form(rho: float) -> BilinearForm:
    """Form of the mass matrix (per radian) for density ``rho`` in kg/m^3.

    Parameters
    ----------
    rho : float
        Density, kg/m^3.

    Returns
    -------
    skfem BilinearForm
        rho u . v r, kg per radian.
    """

    @BilinearForm
    def mass(u, v, w):
        return rho * (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) * w.x[0]

    return mass


def waveguide_strain_b0(u):
    """The kappa-independent part of the waveguide strain (e_xx, e_yy, e_zz, g_yz, g_xy, g_xz).

    Unknowns (U~_x, U_y, U_z) with U~_x = i U_x (docs/theory/rail-waveguide.md#formulation, real
    symmetric form), on the (y, z) section; waves exp(i(w t - kappa x)).

    Parameters
    ----------
    u : skfem DiscreteField
        The vector field at the quadrature points, m.

    Returns
    -------
    list
        The six strain components, dimensionless.
    """
    (ux_y, ux_z), (uy_y, uy_z), (uz_y, uz_z) = u.grad
    return (0.0, uy_y, uz_z, uy_z + uz_y, ux_y, ux_z)


def waveguide_strain_b1(u):
    """The part of the waveguide strain that multiplies kappa.

    Parameters
    ----------
    u : skfem DiscreteField
        The vector field at the quadrature points, m.

    Returns
    -------
    list
        The six strain components per unit kappa, m.
    """
    ux, uy, uz = u
    return (-ux, 0.0, 0.0, 0.0, uy, uz)


def waveguide_stiffness_forms(
    lam: float, mu: float
) -> tuple[BilinearForm, BilinearForm, BilinearForm]:
    """Forms of K0, K1 and K2 per unit length of a prismatic waveguide.

    A loss factor eta scales the assembled matrices by (1 + i eta) (:mod:`femodal.rail`).

    Parameters
    ----------
    lam, mu : float
        Lamé parameters, Pa.

    Returns
    -------
    tuple of 3 skfem BilinearForm
        K0, K1 and K2 with K(kappa) = K0 + kappa K1 + kappa^2 K2 (N/m per m of rail).
    """

    @BilinearForm
    def k0(u, v, w):
        return _energy(waveguide_strain_b0(u), waveguide_strain_b0(v), lam, mu)

    @BilinearForm
    def k1(u, v, w):
        return _energy(waveguide_strain_b0(u), waveguide_strain_b1(v), lam, mu) + _energy(
            waveguide_strain_b1(u), waveguide_strain_b0(v), lam, mu
        )

    @BilinearForm
    def k2(u, v, w):
        return _energy(waveguide_strain_b1(u), waveguide_strain_b1(v), lam, mu)

    return k0, k1, k2


def plane_mass_form(rho: float) -> BilinearForm:
    """Mass per unit length of a prismatic section.

    Parameters
    ----------
    rho : float
        Density, kg/m^3.

    Returns
    -------
    skfem BilinearForm
        rho u . v, kg per m of rail.
    """

    @BilinearForm
    def mass(u, v, w):
        return rho * (u[0] * v[0] + u[1] * v[1] + u[2] * v[2])

    return mass


ELEMENT_CHUNK = 2048
"""Elements per array product in :func:`harmonic_element_matrices` (bounds its memory)."""


def _chunks(n: int):
    return [slice(k, min(k + ELEMENT_CHUNK, n)) for k in range(0, n, ELEMENT_CHUNK)]


def _isotropic_d(lam: float, mu: float) -> np.ndarray:
    """The 6 x 6 elasticity matrix D of the strain order above (engineering shears), Pa."""
    D = np.zeros((6, 6))
    D[:3, :3] = lam
    D[[0, 1, 2], [0, 1, 2]] += 2 * mu
    D[[3, 4, 5], [3, 4, 5]] = mu
    return D


def harmonic_element_matrices(basis, lam: float, mu: float, rho: float) -> tuple[np.ndarray, ...]:
    """The element matrices of K0, K1, K2 and M, all elements at once: the forms above
    (:func:`harmonic_stiffness_forms`, :func:`mass_form`) evaluated as array products instead
    of one Python call per pair of basis functions.

    Parameters
    ----------
    basis : skfem.Basis
        A basis of the 3-component field on (some of) the section's elements.
    lam, mu : float
        Lamé parameters, Pa.
    rho : float
        Density, kg/m^3.

    Returns
    -------
    tuple of ndarray
        (K0, K1, K2, M) local matrices, each shape (n_bfun, n_bfun, n_elements): entry
        [i, j, e] couples test function i with trial function j on element e (the row and
        column of :attr:`skfem.Basis.element_dofs`), per radian.
    """
    value = np.array([np.asarray(phi[0]) for phi in basis.basis])  # (nb, 3, nel, nqp)
    grad = np.array([phi[0].grad for phi in basis.basis])  # (nb, 3, 2, nel, nqp)
    r = np.asarray(basis.global_coordinates())[0]
    ur, ut, uz = value[:, 0], value[:, 1], value[:, 2]
    zero = np.zeros_like(ur)
    b0 = np.stack(
        [
            grad[:, 0, 0],
            ur / r,
            grad[:, 2, 1],
            grad[:, 0, 1] + grad[:, 2, 0],
            grad[:, 1, 0] - ut / r,
            grad[:, 1, 1],
        ],
        axis=1,
    )
    b1 = np.stack([zero, ut / r, zero, zero, -ur / r, -uz / r], axis=1)
    D = _isotropic_d(lam, mu)
    w = basis.dx * r

    def energy(a, b):
        out = np.empty((a.shape[0], b.shape[0], a.shape[2]))
        for chunk in _chunks(a.shape[2]):  # bounded intermediates on large meshes
            out[:, :, chunk] = np.einsum(
                "ipeq,pk,jkeq,eq->ije", a[:, :, chunk], D, b[:, :, chunk], w[chunk], optimize=True
            )
        return out

    cross = energy(b1, b0)
    return (
        energy(b0, b0),
        cross + cross.transpose(1, 0, 2),
        energy(b1, b1),
        rho * np.einsum("iceq,jceq,eq->ije", value, value, w, optimize=True),
    )
