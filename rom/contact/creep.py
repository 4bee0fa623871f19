"""Creep-force laws and their derivatives (docs/theory/contact.md#creep), one contact, SI units.

Sign convention (docs/theory/conventions.md#frame): creepage gamma is rail minus wheel over V0; the
adhesion coefficient mu = F / N on the rail is odd in gamma with the opposite sign, so
d mu / d gamma is even (< 0 in micro-slip, > 0 on a falling branch).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from femodal.errors import InputError

__all__ = [
    "sliding_law",
    "kalker_coefficients",
    "CreepContact",
    "vermeulen_johnson",
    "huang_falling",
    "huang_creep",
    "polach_friction",
    "vj_huang_law",
    "polach_law",
]

_TABLE = Path(__file__).resolve().parents[1] / "data" / "kalker_coefficients.csv"


@lru_cache(maxsize=1)
def _kalker_grid() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, nu, C) with t = a/b for a <= b and 2 - b/a for a > b (continuous at a = b); C shape (n_t,
    n_nu, 3)."""
    rows = list(csv.DictReader(_TABLE.open()))
    t = sorted(
        {(float(r["ratio"]) if r["case"] == "a_over_b" else 2 - float(r["ratio"])) for r in rows}
    )
    nu = sorted({float(r["nu"]) for r in rows})
    C = np.full((len(t), len(nu), 3), np.nan)
    for r in rows:
        ti = float(r["ratio"]) if r["case"] == "a_over_b" else 2 - float(r["ratio"])
        C[t.index(ti), nu.index(float(r["nu"]))] = [
            float(r["C11"]),
            float(r["C22"]),
            float(r["C23"]),
        ]
    return np.array(t), np.array(nu), C


def kalker_coefficients(a_over_b: float, nu: float) -> tuple[float, float, float]:
    """Kalker's C11, C22, C23, interpolated linearly in the semi-axis ratio and Poisson's ratio.

    Parameters
    ----------
    a_over_b : float
        Semi-axis ratio a / b (dimensionless).
    nu : float
        Poisson's ratio (dimensionless).

    Returns
    -------
    tuple of 3 float
        C11, C22, C23 (dimensionless).
    """
    t_grid, nu_grid, C = _kalker_grid()
    t = a_over_b if a_over_b <= 1 else 2 - 1 / a_over_b
    if not (t_grid[0] <= t <= t_grid[-1]):
        raise InputError(f"a/b = {a_over_b} is outside Kalker's table (0.1 <= a/b <= 10).")
    if not (nu_grid[0] <= nu <= nu_grid[-1]):
        raise InputError(f"nu = {nu} is outside Kalker's table (0 <= nu <= 0.5).")
    i = min(np.searchsorted(t_grid, t, side="right") - 1, len(t_grid) - 2)
    j = min(np.searchsorted(nu_grid, nu, side="right") - 1, len(nu_grid) - 2)
    u = (t - t_grid[i]) / (t_grid[i + 1] - t_grid[i])
    v = (nu - nu_grid[j]) / (nu_grid[j + 1] - nu_grid[j])
    c = (
        (1 - u) * (1 - v) * C[i, j]
        + u * (1 - v) * C[i + 1, j]
        + (1 - u) * v * C[i, j + 1]
        + u * v * C[i + 1, j + 1]
    )
    return float(c[0]), float(c[1]), float(c[2])


@dataclass(frozen=True, kw_only=True)
class CreepContact:
    """Contact patch for the creep laws.

    Attributes
    ----------
    a_m, b_m : float
        Semi-axes along the rolling and the lateral direction, m.
    G : float
        Shear modulus, Pa.
    normal_load_n : float
        Normal load, N.
    mu0 : float
        Static friction coefficient (dimensionless).
    C11, C22, C23 : float
        Kalker's creep coefficients (dimensionless).
    """

    a_m: float
    b_m: float
    G: float
    normal_load_n: float
    mu0: float
    C11: float
    C22: float
    C23: float = 0.0


