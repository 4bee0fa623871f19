"""Reduced-order models, contact mechanics and squeal solvers (SI units)."""

from .contact import HertzContact, ellipse_coefficients, hertz_contact, tangential_stiffness_factor
from .creep import CreepContact, huang_creep, huang_falling, kalker_coefficients, polach_friction, vermeulen_johnson

__all__ = [
    "HertzContact", "ellipse_coefficients", "hertz_contact", "tangential_stiffness_factor", "CreepContact",
    "huang_creep", "huang_falling", "kalker_coefficients", "polach_friction", "vermeulen_johnson",
]
