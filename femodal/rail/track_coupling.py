"""Rail responses that couple what the beam models keep apart (SI units): coupled lateral bending
and torsion of a mono-symmetric rail, and the rail mobility under one wheel with other wheels on
the rail."""

from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.polynomial import Polynomial as P

__all__ = ["lateral_torsional_wavenumbers", "multiple_wheel_mobility"]


def multiple_wheel_mobility(
    Y_point, Y_transfer: Sequence, Y_between, Y_wheel_plus_contact: Sequence
) -> np.ndarray:
    """Rail mobility at wheel 0 with other wheels on the rail (Wu & Thompson 2001, exact form).

    Y^r_w = Y_F - y^T (D + Y_oo)^-1 y with y_n the transfer mobilities from wheel 0 to wheel n,
    Y_oo (n x n) the rail mobilities between the other wheels (diagonal: point mobility), D the
    wheel plus contact mobilities. Arrays over frequency, shapes (n_f,), (n, n_f), (n, n, n_f), (n,
    n_f).

    Parameters
    ----------
    Y_point : numpy.ndarray
        Rail point mobility at wheel 0 (n_f,), m/(s N).
    Y_transfer : sequence of numpy.ndarray
        Transfer mobilities from wheel 0 to each other wheel (n, n_f), m/(s N).
    Y_between : numpy.ndarray
        Rail mobilities between the other wheels (n, n, n_f), m/(s N).
    Y_wheel_plus_contact : sequence of numpy.ndarray
        Each other wheel's mobility plus its contact's (n, n_f), m/(s N).

    Returns
    -------
    numpy.ndarray
        (n_f,) mobility, m/(s N).
    """
    y = np.asarray(Y_transfer, dtype=complex)
    Yoo = np.asarray(Y_between, dtype=complex)
    D = np.asarray(Y_wheel_plus_contact, dtype=complex)
    out = np.array(Y_point, dtype=complex)
    for i in range(out.shape[0]):
        A = Yoo[:, :, i] + np.diag(D[:, i])
        out[i] -= y[:, i] @ np.linalg.solve(A, y[:, i])
    return out


def lateral_torsional_wavenumbers(
    *,
    E: float,
    nu: float,
    rho: float,
    area_m2: float,
    I_lateral_m4: float,
    torsion_constant_m4: float,
    warping_constant_m6: float,
    polar_centroid_m4: float,
    shear_centre_offset_m: float,
    f_hz,
    shear_coefficient: float = 0.6,
) -> np.ndarray:
    """Free propagating wavenumbers (rad/m) of coupled lateral bending and torsion, shape (n_f, 2).

    A Timoshenko beam in lateral bending (deflection v of the shear centre, section rotation psi)
    and Vlasov torsion (twist theta about the shear centre, warping constant Gamma) of a section
    whose shear centre lies ``shear_centre_offset_m`` from the centroid (vertical, signed): the
    centroid moves by v + e theta, which couples the two through the inertia,

        K = [[kGA k^2, -kGA k, 0], [-kGA k, EI k^2 + kGA, 0], [0, 0, E Gamma k^4 + GJ k^2]],
        M = [[rho A, 0, rho A e], [0, rho I, 0], [rho A e, 0, rho (I_C + A e^2)]],

    det(K - w^2 M) = 0 (psi in quadrature with v). Rails are mono-symmetric: a bare lateral beam
    misses this coupling. Returns the two real positive roots per frequency, ascending
    (torsion-like first at low frequency); NaN where fewer propagate.

    Parameters
    ----------
    E, nu, rho : float
        Pa, dimensionless, kg/m^3.
    area_m2 : float
        Area, m^2.
    I_lateral_m4 : float
        Second moment for lateral bending, m^4.
    torsion_constant_m4 : float
        J, m^4.
    warping_constant_m6 : float
        Gamma, m^6.
    polar_centroid_m4 : float
        Polar moment about the centroid, m^4.
    shear_centre_offset_m : float
        Vertical offset of the shear centre from the centroid, m.
    f_hz : array_like
        Frequencies, Hz.
    shear_coefficient : float
        Timoshenko's shear coefficient, dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_f, 2) wavenumbers, rad/m.
    """
    G = E / (2 * (1 + nu))
    kGA, EI, GJ, EG = (
        shear_coefficient * G * area_m2,
        E * I_lateral_m4,
        G * torsion_constant_m4,
        E * warping_constant_m6,
    )
    e = shear_centre_offset_m
    Is = polar_centroid_m4 + area_m2 * e**2
    k = P([0.0, 1.0])
    out = []
    for f in np.atleast_1d(np.asarray(f_hz, dtype=float)):
        w2 = (2 * np.pi * f) ** 2
        a11, a12, a13 = kGA * k**2 - w2 * rho * area_m2, -kGA * k, P([-w2 * rho * area_m2 * e])
        a22 = EI * k**2 + kGA - w2 * rho * I_lateral_m4
        a33 = EG * k**4 + GJ * k**2 - w2 * rho * Is
        det = a11 * (a22 * a33) - a12 * (a12 * a33) + a13 * (-a22 * a13)
        roots = det.roots()
        real = np.sort(roots[(np.abs(roots.imag) < 1e-8 * np.abs(roots)) & (roots.real > 0)].real)
        out.append(np.pad(real[:2], (0, max(0, 2 - len(real))), constant_values=np.nan))
    return np.array(out)
