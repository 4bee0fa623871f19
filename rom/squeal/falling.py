"""Falling friction on one mode in closed form (SI units): the friction slope above which a mass-
normalised mode goes unstable, and the damping ratio that stabilises a mass at a slope."""

from __future__ import annotations

import numpy as np

__all__ = ["critical_slope", "min_damping_ratio"]


def critical_slope(
    f_hz: float, damping_ratio: float, phi_t: float, normal_load_n: float, speed_m_s: float
) -> float:
    """Friction slope mu'_crit = 2 zeta w V0 / (N0 phi_t^2) above which one mass-normalised mode
    (tangential shape phi_t, kg^-1/2) is unstable (docs/theory/squeal.md#falling-friction).

    Parameters
    ----------
    f_hz : float
        Frequency, Hz.
    damping_ratio : float
        zeta, dimensionless.
    phi_t : float
        Tangential shape, kg^-1/2.
    normal_load_n : float
        N0, N.
    speed_m_s : float
        V0, m/s.

    Returns
    -------
    float
        mu'_crit, dimensionless.
    """
    return 2 * damping_ratio * 2 * np.pi * f_hz * speed_m_s / (normal_load_n * phi_t**2)


def min_damping_ratio(
    friction_slope: float, f_hz: float, mass_kg: float, normal_load_n: float, speed_m_s: float
) -> float:
    """Damping ratio zeta_min = N0 mu' / (2 m w V0) that stabilises a mass ``mass_kg`` (kg) at
    ``f_hz``.

    Parameters
    ----------
    friction_slope : float
        mu', dimensionless.
    f_hz : float
        Frequency, Hz.
    mass_kg : float
        Mass, kg.
    normal_load_n : float
        N0, N.
    speed_m_s : float
        V0, m/s.

    Returns
    -------
    float
        zeta_min, dimensionless.
    """
    return normal_load_n * friction_slope / (2 * mass_kg * 2 * np.pi * f_hz * speed_m_s)
