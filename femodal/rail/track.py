"""Analytical track models (docs/theory/track.md#beam-models), SI units.

A Timoshenko beam on a continuous one- or two-layer support for vertical and lateral
bending (force and moment receptance, transfer receptance, decay rate), a rod for
longitudinal motion, a torsion rod, the pinned-pinned frequency of discrete supports and
the multiple-wheels-on-the-rail correction. Waves exp(i(w t - k x)); roots with Im k < 0.
Support values are per unit length of rail (per-support values divided by the spacing).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from .beam import (
    DING_LATERAL_BEAM,
    DING_LATERAL_SUPPORT,
    DING_VERTICAL_BEAM,
    DING_VERTICAL_SUPPORT,
    Beam,
    Support,
    foundation_stiffness,
)
from .track_coupling import lateral_torsional_wavenumbers, multiple_wheel_mobility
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