def vermeulen_johnson(gamma1, gamma2, contact: CreepContact):
    """Vermeulen-Johnson adhesion coefficients without spin.

    Parameters
    ----------
    gamma1, gamma2 : array_like
        Longitudinal and lateral creepage (dimensionless).
    contact : CreepContact
        The patch (m, Pa, N).

    Returns
    -------
    tuple of ndarray
        ``(mu, dmu_dgamma, dmu_dN)``: mu shape (2, ...), Jacobian d mu_i / d gamma_j shape
        (2, 2, ...) and d mu_i / d N shape (2, ...) in 1/N (Hertz scaling a b ~ N^(2/3)).
    """
    c = contact
    g1, g2 = np.asarray(gamma1, dtype=float), np.asarray(gamma2, dtype=float)
    k1 = c.G * c.a_m * c.b_m * c.C11 / (c.mu0 * c.normal_load_n)
    k2 = c.G * c.a_m * c.b_m * c.C22 / (c.mu0 * c.normal_load_n)
    G1, G2 = k1 * g1, k2 * g2
    Gam = np.hypot(G1, G2)
    sat = Gam >= 3.0
    # f / Gamma = 1 - Gamma / 3 + Gamma^2 / 27 exactly below saturation (no cancellation at small
    # Gamma)
    g_c = np.minimum(Gam, 3.0)
    safe = np.where(Gam > 0, Gam, 1.0)
    # divide by the saturated Gamma only (>= 3): a subnormal Gamma would overflow 1 / Gamma
    ratio = np.where(sat, 1.0 / np.where(sat, Gam, 1.0), 1.0 - g_c / 3.0 + g_c**2 / 27.0)
    # d(f / Gamma) / dGamma: -1 / Gamma^2 when saturated
    dratio = np.where(sat, -(ratio**2), -1.0 / 3.0 + 2.0 * g_c / 27.0)
    mu = -c.mu0 * np.stack([ratio * G1, ratio * G2])
    dG = np.stack([G1, G2]) / safe  # dGamma / dG_i
    k = np.array([k1, k2])
    Gs = np.stack([G1, G2])
    jac = np.empty((2, 2) + np.shape(Gam))
    for i in range(2):
        for j in range(2):
            jac[i, j] = -c.mu0 * ((i == j) * ratio + Gs[i] * dratio * dG[j]) * k[j]
    # dGamma_i / dN = -Gamma_i / (3 N): mu = -mu0 (f/Gamma) Gamma_i, both Gamma_i and f/Gamma change
    dmu_dN = -c.mu0 * (ratio * Gs + Gs * dratio * Gam) * (-1.0 / (3.0 * c.normal_load_n))
    return mu, jac, dmu_dN


def huang_falling(gamma, lambda_f: float, kappa: float):
    """Huang's falling factor tau = 1 - lambda_f exp(-kappa / |gamma|) and d tau / d|gamma|.

    Parameters
    ----------
    gamma : array_like
        Creepage (dimensionless).
    lambda_f, kappa : float
        Huang's parameters (dimensionless).

    Returns
    -------
    tuple of ndarray
        (tau, d tau / d |gamma|), dimensionless.
    """
    g = np.abs(np.asarray(gamma, dtype=float))
    e = np.where(g > 0, np.exp(-kappa / np.where(g > 0, g, 1.0)), 0.0)
    return (
        1.0 - lambda_f * e,
        np.where(g > 0, -lambda_f * kappa / np.where(g > 0, g, 1.0) ** 2 * e, 0.0),
    )


