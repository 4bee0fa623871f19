"""A squeal scenario's contact inputs: the friction law and its parameters, and each contact
point's geometry, load, Hertz stiffness and steady creepage (SI units), with their checks and
the linearisation of the chosen creep law into a :class:`~femodal.rom.contacts.ContactPoint`.

The defaults are Ding's (2018) reference input set (docs/theory/squeal.md#frequency-domain): 62 kN, a = 6.1 mm,
b = 4.1 mm, k_H = 1.12e9 N/m, contact angle -1.5 degrees, lateral creepage -0.025, mu0 = 0.3,
Huang lambda_f = 0.1, kappa = 0.005.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from femodal.errors import InputError

from .contacts import ContactPoint, linearise_law
from .creep import CreepContact, kalker_coefficients, polach_law, sliding_law, vj_huang_law
from .fastsim import fastsim_law

__all__ = ["LAWS", "FrictionInput", "ContactInput", "check_friction", "check_contact", "creep_law", "constant_law",
           "linear_contact"]

LAWS = ("constant", "sliding", "vj_huang", "fastsim", "polach")


@dataclass(frozen=True, kw_only=True)
class FrictionInput:
    law: str = "vj_huang"
    mu0: float = 0.3
    lambda_f: float = 0.1
    kappa: float = 0.005
    shear_modulus_pa: float = 8.1e10
    poisson: float = 0.28
    polach_A: float = 0.4
    polach_B_s_per_m: float = 0.6
    polach_kA: float = 1.0
    polach_kS: float = 0.4


@dataclass(frozen=True, kw_only=True)
class ContactInput:
    name: str = "tread"
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    contact_angle_deg: float = -1.5
    normal_load_n: float = 62e3
    semi_axes_m: tuple[float, float] = (6.1e-3, 4.1e-3)
    k_hertz_n_per_m: float = 1.12e9
    creepage: tuple[float, float, float] = (0.0, -0.025, 0.0)
    point_rz: tuple[float, float] | None = None


def check_friction(f: FrictionInput) -> FrictionInput:
    """``f`` if valid, else an InputError naming ``[friction] field`` and the fix."""
    if f.law not in LAWS:
        raise InputError(f"[friction] law = {f.law!r} must be one of {', '.join(LAWS)}.")
    if not 0 <= f.mu0 <= 1:
        raise InputError(f"[friction] mu0 = {f.mu0!r} must be a friction coefficient in [0, 1].")
    for key in ("lambda_f", "kappa", "polach_A", "polach_B_s_per_m", "polach_kA", "polach_kS"):
        if not getattr(f, key) >= 0:
            raise InputError(f"[friction] {key} = {getattr(f, key)!r} must be >= 0.")
    if not f.shear_modulus_pa > 1e9:
        raise InputError(f"[friction] shear_modulus_pa = {f.shear_modulus_pa!r} must be in Pa (steel 8.1e10).")
    if not 0 <= f.poisson < 0.5:
        raise InputError(f"[friction] poisson = {f.poisson!r} must be in [0, 0.5).")
    return f


def check_contact(c: ContactInput) -> ContactInput:
    """``c`` if valid, else an InputError naming the contact, the field and the fix."""
    if not abs(c.contact_angle_deg) < 90:
        raise InputError(f"contact '{c.name}': contact_angle_deg = {c.contact_angle_deg!r} must be within +-90 degrees.")
    if not c.k_hertz_n_per_m > 0:
        raise InputError(f"contact '{c.name}': k_hertz_n_per_m = {c.k_hertz_n_per_m!r} must be a positive stiffness in N/m.")
    if max(abs(v) for v in c.offset_m) > 0.1:
        raise InputError(f"contact '{c.name}': offset_m = {list(c.offset_m)} must be in metres (within 0.1 m).")
    a, b = c.semi_axes_m
    if not (a > 0 and b > 0) or max(a, b) > 0.05:
        raise InputError(f"contact '{c.name}': semi_axes_m = {c.semi_axes_m} must be positive lengths in metres (mm-sized).")
    if not c.normal_load_n > 0:
        raise InputError(f"contact '{c.name}': normal_load_n = {c.normal_load_n} must be a positive load in N.")
    return c


def creep_law(c: ContactInput, friction: FrictionInput, speed_m_s: float):
    """The nonlinear creep law ``law(gamma (3,), N) -> mu (3,)`` of a contact, or None for
    constant friction."""
    if friction.law == "constant":
        return None
    if friction.law == "sliding":  # needs no patch: semi-axes unused
        return sliding_law(friction.mu0, friction.lambda_f, friction.kappa)
    a, b = check_contact(c).semi_axes_m
    C11, C22, C23 = kalker_coefficients(a / b, friction.poisson)
    creep = CreepContact(a_m=a, b_m=b, G=friction.shear_modulus_pa, normal_load_n=c.normal_load_n, mu0=friction.mu0,
                         C11=C11, C22=C22, C23=C23)
    if friction.law == "vj_huang":
        return vj_huang_law(creep, friction.lambda_f, friction.kappa)
    if friction.law == "fastsim":
        return fastsim_law(creep, lambda_f=friction.lambda_f, kappa=friction.kappa)
    return polach_law(creep, speed_m_s, A=friction.polach_A, B_s_per_m=friction.polach_B_s_per_m,
                      k_A=friction.polach_kA, k_S=friction.polach_kS)


def constant_law(c: ContactInput, friction: FrictionInput):
    """Saturated constant friction as a law: mu_2 = -sign(gamma2) mu0 whatever the creepage."""
    mu = np.array([0.0, -np.sign(c.creepage[1]) * friction.mu0, 0.0])
    return lambda gamma, normal_load_n: mu


def linear_contact(c: ContactInput, friction: FrictionInput, speed_m_s: float) -> ContactPoint:
    """Linearise the chosen creep law about the contact's steady creepage and load."""
    geometry = dict(name=c.name, offset_m=c.offset_m, contact_angle_deg=c.contact_angle_deg,
                    k_hertz_n_per_m=c.k_hertz_n_per_m, normal_load_n=c.normal_load_n, speed_m_s=speed_m_s,
                    point_rz=c.point_rz)
    law = creep_law(c, friction, speed_m_s)
    if law is None:
        return ContactPoint(mu=constant_law(c, friction)(None, c.normal_load_n), **geometry)
    mu, jac, dN = linearise_law(law, c.creepage, c.normal_load_n)
    return ContactPoint(mu=mu, dmu_dgamma=jac, dmu_dN=dN, **geometry)
