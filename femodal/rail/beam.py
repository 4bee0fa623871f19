"""The inputs of the analytical track models (SI units): the rail as a beam, its continuous support
(pad, sleepers, ballast), Ding's vertical and lateral tracks, and the support's complex stiffness
per length."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "Beam",
    "Support",
    "DING_VERTICAL_BEAM",
    "DING_VERTICAL_SUPPORT",
    "DING_LATERAL_BEAM",
    "DING_LATERAL_SUPPORT",
    "foundation_stiffness",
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
