"""Contact mechanics at one wheel-rail contact (SI units): Hertz's normal contact
(:mod:`.hertz`), creep-force laws (:mod:`.creep`: Kalker's coefficients, Vermeulen-Johnson,
Huang's falling friction, Polach), Kalker's FASTSIM (:mod:`.fastsim`), the linearised contact
point of the squeal solvers (:mod:`.point`) and a scenario's contact and friction inputs
(:mod:`.inputs`). Theory: docs/theory/contact.md.
"""

from .creep import (
    CreepContact,
    huang_creep,
    huang_falling,
    kalker_coefficients,
    polach_friction,
    vermeulen_johnson,
    vj_huang_law,
)
from .fastsim import fastsim, fastsim_law
from .hertz import HertzContact, ellipse_coefficients, hertz_contact, tangential_stiffness_factor
from .inputs import LAWS, ContactInput, FrictionInput, linear_contact
from .point import ContactPoint, constant_friction, linearise_law, vj_huang_contact

__all__ = [
    "HertzContact",
    "ellipse_coefficients",
    "hertz_contact",
    "tangential_stiffness_factor",
    "CreepContact",
    "huang_creep",
    "huang_falling",
    "kalker_coefficients",
    "polach_friction",
    "vermeulen_johnson",
    "vj_huang_law",
    "fastsim",
    "fastsim_law",
    "LAWS",
    "ContactInput",
    "FrictionInput",
    "linear_contact",
    "ContactPoint",
    "constant_friction",
    "linearise_law",
    "vj_huang_contact",
]
