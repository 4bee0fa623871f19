"""A squeal scenario's contact inputs: the friction law and its parameters, and each contact
point's geometry, load, Hertz stiffness and steady creepage (SI units), with their checks and
the linearisation of the chosen creep law into a :class:`~femodal.rom.contact.point.ContactPoint`.

The defaults are Ding's (2018) reference input set (docs/theory/squeal.md#frequency-domain): 62 kN,
a = 6.1 mm,
b = 4.1 mm, k_H = 1.12e9 N/m, contact angle -1.5 degrees, lateral creepage -0.025, mu0 = 0.3,
Huang lambda_f = 0.1, kappa = 0.005.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from femodal.errors import InputError

from ..wheelrail.setup import WHEEL_LOAD_N
from .creep import CreepContact, kalker_coefficients, polach_law, sliding_law, vj_huang_law
from .fastsim import fastsim_law
from .point import ContactPoint, linearise_law

__all__ = [
    "LAWS",
    "FrictionInput",
    "ContactInput",
    "check_friction",
    "check_contact",
    "creep_law",
    "constant_law",
    "linear_contact",
]

LAWS = ("constant", "sliding", "vj_huang", "fastsim", "polach")


@dataclass(frozen=True, kw_only=True)
class FrictionInput:
    """The friction law of a squeal scenario and its parameters (``[friction]``).

    Parameters
    ----------
    law : {"constant", "sliding", "vj_huang", "fastsim", "polach"}
        The creep-force law (docs/theory/contact.md).
    mu0 : float
        Static friction coefficient (0 to 1).
    lambda_f, kappa : float
        Huang's falling-friction parameters (for "sliding", "vj_huang" and "fastsim").
    shear_modulus_pa : float
        Shear modulus G of wheel and rail, Pa.
    poisson : float
        Poisson's ratio of wheel and rail.
    polach_A, polach_B_s_per_m, polach_kA, polach_kS : float
        Polach's parameters (B in s/m).
    """

    law: Literal["constant", "sliding", "vj_huang", "fastsim", "polach"] = "vj_huang"
    mu0: float = 0.3
    lambda_f: float = 0.1
    kappa: float = 0.005
    shear_modulus_pa: float = 8.1e10
    poisson: float = 0.28
    polach_A: float = 0.4
    polach_B_s_per_m: float = 0.6
    polach_kA: float = 1.0
    polach_kS: float = 0.4

    def check(self) -> "FrictionInput":
        """Check every field; returns ``self`` or raises an InputError naming ``[friction]
        field``."""
        return check_friction(self)


@dataclass(frozen=True, kw_only=True)
class ContactInput:
    """One contact point of a squeal scenario (``[[contacts]]``).

    Parameters
    ----------
    name : str
        Name of the contact (e.g. "tread", "flange").
    offset_m : tuple of 3 float
        Offset (l1, l2, l3) of the contact from the nominal point in contact axes, m.
    contact_angle_deg : float
        Contact angle in wheel axes, degrees (docs/theory/conventions.md#contact-angle).
    normal_load_n : float
        Normal load, N.
    semi_axes_m : tuple of 2 float
        Hertz semi-axes (a, b), m.
    k_hertz_n_per_m : float
        Linearised Hertz normal stiffness, N/m.
    creepage : tuple of 3 float
        Steady creepages (gamma1, gamma2, spin gamma6 in 1/m).
    point_rz : tuple of 2 float or None
        The point (r, z) of the wheel section's boundary, m; None: the basis's contact point.
    wheel : {"", "right", "left"}
        On a wheelset basis, the wheel the contact is on ("": the [wheel] side); its nominal
        point when ``point_rz`` is not given. On a wheel basis "" or the [wheel] side.
    """

    name: str = "tread"
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    contact_angle_deg: float = -1.5
    normal_load_n: float = WHEEL_LOAD_N
    semi_axes_m: tuple[float, float] = (6.1e-3, 4.1e-3)
    k_hertz_n_per_m: float = 1.12e9
    creepage: tuple[float, float, float] = (0.0, -0.025, 0.0)
    point_rz: tuple[float, float] | None = None
    wheel: str = ""

    def check(self) -> "ContactInput":
        """Check every field; returns ``self`` or raises an InputError naming the contact and
        field."""
        return check_contact(self)


def check_friction(f: FrictionInput) -> FrictionInput:
    """``f`` if valid, else an InputError naming ``[friction] field`` and the fix.

    Parameters
    ----------
    f : FrictionInput
        The friction inputs (dimensionless coefficients, m/s).

    Returns
    -------
    FrictionInput
        ``f`` itself (SI units unchanged).
    """
    if f.law not in LAWS:
        raise InputError(f"[friction] law = {f.law!r} must be one of {', '.join(LAWS)}.")
    if not 0 <= f.mu0 <= 1:
        raise InputError(f"[friction] mu0 = {f.mu0!r} must be a friction coefficient in [0, 1].")
    for key in ("lambda_f", "kappa", "polach_A", "polach_B_s_per_m", "polach_kA", "polach_kS"):
        if not getattr(f, key) >= 0:
            raise InputError(f"[friction] {key} = {getattr(f, key)!r} must be >= 0.")
    if not f.shear_modulus_pa > 1e9:
        raise InputError(
            f"[friction] shear_modulus_pa = {f.shear_modulus_pa!r} must be in Pa (steel 8.1e10)."
        )
    if not 0 <= f.poisson < 0.5:
        raise InputError(f"[friction] poisson = {f.poisson!r} must be in [0, 0.5).")
    return f


def check_contact(c: ContactInput) -> ContactInput:
    """``c`` if valid, else an InputError naming the contact, the field and the fix.

    Parameters
    ----------
    c : ContactInput
        The contact's inputs (m, degrees, N, N/m).

    Returns
    -------
    ContactInput
        ``c`` itself (SI units unchanged).
    """
    if not abs(c.contact_angle_deg) < 90:
        raise InputError(
            f"contact '{c.name}': contact_angle_deg = {c.contact_angle_deg!r} must be within +-90 "
            f"degrees."
        )
    if not c.k_hertz_n_per_m > 0:
        raise InputError(
            f"contact '{c.name}': k_hertz_n_per_m = {c.k_hertz_n_per_m!r} must be a positive "
            f"stiffness in N/m."
        )
    if max(abs(v) for v in c.offset_m) > 0.1:
        raise InputError(
            f"contact '{c.name}': offset_m = {list(c.offset_m)} must be in metres (within 0.1 m)."
        )
    a, b = c.semi_axes_m
    if not (a > 0 and b > 0) or max(a, b) > 0.05:
        raise InputError(
            f"contact '{c.name}': semi_axes_m = {c.semi_axes_m} must be positive lengths in metres "
            f"(mm-sized)."
        )
    if not (abs(c.creepage[0]) < 1 and abs(c.creepage[1]) < 1 and abs(c.creepage[2]) < 100):
        raise InputError(
            f"contact '{c.name}': creepage = {list(c.creepage)} must be slip ratios |gamma| < 1 "
            "(longitudinal, lateral) and a spin below 100 1/m."
        )
    if not c.normal_load_n > 0:
        raise InputError(
            f"contact '{c.name}': normal_load_n = {c.normal_load_n} must be a positive load in N."
        )
    if c.wheel not in ("", "right", "left"):
        raise InputError(
            f"contact '{c.name}': wheel = {c.wheel!r} must be 'right' or 'left' (the wheel of a "
            "wheelset the contact is on)."
        )
    return c


def creep_law(c: ContactInput, friction: FrictionInput, speed_m_s: float):
    """The nonlinear creep law ``law(gamma (3,), N) -> mu (3,)`` of a contact, or None for
    constant friction.

    Parameters
    ----------
    c : ContactInput
        The contact (m, N).
    friction : FrictionInput
        The friction inputs and the chosen law.
    speed_m_s : float
        Rolling speed, m/s.

    Returns
    -------
    callable or None
        ``law(gamma, N)`` -> (mu1, mu2, mu6), dimensionless.
    """
    if friction.law == "constant":
        return None
    if friction.law == "sliding":  # needs no patch: semi-axes unused
        return sliding_law(friction.mu0, friction.lambda_f, friction.kappa)
    a, b = check_contact(c).semi_axes_m
    C11, C22, C23 = kalker_coefficients(a / b, friction.poisson)
    creep = CreepContact(
        a_m=a,
        b_m=b,
        G=friction.shear_modulus_pa,
        normal_load_n=c.normal_load_n,
        mu0=friction.mu0,
        C11=C11,
        C22=C22,
        C23=C23,
    )
    if friction.law == "vj_huang":
        return vj_huang_law(creep, friction.lambda_f, friction.kappa)
    if friction.law == "fastsim":
        return fastsim_law(creep, lambda_f=friction.lambda_f, kappa=friction.kappa)
    return polach_law(
        creep,
        speed_m_s,
        A=friction.polach_A,
        B_s_per_m=friction.polach_B_s_per_m,
        k_A=friction.polach_kA,
        k_S=friction.polach_kS,
    )


def constant_law(c: ContactInput, friction: FrictionInput):
    """Saturated constant friction as a law: mu_2 = -sign(gamma2) mu0 whatever the creepage.

    Parameters
    ----------
    c : ContactInput
        The contact.
    friction : FrictionInput
        The friction inputs (mu0, dimensionless).

    Returns
    -------
    callable
        ``law(gamma, N)`` -> (mu1, mu2, mu6), dimensionless.
    """
    mu = np.array([0.0, -np.sign(c.creepage[1]) * friction.mu0, 0.0])
    return lambda gamma, normal_load_n: mu


def linear_contact(c: ContactInput, friction: FrictionInput, speed_m_s: float) -> ContactPoint:
    """Linearise the chosen creep law about the contact's steady creepage and load.

    Parameters
    ----------
    c : ContactInput
        The contact: geometry (m, degrees), load (N), Hertz stiffness (N/m), steady creepage.
    friction : FrictionInput
        The friction law and its parameters.
    speed_m_s : float
        Rolling speed, m/s.

    Returns
    -------
    ContactPoint
        Adhesion coefficients, their slopes in the creepages and in the load (1/N).
    """
    geometry = dict(
        name=c.name,
        offset_m=c.offset_m,
        contact_angle_deg=c.contact_angle_deg,
        k_hertz_n_per_m=c.k_hertz_n_per_m,
        normal_load_n=c.normal_load_n,
        speed_m_s=speed_m_s,
        point_rz=c.point_rz,
        wheel=c.wheel,
    )
    law = creep_law(c, friction, speed_m_s)
    if law is None:
        return ContactPoint(mu=constant_law(c, friction)(None, c.normal_load_n), **geometry)
    mu, jac, dN = linearise_law(law, c.creepage, c.normal_load_n)
    return ContactPoint(mu=mu, dmu_dgamma=jac, dmu_dN=dN, **geometry)
