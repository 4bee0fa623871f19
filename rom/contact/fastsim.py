"""Kalker's FASTSIM with spin (docs/theory/contact.md#creep), vectorised over the strips, SI units.

The contact patch (semi-axes a along the rolling direction, b lateral, metres) is cut into
``ny`` strips; on each, tractions are marched from the leading edge x = a(y) with the
single weighted flexibility L, bounded by mu0 p(x, y) with the parabolic pressure. Nodes sit
on the strip ends and forces use the trapezoidal rule, so the linear limit is exact in x.
Forces are those on the rail (opposite in sign to the creepages); mu = F / N.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from femodal.errors import InputError

from .creep import CreepContact, huang_falling

__all__ = ["fastsim", "fastsim_law", "FastsimForces"]


@dataclass(frozen=True)
class FastsimForces:
    """Creep forces on the rail and the spin moment, from FASTSIM.

    Attributes
    ----------
    F1, F2 : float
        Longitudinal and lateral creep forces, N.
    M6 : float
        Spin moment, N m.
    """

    F1: float
    F2: float
    M6: float


def _flexibility(g1, g2, g6, c: CreepContact, C11: float, C22: float, C23: float) -> float:
    a, b, G = c.a_m, c.b_m, c.G
    L1, L2 = 8 * a / (3 * G * C11), 8 * a / (3 * G * C22)
    L3 = np.pi * a * np.sqrt(a / b) / (4 * G * C23) if C23 > 0 else 0.0
    den = np.sqrt(g1**2 + g2**2 + a * b * g6**2)
    if den == 0:
        return L1
    return (L1 * abs(g1) + L2 * abs(g2) + L3 * np.sqrt(a * b) * abs(g6)) / den


def fastsim(
    gamma1: float, gamma2: float, gamma6: float, contact: CreepContact, nx: int = 30, ny: int = 20
) -> FastsimForces:
    """FASTSIM forces of a patch (Kalker's simplified theory).

    Parameters
    ----------
    gamma1, gamma2 : float
        Longitudinal and lateral creepage (dimensionless).
    gamma6 : float
        Spin creepage, 1/m.
    contact : CreepContact
        The patch (m, Pa, N).
    nx, ny : int
        Strips and elements per strip of the patch grid.

    Returns
    -------
    FastsimForces
        Forces F1, F2 (N) and the spin moment M6 (N m).
    """
    c = contact
    if nx < 2 or ny < 1:
        raise InputError("FASTSIM needs nx >= 2 elements per strip and ny >= 1 strips.")
    L = _flexibility(gamma1, gamma2, gamma6, c, c.C11, c.C22, c.C23)
    dy = 2 * c.b_m / ny
    y = -c.b_m + (np.arange(ny) + 0.5) * dy
    ay = c.a_m * np.sqrt(1 - (y / c.b_m) ** 2)
    dx = 2 * ay / nx
    p0 = 2 * c.normal_load_n / (np.pi * c.a_m * c.b_m)
    px, py = np.zeros(ny), np.zeros(ny)
    F1 = F2 = M6 = 0.0
    for k in range(1, nx + 1):
        x_prev, x = ay - (k - 1) * dx, ay - k * dx
        xm = 0.5 * (x_prev + x)
        tx = px - dx / L * (gamma1 - gamma6 * y)
        ty = py - dx / L * (gamma2 + gamma6 * xm)
        bound = c.mu0 * p0 * np.clip(1 - (x / c.a_m) ** 2 - (y / c.b_m) ** 2, 0.0, None)
        mag = np.hypot(tx, ty)
        scale = np.where(mag > bound, bound / np.where(mag > 0, mag, 1.0), 1.0)
        nx_, ny_ = tx * scale, ty * scale
        w = 0.5 * dx * dy
        F1 += float(np.sum((px + nx_) * w))
        F2 += float(np.sum((py + ny_) * w))
        M6 += float(np.sum((xm * (py + ny_) - y * (px + nx_)) * w))
        px, py = nx_, ny_
    return FastsimForces(F1=F1, F2=F2, M6=M6)


def fastsim_law(
    contact: CreepContact, nx: int = 30, ny: int = 20, lambda_f: float = 0.0, kappa: float = 0.005
):
    """A creep law ``law(gamma (3,), N) -> mu (mu1, mu2, mu6)`` from FASTSIM.

    The patch is scaled by Hertz (a, b ~ N^(1/3)) for loads other than ``contact.normal_load_n``;
    mu6 = M6 / N (m). With ``lambda_f`` > 0 the creep curve is multiplied by Huang's falling factor
    of the total creepage (docs/theory/contact.md#creep).

    Parameters
    ----------
    contact : CreepContact
        The patch at its reference load (m, Pa, N).
    nx, ny : int
        The FASTSIM grid.
    lambda_f, kappa : float
        Huang's parameters (dimensionless).

    Returns
    -------
    callable
        ``law(gamma, N)``: creepages (dimensionless, spin in 1/m) and load in N to
        (mu1, mu2, mu6 in m).
    """

    def law(gamma, normal_load_n):
        s = (normal_load_n / contact.normal_load_n) ** (1.0 / 3.0)
        c = replace(contact, a_m=contact.a_m * s, b_m=contact.b_m * s, normal_load_n=normal_load_n)
        F = fastsim(float(gamma[0]), float(gamma[1]), float(gamma[2]), c, nx, ny)
        tau, _ = huang_falling(np.hypot(gamma[0], gamma[1]), lambda_f, kappa)
        return tau * np.array([F.F1, F.F2, F.M6]) / normal_load_n

    return law
