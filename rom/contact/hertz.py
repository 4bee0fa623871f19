"""Hertz normal contact with coefficients from complete elliptic integrals
(docs/theory/contact.md#hertz).

SI units: radii in metres (convex positive, concave negative, ``math.inf`` for flat), load in N,
moduli in Pa. Identical elastic materials for wheel and rail.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.optimize import brentq
from scipy.special import ellipe, ellipk

from femodal.errors import InputError

__all__ = ["HertzContact", "hertz_contact", "tangential_stiffness_factor", "ellipse_coefficients"]


@dataclass(frozen=True, kw_only=True)
class HertzContact:
    """Result of :func:`hertz_contact`.

    Attributes
    ----------
    a_m, b_m
        Semi-axes along the rolling (longitudinal) and lateral directions, m.
    sigma1, sigma2, xi
        Dimensionless Hertz coefficients (a = sigma1 s_H, b = sigma2 s_H, approach = xi s_H^2 / (2
        R0)).
    approach_m
        Normal approach u0, m.
    normal_stiffness_n_per_m
        Linearised normal contact stiffness k_H = 3 N0 / (2 u0), N/m.
    longitudinal_stiffness_n_per_m, lateral_stiffness_n_per_m
        Tangential contact stiffnesses k_H / chi, N/m.
    peak_pressure_pa
        p0 = 3 N0 / (2 pi a b), Pa.
    """

    a_m: float
    b_m: float
    sigma1: float
    sigma2: float
    xi: float
    approach_m: float
    normal_stiffness_n_per_m: float
    longitudinal_stiffness_n_per_m: float
    lateral_stiffness_n_per_m: float
    peak_pressure_pa: float


def _curvature(radius: float) -> float:
    return 0.0 if math.isinf(radius) else 1.0 / radius


def ellipse_coefficients(A: float, B: float) -> tuple[float, float, float, float]:
    """Hertz's ellipse coefficients for curvature coefficients A (rolling) and B (lateral).

    Solves max(A, B) / min(A, B) = (E(m) / (1 - m) - K(m)) / (K(m) - E(m)) for the parameter
    m = e^2 (scipy's convention); the major axis lies along the smaller curvature coefficient.

    Parameters
    ----------
    A, B : float
        Curvature coefficients, 1/m.

    Returns
    -------
    tuple of 4 float
        (sigma_along_A, sigma_along_B, xi, g): the dimensionless semi-axis factors, the
        approach factor and the axis ratio.
    """
    if not (A > 0 and B > 0):
        raise InputError(
            f"curvature coefficients A = {A}, B = {B} must be positive (a convex contact)."
        )
    ratio = max(A, B) / min(A, B)
    if ratio - 1.0 < 1e-12:
        m = 0.0
    else:
        f = lambda m: (ellipe(m) / (1 - m) - ellipk(m)) / (ellipk(m) - ellipe(m)) - ratio
        m = brentq(f, 1e-12, 1 - 1e-14, xtol=1e-15)
    g = 1.0 / math.sqrt(1.0 - m)
    E, K = (math.pi / 2, math.pi / 2) if m == 0.0 else (float(ellipe(m)), float(ellipk(m)))
    s_max = (2 * g * g * E / math.pi) ** (1 / 3)
    s_min = (2 * E / (math.pi * g)) ** (1 / 3)
    xi = 4 * K / (math.pi * s_max)
    return (s_max, s_min, xi, g) if A <= B else (s_min, s_max, xi, g)


def tangential_stiffness_factor(nu: float, g_t: float) -> float:
    """Chi = 1 + nu / (1 - nu) (1/4 + atan(g_t) / pi) of the tangential contact stiffness.

    Equals Mindlin's 1 + nu / (2 (1 - nu)) for a circle.

    Parameters
    ----------
    nu : float
        Poisson's ratio (dimensionless).
    g_t : float
        Axis ratio of the contact ellipse (dimensionless).

    Returns
    -------
    float
        The factor (dimensionless).
    """
    return 1.0 + nu / (1.0 - nu) * (0.25 + math.atan(g_t) / math.pi)


def hertz_contact(
    normal_load_n: float,
    wheel_rolling_radius_m: float,
    rail_transverse_radius_m: float,
    wheel_transverse_radius_m: float = math.inf,
    rail_longitudinal_radius_m: float = math.inf,
    E: float = 2.1e11,
    nu: float = 0.3,
) -> HertzContact:
    """Hertz contact of wheel and rail (docs/theory/contact.md#hertz).

    Parameters
    ----------
    normal_load_n : float
        Normal load N, N.
    wheel_rolling_radius_m, rail_transverse_radius_m : float
        Principal radii of curvature, m.
    wheel_transverse_radius_m, rail_longitudinal_radius_m : float
        The other principal radii, m (inf: flat; negative: concave).
    E : float
        Young's modulus of both bodies, Pa.
    nu : float
        Poisson's ratio (dimensionless).

    Returns
    -------
    HertzContact
        Semi-axes a, b (m), approach (m), peak pressure (Pa) and the normal stiffness (N/m).
    """
    if not normal_load_n > 0:
        raise InputError(
            f"normal_load_n = {normal_load_n!r} must be a positive compressive load in N."
        )
    for name, r in (
        ("wheel_rolling_radius_m", wheel_rolling_radius_m),
        ("rail_transverse_radius_m", rail_transverse_radius_m),
    ):
        if not math.isinf(r) and abs(r) > 50:
            raise InputError(f"{name} = {r} looks like millimetres; give radii in metres.")
    A = 0.5 * (_curvature(wheel_rolling_radius_m) + _curvature(rail_longitudinal_radius_m))
    B = 0.5 * (_curvature(wheel_transverse_radius_m) + _curvature(rail_transverse_radius_m))
    sigma1, sigma2, xi, _ = ellipse_coefficients(A, B)
    E_prime = E / (1 - nu**2)
    R0 = 1.0 / (A + B)
    s_H = (3 * normal_load_n * R0 / (2 * E_prime)) ** (1 / 3)
    a, b = sigma1 * s_H, sigma2 * s_H
    u0 = xi / (2 * R0) * s_H**2
    k_H = 1.5 * normal_load_n / u0
    return HertzContact(
        a_m=a,
        b_m=b,
        sigma1=sigma1,
        sigma2=sigma2,
        xi=xi,
        approach_m=u0,
        normal_stiffness_n_per_m=k_H,
        longitudinal_stiffness_n_per_m=k_H / tangential_stiffness_factor(nu, a / b),
        lateral_stiffness_n_per_m=k_H / tangential_stiffness_factor(nu, b / a),
        peak_pressure_pa=3 * normal_load_n / (2 * math.pi * a * b),
    )
