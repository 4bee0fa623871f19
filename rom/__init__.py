"""Reduced-order models, contact mechanics, wheel-rail geometry, squeal solvers and exchange (SI
units).

Subpackages: :mod:`.contact` (Hertz, creep laws, FASTSIM, the linearised contact point),
:mod:`.wheelrail` (contact geometry from profile pairs, conicity), :mod:`.squeal` (stability
solvers and :class:`SquealScenario`), :mod:`.exchange` (UFF, VTU, state-space, Nastran, OP4 and
EXUDYN files).
"""

from .contact import *  # noqa: F403 - contact mechanics: the names of .contact.__all__
from .contact import __all__ as _CONTACT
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
    *_CONTACT,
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
    "ContactGeometryJob",
    "ContactGeometryResult",
]