def huang_creep(gamma, contact: CreepContact, lambda_f: float, kappa: float):
    """Lateral adhesion coefficient with falling friction, |mu| = tau(gamma) mu0 f(Gamma).

    Gamma is normalised by the constant mu0 (docs/theory/contact.md#creep).

    Parameters
    ----------
    gamma : array_like
        Lateral creepage (dimensionless).
    contact : CreepContact
        The patch (m, Pa, N).
    lambda_f, kappa : float
        Huang's falling-friction parameters (dimensionless).

    Returns
    -------
    tuple of ndarray
        (mu, d mu / d gamma), dimensionless.
    """
    g = np.asarray(gamma, dtype=float)
    mu_vj, jac, _ = vermeulen_johnson(np.zeros_like(g), g, contact)
    tau, dtau = huang_falling(g, lambda_f, kappa)
    mu = tau * mu_vj[1]
    # d mu/d gamma = tau * dmu_vj/dgamma + mu_vj * dtau/d|gamma| * sign(gamma)
    return mu, tau * jac[1, 1] + mu_vj[1] * dtau * np.sign(g)


def polach_friction(gamma1, gamma2, speed_m_s: float, mu0: float, A: float, B_s_per_m: float):
    """Polach's falling friction limit mu(w) = mu0 ((1 - A) exp(-B w) + A), w = V0 |gamma| (m/s).

    Parameters
    ----------
    gamma1, gamma2 : array_like
        Longitudinal and lateral creepage (dimensionless).
    speed_m_s : float
        Rolling speed V0, m/s.
    mu0, A : float
        Static friction and the limit ratio (dimensionless).
    B_s_per_m : float
        Decay constant B, s/m.

    Returns
    -------
    tuple of ndarray
        (mu, gradient d mu / d gamma_j of shape (2, ...)).
    """
    g1, g2 = np.asarray(gamma1, dtype=float), np.asarray(gamma2, dtype=float)
    total = np.hypot(g1, g2)
    e = np.exp(-B_s_per_m * speed_m_s * total)
    mu = mu0 * ((1 - A) * e + A)
    scale = -mu0 * (1 - A) * B_s_per_m * speed_m_s * e / np.where(total > 0, total, 1.0)
    return mu, np.stack([scale * g1, scale * g2])


def vj_huang_law(contact: CreepContact, lambda_f: float = 0.0, kappa: float = 0.005):
    """A creep law ``law(gamma (3,), N) -> (mu1, mu2, mu6)``: Vermeulen-Johnson with Huang's factor.

    Vermeulen-Johnson in (gamma1, gamma2) times Huang's falling factor of the total creepage, the
    patch scaled by Hertz (a b ~ N^(2/3)); no spin (mu6 = 0). For the time-domain solver and
    :func:`femodal.rom.contact.point.linearise_law`.

    Parameters
    ----------
    contact : CreepContact
        The patch at its reference load (m, Pa, N).
    lambda_f, kappa : float
        Huang's falling-friction parameters (dimensionless).

    Returns
    -------
    callable
        ``law(gamma, N)``: creepages (dimensionless, spin in 1/m) and load in N to the
        adhesion coefficients (dimensionless; mu6 in m).
    """
    base = (
        contact.G * contact.a_m * contact.b_m / (contact.mu0 * contact.normal_load_n ** (2.0 / 3.0))
    )

    def law(gamma, normal_load_n):
        if normal_load_n <= 0:
            return np.zeros(3)
        k = base / normal_load_n ** (1.0 / 3.0)  # G a b / (mu0 N) with a b ~ N^(2/3)
        G1, G2 = k * contact.C11 * gamma[0], k * contact.C22 * gamma[1]
        Gam = np.hypot(G1, G2)
        ratio = 1.0 - Gam / 3.0 + Gam**2 / 27.0 if Gam < 3.0 else 1.0 / Gam
        tau, _ = huang_falling(np.hypot(gamma[0], gamma[1]), lambda_f, kappa)
        return np.array([-contact.mu0 * tau * ratio * G1, -contact.mu0 * tau * ratio * G2, 0.0])

    return law


