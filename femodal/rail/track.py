"""Analytical track models (docs/theory/track.md#beam-models), SI units.

A Timoshenko beam on a continuous one- or two-layer support for vertical and lateral
bending (force and moment receptance, transfer receptance, decay rate), a rod for
longitudinal motion, a torsion rod, the pinned-pinned frequency of discrete supports and
the multiple-wheels-on-the-rail correction. Waves exp(i(w t - k x)); roots with Im k < 0.
Support values are per unit length of rail (per-support values divided by the spacing).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from numpy.polynomial import Polynomial as P

from ..errors import InputError
from .waves import decay_rate_db_per_m

__all__ = [
    "Beam",
    "Support",
    "foundation_stiffness",
    "timoshenko_wavenumbers",
    "timoshenko_receptance",
    "timoshenko_transfer_receptance",
    "rod_receptance",
    "pinned_pinned_hz",
    "timoshenko_decay_rate_db_per_m",
    "multiple_wheel_mobility",
    "DING_VERTICAL_BEAM",
    "DING_VERTICAL_SUPPORT",
    "point_mobility",
    "DING_LATERAL_BEAM",
    "DING_LATERAL_SUPPORT",
    "track_point_mobilities",
    "lateral_torsional_wavenumbers",
]


@dataclass(frozen=True, kw_only=True)
class Beam:
    """Rail as a beam.

    E and G are multiplied by (1 + i eta) for the losses.

    Attributes
    ----------
    E : float
        Young's modulus, Pa.
    nu : float
        Poisson's ratio, dimensionless.
    rho : float
        Density, kg/m^3.
    area_m2 : float
        Cross-section area, m^2.
    I_m4 : float
        Second moment of the bending plane, m^4.
    shear_coefficient : float
        Timoshenko's shear coefficient, dimensionless.
    loss_factor : float
        Loss factor eta, dimensionless.
    torsion_constant_m4 : float
        Torsion constant J, m^4.
    polar_m4 : float
        Polar moment I_p, m^4.
    """

    E: float = 2.1e11
    nu: float = 0.3
    rho: float = 7860.0
    area_m2: float = 7.6e-3
    I_m4: float = 3.05e-5
    shear_coefficient: float = 0.4
    loss_factor: float = 0.02
    torsion_constant_m4: float = 2.2e-6
    polar_m4: float = 3.55e-5


@dataclass(frozen=True, kw_only=True)
class Support:
    """Continuous support per unit length: a pad and, for two layers, sleepers on ballast.

    Attributes
    ----------
    pad_n_per_m2 : float
        Pad stiffness per length, N/m^2.
    pad_loss_factor : float
        Its loss factor, dimensionless.
    sleeper_mass_kg_per_m : float
        Sleeper mass per length, kg/m; 0 is one layer.
    ballast_n_per_m2 : float
        Ballast stiffness per length, N/m^2.
    ballast_loss_factor : float
        Its loss factor, dimensionless.
    """

    pad_n_per_m2: float
    pad_loss_factor: float = 0.25
    sleeper_mass_kg_per_m: float = 0.0
    ballast_n_per_m2: float = 0.0
    ballast_loss_factor: float = 1.0


DING_VERTICAL_BEAM = Beam()
"""UIC60 vertical data of Ding (2018) Table 4-1 (docs/theory/track.md#equivalent-track)."""
DING_VERTICAL_SUPPORT = Support(
    pad_n_per_m2=100e6 / 0.6,
    pad_loss_factor=0.25,
    sleeper_mass_kg_per_m=162.0 / 0.6,
    ballast_n_per_m2=80e6 / 0.6,
    ballast_loss_factor=1.0,
)
"""Pad 100 MN/m, half sleeper 162 kg, ballast 80 MN/m per support at 0.6 m spacing."""

DING_LATERAL_BEAM = Beam(I_m4=5.123e-6, shear_coefficient=0.7)
"""UIC60 lateral bending (I_zz of EN 13674-1). The vertical shear coefficient 0.4 is not valid
laterally (docs/theory/track.md#beam-models): 0.7 is the head-plus-foot share of the area, which
carries
the lateral shear."""
DING_LATERAL_SUPPORT = Support(
    pad_n_per_m2=13e6 / 0.6,
    pad_loss_factor=0.25,
    sleeper_mass_kg_per_m=162.0 / 0.6,
    ballast_n_per_m2=60e6 / 0.6,
    ballast_loss_factor=1.0,
)
"""Pad lateral (also longitudinal) 13 MN/m, ballast 60 MN/m per support at 0.6 m
(docs/theory/track.md#equivalent-track)."""


def foundation_stiffness(support: Support, omega) -> np.ndarray:
    """Complex foundation stiffness per length k_f(w), N/m^2 (Grassie et al. for two layers).

    Parameters
    ----------
    support : Support
        The support (N/m^2, kg/m).
    omega : array_like
        Angular frequency, rad/s.

    Returns
    -------
    numpy.ndarray
        k_f, N/m^2 (complex).
    """
    omega = np.asarray(omega, dtype=float)
    sp = support.pad_n_per_m2 * (1 + 1j * support.pad_loss_factor)
    if support.sleeper_mass_kg_per_m == 0.0:
        return sp * np.ones_like(omega, dtype=complex)
    sb = support.ballast_n_per_m2 * (1 + 1j * support.ballast_loss_factor)
    lower = sb - support.sleeper_mass_kg_per_m * omega**2
    return sp * lower / (sp + lower)


def _pick(k: np.ndarray) -> np.ndarray:
    """The root of each +-pair with Im k < 0 (Re k > 0 where Im k is zero)."""
    k = np.where(np.abs(k.imag) < 1e-14 * np.abs(k), np.abs(k.real) + 0j, k)
    return np.where(k.imag > 0, -k, np.where((k.imag == 0) & (k.real < 0), -k, k))


def _parts(beam: Beam):
    E = beam.E * (1 + 1j * beam.loss_factor)
    G = E / (2 * (1 + beam.nu))
    return (
        E,
        G * beam.shear_coefficient * beam.area_m2,
        beam.rho * beam.area_m2,
        beam.rho * beam.I_m4,
    )


def timoshenko_wavenumbers(
    beam: Beam, support: Support | None, f_hz
) -> tuple[np.ndarray, np.ndarray]:
    """The two positive-going wavenumbers k1 (propagating branch first), k2 in rad/m; shape
    (n_f,).

    Parameters
    ----------
    beam : Beam
        The rail (SI).
    support : Support or None
        The support; None for a free beam.
    f_hz : array_like
        Frequencies, Hz.

    Returns
    -------
    tuple of numpy.ndarray
        k1 and k2, rad/m (complex).
    """
    omega = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
    E, kGA, rA, rI = _parts(beam)
    EI = E * beam.I_m4
    kf = foundation_stiffness(support, omega) if support is not None else 0.0
    b = -(beam.rho * omega**2 / E + (rA * omega**2 - kf) / kGA)
    c = (rA * omega**2 - kf) * (rI * omega**2 - kGA) / (kGA * EI)
    disc = np.sqrt(b * b - 4 * c + 0j)
    k1 = _pick(np.sqrt((-b + disc) / 2 + 0j))
    k2 = _pick(np.sqrt((-b - disc) / 2 + 0j))
    swap = np.abs(k2.imag) < np.abs(k1.imag)
    return np.where(swap, k2, k1), np.where(swap, k1, k2)


def _waves(beam: Beam, support: Support | None, f_hz):
    """kGA, EI, the two wavenumbers and d_j = rho I w^2 - kGA - EI k_j^2
    (docs/theory/track.md#beam-models)."""
    omega = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
    E, kGA, _, rI = _parts(beam)
    EI = E * beam.I_m4
    k1, k2 = timoshenko_wavenumbers(beam, support, f_hz)
    return kGA, EI, k1, k2, rI * omega**2 - kGA - EI * k1**2, rI * omega**2 - kGA - EI * k2**2


def timoshenko_receptance(
    beam: Beam, support: Support | None, f_hz
) -> tuple[np.ndarray, np.ndarray]:
    """Point force receptance (m/N) and moment receptance (rad/(N m)) at the load, shape (n_f,)
    each.

    Parameters
    ----------
    beam : Beam
        The rail (SI).
    support : Support or None
        The support.
    f_hz : array_like
        Frequencies, Hz.

    Returns
    -------
    tuple of numpy.ndarray
        Force receptance (m/N) and moment receptance (rad/(N m)).
    """
    kGA, EI, k1, k2, d1, d2 = _waves(beam, support, f_hz)
    force = 1j / (2 * kGA * EI * (k1**2 - k2**2)) * (d1 / k1 - d2 / k2)
    b1, b2 = 1j * k1 * kGA / d1, 1j * k2 * kGA / d2
    moment = -1j * (b1 - b2) / (2 * EI * (k1 * b1 - k2 * b2))
    return force, moment


def timoshenko_transfer_receptance(
    beam: Beam, support: Support | None, f_hz, x_m: float
) -> np.ndarray:
    """Deflection at distance x_m (m) per point force at 0, m/N
    (docs/theory/track.md#beam-models).

    Parameters
    ----------
    beam : Beam
        The rail (SI).
    support : Support or None
        The support.
    f_hz : array_like
        Frequencies, Hz.
    x_m : float
        Distance from the force, m.

    Returns
    -------
    numpy.ndarray
        (n_f,) receptance, m/N.
    """
    kGA, EI, k1, k2, d1, d2 = _waves(beam, support, f_hz)
    A1 = -1j * d1 / (2 * kGA * k1 * (d1 - d2))
    A2 = 1j * d2 / (2 * kGA * k2 * (d1 - d2))
    x = abs(x_m)
    return A1 * np.exp(-1j * k1 * x) + A2 * np.exp(-1j * k2 * x)


def rod_receptance(
    stiffness_n: float,
    mass_per_length: float,
    support: Support | None,
    f_hz,
    loss_factor: float = 0.02,
) -> np.ndarray:
    """Point receptance of a rod on a support: EA (N) and rho A (kg/m) for longitudinal motion,
    or GJ (N m^2) and rho I_p (kg m) for torsion (then rad/(N m)); shape (n_f,).

    Parameters
    ----------
    stiffness_n : float
        EA (N) or GJ (N m^2).
    mass_per_length : float
        rho A (kg/m) or rho I_p (kg m).
    support : Support or None
        The support.
    f_hz : array_like
        Frequencies, Hz.
    loss_factor : float
        Loss factor, dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_f,) receptance, m/N (or rad/(N m)).
    """
    omega = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
    kf = foundation_stiffness(support, omega) if support is not None else 0.0
    S = stiffness_n * (1 + 1j * loss_factor)
    k = _pick(np.sqrt((mass_per_length * omega**2 - kf) / S + 0j))
    return -1j / (2 * S * k)


def point_mobility(receptance: np.ndarray, f_hz) -> np.ndarray:
    """Mobility i w alpha of a receptance (same shape).

    Parameters
    ----------
    receptance : numpy.ndarray
        Receptance, m/N (or rad/(N m)).
    f_hz : array_like
        Frequencies, Hz.

    Returns
    -------
    numpy.ndarray
        Mobility, m/(s N) (or rad/(s N m)).
    """
    return 2j * np.pi * np.asarray(f_hz, dtype=float) * receptance


def timoshenko_decay_rate_db_per_m(beam: Beam, support: Support | None, f_hz) -> np.ndarray:
    """Decay rate of the beam's propagating wave, dB/m
    (:func:`femodal.rail.waves.decay_rate_db_per_m` of k1).

    Parameters
    ----------
    beam : Beam
        The rail (SI).
    support : Support or None
        The support.
    f_hz : array_like
        Frequencies, Hz.

    Returns
    -------
    numpy.ndarray
        Decay rate, dB/m.
    """
    k1, _ = timoshenko_wavenumbers(beam, support, f_hz)
    return decay_rate_db_per_m(k1)


def pinned_pinned_hz(beam: Beam, spacing_m: float) -> float:
    """Lower root of the free Timoshenko dispersion at k = pi / spacing (losses left out), Hz.

    Parameters
    ----------
    beam : Beam
        The rail (SI).
    spacing_m : float
        Sleeper spacing, m.

    Returns
    -------
    float
        The pinned-pinned frequency, Hz.
    """
    if not spacing_m > 0:
        raise InputError(f"spacing_m = {spacing_m!r} must be a positive length in metres.")
    G = beam.E / (2 * (1 + beam.nu))
    kGA, rA, rI, EI = (
        beam.shear_coefficient * G * beam.area_m2,
        beam.rho * beam.area_m2,
        beam.rho * beam.I_m4,
        beam.E * beam.I_m4,
    )
    k = np.pi / spacing_m
    roots = np.roots([rA * rI, -((rI * kGA + rA * EI) * k**2 + rA * kGA), kGA * EI * k**4])
    return float(np.sqrt(np.min(roots.real)) / (2 * np.pi))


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


def track_point_mobilities(
    f_hz,
    vertical: tuple[Beam, Support] = (DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT),
    lateral: tuple[Beam, Support] = (DING_LATERAL_BEAM, DING_LATERAL_SUPPORT),
) -> dict[str, np.ndarray]:
    """The four point mobilities the squeal models need, keyed by direction ``"1", "2", "3", "6"``:
    longitudinal (rod on the lateral/longitudinal support), lateral (Timoshenko force mobility),
    vertical (Timoshenko), spin (moment mobility of lateral bending: rotation about the vertical
    axis, rad/(s N m)). Units s/kg except spin.

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    vertical, lateral : tuple of (Beam, Support)
        The vertical and lateral beam models (SI; Ding's defaults).

    Returns
    -------
    dict of str to numpy.ndarray
        Direction -> mobility, s/kg (spin rad/(s N m)).
    """
    beam_v, sup_v = vertical
    beam_l, sup_l = lateral
    force_l, moment_l = timoshenko_receptance(beam_l, sup_l, f_hz)
    rod = rod_receptance(
        beam_v.E * beam_v.area_m2, beam_v.rho * beam_v.area_m2, sup_l, f_hz, beam_v.loss_factor
    )
    return {
        "1": point_mobility(rod, f_hz),
        "2": point_mobility(force_l, f_hz),
        "3": point_mobility(timoshenko_receptance(beam_v, sup_v, f_hz)[0], f_hz),
        "6": point_mobility(moment_l, f_hz),
    }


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
