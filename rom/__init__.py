"""Reduced-order models, contact mechanics and squeal solvers (SI units)."""

from .contact import HertzContact, ellipse_coefficients, hertz_contact, tangential_stiffness_factor

__all__ = ["HertzContact", "ellipse_coefficients", "hertz_contact", "tangential_stiffness_factor"]
