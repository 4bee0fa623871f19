"""Single-mode falling friction (docs/theory/squeal.md#falling-friction) and the reduced wheel-rail
model (docs/theory/squeal.md#reduced; Ding 2018), SI units.

One wheel mode becomes an equivalent mass-spring-damper along the direction theta =
atan2(phi_n, phi_t) from the lateral axis; the rail is a mass, a spring or a damper matched to
the rail mobility magnitude at one frequency (or any rail ROM through :mod:`rom.squeal.cea`,
or the fractional mobility Y0 (i w / w0)^alpha through :func:`fractional_stability_map`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from femodal.errors import InputError

from ..statespace import ModalModel, ModeId
from .classic import critical_friction_scan
from .falling import critical_slope, min_damping_ratio
from .nyquist import encirclements, frequency_grid

__all__ = [
    "critical_slope",
    "min_damping_ratio",
    "EquivalentWheel",
    "equivalent_wheel",
    "RailElement",
    "rail_element",
    "reduced_eigenvalues",
    "reduced_is_unstable",
    "equivalent_wheel_model",
    "fractional_mobility",
    "fractional_stability_map",
]


@dataclass(frozen=True)
class EquivalentWheel:
    """Equivalent single-DOF wheel.

    Attributes
    ----------
    mass_kg : float
        Mass, kg.
    stiffness_n_per_m : float
        Stiffness, N/m.
    damping_n_s_per_m : float
        Damping, N s/m.
    theta_rad : float
        Its direction from e2 towards e3, rad.
    """

    mass_kg: float
    stiffness_n_per_m: float
    damping_n_s_per_m: float
    theta_rad: float


def equivalent_wheel(
    f_hz: float, modal_mass: float, axial: float, radial: float, damping: float
) -> EquivalentWheel:
    """M_w = m_w / (phi_a^2 + phi_r^2), K_w = (2 pi f)^2 M_w, C_w = 2 zeta sqrt(K_w M_w),
    theta = atan2(phi_r, phi_a); ``axial``/``radial`` are the contact-plane components (m) for
    the modal mass ``modal_mass`` (kg).

    Parameters
    ----------
    f_hz : float
        Frequency, Hz.
    modal_mass : float
        Modal mass, kg.
    axial, radial : float
        Contact-plane shape components, m.
    damping : float
        zeta, dimensionless.

    Returns
    -------
    EquivalentWheel
        kg, N/m, N s/m, rad.
    """
    norm2 = axial**2 + radial**2
    if not norm2 > 0:
        raise InputError(
            "equivalent_wheel: the mode does not move the contact point (axial = radial = 0)."
        )
    M = modal_mass / norm2
    K = (2 * np.pi * f_hz) ** 2 * M
    return EquivalentWheel(
        mass_kg=M,
        stiffness_n_per_m=K,
        damping_n_s_per_m=2 * damping * np.sqrt(K * M),
        theta_rad=float(np.arctan2(radial, axial)),
    )


@dataclass(frozen=True)
class RailElement:
    """Rail normal DOF as mass, spring and damper (zeros where absent).

    Attributes
    ----------
    mass_kg : float
        Mass, kg.
    stiffness_n_per_m : float
        Spring, N/m.
    damping_n_s_per_m : float
        Damper, N s/m.
    """

    mass_kg: float = 0.0
    stiffness_n_per_m: float = 0.0
    damping_n_s_per_m: float = 0.0


def rail_element(
    kind: Literal["mass", "spring", "damper"], mobility_abs: float, f_hz: float
) -> RailElement:
    """The rail idealisation matched to |Y_r| (s/kg) at ``f_hz`` (docs/theory/squeal.md#reduced).

    Parameters
    ----------
    kind : {"mass", "spring", "damper"}
        The idealisation.
    mobility_abs : float
        |Y_r|, s/kg.
    f_hz : float
        Frequency, Hz.

    Returns
    -------
    RailElement
        kg, N/m or N s/m.
    """
    w = 2 * np.pi * f_hz
    if kind == "mass":
        return RailElement(mass_kg=1.0 / (w * mobility_abs))
    if kind == "spring":
        return RailElement(stiffness_n_per_m=w / mobility_abs)
    if kind == "damper":
        return RailElement(damping_n_s_per_m=1.0 / mobility_abs)
    raise InputError(f"rail kind '{kind}' is not one of mass, spring, damper.")


def _reduced_coefficients(wheel: EquivalentWheel, rail: RailElement, k_hertz: float, mu):
    s, c = np.sin(wheel.theta_rad), np.cos(wheel.theta_rad)
    mu = np.asarray(mu, dtype=float)
    k11 = wheel.stiffness_n_per_m + k_hertz * s * (s + mu * c)
    k12 = -k_hertz * (s + mu * c)
    k21 = -k_hertz * s * np.ones_like(mu)
    k22 = (rail.stiffness_n_per_m + k_hertz) * np.ones_like(mu)
    Mw, Mr, Cw, Cr = wheel.mass_kg, rail.mass_kg, wheel.damping_n_s_per_m, rail.damping_n_s_per_m
    return [
        Mw * Mr * np.ones_like(mu),
        (Mw * Cr + Mr * Cw) * np.ones_like(mu),
        Mw * k22 + Cw * Cr + Mr * k11,
        Cw * k22 + Cr * k11,
        k11 * k22 - k12 * k21,
    ]


def reduced_eigenvalues(
    wheel: EquivalentWheel, rail: RailElement, k_hertz: float, mu
) -> list[np.ndarray]:
    """Roots (1/s) of the reduced model's characteristic polynomial, one array per mu.

    The degree is 4 (rail mass), 3 (damper) or 2 (spring), as the leading terms vanish.

    Parameters
    ----------
    wheel : EquivalentWheel
        The wheel (SI).
    rail : RailElement
        The rail (SI).
    k_hertz : float
        Contact stiffness, N/m.
    mu : array_like
        Friction coefficients, dimensionless.

    Returns
    -------
    list of numpy.ndarray
        Roots per mu, 1/s.
    """
    coeffs = np.stack(
        np.broadcast_arrays(*_reduced_coefficients(wheel, rail, k_hertz, np.atleast_1d(mu))),
        axis=-1,
    )
    return [np.roots(np.trim_zeros(c / np.abs(c).max(), "f")) for c in coeffs]


def reduced_is_unstable(
    wheel: EquivalentWheel, rail: RailElement, k_hertz: float, mu
) -> np.ndarray:
    """True where a root has a positive real part (relative tolerance 1e-9).

    Parameters
    ----------
    wheel : EquivalentWheel
        The wheel (SI).
    rail : RailElement
        The rail (SI).
    k_hertz : float
        Contact stiffness, N/m.
    mu : array_like
        Friction coefficients, dimensionless.

    Returns
    -------
    numpy.ndarray
        bool per mu (dimensionless).
    """
    return np.array(
        [
            bool(np.any(r.real > 1e-9 * np.abs(r)))
            for r in reduced_eigenvalues(wheel, rail, k_hertz, mu)
        ]
    )


def reduced_critical_friction(
    wheel: EquivalentWheel,
    rail: RailElement,
    k_hertz: float,
    mu_max: float = 1.0,
    mu_sign: float | None = None,
    n_grid: int = 2001,
):
    """Lowest |mu| <= ``mu_max`` at which the reduced wheel-rail model is unstable, with the
    frequency (Hz) of its unstable root and the sign of mu; both signs unless ``mu_sign``; None
    when stable (the two-mode model's API, :meth:`TwoModeModel.critical_friction`).

    Parameters
    ----------
    wheel : EquivalentWheel
        The wheel (SI).
    rail : RailElement
        The rail (SI).
    k_hertz : float
        Contact stiffness, N/m.
    mu_max : float
        Largest |mu|, dimensionless.
    mu_sign : float, optional
        Only this sign.
    n_grid : int
        Grid points.

    Returns
    -------
    CriticalFriction or None
        mu (dimensionless), f (Hz) and sign.
    """

    def unstable(mu):
        return (
            reduced_is_unstable(wheel, rail, k_hertz, np.atleast_1d(mu))
            if np.ndim(mu)
            else bool(reduced_is_unstable(wheel, rail, k_hertz, np.array([mu]))[0])
        )

    def frequency(mu):
        roots = reduced_eigenvalues(wheel, rail, k_hertz, np.array([mu]))[0]
        return abs(roots[np.argmax(roots.real)].imag) / (2 * np.pi)

    return critical_friction_scan(unstable, frequency, mu_max, mu_sign, n_grid)


def reduced_stability_map(
    wheel: EquivalentWheel, rail: RailElement, k_hertz: float, mu
) -> np.ndarray:
    """Boolean map over friction coefficients ``mu`` (any shape; True: unstable).

    Parameters
    ----------
    wheel : EquivalentWheel
        The wheel (SI).
    rail : RailElement
        The rail (SI).
    k_hertz : float
        Contact stiffness, N/m.
    mu : array_like
        Friction coefficients, dimensionless.

    Returns
    -------
    numpy.ndarray
        bool, the shape of mu (dimensionless).
    """
    mu = np.asarray(mu, dtype=float)
    return reduced_is_unstable(wheel, rail, k_hertz, mu.ravel()).reshape(mu.shape)


def equivalent_wheel_model(wheel: EquivalentWheel, name: str = "tread") -> ModalModel:
    """The equivalent wheel as a one-mode :class:`ModalModel` with outputs ``name.2``, ``name.3``,
    for the coupled solvers (CEA, Nyquist, time domain).

    Parameters
    ----------
    wheel : EquivalentWheel
        The wheel (SI).
    name : str
        The contact's name.

    Returns
    -------
    ModalModel
        One mode (1/s^2, 1/s, kg^-1/2).
    """
    M, K, C = wheel.mass_kg, wheel.stiffness_n_per_m, wheel.damping_n_s_per_m
    shape = np.array([[np.cos(wheel.theta_rad)], [np.sin(wheel.theta_rad)]]) / np.sqrt(M)
    return ModalModel(
        stiffness=np.array([[K / M]]),
        damping=np.array([[C / M]]),
        shapes=shape,
        outputs=(f"{name}.2", f"{name}.3"),
        modes=(ModeId("equivalent wheel"),),
    )


def fractional_mobility(f_hz, Y0: float, f0_hz: float, alpha) -> np.ndarray:
    """Y_r = Y0 (i w / w0)^alpha (s/kg), with (i)^alpha = exp(i pi alpha / 2); broadcasts.

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    Y0 : float
        |Y| at f0, s/kg.
    f0_hz : float
        Reference frequency, Hz.
    alpha : array_like
        Exponent, dimensionless.

    Returns
    -------
    numpy.ndarray
        Y_r, s/kg.
    """
    f = np.asarray(f_hz, dtype=float)
    return (
        Y0
        * (f / f0_hz) ** np.asarray(alpha, dtype=float)
        * np.exp(0.5j * np.pi * np.asarray(alpha, dtype=float))
    )


def fractional_stability_map(
    wheel: EquivalentWheel,
    k_hertz: float,
    Y0: float,
    f0_hz: float,
    alpha,
    mu,
    f_range_hz=(1.0, 1e6),
) -> np.ndarray:
    """Unstable-root count Z(alpha, mu) of the reduced model on the fractional rail, by the Nyquist
    criterion on Q = -mu Y32 / Y33 (docs/theory/squeal.md#frequency-domain with Y^r_32 = 0), shape
    (n_alpha, n_mu).

    Parameters
    ----------
    wheel : EquivalentWheel
        The wheel (SI).
    k_hertz : float
        Contact stiffness, N/m.
    Y0 : float
        |Y| at f0, s/kg.
    f0_hz : float
        Reference frequency, Hz.
    alpha : array_like
        Exponents, dimensionless.
    mu : array_like
        Friction coefficients, dimensionless.
    f_range_hz : tuple of 2 float
        The Nyquist band, Hz.

    Returns
    -------
    numpy.ndarray
        (n_alpha, n_mu) counts (dimensionless).
    """
    f_n = np.sqrt(wheel.stiffness_n_per_m / wheel.mass_kg) / (2 * np.pi)
    zeta = wheel.damping_n_s_per_m / (2 * np.sqrt(wheel.stiffness_n_per_m * wheel.mass_kg))
    f = frequency_grid(*f_range_hz, poles_hz=[f_n], damping_ratios=[max(zeta, 1e-5)])
    w = 2 * np.pi * f
    Yeq = (
        1j * w / (wheel.stiffness_n_per_m - w**2 * wheel.mass_kg + 1j * w * wheel.damping_n_s_per_m)
    )
    s, c = np.sin(wheel.theta_rad), np.cos(wheel.theta_rad)
    alpha = np.atleast_1d(alpha)
    mu = np.atleast_1d(mu)
    out = np.zeros((len(alpha), len(mu)), dtype=int)
    for i, a in enumerate(alpha):
        Y33 = s * s * Yeq + fractional_mobility(f, Y0, f0_hz, a) + 1j * w / k_hertz
        ratio = c * s * Yeq / Y33
        for j, m in enumerate(mu):
            out[i, j] = encirclements(1.0 + m * ratio)
    return out
