"""Reduced-order models, contact mechanics, wheel-rail geometry, squeal solvers and exchange (SI
units).

Subpackages: :mod:`.contact` (Hertz, creep laws, FASTSIM, the linearised contact point),
:mod:`.wheelrail` (contact geometry from profile pairs, conicity), :mod:`.squeal` (stability
solvers and :class:`SquealScenario`), :mod:`.exchange` (UFF, VTU, state-space, Nastran, OP4 and
EXUDYN files).
"""

from .contact.creep import (
    CreepContact,
    huang_creep,
    huang_falling,
    kalker_coefficients,
    polach_friction,
    vermeulen_johnson,
    vj_huang_law,
)
from .contact.fastsim import fastsim, fastsim_law
from .contact.hertz import (
    HertzContact,
    ellipse_coefficients,
    hertz_contact,
    tangential_stiffness_factor,
)
from .contact.inputs import ContactInput, FrictionInput
from .contact.point import ContactPoint, constant_friction, linearise_law, vj_huang_contact
from .squeal.scenario import (
    ProfileContactInput,
    RailInput,
    SquealResult,
    SquealScenario,
    WheelInput,
)
from .statespace import (
    ModalModel,
    StateSpace,
    combine,
    modal_model,
    passivity_margin,
    state_space,
    to_control,
)
from .wheel_rom import ContactGeometry, WheelROM, wheel_rom
from .wheelrail.job import ContactGeometryJob, ContactGeometryResult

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
    "ContactPoint",
    "constant_friction",
    "linearise_law",
    "vj_huang_contact",
    "fastsim",
    "fastsim_law",
    "ModalModel",
    "StateSpace",
    "combine",
    "modal_model",
    "passivity_margin",
    "state_space",
    "to_control",
    "ContactGeometry",
    "WheelROM",
    "wheel_rom",
    "SquealScenario",
    "SquealResult",
    "WheelInput",
    "RailInput",
    "ProfileContactInput",
    "ContactInput",
    "FrictionInput",
    "ContactGeometryJob",
    "ContactGeometryResult",
]