def polach_law(
    contact: CreepContact,
    speed_m_s: float,
    *,
    A: float = 0.4,
    B_s_per_m: float = 0.6,
    k_A: float = 1.0,
    k_S: float = 0.4,
):
    """Polach's creep force (docs/theory/contact.md#creep, no spin) with his falling friction limit
    mu(w) = mu0 ((1 - A) exp(-B w) + A), w = V0 |gamma|, as ``law(gamma (3,), N) -> mu (3,)``.

        F = 2 N mu / pi [k_A eps / (1 + (k_A eps)^2) + atan(k_S eps)],
        eps = 2/3 C pi a^2 b gamma / (N mu),   C = 3/8 G / a sqrt((C11 g1 / g)^2 + (C22 g2 / g)^2),

    directed against the creepage; the patch scales with Hertz (a, b ~ N^(1/3)). With
    k_A = k_S = 1 the initial slope is G a b C_jj; at large creepage |F| -> mu N. Derivatives
    by :func:`rom.contacts.linearise_law`.

    Parameters
    ----------
    contact : CreepContact
        The contact patch (semi-axes in m, G in Pa, Kalker's coefficients) and friction mu0.
    speed_m_s : float
        Rolling speed V0, m/s.
    A : float
        Ratio of the limit friction at infinite slip to mu0, dimensionless.
    B_s_per_m : float
        Exponential decrease of friction with slip velocity, s/m.
    k_A, k_S : float
        Reduction factors of the stiffness in the adhesion and slip areas, dimensionless.

    Returns
    -------
    callable
        ``law(gamma, N)`` -> friction coefficients (mu1, mu2, mu6), dimensionless.
    """

    def law(gamma, normal_load_n):
        g1, g2 = float(gamma[0]), float(gamma[1])
        g = np.hypot(g1, g2)
        if normal_load_n <= 0 or g == 0:
            return np.zeros(3)
        s = (normal_load_n / contact.normal_load_n) ** (1.0 / 3.0)
        a, b = contact.a_m * s, contact.b_m * s
        mu, _ = polach_friction(g1, g2, speed_m_s, contact.mu0, A, B_s_per_m)
        C = 3.0 / 8.0 * contact.G / a * np.hypot(contact.C11 * g1 / g, contact.C22 * g2 / g)
        eps = 2.0 / 3.0 * C * np.pi * a * a * b * g / (normal_load_n * float(mu))
        F = (
            2
            * normal_load_n
            * float(mu)
            / np.pi
            * (k_A * eps / (1 + (k_A * eps) ** 2) + np.arctan(k_S * eps))
        )
        return np.array([-F * g1 / g, -F * g2 / g, 0.0]) / normal_load_n

    return law


def sliding_law(mu0: float, lambda_f: float = 0.0, kappa: float = 0.005):
    """Pure sliding friction as a creep law, needing no contact patch: the friction opposes the
    sliding direction of the (longitudinal, lateral) creepage with magnitude mu0 tau(|gamma|),
    tau Huang's falling factor (lambda_f = 0: constant mu0), and carries no spin moment:
    ``law(gamma (3,), N) -> (mu1, mu2, mu6)``. At gamma = 0 the direction is undefined: zero.

    Parameters
    ----------
    mu0 : float
        Static friction coefficient, dimensionless.
    lambda_f : float
        Huang's falling-friction parameter, dimensionless (0: constant friction).
    kappa : float
        Creepage scale of the falling factor, dimensionless.

    Returns
    -------
    callable
        ``law(gamma, N)`` -> (mu1, mu2, mu6), dimensionless.
    """
    if not 0 <= mu0 <= 1:
        raise InputError(f"mu0 = {mu0!r} must be a friction coefficient in [0, 1].")

    def law(gamma, normal_load_n=None):
        g = np.asarray(gamma, dtype=float)
        slip = np.hypot(g[0], g[1])
        if slip == 0:
            return np.zeros(3)
        tau, _ = huang_falling(slip, lambda_f, kappa)
        return np.array([-mu0 * tau * g[0] / slip, -mu0 * tau * g[1] / slip, 0.0])

    return law
