"""Reduced-order models, contact mechanics and squeal solvers (SI units)."""

from .contact import HertzContact, ellipse_coefficients, hertz_contact, tangential_stiffness_factor
from .creep import CreepContact, huang_creep, huang_falling, kalker_coefficients, polach_friction, vermeulen_johnson, vj_huang_law
from .contacts import ContactPoint, constant_friction, linearise_law, vj_huang_contact
from .fastsim import fastsim, fastsim_law
from .statespace import ModalModel, StateSpace, combine, modal_model, passivity_margin, state_space, to_control
from .wheel_rom import ContactGeometry, WheelROM, wheel_rom

__all__ = [
    "HertzContact", "ellipse_coefficients", "hertz_contact", "tangential_stiffness_factor", "CreepContact",
    "huang_creep", "huang_falling", "kalker_coefficients", "polach_friction", "vermeulen_johnson", "vj_huang_law",
    "ContactPoint", "constant_friction", "linearise_law", "vj_huang_contact", "fastsim", "fastsim_law", "ModalModel",
    "StateSpace", "combine", "modal_model", "passivity_margin", "state_space", "to_control", "ContactGeometry",
    "WheelROM", "wheel_rom",
]
